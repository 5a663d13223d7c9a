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
#include <shaken/hydro/params.hpp>

#include "option_table.hpp"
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
    return shaken::Shaking::from_S_fstar(*S, *fstar, H);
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
  /// every particle's position and velocity at every K-th sample, in H5MD files
  /// (particles/; fields.hpp); 0 = never
  int snapshots_every = 0;
};

struct HydroOptions : PointOptions {
  int grid_dim = 1;              ///< 1 (column mode, physics.md §4.7), 2 or 3
  std::string scheme = "R";      ///< R (reference) or M (finite volume)
  /// scheme M's time stepper: explicit (SSP-RK2) or imex (ARS(2,2,2), the vertical viscous
  /// and heat fluxes implicit; physics.md §4.10); scheme R has its own (explicit) one
  std::string stepper = "explicit";
  double Lx = 22.0, Ly = 22.0;
  double Lz = 320.0;             ///< plate-frame height of the ceiling
  /// the library's Δz = 0.125 (hydro::default_dz says why); `--dz 0.25` repeats the paper's grid
  double dz = shaken::hydro::default_dz, dx = 2.0;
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
  /// n, u, T on every point at every K-th sample (fields/, fields.xmf; fields.hpp); 0 = never
  int fields_every = 0;
  /// Threads over the columns of a 2-D/3-D grid (both schemes). Not part of run.json: the results
  /// do not depend on it (tests/hydro/test_dims.cpp checks 2 threads == 1 thread bit for bit).
  int threads = 1;
};

// The option tables (option_table.hpp): the command line, run.json (so that `--resume DIR`
// needs nothing else) and the manifest. Only what determines the results is in run.json;
// out, resume, checkpoint-seconds and threads are not (no_json).
/// Limits of the count options (docs/robustness.md): the protocol's as in Protocol::validate.
inline constexpr int max_jobs = 1024;
inline constexpr int max_threads = 256;
inline constexpr int max_fields_every = 1'000'000;

/// Options of every point (md, hydro, sweep). --out's help is given at registration.
inline const auto& point_table() {
  constexpr auto u64_max = std::numeric_limits<std::uint64_t>::max();
  static const auto table = std::make_tuple(
      option("S", nullptr, SHAKE_MEMBER(S), "shaking strength S = Gamma A / sigma", no_default),
      option("Gamma", nullptr, SHAKE_MEMBER(Gamma), "peak plate acceleration / g", no_default),
      option("fstar", nullptr, SHAKE_MEMBER(fstar), "dimensionless frequency f sqrt(H/g)", no_default),
      option("H", nullptr, SHAKE_MEMBER(H), "poured depth H / sigma (also the length in f*)"),
      option("e", nullptr, SHAKE_MEMBER(e), "normal restitution coefficient, in (0, 1]", in_manifest),
      option("transient", nullptr, SHAKE_MEMBER(protocol.transient), "transient cycles before sampling", 0,
             0, max_transient_cycles),
      option("cycles", nullptr, SHAKE_MEMBER(protocol.sampled), "sampled cycles", 0, 1, max_sampled_cycles),
      option("phases", nullptr, SHAKE_MEMBER(protocol.phases), "samples per cycle", 0, 1, max_phases),
      option("quick", nullptr, SHAKE_MEMBER(quick),
             "short protocol: 20 sampled cycles after >= 30 transient cycles and >= 60 time units", is_flag),
      option("out", nullptr, SHAKE_MEMBER(out), nullptr, no_json | no_default),
      option("seed", nullptr, SHAKE_MEMBER(seed), "random seed", in_manifest, 0, u64_max),
      option("resume", nullptr, SHAKE_MEMBER(resume), "continue the killed run in this folder",
             no_json | no_default),
      option("checkpoint-seconds", nullptr, SHAKE_MEMBER(checkpoint_seconds),
             "wall seconds between checkpoints, in [0, 1e9] (0: at every cycle where one can be taken)", no_json));
  return table;
}

