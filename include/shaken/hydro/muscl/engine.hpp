#pragma once
// Scheme (M): a conservative finite-volume scheme (physics.md §4.8).
// Cell-centred (z_k = (k + ½) Δz, walls on cell faces), conserved variables n, n u,
// E = n(|u|²/2 + c_v T); MUSCL reconstruction of (n, u, T) with a slope limiter (a
// limiter:: policy); an approximate Riemann solver (a flux:: policy) with the model's
// adiabatic sound speed; centred viscous and heat fluxes on the faces (tangential
// derivatives averaged from the cells); gravity and collisional cooling as cell sources;
// an explicit Shu–Osher stepper (a step:: policy: SSP-RK1/2/3) with a stable step from
// the advective (sound speed), diffusive and cooling limits, or an IMEX pair (step/imex.hpp,
// e.g. ARS(2,2,2)) that solves the vertical viscous and heat fluxes implicitly per column
// (muscl/implicit_column.hpp, muscl/engine_imex.hpp; physics.md §4.10), with no vertical
// diffusive limit. The walls are reflecting,
// free-slip and adiabatic: mirror ghost cells, and the face fluxes of mass, energy and
// tangential momentum set exactly to zero, so the scheme conserves mass to round-off
// (while the density floor is not hit; floor additions are counted in the diagnostics).
//
// The engine works dimension by dimension. Along z each column is copied into a line
// buffer with two mirrored ghost cells per side (muscl/line.hpp), and its face fluxes are
// computed on xsimd batches of consecutive faces (scalar tail; muscl/face_flux.hpp). Along
// a horizontal axis the same kernel reads the grid's arrays directly: the face between two
// neighbouring columns at consecutive heights is one batch (its four columns' cells are at
// the same height, and z is the fastest index), so no horizontal line is copied and no
// face's arithmetic depends on where a line starts. The per-cell pass (primitives,
// closures, sound speed) runs on batches of each column's cells. simd::Scalar (the
// execution-width policy Width) runs the same kernels on double only.
//
// Decomposed (decompose(), hydro/partition.hpp; muscl/decomposition.hpp): every loop runs
// over this process's columns; before each stage's per-cell pass the conserved fields of
// the columns two deep around them are exchanged (the reconstruction of a face reads two
// cells on either side, the tangential gradients one more column, corners included), and
// the per-cell pass runs on those columns too. The wall stresses, the floors' mass and
// their first cells are formed from per-column values, summed exactly (sum_over_columns)
// or reduced exactly (counts, lowest cells), so that a run gives the same bits on every
// process grid and thread count.
//
// Density floor: see muscl/floors.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/hydro/detail/common.hpp"
#include "shaken/hydro/flux/choice.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/kernels/faults.hpp"
#include "shaken/hydro/kernels/low_density.hpp"
#include "shaken/hydro/model.hpp"
#include "shaken/hydro/muscl/face_flux.hpp"
#include "shaken/hydro/muscl/floors.hpp"
#include "shaken/hydro/muscl/implicit_column.hpp"
#include "shaken/hydro/muscl/line.hpp"
#include "shaken/hydro/muscl/scratch.hpp"
#include "shaken/hydro/params.hpp"
#include "shaken/hydro/partition.hpp"
#include "shaken/hydro/step.hpp"

namespace shaken::hydro::muscl {

using hydro::detail::Column;
using hydro::detail::filter_column;
using hydro::detail::make_columns;
using hydro::detail::static_for;

/// The Riemann flux and limiter named at compile time.
template <flux::RiemannSolver Flux, limiter::SlopeLimiter Lim>
struct Fixed {};
/// The Riemann flux and limiter named by MusclControls::flux and ::limiter, mapped once,
/// when the engine is set up, to the face-flux instantiation of that pair (flux/choice.hpp).
struct FromParams {};

/// The steppers scheme M accepts: explicit Shu–Osher tables or IMEX pairs.
template <class S>
concept SchemeStepper = step::ExplicitStepper<S> || step::ImexStepper<S>;

/// The per-cell primitive fields and transport coefficients of the current stage.
template <int D>
struct CellFields {
  Array n, T, mu, lam, kap, gam, c;
  std::array<Array, D> u;
  std::array<std::array<Array, D>, D> grad;  ///< ∂_c u_b (D > 1)
  void assign(std::size_t N) {
    for (Array* a : {&n, &T, &mu, &lam, &kap, &gam, &c}) a->assign(N, 0.0);
    for (auto& x : u) x.assign(N, 0.0);
    if constexpr (D > 1)
      for (auto& r : grad)
        for (auto& x : r) x.assign(N, 0.0);
  }
};

template <int D, class Model, SchemeStepper Stepper, simd::Lanes Width = simd::Batches<>,
          class Policies = FromParams>
class MusclEngine {
 public:
  using Fi = FieldIndex<D>;
  using P = Params<D, Model>;
  using B = typename Width::batch;
  using LB = LineBuffers<D>;
  static constexpr int nf = D + 2;
  static constexpr int vz = D - 1;
  static constexpr bool native_nodes_on_walls = false;
  static constexpr int stages = Stepper::stages;
  static constexpr bool imex = step::ImexStepper<Stepper>;
  /// IMEX: the vertical viscous and heat fluxes leave the face fluxes for the column solve.
  using VerticalFluxes = std::conditional_t<imex, ImplicitVerticalTransport, ExplicitTransport>;

