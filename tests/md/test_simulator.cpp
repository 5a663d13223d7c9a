// Simulator: exact single-particle event sequences (physics.md §6.4), queue equivalence,
// checkpoint/resume, sampling, parameter validation.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include <shaken/core/shaking.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

namespace {
template <int D>
Layer<D> box_layer(double L, double H, std::int64_t N) {
  std::array<double, D - 1> b{};
  b.fill(L);
  return Layer<D>::with_particles(b, H, N);
}
}  // namespace

TEST_CASE_TEMPLATE("bouncing ball on a static plate: apex sequence e^2 and event times to 1e-10",
                   D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  using Sim = EventDriven<d, restitution::Constant>;
  typename Sim::params_type p;
  p.layer = box_layer<d>(5.0, 200.0, 1);
  p.restitution = {0.8};
  State<d> s;
  s.particles.resize(1);
  const double h0 = 50.0;  // height of the centre above contact
  s.particles[0].r = Vec<d>::Constant(2.3);
  s.particles[0].r[d - 1] = 0.5 + h0;
  Sim sim(p, s);
  const double e = 0.8;
  double t_expected = std::sqrt(2.0 * h0), v = std::sqrt(2.0 * h0);
  double max_err = 0.0;
  for (int k = 0; k < 20; ++k) {
    const auto before = sim.counters().plate;
    while (sim.counters().plate == before) REQUIRE(sim.step());
    max_err = std::max(max_err, std::abs(sim.time() - t_expected));
    const auto& q = sim.particles()[0];
    CHECK(q.v[d - 1] == doctest::Approx(e * v).epsilon(1e-10));
    // Apex height of the next flight: (e v)^2 / 2 = e^2 times the previous apex.
    const double apex = 0.5 * q.v[d - 1] * q.v[d - 1];
    CHECK(apex == doctest::Approx(e * e * 0.5 * v * v).epsilon(1e-10));
    v *= e;
    t_expected += 2.0 * v;  // time between bounces shrinks by e
  }
  CHECK(max_err < 1e-10);
  CHECK(sim.counters().stale == 0);
}

// The simulator asks for the ceiling time only in the top row of cells (with cells; with
// lists always): a particle launched from the bottom row, crossing every row and the
// periodic faces on its way, must still meet the ceiling at the analytic times.
namespace {
template <int d, class Neighbours>
void check_ceiling_hits() {
  using Sim = EventDriven<d, restitution::Elastic, queue::Calendar, walls::PlateCeiling, Neighbours>;
  typename Sim::params_type p;
  p.layer = box_layer<d>(5.0, 12.0, 1);  // 11 rows of cells; plate at rest
  State<d> s;
  s.particles.resize(1);
  s.particles[0].r = Vec<d>::Constant(2.3);
  s.particles[0].v = Vec<d>::Constant(0.37);
  s.particles[0].r[d - 1] = 1.0;
  s.particles[0].v[d - 1] = 6.0;
  Sim sim(p, s);
  // centre from 1 to 11.5 (g = 1): first contact at 6 − √(36 − 21); between the ceiling
  // (speed √15) and the plate (speed √37) the flight takes √37 − √15 each way
  const double t1 = 6.0 - std::sqrt(15.0), period = 2.0 * (std::sqrt(37.0) - std::sqrt(15.0));
  for (int k = 0; k < 5; ++k) {
    const auto before = sim.counters().ceiling;
    for (int n = 0; sim.counters().ceiling == before; ++n) {
      REQUIRE(n < 1000);  // (a missed ceiling would bounce between plate and plate forever)
      REQUIRE(sim.step());
    }
    CHECK(sim.time() == doctest::Approx(t1 + k * period).epsilon(1e-12));
    const auto q = sim.particles_now()[0];
    CHECK(q.r[d - 1] == doctest::Approx(11.5).epsilon(1e-12));
    CHECK(q.v[d - 1] == doctest::Approx(-std::sqrt(15.0)).epsilon(1e-10));
  }
  CHECK(sim.counters().ceiling == 5);
  CHECK(sim.counters().plate == 4);
  // with cells: every row boundary crossed on every flight (10 up, then 4 × (10 down, 10 up))
  if constexpr (!std::is_same_v<Neighbours, neighbours::Shell>) CHECK(sim.counters().cell >= 10 + 4 * 20);
  CHECK(check_configuration(sim).ok(1e-9));
}
}  // namespace

TEST_CASE_TEMPLATE("ceiling contacts at the analytic times from a launch in the bottom row", D,
                   SHAKEN_ALL_DIMS) {
  check_ceiling_hits<D::value, neighbours::Cells>();
  check_ceiling_hits<D::value, neighbours::Shell>();
}

