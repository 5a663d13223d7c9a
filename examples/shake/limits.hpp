#pragma once
// The limits `shake` checks before a run starts (docs/robustness.md, section 6): values the
// engines would take but cannot use, refused with exit 2 and a message naming the option.
#include <cmath>
#include <limits>
#include <string>

#include <shaken/core/dim.hpp>
#include <shaken/core/error.hpp>

#include "options.hpp"

namespace shake {

// --- Limits checked before a run starts (docs/robustness.md, section 6). Each is a value the
// engines take but cannot use: without the check it ran 0 collisions (--Gamma 1e300), ran out
// of memory (a huge --H or --ceiling) or failed deep inside under an internal name.
namespace limits {
/// S and Gamma (given or derived) and a given f*: the study runs S = 8, 50, Gamma = 2.84..56.5,
/// f* = 0.1..1.3; outside [1e-4, 1e4] the plate's period or amplitude leaves every scale of
/// the layer (at Gamma = 1e300 the whole protocol lasts 1e-299 time units).
inline constexpr double shaking_min = 1e-4, shaking_max = 1e4;
inline constexpr double particles = 1e7;         ///< MD particles (about 1 kB each)
inline constexpr double md_box_volume = 1e8;     ///< Lx Ly ceiling in sigma^3 (cell list)
inline constexpr double profile_values = 1e6;    ///< heights x phases of the recorded profiles
inline constexpr double grid_nodes = 1e7;        ///< continuum grid nodes
inline constexpr double lattice_spacing = 1.05;  ///< md::Params::lattice_spacing (md/simulator.hpp)
}  // namespace limits

namespace detail {
/// "S/Gamma", "Gamma/fstar" or "S/fstar": the pair that set the shaking.
inline std::string shaking_pair(const PointOptions& o) {
  if (o.S && o.Gamma) return "S/Gamma";
  return o.Gamma ? "Gamma/fstar" : "S/fstar";
}
inline std::string fmt(double v) { return shaken::InvalidParameter::format(v); }
/// Snapshots (fields.hpp) are HDF5 files: a shake built without HDF5 refuses to write them.
inline void require_hdf5([[maybe_unused]] const char* option, [[maybe_unused]] int every) {
#ifndef SHAKE_WITH_HDF5
  if (every != 0)
    throw shaken::InvalidParameter(option, std::to_string(every),
                                   "0: this shake was built without HDF5 (install libhdf5-openmpi-dev; "
                                   "scripts/deps.sh)");
#endif
}
}  // namespace detail

/// Common to both methods: the shaking limits, and --checkpoint-seconds in [0, 1e9] (0: a
/// checkpoint at every cycle where one can be taken; NaN or a negative value was taken as 0
/// or never, +inf as never).
inline void check_point_limits(const PointOptions& o) {
  shaken::require_range("checkpoint-seconds", o.checkpoint_seconds, 0.0, 1e9, shaken::Bounds::closed);
  const shaken::Shaking s = o.shaking();
  const std::string from = " (from --" + detail::shaking_pair(o) + ")";
  // S and Gamma given or derived; f* only when given (derived, it also scales with sqrt(H))
  auto check = [&](const char* name, double v, bool given) {
    if (v >= limits::shaking_min && v <= limits::shaking_max) return;
    throw shaken::InvalidParameter(std::string(name) + (given ? "" : from), v, "[0.0001, 10000]");
  };
  check("S", s.S, o.S.has_value());
  check("Gamma", s.Gamma, o.Gamma.has_value());
  if (o.fstar) check("fstar", s.fstar, true);
}

template <int Dim>
void check_md_limits_dim(const MdOptions& o, const shaken::Shaking& s) {
  using Traits = shaken::DimTraits<Dim>;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (Dim >= 2) shaken::require_range("Lx", o.Lx, 1.0, inf, shaken::Bounds::closed_open);
  if (Dim >= 3) shaken::require_range("Ly", o.Ly, 1.0, inf, shaken::Bounds::closed_open);
  shaken::require_range("ceiling", o.ceiling, 1.0, inf, shaken::Bounds::closed_open);
  const double Lx = Dim >= 2 ? o.Lx : 1.0, Ly = Dim >= 3 ? o.Ly : 1.0;
  const std::string box = Dim == 1 ? "" : Dim == 2 ? " with --Lx" : " with --Lx, --Ly";
  const double n = Traits::nu_poured * o.H * Lx * Ly / Traits::particle_volume();  // as Layer
  if (!(n >= 0.5))
    throw shaken::InvalidParameter("H", o.H, "a depth giving at least one particle" + box);
  if (!(n <= limits::particles))
    throw shaken::InvalidParameter(
        "H", o.H, "a depth giving at most " + detail::fmt(limits::particles) + " particles" + box +
                      " (here " + detail::fmt(std::round(n)) + ")");
  const double volume = Lx * Ly * o.ceiling;
  if (!(volume <= limits::md_box_volume))
    throw shaken::InvalidParameter(Dim == 1 ? "ceiling" : Dim == 2 ? "Lx*ceiling" : "Lx*Ly*ceiling",
                                   volume, "(0, " + detail::fmt(limits::md_box_volume) + "] sigma^" +
                                               std::to_string(Dim) + " (the cell list)");
  const double bins = std::ceil(o.ceiling / o.bin - 1e-12);
  if (!(bins * o.protocol.phases <= limits::profile_values))
    throw shaken::InvalidParameter(
        "bin", o.bin, "[" + detail::fmt(o.ceiling * o.protocol.phases / limits::profile_values) +
                          ", inf) with --ceiling " + detail::fmt(o.ceiling) + " and --phases " +
                          std::to_string(o.protocol.phases) + " (bins x phases <= " +
                          detail::fmt(limits::profile_values) + ")");
  // The poured lattice (md/pour.hpp): rows of floor(L/spacing) sites per axis, stacked from
  // the plate's highest point 2A; the ceiling must be above its top row.
  double per_row = 1.0;
  if (Dim >= 2) per_row *= std::floor(Lx / limits::lattice_spacing);
  if (Dim >= 3) per_row *= std::floor(Ly / limits::lattice_spacing);
  if (per_row < 1.0) return;  // refused by the engine, naming Lx or Ly
  const double rows = std::ceil(std::llround(n) / per_row);
  const double sp = limits::lattice_spacing;
  const double top = 2.0 * s.amplitude + 0.5 + (sp - 1.0) + sp * (rows - 1.0) + 0.5;
  if (!(o.ceiling >= top))
    throw shaken::InvalidParameter(
        "ceiling", o.ceiling,
        "[" + detail::fmt(std::ceil(top * 100.0) / 100.0) + ", inf): the poured layer, " + detail::fmt(rows) +
            " rows of spacing " + detail::fmt(sp) + ", above the plate's top 2A = " +
            detail::fmt(2.0 * s.amplitude) + " (A from --" + detail::shaking_pair(o) + ")");
}

/// `shake md`: the limits above, for options as resolve_md_options returns them.
inline void check_limits(const MdOptions& o) {
  check_point_limits(o);
  detail::require_hdf5("snapshots-every", o.snapshots_every);
  const shaken::Shaking s = o.shaking();
  if (o.dim == 1) check_md_limits_dim<1>(o, s);
  else if (o.dim == 2) check_md_limits_dim<2>(o, s);
  else check_md_limits_dim<3>(o, s);
}

/// `shake hydro` and every sweep point: the limits above, for resolved options.
inline void check_limits(const HydroOptions& o) {
  check_point_limits(o);
  const shaken::Shaking s = o.shaking();
  if (o.grid_dim == 1 && o.threads != 1)
    throw shaken::InvalidParameter("threads", std::to_string(o.threads),
                                   "1 with --grid-dim 1 (a column has no columns to share)");
  if (o.grid_dim == 1 && o.fields_every != 0)
    throw shaken::InvalidParameter("fields-every", std::to_string(o.fields_every),
                                   "0 with --grid-dim 1 (a column's fields are its profiles)");
  detail::require_hdf5("fields-every", o.fields_every);
  // Lx, Ly, Lz >= 1 also in a column: its mass is that of the MD layer in the same box
  // (column_mass_of, hydro_params.hpp), whose check names them box and height
  constexpr double inf = std::numeric_limits<double>::infinity();
  shaken::require_range("Lx", o.Lx, 1.0, inf, shaken::Bounds::closed_open);
  shaken::require_range("Ly", o.Ly, 1.0, inf, shaken::Bounds::closed_open);
  shaken::require_range("Lz", o.Lz, 1.0, inf, shaken::Bounds::closed_open);
  double columns = 1.0;
  auto divides = [&](const char* box_name, double L) {
    const double r = L / o.dx;
    if (!(std::abs(r - std::round(r)) <= 1e-9 * r))
      throw shaken::InvalidParameter("dx", o.dx, std::string("a divisor of --") + box_name + " " +
                                                     detail::fmt(L));
    if (!(std::round(r) >= 3))
      throw shaken::InvalidParameter("dx", o.dx, "(0, " + detail::fmt(L / 3) + "] (3 points along --" +
                                                     box_name + " " + detail::fmt(L) + ")");
    columns *= std::round(r);
  };
  if (o.grid_dim >= 2) divides("Lx", o.Lx);
  if (o.grid_dim >= 3) divides("Ly", o.Ly);
  const double nodes = (o.Lz / o.dz + 1.0) * columns;
  if (!(nodes <= limits::grid_nodes))
    throw shaken::InvalidParameter(
        "dz", o.dz, "[" + detail::fmt(o.Lz * columns / limits::grid_nodes) + ", inf) with --Lz " +
                        detail::fmt(o.Lz) + (o.grid_dim > 1 ? " and --dx " + detail::fmt(o.dx) : "") +
                        " (at most " + detail::fmt(limits::grid_nodes) + " grid nodes)");
  // lab-frame output grid (shake_hydro_impl.hpp): 0 .. Lz + 2A in steps of lab_dz
  const double lab = ((o.Lz + 2.0 * s.amplitude) / o.lab_dz + 1.0) * o.protocol.phases;
  if (!(lab <= limits::profile_values)) {
    const bool plate = 2.0 * s.amplitude > o.Lz;
    throw shaken::InvalidParameter(
        plate ? detail::shaking_pair(o) : "Lz",
        plate ? detail::fmt(s.amplitude) + " (plate amplitude A)" : detail::fmt(o.Lz),
        "Lz + 2A <= " + detail::fmt(limits::profile_values / o.protocol.phases * o.lab_dz) +
            " with --phases " + std::to_string(o.protocol.phases) +
            " (lab-frame heights x phases <= " + detail::fmt(limits::profile_values) + ")");
  }
}

}  // namespace shake
