#pragma once
// Initial state (physics.md §2.6): N particles on a slightly dilated lattice, without
// overlap, with Gaussian velocities of temperature T0 from a seeded generator and zero
// centre-of-mass velocity. The same seed gives the same state.
//
// * With walls (plate and ceiling): horizontal rows of floor(L/spacing) sites per axis,
//   stacked with vertical spacing `spacing` from just above the plate's highest point.
// * Periodic box: a lattice of ceil((N)^(1/d))-ish sites per axis spread uniformly over
//   the box (spacing L/k ≥ 1 is required, otherwise InvalidParameter).
// N itself comes from the layer (core Layer::from_poured_depth converts H to N).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/core/layer.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

struct PourOptions {
  double spacing = 1.05;       ///< lattice spacing for the layer above the plate
  double temperature = 1.0;    ///< T0 (per degree of freedom)
  std::uint64_t seed = 1;
  double floor = 0.0;          ///< highest plate position (2A); the first row sits above it
  bool periodic_vertical = false;
  /// the upper wall's height when it is below layer.height (a lid: Walls::top())
  double ceiling = std::numeric_limits<double>::infinity();
};

/// The sites particles are poured on: k[a] sites of spacing step[a] from origin[a] per axis,
/// and with `centred` a second site at the cell's centre (body-centred basis).
template <int Dim>
struct PourLattice {
  std::array<std::int64_t, Dim> k{};
  std::array<double, Dim> step{}, origin{};
  bool centred = false;
};

/// Fully periodic box: simple cubic if its spacing is >= 1; otherwise body-centred
/// (nearest distance a sqrt(d)/2), which fits up to packing fraction 0.68 in 3-D and 0.785
/// in 2-D.
template <int Dim>
PourLattice<Dim> bulk_lattice(const std::array<double, Dim>& len, std::int64_t N) {
  PourLattice<Dim> l;
  auto& k = l.k;
  double vol = 1.0;
  for (double L : len) vol *= L;
  auto fill = [&](double min_cell, int basis) {
    std::int64_t total = basis;
    for (int a = 0; a < Dim; ++a) {
      k[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(len[a] / min_cell)));
      total *= k[a];
    }
    return total;
  };
  const double a0 = std::pow(vol / static_cast<double>(N), 1.0 / Dim);
  std::int64_t total = 1;
  for (int a = 0; a < Dim; ++a) {
    k[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(len[a] / a0 - 1e-9)));
    total *= k[a];
  }
  while (total < N) {  // grow the axis with the largest spacing
    int best = 0;
    for (int a = 1; a < Dim; ++a)
      if (len[a] / k[a] > len[best] / k[best]) best = a;
    total = total / k[best] * (k[best] + 1);
    ++k[best];
  }
  bool fits = true;
  for (int a = 0; a < Dim; ++a) fits = fits && len[a] / static_cast<double>(k[a]) >= 1.0 + 1e-9;
  if (!fits && Dim > 1) {
    const double cell = 2.0 / std::sqrt(static_cast<double>(Dim)) * (1.0 + 1e-9);
    if (fill(cell, 2) >= N) l.centred = true;
  }
  for (int a = 0; a < Dim; ++a) {
    l.step[a] = len[a] / static_cast<double>(k[a]);
    l.origin[a] = 0.5 * l.step[a];
    if (!l.centred && l.step[a] < 1.0 + 1e-9)
      throw InvalidParameter("N", std::to_string(N),
                             "a count that fits on a lattice of spacing >= 1 in this box");
  }
  return l;
}

/// A layer above the plate: rows of spacing opt.spacing from opt.floor up, below the lower
/// of layer.height and opt.ceiling.
template <int Dim>
PourLattice<Dim> layer_lattice(const std::array<double, Dim>& len, std::int64_t N,
                               double height, const PourOptions& opt) {
  PourLattice<Dim> l;
  std::int64_t per_row = 1;
  for (int a = 0; a < Dim - 1; ++a) {
    l.k[a] = static_cast<std::int64_t>(std::floor(len[a] / opt.spacing));
    if (l.k[a] < 1) throw InvalidParameter("spacing", opt.spacing, "at most the box width");
    l.step[a] = len[a] / static_cast<double>(l.k[a]);
    l.origin[a] = 0.5 * l.step[a];
    per_row *= l.k[a];
  }
  l.k[Dim - 1] = (N + per_row - 1) / per_row;
  l.step[Dim - 1] = opt.spacing;
  l.origin[Dim - 1] = opt.floor + 0.5 + (opt.spacing - 1.0);
  const double top =
      l.origin[Dim - 1] + l.step[Dim - 1] * static_cast<double>(l.k[Dim - 1] - 1) + 0.5;
  if (top > std::min(height, opt.ceiling))
    throw InvalidParameter("N", std::to_string(N),
                           "a count whose lattice fits below the ceiling (needs height >= " +
                               InvalidParameter::format(top) + ")");
  return l;
}

/// Maxwellian velocities of zero mean, rescaled to exactly T0 (N d degrees of freedom
/// minus the d fixed by the zero mean); every particle's local time 0.
template <int Dim>
void draw_velocities(std::vector<ParticleState<Dim>>& ps, double temperature, std::uint64_t seed) {
  const std::int64_t N = static_cast<std::int64_t>(ps.size());
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Vec<Dim> mean = Vec<Dim>::Zero();
  for (auto& p : ps) {
    for (int a = 0; a < Dim; ++a) p.v[a] = normal(gen);
    mean += p.v;
  }
  mean /= static_cast<double>(N);
  double ke = 0.0;
  for (auto& p : ps) {
    p.v -= mean;
    ke += p.v.squaredNorm();
  }
  const double dof = static_cast<double>(Dim) * static_cast<double>(std::max<std::int64_t>(1, N - 1));
  const double scale = ke > 0.0 ? std::sqrt(temperature * dof / ke) : 0.0;
  for (auto& p : ps) {
    p.v *= scale;
    p.t = 0.0;
  }
}

template <int Dim>
std::vector<ParticleState<Dim>> pour(const Layer<Dim>& layer, const PourOptions& opt) {
  layer.validate();
  require_range("spacing", opt.spacing, 1.0, 100.0, Bounds::open_closed);
  require_non_negative("temperature", opt.temperature);
  const std::int64_t N = layer.N;
  std::vector<ParticleState<Dim>> ps(static_cast<std::size_t>(N));
  std::array<double, Dim> len{};
  for (int a = 0; a < Dim - 1; ++a) len[a] = layer.box[a];
  len[Dim - 1] = layer.height;
  const PourLattice<Dim> l = opt.periodic_vertical ? bulk_lattice<Dim>(len, N)
                                                   : layer_lattice<Dim>(len, N, layer.height, opt);
  for (std::int64_t n = 0; n < N; ++n) {
    std::int64_t rem = l.centred ? n / 2 : n;
    const double shift = (l.centred && n % 2 == 1) ? 0.5 : 0.0;
    for (int a = 0; a < Dim; ++a) {
      const std::int64_t c = rem % l.k[a];
      rem /= l.k[a];
      ps[n].r[a] = l.origin[a] + l.step[a] * (static_cast<double>(c) + shift);
      if (ps[n].r[a] >= len[a]) ps[n].r[a] -= len[a];
    }
  }
  draw_velocities(ps, opt.temperature, opt.seed);
  return ps;
}

}  // namespace shaken::md
