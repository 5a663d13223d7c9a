#pragma once
// The viscous stress τ_ab of both schemes (physics.md §4.2), on double or an xsimd
// batch: τ_aa = 2μ ∂_a u_a + (λ - 2μ/d) ∇·u, τ_ab = μ (∂_b u_a + ∂_a u_b) (a != b), d the
// particle dimension (the model's degrees of freedom, not the grid's).

namespace shaken::hydro::kernels {

template <class T, int ParticleDim>
struct ViscousStress {
  static constexpr double inv_d = 1.0 / ParticleDim;
  T two_mu;  ///< 2μ
  T lam2;    ///< λ - 2μ/d, the coefficient of ∇·u on the diagonal
  ViscousStress(const T& mu, const T& lambda) noexcept
      : two_mu(T(2.0) * mu), lam2(lambda - T(2.0 * inv_d) * mu) {}
  /// τ_aa from ∂_a u_a and ∇·u.
  T diagonal(const T& du_aa, const T& div) const noexcept { return two_mu * du_aa + lam2 * div; }
  /// τ_ab from the symmetric sum s = ∂_b u_a + ∂_a u_b and μ.
  static T shear(const T& mu, const T& s) noexcept { return mu * s; }
};

}  // namespace shaken::hydro::kernels
