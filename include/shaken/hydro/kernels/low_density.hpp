#pragma once
// The §4.4 stabilisation weights shared by schemes R and M (physics.md §4.4), on double
// or an xsimd batch (std::exp or xsimd::exp by argument-dependent lookup):
//  - the low-density smoothing weight s = exp(-rate n) and the blend X + s (X̄ - X);
//  - the mass-renormalisation weight w = n exp(-100 (n - n_half)^2), n_half the density of
//    half the model's close packing (0.5 without a packing limit).

#include <cmath>

namespace shaken::hydro::kernels {

template <class T>
inline T smoothing_weight(const T& n, double rate) noexcept {
  using std::exp;
  return exp(T(-rate) * n);
}

/// X + s (X̄ - X): X itself where s = 0, the filtered X̄ where s = 1.
template <class T>
inline T smoothing_blend(const T& x, const T& s, const T& bar) noexcept {
  return x + s * (bar - x);
}

/// n_half of the renormalisation weight (ν ≈ ν_max/2: 0.6207 for spheres).
template <class Model>
inline double renormalisation_centre() noexcept {
  if constexpr (requires {
                  Model::nu_max;
                  Model::volume;
                })
    return 0.5 * Model::nu_max / Model::volume;
  else
    return 0.5;
}

template <class T>
inline T renormalisation_weight(const T& n, double nhalf) noexcept {
  using std::exp;
  const T x = n - T(nhalf);
  return n * exp(T(-100.0) * x * x);
}

}  // namespace shaken::hydro::kernels
