#pragma once
// Checkpoint and resume for `shake` runs.
//  * The run folder holds run.json (the options of the run, written once at the start)
//    and checkpoint.bin (the engine's and the recorder's full state, written atomically at
//    cycle boundaries every --checkpoint-seconds of wall time, and on SIGINT/SIGTERM).
//  * `--resume DIR` reads the options from DIR/run.json and the state from
//    DIR/checkpoint.bin (refused if its kind, version, parameters or checksum do not match)
//    and continues; the result tables are bit-identical to those of an uninterrupted run
//    (the manifest's wall time naturally differs).
//  * On SIGINT/SIGTERM the run finishes the current cycle, writes a checkpoint and exits
//    with status 130 (the conventional 128 + SIGINT) so that a caller can resume it.

#include <cmath>
#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <shaken/io/atomic_file.hpp>
#include <shaken/io/checkpoint.hpp>

#include "options.hpp"

namespace shake {

/// Thrown after a checkpoint was written because a stop signal arrived.
struct Interrupted : std::runtime_error {
  explicit Interrupted(const std::string& dir)
      : std::runtime_error("interrupted; checkpoint written, continue with --resume " + dir) {}
};

namespace detail {
inline volatile std::sig_atomic_t stop_flag = 0;
inline void on_signal(int) { stop_flag = 1; }
}  // namespace detail

/// Installs the SIGINT/SIGTERM handlers (once per process).
inline void install_stop_handlers() {
  std::signal(SIGINT, detail::on_signal);
  std::signal(SIGTERM, detail::on_signal);
}
inline bool stop_requested() noexcept { return detail::stop_flag != 0; }

inline std::filesystem::path checkpoint_path(const std::filesystem::path& dir) {
  return dir / "checkpoint.bin";
}

/// Reads DIR/run.json (the options a run of `method` started with); IoError if absent,
/// malformed or written by the other method.
template <class Options>
Options read_run_options(const std::filesystem::path& dir, const std::string& method) {
  const auto path = dir / "run.json";
  const std::string text = shaken::io::read_file(path);
  try {
    const auto j = nlohmann::json::parse(text);
    const std::string m = j.value("method", "?");
    if (m != method)
      throw shaken::io::IoError("shaken: " + dir.string() + " holds a '" + m + "' run; resume it with `shake " + m +
                                " --resume " + dir.string() + "`");
    return j.get<Options>();
  } catch (const nlohmann::json::exception& e) {
    throw shaken::io::IoError("shaken: malformed " + path.string() + ": " + e.what());
  }
}

/// The options a point runs with: those given, or, with --resume, those the killed run
/// started with; then the protocol resolved (quick or not) and the common checks.
template <class Options>
Options resolve_point_options(const Options& given, const std::string& method) {
  Options o = given;
  if (!given.resume.empty()) {
    o = read_run_options<Options>(given.resume, method);
    o.resume = o.out = given.resume;
    o.checkpoint_seconds = given.checkpoint_seconds;
  }
  const shaken::Shaking s = o.shaking();
  // Finite, positive S, Gamma, fstar, H can still give an infinite frequency or a zero
  // amplitude (e.g. S = 1e-300 with Gamma = 1e300); no run can use those.
  if (!(std::isfinite(s.frequency) && s.frequency > 0.0 && std::isfinite(s.amplitude) &&
        s.amplitude > 0.0)) {
    using F = shaken::InvalidParameter;
    throw F("S/Gamma/fstar",
            "(" + F::format(s.S) + ", " + F::format(s.Gamma) + ", " + F::format(s.fstar) + ")",
            "values giving a finite, non-zero plate frequency and amplitude (here f = " +
                F::format(s.frequency) + ", A = " + F::format(s.amplitude) + ")");
  }
  o.protocol = protocol_of(o);
  o.quick = false;  // resolved: run.json records the protocol actually run
  o.protocol.validate();
  shaken::require_range("e", o.e, 0.0, 1.0, shaken::Bounds::open_closed);
  return o;
}

/// `shake md` options as run_md uses them: resolve_point_options plus the MD checks.
inline MdOptions resolve_md_options(const MdOptions& given) {
  MdOptions o = resolve_point_options(given, "md");
  shaken::require_range("dim", o.dim, 1, 3, shaken::Bounds::closed);
  if (o.restitution != "velocity" && o.restitution != "constant" && o.restitution != "elastic")
    throw shaken::InvalidParameter("restitution", o.restitution, "velocity, constant or elastic");
  if (o.queue != "calendar" && o.queue != "heap")
    throw shaken::InvalidParameter("queue", o.queue, "calendar or heap");
  shaken::require_positive("bin", o.bin);
  return o;
}

/// `shake hydro` options as run_hydro uses them: resolve_point_options plus the grid checks.
inline HydroOptions resolve_hydro_options(const HydroOptions& given) {
  HydroOptions o = resolve_point_options(given, "hydro");
  o.threads = given.threads;  // not recorded in run.json: a resumed run may use other threads
  shaken::require_range("threads", o.threads, 1, 256, shaken::Bounds::closed);
  shaken::require_range("grid-dim", o.grid_dim, 1, 3, shaken::Bounds::closed);
  if (o.scheme != "R" && o.scheme != "M") throw shaken::InvalidParameter("scheme", o.scheme, "R or M");
  if (o.pressure_factor != "two" && o.pressure_factor != "one_plus_e")
    throw shaken::InvalidParameter("pressure-factor", o.pressure_factor, "two or one_plus_e");
  if (o.transport != "reference" && o.transport != "enskog_full")
    throw shaken::InvalidParameter("transport", o.transport, "reference or enskog_full");
  shaken::require_positive("dz", o.dz);
  shaken::require_positive("dx", o.dx);
  shaken::require_positive("lab_dz", o.lab_dz);
  shaken::require_range("horizontal-dissipation", o.horizontal_dissipation, 0.0, 0.25, shaken::Bounds::closed);
  shaken::require_range("ut-dissipation", o.ut_dissipation, 0.0, 0.25, shaken::Bounds::closed);
  shaken::require_range("t-sensor-dissipation", o.t_sensor_dissipation, 0.0, 0.5, shaken::Bounds::closed);
  if (o.smoothing != "default" && o.smoothing != "on" && o.smoothing != "off")
    throw shaken::InvalidParameter("smoothing", o.smoothing, "default, on or off");
  return o;
}

}  // namespace shake
