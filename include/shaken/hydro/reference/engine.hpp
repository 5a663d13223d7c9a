#pragma once
// Scheme (R): the reference scheme reconstructed from [RC] (physics.md §4.2-§4.5).
// Collocated nodes on both walls, primitive variables (n, u, T), centred second-order
// differences (one-sided at the walls), second-order terms in flux form with the same
// operator applied twice, forward Euler with the adaptive step of §4.3, and the
// stabilisation of §4.4 in [RC]'s order. The pressure gradient uses the current p (the
// [RC] lag is not reproduced, §7.6).
//
// Kernels are written once on a number type T and run on xsimd batches along z in the
// interior of each column (the hot loop) and on double at the wall nodes and tails; the
// simd::Scalar instantiation runs everything on double (the scalar path for checking).
//
// Engine in five headers: this one (state, the §4.3 controller), reference/sequence.hpp
// (the step's sequence), reference/passes.hpp (passes A and B, the dissipations),
// reference/stabilisation.hpp (§4.4: smoothing, renormalisation, floors, faults) and
// reference/decomposition.hpp (the columns over processes: exchanges and shared sums).
//
// One step = two fused passes over the grid:
//   A: closures p, μ, λ, κ, γ; velocity and temperature gradients; τ_ab, q_a, the energy
//      source -p∇·u + τ:∇u - γ; time-step reductions.
//   B: divergences of τ and q, ∇p, advection; forward-Euler update into the second buffer;
//      the density dissipation, column by column.
//
// Decomposed (decompose(), hydro/partition.hpp): every loop runs over this process's
// columns (mine_), the ghost columns are exchanged before each stage that reads other
// columns (the smoothing and, in 3-D, its flux form's second sweep; pass A; pass B), and
// every sum over columns is formed from per-column values summed exactly (sum_over_columns).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "shaken/core/team.hpp"
#include "shaken/hydro/detail/common.hpp"
#include "shaken/hydro/detail/smoothing.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/kernels/faults.hpp"
#include "shaken/hydro/kernels/low_density.hpp"
#include "shaken/hydro/kernels/stress.hpp"
#include "shaken/hydro/model.hpp"
#include "shaken/hydro/partition.hpp"
#include "shaken/hydro/params.hpp"
#include "shaken/hydro/simd.hpp"
#include "shaken/hydro/step.hpp"

namespace shaken::hydro {

namespace detail {

template <int D, class Model, simd::Lanes Width = simd::Batches<>>
class ReferenceEngine {
 public:
  using Fi = FieldIndex<D>;
  using P = Params<D, Model>;
  using B = typename Width::batch;
  static constexpr int nf = D + 2;
  static constexpr int ntau = D * (D + 1) / 2;
  static constexpr int vz = D - 1;
  static constexpr double inv_d = 1.0 / Model::particle_dim;
  static constexpr bool native_nodes_on_walls = true;

  ReferenceEngine() = default;

  void init(const P& prm, const Grid<D>& g);

  // ---------------------------------------------------------------- state access
  State<D>& state() noexcept { return st_; }
  const State<D>& state() const noexcept { return st_; }
  const Grid<D>& grid() const noexcept { return grid_; }
  Diagnostics& diagnostics() noexcept { return diag_; }
  const Diagnostics& diagnostics() const noexcept { return diag_; }

  /// Set primitive fields at linear index i (used by the initial conditions).
  void set_primitive(std::size_t i, double n, const std::array<double, D>& u, double T) {
    st_.fields[Fi::n][i] = n;
    for (int a = 0; a < D; ++a) st_.fields[Fi::u0 + a][i] = u[a];
    st_.fields[Fi::T][i] = T;
  }
  double n_at(std::size_t i) const { return st_.fields[Fi::n][i]; }
  double T_at(std::size_t i) const { return st_.fields[Fi::T][i]; }
  double u_at(std::size_t i, int a) const { return st_.fields[Fi::u0 + a][i]; }

  /// Mean column mass (trapezoidal rule in z, nodes on the walls).
  double column_mass() const { return column_integral(st_.fields[Fi::n].data()); }