  void init(const P& prm, const Grid<D>& g);

  // Decomposition (muscl/decomposition.hpp): from decompose(x) on, this process computes
  // the columns of x->block() (hydro::Solver::decompose says what is collective).
  void decompose(std::shared_ptr<Exchange> x);
  Exchange& exchange() const noexcept { return *comm_; }
  /// Every process's own columns of the state copied to every process.
  void gather_fields();

  State<D>& state() noexcept { return st_; }
  const State<D>& state() const noexcept { return st_; }
  const Grid<D>& grid() const noexcept { return grid_; }
  Diagnostics& diagnostics() noexcept { return diag_; }
  const Diagnostics& diagnostics() const noexcept { return diag_; }

  /// Whether the mass the density floor adds is taken back from the same column (default
  /// on; off restores the non-conservative floor, for comparisons).
  void set_floor_mass_conservation(bool on) noexcept { conserve_floor_mass_ = on; }
  bool floor_mass_conservation() const noexcept { return conserve_floor_mass_; }
  /// Σ over columns and stages of the mass the density floor added, and of the part taken
  /// back (in units of n × cells; divide by the number of columns and multiply by Δz for a
  /// column mass).
  double floor_mass_added() const noexcept { return floor_mass_.added; }
  double floor_mass_returned() const noexcept { return floor_mass_.returned; }

  // Test and benchmark hooks (no effect on the state):
  /// the right-hand side of the current state at effective gravity geff (into rhs());
  void evaluate_rhs_now(double geff) {
    primitives(st_.fields);
    evaluate_rhs(geff);
  }
  const std::array<Array, nf>& rhs() const noexcept { return rhs_; }
  /// the per-cell pass alone (floored n, u, T, closures, c_s);
  void primitives_now() { primitives(st_.fields); }
  /// the face-flux sweep along z alone (accumulates into rhs(); call primitives_now()
  /// first): nz + 1 faces per column.
  void vertical_sweep_now() { sweep<vz>(); }
  /// the face-flux sweep along horizontal axis A alone (likewise).
  template <int A>
    requires(A < D - 1)
  void horizontal_sweep_now() { sweep<A>(); }

  void set_primitive(std::size_t i, double n, const std::array<double, D>& u, double T) {
    auto& U = st_.fields;
    U[Fi::n][i] = n;
    double k = 0.0;
    for (int a = 0; a < D; ++a) {
      U[Fi::u0 + a][i] = n * u[a];
      k += u[a] * u[a];
    }
    U[Fi::T][i] = n * (0.5 * k + cv_ * T);
  }
  double n_at(std::size_t i) const { return st_.fields[Fi::n][i]; }
  double u_at(std::size_t i, int a) const {
    return st_.fields[Fi::u0 + a][i] / st_.fields[Fi::n][i];
  }
  double T_at(std::size_t i) const {
    const auto& U = st_.fields;
    const double n = U[Fi::n][i];
    double k = 0.0;
    for (int a = 0; a < D; ++a) k += U[Fi::u0 + a][i] * U[Fi::u0 + a][i];
    return (U[Fi::T][i] / n - 0.5 * k / (n * n)) / cv_;
  }

  /// Mean column mass Σ n Δz (cells).
  double column_mass() const {
    const int nz = grid_.nz();
    const double* n = st_.fields[Fi::n].data();
    double total = 0.0;
    for (const auto& c : cols_) {
      double s = 0.0;
      for (int k = 0; k < nz; ++k) s += n[c.base + k];
      total += s;
    }
    return total * grid_.dz() / static_cast<double>(cols_.size());
  }

  /// §4.4 weights (used once, by the initial layer): velocity and T are kept.
  void renormalise();
  void apply_boundary_conditions() {}
  /// The floors applied once to the initial state (called by Solver after the initial
  /// condition): every later stage starts from a floored state, and so must the first. A
  /// state with cells below the floor (an initial table with a dilute tail, n ~ 1e-15) is
  /// otherwise advanced with primitives taken at n_floor — gravity then adds n_floor g Δt of
  /// momentum to a cell holding 10⁻¹⁰ of that mass (|u| ~ 10⁶ in one step).
  void apply_initial_floors() { apply_floors(); }

