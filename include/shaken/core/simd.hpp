#pragma once
// The number-type layer of both engines. A kernel is written once over a number type T,
// `double` or `xsimd::batch<double, A>` (the md pair kernel, the hydro closures, fluxes and
// smoothing); these are the helpers it calls with one overload for each (xsimd 8.1 has no
// scalar select, max or reductions), the execution-width policies that say which number
// types a loop runs on, `Scalar` and `Batches<Arch>` (concept `Lanes`), and the one
// "batches, then a scalar tail" loop, `for_batches<L>(begin, end, f)`.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <type_traits>

#include "shaken/core/xsimd.hpp"

namespace shaken::simd {

/// The number types of the kernels: double and xsimd batches of double.
template <class T>
struct is_number : std::false_type {};
template <>
struct is_number<double> : std::true_type {};
template <class A>
struct is_number<xsimd::batch<double, A>> : std::true_type {};
template <class T>
concept Number = is_number<T>::value;

// ------------------------------------------------------------------ number-type helpers

/// x unchanged, as a value the compiler may not fuse into a later addition: GCC contracts
/// a * b + c into an FMA across statements and inlined calls, which rounds differently, and
/// which of two products it fuses into a sum can depend on the code around (Clang contracts
/// within one expression only). A kernel whose result must not depend on where it is
/// inlined passes its intermediate values through this.
inline double rounded(double x) noexcept {
#if defined(__has_builtin)
#if __has_builtin(__builtin_assoc_barrier)
  x = __builtin_assoc_barrier(x);
#endif
#endif
  return x;
}
template <class A>
inline xsimd::batch<double, A> rounded(const xsimd::batch<double, A>& x) noexcept {
#if defined(__has_builtin)
#if __has_builtin(__builtin_assoc_barrier)
  return xsimd::batch<double, A>(__builtin_assoc_barrier(x.data));
#endif
#endif
  return x;
}

/// c ? a : b, lane by lane for batches (compiled without a branch). The scalar one is a
/// plain conditional (the compiler picks a move or a max; the value is the same).
inline double select(bool c, double a, double b) noexcept { return c ? a : b; }
template <class A>
inline xsimd::batch<double, A> select(const xsimd::batch_bool<double, A>& c,
                                      const xsimd::batch<double, A>& a,
                                      const xsimd::batch<double, A>& b) noexcept {
  return xsimd::select(c, a, b);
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

/// Unaligned loads and stores of T (size consecutive doubles), and the reductions of a
/// T to one double.
template <Number T>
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

template <Number T>
inline T load(const double* p) noexcept {
  return Io<T>::load(p);
}
template <Number T>
inline void store(double* p, const T& v) noexcept {
  Io<T>::store(p, v);
}

// ------------------------------------------------------------ execution-width policies

/// An execution-width policy: a type naming `batch`, the number type of a loop's body
/// (double, or an xsimd batch of double: then the loop ends in a scalar tail on double).
template <class L>
concept Lanes = requires { typename L::batch; } && Number<typename L::batch>;

/// T = double throughout (the scalar path: cross-checks, benchmarks).
struct Scalar {
  using batch = double;
};

/// xsimd batches on instruction set Arch, then a scalar tail.
template <class Arch = xsimd::default_arch>
struct Batches {
  using arch = Arch;
  using batch = xsimd::batch<double, Arch>;
};

/// The number of doubles of one batch of L (1 for Scalar).
template <Lanes L>
inline constexpr std::size_t width = Io<typename L::batch>::size;

/// Calls f(i, T{}) for i from begin to end: T = L::batch at i, i + width<L>, ... while a
/// whole batch fits before end, then T = double for each remaining index (the tail; none
/// for Scalar, whose batch is double). f runs the same kernel source on either number
/// type; I is the index type.
template <Lanes L, class I, class F>
inline void for_batches(I begin, I end, F&& f) {
  using B = typename L::batch;
  constexpr I w = static_cast<I>(width<L>);
  I i = begin;
  for (; i + w <= end; i += w) f(i, B{});
  for (; i < end; ++i) f(i, 0.0);
}

}  // namespace shaken::simd
