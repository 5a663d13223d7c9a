// A downstream project: finds shaken (find_package or add_subdirectory), computes a layer
// with the library's own types, and composes the MD simulator with a walls policy and a
// restitution law of its own (lid.hpp), then checks physics that must hold exactly:
//   A  elastic particles, static plate, elastic lid: Σ(½v² + g z) is conserved;
//   B  elastic particles, static plate, lid with ε = 1/2: the energy lost equals the
//      dissipation the simulator booked at the walls, all of it at the lid (it is > 0 only
//      if the lid's own law is used), and the momentum balance holds;
//   C  dissipative particles on the shaken plate under the lid: the momentum balance
//      ΔP_z = J_plate − J_lid − N g T, so the time-averaged plate force minus the lid's
//      equals the weight N g to within (max|v_z(0)| + max|v_z(T)|) / (g T).
// "Exactly" is to round-off: relative 1e-9 is 10^7 ε, far above the ~10^5 events' sum of
// round-off and far below any error of the physics (order 1).
// The success line is printed only if every check passed (the ctest regex looks for it).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/simulator.hpp>
#include <shaken/shaken.hpp>

#include "lid.hpp"

namespace md = shaken::md;
using consumer::FixedLaw;
using consumer::Lid;

namespace {

int failures = 0;
void check(bool ok, const char* what, double value, double bound) {
  std::printf("  %-58s %.3e (bound %.3e) %s\n", what, value, bound, ok ? "ok" : "FAILED");
  if (!ok) ++failures;
}

template <class Sim>
typename Sim::params_type layer_params(double amplitude, double omega) {
  typename Sim::params_type p;
  p.layer = shaken::Layer<3>::from_poured_depth({8.0, 8.0}, 10.0, 2.0);
  p.plate = shaken::Plate{amplitude, omega};
  p.temperature = 2.0;
  p.seed = 5;
  return p;
}
template <class Sim>
double max_abs_vz(const Sim& sim) {
  double m = 0.0;
  for (const auto& q : sim.particles_now()) m = std::max(m, std::abs(q.v[2]));
  return m;
}
template <class Sim>
double highest_top(const Sim& sim) {
  double m = -1e300;
  for (const auto& q : sim.particles_now()) m = std::max(m, q.r[2] + 0.5);
  return m;
}
/// |ΔP_z − (J_plate − J_lid − N g T)| relative to the impulses' scale.
template <class Sim>
double momentum_residual(const Sim& sim, double p0, double t0) {
  const auto& d = sim.diagnostics();
  const double weight = static_cast<double>(sim.size()) * sim.gravity() * (sim.time() - t0);
  const double dp = sim.momentum()[2] - p0;
  return std::abs(dp - (d.plate_impulse - d.ceiling_impulse - weight)) /
         (d.plate_impulse + d.ceiling_impulse + weight);
}

void elastic_lid() {
  using L = Lid<6.0, FixedLaw{1.0}>;
  using Sim = md::EventDriven<3, md::restitution::Elastic, md::queue::Calendar, L>;
  Sim sim(layer_params<Sim>(0.0, 0.0));
  const double e0 = sim.energy();
  sim.run_until(200.0);
  std::printf("A: N = %zu, %llu events, %llu lid hits\n", sim.size(),
              static_cast<unsigned long long>(sim.counters().events()),
              static_cast<unsigned long long>(sim.counters().ceiling));
  check(sim.counters().ceiling > 0, "lid hits (must be > 0)", double(sim.counters().ceiling), 1.0);
  check(std::abs(sim.energy() - e0) <= 1e-9 * e0, "|E(T) - E(0)| / E(0)",
        std::abs(sim.energy() - e0) / e0, 1e-9);
  check(highest_top(sim) <= L::height + 1e-9, "highest particle top - lid", highest_top(sim) - L::height, 1e-9);
}

void dissipative_lid() {
  using L = Lid<6.0, FixedLaw{0.5}>;
  using Sim = md::EventDriven<3, md::restitution::Elastic, md::queue::BinaryHeap, L,
                              md::neighbours::Shell>;
  Sim sim(layer_params<Sim>(0.0, 0.0));
  const double e0 = sim.energy(), p0 = sim.momentum()[2];
  sim.run_until(100.0);
  const auto& d = sim.diagnostics();
  std::printf("B: %llu lid hits, energy lost %.6g\n",
              static_cast<unsigned long long>(sim.counters().ceiling), e0 - sim.energy());
  check(d.dissipated_wall > 0.01 * e0, "lid dissipation / E(0) (must be > 0.01)", d.dissipated_wall / e0, 0.01);
  check(d.dissipated_pair == 0.0, "pair dissipation (elastic particles)", d.dissipated_pair, 0.0);
  const double gap = std::abs((e0 - sim.energy()) - d.dissipated_wall) / e0;
  check(gap <= 1e-9, "|E(0) - E(T) - dissipated| / E(0)", gap, 1e-9);
  check(momentum_residual(sim, p0, 0.0) <= 1e-9, "momentum balance residual", momentum_residual(sim, p0, 0.0), 1e-9);
}

void shaken_layer_under_lid() {
  using L = Lid<8.0, FixedLaw{0.5}>;
  using Sim = md::EventDriven<3, md::restitution::VelocityDependent, md::queue::Calendar, L>;
  auto p = layer_params<Sim>(0.25, 4.0);  // Γ = A ω² / g = 4
  p.restitution = md::restitution::VelocityDependent{0.9, 1.0};
  Sim sim(p);
  sim.run_until(50.0);  // transient
  const double t0 = sim.time(), v0 = max_abs_vz(sim);
  const auto d0 = sim.diagnostics();
  sim.run_until(t0 + 400.0);
  const auto& d = sim.diagnostics();
  const double T = sim.time() - t0, N = static_cast<double>(sim.size()), g = sim.gravity();
  const double force = (d.plate_impulse - d0.plate_impulse - (d.ceiling_impulse - d0.ceiling_impulse)) / T;
  const double bound = (v0 + max_abs_vz(sim)) / (g * T);
  std::printf("C: %llu plate and %llu lid hits; <F_plate - F_lid> / (N g) = %.6f\n",
              static_cast<unsigned long long>(sim.counters().plate),
              static_cast<unsigned long long>(sim.counters().ceiling), force / (N * g));
  check(sim.counters().ceiling > 0, "lid hits (must be > 0)", double(sim.counters().ceiling), 1.0);
  check(std::abs(force / (N * g) - 1.0) <= bound, "|<F> / (N g) - 1|", std::abs(force / (N * g) - 1.0), bound);
  check(highest_top(sim) <= L::height + 1e-9, "highest particle top - lid", highest_top(sim) - L::height, 1e-9);
}

/// A layer whose poured lattice does not fit under the lid is refused (the walls policy's
/// top(), not layer.height, bounds it), naming the count.
void layer_too_deep_for_the_lid() {
  using L = Lid<6.0, FixedLaw{1.0}>;
  using Sim = md::EventDriven<3, md::restitution::Elastic, md::queue::Calendar, L>;
  auto p = layer_params<Sim>(0.0, 0.0);
  p.layer = shaken::Layer<3>::from_poured_depth({8.0, 8.0}, 10.0, 6.0);  // fits below 10, not 6
  bool refused = false;
  try {
    Sim sim(p);
  } catch (const shaken::InvalidParameter& e) {
    refused = e.name() == "N";
  }
  // the same layer under the library's ceiling at layer.height = 10 is poured
  bool fits_below_ceiling = true;
  try {
    md::EventDriven<3, md::restitution::Elastic, md::queue::Calendar> under_ceiling(p);
  } catch (const shaken::InvalidParameter&) {
    fits_below_ceiling = false;
  }
  check(refused && fits_below_ceiling, "a lattice above the lid refused, below the ceiling not",
        refused && fits_below_ceiling ? 1.0 : 0.0, 1.0);
}

}  // namespace

int main() {
  const auto layer = shaken::Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, 4.30);
  const auto s = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  elastic_lid();
  dissipative_lid();
  shaken_layer_under_lid();
  layer_too_deep_for_the_lid();
  if (layer.N != 2311) ++failures;
  if (failures > 0) {
    std::printf("consumer: FAILED (%d checks)\n", failures);
    return 1;
  }
  std::printf("consumer: N = %lld via %s (f* = %.4f, shaken %s); own walls and restitution: all checks passed\n",
              static_cast<long long>(layer.N), CONSUME_VIA, s.fstar, shaken::version_string);
  return 0;
}
