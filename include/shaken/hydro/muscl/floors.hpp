#pragma once
// Scheme M's density and temperature floors after every stage (physics.md §4.8).
//
// The density floor raises a cell to n_floor keeping u and T (all conserved variables
// scaled). With `conserve` (MusclEngine::floor_mass_conservation(), default on) the mass
// it adds to a column is taken back from the same column, in the same stage, from the
// cells with n > 100 n_floor, each scaled by the common factor 1 - ΔM/Σn (u and T kept),
// so that the column mass is conserved to round-off although the floor acts (the §4.8
// scheme has no §4.4 renormalisation). Momentum and energy are not conserved by either step.
// Pure kernels: they report what they raised (FloorHits, ColumnFloor); the engine counts it in
// its diagnostics, summed over the processes of a decomposed run.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shaken/hydro/detail/common.hpp"
#include "shaken/hydro/grid.hpp"

namespace shaken::hydro::muscl {

struct FloorMass {
  double added = 0.0, returned = 0.0;
};

/// How many cells a floor raised, and the lowest index among them (N: none).
struct FloorHits {
  std::uint64_t count = 0;
  std::size_t first = static_cast<std::size_t>(-1);
  void add(const FloorHits& o) noexcept {
    count += o.count;
    first = std::min(first, o.first);
  }
};

/// What the density floor did to one column: the cells it raised, the mass it added, and
/// the part of that taken back from the column's dense cells.
struct ColumnFloor {
  FloorHits hits;
  double added = 0.0, returned = 0.0;
};

/// The density floor of one column (at base, nz cells) of the conserved fields U.
template <int D>
inline ColumnFloor column_density_floor(std::array<Array, D + 2>& U, std::size_t base, int nz,
                                        double nfl, double tfl, double cv, bool conserve) {
  using Fi = FieldIndex<D>;
  constexpr int nf = D + 2;
  ColumnFloor out;
  double added = 0.0;
  for (int k = 0; k < nz; ++k) {
    const std::size_t i = base + static_cast<std::size_t>(k);
    const double n = U[Fi::n][i];
    if (!(n < nfl)) continue;
    out.hits.add({1, i});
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
  out.added = added;
  if (!(added > 0.0 && conserve)) return out;
  const double donor = 100.0 * nfl;
  double W = 0.0;
  for (int k = 0; k < nz; ++k) {
    const double n = U[Fi::n][base + static_cast<std::size_t>(k)];
    if (n > donor) W += n;
  }
  // the factor stays above 1/2 (ΔM < W/2): otherwise the column is essentially all floor
  // and the mass is left unconserved (counted in FloorMass::added)
  if (!(W > 2.0 * added)) return out;
  const double r = 1.0 - added / W;
  for (int k = 0; k < nz; ++k) {
    const std::size_t i = base + static_cast<std::size_t>(k);
    if (U[Fi::n][i] > donor)
      for (int f = 0; f < nf; ++f) U[f][i] *= r;
  }
  out.returned = added;
  return out;
}

/// The temperature floor on cells [begin, end): E raised so that T >= tfl (n, n u kept).
template <int D>
inline FloorHits temperature_floor(std::array<Array, D + 2>& U, std::size_t begin, std::size_t end,
                                   double tfl, double cv) {
  using Fi = FieldIndex<D>;
  FloorHits hits;
  for (std::size_t i = begin; i < end; ++i) {
    const double n = U[Fi::n][i];
    double k = 0.0;
    for (int a = 0; a < D; ++a) k += U[Fi::u0 + a][i] * U[Fi::u0 + a][i];
    const double kin = 0.5 * k / n;
    if (U[Fi::T][i] - kin < cv * n * tfl) {
      hits.add({1, i});
      U[Fi::T][i] = kin + cv * n * tfl;
    }
  }
  return hits;
}

}  // namespace shaken::hydro::muscl