inline const auto& md_table() {
  static const auto table = std::make_tuple(
      option("dim", nullptr, SHAKE_MEMBER(dim), "particle dimension 1, 2 or 3", in_manifest, 1, 3),
      option("Lx", nullptr, SHAKE_MEMBER(Lx), "box size along x (dim 2, 3)"),
      option("Ly", nullptr, SHAKE_MEMBER(Ly), "box size along y (dim 3)"),
      option("ceiling", nullptr, SHAKE_MEMBER(ceiling), "lab-frame ceiling height", in_manifest),
      option("bin", nullptr, SHAKE_MEMBER(bin), "histogram bin width", in_manifest),
      option("restitution", nullptr, SHAKE_MEMBER(restitution), "velocity | constant | elastic", in_manifest),
      option("queue", nullptr, SHAKE_MEMBER(queue), "calendar | heap (heap: velocity law only)", in_manifest),
      // the guard is part of the constant law only: null for the others (md_to_json); absent
      // in an older run.json
      option("collapse-speed", "collapse_speed", SHAKE_MEMBER(collapse_speed),
             "constant law: impacts slower than this are elastic, in [0, 1] (0 = no guard against "
             "inelastic collapse)",
             in_manifest | nullable),
      // absent in run.json files written before particle snapshots existed: none were written
      option("snapshots-every", "snapshots_every", SHAKE_MEMBER(snapshots_every),
             "every particle's position and velocity at every K-th sample, in H5MD files for OVITO "
             "and VMD (particles/); 0 = none",
             in_manifest, 0, max_fields_every, nlohmann::json(0)));
  return table;
}

inline const auto& hydro_table() {
  // Absent in run.json files written before these controls existed; those runs had them off.
  const nlohmann::json off = false, zero = 0.0;
  static const auto table = std::make_tuple(
      option("grid-dim", "grid_dim", SHAKE_MEMBER(grid_dim), "grid dimension 1 (column), 2 or 3", in_manifest, 1, 3),
      option("scheme", nullptr, SHAKE_MEMBER(scheme), "R (reference) or M (finite volume)", in_manifest),
      // absent in run.json files written before IMEX existed: those runs were explicit
      option("stepper", nullptr, SHAKE_MEMBER(stepper),
             "time stepper: explicit | imex (scheme M only: the vertical viscous and heat fluxes implicit)",
             in_manifest, 0, 0, nlohmann::json("explicit")),
      option("Lx", nullptr, SHAKE_MEMBER(Lx), "box size along x"),
      option("Ly", nullptr, SHAKE_MEMBER(Ly), "box size along y"),
      option("Lz", nullptr, SHAKE_MEMBER(Lz), "plate-frame ceiling height", in_manifest),
      option("dz", nullptr, SHAKE_MEMBER(dz), "vertical grid spacing", in_manifest),
      option("dx", nullptr, SHAKE_MEMBER(dx), "horizontal grid spacing", in_manifest),
      option("pressure-factor", "pressure_factor", SHAKE_MEMBER(pressure_factor), "two | one_plus_e", in_manifest),
      option("transport", nullptr, SHAKE_MEMBER(transport), "reference | enskog_full", in_manifest),
      option("eT", "e_T", SHAKE_MEMBER(e_T), "temperature-dependent restitution (1/0)", in_manifest),
      option(nullptr, "lab_dz", SHAKE_MEMBER(lab_dz), nullptr),
      // absent in run.json files written before field snapshots existed: none were written
      option("fields-every", "fields_every", SHAKE_MEMBER(fields_every),
             "2-D/3-D grids: n, u, T on every point at every K-th sample, in HDF5 files with an "
             "XDMF index for ParaView (fields/, fields.xmf); 0 = none",
             in_manifest, 0, max_fields_every, nlohmann::json(0)),
      option("horizontal-dissipation", "horizontal_dissipation", SHAKE_MEMBER(horizontal_dissipation),
             "scheme R: horizontal density dissipation eps4 in [0, 0.25] (0 = off)", scheme_r),
      option("smoothing", nullptr, SHAKE_MEMBER(smoothing),
             "low-density smoothing of u and T: default (R on, M off) | on | off"),
      option("conservative-smoothing", "conservative_smoothing", SHAKE_MEMBER(conservative_smoothing),
             "scheme R: the smoothing of u in momentum-conserving flux form (1/0; 0 = [RC])", scheme_r, 0, 0, off),
      option("renormalise-mass", "renormalise_mass", SHAKE_MEMBER(renormalise_mass),
             "scheme R: mass renormalisation of physics.md 4.4 (1/0)", scheme_r),
      option("dissipation-at-walls", "dissipation_at_walls", SHAKE_MEMBER(dissipation_at_walls),
             "scheme R: density dissipation also at the wall faces (1/0; docs/hydro.md)", scheme_r),
      option("compact-diffusion", "compact_diffusion", SHAKE_MEMBER(compact_diffusion),
             "scheme R: compact vertical viscous and heat fluxes instead of the wide stencil (1/0; docs/hydro.md)",
             scheme_r, 0, 0, off),
      option("ut-dissipation", "ut_dissipation", SHAKE_MEMBER(ut_dissipation),
             "scheme R: vertical fourth-difference dissipation eps4 of u and T in [0, 0.25] (0 = off; "
             "docs/hydro.md)",
             scheme_r, 0, 0, zero),
      option("t-sensor-dissipation", "t_sensor_dissipation", SHAKE_MEMBER(t_sensor_dissipation),
             "scheme R: kappa2 in [0, 0.5] of the sensor-switched second-difference dissipation of T (0 = off; "
             "docs/hydro.md)",
             scheme_r, 0, 0, zero),
      option("threads", nullptr, SHAKE_MEMBER(threads), "threads over the columns of a 2-D/3-D grid",
             no_json, 1, max_threads));
  return table;
}

