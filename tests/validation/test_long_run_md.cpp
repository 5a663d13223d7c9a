// Long-run integrity of the MD engine on the reference layer (N = 2311 spheres,
// 22 x 22 x 320, S = 8, Γ = 56.5, velocity-dependent e = 0.9) for at least 10^7 events:
// after every cycle the energy budget closes (E − E0 = plate work − dissipation) and,
// every 25 cycles and at the end, no pair overlaps by more than 1e-9σ and no particle is
// below the plate or above the ceiling.
#include <cmath>

#include <doctest/doctest.h>

#include "shaken/core/layer.hpp"
#include "shaken/core/shaking.hpp"
#include "shaken/md.hpp"

TEST_CASE("long run: MD reference layer, 1e7 events") {
  namespace md = shaken::md;
  using Sim = md::EventDriven<3>;
  const auto s = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  Sim::params_type p;
  p.layer = shaken::Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, 4.30);
  p.restitution = md::restitution::VelocityDependent{0.9, 1.0};
  p.plate = s.plate();
  p.seed = 7;
  p.sync_every_cycles = 1;
  Sim sim(p);
  REQUIRE(p.layer.N == 2311);
  std::size_t checked_budget = 0;
  double worst_budget = 0.0, worst_overlap = -1.0, worst_wall = -1.0;
  std::int64_t cycle = 0;
  while (sim.counters().events() < 10'000'000) {
    sim.run_until(static_cast<double>(++cycle) * sim.period());
    for (; checked_budget < sim.budget().size(); ++checked_budget) {
      const auto& b = sim.budget()[checked_budget];
      // Closure relative to the energy that has flowed through the system so far.
      const double scale = std::max({1.0, std::abs(b.plate_work), std::abs(b.dissipated)});
      worst_budget = std::max(worst_budget,
                              std::abs(b.energy - sim.initial_energy() - b.plate_work + b.dissipated) / scale);
    }
    if (cycle % 25 == 0 || sim.counters().events() >= 10'000'000) {
      const auto rep = md::check_configuration<3>(sim.particles(), sim.time(), p.layer, sim.plate(),
                                                  sim.gravity(), false);
      worst_overlap = std::max(worst_overlap, rep.max_overlap);
      worst_wall = std::max({worst_wall, rep.max_below_plate, rep.max_above_ceiling});
    }
  }
  MESSAGE("MD long run: " << sim.counters().events() << " events, " << sim.counters().collisions()
                          << " collisions in " << cycle << " cycles; worst budget residual " << worst_budget
                          << ", worst overlap " << worst_overlap << " sigma, worst wall violation "
                          << worst_wall << " sigma");
  CHECK(sim.counters().events() >= 10'000'000);
  CHECK(checked_budget == static_cast<std::size_t>(cycle));
  CHECK(worst_budget < 1e-9);
  CHECK(worst_overlap <= 1e-9);
  CHECK(worst_wall <= 1e-9);
  CHECK(sim.counters().same_time == 0);  // no inelastic collapse
}