TEST_CASE("single elastic particle on an oscillating plate: impact rule, never below the plate") {
  using Sim = EventDriven<3, restitution::Elastic>;
  Sim::params_type p;
  p.layer = box_layer<3>(5.0, 400.0, 1);
  const auto sh = Shaking::from_S_Gamma(8.0, 56.5, 4.3);
  p.plate = sh.plate();
  State<3> s;
  s.particles.resize(1);
  s.particles[0].r = Vec<3>(1.1, 2.2, 3.0);
  s.particles[0].v = Vec<3>(0.0, 0.0, -1.0);
  Sim sim(p, s);
  double t_prev = 0.0, v_prev = -1.0, z_prev = 3.0;
  int impacts = 0, bad = 0;
  while (impacts < 400) {  // (elastic Fermi acceleration makes later flights very fast)
    const auto before = sim.counters().plate, ceil = sim.counters().ceiling;
    REQUIRE(sim.step());
    if (sim.counters().ceiling != ceil) {  // the flight model below ignores the ceiling
      const auto& q = sim.particles()[0];
      t_prev = sim.time();
      v_prev = q.v[2];
      z_prev = q.r[2];
      continue;
    }
    if (sim.counters().plate == before) continue;
    ++impacts;
    const double t = sim.time();
    const auto& q = sim.particles()[0];
    const double dt = t - t_prev;
    const double v_in = v_prev - dt;
    const double z_in = z_prev + v_prev * dt - 0.5 * dt * dt;
    const double w = p.plate.velocity(t);
    // Elastic impact rule v' = 2w - v, energy in the plate frame conserved.
    if (std::abs(q.v[2] - (2.0 * w - v_in)) > 1e-9 * (1.0 + std::abs(v_in))) ++bad;
    // Contact: h = z - 1/2 - z_p = 0 within 1e-10, and no penetration during the flight.
    if (std::abs(z_in - 0.5 - p.plate.position(t)) > 1e-10) ++bad;
    for (int k = 1; k < 64; ++k) {
      const double tau = dt * k / 64.0;
      if (z_prev + v_prev * tau - 0.5 * tau * tau - 0.5 - p.plate.position(t_prev + tau) < -1e-10)
        ++bad;
    }
    t_prev = t;
    v_prev = q.v[2];
    z_prev = q.r[2];
  }
  CHECK(bad == 0);
}

TEST_CASE_TEMPLATE("identical event sequence with the binary heap and the calendar queue", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  Params<d> p;
  p.layer = Layer<d>::from_poured_depth([] {
    std::array<double, d - 1> b{};
    b.fill(16.0);
    return b;
  }(), 120.0, d == 1 ? 40.0 : 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 20.0, 4.3).plate();
  p.seed = 3;
  p.sample_interval = 0.05;
  EventDriven<d, restitution::VelocityDependent, queue::Calendar> a(p);
  EventDriven<d, restitution::VelocityDependent, queue::BinaryHeap> b(p);
  a.run_cycles(15);
  b.run_cycles(15);
  CHECK(a.counters().collisions() > 1000);
  CHECK(a.counters().hash == b.counters().hash);
  CHECK(a.counters().events() == b.counters().events());
  CHECK(a.counters().stale == b.counters().stale);
  bool same = true;
  for (std::size_t i = 0; i < a.size(); ++i)
    same = same && a.particles()[i].r == b.particles()[i].r && a.particles()[i].v == b.particles()[i].v;
  CHECK(same);
  CHECK(check_configuration(a).ok(1e-9));
  CHECK(a.counters().same_time == 0);
}

TEST_CASE("synchronize at a fixed cadence, restore from state continues bit-identically") {
  Params<3> p;
  p.layer = Layer<3>::from_poured_depth({8.0, 8.0}, 100.0, 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 28.3, 4.3).plate();
  p.sync_every_cycles = 2;
  p.sample_interval = p.plate.omega > 0 ? (2 * std::numbers::pi / p.plate.omega) / 8 : 0;
  EventDriven<3> a(p);
  a.run_cycles(6);
  EventDriven<3> b(p);
  b.run_cycles(4);
  const auto st = b.state();
  EventDriven<3> c(p, st);
  c.run_cycles(2);
  CHECK(c.counters().hash == a.counters().hash);
  CHECK(c.time() == a.time());
  bool same = true;
  for (std::size_t i = 0; i < a.size(); ++i)
    same = same && a.particles()[i].r == c.particles()[i].r && a.particles()[i].v == c.particles()[i].v;
  CHECK(same);
  CHECK(a.budget().size() == 6);
  CHECK(c.budget().size() == 6);
  CHECK(a.counters().syncs >= 4);
}

