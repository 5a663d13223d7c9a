// Long-run integrity of the continuum solver on the longest case of the study: the
// reference column (scheme R), S = 50, Γ = 2.84, for its full 250 cycles (3911 time
// units). Every cycle: all fields finite, T >= 0, n >= the density floor, and the column
// mass held at M. Scheme R's continuity equation is not conservative; the renormalisation
// of physics.md §4.4 restores M before every step, so the mass seen between steps differs
// from M by one step's drift. §6.11 bounds the renormalised mass (1e-6, exact here by
// construction); what can fail is the drift itself, and a run that is going unstable shows
// it first (the solver aborts when the mass leaves [M/2, 2M]). Criterion: the mass at every
// cycle boundary stays within 1e-4 M (measured on this case: 1.3e-6 M).
//
// S = 8, Γ = 2.84 with the column mass and the output times of `shake` (M = N/(L_x L_y) =
// 4.774793, 8 outputs per cycle) is the case that faulted at cycle 120 before the
// fourth-difference density dissipation (docs/hydro.md, "The odd-even (2Δz) mode"): the
// 2Δz ripple of n ran away and the mass left [M/2, 2M]. With it: no fault and 1 emergency
// smoothing in 250 cycles (≈ 1.3 per cycle before). Bound: fewer than one negative-T step
// per 10 cycles (measured with scheme R's default, the wall closure and the switched T
// dissipation: S = 8: 0; S = 50: 4; in [RC]'s form 1 and 15, the closure alone 255 at S = 50).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <doctest/doctest.h>

#include "shaken/hydro.hpp"

namespace {
void long_run(double S, double Gamma, double M, int outputs_per_cycle) {
  namespace hy = shaken::hydro;
  auto p = hy::reference_params<1>(S, Gamma);
  p.column_mass = M;
  hy::ReferenceColumn col(p);
  const double f = p.shaking->frequency;
  double worst_mass = 0.0, min_T = 1e300, min_n = 1e300;
  bool finite = true;
  const int cycles = 250;
  for (int j = 0; j <= cycles * outputs_per_cycle; ++j) {
    col.advance_to(static_cast<double>(j) / outputs_per_cycle / f);
    if (j == 0 || j % outputs_per_cycle != 0) continue;
    worst_mass = std::max(worst_mass, std::abs(col.column_mass() - M) / M);
    const auto h = col.profile();
    for (std::size_t k = 0; k < h.n.size(); ++k) {
      finite = finite && std::isfinite(h.n[k]) && std::isfinite(h.T[k]) && std::isfinite(h.uz[k]);
      min_T = std::min(min_T, h.T[k]);
      min_n = std::min(min_n, h.n[k]);
    }
  }
  const auto& d = col.diagnostics();
  MESSAGE("continuum long run S = " << S << ", Gamma = " << Gamma << ": " << col.steps()
                                     << " steps, worst mass error " << worst_mass << ", min T "
                                     << min_T << ", min n " << min_n << ", negative-T steps "
                                     << d.negative_T.count);
  CHECK(finite);
  CHECK(worst_mass < 1e-4);
  CHECK(min_T >= 0.0);
  CHECK(min_n >= p.reference.density_floor * (1 - 1e-12));
  CHECK(d.non_finite.count == 0);
  CHECK(d.negative_T.count < static_cast<std::uint64_t>(cycles / 10));
}
}  // namespace

TEST_CASE("long run: continuum column S = 50, Gamma = 2.84, 250 cycles") {
  long_run(50.0, 2.84, 4.7748, 1);
}

TEST_CASE("long run: continuum column S = 8, Gamma = 2.84, 250 cycles, as shake runs it") {
  long_run(8.0, 2.84, 4.774793, 8);
}
