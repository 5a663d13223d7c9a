#pragma once
// Shaking parameters and their conversions (physics.md §1.2). Units σ = g = m = 1.
//   Γ = A ω²/g,  f* = f sqrt(L/g),  S = Γ A/σ = (Γ/f*)² L/(4π² σ),
// where L is the length that makes f dimensionless: the poured depth H in [P12]
// (the default), or the column mass M in the reference continuum code (physics.md §7.3).
// Inverse relations: A = S σ/Γ, ω = Γ sqrt(g/(S σ)), f = ω/2π, f* = (Γ/2π) sqrt(L/(S σ)),
// Γ = f* sqrt(4π² S σ/L).

#include <cmath>
#include <numbers>

#include "shaken/core/error.hpp"
#include "shaken/core/plate.hpp"

namespace shaken {

struct Shaking {
  double Gamma = 0.0;        ///< peak plate acceleration / g
  double S = 0.0;            ///< shaking strength Γ A/σ
  double fstar = 0.0;        ///< f sqrt(L/g)
  double length = 0.0;       ///< L used in f* (poured depth H by default)
  double frequency = 0.0;    ///< f
  double amplitude = 0.0;    ///< A
  double omega = 0.0;        ///< 2π f

  double period() const noexcept { return 1.0 / frequency; }
  double plate_velocity_amplitude() const noexcept { return amplitude * omega; }  ///< sqrt(S g σ)
  /// Lan & Rosato's V_b = 2π f A / sqrt(2 g σ).
  double Vb() const noexcept { return plate_velocity_amplitude() / std::numbers::sqrt2; }
  Plate plate() const noexcept { return Plate{amplitude, omega}; }

  /// From shaking strength S, acceleration Γ and length L (physics.md §6.1).
  static Shaking from_S_Gamma(double S, double Gamma, double length) {
    require_positive("S", S);
    require_positive("Gamma", Gamma);
    require_positive("H", length);
    Shaking p;
    p.S = S;
    p.Gamma = Gamma;
    p.length = length;
    p.amplitude = S / Gamma;
    p.omega = Gamma / std::sqrt(S);
    p.frequency = p.omega / (2.0 * std::numbers::pi);
    p.fstar = p.frequency * std::sqrt(length);
    return p;
  }

  /// From acceleration Γ, dimensionless frequency f* and length L.
  static Shaking from_Gamma_fstar(double Gamma, double fstar, double length) {
    require_positive("Gamma", Gamma);
    require_positive("fstar", fstar);
    require_positive("H", length);
    Shaking p;
    p.Gamma = Gamma;
    p.fstar = fstar;
    p.length = length;
    p.frequency = fstar / std::sqrt(length);
    p.omega = 2.0 * std::numbers::pi * p.frequency;
    p.amplitude = Gamma / (p.omega * p.omega);
    p.S = Gamma * p.amplitude;
    return p;
  }

  /// From shaking strength S, dimensionless frequency f* and length L (physics.md §1.2):
  /// S = (Γ/f*)² L/(4π² σ) gives Γ = f* sqrt(4π² S/L); the rest as from_S_Gamma.
  static Shaking from_S_fstar(double S, double fstar, double length) {
    require_positive("S", S);
    require_positive("fstar", fstar);
    require_positive("H", length);
    constexpr double pi = std::numbers::pi;
    return from_S_Gamma(S, fstar * std::sqrt(4.0 * pi * pi * S / length), length);
  }

  /// From the plate's amplitude A and frequency f directly (L still needed for f*).
  static Shaking from_amplitude_frequency(double A, double f, double length) {
    require_positive("A", A);
    require_positive("f", f);
    const double omega = 2.0 * std::numbers::pi * f;
    return from_Gamma_fstar(A * omega * omega, f * std::sqrt(require_positive("H", length)),
                            length);
  }
};

}  // namespace shaken