TEST_CASE("sampling events: every particle advanced to t_j, 8 per cycle") {
  Params<2> p;
  p.layer = Layer<2>::from_poured_depth({10.0}, 60.0, 4.3);
  const auto sh = Shaking::from_S_Gamma(8.0, 28.3, 4.3);
  p.plate = sh.plate();
  p.sample_start = 2.0 * sh.period();
  p.sample_interval = sh.period() / 8.0;
  p.sample_count = 20;
  EventDriven<2> sim(p);
  std::vector<double> times;
  bool all_at_t = true;
  sim.add_observer([&](const Snapshot<2>& s) {
    times.push_back(s.time);
    for (const auto& q : s.particles) all_at_t = all_at_t && q.t == s.time;
    CHECK(check_configuration<2>(s.particles, s.time, p.layer, p.plate, 1.0, false).ok());
  });
  sim.run_cycles(6);
  REQUIRE(times.size() == 20);
  for (int j = 0; j < 20; ++j) CHECK(times[j] == doctest::Approx(p.sample_start + j * p.sample_interval));
  CHECK(all_at_t);
  CHECK(sim.counters().sample == 20);
}

TEST_CASE("invalid parameters raise InvalidParameter") {
  Params<3> p;
  p.layer = Layer<3>::from_poured_depth({8.0, 8.0}, 100.0, 4.3);
  auto bad = p;
  bad.gravity = -1.0;
  CHECK_THROWS_AS(EventDriven<3>{bad}, InvalidParameter);
  bad = p;
  bad.restitution.e = 1.2;
  CHECK_THROWS_AS(EventDriven<3>{bad}, InvalidParameter);
  bad = p;
  bad.layer.height = 2.0;
  bad.plate = Plate{1.0, 1.0};
  CHECK_THROWS_AS(EventDriven<3>{bad}, InvalidParameter);
  bad = p;
  bad.layer.box = {2.0, 8.0};
  CHECK_THROWS_AS(EventDriven<3>{bad}, InvalidParameter);
  bad = p;
  bad.layer.N = 1000000;
  CHECK_THROWS_AS(EventDriven<3>{bad}, InvalidParameter);
  bad = p;
  bad.sample_interval = -1.0;
  CHECK_THROWS_AS(EventDriven<3>{bad}, InvalidParameter);
  // Periodic box needs zero gravity.
  Params<3, restitution::Elastic> q;
  q.layer = Layer<3>::with_particles({10.0, 10.0}, 10.0, 100);
  CHECK_THROWS_AS((EventDriven<3, restitution::Elastic, queue::Calendar, walls::Periodic>{q}),
                  InvalidParameter);
  q.gravity = 0.0;
  CHECK_NOTHROW((EventDriven<3, restitution::Elastic, queue::Calendar, walls::Periodic>{q}));
  // Restoring with the wrong particle count.
  State<3> s;
  s.particles.resize(5);
  CHECK_THROWS_AS((EventDriven<3>{p, s}), InvalidParameter);
}

