#pragma once
// Constitutive models of the continuum solver (physics.md §3.2-§3.6), as stateless policy
// classes whose static functions are templates on the number type T (double or an xsimd
// batch). A model declares its *particle* dimension (degrees of freedom, 1/d in the
// deviatoric stress, d/2 heat capacity); the grid dimension is a separate parameter of the
// solver, so the sphere model runs on a 1-D column grid (physics.md §4.7).
//
// Units σ = m = g = 1. Every model provides
//   static constexpr int particle_dim;  static constexpr bool has_transport;
//   struct Params;  static void validate(const Params&);
//   static double cv(const Params&)                      heat capacity per particle
//   template <class T> static Closures<T> closures(n, T, params)   p, μ, λ, κ, γ, G
//   template <class T> static T sound_speed2(n, T, params)         adiabatic c_s²
//   template <class T> static T cooling_rate_bound(n, T, params)   γ₀ G √T (Δt_γ, §4.3)

#include <cmath>
#include <concepts>
#include <numbers>
#include <string>

#include "shaken/core/dim.hpp"
#include "shaken/core/error.hpp"
#include "shaken/hydro/simd.hpp"

namespace shaken::hydro {

/// Pointwise closure values at one node (or one batch of nodes).
template <class T>
struct Closures {
  T p;       ///< pressure
  T mu;      ///< shear viscosity
  T lambda;  ///< bulk viscosity
  T kappa;   ///< thermal conductivity
  T gamma;   ///< collisional energy loss per volume and time
  T G;       ///< ν χ(ν)
};

/// The closures and the two local rates the time-step control needs, from one evaluation
/// of χ (the expensive part, a pow): adiabatic c_s² (§6.10) and the cooling bound of Δt_γ.
template <class T>
struct LocalState {
  Closures<T> cl;
  T c2;    ///< = Model::sound_speed2(n, T), bit for bit
  T cool;  ///< = Model::cooling_rate_bound(n, T), bit for bit
};

namespace model {

/// physics.md §3.4 switches.
enum class PressureFactor { one_plus_e, two };
enum class Transport { reference, enskog_full };
enum class ContactValue { reference, carnahan_starling };  ///< CS in 3-D, Henderson in 2-D

/// Jenkins–Richman granular gas of smooth inelastic disks (d = 2, §3.5) or spheres (d = 3,
/// §3.2) with the reference (Bougie/[RC]) closures and the switches of §3.4.
template <int ParticleDim>
struct JenkinsRichman {
  static_assert(ParticleDim != 1,
                "shaken: a d = 1 (rods) continuum transport model is refused: equal-mass "
                "elastic rods only exchange velocities, so Enskog transport coefficients do "
                "not exist (physics.md 3.6). For a laterally uniform 3-D layer use the sphere "
                "model JenkinsRichman<3> on a 1-D grid (physics.md 4.7).");
  static_assert(ParticleDim == 2 || ParticleDim == 3, "particle dimension must be 2 or 3");

  static constexpr int particle_dim = ParticleDim;
  static constexpr bool has_transport = true;
  static constexpr double pi = std::numbers::pi;
  static constexpr double sqrtpi = 1.7724538509055160273;
  /// Close packing ν_max: 0.82 (d = 2, [CHOSEN]), 0.65 (d = 3, [RC]).
  static constexpr double nu_max = DimTraits<ParticleDim>::nu_max;
  /// Exponent of the Bougie-style χ: 2^{d-1} ν_max / d (§3.7).
  static constexpr double chi_exponent = (ParticleDim == 3 ? 4.0 : 2.0) * nu_max / ParticleDim;
  /// Particle volume V_d (ν = V_d n).
  static constexpr double volume = DimTraits<ParticleDim>::particle_volume(1.0);

  struct Params {
    double e = 0.9;  ///< normal restitution coefficient
    PressureFactor pressure_factor = PressureFactor::two;  ///< default reproduces [RC]
    Transport transport = Transport::reference;
    bool restitution_T_dependence = true;  ///< e_T of §3.2
    ContactValue chi = ContactValue::reference;
  };

