#pragma once
// Synthetic horizontal fields for the pattern kernels' tests (test_pattern*.cpp): plane
// waves, their sums and Gaussian noise on a PatternGrid, stored f[ix ny + iy].
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include "shaken/analysis/pattern.hpp"

namespace pattern_fields {
using shaken::analysis::PatternGrid;
inline constexpr double two_pi = 2.0 * std::numbers::pi;

/// f(x, y) sampled at x = ix Lx/nx, y = iy Ly/ny.
template <class F>
std::vector<double> sample(const PatternGrid& g, F f) {
  std::vector<double> v(static_cast<std::size_t>(g.size()));
  for (int ix = 0; ix < g.nx; ++ix)
    for (int iy = 0; iy < g.ny; ++iy)
      v[static_cast<std::size_t>(ix * g.ny + iy)] = f(ix * g.Lx / g.nx, iy * g.Ly / g.ny);
  return v;
}

/// a cos(kx x + ky y + phi) with k = 2π (mx/Lx, my/Ly), mx, my possibly non-integer.
inline std::vector<double> plane(const PatternGrid& g, double a, double mx, double my,
                                 double phi = 0.4) {
  return sample(g, [&](double x, double y) {
    return a * std::cos(two_pi * (mx * x / g.Lx + (g.ny > 1 ? my * y / g.Ly : 0.0)) + phi);
  });
}

/// Independent Gaussians of standard deviation sigma, one per bin.
inline std::vector<double> noise(const PatternGrid& g, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  std::vector<double> v(static_cast<std::size_t>(g.size()));
  for (double& x : v) x = n(rng);
  return v;
}

inline std::vector<double> operator+(std::vector<double> a, const std::vector<double>& b) {
  for (std::size_t j = 0; j < a.size(); ++j) a[j] += b[j];
  return a;
}

inline std::vector<double> operator*(double c, std::vector<double> a) {
  for (double& x : a) x *= c;
  return a;
}
}  // namespace pattern_fields
