#pragma once
// Reusable configuration check: no overlapping pair, no particle below the plate or above
// the ceiling (beyond a tolerance). Independent of the cell list: a sweep over particles
// sorted along the last axis, with minimum-image distances on periodic axes.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <span>
#include <vector>

#include "shaken/core/layer.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

struct ConfigurationReport {
  double max_overlap = 0.0;      ///< max over pairs of σ − |r_ij| (≤ 0 if none overlap)
  double max_below_plate = 0.0;  ///< max of z_p + σ/2 − z (≤ 0 if fine), walls only
  double max_above_ceiling = 0.0;  ///< max of z + σ/2 − height, walls only
  bool ok(double tol = 1e-9) const noexcept {
    return max_overlap <= tol && max_below_plate <= tol && max_above_ceiling <= tol;
  }
};

/// Checks particles (lazy states) advanced to time t. periodic_vertical: bulk box.
template <int Dim>
ConfigurationReport check_configuration(std::span<const ParticleState<Dim>> lazy, double t,
                                        const Layer<Dim>& layer, const Plate& plate, double g,
                                        bool periodic_vertical) {
  std::vector<Vec<Dim>> r(lazy.size());
  for (std::size_t n = 0; n < lazy.size(); ++n) r[n] = advanced(lazy[n], t, g).r;
  ConfigurationReport rep;
  rep.max_overlap = -1e300;
  rep.max_below_plate = -1e300;
  rep.max_above_ceiling = -1e300;
  std::array<double, Dim> len{};
  for (int a = 0; a < Dim - 1; ++a) len[a] = layer.box[a];
  len[Dim - 1] = layer.height;
  auto dist2 = [&](std::size_t i, std::size_t j) {
    double s = 0.0;
    for (int a = 0; a < Dim; ++a) {
      double d = r[i][a] - r[j][a];
      if (a < Dim - 1 || periodic_vertical) d -= len[a] * std::nearbyint(d / len[a]);
      s += d * d;
    }
    return s;
  };
  const int z = Dim - 1;
  std::vector<std::size_t> order(r.size());
  std::iota(order.begin(), order.end(), 0);
  auto zw = [&](std::size_t i) {
    double v = r[i][z];
    if (periodic_vertical) v -= len[z] * std::floor(v / len[z]);
    return v;
  };
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return zw(a) < zw(b); });
  const std::size_t n = order.size();
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < n && zw(order[b]) - zw(i) < 1.0 + 1e-6; ++b)
      rep.max_overlap = std::max(rep.max_overlap, 1.0 - std::sqrt(dist2(i, order[b])));
    if (periodic_vertical)
      for (std::size_t b = 0; b < a && zw(order[b]) + len[z] - zw(i) < 1.0 + 1e-6; ++b)
        rep.max_overlap = std::max(rep.max_overlap, 1.0 - std::sqrt(dist2(i, order[b])));
    if (!periodic_vertical) {
      rep.max_below_plate = std::max(rep.max_below_plate, plate.position(t) + 0.5 - r[i][z]);
      rep.max_above_ceiling = std::max(rep.max_above_ceiling, r[i][z] + 0.5 - layer.height);
    }
  }
  return rep;
}

/// Convenience overload for a simulator.
template <class Sim>
ConfigurationReport check_configuration(const Sim& sim) {
  return check_configuration<Sim::dim>(sim.particles(), sim.time(), sim.params().layer,
                                       sim.plate(), sim.gravity(), Sim::periodic_vertical);
}

}  // namespace shaken::md