  static void validate(const Params& p) {
    require_range("e", p.e, 0.0, 1.0, Bounds::open_closed);
  }

  static double cv(const Params&) noexcept { return 0.5 * ParticleDim; }

  /// Contact value χ(ν) and ν dχ/dν (for the sound speed).
  template <class T>
  static T chi(const T& nu, const Params& prm) noexcept {
    T dummy;
    return chi_and_slope(nu, prm, dummy);
  }
  template <class T>
  static T chi_and_slope(const T& nu_in, const Params& prm, T& nu_dchi) noexcept {
    if (prm.chi == ContactValue::reference) {
      // x^a clamped below 1 so that χ stays finite (χ <= 1e9) at and beyond close packing.
      const T xa = simd::vmin(simd::powpos(nu_in * T(1.0 / nu_max), chi_exponent), T(1.0 - 1e-9));
      const T c = T(1.0) / (T(1.0) - xa);
      nu_dchi = T(chi_exponent) * xa * c * c;
      return c;
    }
    const T nu = simd::vmin(nu_in, T(0.999));
    const T m = T(1.0) - nu;
    if constexpr (ParticleDim == 3) {  // Carnahan–Starling
      const T m3 = m * m * m;
      nu_dchi = nu * (T(2.5) - nu) / (m3 * m);
      return (T(1.0) - T(0.5) * nu) / m3;
    } else {  // Henderson
      nu_dchi = nu * (T(25.0 / 16.0) - T(7.0 / 16.0) * nu) / (m * m * m);
      return (T(1.0) - T(7.0 / 16.0) * nu) / (m * m);
    }
  }

  /// Temperature-dependent restitution e_T = 1 - (1-e) T^{3/8} for T < gσ (§3.2).
  template <class T>
  static T restitution(const T& temp, const Params& prm) noexcept {
    using std::sqrt;
    if (!prm.restitution_T_dependence) return T(prm.e);
    const T t = simd::vmax(temp, T(0.0));
    const T t38 = sqrt(sqrt(sqrt(t * t * t)));
    return simd::select(t < T(1.0), T(1.0) - T(1.0 - prm.e) * t38, T(prm.e));
  }

  /// Collisional pressure coefficient c in p = n T (1 + c G).
  static double pressure_coefficient(const Params& prm) noexcept {
    const double f = prm.pressure_factor == PressureFactor::two ? 2.0 : 1.0 + prm.e;
    return ParticleDim == 3 ? 2.0 * f : f;
  }

  template <class T>
  static Closures<T> closures(const T& n_in, const T& temp, const Params& prm) noexcept {
    return evaluate<T, false>(n_in, temp, prm).cl;
  }
  /// closures(), sound_speed2() and cooling_rate_bound() at once, sharing χ.
  template <class T>
  static LocalState<T> closures_and_rates(const T& n_in, const T& temp, const Params& prm) noexcept {
    return evaluate<T, true>(n_in, temp, prm);
  }

  /// p and c² alone (what a face state of scheme M needs), by the same arithmetic as
  /// closures_and_rates: the restitution, √T and the transport coefficients are left out.
  template <class T>
  static void pressure_and_sound_speed2(const T& n_in, const T& temp, const Params& prm, T& p,
                                        T& c2) noexcept {
    const Local<T> s = local(n_in, temp, prm);
    p = pressure_of(s, prm);
    c2 = sound_speed2_of(s.t, s.nu, s.ch, s.nu_dchi, prm);
  }

  /// Compressibility Z = p/(nT) = 1 + c G.
  template <class T>
  static T compressibility(const T& n, const Params& prm) noexcept {
    return T(1.0) + T(pressure_coefficient(prm)) * T(volume) * n * chi(T(volume) * n, prm);
  }

  /// Adiabatic sound speed squared c² = T (Z + n dZ/dn) + T Z²/c_v (§6.10).
  template <class T>
  static T sound_speed2(const T& n_in, const T& temp, const Params& prm) noexcept {
    const Local<T> s = local(n_in, temp, prm);
    return sound_speed2_of(s.t, s.nu, s.ch, s.nu_dchi, prm);
  }

