#pragma once
// The monotonized-central limiter: min(2|a|, 2|b|, |a + b|/2) with the common sign of the
// one-sided slopes, else 0 (scheme M's default). A SlopeLimiter (limiter/concept.hpp).

#include "shaken/hydro/limiter/concept.hpp"

namespace shaken::hydro::limiter {

struct MonotonizedCentral {
  template <class T>
  static T slope(const T& a, const T& b) noexcept {
    using std::abs;
    const T aa = abs(a), ab = abs(b);
    return detail::signed_or_zero(
        a, b, simd::vmin(simd::vmin(T(2.0) * aa, T(2.0) * ab), T(0.5) * (aa + ab)));
  }
};
static_assert(SlopeLimiter<MonotonizedCentral>);

}  // namespace shaken::hydro::limiter
