#pragma once
// Scheme (R): the reference scheme reconstructed from [RC] (physics.md §4.2-§4.5); the
// engine is in reference/engine.hpp (with reference/passes.hpp and
// reference/stabilisation.hpp). Its stepper is step::AdaptiveEuler (§4.3).

#include <type_traits>

#include "shaken/hydro/reference/engine.hpp"
#include "shaken/hydro/step.hpp"

namespace shaken::hydro {

namespace scheme {
/// The reference scheme (R) of physics.md §4.2-§4.5. `Simd = false` selects the scalar
/// path (same kernels on double), for cross-checks and benchmarks.
template <bool Simd = true>
struct ReferenceT {
  template <class Stepper>
  static constexpr bool supports = std::is_same_v<Stepper, step::AdaptiveEuler>;
  template <int D, class Model, class Stepper>
  using Engine = detail::ReferenceEngine<D, Model, Simd>;
};
using Reference = ReferenceT<true>;
using ReferenceScalar = ReferenceT<false>;
}  // namespace scheme

}  // namespace shaken::hydro
