#pragma once
// Number-type helpers so that one kernel source runs on `double` (scalar path, walls,
// tails, tests) and on `xsimd::batch<double, Arch>` (the hot loops). (Kernels written once over the number type.)

#include <cmath>
#include <cstddef>
#include <vector>

#include "shaken/core/xsimd.hpp"

namespace shaken::hydro {

/// Field storage: one contiguous, SIMD-aligned array per field (structure of arrays).
using Array = std::vector<double, xsimd::aligned_allocator<double>>;

namespace simd {

/// Branch-free choice, scalar overload (xsimd 8.1 has no scalar select).
inline double select(bool c, double a, double b) noexcept { return c ? a : b; }
template <class A>
inline xsimd::batch<double, A> select(const xsimd::batch_bool<double, A>& c,
                                      const xsimd::batch<double, A>& a,
                                      const xsimd::batch<double, A>& b) noexcept {
  return xsimd::select(c, a, b);
}

/// Load `T` values starting at p (unaligned for batches).
template <class T>
struct Io;
template <>
struct Io<double> {
  static constexpr std::size_t size = 1;
  static double load(const double* p) noexcept { return *p; }
  static void store(double* p, double v) noexcept { *p = v; }
  static double reduce_max(double v) noexcept { return v; }
  static double reduce_sum(double v) noexcept { return v; }
};
template <class A>
struct Io<xsimd::batch<double, A>> {
  using B = xsimd::batch<double, A>;
  static constexpr std::size_t size = B::size;
  static B load(const double* p) noexcept { return B::load_unaligned(p); }
  static void store(double* p, const B& v) noexcept { v.store_unaligned(p); }
  static double reduce_max(const B& v) noexcept {  // xsimd 8.1: no reduce_max
    alignas(64) double buf[B::size];
    v.store_aligned(buf);
    double m = buf[0];
    for (std::size_t i = 1; i < B::size; ++i) m = buf[i] > m ? buf[i] : m;
    return m;
  }
  static double reduce_sum(const B& v) noexcept { return xsimd::hadd(v); }
};

template <class T>
inline T load(const double* p) noexcept {
  return Io<T>::load(p);
}
template <class T>
inline void store(double* p, const T& v) noexcept {
  Io<T>::store(p, v);
}

inline double vmax(double a, double b) noexcept { return a > b ? a : b; }
inline double vmin(double a, double b) noexcept { return a < b ? a : b; }
template <class A>
inline xsimd::batch<double, A> vmax(const xsimd::batch<double, A>& a,
                                    const xsimd::batch<double, A>& b) noexcept {
  return xsimd::max(a, b);
}
template <class A>
inline xsimd::batch<double, A> vmin(const xsimd::batch<double, A>& a,
                                    const xsimd::batch<double, A>& b) noexcept {
  return xsimd::min(a, b);
}

/// x^a for x >= 0 (0 -> 0), generic.
inline double powpos(double x, double a) noexcept { return x > 0.0 ? std::pow(x, a) : 0.0; }
template <class A>
inline xsimd::batch<double, A> powpos(const xsimd::batch<double, A>& x, double a) noexcept {
  using B = xsimd::batch<double, A>;
  const auto pos = x > B(0.0);
  const B safe = xsimd::select(pos, x, B(1.0));
  return xsimd::select(pos, xsimd::exp(B(a) * xsimd::log(safe)), B(0.0));
}

}  // namespace simd
}  // namespace shaken::hydro
