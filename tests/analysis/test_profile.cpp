#include <cmath>

#include <doctest/doctest.h>

#include "shaken/analysis/compare.hpp"
#include "shaken/analysis/profile.hpp"

using namespace shaken::analysis;

TEST_CASE("interpolation is exact for linear data and zero outside the grid") {
  const UniformGrid g{1.0, 0.5, 9};  // 1 .. 5
  std::vector<double> v(g.n);
  for (std::size_t k = 0; k < g.n; ++k) v[k] = 3.0 - 0.4 * g.z(k);
  for (double z : {1.0, 1.1, 2.49, 3.0, 4.99, 5.0})
    CHECK(interpolate(g, v, z) == doctest::Approx(3.0 - 0.4 * z).epsilon(1e-14));
  CHECK(interpolate(g, v, 0.99) == 0.0);
  CHECK(interpolate(g, v, 5.01, -1.0) == -1.0);
}

TEST_CASE("bin average integrates the piecewise-linear interpolant exactly") {
  const UniformGrid g{0.0, 0.25, 41};
  std::vector<double> v(g.n);
  for (std::size_t k = 0; k < g.n; ++k) v[k] = (k % 3 == 0) ? 1.0 : 0.2 * k;  // kinks
  // Reference: fine midpoint quadrature of the interpolant.
  auto reference = [&](double a, double b) {
    const int m = 200000;
    double s = 0;
    for (int i = 0; i < m; ++i) s += interpolate(g, v, a + (b - a) * (i + 0.5) / m);
    return s / m;
  };
  for (auto [a, b] : {std::pair{0.0, 0.5}, {0.1, 0.6}, {2.37, 2.41}, {3.3, 7.1}, {9.6, 10.0}})
    CHECK(bin_average(g, v, a, b) == doctest::Approx(reference(a, b)).epsilon(1e-8));
  // Partly outside the grid: zero there.
  CHECK(bin_average(g, v, 9.5, 10.5) == doctest::Approx(0.5 * reference(9.5, 10.0)).epsilon(1e-8));
}

TEST_CASE("profile distance: zero for the same profile, the offset for a shifted one") {
  const UniformGrid g{0.0, 0.25, 321};  // 0..80
  std::vector<double> v(g.n);
  for (std::size_t k = 0; k < g.n; ++k) v[k] = 0.5 * std::exp(-std::pow((g.z(k) - 8.0) / 3.0, 2));
  Histogram h{0.0, 0.5, {}};
  for (int k = 0; k < 160; ++k) h.values.push_back(bin_average(g, v, h.lower(k), h.upper(k)));
  const ProfileDistance same = profile_distance(h, g, v);
  CHECK(same.bins == 80);  // 0..40 in bins of 0.5
  CHECK(same.max_abs < 1e-15);
  for (auto& x : h.values) x += 0.03;
  h.values[20] += 0.02;  // bin [10, 10.5]
  const ProfileDistance off = profile_distance(h, g, v);
  CHECK(off.max_abs == doctest::Approx(0.05));
  CHECK(off.z_at_max == doctest::Approx(10.25));
  CHECK(off.mean_abs == doctest::Approx(0.03 + 0.02 / 80));
}
