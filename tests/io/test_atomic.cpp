#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "shaken/io/atomic_file.hpp"

namespace fs = std::filesystem;
using namespace shaken::io;

TEST_CASE("atomic write replaces a file and leaves no temporary behind") {
  const fs::path dir = fs::temp_directory_path() / ("shaken_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "out.csv";
  write_file_atomically(f, "first\n");
  CHECK(read_file(f) == "first\n");
  write_file_atomically(f, "second\n");
  CHECK(read_file(f) == "second\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 1);
  // A failing write (directory does not exist) throws and leaves the old file intact.
  CHECK_THROWS_AS(write_file_atomically(dir / "missing" / "x", "y"), IoError);
  CHECK(read_file(f) == "second\n");
  fs::remove_all(dir);
}

TEST_CASE("a writer killed mid-way never leaves a truncated target") {
  // A child rewrites a 4 MB file in a loop and is killed with SIGKILL at a random moment;
  // the target must always hold one complete version.
  const fs::path dir = fs::temp_directory_path() / ("shaken_kill_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "big.txt";
  const std::string a(4 << 20, 'a'), b(4 << 20, 'b');
  write_file_atomically(f, a);
  for (int trial = 0; trial < 5; ++trial) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      for (int i = 0;; ++i) write_file_atomically(f, (i % 2) ? a : b);
    }
    ::usleep(20000 + 15000 * trial);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const std::string s = read_file(f);
    CHECK(s.size() == a.size());
    CHECK((s == a || s == b));
  }
  fs::remove_all(dir);
}
