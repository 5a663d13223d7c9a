#pragma once
// The van Leer limiter: the harmonic mean 2ab/(a + b) of the one-sided slopes where they
// have the same sign, else 0. A SlopeLimiter (limiter/concept.hpp).

#include "shaken/hydro/limiter/concept.hpp"

namespace shaken::hydro::limiter {

struct VanLeer {
  template <class T>
  static T slope(const T& a, const T& b) noexcept {
    // 2ab/(a+b) has the sign of a where ab > 0; the denominator is 1 elsewhere (unused)
    const auto pos = a * b > T(0.0);
    return simd::select(pos, T(2.0) * a * b / simd::select(pos, a + b, T(1.0)), T(0.0));
  }
};
static_assert(SlopeLimiter<VanLeer>);

}  // namespace shaken::hydro::limiter
