// Restored states are checked as strictly as new ones (docs/robustness.md, "Restored states
// trusted blindly"): a state with a NaN, an overlap, a clock of 1e300 or a particle below
// the plate is refused by the simulator's constructor, naming the value.
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <shaken/core/shaking.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE_TEMPLATE("a restored state is validated like a new one", D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  Params<d> p;
  std::array<double, d - 1> b{};
  b.fill(8.0);
  p.layer = Layer<d>::from_poured_depth(b, 60.0, 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 28.3, 4.3).plate();
  p.sync_every_cycles = 1;
  EventDriven<d> sim(p);
  sim.run_cycles(3);  // ends on a synchronisation: a checkpointable state
  const State<d> good = sim.state();
  CHECK_NOTHROW(EventDriven<d>(p, good));
  REQUIRE(good.particles.size() >= 2);

  auto refused = [&](auto&& mutate, const char* name) {
    State<d> s = good;
    mutate(s);
    CHECK_THROWS_WITH_AS(EventDriven<d>(p, s), doctest::Contains(name), InvalidParameter);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  refused([&](State<d>& s) { s.particles[1].r[0] = nan; }, "state.particles[1].r");
  refused([&](State<d>& s) { s.particles[0].v[d - 1] = nan; }, "state.particles[0].v");
  refused([&](State<d>& s) { s.particles[0].v[0] = 1e160; }, "state.particles[0].v²");
  refused([&](State<d>& s) { s.time = 1e300; }, "state.time");
  refused([&](State<d>& s) { s.particles[0].t = s.time + 1.0; }, "state.particles[0].t");
  refused([&](State<d>& s) { s.particles[1].r = s.particles[0].r; }, "overlap");
  refused([&](State<d>& s) { s.particles[0].r[d - 1] = -2.0; }, "below the plate");
  refused([&](State<d>& s) { s.particles[0].r[d - 1] = 59.9; }, "above the ceiling");
  if constexpr (d > 1) refused([&](State<d>& s) { s.particles[0].r[0] = 1e6; }, "advanced to");
  refused([&](State<d>& s) { s.next_sample = std::numeric_limits<std::int64_t>::min(); },
          "state.next_sample");
  refused([&](State<d>& s) { s.next_cycle = 0; }, "state.next_cycle");
  refused([&](State<d>& s) { s.initial_energy = nan; }, "state.initial_energy");
}

TEST_CASE_TEMPLATE("the configuration check finds the worst overlap a brute-force scan finds", D,
                   SHAKEN_ALL_DIMS) {
  // random points (overlapping freely) in boxes with short and long periodic axes, walled
  // and fully periodic; overlaps (distance < σ) must match the O(N²) minimum-image scan
  constexpr int d = D::value;
  std::mt19937_64 rng(7);
  for (double L : {1.5, 2.5, 7.0}) {
    for (bool periodic : {false, true}) {
      std::array<double, d - 1> b{};
      b.fill(L);
      const auto layer = Layer<d>::with_particles(b, 9.0, 40);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      std::vector<ParticleState<d>> ps(40);
      for (auto& q : ps) {
        for (int a = 0; a < d - 1; ++a) q.r[a] = L * u(rng);
        q.r[d - 1] = periodic ? 9.0 * u(rng) : 0.5 + 8.0 * u(rng);
      }
      double brute = -1e300;
      for (std::size_t i = 0; i < ps.size(); ++i)
        for (std::size_t j = i + 1; j < ps.size(); ++j) {
          double s = 0.0;
          for (int a = 0; a < d; ++a) {
            double x = ps[i].r[a] - ps[j].r[a];
            const double len = a < d - 1 ? L : 9.0;
            if (a < d - 1 || periodic) x -= len * std::nearbyint(x / len);
            s += x * x;
          }
          brute = std::max(brute, 1.0 - std::sqrt(s));
        }
      REQUIRE(brute > 0.0);  // the points do overlap
      const auto rep = check_configuration<d>(ps, 0.0, layer, Plate{}, 0.0, periodic);
      CAPTURE(L);
      CAPTURE(periodic);
      // the same worst pair, bit for bit: this target is compiled with -ffp-contract=off
      // (tests/md/CMakeLists.txt), so neither distance loop is contracted into FMAs
      CHECK(rep.max_overlap == brute);
    }
  }
}
