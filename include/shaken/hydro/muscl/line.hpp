#pragma once
// The divergence of scheme M's face fluxes into the right-hand side: of one vertical line
// (its faces 0 … m) and of one column's two faces along a horizontal axis, added to what
// the sweeps before wrote or, in an evaluation's first sweep, assigned.

#include <concepts>
#include <cstddef>

namespace shaken::hydro::muscl {

/// How a divergence enters the right-hand side r: added to what the sweeps before wrote
/// (Accumulate), or as the first term of a right-hand side not yet written (Assign: the
/// first sweep of an evaluation, which so needs no zeroing pass; 0 + x is x, so the sums
/// are those of Accumulate on a zeroed r, up to the sign of a zero).
struct Accumulate {
  static double start(double r, double x) noexcept { return r + x; }
};
struct Assign {
  static double start(double, double x) noexcept { return x; }
};
template <class I>
concept DivergenceInto = requires(double r) {
  { I::start(r, r) } noexcept -> std::same_as<double>;
};

/// r[j] += (F[j] - F[j + 1]) / h, as F[j]/h then - F[j + 1]/h (the flux divergence of one
/// line along z into the right-hand side).
template <DivergenceInto Into = Accumulate>
inline void add_divergence(double* r, int m, const double* F, double inv_h) noexcept {
  for (int j = 0; j < m; ++j) {
    r[j] = Into::start(r[j], F[j] * inv_h);
    r[j] -= F[j + 1] * inv_h;
  }
}

/// r[k] += (Fm[k] - Fp[k]) / h for k < n, as add_divergence does it (Fm[k]/h, then
/// - Fp[k]/h): the divergence of one column's faces on its two sides along a horizontal axis.
template <DivergenceInto Into = Accumulate>
inline void add_face_divergence(double* r, int n, const double* Fm, const double* Fp,
                                double inv_h) noexcept {
  for (int k = 0; k < n; ++k) {
    r[k] = Into::start(r[k], Fm[k] * inv_h);
    r[k] -= Fp[k] * inv_h;
  }
}

}  // namespace shaken::hydro::muscl