  /// From now on compute only the columns of x's block, with x for the ghost columns and
  /// the reductions (partition.hpp). The state must be whole (the same on every process).
  void decompose(std::shared_ptr<Exchange> x);
  Exchange& exchange() const noexcept { return *comm_; }
  /// Every field of the state whole on every process (Solver: after each advance; here:
  /// after a fault, for its message).
  void gather_fields();

  /// Horizontally averaged Π_zz = p - τ_zz at the plate and the ceiling, from the
  /// current state (boundary conditions applied).
  WallStress wall_stress() const;

  /// Column momentum P = <∫ n u_z dz> (trapezoid, mean over columns), plate frame.
  double momentum() const { return momentum(st_.fields); }
  /// Zero the momentum budget (Diagnostics::momentum) and start a new window here.
  void reset_momentum_budget() {
    diag_.momentum = MomentumBudget{};
    diag_.momentum.start = momentum();
  }

  /// Rescale the density to the mass target with the §4.4 weight (used after the IC).
  void renormalise() { renormalise_mass(true); }
  void apply_boundary_conditions() { apply_bc(); }
  /// The §4.4 low-density smoothing of u and T alone (step 1 of a step; for tests).
  void smooth() { smooth_low_density(); }

  /// One time step, not beyond t_stop; geff(t) is the effective gravity. Returns the
  /// step used.
  template <class Gravity>
  double step(double t_stop, const Gravity& gravity);  // reference/sequence.hpp

 private:
  struct Reductions {
    double diff = 0.0, cool = 0.0, umax = 0.0, probe = 0.0;
    void combine(const Reductions& o) {
      diff = std::max(diff, o.diff);
      cool = std::max(cool, o.cool);
      umax = std::max(umax, o.umax);
      probe += o.probe;
    }
  };
  template <class T>
  struct Red {
    T diff = T(0.0), cool = T(0.0), umax = T(0.0), probe = T(0.0);
  };

  /// The §4.3 step from pass A's reductions: the controller's Δt (step::AdaptiveEuler,
  /// stored in State::dt) and the step used, truncated to land on t_stop (`land`).
  std::pair<double, bool> next_step(const Reductions& red, double t_stop) {
    const auto& rc = prm_.reference;
    const double dtD =
        (compact_ ? rc.c_diffusive_compact : rc.c_diffusive) * hmin_ * hmin_ / red.diff;
    const double dtA = rc.c_advective * hmin_ / red.umax;
    const double dtG = rc.c_cooling / red.cool;
    diag_.dt_diffusive = dtD;
    diag_.dt_advective = dtA;
    diag_.dt_cooling = dtG;
    const double target = std::max(std::min({dtD, dtA, dtG}), rc.dt_min);
    const double dt = step::AdaptiveEuler::next_dt(st_.dt, target, rc.dt_growth, rc.dt_max);
    st_.dt = dt;  // the controller's value; a truncated last step does not touch it
    const bool land = dt >= t_stop - st_.time;
    diag_.step_limits.record(controller_limit(dtA, dtD, dtG, rc.dt_min, rc.dt_max, dt, land));
    if (land) return {t_stop - st_.time, true};
    return {dt, false};
  }
  /// The mean column's n u_z the flux-form smoothing gave the walls in this step.
  double smoothing_to_walls() const {
    double w = 0.0;
    if (prm_.reference.smoothing && prm_.reference.momentum_conserving_smoothing) {
      w = sum_over_columns<1>(*comm_, mine_, to_walls_.data())[0] * grid_.dz() /
          static_cast<double>(cols_.size());
    }
    return w;
  }

  // ------------------------------------------------------------ difference operators
  template <class T, int W>
  T dz(const double* X, std::size_t i) const noexcept {
    const double c = c2h_[vz];
    if constexpr (W == kInterior) {
      return (simd::load<T>(X + i + 1) - simd::load<T>(X + i - 1)) * T(c);
    } else if constexpr (W == kBottom) {
      return T((-3.0 * X[i] + 4.0 * X[i + 1] - X[i + 2]) * c);
    } else {
      return T((3.0 * X[i] - 4.0 * X[i - 1] + X[i - 2]) * c);
    }
  }
  /// ∂_axis X at vertical index k of column col.
  template <class T, int W, int axis>
  T d(const double* X, const Column<D>& col, std::size_t k) const noexcept {
    if constexpr (axis == vz) {
      return dz<T, W>(X, col.base + k);
    } else {
      return (simd::load<T>(X + col.plus[axis] + k) - simd::load<T>(X + col.minus[axis] + k)) *
             T(c2h_[axis]);
    }
  }

