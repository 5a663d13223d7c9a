#pragma once
// Checks of the continuum solver's parameters and of a saved state, kept out of solver.hpp:
// each throws InvalidParameter naming the first bad value.

#include <cmath>
#include <cstddef>
#include <string>
#include <variant>

#include "shaken/core/error.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/params.hpp"

namespace shaken::hydro {

/// The solver's parameters (Solver's constructor); `nodes_on_walls`: the scheme puts grid
/// nodes on both walls (scheme R), so the vertical count is Lz/dz + 1.
template <int GridDim, class Model>
void validate_params(const Params<GridDim, Model>& p, bool nodes_on_walls) {
  p.stall.validate("stall");
  require_non_negative("g", p.g);
  require_positive("Lz", p.Lz);
  require_positive("dz", p.dz);
  const double nzr = p.Lz / p.dz;
  if (std::abs(nzr - std::round(nzr)) > 1e-9 * nzr)
    throw InvalidParameter("dz", p.dz, "a divisor of Lz = " + InvalidParameter::format(p.Lz));
  const int min_nz = 5;
  if (std::round(nzr) + (nodes_on_walls ? 1 : 0) < min_nz)
    throw InvalidParameter("dz", p.dz,
                           "<= Lz/" + std::to_string(min_nz) + " (the stencil needs " +
                               std::to_string(min_nz) + " vertical points)");
  static const char* box_names[] = {"box[0]", "box[1]"};
  static const char* dx_names[] = {"dx[0]", "dx[1]"};
  for (int a = 0; a < GridDim - 1; ++a) {
    require_positive(box_names[a], p.box[a]);
    require_positive(dx_names[a], p.dx[a]);
    const double r = p.box[a] / p.dx[a];
    if (std::abs(r - std::round(r)) > 1e-9 * r)
      throw InvalidParameter(dx_names[a], p.dx[a], "a divisor of the box size");
    if (std::round(r) < 3)
      throw InvalidParameter(dx_names[a], p.dx[a], "<= box/3 (3 points per periodic axis)");
  }
  if (p.shaking) {
    require_positive("Gamma", p.shaking->Gamma);
    require_positive("f", p.shaking->frequency);
    require_non_negative("A", p.shaking->amplitude);
    require_positive("omega", p.shaking->omega);
    require_finite("ft0", p.ft0);
  }
  Model::validate(p.model);
  if (p.threads < 0) throw InvalidParameter("threads", p.threads, "[0, inf)");
  const auto& r = p.reference;
  require_positive("reference.dt_initial", r.dt_initial);
  require_positive("reference.dt_min", r.dt_min);
  require_range("reference.dt_max", r.dt_max, r.dt_min, 1e3, Bounds::closed);
  require_non_negative("reference.dt_growth", r.dt_growth);
  require_positive("reference.c_diffusive", r.c_diffusive);
  require_range("reference.density_dissipation", r.density_dissipation, 0.0, 0.25,
                Bounds::closed);
  require_range("reference.horizontal_density_dissipation", r.horizontal_density_dissipation,
                0.0, 0.25, Bounds::closed);
  require_range("reference.velocity_temperature_dissipation",
                r.velocity_temperature_dissipation, 0.0, 0.25, Bounds::closed);
  require_range("reference.temperature_sensor_dissipation", r.temperature_sensor_dissipation,
                0.0, 0.5, Bounds::closed);
  require_range("reference.c_diffusive_compact", r.c_diffusive_compact, 0.0, 3.0 / 14.0,
                Bounds::open_closed);
  require_positive("reference.c_advective", r.c_advective);
  require_positive("reference.c_cooling", r.c_cooling);
  require_positive("reference.density_floor", r.density_floor);
  require_positive("muscl.cfl", p.muscl.cfl);
  require_positive("muscl.dt_max", p.muscl.dt_max);
  require_positive("muscl.density_floor", p.muscl.density_floor);
  if (const auto* l = std::get_if<InitialLayer>(&p.initial)) {
    require_positive("column_mass", p.column_mass);
    require_positive("initial.T", l->T);
    require_finite("initial.uz", l->uz);
  } else if (const auto* u = std::get_if<InitialUniform>(&p.initial)) {
    require_positive("initial.n", u->n);
    require_non_negative("initial.T", u->T);
    require_finite("initial.uz", u->uz);
  } else if (const auto* t = std::get_if<InitialTable>(&p.initial)) {
    if (t->z.size() < 2 || t->n.size() != t->z.size() || t->T.size() != t->z.size() ||
        (!t->uz.empty() && t->uz.size() != t->z.size()))
      throw InvalidParameter("initial table", std::to_string(t->z.size()) + " rows",
                             "at least 2 rows, equal column lengths");
    for (std::size_t i = 1; i < t->z.size(); ++i)
      if (!(t->z[i] > t->z[i - 1]))
        throw InvalidParameter("initial table z", t->z[i], "strictly increasing heights");
    if (t->renormalise) require_positive("column_mass", p.column_mass);
  }
}

/// The largest clock a state may hold: ulp(10^9) = 1.2e-7, still far below any step.
inline constexpr double max_state_time = 1e9;
/// A saved state against a grid of N nodes (Solver::restore).
template <int GridDim>
void validate_state(const State<GridDim>& s, std::size_t N) {
  for (const auto& f : s.fields)
    if (f.size() != N)
      throw InvalidParameter("state", std::to_string(f.size()) + " values per field",
                             std::to_string(N) + " (the grid size)");
  for (std::size_t k = 0; k < s.fields.size(); ++k)
    for (std::size_t i = 0; i < N; ++i) {
      const double v = s.fields[k][i];
      if (!(std::isfinite(v) && (k != 0 || v >= 0.0)))
        throw InvalidParameter("state.fields[" + std::to_string(k) + "][" + std::to_string(i) + "]",
                               v, k == 0 ? "[0, inf)" : "finite values");
    }
  require_range("state.time", s.time, -max_state_time, max_state_time, Bounds::closed);  // t₀ < 0
  require_range("state.dt", s.dt, 0.0, max_state_time, Bounds::closed);
  require_finite("state.mass_target", s.mass_target);
  require_finite("state.plate_stress_integral", s.plate_stress_integral);
  require_finite("state.ceiling_stress_integral", s.ceiling_stress_integral);
  require_range("state.stress_time", s.stress_time, 0.0, max_state_time, Bounds::closed);
}

}  // namespace shaken::hydro
