#pragma once
// The implicit stage of scheme M's IMEX stepper for one column (physics.md §4.10): the
// vertical viscous and heat fluxes, solved for the stage value U_i of
//     U_i - h I(U_i) = r,   h = Ã_ii Δt,
// with r the stage's explicit part. I is the part of the vertical face fluxes of
// muscl/face_flux.hpp that holds the vertical derivatives ∂_z u_b and ∂_z T:
//     momentum b:  ∂_z(c_b ∂_z u_b),  c_b = μ (b tangential), 2μ(1 - 1/d) + λ (b = z);
//     energy:      ∂_z(κ ∂_z T) + ∂_z W,  W = Σ_b c_b (∂_z u_b) ū_b   (the work of that stress)
// on the faces (coefficients averaged from the two cells, ū the face mean, ∂_z the centred
// difference), mass untouched. The walls as in face_flux.hpp: mirror ghosts (u_z odd, the
// rest even), no flux of tangential momentum, heat or work; the wall's normal stress −c_z ∂_z u_z
// is returned (its part of Π_zz at the plate and the ceiling).
//
// The coefficients depend on T, so the stage is nonlinear. Each pass freezes them at a state
// and solves linear systems: the velocities (one tridiagonal system per component, capacity n),
// then T (capacity c_v n, the work of the new velocities on the right). Pass 1 takes them from
// r, which differs from U_i by O(Δt), an O(Δt²) error of the stage (first order); pass 2 from
// pass 1's result, O(Δt²) from U_i, so an O(Δt³) stage error, as second order needs.
// Σ_k n u_b (b tangential) and Σ_k E are conserved exactly (every flux telescopes, the walls
// carry none) where n is above the density floor; Σ_k n u_z changes by
// h (Π_impl(plate) − Π_impl(ceiling))/Δz.
//
// The stage is written once over a number type T. T = double solves one column (the 1-D
// grid; the coefficient pass then runs on batches of cells). T = an xsimd batch solves as
// many columns as it has lanes, each lane one column with the operations of the scalar
// solve (2-D and 3-D: the columns of a grid are independent, and the elimination, a
// serial chain of divisions along z, then runs on all lanes at once). A lane's result
// depends on its own column only, so which columns share a batch changes no bit: a
// decomposed run, whose batches follow its block, equals the one-process run.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "shaken/hydro/grid.hpp"
#include "shaken/core/simd.hpp"
#include "shaken/hydro/kernels/implicit_diffusion.hpp"
#include "shaken/hydro/model.hpp"

namespace shaken::hydro::muscl {

/// What every column of a stage shares.
template <class Model>
struct ImplicitConstants {
  double dz;
  double cv;
  double density_floor;
  double temperature_floor;
  const typename Model::Params* model;
};

/// Width: the execution width of the one-column coefficient pass (simd::Batches<> or
/// simd::Scalar); T: double (one column) or a batch (one column per lane).
template <int D, class Model, simd::Lanes Width = simd::Batches<>, simd::Number T = double>
class ImplicitColumns {
 public:
  static constexpr std::size_t vz = D - 1;
  static constexpr std::size_t lanes = simd::Io<T>::size;
  /// Coefficient passes: 2 for second order (see above); 1 is first order (for tests).
  int passes = 2;
  using Constants = ImplicitConstants<Model>;
  /// Fields n, n u_0 … n u_{D-1}, E of one column, from its first cell (contiguous along z).
  using In = std::array<const double*, D + 2>;
  using Out = std::array<double*, D + 2>;

  void resize(std::size_t nz) {
    for (auto* v : {&n_, &T_, &mu_, &lam_, &kap_, &kf_, &cap_, &a_, &b_, &c_, &w_})
      v->assign(nz + 1, T(0.0));
    for (auto& u : u_) u.assign(nz, T(0.0));
    if constexpr (lanes > 1)
      for (auto& f : rin_) f.assign(nz, T(0.0));
  }

  /// One column (T = double): r holds the stage's explicit value, U receives U_i (U and r
  /// may not overlap). Returns the implicit part of Π_zz at the walls.
  WallStress solve(const In& r, const Out& U, std::size_t nz, double h, const Constants& k)
    requires(lanes == 1)
  {
    return solve(std::array<In, 1>{r}, std::array<Out, 1>{U}, 1, nz, h, k)[0];
  }

