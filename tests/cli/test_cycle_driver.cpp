// run_cycles (examples/shake/cycle_driver.hpp), the cycle loop of `shake md` and `shake
// hydro`, driven by a fake run whose payload names its cycle: which cycle ends are
// checkpointed, kept in memory or written on a stop, and what a stop or a stall reports.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

#include <doctest/doctest.h>

#include "cycle_driver.hpp"

namespace fs = std::filesystem;

namespace {
/// The folders the tests made, removed when the test program ends.
struct RemovedAtExit {
  std::vector<fs::path> dirs;
  ~RemovedAtExit() {
    std::error_code ec;
    for (const auto& d : dirs) fs::remove_all(d, ec);
  }
};
RemovedAtExit made;

fs::path fresh_dir(const char* name) {
  const fs::path d =
      fs::temp_directory_path() / (std::string("shaken_cycle_driver_") + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  made.dirs.push_back(d);
  fs::create_directories(d);
  std::ofstream(d / "run.json") << "{}";
  return d;
}

/// A run of `total` cycles that allows a checkpoint at multiples of `every`; in cycle
/// `stop_in` it raises the stop flag (as a signal would), and in cycle `engine_stops_in` its
/// engine returns early (as after StopGrace), in cycle `stalls_in` it stalls.
struct FakeRun {
  explicit FakeRun(int every_) : every(every_) {}
  int every;
  std::int64_t stop_in = -1, engine_stops_in = -1, stalls_in = -1;
  std::int64_t cycle = 0;
  std::vector<std::int64_t> ran;
  mutable std::vector<std::int64_t> payloads;  // the cycles a payload was taken at

  void run_cycle(std::int64_t c, shake::Advance& advance) {
    if (c == stop_in) shake::detail::stop_flag = 1;
    advance([&](const auto&) {
      if (c == stalls_in) throw shaken::Stalled("stalled in cycle " + std::to_string(c));
      return c != engine_stops_in;
    });
    ran.push_back(c);
    cycle = c;
  }
  bool checkpoint_allowed(std::int64_t c) const { return c % every == 0; }
  std::string checkpoint_payload() const {
    payloads.push_back(cycle);
    return "cycle " + std::to_string(cycle);
  }
};

struct Loop {
  fs::path dir;
  shake::CheckpointSink sink{dir, "fake/1", "{}"};
  std::int64_t done = 0;
  void run(FakeRun& r, std::int64_t total, double seconds) {
    shake::run_cycles(r, done, {"fake", total, seconds, false, false}, sink);
  }
  std::string on_disk() const {
    return shaken::io::read_checkpoint(shake::checkpoint_path(dir), "fake/1", "{}").payload;
  }
};
constexpr double always = -1.0, never = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("run_cycles checkpoints the allowed cycle ends on its cadence, never the last") {
  Loop loop{fresh_dir("cadence")};
  FakeRun r(3);
  loop.run(r, 10, always);
  CHECK(loop.done == 10);
  CHECK(r.ran == std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  CHECK(r.payloads == std::vector<std::int64_t>{3, 6, 9});
  CHECK(loop.on_disk() == "cycle 9");

  // resumed after cycle 9: cycle 10 only, and no checkpoint after the last cycle
  Loop more{fresh_dir("cadence_resumed")};
  more.done = 9;
  FakeRun rest(1);
  more.run(rest, 10, always);
  CHECK(rest.ran == std::vector<std::int64_t>{10});
  CHECK(rest.payloads.empty());
  CHECK_FALSE(fs::exists(shake::checkpoint_path(more.dir)));
}

TEST_CASE("run_cycles between checkpoints keeps a payload in memory and writes none") {
  Loop loop{fresh_dir("kept")};
  FakeRun r(2);
  loop.run(r, 7, never);
  // the first allowed cycle end is kept, the next only LastGood::interval (1 s) later: none
  // here unless the host stalls the loop that long
  REQUIRE_FALSE(r.payloads.empty());
  CHECK(r.payloads.front() == 2);
  CHECK(r.payloads.size() <= 3);
  CHECK_FALSE(fs::exists(shake::checkpoint_path(loop.dir)));
}

TEST_CASE("a stop signal: the next allowed cycle end is checkpointed and the run is Interrupted") {
  Loop loop{fresh_dir("stop")};
  FakeRun r(3);
  r.stop_in = 4;
  CHECK_THROWS_WITH_AS(loop.run(r, 10, never),
                       ("interrupted; checkpoint written, continue with --resume " + loop.dir.string()).c_str(),
                       shake::Interrupted);
  shake::detail::stop_flag = 0;
  CHECK(r.ran.back() == 6);
  CHECK(loop.done == 6);
  CHECK(loop.on_disk() == "cycle 6");

  // where every cycle end is allowed (the continuum), a stop in the last cycle is one too
  Loop last{fresh_dir("stop_last")};
  FakeRun h(1);
  h.stop_in = 5;
  CHECK_THROWS_AS(last.run(h, 5, never), shake::Interrupted);
  shake::detail::stop_flag = 0;
  CHECK(last.on_disk() == "cycle 5");
}

TEST_CASE("an engine stopped mid-cycle, or stalled, writes the kept state and says what a resume does") {
  Loop loop{fresh_dir("mid")};
  FakeRun r(3);
  r.engine_stops_in = 5;
  CHECK_THROWS_WITH_AS(loop.run(r, 10, never),
                       ("interrupted in the middle of a cycle; the checkpoint of cycle 3 is in " +
                        shake::checkpoint_path(loop.dir).string() + " (continue with --resume " + loop.dir.string() +
                        ")")
                           .c_str(),
                       shake::Interrupted);
  CHECK(loop.done == 4);
  CHECK(loop.on_disk() == "cycle 3");

  Loop stall{fresh_dir("stall")};
  FakeRun s(2);
  s.stalls_in = 3;
  try {
    stall.run(s, 10, never);
    FAIL("no Stalled");
  } catch (const shaken::Stalled& e) {
    const std::string m = e.what();
    CHECK(m.find("stalled in cycle 3; the checkpoint of cycle 2 is in ") == 0);
    CHECK(m.find("replays the run from there and stalls again") != std::string::npos);
  }
  CHECK(stall.on_disk() == "cycle 2");

  // no cycle end kept yet: nothing written, and the folder takes a fresh run
  Loop early{fresh_dir("early")};
  FakeRun e(3);
  e.engine_stops_in = 2;
  CHECK_THROWS_AS(early.run(e, 10, never), shake::Interrupted);
  CHECK_FALSE(fs::exists(shake::checkpoint_path(early.dir)));
  CHECK_FALSE(fs::exists(early.dir / "run.json"));
}
