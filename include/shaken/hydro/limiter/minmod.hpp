#pragma once
// The minmod limiter: the smaller of the two one-sided slopes (the most diffusive TVD
// limiter). A SlopeLimiter (limiter/concept.hpp).

#include "shaken/hydro/limiter/concept.hpp"

namespace shaken::hydro::limiter {

struct Minmod {
  template <class T>
  static T slope(const T& a, const T& b) noexcept {
    using std::abs;
    return detail::signed_or_zero(a, b, simd::vmin(abs(a), abs(b)));
  }
};
static_assert(SlopeLimiter<Minmod>);

}  // namespace shaken::hydro::limiter
