#pragma once
// Parameters of the continuum solver. Defaults reproduce the reference study (physics.md
// §1.1, §4.1-§4.6): column mass 4.7748 σ⁻², L_z = 320, Δz = 0.125 (2561 nodes; the
// paper's inferred 0.25 is not converged, see default_dz), Δx = Δy = 2 over a 22σ box,
// e = 0.9, start at f t₀ = -1/4.

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "shaken/core/shaking.hpp"
#include "shaken/core/stall.hpp"

namespace shaken::hydro {

/// §4.6: the tanh layer (seeded noise when `noise`: ξ₁, ξ₂ per column, centred over the
/// columns, and node factors; then a uniform factor to the column mass), u_z = -0.3,
/// T = 0.02, renormalised to the column mass.
struct InitialLayer {
  std::optional<bool> noise;  ///< default: on for 2-D/3-D grids, off for the 1-D column
  double uz = -0.3;
  double T = 0.02;
};
/// A uniform state at rest or in uniform motion; the mass target is its own mass.
struct InitialUniform {
  double n = 0.1;
  double T = 1.0;
  double uz = 0.0;
};
/// A vertical profile (e.g. from MD), linearly interpolated onto the grid and applied to
/// every column; constant extrapolation beyond the table. The mass target is the
/// interpolated profile's own mass unless `renormalise` (then: the column mass).
struct InitialTable {
  std::vector<double> z, n, T, uz;  ///< uz may be empty (= 0)
  bool renormalise = false;
};
using Initial = std::variant<InitialLayer, InitialUniform, InitialTable>;

/// Controls of the reference scheme (R): the adaptive Euler step of §4.3 and the
/// stabilisation of §4.4. Defaults are [RC]'s values, except the added stabilisation
/// (density dissipation, its wall closure, the switched T dissipation, the horizontal
/// density dissipation) and the flux form of the smoothing of u, whose comments name the
/// [RC] setting (0 or false).
struct ReferenceControls {
  double dt_initial = 1e-5;
  double dt_min = 1e-5;      ///< lower clamp of the target
  double dt_max = 2e-3;      ///< cap
  double dt_growth = 2.5e-6; ///< additive growth per step
  /// Vertical second-order terms: false (default) = [RC]'s wide stencil (the centred
  /// first difference applied twice, blind to the 2Δz mode); true = compact face fluxes
  /// c_{k+1/2}(X_{k+1} - X_k)/Δz, which damp the 2Δz mode of u and T (an option: it
  /// worsens the plate stress balance, see docs/hydro.md).
  bool compact_vertical_diffusion = false;
  /// Fourth-difference dissipation of n along z (conservative face fluxes, JST form):
  /// ∂_t n -= [d_{k+1/2} - d_{k-1/2}]/Δz, d_{k+1/2} = ε₄ λ̄ (n_{k+2} - 3n_{k+1} + 3n_k -
  /// n_{k-1}), λ = |u_z| + c_s. It removes the 2Δz mode of n that the centred scheme
  /// cannot see (no pressure feedback). 0 = off ([RC]). See docs/hydro.md.
  double density_dissipation = 1.0 / 32.0;
  /// Extend that dissipation to the faces next to each wall, with the ghost
  /// n_{-1} = n_1 - 2Δz n'_0 (n'_0 from the even nodes 0, 2, 4) and the half control volume
  /// of the wall node: the odd–even pattern at the wall (which faults runs at Δz = 0.125,
  /// S = 50, low Γ) is then damped like the interior one, and a smooth sloped profile (the
  /// hydrostatic one) sees an O(Δz²) wall-node rate, as in the interior. The default, with
  /// temperature_sensor_dissipation: alone, on the production grid Δz = 0.25 it makes
  /// S = 50, Γ = 2.84 clip a negative T once per cycle (255 steps in 250 cycles), which the
  /// sensor-switched T dissipation removes (5 steps in 250 cycles). false = the faces next
  /// to the walls carry no flux ([RC]). See docs/hydro.md.
  bool density_dissipation_at_walls = true;
  /// The same vertical dissipation applied to the primitive u_a and T (ε₄ of their own;
  /// faces next to the walls carry none, the wall nodes are set by the boundary
  /// conditions). Under compression (∂_z u_z < 0) the odd–even modes of u_z and T grow
  /// like that of n (−u ∂_z u and −p ∇·u/(c_v n) give dδ/dt = −∂_z u_z δ, −(2/3) ∂_z u_z δ)
  /// and the wide stencil does not damp them. An option for studying the negative-T
  /// clips; 0 = off (the default, [RC]). See docs/hydro.md.
  double velocity_temperature_dissipation = 0.0;
  /// κ₂ of a sensor-switched second-difference dissipation of T (JST form, with
  /// velocity_temperature_dissipation as κ₄): monotone where T has a 2Δz ripple or a jump.
  /// 0 = off ([RC]); the default 0.25 removes the negative-T clips of the 2Δz ripple at
  /// steep T fronts. See docs/hydro.md.
  double temperature_sensor_dissipation = 0.25;
  /// The same dissipation of n along each horizontal axis of a 2-D/3-D grid, with
  /// λ = max_a |u_a| + c_s over the horizontal components: it removes the near-Nyquist
  /// lateral modes of n that the centred horizontal differences barely couple to ∇p
  /// (sin kΔx ≈ 0.28 for 5 waves on 11 columns). It vanishes identically for a laterally
  /// uniform field, so the column mode and the 1-D ≡ 3-D identity are unaffected.
  /// 0 = off ([RC]). See docs/hydro.md.
  double horizontal_density_dissipation = 1.0 / 32.0;
  double c_diffusive = 1.5;  ///< Δt_D = c Δ²/max(κ/n, λ/n, μ/n), wide stencil ([RC])
  /// Δt_D coefficient with the compact stencil: its 2Δz eigenvalue is 4D/Δz², and D is at
  /// most (7/3) max(κ/n, λ/n, μ/n) (u_z: (4μ/3 + λ)/n), so forward Euler needs c <= 3/14.
  double c_diffusive_compact = 0.2;
  double c_advective = 0.02; ///< Δt_A = c Δ/max|u_a|
  double c_cooling = 0.3;    ///< Δt_γ = c/(γ₀ max G√T)
  bool smoothing = true;     ///< low-density smoothing s = exp(-200 n)
  /// The smoothing of u in flux form (face weight n s/3 of the face's thinner node, see
  /// ReferenceEngine::smooth_u_flux_form and detail/smoothing.hpp), which conserves the
  /// momentum Σ n u; false = [RC]'s blend u + s (ū - u), which does not: in the 320σ
  /// column the dilute gas's velocities drag the layer's surface, and the plate carries
  /// 1.26 % more than the weight at S = 8, Γ = 5.68 (−0.05 % with the flux form). T keeps
  /// [RC]'s blend either way. See docs/hydro.md.
  bool momentum_conserving_smoothing = true;
  double smoothing_rate = 200.0;
  bool renormalise_mass = true;
  double density_floor = 1e-5;
  double temperature_clip = 1e-10;
  /// Accumulate the column's momentum budget per stage in Diagnostics::momentum (a
  /// diagnostic: seven extra passes over the grid per step; the solution is unchanged).
  bool momentum_budget = false;
};

/// Controls of the finite-volume scheme (M).
enum class Limiter { minmod, van_leer, monotonized_central };
enum class RiemannFlux { hll, rusanov };
struct MusclControls {
  Limiter limiter = Limiter::monotonized_central;
  RiemannFlux flux = RiemannFlux::hll;
  double cfl = 0.4;          ///< advective (sound-speed) Courant number
  double c_diffusive = 0.2;  ///< Δt_D = c Δ²/(D max((κ/c_v)/n, (2μ+λ)/n)), physics.md §4.8
  double c_cooling = 0.3;    ///< Δt_γ = c / max((γ/(c_v n))/T)
  double dt_max = 2e-3;
  bool smoothing = false;    ///< optional low-density smoothing of u and T (as in R)
  double smoothing_rate = 200.0;
  double density_floor = 1e-5;
  double temperature_floor = 1e-10;
};

/// The default vertical grid step, Δz = 0.125 (2561 nodes in 320σ): the grid on which
/// scheme R passes physics.md §6.12 (halving it to 0.0625 moves z̄_max of S = 8, Γ = 56.5
/// by 0.064σ). [RC]'s 0.25, the grid §7.4 infers for the paper, misses that criterion
/// (0.25–0.275σ; docs/hydro.md, "Grid step"). `shake hydro --dz` takes its default from
/// here; the tests and benchmarks that run the cheaper 0.25 say so.
inline constexpr double default_dz = 0.125;

template <int GridDim, class Model>
struct Params {
  /// Plate shaking; nullopt means a static plate with gravity `g` (tests).
  std::optional<Shaking> shaking;
  double g = 1.0;                 ///< gravity (g_eff = g + Γ g cos ωt)
  double column_mass = 4.7748;    ///< M = N/(Lx Ly) (σ⁻²)
  double Lz = 320.0;              ///< plate-to-ceiling distance
  double dz = default_dz;         ///< vertical grid step (default_dz above says why 0.125)
  std::array<double, GridDim - 1> box = filled(22.0);
  std::array<double, GridDim - 1> dx = filled(2.0);
  typename Model::Params model{};
  std::uint64_t seed = 1;
  double ft0 = -0.25;             ///< start time in cycles (t₀ = ft₀/f; 0 without shaking)
  Initial initial = InitialLayer{};
  ReferenceControls reference{};
  MusclControls muscl{};
  int threads = 0;                ///< threads over columns (core/team.hpp; 0: the hardware's)
  bool stop_on_fault = true;      ///< throw SolverFault on NaN/inf
  /// The step watchdog: every 10^4 steps the clock must have advanced by 10^-4 (a mean
  /// step of 10^-8 √(σ/g), a thousand times below scheme R's floor dt_min and ten thousand
  /// below the smallest step scheme M takes in the study), else advance_to throws Stalled
  /// naming the binding limit (docs/robustness.md, "Runs that never end"). window 0: off.
  StallRule stall{10000, 1e-4};

  static constexpr std::array<double, GridDim - 1> filled(double v) {
    std::array<double, GridDim - 1> a{};
    for (auto& x : a) x = v;
    return a;
  }
};

/// A run that cannot continue (non-finite fields, runaway mass).
class SolverFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shaken::hydro
