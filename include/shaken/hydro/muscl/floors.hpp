#pragma once
// Scheme M's density and temperature floors after every stage (physics.md §4.8).
//
// The density floor raises a cell to n_floor keeping u and T (all conserved variables
// scaled). With `conserve` (MusclEngine::floor_mass_conservation(), default on) the mass
// it adds to a column is taken back from the same column, in the same stage, from the
// cells with n > 100 n_floor, each scaled by the common factor 1 - ΔM/Σn (u and T kept),
// so that the column mass is conserved to round-off although the floor acts (the §4.8
// scheme has no §4.4 renormalisation). Momentum and energy are not conserved by either step.

#include <array>
#include <cstddef>
#include <vector>

#include "shaken/hydro/detail/common.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/kernels/faults.hpp"

namespace shaken::hydro::muscl {

struct FloorMass {
  double added = 0.0, returned = 0.0;
};

/// The density floor of one column (at base, nz cells) of the conserved fields U.
template <int D>
inline void column_density_floor(std::array<Array, D + 2>& U, std::size_t base, int nz, double nfl,
                                 double tfl, double cv, bool conserve, double t, Diagnostics& diag,
                                 FloorMass& mass) {
  using Fi = FieldIndex<D>;
  constexpr int nf = D + 2;
  double added = 0.0;
  for (int k = 0; k < nz; ++k) {
    const std::size_t i = base + static_cast<std::size_t>(k);
    const double n = U[Fi::n][i];
    if (!(n < nfl)) continue;
    kernels::note_first(diag.density_floor, t, i);
    ++diag.density_floor.count;
    added += nfl - n;
    if (n > 0.0) {
      const double r = nfl / n;
      for (int f = 0; f < nf; ++f) U[f][i] *= r;  // keep u and T
      U[Fi::n][i] = nfl;
    } else {
      U[Fi::n][i] = nfl;
      for (int a = 0; a < D; ++a) U[Fi::u0 + a][i] = 0.0;
      U[Fi::T][i] = nfl * cv * tfl;
    }
  }
  mass.added += added;
  if (!(added > 0.0 && conserve)) return;
  const double donor = 100.0 * nfl;
  double W = 0.0;
  for (int k = 0; k < nz; ++k) {
    const double n = U[Fi::n][base + static_cast<std::size_t>(k)];
    if (n > donor) W += n;
  }
  // the factor stays above 1/2 (ΔM < W/2): otherwise the column is essentially all floor
  // and the mass is left unconserved (counted in FloorMass::added)
  if (!(W > 2.0 * added)) return;
  const double r = 1.0 - added / W;
  for (int k = 0; k < nz; ++k) {
    const std::size_t i = base + static_cast<std::size_t>(k);
    if (U[Fi::n][i] > donor)
      for (int f = 0; f < nf; ++f) U[f][i] *= r;
  }
  mass.returned += added;
}

/// The temperature floor: E raised so that T >= tfl (n, n u kept).
template <int D>
inline void temperature_floor(std::array<Array, D + 2>& U, std::size_t N, double tfl, double cv,
                              double t, Diagnostics& diag) {
  using Fi = FieldIndex<D>;
  for (std::size_t i = 0; i < N; ++i) {
    const double n = U[Fi::n][i];
    double k = 0.0;
    for (int a = 0; a < D; ++a) k += U[Fi::u0 + a][i] * U[Fi::u0 + a][i];
    const double kin = 0.5 * k / n;
    if (U[Fi::T][i] - kin < cv * n * tfl) {
      kernels::note_first(diag.negative_T, t, i);
      ++diag.negative_T.count;
      U[Fi::T][i] = kin + cv * n * tfl;
    }
  }
}

}  // namespace shaken::hydro::muscl
