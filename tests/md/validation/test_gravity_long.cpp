// MD in gravity (physics.md §6.4, §6.7): energy conservation over 1e6 collisions, force on
// the plate = weight (static and oscillating plate), hydrostatic (barometric) profile.
#include <cmath>

#include <shaken/core/shaking.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/sample.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE("elastic gas in gravity, static plate: energy conserved to 1e-9 over 1e6 collisions") {
  Params<3, restitution::Elastic> p;
  p.layer = Layer<3>::from_poured_depth({10.0, 10.0}, 80.0, 3.0);
  p.temperature = 3.0;
  EventDriven<3, restitution::Elastic> sim(p);
  const double e0 = sim.energy();
  sim.run_collisions(1000000);
  const double rel = std::abs(sim.energy() - e0) / e0;
  MESSAGE("relative energy drift after 1e6 collisions: " << rel);
  CHECK(rel < 1e-9);
  CHECK(check_configuration(sim).ok(1e-9));
}

TEST_CASE("static plate: time-averaged force on the plate equals the weight within 1 %") {
  Params<3, restitution::Elastic> p;
  p.layer = Layer<3>::with_particles({10.0, 10.0}, 80.0, 300);
  p.temperature = 2.0;
  EventDriven<3, restitution::Elastic> sim(p);
  sim.run_until(20.0);
  const auto d0 = sim.diagnostics();
  const double t0 = sim.time();
  sim.run_until(t0 + 300.0);
  const auto& d = sim.diagnostics();
  const double F = ((d.plate_impulse - d0.plate_impulse) - (d.ceiling_impulse - d0.ceiling_impulse)) /
                   (sim.time() - t0);
  MESSAGE("static plate: F / (N m g) = " << F / 300.0);
  CHECK(F / 300.0 == doctest::Approx(1.0).epsilon(0.01).scale(0.0));
}

TEST_CASE("oscillating plate, inelastic layer: cycle-averaged plate force = weight within 1 %") {
  Params<3> p;  // velocity-dependent e = 0.9
  p.layer = Layer<3>::from_poured_depth({10.0, 10.0}, 320.0, 4.3);
  p.plate = Shaking::from_S_Gamma(8.0, 28.3, 4.3).plate();
  p.sync_every_cycles = 25;
  EventDriven<3> sim(p);
  sim.run_cycles(50);
  const auto d0 = sim.diagnostics();
  const double t0 = sim.time();
  sim.run_cycles(100);
  const auto& d = sim.diagnostics();
  const double N = static_cast<double>(p.layer.N);
  const double F = ((d.plate_impulse - d0.plate_impulse) - (d.ceiling_impulse - d0.ceiling_impulse)) /
                   (sim.time() - t0);
  MESSAGE("oscillating plate (N = " << N << ", Gamma = 28.3): F / (N m g) = " << F / N);
  CHECK(F / N == doctest::Approx(1.0).epsilon(0.01).scale(0.0));
  CHECK(check_configuration(sim).ok(1e-9));
  CHECK(sim.counters().same_time == 0);
}

TEST_CASE("barometric profile: p_zz(z) = weight above z with p = n T Z_CS(n)") {
  // Elastic spheres above a static plate in equilibrium: uniform T, and the local
  // pressure n T Z_CS(ν) equals g times the number of particles per area above z
  // (the integrated hydrostatic equation T d(n Z)/dz = -n g).
  Params<3, restitution::Elastic> p;
  // N = 600 in 20 x 20: the microcanonical (fixed-E) correction to the local T, of order
  // g (z - z_cm) / (N T), is below 1 % at the top of the checked range.
  p.layer = Layer<3>::with_particles({20.0, 20.0}, 80.0, 600);
  p.temperature = 5.0;
  // 12 000 samples over 6 000 time units: at the top of the checked range (n ≈ 0.02, four
  // particles per bin and sample, correlated over a few time units) the statistical error
  // of n T Z / (weight above) is ≈ 0.6 %. With 3 000 samples it was ≈ 1.2-2 %, and the 3 %
  // check failed there by chance once the trajectory stopped depending on sampling (worst
  // deviations over seeds 1-8: 1.2-3.5 % with 3 000 samples, 0.8-1.5 % with 12 000; the
  // mean deviation -0.1 to -0.6 % either way: no bias).
  p.sample_start = 50.0;
  p.sample_interval = 0.5;
  p.sample_count = 12000;
  EventDriven<3, restitution::Elastic> sim(p);
  PooledPhaseProfiles<3> acc(p.layer, 0.5, 1);
  double Tsum = 0.0;
  int snaps = 0;
  sim.add_observer([&](const Snapshot<3>& s) {
    acc.add(s.particles, 0);
    double k = 0.0;
    for (const auto& q : s.particles) k += q.v.squaredNorm();
    Tsum += k / (3.0 * 600.0);
    ++snaps;
  });
  sim.run_until(50.0 + 0.5 * 12000);
  REQUIRE(snaps == 12000);
  const double T = Tsum / snaps;
  const auto prof = acc.total();
  const double C = 400.0, dz = 0.5;
  const std::size_t nb = prof.n.size();
  std::vector<double> above(nb, 0.0);  // particles per area with centre above bin centre
  double run = 0.0;
  for (std::size_t k = nb; k-- > 0;) {
    above[k] = run + 0.5 * prof.n[k] * dz;
    run += prof.n[k] * dz;
  }
  CHECK(run * C == doctest::Approx(600.0).epsilon(1e-12).scale(0.0));
  const double n0 = *std::max_element(prof.n.begin(), prof.n.begin() + 6);
  int checked = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < nb; ++k) {
    if (prof.z(k) < 1.5 || prof.n[k] < 0.05 * n0) continue;
    const double nu = DimTraits<3>::particle_volume() * prof.n[k];
    const double Z = (1 + nu + nu * nu - nu * nu * nu) / std::pow(1 - nu, 3);
    const double lhs = prof.n[k] * T * Z, rhs = 1.0 * above[k];
    worst = std::max(worst, std::abs(lhs / rhs - 1.0));
    INFO("z = " << prof.z(k) << ", n = " << prof.n[k] << ", T_z = " << prof.axes[2].T[k] << ", T = " << prof.T[k]);
    CHECK(lhs == doctest::Approx(rhs).epsilon(0.03).scale(0.0));
    // Uniform temperature.
    CHECK(prof.T[k] == doctest::Approx(T).epsilon(0.03).scale(0.0));
    ++checked;
  }
  MESSAGE("barometric: T = " << T << ", bins checked " << checked << ", worst deviation " << worst);
  CHECK(checked > 15);
}
