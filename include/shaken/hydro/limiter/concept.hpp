#pragma once
// The slope-limiter policy of scheme M's MUSCL reconstruction (physics.md §4.8).
//
// A limiter is a stateless type with one static function template
//   template <class T> static T slope(const T& a, const T& b) noexcept;
// the limited slope from the one-sided differences a (left) and b (right), on double or on
// an xsimd batch, branch-free; 0 where a b <= 0 (a TVD limiter). Limiters live one per
// header in this folder (minmod.hpp, van_leer.hpp, monotonized_central.hpp); a user's own
// limiter is any type that satisfies SlopeLimiter.

#include <concepts>

#include "shaken/hydro/simd.hpp"

namespace shaken::hydro::limiter {

template <class L>
concept SlopeLimiter = requires(const double& a, const xsimd::batch<double>& b) {
  { L::slope(a, a) }
  noexcept->std::same_as<double>;
  { L::slope(b, b) }
  noexcept->std::same_as<xsimd::batch<double>>;
};

namespace detail {
/// The signed result of a symmetric limiter: m (>= 0, a function of |a| and |b|) with the
/// sign of a where a and b have the same sign, else 0.
template <class T>
inline T signed_or_zero(const T& a, const T& b, const T& m) noexcept {
  const auto pos = a * b > T(0.0);
  return simd::select(pos, simd::select(a > T(0.0), m, -m), T(0.0));
}
}  // namespace detail

}  // namespace shaken::hydro::limiter
