// Fast checks in gravity: energy budget per cycle, elastic energy conservation, momentum in
// a periodic box, configuration validity after the run.
#include <cmath>

#include <shaken/core/shaking.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE_TEMPLATE("energy budget: E(t) - E(0) = plate work - dissipation at every cycle", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  Params<d> p;
  std::array<double, d - 1> b{};
  b.fill(10.0);
  p.layer = Layer<d>::from_poured_depth(b, 100.0, 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 28.3, 4.3).plate();
  EventDriven<d> sim(p);
  sim.run_cycles(20);
  REQUIRE(sim.budget().size() == 20);
  const double e0 = sim.initial_energy();
  double worst = 0.0;
  for (const auto& c : sim.budget()) {
    const double lhs = c.energy - e0, rhs = c.plate_work - c.dissipated;
    worst = std::max(worst, std::abs(lhs - rhs) / (std::abs(c.plate_work) + std::abs(e0)));
  }
  CHECK(worst < 1e-10);
  CHECK(sim.diagnostics().plate_work > 0.0);
  CHECK(check_configuration(sim).ok(1e-9));
  CHECK(sim.counters().same_time == 0);
}

TEST_CASE_TEMPLATE("elastic gas in gravity on a static plate conserves energy (1e5 collisions)",
                   D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  Params<d, restitution::Elastic> p;
  std::array<double, d - 1> b{};
  b.fill(10.0);
  p.layer = Layer<d>::from_poured_depth(b, 60.0, 2.0);
  p.temperature = 2.0;
  EventDriven<d, restitution::Elastic> sim(p);
  const double e0 = sim.energy();
  sim.run_collisions(100000);
  CHECK(std::abs(sim.energy() - e0) / e0 < 1e-10);
  CHECK(check_configuration(sim).ok(1e-9));
}

TEST_CASE_TEMPLATE("periodic elastic box: momentum and energy to round-off", D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  using Sim = EventDriven<d, restitution::Elastic, queue::Calendar, walls::Periodic>;
  typename Sim::params_type p;
  const int N = d == 1 ? 200 : (d == 2 ? 400 : 500);
  const double nu = 0.3;
  const double L = std::pow(N * DimTraits<d>::particle_volume() / nu, 1.0 / d);
  std::array<double, d - 1> b{};
  b.fill(L);
  p.layer = Layer<d>::with_particles(b, L, N);
  p.gravity = 0.0;
  Sim sim(p);
  const double e0 = sim.energy();
  sim.run_collisions(100000);
  CHECK(sim.momentum().norm() < 1e-11);
  CHECK(std::abs(sim.energy() - e0) / e0 < 1e-11);
  CHECK(check_configuration(sim).ok(1e-9));
}