  /// Columns r[l] → U[l] for the lanes l < count (count ≥ 1; the other lanes repeat column
  /// count − 1 and write nothing).
  std::array<WallStress, lanes> solve(const std::array<In, lanes>& r, const std::array<Out, lanes>& U,
                                      std::size_t count, std::size_t nz, double h, const Constants& k) {
    load(r, nz);
    for (std::size_t i = 0; i < nz; ++i) n_[i] = simd::vmax(in(0, i), T(k.density_floor));
    primitives(nz, k);  // pass 1's coefficients: from r
    for (int pass = 0; pass < passes; ++pass) {
      coefficients(nz, k);
      solve_velocities(nz, h, k.dz);
      solve_temperature(nz, h, k);
    }
    // Mass is untouched. The cells' u and T are stored with their own n: in a cell below the
    // density floor (solved with the floor as its capacity) the floors that follow the stage
    // then keep this u and T, as they do for the explicit stages.
    for (std::size_t i = 0; i < nz; ++i) {
      const T n = in(0, i);
      T ke = T(0.0);
      store(U, count, 0, i, n);
      for (std::size_t b = 0; b < D; ++b) {
        store(U, count, 1 + b, i, n * u_[b][i]);
        ke = ke + u_[b][i] * u_[b][i];
      }
      store(U, count, D + 1, i, n * (T(0.5) * ke + T(k.cv) * T_[i]));
    }
    // Π_zz's implicit part: −c_z ∂_z u_z at the wall faces (mirror ghost −u_z)
    const T cz0 = stress_coefficient(0, vz), czn = stress_coefficient(nz - 1, vz);
    const T plate = -cz0 * T(2.0) * u_[vz][0] / T(k.dz);
    const T ceiling = czn * T(2.0) * u_[vz][nz - 1] / T(k.dz);
    std::array<WallStress, lanes> w;
    if constexpr (lanes == 1) {
      w[0] = {plate, ceiling};
    } else {
      alignas(64) double p[lanes], c[lanes];
      plate.store_aligned(p);
      ceiling.store_aligned(c);
      for (std::size_t l = 0; l < lanes; ++l) w[l] = {p[l], c[l]};
    }
    return w;
  }

