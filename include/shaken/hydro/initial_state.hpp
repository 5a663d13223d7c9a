#pragma once
// The continuum's initial states (Params::initial; physics.md §4.6): the solver's
// constructor sets them through set_initial_state, on either scheme's engine.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <variant>
#include <vector>

#include "shaken/hydro/params.hpp"

namespace shaken::hydro::detail {

/// Linear interpolation of the table (x, y) at z, constant beyond its ends.
inline double interp(const std::vector<double>& x, const std::vector<double>& y, double z) {
  if (z <= x.front()) return y.front();
  if (z >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), z);
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  const double w = (z - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

/// Standard normal numbers by Box–Muller on a 64-bit Mersenne Twister (portable).
struct Normal {
  std::mt19937_64 rng;
  double spare = 0.0;
  bool has_spare = false;
  double uniform() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  double operator()() {
    if (has_spare) {
      has_spare = false;
      return spare;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }
};

/// The initial condition of Params::initial (the layer of physics.md §4.6 with its lateral
/// noise, a uniform state or a table), at time t0, on any engine (Solver's constructor).
template <int GridDim, class Engine, class P>
void set_initial_state(Engine& engine, const P& prm, double t0) {
  const auto& g = engine.grid();
  const int nz = g.nz();
  const std::size_t nc = g.columns();
  auto& st = engine.state();
  st.time = t0;
  st.steps = 0;
  std::array<double, GridDim> u{};
  if (const auto* l = std::get_if<InitialLayer>(&prm.initial)) {
    const bool noise = l->noise.value_or(GridDim > 1);
    u[GridDim - 1] = l->uz;
    // The noise perturbs the layer laterally, not its mean depth (docs/hydro.md, "A noised
    // start that failed"): ξ₁, ξ₂ are drawn per column as before (per column: ξ₁, ξ₂,
    // then its node factors) and centred over the columns, and the residue (the node
    // factors' mean 0.995, the plate cutting off low z_bot) is removed by a uniform factor
    // before the §4.4 renormalisation, which then corrects round-off only. That
    // renormalisation puts a deficit on the ν ≈ 0.33 nodes, one or two per edge: it
    // pushed them past close packing (or below 0) for the uncentred ξ's O(10 %) deficits.
    std::vector<double> xi1(nc, 0.0), xi2(nc, 0.0), factor(noise ? g.size() : 0);
    if (noise) {
      Normal normal{std::mt19937_64(prm.seed)};
      double mean1 = 0.0, mean2 = 0.0;
      for (std::size_t c = 0; c < nc; ++c) {
        xi1[c] = normal();
        xi2[c] = normal();
        mean1 += xi1[c];
        mean2 += xi2[c];
        for (int k = 0; k < nz; ++k) factor[c * nz + k] = 0.99 + 0.01 * normal.uniform();
      }
      mean1 /= static_cast<double>(nc);
      mean2 /= static_cast<double>(nc);
      for (std::size_t c = 0; c < nc; ++c) {
        xi1[c] -= mean1;
        xi2[c] -= mean2;
      }
    }
    for (std::size_t c = 0; c < nc; ++c) {
      const double zb = 1.0 + 0.8 * xi1[c], zt = 1.07 + prm.column_mass + 0.8 * xi2[c];
      for (int k = 0; k < nz; ++k) {
        const double z = g.z(k);
        double n = 0.25 * (1.0 - std::tanh(z - zt)) * (1.0 - std::tanh(zb - z)) + 1e-6;
        if (noise) n *= factor[c * nz + k];
        engine.set_primitive(c * nz + k, n, u, l->T);
      }
    }
    if (noise) {
      const double r = prm.column_mass / engine.column_mass();
      for (std::size_t i = 0; i < g.size(); ++i)
        engine.set_primitive(i, r * engine.n_at(i), u, l->T);
    }
    st.mass_target = prm.column_mass;
    engine.renormalise();
  } else if (const auto* un = std::get_if<InitialUniform>(&prm.initial)) {
    u[GridDim - 1] = un->uz;
    for (std::size_t i = 0; i < g.size(); ++i) engine.set_primitive(i, un->n, u, un->T);
    engine.apply_boundary_conditions();
    st.mass_target = engine.column_mass();
  } else {
    const auto& t = std::get<InitialTable>(prm.initial);
    for (std::size_t c = 0; c < nc; ++c)
      for (int k = 0; k < nz; ++k) {
        const double z = g.z(k);
        u[GridDim - 1] = t.uz.empty() ? 0.0 : interp(t.z, t.uz, z);
        engine.set_primitive(c * nz + k, interp(t.z, t.n, z), u, interp(t.z, t.T, z));
      }
    engine.apply_boundary_conditions();
    st.mass_target = engine.column_mass();
    if (t.renormalise) {
      st.mass_target = prm.column_mass;
      engine.renormalise();
    }
  }
  engine.apply_boundary_conditions();
  if constexpr (requires { engine.apply_initial_floors(); }) engine.apply_initial_floors();
}

}  // namespace shaken::hydro::detail