  /// γ₀ of the Δt_γ rule (§4.3), with the constant-e restitution: 12(1-e²)/√π (d = 3),
  /// 4(1-e²)/√π (d = 2).
  static double gamma0(const Params& prm) noexcept {
    return (ParticleDim == 3 ? 12.0 : 4.0) * (1.0 - prm.e * prm.e) / sqrtpi;
  }
  template <class T>
  static T cooling_rate_bound(const T& n, const T& temp, const Params& prm) noexcept {
    using std::sqrt;
    const T nu = T(volume) * simd::vmax(n, T(0.0));
    return cooling_bound_of(nu, chi(nu, prm), sqrt(simd::vmax(temp, T(0.0))), prm);
  }

 private:
  /// What every closure starts from: n and T clamped at 0, ν, χ, ν dχ/dν and G = ν χ.
  template <class T>
  struct Local {
    T n, t, nu, ch, nu_dchi, G;
  };
  template <class T>
  static Local<T> local(const T& n_in, const T& temp, const Params& prm) noexcept {
    Local<T> s;
    s.n = simd::vmax(n_in, T(0.0));
    s.t = simd::vmax(temp, T(0.0));
    s.nu = T(volume) * s.n;
    s.ch = chi_and_slope(s.nu, prm, s.nu_dchi);
    s.G = s.nu * s.ch;
    return s;
  }
  template <class T>
  static T pressure_of(const Local<T>& s, const Params& prm) noexcept {
    return s.n * s.t * (T(1.0) + T(pressure_coefficient(prm)) * s.G);
  }
  template <class T>
  static T sound_speed2_of(const T& t, const T& nu, const T& ch, const T& nu_dchi,
                           const Params& prm) noexcept {
    // every intermediate rounded on its own: which products GCC fuses into the sums depends
    // on the caller (closures_and_rates, sound_speed2, pressure_and_sound_speed2), and the
    // three must agree bit for bit (tests/hydro/test_model.cpp)
    using simd::rounded;
    const T c = T(pressure_coefficient(prm));
    const T cnu = rounded(c * nu);
    const T Z = rounded(T(1.0) + rounded(cnu * ch));
    const T ndZ = rounded(cnu * rounded(ch + nu_dchi));
    return rounded(t * rounded(Z + ndZ)) + rounded(rounded(rounded(t * Z) * Z) * T(1.0 / cv(prm)));
  }
  template <class T>
  static T cooling_bound_of(const T& nu, const T& ch, const T& sqrt_t, const Params& prm) noexcept {
    return T(gamma0(prm)) * nu * ch * sqrt_t;
  }