inline void to_json(nlohmann::json& j, const PointOptions& o) {
  j = nlohmann::json::object();
  table_to_json(j, o, point_table());
}
inline void from_json(const nlohmann::json& j, PointOptions& o) { table_from_json(j, o, point_table()); }
inline void to_json(nlohmann::json& j, const MdOptions& o) {
  to_json(j, static_cast<const PointOptions&>(o));
  j["method"] = "md";
  table_to_json(j, o, md_table());
  if (o.restitution != "constant") j["collapse_speed"] = nullptr;
}
inline void from_json(const nlohmann::json& j, MdOptions& o) {
  from_json(j, static_cast<PointOptions&>(o));
  table_from_json(j, o, md_table());
}
inline void to_json(nlohmann::json& j, const HydroOptions& o) {
  to_json(j, static_cast<const PointOptions&>(o));
  j["method"] = "hydro";
  table_to_json(j, o, hydro_table());
}
inline void from_json(const nlohmann::json& j, HydroOptions& o) {
  from_json(j, static_cast<PointOptions&>(o));
  table_from_json(j, o, hydro_table());
}

/// The manifest's entries of a run's options (the point's and the method's, as in run.json).
inline void options_to_manifest(nlohmann::json& m, const MdOptions& o) {
  table_to_manifest(m, o, point_table());
  table_to_manifest(m, o, md_table());
  if (o.restitution != "constant") m["collapse_speed"] = nullptr;
}
inline void options_to_manifest(nlohmann::json& m, const HydroOptions& o) {
  table_to_manifest(m, o, point_table());
  table_to_manifest(m, o, hydro_table());
}

/// Only the velocity-dependent law runs on another queue than the calendar: the binary heap
/// is the reference queue, instantiated with the production law only (each law x queue pair
/// is one more instantiation of the simulator per dimension). Any other pair would run on
/// the calendar queue while run.json and the manifest said heap, so it is refused, from the
/// command line (CommandLine::finish) and from a resumed run's run.json alike.
inline void check_queue(const MdOptions& o) {
  if (o.queue != "calendar" && o.restitution != "velocity")
    throw shaken::InvalidParameter("queue", o.queue,
                                   "only calendar with --restitution " + o.restitution +
                                       " (only the velocity-dependent law runs on another queue)");
}

/// --scheme R | M and --stepper explicit | imex, the IMEX stepper with scheme M only.
inline void check_scheme_and_stepper(const std::string& scheme, const std::string& stepper) {
  if (scheme != "R" && scheme != "M") throw shaken::InvalidParameter("scheme", scheme, "R or M");
  if (stepper != "explicit" && stepper != "imex")
    throw shaken::InvalidParameter("stepper", stepper, "explicit or imex");
  if (stepper == "imex" && scheme != "M")
    throw shaken::InvalidParameter("stepper", stepper,
                                   "explicit with --scheme R (imex is a stepper of scheme M)");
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
