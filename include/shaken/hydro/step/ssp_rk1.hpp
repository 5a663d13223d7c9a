#pragma once
// SSP-RK1: forward Euler as a one-stage strong-stability-preserving Runge–Kutta scheme
// (scheme M's first-order stepper).

#include <array>

#include "shaken/hydro/step/concept.hpp"

namespace shaken::hydro::step {

struct SspRk1 {
  static constexpr int stages = 1;
  static constexpr std::array<Stage, 1> table{{{0.0, 0.0, 1.0}}};
};
static_assert(ExplicitStepper<SspRk1>);

}  // namespace shaken::hydro::step
