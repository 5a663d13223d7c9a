#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

namespace {
/// The pid of a process that has exited (forked, exited at once, reaped).
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}
void touch(const fs::path& p) { std::ofstream(p) << "partial"; }
}  // namespace

TEST_CASE("a write removes the temporaries of its target left by dead writers, only those") {
  const fs::path dir = fs::temp_directory_path() / ("shaken_stale_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const pid_t dead = dead_pid();
  REQUIRE(::kill(dead, 0) != 0);
  const std::string d = std::to_string(dead), live = std::to_string(::getppid());
  for (const std::string& name : std::vector<std::string>{"checkpoint.bin.tmp." + d, "manifest.json.tmp." + d,
                                 "checkpoint.bin.tmp." + live, "checkpoint.bin.tmp.x1",
                                 "notes.tmp.txt"})
    touch(dir / name);
  write_file_atomically(dir / "checkpoint.bin", "state");
  CHECK(read_file(dir / "checkpoint.bin") == "state");
  CHECK_FALSE(fs::exists(dir / ("checkpoint.bin.tmp." + d)));  // its writer is gone
  CHECK(fs::exists(dir / ("manifest.json.tmp." + d)));       // another target's
  CHECK(fs::exists(dir / ("checkpoint.bin.tmp." + live)));   // a live writer's
  CHECK(fs::exists(dir / "checkpoint.bin.tmp.x1"));           // not a pid
  CHECK(fs::exists(dir / "notes.tmp.txt"));
  // the whole folder (shake: on every run folder it starts or resumes in)
  CHECK(remove_stale_temporaries(dir) == 1);
  CHECK_FALSE(fs::exists(dir / ("manifest.json.tmp." + d)));
  CHECK(fs::exists(dir / ("checkpoint.bin.tmp." + live)));
  fs::remove_all(dir);
}

TEST_CASE("after a writer killed mid-write, the next write leaves no temporary of it") {
  const fs::path dir = fs::temp_directory_path() / ("shaken_killtmp_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "big.bin";
  const std::string a(8 << 20, 'a');
  for (int trial = 0; trial < 3; ++trial) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      for (;;) write_file_atomically(f, a);
    }
    ::usleep(30000 + 20000 * trial);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    write_file_atomically(f, "done");
    CHECK_FALSE(fs::exists(dir / ("big.bin.tmp." + std::to_string(pid))));
    CHECK(read_file(f) == "done");
  }
  fs::remove_all(dir);
}
