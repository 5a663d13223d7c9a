#pragma once
// Progress watchdogs (docs/robustness.md, "Runs that never end"). A simulation whose
// clock stops advancing -- MD events piling up at one instant (inelastic collapse, a
// prediction loop), a continuum step that has collapsed -- would otherwise run for ever
// without output. The engines check their progress against a StallRule at fixed intervals
// of work and throw Stalled, naming the cause, when a window of work has not moved the
// clock far enough.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "shaken/core/error.hpp"

namespace shaken {

/// Thrown by an engine whose simulated time no longer advances; what() names the cause.
struct Stalled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Over every `window` units of work (popped MD events, continuum steps) the simulated
/// time must advance by at least `min_advance`. window = 0 turns the check off.
struct StallRule {
  std::uint64_t window = 0;
  double min_advance = 0.0;

  void validate(const char* name) const {
    const std::string n(name);
    if (window > 0 && !(std::isfinite(min_advance) && min_advance > 0.0))
      throw InvalidParameter(n + ".min_advance", min_advance, "(0, inf) when the check is on");
  }
};

/// The watchdog's state: state in (the clock at the end of a window), verdict out.
class StallWatch {
 public:
  /// True if the window that ends at clock `now` advanced less than the rule requires
  /// since the previous call (the first call only starts the first window).
  bool stalled(double now, const StallRule& rule) noexcept {
    const bool first = !started_;
    const double advance = now - start_;
    started_ = true;
    start_ = now;
    last_advance_ = advance;
    return !first && !(advance >= rule.min_advance);
  }
  /// The advance of the last completed window.
  double last_advance() const noexcept { return last_advance_; }
  /// Forget the current window (after a restore or a deliberate jump of the clock).
  void restart() noexcept { started_ = false; }

 private:
  bool started_ = false;
  double start_ = 0.0;
  double last_advance_ = 0.0;
};

}  // namespace shaken
