#pragma once
// The run-time names of scheme M's Riemann flux and limiter (MusclControls::flux and
// ::limiter, the command line's choice) mapped once to the policy types: with_policies
// calls f.template operator()<Flux, Limiter>() for the pair the enums name. Only the
// run-time-selected scheme::Muscl uses it; scheme::MusclWith<Flux, Limiter> names its
// policies at compile time.

#include <utility>

#include "shaken/hydro/flux/hll.hpp"
#include "shaken/hydro/flux/rusanov.hpp"
#include "shaken/hydro/limiter/minmod.hpp"
#include "shaken/hydro/limiter/monotonized_central.hpp"
#include "shaken/hydro/limiter/van_leer.hpp"
#include "shaken/hydro/params.hpp"

namespace shaken::hydro::flux {

template <class F>
decltype(auto) with_limiter(Limiter l, F&& f) {
  switch (l) {
    case Limiter::minmod:
      return f.template operator()<limiter::Minmod>();
    case Limiter::van_leer:
      return f.template operator()<limiter::VanLeer>();
    case Limiter::monotonized_central:
    default:
      return f.template operator()<limiter::MonotonizedCentral>();
  }
}

template <class F>
decltype(auto) with_policies(RiemannFlux r, Limiter l, F&& f) {
  return with_limiter(l, [&]<class Lim>() -> decltype(auto) {
    if (r == RiemannFlux::hll) return f.template operator()<Hll, Lim>();
    return f.template operator()<Rusanov, Lim>();
  });
}

}  // namespace shaken::hydro::flux
