#pragma once
// Plain height profiles, the common currency of both methods (docs/architecture.md):
// values on a uniform grid of nodes z_k = z0 + k dz, k = 0..n-1.

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"

namespace shaken::analysis {

struct UniformGrid {
  double z0 = 0.0;
  double dz = 1.0;
  std::size_t n = 0;

  double z(std::size_t k) const noexcept { return z0 + dz * static_cast<double>(k); }
  double z_last() const noexcept { return z(n == 0 ? 0 : n - 1); }

  void validate() const {
    require_finite("z0", z0);
    require_positive("dz", dz);
    if (n < 2) throw InvalidParameter("n", std::to_string(n), "[2, inf) grid nodes");
  }
};

/// Piecewise-linear interpolation of nodal values at height z; `outside` beyond the
/// grid's ends.
inline double interpolate(const UniformGrid& g, const std::vector<double>& v, double z,
                          double outside = 0.0) {
  const double s = (z - g.z0) / g.dz;
  if (!(s >= 0.0) || s > static_cast<double>(g.n - 1)) return outside;
  const auto k = std::min(static_cast<std::size_t>(s), g.n - 2);
  const double w = s - static_cast<double>(k);
  return (1.0 - w) * v[k] + w * v[k + 1];
}

/// Mean of the piecewise-linear interpolant of nodal values over [a, b] (exact integral
/// of the interpolant; zero outside the grid). Used to compare a continuum profile with
/// MD histogram bins, which count centres over a bin's width.
inline double bin_average(const UniformGrid& g, const std::vector<double>& v, double a,
                          double b) {
  if (!(b > a)) return interpolate(g, v, a);
  double lo = std::max(a, g.z0), hi = std::min(b, g.z_last());
  if (!(hi > lo)) return 0.0;
  double integral = 0.0;
  // Break [lo, hi] at the grid nodes; on each piece the interpolant is linear, so the
  // trapezoid rule is exact.
  double x0 = lo, f0 = interpolate(g, v, lo);
  auto k = static_cast<std::size_t>(std::floor((lo - g.z0) / g.dz)) + 1;
  for (; k < g.n && g.z(k) < hi; ++k) {
    const double x1 = g.z(k), f1 = v[k];
    integral += 0.5 * (f0 + f1) * (x1 - x0);
    x0 = x1;
    f0 = f1;
  }
  integral += 0.5 * (f0 + interpolate(g, v, hi)) * (hi - x0);
  return integral / (b - a);
}

}  // namespace shaken::analysis
