// Homogeneous cooling (Haff's law, physics.md §6.6): T(t) = T0 / (1 + c √T0 t / 2)^2.
#include <cmath>
#include <vector>
#include <numbers>

#include <shaken/md/check.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

namespace {
// c = ζ/√T = [2π^{(d-1)/2}/(d Γ(d/2))] (1-e²) n σ^{d-1} χ   (physics.md §3.7)
double haff_c(int d, double e, double n, double chi) {
  return 2.0 * std::pow(std::numbers::pi, (d - 1) / 2.0) / (d * std::tgamma(d / 2.0)) *
         (1 - e * e) * n * chi;
}

// Mean of T(t)/T_Haff(t) over `runs` independent seeds at 100 times up to the time at
// which Haff's law reaches T_stop T0; returns the worst relative deviation of that mean.
template <int D>
double worst_haff_error(int N, double nu, double e, double chi, double T_stop, double expect_c,
                        int runs = 1) {
  using Sim = EventDriven<D, restitution::Constant, queue::Calendar, walls::Periodic>;
  const int points = 100;
  std::vector<double> ratio(points, 0.0);
  for (int r = 0; r < runs; ++r) {
    typename Sim::params_type p;
    const double L = std::pow(N * DimTraits<D>::particle_volume() / nu, 1.0 / D);
    std::array<double, D - 1> b{};
    b.fill(L);
    p.layer = Layer<D>::with_particles(b, L, N);
    p.gravity = 0.0;
    p.restitution = {1.0};
    p.seed = 99 + 1000 * r;
    Sim sim(p);
    if (D > 1) sim.run_collisions(static_cast<std::uint64_t>(20) * N);  // equilibrate elastically
    sim.restitution().e = e;
    const double n = N / std::pow(L, D);
    const double c = haff_c(D, e, n, chi);
    CHECK(c == doctest::Approx(expect_c).epsilon(1e-4).scale(0.0));
    const double T0 = sim.temperature(), t0 = sim.time();
    const double t_end = (1.0 / std::sqrt(T_stop) - 1.0) * 2.0 / (c * std::sqrt(T0));
    for (int k = 1; k <= points; ++k) {
      const double t = t_end * k / points;
      sim.run_until(t0 + t);
      const double haff = T0 / std::pow(1.0 + 0.5 * c * std::sqrt(T0) * t, 2);
      ratio[k - 1] += sim.temperature() / haff / runs;
    }
    CHECK(check_configuration(sim).ok(1e-9));
  }
  double worst = 0.0;
  for (double q : ratio) worst = std::max(worst, std::abs(q - 1.0));
  return worst;
}
}  // namespace

TEST_CASE("Haff's law, 3-D, nu = 0.1, e = 0.95: within 3 % down to T0/4") {
  const double nu = 0.1, chi = (1 - nu / 2) / std::pow(1 - nu, 3);
  const double w = worst_haff_error<3>(1000, nu, 0.95, chi, 0.25, 0.057348);
  MESSAGE("3-D worst relative deviation from Haff: " << w);
  CHECK(w < 0.03);
}

TEST_CASE("Haff's law, 2-D, phi = 0.3, e = 0.95: L = 26, mean of 8 runs within 3 % down to T0/4") {
  const double phi = 0.3, chi = (1 - 7 * phi / 16) / std::pow(1 - phi, 2);
  const double w = worst_haff_error<2>(256, phi, 0.95, chi, 0.25, 0.117033, 8);
  MESSAGE("2-D worst relative deviation from Haff: " << w);
  CHECK(w < 0.03);
}

TEST_CASE("Haff's law, 1-D, nu = 0.1, e = 0.99: early decay within 5 %") {
  const double nu = 0.1, chi = 1 / (1 - nu);
  const double w = worst_haff_error<1>(2000, nu, 0.99, chi, 0.8, haff_c(1, 0.99, nu, chi));
  MESSAGE("1-D worst relative deviation from Haff: " << w);
  CHECK(w < 0.05);
  CHECK(haff_c(1, 0.9, nu, chi) == doctest::Approx(0.023821).epsilon(1e-4).scale(0.0));
}
