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
            {"bin", o.bin}, {"restitution", o.restitution}, {"queue", o.queue}});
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

}  // namespace shake
