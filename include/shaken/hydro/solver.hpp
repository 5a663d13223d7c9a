#pragma once
// The continuum solver: a grid of dimension GridDim (1 = vertical column, 2, 3), a
// constitutive model (whose particle dimension is separate from GridDim), a spatial
// scheme and a time stepper, composed at compile time.
//
//   using Column = shaken::hydro::Solver<1, model::Spheres>;             // (R), Euler
//   using Box3   = shaken::hydro::Solver<3, model::Spheres>;             // same template
//   using Fv1    = shaken::hydro::Solver<1, model::Spheres, scheme::Muscl<>, step::SspRk2>;
//
// Frame: the plate frame, 0 <= z <= L_z, effective gravity g [1 + Γ cos 2πft] (§3.1).
// advance_to(t) lands exactly on t: the last step is truncated to t - time(), and the
// adaptive controller's Δt (State::dt) is left at its untruncated value, so the slow
// additive growth of §4.3 is not reset by output times.

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "shaken/analysis/profile.hpp"
#include "shaken/core/error.hpp"
#include "shaken/core/shaking.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/initial_state.hpp"
#include "shaken/hydro/model.hpp"
#include "shaken/hydro/params.hpp"
#include "shaken/hydro/partition.hpp"
#include "shaken/hydro/plate_frame.hpp"
#include "shaken/hydro/muscl.hpp"
#include "shaken/hydro/reference.hpp"
#include "shaken/hydro/validate.hpp"

namespace shaken::hydro {

template <int GridDim, ContinuumModel Model, class Scheme = scheme::Reference,
          class Stepper = step::AdaptiveEuler>
  requires SpatialDimension<GridDim>
class Solver {
  static_assert(Scheme::template supports<Stepper>,
                "shaken::hydro: this time stepper cannot drive this scheme (scheme R uses "
                "step::AdaptiveEuler; scheme M uses step::SspRk1/2/3 or an IMEX pair such as step::Ars222)");

 public:
  using Engine = typename Scheme::template Engine<GridDim, Model, Stepper>;
  using ParamsType = Params<GridDim, Model>;
  using StateType = State<GridDim>;
  using Fi = FieldIndex<GridDim>;
  static constexpr int grid_dim = GridDim;
  static constexpr int particle_dim = Model::particle_dim;

  explicit Solver(const ParamsType& p) : prm_(p) {
    validate_params(prm_, Engine::native_nodes_on_walls);
    Grid<GridDim> g;
    for (int a = 0; a < GridDim - 1; ++a) {
      g.count[a] = static_cast<int>(std::llround(prm_.box[a] / prm_.dx[a]));
      g.spacing[a] = prm_.box[a] / g.count[a];
    }
    if constexpr (Engine::native_nodes_on_walls) {
      g.count[GridDim - 1] = static_cast<int>(std::llround(prm_.Lz / prm_.dz)) + 1;
      g.spacing[GridDim - 1] = prm_.Lz / (g.count[GridDim - 1] - 1);
      g.z0 = 0.0;
    } else {
      g.count[GridDim - 1] = static_cast<int>(std::llround(prm_.Lz / prm_.dz));
      g.spacing[GridDim - 1] = prm_.Lz / g.count[GridDim - 1];
      g.z0 = 0.5 * g.spacing[GridDim - 1];
    }
    engine_.init(prm_, g);
    frame_.g = prm_.g;
    if (prm_.shaking) {
      frame_.plate.amplitude = prm_.shaking->amplitude;
      frame_.plate.omega = prm_.shaking->omega;
      frame_.Gamma = prm_.shaking->Gamma;
      t0_ = prm_.ft0 / prm_.shaking->frequency;
    }
    detail::set_initial_state<GridDim>(engine_, prm_, t0_);
  }

  // ----------------------------------------------------------------- running
  /// Advance to exactly t (t >= time()).
  void advance_to(double t) {
    advance_to(t, [] { return false; });
  }
  /// As advance_to(t), but polls `stop()` after every step and returns false as soon as it
  /// says true (time() is then that of the last step); true once t is reached.
  template <class Stop>
    requires std::predicate<Stop&>
  bool advance_to(double t, Stop&& stop) {
    require_finite("t", t);
    if (t < time())
      throw InvalidParameter("t", t, "[time() = " + InvalidParameter::format(time()) + ", inf)");
    const auto g = [this](double tt) { return effective_gravity(tt); };
    bool reached = true;
    while (engine_.state().time < t) {
      engine_.step(t, g);
      watch_progress();
      if (agree(stop())) {
        reached = engine_.state().time >= t;
        break;
      }
    }
    gather();
    return reached;
  }
  /// One untruncated step.
  void step() {
    engine_.step(std::numeric_limits<double>::infinity(),
                 [this](double tt) { return effective_gravity(tt); });
    watch_progress();
    gather();
  }

