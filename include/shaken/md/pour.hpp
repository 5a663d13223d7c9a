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
};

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
  std::array<std::int64_t, Dim> k{};
  std::array<double, Dim> step{}, origin{};
  bool centred = false;  // body-centred basis (two sites per lattice cell)
  if (opt.periodic_vertical) {
    // Simple cubic if its spacing is >= 1; otherwise body-centred (nearest distance
    // a sqrt(d)/2), which fits up to packing fraction 0.68 in 3-D and 0.785 in 2-D.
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
      if (fill(cell, 2) >= N) centred = true;
    }
    for (int a = 0; a < Dim; ++a) {
      step[a] = len[a] / static_cast<double>(k[a]);
      origin[a] = 0.5 * step[a];
      if (!centred && step[a] < 1.0 + 1e-9)
        throw InvalidParameter("N", std::to_string(N),
                               "a count that fits on a lattice of spacing >= 1 in this box");
    }
  } else {
    std::int64_t per_row = 1;
    for (int a = 0; a < Dim - 1; ++a) {
      k[a] = static_cast<std::int64_t>(std::floor(len[a] / opt.spacing));
      if (k[a] < 1) throw InvalidParameter("spacing", opt.spacing, "at most the box width");
      step[a] = len[a] / static_cast<double>(k[a]);
      origin[a] = 0.5 * step[a];
      per_row *= k[a];
    }
    k[Dim - 1] = (N + per_row - 1) / per_row;
    step[Dim - 1] = opt.spacing;
    origin[Dim - 1] = opt.floor + 0.5 + (opt.spacing - 1.0);
    const double top = origin[Dim - 1] + step[Dim - 1] * static_cast<double>(k[Dim - 1] - 1) + 0.5;
    if (top > layer.height)
      throw InvalidParameter("N", std::to_string(N),
                             "a count whose lattice fits below the ceiling (needs height >= " +
                                 InvalidParameter::format(top) + ")");
  }
  for (std::int64_t n = 0; n < N; ++n) {
    std::int64_t rem = centred ? n / 2 : n;
    const double shift = (centred && n % 2 == 1) ? 0.5 : 0.0;
    for (int a = 0; a < Dim; ++a) {
      const std::int64_t c = rem % k[a];
      rem /= k[a];
      ps[n].r[a] = origin[a] + step[a] * (static_cast<double>(c) + shift);
      if (ps[n].r[a] >= len[a]) ps[n].r[a] -= len[a];
    }
  }
  std::mt19937_64 gen(opt.seed);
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
  // Rescale to exactly T0 (N d degrees of freedom minus the d fixed by the zero mean).
  const double dof = static_cast<double>(Dim) * static_cast<double>(std::max<std::int64_t>(1, N - 1));
  const double scale = ke > 0.0 ? std::sqrt(opt.temperature * dof / ke) : 0.0;
  for (auto& p : ps) {
    p.v *= scale;
    p.t = 0.0;
  }
  return ps;
}

}  // namespace shaken::md
