#pragma once
// `shake hydro`'s options as the continuum solver's parameters (shake_hydro_impl.hpp).

#include <shaken/core/layer.hpp>
#include <shaken/core/shaking.hpp>
#include <shaken/hydro/model.hpp>

#include "options.hpp"

namespace shake {

/// Column mass M = N/(Lx Ly) of the MD layer with the same box and poured depth, so that
/// both methods simulate the same amount of material (4.7748 for the reference layer).
inline double column_mass_of(const HydroOptions& o) {
  return shaken::Layer<3>::from_poured_depth({o.Lx, o.Ly}, o.Lz, o.H).column_density();
}

/// The solver's parameters from the options.
template <int GD, class Params>
Params hydro_params_of(const HydroOptions& o, const shaken::Shaking& s) {
  namespace hy = shaken::hydro;
  Params p;
  p.shaking = s;
  p.column_mass = column_mass_of(o);
  p.Lz = o.Lz;
  p.dz = o.dz;
  if constexpr (GD >= 2) {
    p.box[0] = o.Lx;
    p.dx[0] = o.dx;
  }
  if constexpr (GD >= 3) {
    p.box[1] = o.Ly;
    p.dx[1] = o.dx;
  }
  p.model.e = o.e;
  p.model.pressure_factor =
      o.pressure_factor == "two" ? hy::model::PressureFactor::two : hy::model::PressureFactor::one_plus_e;
  p.model.transport = o.transport == "reference" ? hy::model::Transport::reference : hy::model::Transport::enskog_full;
  p.model.restitution_T_dependence = o.e_T;
  p.reference.horizontal_density_dissipation = o.horizontal_dissipation;
  if (o.smoothing != "default") p.reference.smoothing = p.muscl.smoothing = o.smoothing == "on";
  p.reference.momentum_conserving_smoothing = o.conservative_smoothing;
  p.reference.renormalise_mass = o.renormalise_mass;
  p.reference.density_dissipation_at_walls = o.dissipation_at_walls;
  p.reference.compact_vertical_diffusion = o.compact_diffusion;
  p.reference.velocity_temperature_dissipation = o.ut_dissipation;
  p.reference.temperature_sensor_dissipation = o.t_sensor_dissipation;
  p.seed = o.seed;
  p.ft0 = -0.25;  // physics.md §4.6: a quarter period before a plate minimum
  p.threads = o.threads;
  return p;
}

}  // namespace shake