  WallStress wall_stress() const {
    auto* self = const_cast<MusclEngine*>(this);  // workspace only; the state is unchanged
    self->primitives(self->st_.fields);            // (but for its ghost columns, made current)
    self->evaluate_rhs(0.0);
    return self->wall_now_;
  }

  template <class Gravity>
  double step(double t_stop, const Gravity& gravity) {
    if constexpr (imex)
      return step_imex(t_stop, gravity);
    else
      return step_explicit(t_stop, gravity);
  }

 private:
  /// Both step kinds: the stable step (landing on t_stop), U⁰ kept; and the step's end
  /// (optional smoothing, the wall-stress integrals, the clock, the finite check).
  struct StepStart {
    double dt;
    bool land;
    double t;
  };
  StepStart begin_step(double t_stop);
  double end_step(const StepStart& s, double t_stop, const WallStress& acc);
  // (each stepper kind's members are constrained to it, so that an explicit instantiation
  // of the engine builds only its own)
  template <class Gravity>
  double step_explicit(double t_stop, const Gravity& gravity)
    requires(!imex);
  template <class Gravity>
  double step_imex(double t_stop, const Gravity& gravity)
    requires imex;
  /// U ← U⁰ + Δt Σ_{j<i} (A_ij E_j + Ã_ij I_j): stage i's explicit part (IMEX).
  void imex_stage_value(int i, double dt)
    requires imex;
  /// The implicit solve of stage i, a column at a time in 1-D and a batch of columns (one
  /// per lane) in 2-D/3-D; I_i from its result; the walls' implicit Π_zz (mean over the
  /// columns).
  WallStress imex_implicit_solve(int i, double dt)
    requires imex;
  std::array<std::array<Array, nf>, imex ? stages : 0> erate_, irate_;  // E_j, I_j
  // the column solver of each thread
  std::vector<ImplicitColumns<D, Model, Width, std::conditional_t<D == 1, double, typename Width::batch>>> implicit_;

