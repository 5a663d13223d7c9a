#pragma once
// Options of the `shake` subcommands, with the reference study's values as defaults.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <shaken/core/dim.hpp>
#include <shaken/core/error.hpp>
#include <shaken/core/shaking.hpp>

#include "study.hpp"

namespace shake {

/// One (S, Γ) or (Γ, f*) point of a study.
struct PointOptions {
  std::optional<double> S, Gamma, fstar;
  double H = 4.30;       ///< poured depth; also the length in f* = f sqrt(H/g)
  double e = 0.9;        ///< normal restitution coefficient
  Protocol protocol;
  bool quick = false;    ///< replace the protocol by quick_protocol(f) (see below)
  std::string out;       ///< output folder ("" = derived from the parameters)
  std::uint64_t seed = 1;
  std::string resume;    ///< folder of a killed run to continue
  double checkpoint_seconds = 300.0;  ///< wall-time interval between checkpoints

  /// The shaking parameters from exactly two of S, Γ, f*.
  shaken::Shaking shaking() const {
    const int given = S.has_value() + Gamma.has_value() + fstar.has_value();
    if (given != 2)
      throw shaken::InvalidParameter("S/Gamma/fstar", std::to_string(given) + " given",
                                     "exactly two of --S, --Gamma, --fstar");
    if (S && Gamma) return shaken::Shaking::from_S_Gamma(*S, *Gamma, H);
    if (Gamma && fstar) return shaken::Shaking::from_Gamma_fstar(*Gamma, *fstar, H);
    // S and f*: Γ = f* sqrt(4π² S / H)
    shaken::require_positive("S", *S);
    shaken::require_positive("fstar", *fstar);
    shaken::require_positive("H", H);
    return shaken::Shaking::from_S_Gamma(*S, *fstar * std::sqrt(4.0 * M_PI * M_PI * *S / H), H);
  }
};

struct MdOptions : PointOptions {
  int dim = 3;
  double Lx = 22.0, Ly = 22.0;   ///< horizontal box (periodic)
  double ceiling = 320.0;        ///< lab-frame ceiling height
  double bin = 0.5;              ///< histogram bin width
  std::string restitution = "velocity";  ///< velocity | constant | elastic
  std::string queue = "calendar";        ///< calendar | heap
  /// constant law: impacts slower than this are elastic, the collapse guard of
  /// md::restitution::Constant (0: none; docs/md.md, "Constant restitution")
  double collapse_speed = 1e-2;
};

struct HydroOptions : PointOptions {
  int grid_dim = 1;              ///< 1 (column mode, physics.md §4.7), 2 or 3
  std::string scheme = "R";      ///< R (reference) or M (finite volume)
  double Lx = 22.0, Ly = 22.0;
  double Lz = 320.0;             ///< plate-frame height of the ceiling
  /// Δz = 0.125 (2561 nodes): the grid on which scheme R passes physics.md §6.12 (halving
  /// it to 0.0625 moves z̄_max of S = 8, Γ = 56.5 by 0.064σ); the paper's inferred 0.25
  /// (§7.4) misses that criterion (0.25-0.275σ, docs/hydro.md). `--dz 0.25` repeats it.
  double dz = 0.125, dx = 2.0;
  std::string pressure_factor = "two";   ///< two | one_plus_e (physics.md §3.4)
  std::string transport = "reference";   ///< reference | enskog_full
  bool e_T = true;                       ///< temperature-dependent restitution
  /// scheme R: ε₄ of the horizontal density dissipation (docs/hydro.md; 0 = [RC])
  double horizontal_dissipation = 1.0 / 32.0;
  /// low-density smoothing of u and T (physics.md §4.4): "default" (scheme R on, M off),
  /// "on" or "off" — a switch for studying what the stabilisation does
  std::string smoothing = "default";
  /// scheme R: that smoothing of u in flux form, which conserves momentum
  /// (ReferenceControls::momentum_conserving_smoothing; off = [RC]'s blend)
  bool conservative_smoothing = true;
  /// scheme R: the §4.4 mass renormalisation (off: the non-conservative continuity
  /// equation's mass drift is left in the run, reported in the manifest)
  bool renormalise_mass = true;
  /// scheme R: the vertical density dissipation also through the faces next to the walls
  /// (ReferenceControls::density_dissipation_at_walls; on by default)
  bool dissipation_at_walls = true;
  /// scheme R: compact vertical second-order terms (ReferenceControls::
  /// compact_vertical_diffusion; off = [RC]'s wide stencil)
  bool compact_diffusion = false;
  /// scheme R: ε₄ of the vertical fourth-difference dissipation of u and T
  /// (ReferenceControls::velocity_temperature_dissipation; 0 = off, the default)
  double ut_dissipation = 0.0;
  /// scheme R: κ₂ of the sensor-switched second-difference dissipation of T
  /// (ReferenceControls::temperature_sensor_dissipation; 0 = off, default 0.25)
  double t_sensor_dissipation = 0.25;
  double lab_dz = 0.25;                  ///< lab-frame output grid spacing
  /// OpenMP threads over the columns of a 2-D/3-D grid. Not part of run.json: the results
  /// do not depend on it (tests/hydro/test_dims.cpp checks 2 threads == 1 thread bit for bit).
  int threads = 1;
};

// JSON form of the options (run.json), so that `--resume DIR` needs nothing else.
// Only what determines the results is included; out/resume/checkpoint_seconds are not.
namespace detail {
inline nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }
inline std::optional<double> opt(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}
/// An integer field: a JSON integer that fits `Int`. nlohmann's get<int> would convert 1e20
/// or -1.5 with undefined behaviour and wrap 4294967299 to 3; those are refused.
template <class Int>
void get_integer(const nlohmann::json& j, const char* key, Int& out) {
  const nlohmann::json& v = j.at(key);
  if (v.is_number_unsigned() && std::in_range<Int>(v.get<std::uint64_t>())) {
    out = static_cast<Int>(v.get<std::uint64_t>());
  } else if (v.is_number_integer() && !v.is_number_unsigned() &&
             std::in_range<Int>(v.get<std::int64_t>())) {
    out = static_cast<Int>(v.get<std::int64_t>());
  } else {
    throw shaken::InvalidParameter(key, v.dump(),
                                   "an integer in [" +
                                       std::to_string(std::numeric_limits<Int>::min()) + ", " +
                                       std::to_string(std::numeric_limits<Int>::max()) + "]");
  }
}
}  // namespace detail