  template <class T, int W>
  void node_a(const Column<D>& col, std::size_t k, Red<T>& red);
  template <class T>
  static void fold(Reductions& r, const Red<T>& x) {
    r.diff = std::max(r.diff, simd::Io<T>::reduce_max(x.diff));
    r.cool = std::max(r.cool, simd::Io<T>::reduce_max(x.cool));
    r.umax = std::max(r.umax, simd::Io<T>::reduce_max(x.umax));
    r.probe += simd::Io<T>::reduce_sum(x.probe);
  }

  /// Runs f(where, k, T{}) on every node of a column: the wall nodes on double, the
  /// interior as Width says (simd::for_batches).
  template <class F>
  void column_loop(F&& f) const {
    const std::size_t top = static_cast<std::size_t>(grid_.nz() - 1);
    f(std::integral_constant<int, kBottom>{}, std::size_t{0}, 0.0);
    simd::for_batches<Width>(std::size_t{1}, top, [&](std::size_t k, auto x) {
      f(std::integral_constant<int, kInterior>{}, k, x);
    });
    f(std::integral_constant<int, kTop>{}, top, 0.0);
  }

  Reductions pass_a();
  template <class T, int W>
  void node_b(const Column<D>& col, std::size_t k, double dt, double geff);
  double momentum(const std::array<Array, nf>& f) const {
    const double* n = f[Fi::n].data();
    const double* u = f[Fi::uz].data();
    budget_.resize(grid_.size());
    for (std::size_t i = 0; i < budget_.size(); ++i) budget_[i] = n[i] * u[i];
    return column_integral(budget_.data());
  }

  // parts of pass B (a mask), for the momentum budget
  static constexpr unsigned kNodes = 1, kDensityDissipation = 2, kOtherDissipation = 4,
                            kAllParts = 7;
  void pass_b(double dt, double geff, unsigned parts);
  void horizontal_density_dissipation(const Column<D>& col, double dt);
  /// Fourth-difference dissipation of n along z (ReferenceControls::density_dissipation) in
  /// the column at `base`, added to its Euler update. Face fluxes d_{k+1/2} for
  /// k = 1 ... nz-3, and with ReferenceControls::density_dissipation_at_walls (the
  /// default) also the faces next to the walls (vertical_dissipation's ghost closure);
  /// either way the trapezoid mass is conserved exactly. 2Δz mode: decay rate 16 ε₄ λ/Δz;
  /// stable for Δt <= Δz/(8 ε₄ λ).
  void density_dissipation(std::size_t base, double dt) {
    vertical_dissipation(Fi::n, base, dt, eps4_, eps4_walls_);
  }

  void vertical_dissipation(int fi, std::size_t base, double dt, double eps, bool walls = false,
                            double kappa2 = 0.0);

  // ------------------------------------------------------------ stabilisation
  /// body(c) for every column c of this process, the columns shared among the team (static
  /// shares; one column: the caller alone). No column's result depends on which thread
  /// computes it.
  template <class F>
  void for_columns(F&& body) const {
    for_columns_of_members([&](Team::Member&, std::ptrdiff_t c) { body(c); });
  }
  /// The same with the member that takes column c (for per-thread partial results).
  template <class F>
  void for_columns_of_members(F&& body) const {
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(mine_.size());
    team_.run(nc > 1, [&](Team::Member& m) {
      const Share s = m.share(nc);
      for (std::ptrdiff_t j = s.begin; j < s.end; ++j)
        body(m, static_cast<std::ptrdiff_t>(mine_[static_cast<std::size_t>(j)]));
    });
  }

