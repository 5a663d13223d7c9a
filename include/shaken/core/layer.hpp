#pragma once
// The granular layer and its box in Dim dimensions (physics.md §1.1, §2.1).
// Horizontal axes 0..Dim-2 are periodic with sizes `box`; the vertical extent is
// `height` (MD ceiling height above the plate's lowest point; continuum L_z).
// Cross-section C = 1, Lx, Lx*Ly; column density M = N/C; poured depth H with
// M V_d = nu_poured H (DimTraits::nu_poured), so that N = 2311 for the reference layer.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "shaken/core/dim.hpp"
#include "shaken/core/error.hpp"

namespace shaken {

template <int Dim>
  requires SpatialDimension<Dim>
struct Layer {
  using Traits = DimTraits<Dim>;
  std::array<double, Dim - 1> box{};   ///< horizontal periods (Lx[, Ly]) in σ
  double height = 0.0;                 ///< vertical size (ceiling) in σ
  std::int64_t N = 0;                  ///< number of particles

  /// Cross-section C (1 in 1-D).
  double cross_section() const noexcept {
    double c = 1.0;
    for (double L : box) c *= L;
    return c;
  }
  /// Column density M = N / C (particles per unit cross-section).
  double column_density() const noexcept { return static_cast<double>(N) / cross_section(); }
  /// Lan–Rosato mass hold-up m_t = N V_d / C (= 2.5 for the reference layer).
  double mass_holdup() const noexcept { return column_density() * Traits::particle_volume(); }
  /// Poured depth H = m_t / nu_poured.
  double poured_depth() const noexcept { return mass_holdup() / Traits::nu_poured; }

  /// Checks box and height; throws InvalidParameter.
  void validate() const {
    static const char* names[] = {"Lx", "Ly"};
    for (int a = 0; a < Dim - 1; ++a)
      require_range(names[a], box[a], 1.0, std::numeric_limits<double>::infinity(),
                    Bounds::closed_open);
    require_range("height", height, 1.0, std::numeric_limits<double>::infinity(),
                  Bounds::closed_open);
    if (N < 1) throw InvalidParameter("N", std::to_string(N), "[1, inf)");
  }

  /// Layer with N particles.
  static Layer with_particles(std::array<double, Dim - 1> box, double height, std::int64_t N) {
    Layer l{box, height, N};
    l.validate();
    return l;
  }

  /// Layer whose particle count realises poured depth H (rounded to the nearest integer).
  static Layer from_poured_depth(std::array<double, Dim - 1> box, double height, double H) {
    Layer l{box, height, 1};
    l.validate();
    require_positive("H", H);
    const double n = Traits::nu_poured * H * l.cross_section() / Traits::particle_volume();
    if (!(n < 1e12)) throw InvalidParameter("H", H, "a depth giving fewer than 1e12 particles");
    l.N = std::max<std::int64_t>(1, std::llround(n));
    return l;
  }
};

}  // namespace shaken
