#pragma once
// Save/load of a continuum solver's state (hydro::State<GridDim>: fields, clock, controller
// Δt, step count, mass target, stress integrals) and of the diagnostic counters a run's
// manifest reports (hydro::Diagnostics) in a checkpoint payload (io/checkpoint.hpp).
//
// Layout of put_hydro_state, in this order (part of every "hydro/<GridDim>/<scheme>/..."
// checkpoint kind: changing it means a new kind, or old checkpoints stop loading):
//   fields[0..GridDim+2)      each a vector<double>
//   time, dt                  double
//   steps                     uint64
//   mass_target, plate_stress_integral, ceiling_stress_integral, stress_time   double
// and of put_hydro_counters:
//   max_abs_mass_correction, last_mass_correction   double
//   negative_T, density_floor                       the raw bytes of hydro::Event
//
// Written over the public members only (no hydro header is included here).

#include <cstdint>
#include <vector>

#include "shaken/io/checkpoint.hpp"

namespace shaken::io {

template <class State>
void put_hydro_state(BinaryWriter& w, const State& st) {
  for (const auto& f : st.fields) w.put(std::vector<double>(f.begin(), f.end()));
  w.put(st.time);
  w.put(st.dt);
  w.put(st.steps);
  w.put(st.mass_target);
  w.put(st.plate_stress_integral);
  w.put(st.ceiling_stress_integral);
  w.put(st.stress_time);
}

/// Reads what put_hydro_state wrote into `st` (whose fields are resized to what was saved;
/// the solver's restore() checks them).
template <class State>
void get_hydro_state(BinaryReader& r, State& st) {
  for (auto& f : st.fields) {
    const auto v = r.get_vector<double>();
    f.assign(v.begin(), v.end());
  }
  st.time = r.get<double>();
  st.dt = r.get<double>();
  st.steps = r.get<std::uint64_t>();
  st.mass_target = r.get<double>();
  st.plate_stress_integral = r.get<double>();
  st.ceiling_stress_integral = r.get<double>();
  st.stress_time = r.get<double>();
}

/// The diagnostic counters a resumed run carries on (the rest of hydro::Diagnostics
/// describes the last step only, or is reset at sampling).
template <class Diagnostics>
void put_hydro_counters(BinaryWriter& w, const Diagnostics& d) {
  w.put(d.max_abs_mass_correction);
  w.put(d.last_mass_correction);
  w.put(d.negative_T);
  w.put(d.density_floor);
}

/// Reads what put_hydro_counters wrote into those members of `d`, leaving the others.
template <class Diagnostics>
void get_hydro_counters(BinaryReader& r, Diagnostics& d) {
  d.max_abs_mass_correction = r.get<double>();
  d.last_mass_correction = r.get<double>();
  d.negative_T = r.get<decltype(d.negative_T)>();
  d.density_floor = r.get<decltype(d.density_floor)>();
}

/// Copies those members from `from` to `to` (a resumed run reads them before its solver
/// exists, and sets them after the solver restored its state).
template <class Diagnostics>
void copy_hydro_counters(const Diagnostics& from, Diagnostics& to) {
  to.max_abs_mass_correction = from.max_abs_mass_correction;
  to.last_mass_correction = from.last_mass_correction;
  to.negative_T = from.negative_T;
  to.density_floor = from.density_floor;
}

}  // namespace shaken::io