  // ------------------------------------------------------------ decomposition
  // (reference/decomposition.hpp)
  /// The ghost columns, `depth` deep, of the state fields `fields` (a field index range
  /// [first, last]) and of `more` arrays (Exchange::halo).
  void halo(std::pair<int, int> fields, std::span<Array* const> more, int depth);
  /// What pass B reads of pass A in other columns: τ, q, p and λ_h.
  std::span<Array* const> pass_a_arrays();
  /// A count and a lowest cell index summed and minimised over the processes.
  std::pair<std::uint64_t, std::size_t> over_processes(std::pair<std::uint64_t, std::size_t> x) const;
  /// Σ over every process's columns of walls_ (plate, ceiling), exact (sum_over_columns).
  std::pair<double, double> sum_walls() const;

  /// The §4.4 smoothing weight s = exp(-rate n) over an array (batches on the SIMD path,
  /// std::exp on the scalar one).
  void smoothing_weights(const double* n, double* out, std::size_t N) const {
    const double rate = prm_.reference.smoothing_rate;
    simd::for_batches<Width>(std::size_t{0}, N, [&](std::size_t i, auto x) {
      simd::store(out + i, kernels::smoothing_weight(simd::load<decltype(x)>(n + i), rate));
    });
  }

  void smooth_low_density();
  void smooth_u_flux_form(Team::Member& m, double* F);
  std::pair<std::uint64_t, std::size_t> clamp_below(double* x, double bound, double value) const;
  bool clip_temperature(bool counted);
  double column_integral(const double* x) const;
  /// dz × the mean of per-column sums (those of this process's columns given), summed
  /// exactly over every process's columns.
  double mean_of_columns(const double* sums) const {
    return sum_over_columns<1>(*comm_, mine_, sums)[0] * grid_.dz() / static_cast<double>(cols_.size());
  }

  void renormalise_mass(bool initial);
  void apply_bc();
  void emergency_smoothing();
  void apply_density_floor();
  template <int W>
  double node_stress(const Column<D>& col, std::size_t k) const;
  double accumulate_stress(double dt);
  void check_finite(const Reductions& r);
  void fault(const std::string& what) {
    if (prm_.stop_on_fault) throw SolverFault("shaken::hydro: " + what);
  }

  P prm_{};
  Grid<D> grid_{};
  std::vector<Column<D>> cols_;
  State<D> st_;
  Diagnostics diag_;
  std::array<Array, nf> next_;
  Array p_, src_, tmp1_, s_, a_;
  std::array<Array, D> su_;       // the flux-form smoothing's horizontal passes (D > 1)
  mutable std::vector<double> to_walls_;  // per column: n u_z the smoothing gave the walls (Σ over nodes)
  std::vector<std::uint32_t> negative_;  // per column: T < 0 nodes after the smoothing
  std::array<Array, ntau> tau_;
  std::array<Array, D> q_;
  // compact vertical diffusion: coefficients and remainders of the vertical fluxes
  std::array<Array, D> cz_;
  std::array<Array, D> rz_;
  Array kap_, lam_, lamh_;  // lamh_: λ_h of the horizontal density dissipation
  mutable Array budget_;    // n u_z for the momentum budget
  bool compact_ = false;
  bool eps4_walls_ = false;
  double eps4_ = 0.0, eps4h_ = 0.0, eps4v_ = 0.0, eps2t_ = 0.0;
  std::array<double, D> c2h_{};
  double hmin_ = 1.0, cv_ = 1.5, area_ = 1.0;
  /// the threads over columns (Params::threads; core/team.hpp: barriers that sleep)
  mutable Team team_{1};
  std::vector<double> scratch_;  ///< 2 nz per thread, for the smoothing's column filters
  /// the processes of a decomposed run (Alone: this one), this process's columns and those
  /// within one of them (where the smoothing needs its weights), ascending
  std::shared_ptr<Exchange> comm_;
  std::vector<std::size_t> mine_, near_;
  mutable std::vector<double> walls_;  ///< per column: Π_zz at the plate and the ceiling
  std::array<Array*, ntau + D + 2> pass_a_arrays_{};
};

}  // namespace detail

}  // namespace shaken::hydro

#include "shaken/hydro/reference/decomposition.hpp"
#include "shaken/hydro/reference/passes.hpp"
#include "shaken/hydro/reference/sequence.hpp"
#include "shaken/hydro/reference/stabilisation.hpp"
