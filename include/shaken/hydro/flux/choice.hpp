#pragma once
// The run-time names of scheme M's Riemann flux and limiter (MusclControls::flux and
// ::limiter, a choice made at run time) mapped once to the policy types: with_policies
// calls f.template operator()<Flux, Limiter>() for the pair the enums name. Only the
// run-time-selected scheme::Muscl uses it; scheme::MusclWith<Flux, Limiter> names its
// policies at compile time.

#include <string>
#include <type_traits>
#include <utility>

#include "shaken/core/error.hpp"

#include "shaken/hydro/flux/hll.hpp"
#include "shaken/hydro/flux/rusanov.hpp"
#include "shaken/hydro/limiter/minmod.hpp"
#include "shaken/hydro/limiter/monotonized_central.hpp"
#include "shaken/hydro/limiter/van_leer.hpp"
#include "shaken/hydro/params.hpp"

namespace shaken::hydro::flux {

inline const char* name(Limiter l) noexcept {
  switch (l) {
    case Limiter::minmod: return "minmod";
    case Limiter::van_leer: return "van_leer";
    case Limiter::monotonized_central: return "monotonized_central";
  }
  return "(not a Limiter)";
}
inline const char* name(RiemannFlux r) noexcept {
  switch (r) {
    case RiemannFlux::hll: return "hll";
    case RiemannFlux::rusanov: return "rusanov";
  }
  return "(not a RiemannFlux)";
}

template <class F>
decltype(auto) with_limiter(Limiter l, F&& f) {
  switch (l) {
    case Limiter::minmod:
      return f.template operator()<limiter::Minmod>();
    case Limiter::van_leer:
      return f.template operator()<limiter::VanLeer>();
    case Limiter::monotonized_central:
      return f.template operator()<limiter::MonotonizedCentral>();
  }
  throw InvalidParameter("muscl.limiter", std::to_string(static_cast<int>(l)),
                         "minmod, van_leer, monotonized_central");
}

template <class F>
decltype(auto) with_policies(RiemannFlux r, Limiter l, F&& f) {
  return with_limiter(l, [&]<class Lim>() -> decltype(auto) {
    switch (r) {
      case RiemannFlux::hll:
        return f.template operator()<Hll, Lim>();
      case RiemannFlux::rusanov:
        return f.template operator()<Rusanov, Lim>();
    }
    throw InvalidParameter("muscl.flux", std::to_string(static_cast<int>(r)), "hll, rusanov");
  });
}

/// scheme::MusclWith<Flx, Lim> names its pair at compile time. MusclControls::flux and
/// ::limiter must then keep their defaults or name that same pair: a different run-time
/// choice is refused here, not ignored. (Setting a control to its default value cannot be
/// told from leaving it; a pair of the user's own is named by the type alone.)
template <class Flx, class Lim>
void require_named_pair(const MusclControls& mc) {
  const MusclControls def{};
  with_policies(mc.flux, mc.limiter, [&]<class F2, class L2>() {
    if (mc.flux != def.flux && !std::is_same_v<Flx, F2>)
      throw InvalidParameter("muscl.flux", name(mc.flux),
                             "the flux scheme::MusclWith names, or the default (hll)");
    if (mc.limiter != def.limiter && !std::is_same_v<Lim, L2>)
      throw InvalidParameter("muscl.limiter", name(mc.limiter),
                             "the limiter scheme::MusclWith names, or the default "
                             "(monotonized_central)");
  });
}

}  // namespace shaken::hydro::flux
