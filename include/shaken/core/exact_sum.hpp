#pragma once
// An exact sum of doubles whose result does not depend on the order of the terms, for
// reductions over columns, threads and processes (docs/parallel.md, "The same bits for every
// process grid").
//
// Every finite double is an integer multiple of 2^-1074 below 2^1024 in magnitude, so
// X = Σ x_i 2^1074 is an integer of at most 2098 bits (plus the bits of the term count).
// ExactSum holds X as 67 digits of 32 bits, digit i of weight 2^(32 i), each in a 64-bit
// limb that is added to without carrying: a term adds at most 2^32 - 1 to three limbs, so
// fewer than 2^31 terms in all never overflow one, and two accumulators (or the limbs of
// every process of a run, summed as unsigned 64-bit integers: two's complement wraps
// exactly) combine by adding their limbs. Integer addition is associative, so the total is
// the same bit for bit in any order and grouping. value() propagates the carries once and
// rounds X 2^-1074 to the nearest double (ties to even): the correctly rounded sum (a
// total below 2^53 2^-1074 is exact as it stands; any larger one is rounded once, into the
// normal range). Non-finite terms are counted apart: any NaN, or +inf with -inf, gives NaN;
// otherwise an infinity is the sum.
//
// Cost: a few integer operations per term, against one addition for a naive sum; value()
// walks the 67 limbs once.

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace shaken {

namespace exact_sum_detail {
__extension__ typedef __int128 int128;            // (GCC and Clang on 64-bit targets)
__extension__ typedef unsigned __int128 uint128;
}  // namespace exact_sum_detail

class ExactSum {
  using int128 = exact_sum_detail::int128;
  using uint128 = exact_sum_detail::uint128;

 public:
  static constexpr std::size_t digits = 67;
  /// The words a sum over processes adds element-wise: the digits, then the counts of NaN,
  /// +inf and -inf terms.
  static constexpr std::size_t words = digits + 3;

  void add(double x) noexcept {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const unsigned e = static_cast<unsigned>((bits >> 52) & 0x7ffu);
    const std::uint64_t frac = bits & ((std::uint64_t{1} << 52) - 1);
    if (e == 0x7ffu) {  // inf or NaN
      ++w_[digits + (frac != 0 ? 0 : (bits >> 63) == 0 ? 1 : 2)];
      return;
    }
    // |x| = m 2^(p - 1074): subnormal m = frac, p = 0; normal m = 2^52 + frac, p = e - 1
    const std::uint64_t m = e == 0 ? frac : frac | (std::uint64_t{1} << 52);
    if (m == 0) return;
    const unsigned p = e == 0 ? 0u : e - 1u;
    const uint128 v = static_cast<uint128>(m) << (p % 32);  // < 2^85
    const std::size_t d = p / 32;
    const std::uint64_t lo = static_cast<std::uint64_t>(v) & 0xffffffffu;
    const std::uint64_t mid = static_cast<std::uint64_t>(v >> 32) & 0xffffffffu;
    const std::uint64_t hi = static_cast<std::uint64_t>(v >> 64);
    if ((bits >> 63) == 0) {
      w_[d] += lo;
      w_[d + 1] += mid;
      w_[d + 2] += hi;
    } else {
      w_[d] -= lo;
      w_[d + 1] -= mid;
      w_[d + 2] -= hi;
    }
  }
  void add(const ExactSum& o) noexcept {
    for (std::size_t i = 0; i < words; ++i) w_[i] += o.w_[i];
  }
  /// The accumulator's words, for Exchange::sum (element-wise, modulo 2^64).
  std::span<std::uint64_t, words> words_view() noexcept { return w_; }

  /// The sum, correctly rounded (see above).
  double value() const noexcept {
    const std::uint64_t nan = w_[digits], pinf = w_[digits + 1], ninf = w_[digits + 2];
    if (nan != 0 || (pinf != 0 && ninf != 0)) return std::numeric_limits<double>::quiet_NaN();
    if (pinf != 0) return std::numeric_limits<double>::infinity();
    if (ninf != 0) return -std::numeric_limits<double>::infinity();
    // carries: X = Σ g_i 2^(32 i) + carry 2^(32 digits), g_i in [0, 2^32)
    std::array<std::uint64_t, digits> g{};
    int128 carry = 0;
    for (std::size_t i = 0; i < digits; ++i) {
      const int128 v = static_cast<int128>(static_cast<std::int64_t>(w_[i])) + carry;
      g[i] = static_cast<std::uint64_t>(v) & 0xffffffffu;
      carry = (v - static_cast<int128>(g[i])) >> 32;
    }
    const bool negative = carry < 0;  // then carry = -1: |X| = 2^(32 digits) - Σ g_i 2^(32 i)
    if (negative) {
      std::uint64_t c = 1;
      for (auto& x : g) {
        const std::uint64_t y = ((~x) & 0xffffffffu) + c;
        x = y & 0xffffffffu;
        c = y >> 32;
      }
    }
    std::size_t h = digits;
    while (h > 0 && g[h - 1] == 0) --h;
    if (h == 0) return 0.0;
    --h;  // the highest non-zero digit
    // its digit and the two below (at least 65 significant bits when h >= 2), the digits
    // further below folded into the lowest bit (a sticky bit: it only breaks ties)
    const std::size_t base = h >= 2 ? h - 2 : 0;
    uint128 top = 0;
    for (std::size_t i = h + 1; i-- > base;) top = (top << 32) | g[i];
    bool sticky = false;
    for (std::size_t i = 0; i < base; ++i) sticky = sticky || g[i] != 0;
    if (sticky) top |= 1;
    const double r = std::ldexp(static_cast<double>(top), static_cast<int>(32 * base) - 1074);
    return negative ? -r : r;
  }

 private:
  std::array<std::uint64_t, words> w_{};
};

}  // namespace shaken