inline void to_json(nlohmann::json& j, const PointOptions& o) {
  j = {{"S", detail::opt(o.S)}, {"Gamma", detail::opt(o.Gamma)}, {"fstar", detail::opt(o.fstar)},
       {"H", o.H}, {"e", o.e}, {"transient", o.protocol.transient}, {"cycles", o.protocol.sampled},
       {"phases", o.protocol.phases}, {"quick", o.quick}, {"seed", o.seed}};
}
inline void from_json(const nlohmann::json& j, PointOptions& o) {
  o.S = detail::opt(j.at("S"));
  o.Gamma = detail::opt(j.at("Gamma"));
  o.fstar = detail::opt(j.at("fstar"));
  j.at("H").get_to(o.H);
  j.at("e").get_to(o.e);
  detail::get_integer(j, "transient", o.protocol.transient);
  detail::get_integer(j, "cycles", o.protocol.sampled);
  detail::get_integer(j, "phases", o.protocol.phases);
  j.at("quick").get_to(o.quick);
  detail::get_integer(j, "seed", o.seed);
}
inline void to_json(nlohmann::json& j, const MdOptions& o) {
  to_json(j, static_cast<const PointOptions&>(o));
  j.update({{"method", "md"}, {"dim", o.dim}, {"Lx", o.Lx}, {"Ly", o.Ly}, {"ceiling", o.ceiling},
            {"bin", o.bin}, {"restitution", o.restitution}, {"queue", o.queue},
            // the guard is part of the constant law only: null for the others
            {"collapse_speed", o.restitution == "constant" ? nlohmann::json(o.collapse_speed)
                                                           : nlohmann::json()}});
}
inline void from_json(const nlohmann::json& j, MdOptions& o) {
  from_json(j, static_cast<PointOptions&>(o));
  detail::get_integer(j, "dim", o.dim);
  j.at("Lx").get_to(o.Lx);
  j.at("Ly").get_to(o.Ly);
  j.at("ceiling").get_to(o.ceiling);
  j.at("bin").get_to(o.bin);
  j.at("restitution").get_to(o.restitution);
  j.at("queue").get_to(o.queue);
  // absent in an older run.json, null for the laws without a guard
  const auto cs = j.find("collapse_speed");
  o.collapse_speed = cs == j.end() || cs->is_null() ? MdOptions{}.collapse_speed : cs->get<double>();
}
inline void to_json(nlohmann::json& j, const HydroOptions& o) {
  to_json(j, static_cast<const PointOptions&>(o));
  j.update({{"method", "hydro"}, {"grid_dim", o.grid_dim}, {"scheme", o.scheme}, {"Lx", o.Lx},
            {"Ly", o.Ly}, {"Lz", o.Lz}, {"dz", o.dz}, {"dx", o.dx},
            {"pressure_factor", o.pressure_factor}, {"transport", o.transport}, {"e_T", o.e_T},
            {"lab_dz", o.lab_dz}, {"horizontal_dissipation", o.horizontal_dissipation},
            {"smoothing", o.smoothing}, {"conservative_smoothing", o.conservative_smoothing},
            {"renormalise_mass", o.renormalise_mass},
            {"dissipation_at_walls", o.dissipation_at_walls},
            {"compact_diffusion", o.compact_diffusion}, {"ut_dissipation", o.ut_dissipation},
            {"t_sensor_dissipation", o.t_sensor_dissipation}});
}
inline void from_json(const nlohmann::json& j, HydroOptions& o) {
  from_json(j, static_cast<PointOptions&>(o));
  detail::get_integer(j, "grid_dim", o.grid_dim);
  j.at("scheme").get_to(o.scheme);
  j.at("Lx").get_to(o.Lx);
  j.at("Ly").get_to(o.Ly);
  j.at("Lz").get_to(o.Lz);
  j.at("dz").get_to(o.dz);
  j.at("dx").get_to(o.dx);
  j.at("pressure_factor").get_to(o.pressure_factor);
  j.at("transport").get_to(o.transport);
  j.at("e_T").get_to(o.e_T);
  j.at("lab_dz").get_to(o.lab_dz);
  j.at("horizontal_dissipation").get_to(o.horizontal_dissipation);
  j.at("smoothing").get_to(o.smoothing);
  j.at("renormalise_mass").get_to(o.renormalise_mass);
  j.at("dissipation_at_walls").get_to(o.dissipation_at_walls);
  // Absent in run.json files written before these controls existed; those runs had them off.
  o.compact_diffusion = j.value("compact_diffusion", false);
  o.ut_dissipation = j.value("ut_dissipation", 0.0);
  o.t_sensor_dissipation = j.value("t_sensor_dissipation", 0.0);
  o.conservative_smoothing = j.value("conservative_smoothing", false);
}

/// The quick protocol: 20 sampled cycles after a transient of 30 cycles, lengthened to
/// at least 60 time units (capped at the paper's 150 cycles). The floor matters at high Γ
/// and S = 50, where the first impacts can throw material to the ceiling 320σ up, and free
/// fall from there takes 25 time units.
inline Protocol quick_protocol(double frequency) {
  const int transient = static_cast<int>(std::clamp(std::ceil(60.0 * frequency), 30.0, 150.0));
  return Protocol{transient, 20, 8};
}

/// The protocol a point runs with: the given one, or the quick one for its frequency.
inline Protocol protocol_of(const PointOptions& o) {
  return o.quick ? quick_protocol(o.shaking().frequency) : o.protocol;
}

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
  // Lx, Ly, Lz >= 1 also in a column: its mass is that of the MD layer in the same box
  // (column_mass_of, shake_hydro_impl.hpp), whose check names them box and height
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
