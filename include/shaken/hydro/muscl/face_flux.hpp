#pragma once
// Scheme M's face-flux kernel (physics.md §4.8): MUSCL reconstruction of (n, u, T) with a
// SlopeLimiter, floors, the model's p and c_s at the face states, a RiemannSolver for the
// inviscid flux, then the centred viscous and heat fluxes. Pure: reads the cells of a face's
// stencil (FaceCells) from buffers (LineBuffers), writes the face's fluxes; on double or an
// xsimd batch of faces whose cells lie at consecutive indices: consecutive faces of one line
// buffer (the vertical faces), or the same horizontal face at consecutive heights, read from
// the grid's arrays directly (muscl/engine.hpp).

#include <concepts>
#include <cstddef>

#include "shaken/hydro/flux/concept.hpp"
#include "shaken/hydro/kernels/stress.hpp"
#include "shaken/hydro/limiter/concept.hpp"
#include "shaken/hydro/model.hpp"
#include "shaken/hydro/simd.hpp"

namespace shaken::hydro::muscl {

/// The buffers the kernel reads, one per cell field (a line's copy with two ghosts per side,
/// or the grid's arrays), and those it writes the face fluxes into.
template <int D>
struct LineBuffers {
  static constexpr int nf = D + 2;
  // buffer slots: 0 n, 1..D u, D+1 T, D+2 mu, D+3 lambda, D+4 kappa
  static constexpr int kN = 0, kU = 1, kT = D + 1, kMu = D + 2, kLam = D + 3, kKap = D + 4;
  static constexpr int nbuf = D + 5;
  const double* buf[nbuf];
  const double* grad[D][D];  ///< tangential gradients ∂_c u_b (c != axis), D > 1
  double* flux[nf];
};

/// Where the kernel finds the four cells jf - 2 ... jf + 1 of face(s) jf (the face between
/// cells jf - 1 and jf) in every buffer, for lane 0 (lane l at index + l), and where it stores
/// the face's fluxes.
struct FaceCells {
  std::size_t cell[4];
  std::size_t out;
};
/// Face jf of a line view: cells at buffer indices jf ... jf + 3, flux jf (a view whose
/// index j is cell j - 2, or, offset by the caller, the column's cells themselves).
inline FaceCells line_face(std::size_t jf) noexcept { return {{jf, jf + 1, jf + 2, jf + 3}, jf}; }
/// The face between columns whose bases are base[1] and base[2] (base[0], base[3]: the
/// columns beyond them) at height k: cells base[o] + k, flux k.
inline FaceCells column_face(const std::size_t (&base)[4], std::size_t k) noexcept {
  return {{base[0] + k, base[1] + k, base[2] + k, base[3] + k}, k};
}

/// The face's constants: floors, c_v, the grid step along the axis, the model's parameters.
template <class Model>
struct FaceConstants {
  double density_floor, temperature_floor, cv, h;
  const typename Model::Params* model;
};

/// p and c_s² at a reconstructed face state: the model's own pair if it has one, else
/// sharing χ when it can.
template <class Model, class T>
inline void pressure_and_sound_speed(const T& n, const T& t, const typename Model::Params& m, T& p,
                                     T& c2) noexcept {
  if constexpr (requires { Model::template pressure_and_sound_speed2<T>(n, t, m, p, c2); }) {
    Model::template pressure_and_sound_speed2<T>(n, t, m, p, c2);
  } else if constexpr (requires { Model::template closures_and_rates<T>(n, t, m); }) {
    const auto ls = Model::template closures_and_rates<T>(n, t, m);
    p = ls.cl.p;
    c2 = ls.c2;
  } else {
    p = Model::template closures<T>(n, t, m).p;
    c2 = Model::template sound_speed2<T>(n, t, m);
  }
}

// The kernels of one face below are forced inline into face_flux (out of line, the two
// face states went through memory and each side reloaded the stencil: the face flux 12 %
// slower); what each returns is kept as the rounded value it was as a separate call
// (simd::rounded), so the fluxes do not depend on the inlining.
using simd::rounded;

/// One MUSCL-reconstructed variable on the two sides of face(s) jf.
template <class T>
struct FaceValues {
  T left, right;
};

/// The values of buffer x on the left and right of face(s) at from its four cells
/// jf - 2 ... jf + 1, limited slopes by Lim.
template <class T, class Lim>
[[gnu::always_inline]] inline FaceValues<T> reconstruct(const double* x, const FaceCells& at) noexcept {
  const T xm = simd::load<T>(x + at.cell[0]), x0 = simd::load<T>(x + at.cell[1]),
          x1 = simd::load<T>(x + at.cell[2]), x2 = simd::load<T>(x + at.cell[3]);
  const T d1 = x1 - x0;
  return {x0 + T(0.5) * Lim::slope(x0 - xm, d1), x1 - T(0.5) * Lim::slope(d1, x2 - x1)};
}

/// The floored state on one side of a face along axis A from its reconstructed n, T and
/// u: U, the physical flux F, u_n, c_s (flux::FaceState).
template <class T, int D, int A, class Model>
[[gnu::always_inline]] inline flux::FaceState<T, D + 2> face_side(
    const T& n_rec, const T& t_rec, const T (&u)[D], const FaceConstants<Model>& k) noexcept {
  using std::sqrt;
  const T n = simd::vmax(n_rec, T(k.density_floor));
  const T t = simd::vmax(t_rec, T(k.temperature_floor));
  flux::FaceState<T, D + 2> s;
  T p;
  pressure_and_sound_speed<Model>(n, t, *k.model, p, s.c);
  p = rounded(p);
  s.c = sqrt(rounded(s.c));
  T kin = u[0] * u[0];
  for (int b = 1; b < D; ++b) kin = kin + u[b] * u[b];
  s.un = u[A];
  s.U[0] = n;
  s.F[0] = n * u[A];
  for (int b = 0; b < D; ++b) {
    s.U[1 + b] = n * u[b];
    s.F[1 + b] = n * u[A] * u[b];
  }
  s.F[1 + A] = s.F[1 + A] + p;
  s.U[D + 1] = n * (T(0.5) * kin + T(k.cv) * t);
  s.F[D + 1] = (s.U[D + 1] + p) * u[A];
  for (int f = 0; f < D + 2; ++f) {
    s.U[f] = rounded(s.U[f]);
    s.F[f] = rounded(s.F[f]);
  }
  return s;
}

/// Which part of the viscous and heat fluxes the face flux carries: all of it (the explicit
/// steppers), or, on the vertical faces, only the terms without a vertical derivative ∂_z u_b
/// or ∂_z T, which an IMEX stepper solves implicitly per column (muscl/implicit_column.hpp,
/// physics.md §4.10): the explicit remainder of τ_zz is (λ − 2μ/d) Σ_{c≠z} ∂_c u_c, of τ_zb
/// it is μ ∂_b u_z, with their work; the heat flux is all implicit.
struct ExplicitTransport {};
struct ImplicitVerticalTransport {};
template <class V>
concept VerticalTransport =
    std::same_as<V, ExplicitTransport> || std::same_as<V, ImplicitVerticalTransport>;

/// Adds the viscous and heat fluxes (centred, transport coefficients averaged from the
/// two cells, tangential gradients averaged from the cells) to F, or with
/// ImplicitVerticalTransport along z their explicit remainder only.
template <class T, int D, int A, class Model, VerticalTransport V = ExplicitTransport>
[[gnu::always_inline]] inline void add_viscous_flux(const LineBuffers<D>& lb, const FaceCells& at,
                                                    double h, T (&F)[D + 2]) noexcept {
  constexpr bool implicit_part = std::same_as<V, ImplicitVerticalTransport> && A == D - 1;
  if constexpr (implicit_part && D == 1) return;  // the column: everything is implicit
  using L = LineBuffers<D>;
  const std::size_t l = at.cell[1], r = at.cell[2];
  const auto ld = [&](int s, std::size_t i) { return simd::load<T>(lb.buf[s] + i); };
  const T mu = T(0.5) * (ld(L::kMu, l) + ld(L::kMu, r));
  const T lam = T(0.5) * (ld(L::kLam, l) + ld(L::kLam, r));
  const T kap = T(0.5) * (ld(L::kKap, l) + ld(L::kKap, r));
  T du[D][D];  // du[b][c] = ∂_c u_b at the face
  for (int b = 0; b < D; ++b)
    for (int c = 0; c < D; ++c) {
      if (c == A) {
        du[b][c] = (ld(L::kU + b, r) - ld(L::kU + b, l)) / T(h);
      } else if constexpr (D > 1) {
        du[b][c] = T(0.5) * (simd::load<T>(lb.grad[b][c] + l) + simd::load<T>(lb.grad[b][c] + r));
      }
    }
  T div = du[0][0];
  for (int c = 1; c < D; ++c) div = div + du[c][c];
  const kernels::ViscousStress<T, Model::particle_dim> vs(mu, lam);
  T work = T(0.0);
  for (int b = 0; b < D; ++b) {
    T tau;
    if constexpr (implicit_part)
      tau = b == A ? vs.lam2 * (div - du[A][A]) : vs.shear(mu, du[A][b]);
    else
      tau = b == A ? vs.diagonal(du[A][A], div) : vs.shear(mu, du[A][b] + du[b][A]);
    F[1 + b] = F[1 + b] - tau;
    work = work + tau * (T(0.5) * (ld(L::kU + b, l) + ld(L::kU + b, r)));
  }
  if constexpr (implicit_part) {
    F[D + 1] = F[D + 1] - work;
  } else {
    const T q = -(kap * (ld(L::kT, r) - ld(L::kT, l)) / T(h));
    F[D + 1] = F[D + 1] + (q - work);
  }
}

/// The flux through the face(s) `at` along axis A, into lb.flux at at.out.
template <class T, int D, int A, class Model, flux::RiemannSolver Flux, limiter::SlopeLimiter Lim,
          VerticalTransport V = ExplicitTransport>
inline void face_flux(const LineBuffers<D>& lb, const FaceCells& at,
                      const FaceConstants<Model>& k) noexcept {
  using LB = LineBuffers<D>;
  const FaceValues<T> n = reconstruct<T, Lim>(lb.buf[LB::kN], at);
  const FaceValues<T> t = reconstruct<T, Lim>(lb.buf[LB::kT], at);
  T uL[D], uR[D];
  for (int b = 0; b < D; ++b) {
    const FaceValues<T> u = reconstruct<T, Lim>(lb.buf[LB::kU + b], at);
    uL[b] = u.left;
    uR[b] = u.right;
  }
  const auto L = face_side<T, D, A, Model>(n.left, t.left, uL, k);
  const auto R = face_side<T, D, A, Model>(n.right, t.right, uR, k);
  T F[D + 2];
  Flux::flux(L, R, F);
  for (T& x : F) x = rounded(x);
  if constexpr (Model::has_transport) add_viscous_flux<T, D, A, Model, V>(lb, at, k.h, F);
  for (int f = 0; f < D + 2; ++f) simd::store(lb.flux[f] + at.out, F[f]);
}

}  // namespace shaken::hydro::muscl