  // ------------------------------------------------------------ decomposition
  /// Spread the columns over the processes of x (hydro/partition.hpp; shaken/mpi/exchange.hpp
  /// for MPI): from here on this process computes the columns of x->block() alone, and
  /// every process must make the same calls in the same order. The results are those of
  /// the undecomposed solver bit for bit; after every advance_to and step the state is
  /// whole on every process (outputs, checkpoints). Call it on a whole state: after
  /// construction or restore(), the same on every process. Collective from then on, so
  /// called by every process alike: advance_to, step, agree, column_mass, wall_stress,
  /// momentum and reset_momentum_budget. After an exception out of advance_to or step (a
  /// fault, the watchdog: thrown on every process together) only the process's own columns
  /// are current.
  void decompose(std::shared_ptr<Exchange> x)
    requires requires(Engine& e) { e.decompose(x); }
  {
    engine_.decompose(std::move(x));
  }
  /// A decision every process of a decomposed run takes together: true on every process if
  /// `b` is true on any (collective); b itself when undecomposed.
  bool agree(bool b) {
    if constexpr (requires { engine_.exchange(); }) return engine_.exchange().any(b);
    else return b;
  }
  /// Output hook: advance to each requested time in turn (ascending) and call f(*this).
  template <class F>
  void run(const std::vector<double>& times, F&& f) {
    for (double t : times) {
      advance_to(t);
      f(*this);
    }
  }

  double time() const noexcept { return engine_.state().time; }
  std::uint64_t steps() const noexcept { return engine_.state().steps; }
  /// Current Δt of the controller (scheme R) or the last stable step (scheme M).
  double dt() const noexcept { return engine_.state().dt; }
  double start_time() const noexcept { return t0_; }

  // --------------------------------------------------------------- plate frame
  double effective_gravity(double t) const noexcept { return frame_.effective_gravity(t); }
  double plate_position(double t) const noexcept { return frame_.position(t); }

  // ------------------------------------------------------------------ outputs
  /// Horizontally averaged profile: nodal values on the native vertical points
  /// z_k = z0 + k dz (0 for scheme R, dz/2 for scheme M), plate frame (plate_z = z_p(t)).
  /// ν and n are plain means, T and u_z density-weighted (Σ n T / Σ n); no per-axis fields.
  analysis::Profile profile() const {
    const auto& g = engine_.grid();
    const int nz = g.nz();
    analysis::Profile h;
    h.grid = analysis::UniformGrid{g.z0, g.dz(), static_cast<std::size_t>(nz)};
    h.time = time();
    h.plate_z = plate_position(time());
    h.n.assign(nz, 0.0);
    h.nu.assign(nz, 0.0);
    h.T.assign(nz, 0.0);
    h.u_z.assign(nz, 0.0);
    const std::size_t nc = g.columns();
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t base = c * static_cast<std::size_t>(nz);
      for (int k = 0; k < nz; ++k) {
        const std::size_t i = base + static_cast<std::size_t>(k);
        const double n = engine_.n_at(i);
        h.n[k] += n;
        h.T[k] += n * engine_.T_at(i);
        h.u_z[k] += n * engine_.u_at(i, GridDim - 1);
      }
    }
    for (int k = 0; k < nz; ++k) {
      const double sum = h.n[k];
      h.T[k] = sum > 0.0 ? h.T[k] / sum : 0.0;
      h.u_z[k] = sum > 0.0 ? h.u_z[k] / sum : 0.0;
      h.n[k] = sum / static_cast<double>(nc);
      h.nu[k] = particle_volume() * h.n[k];
    }
    return h;
  }

  /// One primitive field on every point, in the grid's linear order (Grid): `field` as in
  /// FieldIndex: n, the velocity components u_a, T (plate frame; for scheme M derived from
  /// the conserved variables at each cell, as profile() does).
  std::vector<double> primitive_field(int field) const {
    using Fi = FieldIndex<GridDim>;
    const std::size_t N = engine_.grid().size();
    std::vector<double> out(N);
    const auto fill = [&](auto value) {
      for (std::size_t i = 0; i < N; ++i) out[i] = value(i);
    };
    if (field == Fi::n) fill([this](std::size_t i) { return engine_.n_at(i); });
    else if (field == Fi::T) fill([this](std::size_t i) { return engine_.T_at(i); });
    else fill([this, a = field - Fi::u0](std::size_t i) { return engine_.u_at(i, a); });
    return out;
  }

