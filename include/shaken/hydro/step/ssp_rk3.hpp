#pragma once
// SSP-RK3 (Shu and Osher): U¹ = U⁰ + Δt L(U⁰, t); U² = ¾ U⁰ + ¼ (U¹ + Δt L(U¹, t + Δt));
// U = ⅓ U⁰ + ⅔ (U² + Δt L(U², t + ½Δt)). Third order, CFL coefficient 1; the stage
// weights of the step's average are 1/6, 1/6, 2/3.

#include <array>

#include "shaken/hydro/step/concept.hpp"

namespace shaken::hydro::step {

struct SspRk3 {
  static constexpr int stages = 3;
  static constexpr std::array<Stage, 3> table{
      {{0.0, 0.0, 1.0 / 6}, {1.0, 0.75, 1.0 / 6}, {0.5, 1.0 / 3.0, 2.0 / 3}}};
};
static_assert(ExplicitStepper<SspRk3>);

}  // namespace shaken::hydro::step
