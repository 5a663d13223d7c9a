// resume.hpp's LastGood alone: the state of the last cycle end that a stop in the middle
// of a cycle, or a stall, writes (docs/robustness.md, section 7).
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "resume.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;
using shake::LastGood;

namespace {
fs::path fresh_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string("shaken_last_good_") + name + "_" +
                                                   std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "run.json") << "{}";
  return d;
}
}  // namespace

TEST_CASE("LastGood writes the kept payload once and names its cycle") {
  const auto dir = fresh_dir("kept");
  LastGood g(-1);
  CHECK(g.due());  // the first payload is always kept
  g.keep(16, "state of cycle 16");
  CHECK_FALSE(g.due());  // the next one only after LastGood::interval seconds
  int writes = 0;
  std::string got;
  auto write = [&](std::string p) {
    ++writes;
    got = std::move(p);
  };
  const std::string what = g.write(write, dir, LastGood::continue_with(dir));
  CHECK(writes == 1);
  CHECK(got == "state of cycle 16");
  CHECK(what.find("the checkpoint of cycle 16 is in") != std::string::npos);
  CHECK(what.find("continue with --resume") != std::string::npos);
  // nothing new kept: a second report writes nothing and still names cycle 16
  CHECK(g.write(write, dir, LastGood::replays(dir)).find("cycle 16") != std::string::npos);
  CHECK(writes == 1);
  CHECK(fs::exists(dir / "run.json"));
  fs::remove_all(dir);
}

TEST_CASE("LastGood after a checkpoint was written keeps nothing older") {
  const auto dir = fresh_dir("written");
  LastGood g(-1);
  g.keep(8, "cycle 8");
  g.written(16);  // the loop wrote cycle 16 itself
  int writes = 0;
  const std::string what = g.write([&](std::string) { ++writes; }, dir, "");
  CHECK(writes == 0);
  CHECK(what.find("the checkpoint of cycle 16") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("LastGood without any checkpoint frees the folder for a fresh run") {
  const auto dir = fresh_dir("none");
  LastGood g(-1);
  const std::string what = g.write([](std::string) {}, dir, "");
  CHECK(what.find("no checkpoint was written") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "run.json"));
  fs::remove_all(dir);
}

TEST_CASE("LastGood reports a failed write instead of throwing it") {
  const auto dir = fresh_dir("fails");
  LastGood g(4);  // resumed from the checkpoint of cycle 4
  g.keep(12, "cycle 12");
  const std::string what =
      g.write([](std::string) { throw std::runtime_error("disk full"); }, dir, "");
  CHECK(what.find("the checkpoint of cycle 4 is in") != std::string::npos);
  CHECK(what.find("writing the newer checkpoint of cycle 12 failed: disk full") != std::string::npos);
  fs::remove_all(dir);
}
