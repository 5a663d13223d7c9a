#pragma once
// Forward Euler with the adaptive step of physics.md §4.3, the stepper of scheme R: the
// step follows the stable target from below by an additive growth per step and drops to
// it at once when above it, capped at dt_max (ReferenceControls holds the numbers).

#include <algorithm>
#include <array>

#include "shaken/hydro/step/concept.hpp"

namespace shaken::hydro::step {

struct AdaptiveEuler {
  static constexpr int stages = 1;
  static constexpr std::array<Stage, 1> table{{{0.0, 0.0, 1.0}}};
  /// The controller's next step from the last one and the stable target.
  static double next_dt(double dt, double target, double growth, double dt_max) noexcept {
    if (dt > target)
      dt = target;
    else
      dt += growth;
    return std::min(dt, dt_max);
  }
};
static_assert(ExplicitStepper<AdaptiveEuler>);

}  // namespace shaken::hydro::step
