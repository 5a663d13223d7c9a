#pragma once
// The HLL flux (Harten, Lax and van Leer) with Davis's wave-speed estimates
// S_L = min(u_L - c_L, u_R - c_R), S_R = max(u_L + c_L, u_R + c_R): the upwind flux where
// both waves go one way, else the flux of the single intermediate state. Scheme M's
// default. A RiemannSolver (flux/concept.hpp).

#include "shaken/hydro/flux/concept.hpp"

namespace shaken::hydro::flux {

struct Hll {
  template <class T, int N>
  static void flux(const FaceState<T, N>& L, const FaceState<T, N>& R, T (&F)[N]) noexcept {
    const T SL = simd::vmin(L.un - L.c, R.un - R.c);
    const T SR = simd::vmax(L.un + L.c, R.un + R.c);
    const auto left = SL >= T(0.0), right = SR <= T(0.0);
    const T inv = T(1.0) / simd::select(SR > SL, SR - SL, T(1.0));
    for (int f = 0; f < N; ++f) {
      const T mid = (SR * L.F[f] - SL * R.F[f] + SL * SR * (R.U[f] - L.U[f])) * inv;
      F[f] = simd::select(left, L.F[f], simd::select(right, R.F[f], mid));
    }
  }
};
static_assert(RiemannSolver<Hll>);

}  // namespace shaken::hydro::flux