 private:
  /// One column is read in place; a batch's columns are first interleaved into rin_.
  void load(const std::array<In, lanes>& r, std::size_t nz) {
    if constexpr (lanes == 1) {
      r1_ = r[0];
    } else {
      alignas(64) double v[lanes];
      for (std::size_t f = 0; f < D + 2; ++f)
        for (std::size_t i = 0; i < nz; ++i) {
          for (std::size_t l = 0; l < lanes; ++l) v[l] = r[l][f][i];
          rin_[f][i] = T::load_aligned(v);
        }
    }
  }
  T in(std::size_t f, std::size_t i) const noexcept {
    if constexpr (lanes == 1)
      return r1_[f][i];
    else
      return rin_[f][i];
  }
  static void store(const std::array<Out, lanes>& U, std::size_t count, std::size_t f, std::size_t i,
                    const T& x) noexcept {
    if constexpr (lanes == 1) {
      U[0][f][i] = x;
    } else {
      alignas(64) double v[lanes];
      x.store_aligned(v);
      for (std::size_t l = 0; l < count; ++l) U[l][f][i] = v[l];
    }
  }
  /// u and T (floored) of the explicit value into u_, T_ (pass 1's coefficients).
  void primitives(std::size_t nz, const Constants& k) {
    for (std::size_t i = 0; i < nz; ++i) {
      T ke = T(0.0);
      for (std::size_t b = 0; b < D; ++b) {
        u_[b][i] = in(1 + b, i) / n_[i];
        ke = ke + u_[b][i] * u_[b][i];
      }
      T_[i] = simd::vmax((in(D + 1, i) / n_[i] - T(0.5) * ke) / T(k.cv), T(k.temperature_floor));
    }
  }
  /// μ, λ, κ at (n, T floored) of every cell: one column on xsimd batches of cells (scalar
  /// tail), a batch of columns height by height.
  void coefficients(std::size_t nz, const Constants& k) {
    // (a pass's T may dip below the floor; the coefficients take it floored, as the
    // explicit scheme's primitives do)
    const auto at = [&]<class X>(X n, X t, std::size_t i) {
      const auto cl = Model::template closures<X>(n, simd::vmax(t, X(k.temperature_floor)), *k.model);
      if constexpr (lanes == 1) {
        simd::store(mu_.data() + i, cl.mu);
        simd::store(lam_.data() + i, cl.lambda);
        simd::store(kap_.data() + i, cl.kappa);
      } else {
        mu_[i] = cl.mu;
        lam_[i] = cl.lambda;
        kap_[i] = cl.kappa;
      }
    };
    if constexpr (lanes == 1) {
      // (an int index: with size_t, GCC 12 warns of an iteration it assumes can wrap)
      simd::for_batches<Width>(0, static_cast<int>(nz), [&](int j, auto x) {
        using X = decltype(x);
        const auto i = static_cast<std::size_t>(j);
        at(simd::load<X>(n_.data() + i), simd::load<X>(T_.data() + i), i);
      });
    } else {
      for (std::size_t i = 0; i < nz; ++i) at(n_[i], T_[i], i);
    }
  }
  T stress_coefficient(std::size_t i, std::size_t b) const noexcept {
    constexpr double d = Model::particle_dim;
    return b == vz ? T(2.0) * mu_[i] * T(1.0 - 1.0 / d) + lam_[i] : mu_[i];
  }
  /// Face coefficients of cell values x: kf_[0], kf_[nz] at the walls (the mirror ghost's
  /// value equals the wall cell's), the mean of the two cells inside.
  template <class CellValue>
  void face_coefficients(std::size_t nz, CellValue&& x) {
    kf_[0] = x(0);
    for (std::size_t f = 1; f < nz; ++f) kf_[f] = T(0.5) * (x(f - 1) + x(f));
    kf_[nz] = x(nz - 1);
  }
  void solve_velocities(std::size_t nz, double h, double dz) {
    for (std::size_t b = 0; b < D; ++b) {
      face_coefficients(nz, [&](std::size_t i) { return stress_coefficient(i, b); });
      for (std::size_t i = 0; i < nz; ++i) u_[b][i] = in(1 + b, i) / n_[i];
      if (b == vz)
        kernels::implicit_diffusion_solve<kernels::ZeroValueWall, kernels::ZeroValueWall>(
            nz, n_.data(), kf_.data(), dz, h, u_[b].data(), a_.data(), b_.data(), c_.data());
      else
        kernels::implicit_diffusion_solve<kernels::NoFluxWall, kernels::NoFluxWall>(
            nz, n_.data(), kf_.data(), dz, h, u_[b].data(), a_.data(), b_.data(), c_.data());
    }
  }
  /// T from E = n(|u|²/2 + c_v T) with the heat flux implicit and the work W of the new
  /// velocities (faces inside only) on the right.
  void solve_temperature(std::size_t nz, double h, const Constants& k) {
    for (std::size_t f = 1; f < nz; ++f) {
      T W = T(0.0);
      for (std::size_t b = 0; b < D; ++b) {
        const T cb = T(0.5) * (stress_coefficient(f - 1, b) + stress_coefficient(f, b));
        W = W + cb * (u_[b][f] - u_[b][f - 1]) / T(k.dz) * T(0.5) * (u_[b][f] + u_[b][f - 1]);
      }
      w_[f] = W;
    }
    w_[0] = w_[nz] = T(0.0);
    for (std::size_t i = 0; i < nz; ++i) {
      T ke = T(0.0);
      for (std::size_t b = 0; b < D; ++b) ke = ke + u_[b][i] * u_[b][i];
      cap_[i] = T(k.cv) * n_[i];
      T_[i] = (in(D + 1, i) - T(0.5) * n_[i] * ke + T(h) * (w_[i + 1] - w_[i]) / T(k.dz)) / cap_[i];
    }
    face_coefficients(nz, [&](std::size_t i) { return kap_[i]; });
    kernels::implicit_diffusion_solve<kernels::NoFluxWall, kernels::NoFluxWall>(
        nz, cap_.data(), kf_.data(), k.dz, h, T_.data(), a_.data(), b_.data(), c_.data());
  }

  std::vector<T> n_, T_, mu_, lam_, kap_, kf_, cap_, a_, b_, c_, w_;
  std::array<std::vector<T>, D> u_;
  std::array<std::vector<T>, D + 2> rin_;  // a batch's columns, interleaved
  In r1_{};                                // one column, in place
};

/// One column at a time (the 1-D grid; the tests of the stage alone).
template <int D, class Model, simd::Lanes Width = simd::Batches<>>
using ImplicitColumn = ImplicitColumns<D, Model, Width, double>;

}  // namespace shaken::hydro::muscl