  // flatten: the model's closures inlined (an out-of-line call cost the per-cell pass 19 %
  // more instructions; its outputs are only stored, so no rounding changes)
  template <class T>
  [[gnu::flatten]] void cell_primitives(const std::array<Array, nf>& U, std::size_t i);
  /// The per-cell pass on this process's columns and those two deep around them, the
  /// gradients on those one deep. The conserved fields of the columns around are exchanged
  /// while the pass runs on the process's own columns (muscl/decomposition.hpp).
  void primitives(std::array<Array, nf>& U) {
    halo_begin(U, Exchange::max_depth);
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    const auto pass = [&](const std::vector<std::size_t>& columns) {
      for_columns(columns, [&](int, std::size_t c) {
        const std::size_t b = cols_[c].base;
        simd::for_batches<Width>(b, b + nz, [&](std::size_t i, auto x) {
          cell_primitives<decltype(x)>(U, i);
        });
      });
    };
    pass(mine_);
    comm_->halo_end();
    pass(ring2_);
    if constexpr (D > 1) cell_gradients();
  }
  double stable_dt();
  void cell_gradients();
  void evaluate_rhs(double geff);
  /// The face fluxes along axis A into rhs_ (added, or Assign for the first sweep of an
  /// evaluation): this process's columns, one line each along z, column faces along the
  /// horizontal axes (muscl/decomposition.hpp).
  template <int A, DivergenceInto Into = Accumulate>
  void sweep() {
    if constexpr (A == vz) {
      for_columns(mine_, [&](int t, std::size_t c) { line<Into>(scratch_[static_cast<std::size_t>(t)], cols_[c].base); });
    } else {
      column_faces<A, Into>();
    }
  }
  void fill_wall_buffers(LineScratch<D>& w, std::size_t start);
  /// The face kernel's view of the grid's cell arrays from index `at` (the slots that
  /// LineBuffers names; no fluxes): at 0 for the horizontal faces, at a column's first cell
  /// for its vertical line.
  LB cell_view(std::size_t at) const noexcept {
    LB v{};
    v.buf[LB::kN] = cf_.n.data() + at;
    for (int b = 0; b < D; ++b) v.buf[LB::kU + b] = cf_.u[b].data() + at;
    v.buf[LB::kT] = cf_.T.data() + at;
    v.buf[LB::kMu] = cf_.mu.data() + at;
    v.buf[LB::kLam] = cf_.lam.data() + at;
    v.buf[LB::kKap] = cf_.kap.data() + at;
    if constexpr (D > 1)
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) v.grad[b][c] = cf_.grad[b][c].data() + at;
    return v;
  }
  /// The vertical line of the column at `start`: its faces, the walls, the divergence.
  template <DivergenceInto Into>
  void line(LineScratch<D>& w, std::size_t start);
  template <int A, DivergenceInto Into>
  void column_faces();
  /// The face fluxes of faces(s) j = j0 ... j1 - 1 into lb.flux at j: batches, then a
  /// scalar tail (muscl/face_flux.hpp, FaceCells). Along z the faces of one line buffer
  /// (cells j ... j + 3; base unused: constant offsets the compiler folds), along a
  /// horizontal axis one face at heights j (cells base[o] + j).
  template <int A, class Flux, class Lim>
  void faces(const LB& lb, const std::size_t (&base)[4], int j0, int j1, double h) {
    const FaceConstants<Model> k{prm_.muscl.density_floor, prm_.muscl.temperature_floor, cv_, h,
                                 &prm_.model};
    simd::for_batches<Width>(j0, j1, [&](int j, auto x) {
      const auto sj = static_cast<std::size_t>(j);
      face_flux<decltype(x), D, A, Model, Flux, Lim, VerticalFluxes>(
          lb, A == vz ? line_face(sj) : column_face(base, sj), k);
    });
  }
  template <int A>
  void call_faces(const LB& lb, const std::size_t (&base)[4], int j0, int j1, double h) {
    if constexpr (std::is_same_v<Policies, FromParams>)
      (this->*faces_[A])(lb, base, j0, j1, h);
    else
      [&]<class F, class L>(Fixed<F, L>) { faces<A, F, L>(lb, base, j0, j1, h); }(Policies{});
  }
  void choose_policies() {
    if constexpr (std::is_same_v<Policies, FromParams>)
      flux::with_policies(prm_.muscl.flux, prm_.muscl.limiter, [&]<class F, class L>() {
        static_for<D>([&](auto a) { faces_[a] = &MusclEngine::faces<a, F, L>; });
      });
    else
      [&]<class F, class L>(Fixed<F, L>) { flux::require_named_pair<F, L>(prm_.muscl); }(Policies{});
  }
  // (muscl/decomposition.hpp)
  /// The floors on this process's columns; their counts, first cells and mass over all.
  void apply_floors();
  void smooth_low_density();
  void check_finite();
  /// The ghost columns, `depth` deep, of the conserved fields: started (Exchange::halo_begin;
  /// comm_->halo_end() completes it).
  void halo_begin(std::array<Array, nf>& U, int depth);
  /// The mean over all columns of walls_ (plate, ceiling), summed exactly.
  WallStress mean_walls();
  /// body(t, c) for every column c of `list`, the columns shared among the team (static
  /// shares; t the thread; one column: the caller alone). No column's result depends on
  /// which thread computes it; body must not throw (core/team.hpp).
  template <class F>
  void for_columns(const std::vector<std::size_t>& list, F&& body) const {
    const auto n = static_cast<std::ptrdiff_t>(list.size());
    team_.run(n > 1, [&](Team::Member& m) {
      const Share s = m.share(n);
      for (std::ptrdiff_t j = s.begin; j < s.end; ++j) body(m.index(), list[static_cast<std::size_t>(j)]);
    });
  }
  /// body(i) for every cell of this process's columns (each column in index order, the
  /// columns shared among the team: body may write cell i only).
  template <class F>
  void for_my_cells(F&& body) const {
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    for_columns(mine_, [&](int, std::size_t c) {
      for (std::size_t i = cols_[c].base, e = i + nz; i < e; ++i) body(i);
    });
  }

  P prm_{};
  Grid<D> grid_{};
  std::vector<Column<D>> cols_;
  State<D> st_;
  Diagnostics diag_;
  std::array<Array, nf> u0_, rhs_;
  CellFields<D> cf_;
  mutable Team team_{1};                   // threads over columns (Params::threads)
  std::vector<LineScratch<D>> scratch_;    // one per thread
  using Faces = void (MusclEngine::*)(const LB&, const std::size_t (&)[4], int, int, double);
  std::array<Faces, D> faces_{};  // FromParams: the chosen instantiation per axis
  // the processes of a decomposed run (Alone: this one); this process's columns (mine_),
  // those one and two deep around them (near1_, near2_), and near2_ without mine_ (ring2_)
  std::shared_ptr<Exchange> comm_;
  std::vector<std::size_t> mine_, near1_, near2_, ring2_;
  // per column: the wall stresses of the current evaluation, the floor's mass of the stage
  std::vector<double> walls_, floor_cols_;
  double cv_ = 1.5;
  WallStress wall_now_{};
  bool conserve_floor_mass_ = true;
  FloorMass floor_mass_{};
};

}  // namespace shaken::hydro::muscl

#include "shaken/hydro/muscl/engine_impl.hpp"
#include "shaken/hydro/muscl/engine_imex.hpp"
#include "shaken/hydro/muscl/decomposition.hpp"
