// core/exact_sum.hpp: the sum against exact references (integers times powers of two,
// summed in 128 bits and converted once; cancellations and ties whose correctly rounded
// result is known), its independence of order and grouping, the combination of accumulators
// through their words (as a sum over processes adds them), and non-finite terms.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "shaken/core/exact_sum.hpp"

using shaken::ExactSum;

namespace {
double sum_of(const std::vector<double>& x) {
  ExactSum s;
  for (double v : x) s.add(v);
  return s.value();
}
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
}  // namespace

TEST_CASE("exact sum: terms over 60 binades and both signs, against their 128-bit integer sum") {
  // Terms k_i 2^(s_i + S), |k_i| < 2^53, s_i in [0, 60]: Σ k_i 2^s_i is an integer below
  // 2^121 in magnitude, exact in 128 bits, and (double)(it) 2^S is the correctly rounded sum
  // (one rounding; the scaling by 2^S is exact, and a total below 2^53 2^-1074 is exact).
  // Carries cross many of the accumulator's digits.
  __extension__ typedef __int128 i128;
  std::mt19937_64 rng(9);
  for (const int S : {-1074, -600, -64, 0, 300, 900}) {
    for (int rep = 0; rep < 100; ++rep) {
      const int n = 1 + static_cast<int>(rng() % 150);
      std::vector<double> x;
      i128 exact = 0;
      for (int i = 0; i < n; ++i) {
        const std::int64_t k = static_cast<std::int64_t>(rng() >> 11) - (std::int64_t{1} << 52);  // |k| < 2^53
        const int s = static_cast<int>(rng() % 61);
        exact += static_cast<i128>(k) << s;
        x.push_back(std::ldexp(static_cast<double>(k), s + S));
      }
      CAPTURE(S);
      CAPTURE(n);
      CHECK(same_bits(sum_of(x), std::ldexp(static_cast<double>(exact), S)));
    }
  }
}

TEST_CASE("exact sum: cancellation, ties to even, subnormals, signs") {
  CHECK(sum_of({1e308, 1.0, -1e308}) == 1.0);
  CHECK(sum_of({1e300, -1e300, 1e-300}) == 1e-300);
  CHECK(sum_of({1.0, std::ldexp(1.0, -53)}) == 1.0);                    // a tie: to even
  CHECK(sum_of({1.0, std::ldexp(1.0, -53), std::ldexp(1.0, -1000)}) ==  // just above the tie
        std::nextafter(1.0, 2.0));
  CHECK(sum_of({1.0, std::ldexp(3.0, -53)}) == 1.0 + std::ldexp(1.0, -51));  // a tie: up to even
  CHECK(sum_of({1.0, -std::ldexp(1.0, -54)}) == 1.0);                  // a tie below 1: to even
  CHECK(sum_of({1.0, -std::ldexp(1.0, -54), -std::ldexp(1.0, -900)}) == std::nextafter(1.0, 0.0));
  const double tiny = std::numeric_limits<double>::denorm_min();
  CHECK(sum_of({tiny, tiny, tiny}) == 3.0 * tiny);
  CHECK(sum_of({-2.5, 0.5, -1.0}) == -3.0);
  // the four doubles 0.1, 0.2, 0.3, -0.6 sum exactly to 2^-55 (their binary values added as
  // rationals); left to right in doubles they give 2^-53
  CHECK(sum_of({0.1, 0.2, 0.3, -0.6}) == std::ldexp(1.0, -55));
  CHECK(sum_of({}) == 0.0);
  CHECK(sum_of({5.0, -5.0}) == 0.0);
  const double big = std::numeric_limits<double>::max();
  CHECK(sum_of({big, big, -big}) == big);  // the intermediate 2 max is held exactly
  CHECK(std::isinf(sum_of({big, big})));
}

TEST_CASE("exact sum: the same bits in any order, grouping and split over accumulators") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-60, 60);
  std::vector<double> x(2000);
  for (auto& v : x) v = std::ldexp(mant(rng), ex(rng));
  const double ref = sum_of(x);
  for (int rep = 0; rep < 10; ++rep) {
    std::shuffle(x.begin(), x.end(), rng);
    CHECK(same_bits(sum_of(x), ref));
    // three "processes", their words added as unsigned integers (as MPI_SUM would)
    ExactSum part[3];
    for (std::size_t i = 0; i < x.size(); ++i) part[i % 3].add(x[i]);
    ExactSum total;
    for (auto& p : part) {
      auto w = total.words_view();
      auto v = p.words_view();
      for (std::size_t k = 0; k < ExactSum::words; ++k) w[k] += v[k];
    }
    CHECK(same_bits(total.value(), ref));
    ExactSum merged = part[0];
    merged.add(part[1]);
    merged.add(part[2]);
    CHECK(same_bits(merged.value(), ref));
  }
}

TEST_CASE("exact sum: non-finite terms") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(sum_of({1.0, inf}) == inf);
  CHECK(sum_of({-inf, 2.0}) == -inf);
  CHECK(std::isnan(sum_of({inf, -inf})));
  CHECK(std::isnan(sum_of({1.0, std::numeric_limits<double>::quiet_NaN()})));
}
