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
//    with status 130 (the conventional 128 + SIGINT) so that a caller can resume it. A cycle
//    that does not end within StopGrace::seconds (a long cycle, a stuck run) is left in the
//    middle: the state of the last cycle end a checkpoint can be taken at, kept in memory,
//    is written instead. The engines poll for the signal inside their loops (every 2^14
//    MD events, every continuum step). A second SIGINT/SIGTERM ends the process at once
//    (status 130; the files already written are whole: every write is atomic).

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <shaken/io/atomic_file.hpp>
#include <shaken/io/checkpoint.hpp>

#include "options.hpp"

namespace shake {

inline std::filesystem::path checkpoint_path(const std::filesystem::path& dir) {
  return dir / "checkpoint.bin";
}

/// Thrown after a checkpoint was written because a stop signal arrived.
struct Interrupted : std::runtime_error {
  explicit Interrupted(const std::string& dir)
      : std::runtime_error("interrupted; checkpoint written, continue with --resume " + dir) {}
  /// Stopped in the middle of a cycle; `what` says which checkpoint the folder holds.
  struct MidCycle {};
  Interrupted(MidCycle, const std::string& what)
      : std::runtime_error("interrupted in the middle of a cycle; " + what) {}
};

/// A run that cannot continue: its engine's fault (a continuum run's non-finite field or
/// runaway mass), found on every rank of a divided run at the same step.
struct RunFault : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {
inline volatile std::sig_atomic_t stop_flag = 0;
inline void on_signal(int) {
  if (stop_flag) std::_Exit(130);  // the second signal: at once (async-signal-safe)
  stop_flag = 1;
}
}  // namespace detail

/// Installs the SIGINT/SIGTERM handlers (once per process).
inline void install_stop_handlers() {
  std::signal(SIGINT, detail::on_signal);
  std::signal(SIGTERM, detail::on_signal);
}
inline bool stop_requested() noexcept { return detail::stop_flag != 0; }

/// The stop predicate of an engine's loop: true once a stop signal is more than `seconds`
/// old, so that a cycle about to end still ends (and is checkpointed) normally.
class StopGrace {
 public:
  static constexpr double seconds = 2.0;
  bool expired() {
    if (!stop_requested()) return false;
    const auto now = std::chrono::steady_clock::now();
    if (!seen_) {
      seen_ = true;
      since_ = now;
    }
    return std::chrono::duration<double>(now - since_).count() > seconds;
  }

 private:
  bool seen_ = false;
  std::chrono::steady_clock::time_point since_{};
};

/// The checkpoint payload of the last cycle end at which a checkpoint could have been
/// written and was not (kept in memory), so that a stop in the middle of a cycle or a
/// stall loses only the cycles since. A payload is taken at most once per `interval`
/// seconds (the first always), so that keeping it costs little even when it is large.
class LastGood {
 public:
  static constexpr double interval = 1.0;
  /// `on_disk`: the cycle of the checkpoint the folder already holds (-1: none).
  explicit LastGood(std::int64_t on_disk) : on_disk_(on_disk) {}
  /// Whether a payload taken now would be kept (call before building one).
  bool due() const {
    return cycle_ < 0 || std::chrono::duration<double>(std::chrono::steady_clock::now() - taken_).count() >= interval;
  }
  void keep(std::int64_t cycle, std::string payload) {
    payload_.clear();
    cycle_ = cycle;
    payload_ = std::move(payload);
    taken_ = std::chrono::steady_clock::now();
  }
  void written(std::int64_t cycle) {
    on_disk_ = cycle;
    payload_.clear();
  }
  /// Writes the kept state, if any, through `write(payload)`, and says what the folder
  /// holds and what a resume does (`resume` is appended to the text). With no checkpoint
  /// at all it removes run.json (if this process writes the run's files, `writes`), so
  /// that the folder takes a fresh run again. A failure to write is said too, never
  /// thrown: the caller is reporting another cause.
  template <class Write>
  std::string write(Write&& write, const std::filesystem::path& dir, const std::string& resume,
                    bool writes = true) {
    std::string failed;
    if (!payload_.empty()) {
      try {
        write(std::move(payload_));
        written(cycle_);
      } catch (const std::exception& e) {
        failed = " (writing the newer checkpoint of cycle " + std::to_string(cycle_) + " failed: " + e.what() + ")";
      }
    }
    if (on_disk_ < 0) {
      std::error_code ec;
      if (writes) std::filesystem::remove(dir / "run.json", ec);
      return "no checkpoint was written (the run had not reached a cycle end at which one is taken)" + failed +
             "; " + dir.string() + " takes a fresh run";
    }
    return "the checkpoint of cycle " + std::to_string(on_disk_) + " is in " + checkpoint_path(dir).string() +
           failed + " " + resume;
  }
  /// What a resume after a stop signal does.
  static std::string continue_with(const std::filesystem::path& dir) {
    return "(continue with --resume " + dir.string() + ")";
  }
  /// What a resume after a stall does: the run is deterministic, so it stalls again.
  static std::string replays(const std::filesystem::path& dir) {
    return "(--resume " + dir.string() + " replays the run from there and stalls again: "
           "start a new run with other parameters, e.g. a collapse guard)";
  }

 private:
  std::int64_t on_disk_ = -1, cycle_ = -1;
  std::string payload_;
  std::chrono::steady_clock::time_point taken_{};
};

/// Restores a checkpointed state through `restore()` (which validates it, throwing
/// InvalidParameter), after checking that its clock `t` is the end of its cycle `t_cycle`;
/// either problem is a damaged file: IoError (exit 3) naming the checkpoint.
template <class Restore>
void restore_checked(const std::filesystem::path& dir, double t, double t_cycle, Restore&& restore) {
  const std::string ck = checkpoint_path(dir).string();
  if (!(std::abs(t - t_cycle) <= 1e-9 * (1.0 + std::abs(t_cycle))))
    throw shaken::io::IoError("shaken: checkpoint " + ck + " holds time " +
                              shaken::InvalidParameter::format(t) + ", not the end of its cycle (t = " +
                              shaken::InvalidParameter::format(t_cycle) + ")");
  try {
    restore();
  } catch (const shaken::InvalidParameter& e) {
    throw shaken::io::IoError("shaken: checkpoint " + ck + " holds an invalid state: " + e.what());
  }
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
  check_queue(o);
  shaken::require_positive("bin", o.bin);
  shaken::require_range("collapse-speed", o.collapse_speed, 0.0, 1.0, shaken::Bounds::closed);
  return o;
}

/// `shake hydro` options as run_hydro uses them: resolve_point_options plus the grid checks.
inline HydroOptions resolve_hydro_options(const HydroOptions& given) {
  HydroOptions o = resolve_point_options(given, "hydro");
  o.threads = given.threads;  // not recorded in run.json: a resumed run may use other threads
  shaken::require_range("threads", o.threads, 1, 256, shaken::Bounds::closed);
  shaken::require_range("grid-dim", o.grid_dim, 1, 3, shaken::Bounds::closed);
  check_scheme_and_stepper(o.scheme, o.stepper);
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
