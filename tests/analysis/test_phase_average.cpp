#include <cmath>

#include <doctest/doctest.h>

#include "shaken/analysis/phase_average.hpp"

using shaken::analysis::PhaseAccumulator;

TEST_CASE("phase and time averages, plain and weighted") {
  PhaseAccumulator acc(2, 3);
  acc.add(0, {1.0, 2.0, 0.0});
  acc.add(0, {3.0, 4.0, 0.0});
  acc.add(1, {5.0, 0.0, 0.0});
  const auto p0 = acc.mean(0), p1 = acc.mean(1), all = acc.mean();
  CHECK(p0[0] == 2.0);
  CHECK(p0[1] == 3.0);
  CHECK(p1[0] == 5.0);
  CHECK(all[0] == 3.0);  // (1 + 3 + 5)/3: every sample counts once
  CHECK(all[1] == 2.0);
  CHECK(acc.samples() == 3);
  CHECK(acc.samples(0) == 2);

  PhaseAccumulator w(1, 2);
  w.add(0, {10.0, 7.0}, {1.0, 0.0});   // T = 10 where n = 1
  w.add(0, {40.0, 9.0}, {3.0, 0.0});   // T = 40 where n = 3
  const auto m = w.mean();
  CHECK(m[0] == doctest::Approx((10.0 + 120.0) / 4.0));
  CHECK(std::isnan(m[1]));  // no weight: masked
}

TEST_CASE("phase accumulator refuses bad phases and lengths") {
  PhaseAccumulator acc(8, 4);
  CHECK_THROWS_WITH_AS(acc.add(8, {0, 0, 0, 0}), "shaken: invalid parameter phase = 8: allowed [0, 7]",
                       shaken::InvalidParameter);
  CHECK_THROWS_AS(acc.add(0, {0, 0, 0}), shaken::InvalidParameter);
  CHECK_THROWS_AS(acc.add(0, {0, 0, 0, 0}, {1.0}), shaken::InvalidParameter);
  CHECK_THROWS_AS(PhaseAccumulator(0, 3), shaken::InvalidParameter);
}

TEST_CASE("phase accumulator state round-trips exactly through raw/restore") {
  PhaseAccumulator a(2, 2), b(2, 2);
  a.add(0, {0.1, 0.2}, {3.0, 1.0});
  a.add(1, {1.0 / 3.0, 5.0});
  b.restore(a.raw_sums(), a.raw_weights(), a.raw_samples());
  CHECK(b.mean() == a.mean());
  CHECK(b.mean(1) == a.mean(1));
  CHECK(b.samples(0) == 1);
  CHECK_THROWS_AS(b.restore({1.0}, {1.0}, {1}), shaken::InvalidParameter);
}