// The whole scan (cells or lists, periodic images, the batched pair evaluation, the
// candidate lists, stale events) against brute force: before each pair collision of an
// elastic gas, the earliest contact over every pair and every periodic image is computed
// from the particles' current states with the pair_time() kernel; the simulator's next
// collision must come at that time (to round-off) and change exactly that pair's velocities.
// Two geometries: a periodic box without gravity, and a layer in gravity between a plate at
// rest and a ceiling (vertical axis not periodic; gravity cancels in the relative motion, so
// pair_time() stays exact; a check is skipped when a wall collision comes first).
namespace {
template <int d, class Neighbours, class Walls = walls::Periodic>
void check_against_all_pairs(double nu, int N, int collisions) {
  using Sim = EventDriven<d, restitution::Elastic, queue::Calendar, Walls, Neighbours>;
  constexpr bool periodic = Walls::periodic_vertical;
  const double L = std::pow(N * DimTraits<d>::particle_volume() / nu, 1.0 / d);
  typename Sim::params_type p;
  p.layer = box_layer<d>(L, periodic ? L : 4.0 * L, N);
  if (periodic) p.gravity = 0.0;
  p.seed = 11;
  Sim sim(p);
  sim.run_collisions(static_cast<std::uint64_t>(5 * N));  // melt the lattice
  constexpr int images = d == 1 ? 3 : (d == 2 ? 9 : 27);
  int checked = 0, walls_first = 0, wrong_time = 0, wrong_pair = 0, ties = 0;
  double worst = 0.0;
  for (int c = 0; c < collisions; ++c) {
    const auto before = sim.particles_now();
    const double t0 = sim.time();
    double best = never, second = never;
    int bi = -1, bj = -1;
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j) {
        const Vec<d> dv = before[i].v - before[j].v;
        for (int img = 0; img < images; ++img) {
          if (!periodic && img / (images / 3) != 1) continue;  // no vertical images
          Vec<d> dr = before[i].r - before[j].r;
          for (int a = 0, k = img; a < d; ++a, k /= 3) dr[a] += L * (k % 3 - 1);
          const double tau = pair_time<d>(dr, dv, 1.0);
          if (tau < best) {
            second = best;
            best = tau;
            bi = i;
            bj = j;
          } else if (tau < second) {
            second = tau;
          }
        }
      }
    REQUIRE(best < never);
    const auto pairs = sim.counters().pair;
    const auto wall = sim.counters().plate + sim.counters().ceiling;
    const auto idle = sim.counters().not_approaching;
    while (sim.counters().pair == pairs && sim.counters().plate + sim.counters().ceiling == wall)
      REQUIRE(sim.step());
    if (sim.counters().pair == pairs) {  // a wall collision changed a trajectory first
      ++walls_first;
      continue;
    }
    if (sim.counters().not_approaching != idle) continue;
    ++checked;
    const double err = std::abs(sim.time() - (t0 + best)) / std::max(1.0, t0 + best);
    worst = std::max(worst, err);
    if (err > 1e-12) ++wrong_time;
    if (second - best < 1e-9) {  // nearly simultaneous: either may come first
      ++ties;
      continue;
    }
    // velocities compared at the collision time (in gravity every v_z changes in flight, so
    // an untouched particle's v_z agrees to round-off; without gravity exactly)
    const auto after = sim.particles_now();
    const double drop = p.gravity * (sim.time() - t0);
    const double unchanged = periodic ? 0.0 : 1e-9;
    int changed = 0;
    bool right = true;
    for (int i = 0; i < N; ++i) {
      Vec<d> v = before[i].v;
      v[d - 1] -= drop;
      if ((after[i].v - v).template lpNorm<Eigen::Infinity>() <= unchanged) continue;
      ++changed;
      right = right && (i == bi || i == bj);
    }
    if (!(right && changed == 2)) ++wrong_pair;
  }
  MESSAGE("d = " << d << ", " << (std::is_same_v<Neighbours, neighbours::Shell> ? "lists" : "cells") << ", " << N
                 << " particles, nu = " << nu << ": " << checked
                 << " collisions checked (" << walls_first << " times a wall collision came"
                 << " first), worst relative time error " << worst << ", " << ties
                 << " near-ties");
  CHECK(checked + walls_first == collisions);
  // (in the layer a wall collision may come first: about one in ten)
  CHECK(checked > collisions * (periodic ? 9 : 5) / 10);
  CHECK(wrong_time == 0);
  CHECK(wrong_pair == 0);
  CHECK(check_configuration(sim).ok(1e-9));
}

// The gas of the four cases below: 60 rods at ν = 0.5, 120 disks or spheres at ν = 0.3.
// (One test case per policy and geometry, so that a failed REQUIRE in one skips no other.)
template <int d, class Neighbours, class Walls>
void check_against_all_pairs_600() {
  const double nu = d == 1 ? 0.5 : 0.3;
  const int N = d == 1 ? 60 : 120;
  check_against_all_pairs<d, Neighbours, Walls>(nu, N, 600);
}
}  // namespace

// (With cells the boxes are 119, 17 and 5 cells wide in 1-, 2- and 3-D, so scans run both
// with image shifts, next to a periodic face, and without, in the interior; the lists use
// the minimum image.)
TEST_CASE_TEMPLATE("every pair collision is the earliest contact over all pairs and images (periodic box, cells)",
                   D, SHAKEN_ALL_DIMS) {
  check_against_all_pairs_600<D::value, neighbours::Cells, walls::Periodic>();
}
TEST_CASE_TEMPLATE("every pair collision is the earliest contact over all pairs and images (periodic box, lists)",
                   D, SHAKEN_ALL_DIMS) {
  check_against_all_pairs_600<D::value, neighbours::Shell, walls::Periodic>();
}
TEST_CASE_TEMPLATE("every pair collision is the earliest contact over all pairs (plate and ceiling, cells)",
                   D, SHAKEN_ALL_DIMS) {
  check_against_all_pairs_600<D::value, neighbours::Cells, walls::PlateCeiling>();
}
TEST_CASE_TEMPLATE("every pair collision is the earliest contact over all pairs (plate and ceiling, lists)",
                   D, SHAKEN_ALL_DIMS) {
  check_against_all_pairs_600<D::value, neighbours::Shell, walls::PlateCeiling>();
}
