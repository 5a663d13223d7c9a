#pragma once
// The one "xsimd batches, then a scalar tail" loop of the hydro kernels.

#include <cstddef>
#include <type_traits>

#include "shaken/hydro/simd.hpp"

namespace shaken::hydro::kernels {

/// Calls f(i, T{}) for i from begin to end: with Simd, T = xsimd::batch<double, Arch> at
/// i, i + B::size, ... while a whole batch fits before end, then T = double for each
/// remaining index (the tail); without Simd, T = double throughout. f runs the same
/// kernel source on either number type; I is the index type.
template <bool Simd, class Arch = xsimd::default_arch, class I, class F>
inline void for_batches(I begin, I end, F&& f) {
  I i = begin;
  if constexpr (Simd) {
    using B = xsimd::batch<double, Arch>;
    constexpr I w = static_cast<I>(B::size);
    for (; i + w <= end; i += w) f(i, B{});
  }
  for (; i < end; ++i) f(i, 0.0);
}

}  // namespace shaken::hydro::kernels
