#pragma once
// The sinusoidally oscillating bottom plate (physics.md §1.1):
//   z_p(t) = A [1 - cos(ω t)],  ż_p = A ω sin(ω t),  z̈_p = A ω² cos(ω t) = Γ g cos(ω t).
// At f t = integer the plate is at its lowest point z = 0, momentarily at rest, with the
// largest upward acceleration; at f t = 1/2 it is at its highest point z = 2A.

#include <cmath>

namespace shaken {

struct Plate {
  double amplitude = 0.0;  ///< A (lengths in σ)
  double omega = 0.0;      ///< ω = 2π f (in sqrt(g/σ))

  double position(double t) const noexcept { return amplitude * (1.0 - std::cos(omega * t)); }
  double velocity(double t) const noexcept { return amplitude * omega * std::sin(omega * t); }
  double acceleration(double t) const noexcept {
    return amplitude * omega * omega * std::cos(omega * t);
  }
  /// Largest |z̈_p| = A ω² (= Γ g).
  double max_acceleration() const noexcept { return amplitude * omega * omega; }
  /// Highest position 2A.
  double top() const noexcept { return 2.0 * amplitude; }
  /// Effective gravity in the plate frame, g_eff(t) = g + z̈_p(t) (physics.md §3.1).
  double effective_gravity(double t, double g = 1.0) const noexcept {
    return g + acceleration(t);
  }
};

}  // namespace shaken
