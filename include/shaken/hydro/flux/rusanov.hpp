#pragma once
// The Rusanov (local Lax–Friedrichs) flux: the mean of the two physical fluxes minus
// S/2 (U_R - U_L), S = max(|u_L| + c_L, |u_R| + c_R). More diffusive than HLL. A
// RiemannSolver (flux/concept.hpp).

#include "shaken/hydro/flux/concept.hpp"

namespace shaken::hydro::flux {

struct Rusanov {
  template <class T, int N>
  static void flux(const FaceState<T, N>& L, const FaceState<T, N>& R, T (&F)[N]) noexcept {
    using std::abs;
    const T S = simd::vmax(abs(L.un) + L.c, abs(R.un) + R.c);
    for (int f = 0; f < N; ++f) F[f] = T(0.5) * (L.F[f] + R.F[f]) - T(0.5) * S * (R.U[f] - L.U[f]);
  }
};
static_assert(RiemannSolver<Rusanov>);

}  // namespace shaken::hydro::flux