  /// Mean column mass ∫ n dz (σ⁻², per unit cross-section).
  double column_mass() const { return engine_.column_mass(); }
  /// Horizontally averaged Π_zz = p - τ_zz at the plate and the ceiling (current state).
  WallStress wall_stress() const { return engine_.wall_stress(); }
  /// Time averages of Π_zz at the walls since the last reset_stress_average().
  WallStress stress_average() const {
    const auto& s = engine_.state();
    if (!(s.stress_time > 0.0)) return {};
    return {s.plate_stress_integral / s.stress_time, s.ceiling_stress_integral / s.stress_time};
  }
  void reset_stress_average() {
    auto& s = engine_.state();
    s.plate_stress_integral = s.ceiling_stress_integral = s.stress_time = 0.0;
  }
  /// Column momentum <∫ n u_z dz> in the plate frame (scheme R).
  double momentum() const
    requires requires(const Engine& e) { e.momentum(); }
  {
    return engine_.momentum();
  }
  /// Zero Diagnostics::momentum and start a new window (scheme R with
  /// ReferenceControls::momentum_budget).
  void reset_momentum_budget()
    requires requires(Engine& e) { e.reset_momentum_budget(); }
  {
    engine_.reset_momentum_budget();
  }
  const Diagnostics& diagnostics() const noexcept { return engine_.diagnostics(); }
  const Grid<GridDim>& grid() const noexcept { return engine_.grid(); }
  const ParamsType& params() const noexcept { return prm_; }

  // ----------------------------------------------------- checkpoint / resume
  /// The full state (fields, time, controller Δt, step count, mass target, stress
  /// integrals). The only random numbers are drawn by the initial condition, so no RNG
  /// state is needed to continue a run.
  const StateType& state() const noexcept { return engine_.state(); }
  /// Restore a state taken from a solver with the same parameters; the run then continues
  /// bit for bit as the original would have.
  /// Continues from a saved state, checked as strictly as the engines' own states
  /// (InvalidParameter naming the first bad value): every value finite, n >= 0 on every
  /// node (both schemes floor n), |time| <= max_state_time, dt >= 0 (0 before scheme M's first
  /// step). T is not bounded below: scheme R stores a T < 0 that its next step clips.
  void restore(const StateType& s) {
    validate_state<GridDim>(s, engine_.grid().size());
    watch_.restart();
    engine_.state() = s;
  }
  /// Mutable access for tests and custom initial conditions (fields in the scheme's
  /// native variables, see FieldIndex).
  StateType& mutable_state() noexcept { return engine_.state(); }
  Engine& engine() noexcept { return engine_; }

  static double particle_volume() {
    if constexpr (requires { Model::volume; }) return Model::volume;
    else return DimTraits<Model::particle_dim>::particle_volume(1.0);
  }

 private:
  // The watchdog (Params::stall), after every step.
  void watch_progress() {
    const StallRule& rule = prm_.stall;
    if (rule.window == 0 || engine_.state().steps % rule.window != 0) return;
    if (agree(watch_.stalled(time(), rule))) [[unlikely]] throw_stalled();
  }
  /// The state fields whole on every process of a decomposed run.
  void gather() {
    if constexpr (requires { engine_.gather_fields(); }) engine_.gather_fields();
  }
  [[noreturn, gnu::cold, gnu::noinline]] void throw_stalled() const {
    const auto& d = engine_.diagnostics();
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "continuum stalled at t = %.17g: %llu steps advanced the clock by %.3g (less "
                  "than stall.min_advance = %.3g); the step collapsed to dt = %.3g, its limits: "
                  "diffusive %.3g, advective %.3g, cooling %.3g",
                  time(), static_cast<unsigned long long>(prm_.stall.window), watch_.last_advance(),
                  prm_.stall.min_advance, dt(), d.dt_diffusive, d.dt_advective, d.dt_cooling);
    throw Stalled(buf);
  }


  ParamsType prm_;
  Engine engine_;
  StallWatch watch_{};
  PlateFrame frame_{};
  double t0_ = 0.0;
};

/// The production path of the reproduction: the sphere model on the 1-D column, scheme R.
using ReferenceColumn = Solver<1, model::Spheres>;

/// Parameters of the reference study for given (S, Γ) (physics.md §1.3), H = 4.30 in f*.
template <int GridDim = 1, class Model = model::Spheres>
Params<GridDim, Model> reference_params(double S, double Gamma) {
  Params<GridDim, Model> p;
  p.shaking = Shaking::from_S_Gamma(S, Gamma, 4.30);
  return p;
}

}  // namespace shaken::hydro
