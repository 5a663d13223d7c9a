#pragma once
// The fields of a continuum solver's state (hydro::State<GridDim>: fields, clock, controller
// Δt, step count, mass target, stress integrals) and of the diagnostic counters a run's
// manifest reports (hydro::Diagnostics) in a checkpoint payload (io/fields.hpp).
//
// Layout of hydro_state_fields, in this order (part of every "hydro/<GridDim>/<scheme>/..."
// checkpoint kind: changing it means a new kind, or old checkpoints stop loading):
//   fields[0..GridDim+2)      each a vector<double>
//   time, dt                  double
//   steps                     uint64
//   mass_target, plate_stress_integral, ceiling_stress_integral, stress_time   double
// and of hydro_counter_fields:
//   max_abs_mass_correction, last_mass_correction   double
//   negative_T, density_floor                       the raw bytes of hydro::Event
//   step_limits                                     the raw bytes of hydro::StepLimitCounts
//
// Written over the public members only (no hydro header is included here).

#include "shaken/io/fields.hpp"

namespace shaken::io {

/// The members of `st` in payload order, through `io` (io::Save or io::Load; State const
/// when saving). Loading resizes the fields to what was saved; the solver's restore()
/// checks them.
template <class Io, class State>
void hydro_state_fields(Io& io, State& st) {
  for (auto& f : st.fields) io(f);
  io(st.time);
  io(st.dt);
  io(st.steps);
  io(st.mass_target);
  io(st.plate_stress_integral);
  io(st.ceiling_stress_integral);
  io(st.stress_time);
}

/// The diagnostic counters a resumed run carries on, through `io` (the rest of
/// hydro::Diagnostics describes the last step only, or is reset at sampling).
template <class Io, class Diagnostics>
void hydro_counter_fields(Io& io, Diagnostics& d) {
  io(d.max_abs_mass_correction);
  io(d.last_mass_correction);
  io(d.negative_T);
  io(d.density_floor);
  io(d.step_limits);
}

/// Copies those counters from `from` to `to`, leaving the other members (a resumed run
/// reads them before its solver restores its state, and sets them after).
template <class Diagnostics>
void copy_hydro_counters(const Diagnostics& from, Diagnostics& to) {
  copy_fields(from, to, [](auto& io, auto& d) { hydro_counter_fields(io, d); });
}

}  // namespace shaken::io
