#pragma once
// Time-stepping policies. Scheme R is driven by AdaptiveEuler (forward Euler with the
// adaptive step of physics.md §4.3); scheme M by the Shu–Osher strong-stability-
// preserving Runge–Kutta schemes of order 1-3 with a stable step from the advective
// (sound speed), diffusive and cooling limits.

namespace shaken::hydro::step {
struct AdaptiveEuler {
  static constexpr int stages = 1;
};
struct SspRk1 {
  static constexpr int stages = 1;
};
struct SspRk2 {
  static constexpr int stages = 2;
};
struct SspRk3 {
  static constexpr int stages = 3;
};
}  // namespace shaken::hydro::step