  template <class T, bool Rates>
  static LocalState<T> evaluate(const T& n_in, const T& temp, const Params& prm) noexcept {
    using std::sqrt;
    const Local<T> s = local(n_in, temp, prm);
    const T n = s.n, t = s.t, nu = s.nu, ch = s.ch, G = s.G;
    const T st = sqrt(t);
    const T nst = n * st;
    const T eT = restitution(t, prm);
    LocalState<T> out;
    Closures<T>& c = out.cl;
    c.G = G;
    c.p = pressure_of(s, prm);
    if constexpr (ParticleDim == 3) {
      c.mu = T(sqrtpi / 6.0) * nst * (T(1.0) + T(0.8 * (1.0 + 12.0 / pi)) * G);
      c.lambda = T(8.0 / (3.0 * sqrtpi)) * nst * G;
      c.kappa = T(15.0 * sqrtpi / 16.0) * nst * (T(1.0) + T(1.2 * (1.0 + 32.0 / (9.0 * pi))) * G);
      c.gamma = T(12.0 / sqrtpi) * (T(1.0) - eT * eT) * nst * t * G;
      if (prm.transport == Transport::enskog_full) {
        const T n_over_G = T(1.0 / volume) / ch;  // n/G = 1/(V χ), finite as n -> 0
        c.mu = c.mu + T(5.0 * sqrtpi / 96.0) * st * n_over_G;
        c.kappa = c.kappa + T(225.0 * sqrtpi / 1152.0) * st * n_over_G;
      }
    } else {
      c.mu = T(sqrtpi / 4.0) * nst * (T(1.0) + T(0.5 * (1.0 + 8.0 / pi)) * G);
      c.lambda = T(2.0 / sqrtpi) * nst * G;
      c.kappa = T(1.5 * sqrtpi) * nst * (T(1.0) + T(0.75 * (1.0 + 16.0 / (9.0 * pi))) * G);
      c.gamma = T(4.0 / sqrtpi) * (T(1.0) - eT * eT) * nst * t * G;
      if (prm.transport == Transport::enskog_full) {
        const T n_over_G = T(1.0 / volume) / ch;
        c.mu = c.mu + T(sqrtpi / 8.0) * st * n_over_G;
        c.kappa = c.kappa + T(sqrtpi / 2.0) * st * n_over_G;
      }
    }
    if constexpr (Rates) {
      out.c2 = sound_speed2_of(t, nu, ch, s.nu_dchi, prm);
      out.cool = cooling_bound_of(nu, ch, st, prm);
    } else {
      out.c2 = out.cool = T(0.0);
    }
    return out;
  }
};

using Spheres = JenkinsRichman<3>;
using Disks = JenkinsRichman<2>;

/// Ideal gas p = n T with configurable adiabatic index, no transport and no cooling: the
/// inviscid part of the solver is checked against exact Riemann solutions with it.
/// Mass density = n (m = 1), so the Euler state (ρ, u, p) maps to n = ρ, T = p/ρ.
struct IdealGas {
  static constexpr int particle_dim = 3;  ///< only enters the (zero) deviatoric stress
  static constexpr bool has_transport = false;
  struct Params {
    double adiabatic_index = 1.4;
  };
  static void validate(const Params& p) {
    require_range("adiabatic_index", p.adiabatic_index, 1.0, 1e3);
  }
  static double cv(const Params& p) noexcept { return 1.0 / (p.adiabatic_index - 1.0); }
  template <class T>
  static Closures<T> closures(const T& n, const T& temp, const Params&) noexcept {
    Closures<T> c;
    c.p = simd::vmax(n, T(0.0)) * simd::vmax(temp, T(0.0));
    c.mu = c.lambda = c.kappa = c.gamma = c.G = T(0.0);
    return c;
  }
  template <class T>
  static T sound_speed2(const T&, const T& temp, const Params& p) noexcept {
    return T(p.adiabatic_index) * simd::vmax(temp, T(0.0));
  }
  template <class T>
  static T cooling_rate_bound(const T&, const T&, const Params&) noexcept {
    return T(0.0);
  }
};

}  // namespace model

/// Closures, c_s² and the cooling bound of model M at (n, T): the model's fused
/// `closures_and_rates` when it has one, otherwise its three functions.
template <class M, class T>
LocalState<T> closures_and_rates(const T& n, const T& temp, const typename M::Params& p) noexcept {
  if constexpr (requires { M::template closures_and_rates<T>(n, temp, p); })
    return M::template closures_and_rates<T>(n, temp, p);
  else
    return {M::closures(n, temp, p), M::sound_speed2(n, temp, p), M::cooling_rate_bound(n, temp, p)};
}

/// What the solver needs from a model policy.
template <class M>
concept ContinuumModel = requires(const typename M::Params& p, double x) {
  { M::particle_dim } -> std::convertible_to<int>;
  { M::has_transport } -> std::convertible_to<bool>;
  { M::cv(p) } -> std::convertible_to<double>;
  { M::template closures<double>(x, x, p) } -> std::same_as<Closures<double>>;
  { M::template sound_speed2<double>(x, x, p) } -> std::convertible_to<double>;
  { M::template cooling_rate_bound<double>(x, x, p) } -> std::convertible_to<double>;
  M::validate(p);
};

}  // namespace shaken::hydro
