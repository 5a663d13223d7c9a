#pragma once
// The cycle loop of a `shake` run, written once for `shake md` and `shake hydro` (the
// checkpoints and stop signals it serves are described in resume.hpp):
//  * cycles cycles_done + 1 .. total, with a progress bar;
//  * after each cycle the engine allows a checkpoint at (CycleRun::checkpoint_allowed), a
//    checkpoint every --checkpoint-seconds of wall time (not after the last cycle), and on a
//    stop signal, which then ends the run with Interrupted (exit 130);
//  * between them the payload of the last such cycle end kept in memory (LastGood), written
//    when a stop signal outlasts StopGrace::seconds in the middle of a cycle (Interrupted
//    too) or when the engine stalls (Stalled, with what a resume would do).
// The engine moves only through Advance, which polls for the stop signal.

#include <chrono>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include <shaken/core/stall.hpp>
#include <shaken/io/checkpoint.hpp>

#include "progress.hpp"
#include "resume.hpp"

namespace shake {

/// Where a run writes its checkpoint, and what the checkpoint is checked against on resume;
/// `writes` false: the run is one of several processes, and another writes (HydroRun).
struct CheckpointSink {
  std::filesystem::path dir;
  std::string kind, fingerprint;
  bool writes = true;
  void operator()(std::string payload) const {
    if (!writes) return;
    shaken::io::write_checkpoint(checkpoint_path(dir), {kind, fingerprint, std::move(payload)});
  }
};

/// Moves the engine inside a cycle: `advance(step)` runs `step(stop)`, the engine's own
/// advance, which returns false if it returned early because `stop()` became true (a stop
/// signal older than StopGrace::seconds); the run then ends with the kept state written.
class Advance {
 public:
  Advance(const CheckpointSink& sink, LastGood& last_good) : sink_(sink), last_good_(last_good) {}

  template <class Step>
  void operator()(Step&& step) {
    try {
      if (!step([this] { return grace_.expired(); }))
        throw Interrupted(Interrupted::MidCycle{},
                          last_good_.write(sink_, sink_.dir, LastGood::continue_with(sink_.dir), sink_.writes));
    } catch (const shaken::Stalled& e) {
      throw shaken::Stalled(std::string(e.what()) + "; " +
                            last_good_.write(sink_, sink_.dir, LastGood::replays(sink_.dir), sink_.writes));
    }
  }

 private:
  const CheckpointSink& sink_;
  LastGood& last_good_;
  StopGrace grace_;  // a signal waits for the cycle's end at most StopGrace::seconds
};

/// What the loop needs of a run: its cycle c (its samples and its end), moving the engine
/// only through `advance`; whether a checkpoint may be taken at the end of cycle c; and the
/// checkpoint payload of its present state.
template <class Run>
concept CycleRun = requires(Run& run, const Run& crun, std::int64_t c, Advance& advance) {
  run.run_cycle(c, advance);
  { crun.checkpoint_allowed(c) } -> std::convertible_to<bool>;
  { crun.checkpoint_payload() } -> std::same_as<std::string>;
};

/// A decision every process of a run spread over several takes together: the run's
/// agree(b) (true everywhere if true on any) if it has one, else b.
template <class Run>
bool agreed(Run& run, bool b) {
  if constexpr (requires { run.agree(b); }) return run.agree(b);
  else return b;
}

/// The loop's settings.
struct CycleLoop {
  std::string label;          ///< of the progress bar
  std::int64_t total;         ///< cycles of the run (transient + sampled)
  double checkpoint_seconds;  ///< wall time between checkpoints
  bool resumed;               ///< the folder holds the checkpoint of cycle cycles_done
  bool show_progress;
};

/// Runs the cycles after `cycles_done` (updated after each) to loop.total.
template <CycleRun Run>
void run_cycles(Run& run, std::int64_t& cycles_done, const CycleLoop& loop, const CheckpointSink& sink) {
  using Clock = std::chrono::steady_clock;
  install_stop_handlers();
  Progress bar(loop.label, static_cast<double>(loop.total), loop.show_progress);
  auto last_checkpoint = Clock::now();
  LastGood last_good(loop.resumed ? cycles_done : -1);
  Advance advance(sink, last_good);
  for (std::int64_t c = cycles_done + 1; c <= loop.total; ++c) {
    run.run_cycle(c, advance);
    cycles_done = c;
    bar.update(static_cast<double>(c));
    // the decisions on the wall clock and the signals, the same in every process of a run
    const bool stop = agreed(run, stop_requested());
    if (!run.checkpoint_allowed(c)) continue;
    const bool last = c >= loop.total;
    if (stop || agreed(run, !last && std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >
                                        loop.checkpoint_seconds)) {
      sink(run.checkpoint_payload());
      last_good.written(c);
      last_checkpoint = Clock::now();
      if (stop) throw Interrupted(sink.dir.string());
    } else if (agreed(run, !last && last_good.due())) {
      last_good.keep(c, run.checkpoint_payload());
    }
  }
  bar.finish();
}

}  // namespace shake
