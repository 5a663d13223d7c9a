#pragma once
// SSP-RK2 (Heun's method in Shu–Osher form): U¹ = U⁰ + Δt L(U⁰, t);
// U = ½ U⁰ + ½ (U¹ + Δt L(U¹, t + Δt)). Second order, CFL coefficient 1.

#include <array>

#include "shaken/hydro/step/concept.hpp"

namespace shaken::hydro::step {

struct SspRk2 {
  static constexpr int stages = 2;
  static constexpr std::array<Stage, 2> table{{{0.0, 0.0, 0.5}, {1.0, 0.5, 0.5}}};
};
static_assert(ExplicitStepper<SspRk2>);

}  // namespace shaken::hydro::step
