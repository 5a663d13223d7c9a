#pragma once
// The scheduled events of an MD run (docs/md.md): sampling times t_0 + j Δt and plate-cycle
// boundaries k T, with the indices of the next of each (saved in State).

#include <cstdint>

namespace shaken::md {

struct Timetable {
  double sample_start = 0.0;
  double sample_interval = 0.0;  ///< 0: no sampling
  std::int64_t sample_count = -1;
  double period = 0.0;           ///< cycle length T (0: no cycle events)
  int sync_every = 0;            ///< synchronise every k cycles (0: never)
  std::int64_t next_sample = 0;
  std::int64_t next_cycle = 1;

  /// The time of the next sample, skipping samples before `now` (e.g. sample_start < 0);
  /// false if there is none.
  bool sample_time(double now, double& t) {
    if (!(sample_interval > 0.0)) return false;
    if (sample_count >= 0 && next_sample >= sample_count) return false;
    t = sample_start + static_cast<double>(next_sample) * sample_interval;
    while (t < now) {
      ++next_sample;
      t = sample_start + static_cast<double>(next_sample) * sample_interval;
    }
    return true;
  }
  /// The time of the next cycle boundary; false if there are no cycles.
  bool cycle_time(double& t) const {
    if (!(period > 0.0)) return false;
    t = static_cast<double>(next_cycle) * period;
    return true;
  }
  /// Ends the current cycle; returns whether the run synchronises at its end.
  bool end_cycle() noexcept {
    const bool sync = sync_every > 0 && next_cycle % sync_every == 0;
    ++next_cycle;
    return sync;
  }
};

}  // namespace shaken::md
