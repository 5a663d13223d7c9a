#pragma once
// The approximate Riemann solver policy of scheme M (physics.md §4.8).
//
// A Riemann flux is a stateless type with one static function template
//   template <class T, int N>
//   static void flux(const FaceState<T, N>& L, const FaceState<T, N>& R, T (&F)[N]) noexcept;
// the numerical flux F of the N conserved variables through a face from the reconstructed
// states on its left (L) and right (R) side, on double or on an xsimd batch of faces.
// Fluxes live one per header in this folder (hll.hpp, rusanov.hpp); a user's own flux is
// any type that satisfies RiemannSolver.

#include <concepts>

#include "shaken/hydro/simd.hpp"

namespace shaken::hydro::flux {

/// One side of a face: conserved variables U, their physical flux F along the face
/// normal, the normal velocity u_n and the sound speed c.
template <class T, int N>
struct FaceState {
  T U[N];
  T F[N];
  T un;
  T c;
};

template <class R>
concept RiemannSolver = requires(const FaceState<double, 3>& s, double (&F)[3],
                                 const FaceState<xsimd::batch<double>, 5>& b,
                                 xsimd::batch<double> (&G)[5]) {
  { R::flux(s, s, F) }
  noexcept;
  { R::flux(b, b, G) }
  noexcept;
};

}  // namespace shaken::hydro::flux
