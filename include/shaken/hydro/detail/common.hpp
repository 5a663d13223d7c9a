#pragma once
// Internal helpers shared by the schemes: compile-time loops, OpenMP pragmas, column
// neighbour tables, symmetric-tensor indexing, wall-aware filters.

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "shaken/hydro/grid.hpp"

#if defined(_OPENMP)
#include <omp.h>
#define SHAKEN_HYDRO_PRAGMA(x) _Pragma(#x)
#else
#define SHAKEN_HYDRO_PRAGMA(x)
#endif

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

/// Periodic three-point filter along horizontal axis a: X + w ((X₋ - X) + (X₊ - X)).
template <int D>
inline void filter_h(const std::vector<Column<D>>& cols, int a, int nz, const double* x,
                     double* out, double w) {
  for (const auto& c : cols) {
    const double* xc = x + c.base;
    const double* xp = x + c.plus[a];
    const double* xm = x + c.minus[a];
    double* o = out + c.base;
    for (int k = 0; k < nz; ++k) o[k] = xc[k] + w * ((xm[k] - xc[k]) + (xp[k] - xc[k]));
  }
}

}  // namespace shaken::hydro::detail
