#pragma once
// The message of the event loop's watchdog (Params::stall; docs/robustness.md, "Runs that
// never end"): what the stalled window did and which particles the next events name.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/core/stall.hpp"
#include "shaken/md/event.hpp"
#include "shaken/md/state.hpp"

namespace shaken::md {

/// Tallies of the particles named by the next events: (particle, count).
class Culprits {
 public:
  void note(std::int32_t i) {
    if (i < 0) return;
    for (auto& w : who_)
      if (w.first == i) return void(++w.second);
    who_.emplace_back(i, 1);
  }
  /// "3 (12), 7 (4)": the six most named, most first; "none" if there is none.
  std::string names() {
    std::sort(who_.begin(), who_.end(), [](auto& x, auto& y) { return x.second > y.second; });
    std::string s;
    for (std::size_t k = 0; k < who_.size() && k < 6; ++k)
      s += (k ? ", " : "") + std::to_string(who_[k].first) + " (" +
           std::to_string(who_[k].second) + ")";
    return s.empty() ? "none" : s;
  }

 private:
  std::vector<std::pair<std::int32_t, int>> who_;
};

/// Processes (with `process`) up to 64 next events of `queue` and names the particles they
/// involve, most named first: the stuck state repeats, so they are the culprits.
template <class Queue, class Process>
std::string next_events_culprits(Queue& queue, Process&& process) {
  Culprits who;
  for (int k = 0; k < 64 && !queue.empty(); ++k) {
    const Event& e = queue.top();
    if (e.kind != EventKind::sample && e.kind != EventKind::cycle) {
      who.note(e.i);
      if (e.kind == EventKind::pair) who.note(e.j);
    }
    const Event x = queue.pop();
    process(x);
  }
  return who.names();
}

/// The watchdog's message for a window [a, b] of counters that advanced the clock by
/// `advance` at time `now`.
inline std::string stall_message(double now, std::uint64_t window, double advance,
                                 double min_advance, const Counters& a, const Counters& b,
                                 const std::string& names) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "MD stalled at t = %.17g: %llu events advanced the clock by %.3g (less than "
                "stall.min_advance = %.3g): %llu pair, %llu plate, %llu ceiling collisions, "
                "%llu at the previous collision's time, %llu stale; particles of the next "
                "events (count): %s. Inelastic collapse (a constant restitution without a "
                "collapse guard?) or events that do not advance the clock.",
                now, static_cast<unsigned long long>(window), advance, min_advance,
                static_cast<unsigned long long>(b.pair - a.pair),
                static_cast<unsigned long long>(b.plate - a.plate),
                static_cast<unsigned long long>(b.ceiling - a.ceiling),
                static_cast<unsigned long long>(b.same_time - a.same_time),
                static_cast<unsigned long long>(b.stale - a.stale), names.c_str());
  return buf;
}

/// The event loop's watchdog (Params::stall), polled every kPollEvents pops.
class Watchdog {
 public:
  /// Every rule.window pops the clock must have advanced by rule.min_advance, else throws
  /// Stalled, naming the particles of the next events (processed by `process`; `now` gives
  /// the time after them).
  template <class Queue, class Process, class Now>
  void poll(std::uint64_t pops, double now, const StallRule& rule, const Counters& c, Queue& q,
            Process&& process, Now&& time_after) {
    if (rule.window == 0 || pops % rule.window != 0) return;
    if (watch_.stalled(now, rule)) [[unlikely]] fail(rule, c, q, process, time_after);
    start_ = c;
  }

 private:
  template <class Queue, class Process, class Now>
  [[noreturn, gnu::cold, gnu::noinline]] void fail(const StallRule& rule, const Counters& c,
                                                   Queue& q, Process& process, Now& time_after) {
    const Counters a = start_, b = c;  // the window, before the look below
    const double advance = watch_.last_advance();
    const std::string names = next_events_culprits(q, process);
    throw Stalled(stall_message(time_after(), rule.window, advance, rule.min_advance, a, b, names));
  }

  StallWatch watch_{};
  Counters start_{};
};

}  // namespace shaken::md
