#pragma once
// The tridiagonal solve of the implicit vertical transport (physics.md §4.10): Gaussian
// elimination without pivoting for
//     a_k x_{k-1} + b_k x_k + c_k x_{k+1} = d_k,   k = 0 … n-1   (a_0 = c_{n-1} = 0 unused),
// over the number type T: double for one column, or an xsimd batch holding the same height
// of several columns, so that one call solves a batch of independent columns lane by lane
// with the operations of the scalar call in the same order (lane-identical results).
//
// The elimination runs from both ends at once and meets in the middle row p = n/2 (a
// "twisted" factorisation): from the top, rows 0 … p-1 become x_k + c'_k x_{k+1} = d'_k
// (c'_k = c_k / (b_k - a_k c'_{k-1}), d'_k = (d_k - a_k d'_{k-1}) / (…)); from the bottom,
// rows n-1 … p+1 become a'_k x_{k-1} + x_k = d'_k (a'_k = a_k / (b_k - c_k a'_{k+1}),
// d'_k = (d_k - c_k d'_{k+1}) / (…)); row p, with x_{p∓1} substituted, gives
//     x_p = (d_p - a_p d'_{p-1} - c_p d'_{p+1}) / (b_p - a_p c'_{p-1} - c_p a'_{p+1}),
// and the substitution runs outward from p. It takes as many operations as the one-way
// (Thomas) elimination (the rows below p round differently), and each row still waits for
// its predecessor's division, but the two chains are independent: one loop advances both,
// so their latencies overlap (the one-way chain made the solve 44 % of scheme M's IMEX
// column step).
//
// Without pivoting the elimination is stable when the matrix is diagonally dominant,
// |b_k| >= |a_k| + |c_k| with strict inequality in at least one row; the implicit diffusion
// systems (kernels/implicit_diffusion.hpp) are, for every step size, since their rows are
// m_k + h Σ(face coefficients) on the diagonal against -h (face coefficients) off it, m_k > 0.
// Cost: 8n operations, one division per row.

#include <cstddef>

namespace shaken::hydro::kernels {

/// Solves the system in place: on return d holds x. a and c are used as scratch
/// (overwritten by the eliminated off-diagonals); b is read only. n >= 1.
template <class T>
void solve_tridiagonal(std::size_t n, T* a, const T* b, T* c, T* d) noexcept {
  const std::size_t p = n / 2;
  const std::size_t top = p, bottom = n - 1 - p;  // rows eliminated from each end (top - bottom: 0 or 1)
  const auto from_top = [&](std::size_t k) {
    const T inv = T(1.0) / (b[k] - a[k] * c[k - 1]);
    c[k] = c[k] * inv;
    d[k] = (d[k] - a[k] * d[k - 1]) * inv;
  };
  const auto from_bottom = [&](std::size_t k) {
    const T inv = T(1.0) / (b[k] - c[k] * a[k + 1]);
    a[k] = a[k] * inv;
    d[k] = (d[k] - c[k] * d[k + 1]) * inv;
  };
  if (top > 0) {
    const T inv = T(1.0) / b[0];
    c[0] = c[0] * inv;
    d[0] = d[0] * inv;
  }
  if (bottom > 0) {
    const T inv = T(1.0) / b[n - 1];
    a[n - 1] = a[n - 1] * inv;
    d[n - 1] = d[n - 1] * inv;
  }
  std::size_t i = 1;
  for (; i < bottom; ++i) {
    from_top(i);
    from_bottom(n - 1 - i);
  }
  for (; i < top; ++i) from_top(i);
  T num = d[p], den = b[p];
  if (top > 0) {
    num = num - a[p] * d[p - 1];
    den = den - a[p] * c[p - 1];
  }
  if (bottom > 0) {
    num = num - c[p] * d[p + 1];
    den = den - c[p] * a[p + 1];
  }
  d[p] = num / den;
  // substitution outward: x_k = d'_k - c'_k x_{k+1} above p's rows, d'_k - a'_k x_{k-1} below
  for (i = 1; i <= bottom; ++i) {
    d[p - i] = d[p - i] - c[p - i] * d[p - i + 1];
    d[p + i] = d[p + i] - a[p + i] * d[p + i - 1];
  }
  if (top > bottom) d[p - top] = d[p - top] - c[p - top] * d[p - top + 1];
}

}  // namespace shaken::hydro::kernels
