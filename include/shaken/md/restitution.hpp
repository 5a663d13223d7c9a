#pragma once
// Restitution policies (physics.md §2.3). A policy is a small value type with
//   double operator()(double vn_abs) const   // ε for a normal approach speed |v_n|
//   void validate() const                    // throws InvalidParameter
//   double nominal() const                   // the parameter e
// The same law is used for pair, plate and ceiling collisions (physics.md §2.4).

#include <cmath>
#include <concepts>

#include "shaken/core/error.hpp"

namespace shaken::md {

template <class R>
concept RestitutionLaw = requires(const R r, double v) {
  { r(v) } -> std::convertible_to<double>;
  { r.nominal() } -> std::convertible_to<double>;
  r.validate();
};

namespace restitution {

/// ε = 1: elastic hard particles.
struct Elastic {
  double operator()(double) const noexcept { return 1.0; }
  double nominal() const noexcept { return 1.0; }
  void validate() const {}
};

/// ε = e for every impact speed, except that approaches slower than `elastic_below` are
/// elastic: the collapse guard. With a speed-independent e < 1 a particle resting on the
/// plate, or a dense cluster, collides ever faster, infinitely often in a finite time
/// (inelastic collapse: McNamara & Young, Phys. Rev. E 50, R28 (1994)), and the event loop
/// stalls. Below the guard's speed the impacts are elastic, so the collision rate stays
/// finite; the guard's effect on the layer is measured in docs/md.md ("Constant
/// restitution and its collapse guard"). elastic_below = 0: no guard.
struct Constant {
  double e = 0.9;
  double elastic_below = 0.0;  ///< normal speed |v_n| below which ε = 1 (in √(gσ))
  double operator()(double vn) const noexcept { return vn < elastic_below ? 1.0 : e; }
  double nominal() const noexcept { return e; }
  void validate() const {
    require_range("e", e, 0.0, 1.0, Bounds::closed);
    require_range("elastic_below", elastic_below, 0.0, 1e3, Bounds::closed);
  }
};

/// Bizon et al. (1998): ε = 1 − (1−e)(|v_n|/v₀)^{3/4} for |v_n| < v₀, else e. v₀ = √(gσ) = 1
/// is a fixed material constant (physics.md §2.3). This prevents inelastic collapse.
struct VelocityDependent {
  double e = 0.9;
  double v0 = 1.0;
  double operator()(double vn) const noexcept {
    if (vn >= v0) return e;
    const double x = vn / v0;
    return 1.0 - (1.0 - e) * std::sqrt(x * std::sqrt(x));  // x^{3/4}
  }
  double nominal() const noexcept { return e; }
  void validate() const {
    require_range("e", e, 0.0, 1.0, Bounds::closed);
    require_positive("v0", v0);
  }
};

}  // namespace restitution
}  // namespace shaken::md
