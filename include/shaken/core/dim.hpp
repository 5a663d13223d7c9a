#pragma once
// Spatial dimension of particles and grids: 1 (rods), 2 (disks) or 3 (spheres).
// The last axis, Dim-1, is vertical (gravity acts along -e_{Dim-1}); the others are
// horizontal and periodic.

#include <numbers>

namespace shaken {

/// A spatial dimension shaken supports. Anything but 1, 2 or 3 fails to compile, with
/// the diagnostic naming this concept ("shaken::SpatialDimension").
template <int Dim>
concept SpatialDimension = (Dim == 1 || Dim == 2 || Dim == 3);

/// Compile-time facts about a dimension (physics.md §2.1).
template <int Dim>
  requires SpatialDimension<Dim>
struct DimTraits {
  static constexpr int dim = Dim;
  static constexpr int vertical = Dim - 1;        ///< index of the vertical axis
  static constexpr int n_horizontal = Dim - 1;    ///< number of periodic axes

  /// Particle "volume" V_d of a particle of diameter sigma: σ, πσ²/4, πσ³/6.
  static constexpr double particle_volume(double sigma = 1.0) noexcept {
    if constexpr (Dim == 1) return sigma;
    else if constexpr (Dim == 2) return std::numbers::pi * sigma * sigma / 4.0;
    else return std::numbers::pi * sigma * sigma * sigma / 6.0;
  }

  /// Close-packing fraction used by the continuum closures: 1, 0.82 [CHOSEN], 0.65 [RC].
  static constexpr double nu_max = Dim == 1 ? 1.0 : (Dim == 2 ? 0.82 : 0.65);

  /// Volume fraction of a layer "as poured", so that M V_d = nu_poured * H.
  /// d = 3: Lan & Rosato's hold-up m_t = 2.5 for H = 4.30 (physics.md §1.1), so that the
  /// reference layer has N = 2311; d = 1, 2: 0.9 nu_max [CHOSEN, physics.md §2.1].
  static constexpr double nu_poured = Dim == 3 ? 2.5 / 4.30 : 0.9 * nu_max;
};

}  // namespace shaken
