// Long-run integrity of the continuum solver on the longest case of the study: the
// reference column (scheme R), S = 50, Γ = 2.84, for its full 250 cycles (3911 time
// units). Every cycle: all fields finite, T >= 0, n >= the density floor, and the column
// mass held at M. Scheme R's continuity equation is not conservative; the renormalisation
// of physics.md §4.4 restores M before every step, so the mass seen between steps differs
// from M by one step's drift. §6.11 bounds the renormalised mass (1e-6, exact here by
// construction); what can fail is the drift itself, and a run that is going unstable shows
// it first (the solver aborts when the mass leaves [M/2, 2M]). Criterion: the mass at every
// cycle boundary stays within 1e-4 M (measured on this case: 1.3e-6 M).
#include <cmath>

#include <doctest/doctest.h>

#include "shaken/hydro.hpp"

TEST_CASE("long run: continuum column S = 50, Gamma = 2.84, 250 cycles") {
  namespace hy = shaken::hydro;
  auto p = hy::reference_params<1>(50.0, 2.84);
  hy::ReferenceColumn col(p);
  const double f = p.shaking->frequency, M = p.column_mass;
  double worst_mass = 0.0, min_T = 1e300, min_n = 1e300;
  bool finite = true;
  for (int c = 1; c <= 250; ++c) {
    col.advance_to(c / f);
    worst_mass = std::max(worst_mass, std::abs(col.column_mass() - M) / M);
    const auto h = col.profile();
    for (std::size_t k = 0; k < h.n.size(); ++k) {
      finite = finite && std::isfinite(h.n[k]) && std::isfinite(h.T[k]) && std::isfinite(h.uz[k]);
      min_T = std::min(min_T, h.T[k]);
      min_n = std::min(min_n, h.n[k]);
    }
  }
  MESSAGE("continuum long run: " << col.steps() << " steps, worst mass error " << worst_mass << ", min T "
                                 << min_T << ", min n " << min_n);
  CHECK(finite);
  CHECK(worst_mass < 1e-4);
  CHECK(min_T >= 0.0);
  CHECK(min_n >= p.reference.density_floor * (1 - 1e-12));
  CHECK(col.diagnostics().non_finite.count == 0);
}
