#pragma once
// The plate frame of the continuum solver (physics.md §3.1): the plate's motion is core's
// Plate; the effective gravity is written in the exact form the solver has always used,
// g (1 + Γ cos ωt), which is not the same double as Plate::effective_gravity's
// g + A ω² cos ωt in general (A ω² = Γ g only up to round-off), so the solver's results
// stay bit for bit what they were.

#include <cmath>

#include "shaken/core/plate.hpp"

namespace shaken::hydro {

struct PlateFrame {
  Plate plate{};       ///< A and ω (both 0 for a static plate)
  double g = 1.0;      ///< gravity
  double Gamma = 0.0;  ///< Γ = A ω²/g

  /// g_eff(t) = g (1 + Γ cos ωt).
  double effective_gravity(double t) const noexcept {
    return g * (1.0 + Gamma * std::cos(plate.omega * t));
  }
  /// z_p(t) = A (1 - cos ωt) (Plate::position).
  double position(double t) const noexcept { return plate.position(t); }
};

}  // namespace shaken::hydro
