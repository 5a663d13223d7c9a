#pragma once
// Distance between two ν(z) profiles (the MD-vs-continuum measure, physics.md §6.12):
// the maximum and the mean absolute difference over bins covering 0 <= z <= z_top (40σ).
// Histogram data (MD) are compared bin by bin with the bin average of the other
// profile's piecewise-linear interpolant, so both describe the same slab of the layer.

#include <algorithm>
#include <cmath>
#include <vector>

#include "shaken/analysis/profile.hpp"

namespace shaken::analysis {

/// A histogram: values[k] is the mean over [edge0 + k width, edge0 + (k+1) width].
struct Histogram {
  double edge0 = 0.0;
  double width = 0.5;
  std::vector<double> values;

  double lower(std::size_t k) const noexcept { return edge0 + width * static_cast<double>(k); }
  double upper(std::size_t k) const noexcept { return lower(k) + width; }
  double centre(std::size_t k) const noexcept { return lower(k) + 0.5 * width; }
};

struct ProfileDistance {
  double max_abs = 0.0;
  double mean_abs = 0.0;
  double z_at_max = 0.0;   ///< centre of the bin with the largest difference
  std::size_t bins = 0;
};

/// Distance between histogram `h` and nodal profile (`g`, `v`) over bins lying inside
/// [z_bottom, z_top].
inline ProfileDistance profile_distance(const Histogram& h, const UniformGrid& g,
                                        const std::vector<double>& v, double z_bottom = 0.0,
                                        double z_top = 40.0) {
  ProfileDistance d;
  double sum = 0.0;
  for (std::size_t k = 0; k < h.values.size(); ++k) {
    if (h.lower(k) < z_bottom - 1e-12 || h.upper(k) > z_top + 1e-12) continue;
    const double diff = std::abs(h.values[k] - bin_average(g, v, h.lower(k), h.upper(k)));
    sum += diff;
    ++d.bins;
    if (diff > d.max_abs) {
      d.max_abs = diff;
      d.z_at_max = h.centre(k);
    }
  }
  if (d.bins > 0) d.mean_abs = sum / static_cast<double>(d.bins);
  return d;
}

}  // namespace shaken::analysis
