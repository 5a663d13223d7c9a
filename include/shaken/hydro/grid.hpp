#pragma once
// Uniform grid, solver state, outputs and diagnostics of the continuum solver.
//
// Layout: structure of arrays, one contiguous array per field, the vertical index k
// fastest: linear index i = ((ix * ny) + iy) * nz + k (3-D), ix * nz + k (2-D), k (1-D).
// Horizontal axes are periodic; the vertical axis (the last) is bounded by the plate
// (z = 0) and the ceiling (z = L_z) in the plate frame.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "shaken/core/dim.hpp"
#include "shaken/hydro/simd.hpp"
#include "shaken/hydro/step_limits.hpp"

namespace shaken::hydro {

/// A uniform grid of GridDim axes; the last axis is vertical.
template <int GridDim>
  requires SpatialDimension<GridDim>
struct Grid {
  static constexpr int dim = GridDim;
  static constexpr int vertical = GridDim - 1;
  std::array<int, GridDim> count{};     ///< points per axis (nz last)
  std::array<double, GridDim> spacing{};  ///< Δx[, Δy], Δz
  double z0 = 0.0;  ///< height of the first vertical point (0: nodes on the walls)

  int nz() const noexcept { return count[vertical]; }
  double dz() const noexcept { return spacing[vertical]; }
  /// Number of columns (product of the horizontal counts; 1 in 1-D).
  std::size_t columns() const noexcept {
    std::size_t c = 1;
    for (int a = 0; a < vertical; ++a) c *= static_cast<std::size_t>(count[a]);
    return c;
  }
  std::size_t size() const noexcept { return columns() * static_cast<std::size_t>(nz()); }
  /// Stride of axis a in the linear index.
  std::size_t stride(int a) const noexcept {
    std::size_t s = 1;
    for (int b = GridDim - 1; b > a; --b) s *= static_cast<std::size_t>(count[b]);
    return s;
  }
  double z(int k) const noexcept { return z0 + k * dz(); }
  /// Base index of the column with horizontal indices h (periodically wrapped).
  std::size_t column_base(std::array<int, (GridDim > 1 ? GridDim - 1 : 1)> h) const noexcept {
    std::size_t c = 0;
    for (int a = 0; a < vertical; ++a) {
      int v = h[a] % count[a];
      if (v < 0) v += count[a];
      c = c * static_cast<std::size_t>(count[a]) + static_cast<std::size_t>(v);
    }
    return c * static_cast<std::size_t>(nz());
  }
};

/// Field indices: 0 = n, 1..GridDim = velocity components (GridDim = vertical),
/// GridDim + 1 = T for primitive storage; for conservative storage (scheme M) the same
/// slots hold n, n u_a and the total energy density E = n (|u|²/2 + c_v T).
template <int GridDim>
struct FieldIndex {
  static constexpr int n = 0;
  static constexpr int u0 = 1;
  static constexpr int uz = GridDim;
  static constexpr int T = GridDim + 1;
  static constexpr int count = GridDim + 2;
};

/// Everything needed to continue a run bit for bit (checkpoint/resume).
template <int GridDim>
struct State {
  std::array<Array, GridDim + 2> fields;  ///< see FieldIndex (primitive for R, conserved for M)
  double time = 0.0;                      ///< t
  double dt = 0.0;                        ///< controller's current Δt (R) / last stable Δt (M)
  std::uint64_t steps = 0;                ///< completed time steps
  double mass_target = 0.0;               ///< total mass the (R) renormalisation restores
  double plate_stress_integral = 0.0;     ///< ∫ <Π_zz>(plate) dt since the last reset
  double ceiling_stress_integral = 0.0;   ///< ∫ <Π_zz>(ceiling) dt since the last reset
  double stress_time = 0.0;               ///< length of that integration window
};

/// Horizontally averaged profiles are analysis::Profile (solver.hpp, Solver::profile):
/// nodal values on the native vertical points z_k = z0 + k dz, plate frame.

/// Horizontally averaged compressive normal stress Π_zz = p - τ_zz at the walls.
struct WallStress {
  double plate = 0.0;
  double ceiling = 0.0;
};

/// Where and when something went wrong (or a safeguard acted).
struct Event {
  std::uint64_t count = 0;  ///< number of steps (or cells, for floors) affected
  double first_time = std::numeric_limits<double>::quiet_NaN();
  std::size_t first_cell = 0;  ///< linear index (see Grid)
};

/// Momentum budget of the column (scheme R, ReferenceControls::momentum_budget): each
/// entry is the time integral of one contribution to dP/dt, P = <∫ n u_z dz> (the mean
/// over columns of the trapezoid integral, plate frame), accumulated since the last
/// reset. The exact balance is dP/dt = Π_zz(plate) - Π_zz(ceiling) - M g_eff(t), so over
/// whole cycles of a periodic state
///   walls + gravity + update + density_dissipation + other_dissipation + smoothing
///     + smoothing_walls + renormalisation + emergency + floor = P(end) - P(start) ≈ 0,
/// and the stabilisation terms (all but walls and gravity) are the momentum the scheme
/// creates; §6.11's imbalance (walls + gravity)/(M g t) is minus their sum.
struct MomentumBudget {
  double walls = 0.0;            ///< ∫ (Π_zz(plate) - Π_zz(ceiling)) dt, pass A's stresses
  double gravity = 0.0;          ///< -∫ M(t) g_eff(t) dt
  double update = 0.0;           ///< the Euler update of the nodes minus walls + gravity
  double density_dissipation = 0.0;  ///< the fourth-difference dissipation of n (u kept)
  double other_dissipation = 0.0;    ///< the dissipations of u (and the horizontal one of n)
  double smoothing = 0.0;        ///< low-density smoothing of u (0 in flux form, but for:)
  double smoothing_walls = 0.0;  ///< u_z the flux form exchanges with the walls
  double renormalisation = 0.0;  ///< mass renormalisation (n rescaled, u kept)
  double emergency = 0.0;        ///< emergency smoothing after a negative-T clip
  double floor = 0.0;            ///< density floor (mass created at the node's u)
  double time = 0.0;             ///< length of the window
  double start = 0.0;            ///< P at the start of the window
};

struct Diagnostics {
  Event non_finite;        ///< NaN or inf in a field: the run is dead
  int non_finite_field = -1;
  Event negative_T;        ///< steps on which T < 0 was clipped (triggers emergency smoothing)
  Event density_floor;     ///< cells raised to the density floor (counted per cell and step)
  double last_mass_correction = 0.0;  ///< M - M_num before the last (R) renormalisation
  double max_abs_mass_correction = 0.0;
  /// The three limits of the last step's Δt (scheme R: §4.3; scheme M: advective =
  /// sound-speed CFL limit); +inf when a limit does not apply.
  double dt_diffusive = 0.0, dt_advective = 0.0, dt_cooling = 0.0;
  StepLimitCounts step_limits;  ///< every step by the bound that set its Δt (step_limits.hpp)
  MomentumBudget momentum;  ///< filled by scheme R with ReferenceControls::momentum_budget
};

}  // namespace shaken::hydro
