// Runs that never end (docs/robustness.md): inelastic collapse stopped by the event loop's
// watchdog, prevented by the collapse guard of the constant law, and the stop predicate of
// run_until, which leaves a state that continues bit-identically.
#include <array>
#include <cmath>

#include <shaken/core/shaking.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

namespace {
constexpr double kGuard = 1e-2;  // the guard speed `shake md` uses (--collapse-speed)
/// Constant restitution on a plate at rest in a 4σ box (one particle unless changed), with
/// a short watchdog window so that the tests stay fast.
template <int d>
Params<d, restitution::Constant> at_rest(restitution::Constant law) {
  Params<d, restitution::Constant> p;
  std::array<double, d - 1> b{};
  b.fill(4.0);
  p.layer = Layer<d>::with_particles(b, 40.0, 1);
  p.restitution = law;
  p.stall = StallRule{4 * kPollEvents, 1e-6};
  return p;
}
/// A few particles with e = 0.5 on a plate at rest: they lose their energy and end in
/// inelastic collapse on the plate (infinitely many collisions before a finite time).
template <int d>
Params<d, restitution::Constant> collapsing_layer() {
  auto p = at_rest<d>({0.5, 0.0});
  p.layer = Layer<d>::from_poured_depth(p.layer.box, 30.0, 1.5);
  p.temperature = 0.5;
  return p;
}
}  // namespace

TEST_CASE("constant law: the collapse guard makes slow impacts elastic, and only those") {
  const restitution::Constant off{0.5}, on{0.5, 1e-2};
  CHECK(off(1e-12) == 0.5);
  CHECK(on(0.5e-2) == 1.0);
  CHECK(on(1e-2) == 0.5);  // at the threshold: the law's e
  CHECK(on(3.0) == 0.5);
  CHECK_THROWS_WITH_AS((restitution::Constant{0.5, -1.0}.validate()),
                       doctest::Contains("elastic_below"), InvalidParameter);
}

TEST_CASE_TEMPLATE("a settling pile in collapse is stopped by the watchdog, naming particles", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  EventDriven<d, restitution::Constant> sim(collapsing_layer<d>());
  CHECK_THROWS_WITH_AS(sim.run_until(1e4), doctest::Contains("MD stalled"), Stalled);
  CHECK(sim.time() < 1e4);
  // the message names the colliding kinds and particles
  EventDriven<d, restitution::Constant> again(collapsing_layer<d>());
  try {
    again.run_until(1e4);
    FAIL("no stall");
  } catch (const Stalled& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(what.find("particles of the next events (count): none") == std::string::npos);
    CHECK(what.find("particles of the next events (count): ") != std::string::npos);
  }
}

/// One particle dropped onto a plate at rest: with e < 1 constant its bounces shrink
/// geometrically and their times add up to a finite t* = t₀(1 + e)/(1 − e), after which it
/// would collide infinitely often (the bouncing ball's inelastic collapse).
template <int d>
EventDriven<d, restitution::Constant> bouncing_ball(double elastic_below) {
  const auto p = at_rest<d>({0.9, elastic_below});
  State<d> s;
  ParticleState<d> q;
  q.r.fill(2.0);
  q.r[d - 1] = 1.5;  // dropped from a height of 1 above contact
  s.particles = {q};
  return EventDriven<d, restitution::Constant>(p, s);
}

TEST_CASE_TEMPLATE("the bouncing ball: stalls without the guard, bounces for ever with it", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  auto bare = bouncing_ball<d>(0.0);
  // only the ball on the plate: no pair collision, its next 64 events all its own
  CHECK_THROWS_WITH_AS(bare.run_until(100.0), doctest::Contains("0 pair, "), Stalled);
  auto again = bouncing_ball<d>(0.0);
  CHECK_THROWS_WITH_AS(again.run_until(100.0), doctest::Contains("(count): 0 (64)."), Stalled);
  // stuck at the accumulation time: t₀ = √2, t* = t₀ + 2t₀e/(1 − e) = 19 t₀
  CHECK(bare.time() == doctest::Approx(19.0 * std::sqrt(2.0)).epsilon(1e-6));
  auto guarded = bouncing_ball<d>(kGuard);
  guarded.run_until(50.0);
  const auto n50 = guarded.counters().plate;
  guarded.run_until(100.0);
  CHECK(check_configuration(guarded).ok(1e-9));
  // after t*, elastic bounces at a speed v in [e v_c, v_c): one every 2v/g
  const double rate = static_cast<double>(guarded.counters().plate - n50) / 50.0;
  CHECK(rate >= 1.0 / (2.0 * kGuard) - 0.02);
  CHECK(rate <= 1.0 / (2.0 * 0.9 * kGuard) + 0.02);
}

TEST_CASE("the reference layer with constant e = 0.9 and the guard runs past the old stall") {
  Params<3, restitution::Constant> p;
  p.layer = Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 56.5, 4.3).plate();
  p.restitution = restitution::Constant{0.9, kGuard};
  EventDriven<3, restitution::Constant> sim(p);
  sim.run_cycles(80);  // without the guard: stalled in cycle 53 (shake md, seed 1)
  CHECK(sim.budget().size() == 80);
  CHECK(check_configuration(sim).ok(1e-9));
}

TEST_CASE_TEMPLATE("run_until stops when asked, between events, and continues bit-identically",
                   D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  Params<d> p;
  std::array<double, d - 1> b{};
  b.fill(8.0);
  p.layer = Layer<d>::from_poured_depth(b, 80.0, 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 28.3, 4.3).plate();
  EventDriven<d> whole(p), parts(p);
  whole.run_collisions(4 * kPollEvents);
  const double t_end = whole.time();
  REQUIRE(whole.pops() > 3 * kPollEvents);
  int polls = 0;
  const RunEnd first = parts.run_until(t_end, [&] { return ++polls == 2; });
  CHECK(first == RunEnd::stopped);
  CHECK(parts.pops() == 2 * kPollEvents);
  CHECK(parts.time() < t_end);
  CHECK(check_configuration(parts).ok(1e-9));
  CHECK(parts.run_until(t_end, [] { return false; }) == RunEnd::reached);
  CHECK(parts.time() == t_end);
  CHECK(parts.counters().hash == whole.counters().hash);
  const auto a = whole.particles_now(), c = parts.particles_now();
  REQUIRE(a.size() == c.size());
  bool same = true;
  for (std::size_t i = 0; i < a.size(); ++i) same = same && a[i].r == c[i].r && a[i].v == c[i].v;
  CHECK(same);
}
