#pragma once
// Internal helpers shared by the schemes: compile-time loops, column
// neighbour tables, symmetric-tensor indexing, wall-aware filters.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "shaken/hydro/grid.hpp"

namespace shaken::hydro::detail {

template <int N, class F>
inline void static_for(F&& f) {
  [&]<int... I>(std::integer_sequence<int, I...>) {
    (f(std::integral_constant<int, I>{}), ...);
  }(std::make_integer_sequence<int, N>{});
}

/// Index of the symmetric-tensor component (a, b) in a packed array of D(D+1)/2.
template <int D>
constexpr int sym(int a, int b) {
  if (a == b) return a;
  if (a > b) std::swap(a, b);
  // off-diagonals after the D diagonals: (0,1), (0,2), (1,2)
  return D + (a == 0 ? b - 1 : (D - 1) + (b - a - 1));
}

/// Where a vertical point lies: interior or on a wall node.
enum Where { kInterior = 0, kBottom = 1, kTop = 2 };

/// Per-column base offsets of the column itself and of its periodic neighbours
/// (+1 and -1) along each horizontal axis.
template <int D>
struct Column {
  std::size_t base = 0;
  /// bases of the neighbouring columns one and two steps along each horizontal axis
  std::array<std::size_t, (D > 1 ? D - 1 : 1)> plus{}, minus{}, plus2{}, minus2{};
};

template <int D>
inline std::vector<Column<D>> make_columns(const Grid<D>& g) {
  std::vector<Column<D>> cols(g.columns());
  std::array<int, (D > 1 ? D - 1 : 1)> h{};
  for (std::size_t c = 0; c < cols.size(); ++c) {
    // decode c into horizontal indices (last horizontal axis fastest)
    std::size_t r = c;
    for (int a = D - 2; a >= 0; --a) {
      h[a] = static_cast<int>(r % static_cast<std::size_t>(g.count[a]));
      r /= static_cast<std::size_t>(g.count[a]);
    }
    cols[c].base = g.column_base(h);
    for (int a = 0; a < D - 1; ++a) {
      auto hp = h, hm = h;
      hp[a] += 1;
      hm[a] -= 1;
      cols[c].plus[a] = g.column_base(hp);
      cols[c].minus[a] = g.column_base(hm);
      hp[a] += 1;
      hm[a] -= 1;
      cols[c].plus2[a] = g.column_base(hp);
      cols[c].minus2[a] = g.column_base(hm);
    }
  }
  return cols;
}

/// Three-point filter along z with interior weights (w, 1-2w, w) and wall weights
/// (1-w', w') written as X + w (ΔX) so that a uniform field is reproduced exactly.
inline void filter_z(const double* x, double* out, int nz, double w, double w_wall) {
  out[0] = x[0] + w_wall * (x[1] - x[0]);
  for (int k = 1; k < nz - 1; ++k) out[k] = x[k] + w * ((x[k - 1] - x[k]) + (x[k + 1] - x[k]));
  out[nz - 1] = x[nz - 1] + w_wall * (x[nz - 2] - x[nz - 1]);
}

/// The separable three-point filter of column c, into out[0, nz): periodic means
/// X + w_h ((X₋ − X) + (X₊ − X)) along the horizontal axes (the last one first), then
/// filter_z(w_z, w_wall) along z; h is nz values of scratch. A laterally uniform field
/// passes the horizontal means exactly, so the column and a laterally uniform 3-D grid
/// agree. The means are linear with constant weights along each axis, so this is the
/// filter along z first and then y and x (§4.4's order) up to round-off, but it reads
/// only X and writes one column: the caller can write the filtered field into a second
/// array while other columns still read X, with no full-grid temporaries.
template <int D>
inline void filter_column(const std::vector<Column<D>>& cols, std::size_t c, int nz,
                          const double* x, double w_h, double w_z, double w_wall, double* h,
                          double* out) {
  const Column<D>& col = cols[c];
  if constexpr (D == 1) {
    filter_z(x + col.base, out, nz, w_z, w_wall);
  } else {
    const auto mean = [w_h](double m, double x0, double p) {
      return x0 + w_h * ((m - x0) + (p - x0));
    };
    if constexpr (D == 2) {
      const double *x0 = x + col.base, *xm = x + col.minus[0], *xp = x + col.plus[0];
      for (int k = 0; k < nz; ++k) h[k] = mean(xm[k], x0[k], xp[k]);
    } else {
      // the columns one step along axis 0 (bases are column index × nz), each with its
      // neighbours along axis 1
      const std::size_t snz = static_cast<std::size_t>(nz);
      const Column<D>& cm = cols[col.minus[0] / snz];
      const Column<D>& cp = cols[col.plus[0] / snz];
      const double *a0 = x + col.base, *am = x + col.minus[1], *ap = x + col.plus[1];
      const double *b0 = x + cm.base, *bm = x + cm.minus[1], *bp = x + cm.plus[1];
      const double *d0 = x + cp.base, *dm = x + cp.minus[1], *dp = x + cp.plus[1];
      for (int k = 0; k < nz; ++k)
        h[k] = mean(mean(bm[k], b0[k], bp[k]), mean(am[k], a0[k], ap[k]),
                    mean(dm[k], d0[k], dp[k]));
    }
    filter_z(h, out, nz, w_z, w_wall);
  }
}

}  // namespace shaken::hydro::detail
