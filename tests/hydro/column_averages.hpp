#pragma once
// Time averages of a column run as the study samples it (physics.md §5.2-§5.3): the lab-frame
// ν(Z) on Z_k = k ΔZ, ΔZ = 0.25, Z <= 40, and z̄_max from a 3-point parabola, over 8 samples
// per cycle; and the largest difference of two such profiles. Shared by the continuum's
// cross-checks (test_m_vs_r.cpp, test_imex_vs_explicit.cpp).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "shaken/hydro.hpp"

namespace column_averages {

struct Averages {
  std::vector<double> nu;  // lab frame, Z_k = k ΔZ, ΔZ = 0.25, Z <= 40
  double zmax = 0.0;
  double seconds = 0.0;
  std::uint64_t steps = 0;
};

inline double interp(const shaken::analysis::Profile& h, double z) {
  const double x = (z - h.grid.z0) / h.grid.dz;
  if (x <= 0.0) return h.nu.front();
  const std::size_t k = static_cast<std::size_t>(x);
  if (k + 1 >= h.nu.size()) return h.nu.back();
  const double w = x - static_cast<double>(k);
  return (1.0 - w) * h.nu[k] + w * h.nu[k + 1];
}

inline double zmax_lab(const shaken::analysis::Profile& h) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < h.nu.size(); ++i)
    if (h.nu[i] > h.nu[k]) k = i;
  double z = h.grid.z0 + static_cast<double>(k) * h.grid.dz;
  if (k > 0 && k + 1 < h.nu.size()) {
    const double a = h.nu[k - 1], b = h.nu[k], c = h.nu[k + 1];
    const double den = a - 2 * b + c;
    if (den != 0.0) z += h.grid.dz * (a - c) / (2.0 * den);
  }
  return z + h.plate_z;
}

template <class S>
Averages sample(S& s, double f, int first_cycle, int cycles) {
  Averages out;
  const int nZ = 161;
  out.nu.assign(nZ, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint64_t steps0 = s.steps();
  s.advance_to(first_cycle / f);
  int count = 0;
  for (int j = 0; j < 8 * cycles; ++j) {
    s.advance_to((first_cycle + j / 8.0) / f);
    const auto h = s.profile();
    for (int k = 0; k < nZ; ++k) {
      const double Z = 0.25 * k;
      out.nu[k] += Z >= h.plate_z ? interp(h, Z - h.plate_z) : 0.0;
    }
    out.zmax += zmax_lab(h);
    ++count;
  }
  for (double& v : out.nu) v /= count;
  out.zmax /= count;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.steps = s.steps() - steps0;
  return out;
}

/// max |ν_x − ν_y| over the heights Z_k >= z_from.
inline double max_dnu(const Averages& x, const Averages& y, double z_from = 0.0) {
  double d = 0.0;
  for (std::size_t k = 0; k < x.nu.size(); ++k)
    if (0.25 * static_cast<double>(k) >= z_from) d = std::max(d, std::abs(x.nu[k] - y.nu[k]));
  return d;
}

}  // namespace column_averages
