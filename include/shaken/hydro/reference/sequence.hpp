#pragma once
// Scheme R's step (reference/engine.hpp), physics.md §4.2-§4.5 in [RC]'s order: the
// smoothing, the T clip, the mass renormalisation, the boundary conditions, pass A and the
// §4.3 step, pass B, the emergency smoothing, the density floor; with the momentum budget
// booked stage by stage when ReferenceControls::momentum_budget asks for it, and the ghost
// columns exchanged where a decomposed run needs them (reference/decomposition.hpp).

#include "shaken/hydro/reference/engine.hpp"

namespace shaken::hydro::detail {

#define SHAKEN_REF_TEMPLATE template <int D, class Model, simd::Lanes Width>
#define SHAKEN_REF ReferenceEngine<D, Model, Width>

SHAKEN_REF_TEMPLATE
template <class Gravity>
double SHAKEN_REF::step(double t_stop, const Gravity& gravity) {
  const double geff = gravity(st_.time);
  const auto& rc = prm_.reference;
  // the momentum budget (a diagnostic): P before and after each stage
  const bool budget = rc.momentum_budget;
  MomentumBudget& mb = diag_.momentum;
  double P = budget ? momentum(st_.fields) : 0.0;
  const auto book = [&](double& entry, const std::array<Array, nf>& f) {
    const double Pn = momentum(f);
    entry += Pn - P;
    P = Pn;
  };
  // 1. low-density smoothing of u and T (the ghost columns of the state first)
  halo({Fi::n, Fi::T}, {}, 1);
  if (rc.smoothing) smooth_low_density();
  // 2. temperature positivity (the smoothing has counted T < 0 per column)
  const bool negative = clip_temperature(rc.smoothing);
  if (budget) {
    const double w = smoothing_to_walls();  // what the flux form gave the walls, booked apart
    mb.smoothing_walls -= w;
    P -= w;
    book(mb.smoothing, st_.fields);
  }
  // 3. mass renormalisation
  if (rc.renormalise_mass) renormalise_mass(false);
  // 4. boundary conditions
  apply_bc();
  if (budget) book(mb.renormalisation, st_.fields);
  // 5. closures, fluxes (pass A) and the time step; pass B reads pass A's arrays and n
  //    in the ghost columns
  halo({Fi::u0, Fi::T}, {}, 1);
  Reductions red = pass_a();
  check_finite(red);
  const auto [dt_used, land] = next_step(red, t_stop);
  halo({Fi::n, Fi::n}, {}, Exchange::max_depth);  // the horizontal dissipation's reach
  halo({0, -1}, pass_a_arrays(), 1);
  const double walls = accumulate_stress(dt_used);
  // tendencies and the Euler update (pass B); for the budget in three sweeps (the
  // dissipations read only the old state, so the result is the same)
  if (!budget) {
    pass_b(dt_used, geff, kAllParts);
  } else {
    const double weight = -dt_used * geff * column_mass();
    mb.walls += walls;
    mb.gravity += weight;
    mb.time += dt_used;
    pass_b(dt_used, geff, kNodes);
    P += walls + weight;  // so that `update` is what the update adds beyond them
    book(mb.update, next_);
    pass_b(dt_used, geff, kDensityDissipation);
    book(mb.density_dissipation, next_);
    pass_b(dt_used, geff, kOtherDissipation);
    book(mb.other_dissipation, next_);
  }
  // 6. emergency smoothing: smoothed old fields + unsmoothed tendencies
  if (negative) emergency_smoothing();
  if (budget) book(mb.emergency, next_);
  // 7. density floor, then the boundary conditions again so that the stored state
  //    satisfies them (output, diagnostics)
  for (int f = 0; f < nf; ++f) std::swap(st_.fields[f], next_[f]);
  apply_density_floor();
  apply_bc();
  if (budget) book(mb.floor, st_.fields);
  st_.time = land ? t_stop : st_.time + dt_used;
  ++st_.steps;
  return dt_used;
}

#undef SHAKEN_REF
#undef SHAKEN_REF_TEMPLATE

}  // namespace shaken::hydro::detail
