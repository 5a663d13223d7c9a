// Event-time regression check (md/check.hpp): the simulator refuses an event earlier than
// its current time and names the time, the kind and the particle(s). Provoked through the
// simulator's existing seams: the Queue template parameter (a queue that hands back an event
// it already returned) and the restore-from-state constructor (a state whose time is past
// its next cycle boundary).
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <shaken/md/check.hpp>
#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/simulator.hpp>
#include <string>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

namespace {

std::string g17(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// When to record and when to replay (read by every ReplayingQueue at construction).
struct ReplayPlan {
  std::uint64_t record_at = 0;  ///< record the first pair event at or after this pop (0: never)
  std::uint64_t replay_at = 0;  ///< hand it back at this pop
};
ReplayPlan plan;

// A binary heap that, once armed, returns a copy of a pair event it returned earlier. It
// keeps the truth the test compares with: the event injected and the latest time it handed
// out before (the simulator's current time, since every processed event advances it).
class ReplayingQueue {
 public:
  void push(const Event& e) { heap_.push(e); }
  const Event& top() { return replay_now() ? *recorded_ : heap_.top(); }
  Event pop() {
    ++pops_;
    if (replay_now()) {
      replayed_ = true;
      return *recorded_;
    }
    const Event e = heap_.pop();
    if (plan_.record_at > 0 && !recorded_ && pops_ >= plan_.record_at && e.kind == EventKind::pair)
      recorded_ = e;
    latest_ = std::max(latest_, e.t);
    return e;
  }
  bool empty() const noexcept { return heap_.empty() && !replay_now(); }
  std::size_t size() const noexcept { return heap_.size() + (replay_now() ? 1 : 0); }
  void clear() noexcept { heap_.clear(); }
  void tune(double, double) noexcept {}

  const std::optional<Event>& recorded() const noexcept { return recorded_; }
  bool replayed() const noexcept { return replayed_; }
  double latest() const noexcept { return latest_; }

 private:
  bool replay_now() const noexcept {
    return recorded_ && !replayed_ && pops_ + 1 >= plan_.replay_at;
  }
  queue::BinaryHeap heap_;
  ReplayPlan plan_ = plan;
  std::uint64_t pops_ = 0;
  std::optional<Event> recorded_;
  bool replayed_ = false;
  double latest_ = 0.0;
};
static_assert(EventQueue<ReplayingQueue>);

// Elastic disks on a static plate: no inelastic collapse, so run_until always ends.
Params<2, restitution::Elastic> granular_layer() {
  Params<2, restitution::Elastic> p;
  p.layer = Layer<2>::with_particles({10.0}, 40.0, 60);
  p.seed = 3;
  return p;
}

}  // namespace

TEST_CASE("event-time check: tolerance is round-off only, NaN is refused") {
  CHECK_FALSE(event_time_regressed(1000.0, 1000.0));
  CHECK_FALSE(event_time_regressed(1000.5, 1000.0));
  CHECK_FALSE(event_time_regressed(std::nextafter(1000.0, 0.0), 1000.0));  // one ulp back
  CHECK_FALSE(event_time_regressed(1000.0 * (1.0 - 1e-14), 1000.0));
  CHECK(event_time_regressed(1000.0 - 1e-6, 1000.0));
  CHECK(event_time_regressed(999.0, 1000.0));
  CHECK_FALSE(event_time_regressed(-1e-13, 0.0));  // absolute floor near t = 0
  CHECK(event_time_regressed(-1e-10, 0.0));
  CHECK(event_time_regressed(std::numeric_limits<double>::quiet_NaN(), 1.0));
  CHECK_FALSE(event_time_regressed(std::numeric_limits<double>::infinity(), 1.0));
}

TEST_CASE("event-time check: a replayed pair event stops the run with time, kind, particles") {
  using Sim = EventDriven<2, restitution::Elastic, ReplayingQueue>;
  using Ref = EventDriven<2, restitution::Elastic, queue::BinaryHeap>;
  const auto p = granular_layer();

  // Control: the wrapper unarmed is a plain heap (same event sequence), and no check fires.
  plan = {};
  Sim quiet(p);
  Ref ref(p);
  quiet.run_until(20.0);
  ref.run_until(20.0);
  REQUIRE(ref.counters().pair > 1000);
  CHECK(quiet.counters().hash == ref.counters().hash);
  CHECK(quiet.counters().events() == ref.counters().events());

  // Armed: record the first pair event from pop 300 on, hand it back at pop 600.
  plan = {300, 600};
  Sim sim(p);
  bool thrown = false;
  try {
    sim.run_until(20.0);
  } catch (const EventTimeRegression& x) {
    thrown = true;
    const auto& q = sim.queue();
    REQUIRE(q.recorded().has_value());
    CHECK(q.replayed());
    const Event& e = *q.recorded();
    CHECK(x.event().t == e.t);
    CHECK(x.event().i == e.i);
    CHECK(x.event().j == e.j);
    CHECK(x.event().kind == EventKind::pair);
    CHECK(x.now() == q.latest());
    CHECK(sim.time() == q.latest());  // the run stopped before processing the event
    CHECK(e.t < q.latest());
    const std::string msg = x.what();
    INFO(msg);
    CHECK(msg.find("MD fault: event time regression: pair event of particles " +
                   std::to_string(e.i) + " and " + std::to_string(e.j) + " at t = " + g17(e.t)) !=
          std::string::npos);
    CHECK(msg.find("the current time t = " + g17(q.latest())) != std::string::npos);
  }
  CHECK(thrown);
  plan = {};
}

TEST_CASE_TEMPLATE("event-time check: a restored state past its next cycle boundary is refused", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  using Sim = EventDriven<d, restitution::Constant>;
  typename Sim::params_type p;
  std::array<double, d - 1> box{};
  box.fill(6.0);
  p.layer = Layer<d>::with_particles(box, 20.0, 8);
  p.gravity = 0.0;  // particles at rest without gravity: the only events are cycles
  p.temperature = 0.0;
  p.cycle_period = 1.0;  // cycle k at t = k
  auto s = Sim::initial_state(p);
  s.time = 10.5;  // corrupt: the state claims t = 10.5 but its next cycle is cycle 1
  s.next_cycle = 1;
  Sim sim(p, std::move(s));
  try {
    sim.step();
    FAIL("no EventTimeRegression");
  } catch (const EventTimeRegression& x) {
    CHECK(x.event().kind == EventKind::cycle);
    CHECK(x.event().t == 1.0);
    CHECK(x.now() == 10.5);
    CHECK(std::string(x.what()).find("cycle event of cycle 1 at t = 1 is 9.5 before the current "
                                     "time t = 10.5") != std::string::npos);
  }
  // A consistent state (next cycle 11) runs on.
  auto t = Sim::initial_state(p);
  t.time = 10.5;
  t.next_cycle = 11;
  Sim ok(p, std::move(t));
  ok.run_until(13.0);
  CHECK(ok.counters().cycle == 3);  // cycles 11, 12, 13
}
