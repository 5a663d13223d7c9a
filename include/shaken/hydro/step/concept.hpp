#pragma once
// The time-stepper policy. An explicit stepper is a stateless type that owns its
// coefficient table: `stages` Shu–Osher stages, stage s computing
//   U <- a_s U⁰ + (1 - a_s) (U + Δt L(U, t + c_s Δt)),
// with U⁰ the state at the step's start, and w_s the stage's weight in the step's time
// average of a stage quantity (the wall stress). A new explicit stepper is one new type
// with its table; a scheme states which steppers it accepts (Scheme::supports).

#include <array>
#include <concepts>
#include <cstddef>
#include <iterator>

namespace shaken::hydro::step {

/// One Shu–Osher stage: time offset c (in units of Δt), weight a of the step's initial
/// state, weight w of the stage in the step's average.
struct Stage {
  double c = 0.0;
  double a = 0.0;
  double w = 1.0;
};

template <class S>
concept ExplicitStepper = requires {
  { S::stages } -> std::convertible_to<int>;
  { S::table[0] } -> std::convertible_to<Stage>;
}
&&S::stages >= 1 && std::size(S::table) == static_cast<std::size_t>(S::stages);

}  // namespace shaken::hydro::step
