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
// `Simd = false` instantiation runs everything on double (the scalar path for checking).
//
// One step = two fused passes over the grid:
//   A: closures p, μ, λ, κ, γ; velocity and temperature gradients; τ_ab, q_a, the energy
//      source -p∇·u + τ:∇u - γ; time-step reductions.
//   B: divergences of τ and q, ∇p, advection; forward-Euler update into the second buffer;
//      the density dissipation, column by column.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "shaken/hydro/detail/common.hpp"
#include "shaken/hydro/detail/smoothing.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/model.hpp"
#include "shaken/hydro/params.hpp"
#include "shaken/hydro/simd.hpp"
#include "shaken/hydro/step.hpp"

namespace shaken::hydro {


namespace detail {

template <int D, class Model, bool Simd = true, class Arch = xsimd::default_arch>
class ReferenceEngine {
 public:
  using Fi = FieldIndex<D>;
  using P = Params<D, Model>;
  using B = xsimd::batch<double, Arch>;
  static constexpr int nf = D + 2;
  static constexpr int ntau = D * (D + 1) / 2;
  static constexpr int vz = D - 1;
  static constexpr double inv_d = 1.0 / Model::particle_dim;
  static constexpr bool native_nodes_on_walls = true;

  ReferenceEngine() = default;

  void init(const P& prm, const Grid<D>& g) {
    prm_ = prm;
    grid_ = g;
    cols_ = make_columns(g);
    const std::size_t N = g.size();
    for (auto& f : st_.fields) f.assign(N, 0.0);
    for (auto& f : next_) f.assign(N, 0.0);
    p_.assign(N, 0.0);
    src_.assign(N, 0.0);
    for (auto& t : tau_) t.assign(N, 0.0);
    for (auto& q : q_) q.assign(N, 0.0);
    compact_ = prm.reference.compact_vertical_diffusion;
    for (auto& c : cz_) c.assign(compact_ ? N : 0, 0.0);
    kap_.assign(compact_ ? N : 0, 0.0);
    eps4_ = prm.reference.density_dissipation;
    eps4_walls_ = prm.reference.density_dissipation_at_walls;
    eps4v_ = prm.reference.velocity_temperature_dissipation;
    eps2t_ = prm.reference.temperature_sensor_dissipation;
    lam_.assign(eps4_ > 0.0 || eps4v_ > 0.0 || eps2t_ > 0.0 ? N : 0, 0.0);
    eps4h_ = D > 1 ? prm.reference.horizontal_density_dissipation : 0.0;
    lamh_.assign(eps4h_ > 0.0 ? N : 0, 0.0);
    if constexpr (D > 1)
      for (auto& r : rz_) r.assign(compact_ ? N : 0, 0.0);
    tmp1_.assign(N, 0.0);
    s_.assign(N, 0.0);
    a_.assign(prm.reference.momentum_conserving_smoothing ? N : 0, 0.0);
    for (auto& u : su_)
      u.assign(prm.reference.momentum_conserving_smoothing && D > 1 ? N : 0, 0.0);
    to_walls_.assign(cols_.size(), 0.0);
    negative_.assign(cols_.size(), 0);
    for (int a = 0; a < D; ++a) c2h_[a] = 0.5 / g.spacing[a];
    hmin_ = *std::min_element(g.spacing.begin(), g.spacing.end());
    cv_ = Model::cv(prm.model);
    area_ = 1.0;
    for (int a = 0; a < D - 1; ++a) area_ *= g.count[a] * g.spacing[a];
    threads_ = prm.threads;
    st_.dt = prm.reference.dt_initial;
  }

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

  /// Horizontally averaged Π_zz = p - τ_zz at the plate and the ceiling, from the
  /// current state (boundary conditions applied).
  WallStress wall_stress() const {
    WallStress w;
    const int nz = grid_.nz();
    for (const auto& c : cols_) {
      w.plate += node_stress<kBottom>(c, 0);
      w.ceiling += node_stress<kTop>(c, nz - 1);
    }
    w.plate /= static_cast<double>(cols_.size());
    w.ceiling /= static_cast<double>(cols_.size());
    return w;
  }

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
  double step(double t_stop, const Gravity& gravity) {
    const double geff = gravity(st_.time);
    const auto& rc = prm_.reference;
    // the momentum budget (a diagnostic): P before and after each stage
    const bool budget = rc.momentum_budget;
    MomentumBudget& mb = diag_.momentum;
    double P = budget ? momentum(st_.fields) : 0.0;
    const auto book = [&](double& entry, const std::array<Array, nf>& f) {
      const double Pn = momentum(f);
      entry += Pn - P;
      P = Pn;
    };
    // 1. low-density smoothing of u and T
    if (rc.smoothing) smooth_low_density();
    // 2. temperature positivity (the smoothing has counted T < 0 per column)
    const bool negative = clip_temperature(rc.smoothing);
    if (budget) {
      double w = 0.0;  // what the flux form gave the walls, booked apart
      if (rc.smoothing && rc.momentum_conserving_smoothing) {
        for (double x : to_walls_) w += x;
        w *= grid_.dz() / static_cast<double>(cols_.size());
      }
      mb.smoothing_walls -= w;
      P -= w;
      book(mb.smoothing, st_.fields);
    }
    // 3. mass renormalisation
    if (rc.renormalise_mass) renormalise_mass(false);
    // 4. boundary conditions
    apply_bc();
    if (budget) book(mb.renormalisation, st_.fields);
    // 5. closures, fluxes (pass A) and the time step
    Reductions red = pass_a();
    check_finite(red);
    const double dtD =
        (compact_ ? rc.c_diffusive_compact : rc.c_diffusive) * hmin_ * hmin_ / red.diff;
    const double dtA = rc.c_advective * hmin_ / red.umax;
    const double dtG = rc.c_cooling / red.cool;
    diag_.dt_diffusive = dtD;
    diag_.dt_advective = dtA;
    diag_.dt_cooling = dtG;
    const double target = std::max(std::min({dtD, dtA, dtG}), rc.dt_min);
    double dt = st_.dt;
    if (dt > target) dt = target;
    else dt += rc.dt_growth;
    dt = std::min(dt, rc.dt_max);
    st_.dt = dt;  // the controller's value; a truncated last step does not touch it
    double dt_used = dt;
    bool land = false;
    if (dt_used >= t_stop - st_.time) {
      dt_used = t_stop - st_.time;
      land = true;
    }
    const double walls = accumulate_stress(dt_used);
    // tendencies and the Euler update (pass B); for the budget in three sweeps (the
    // dissipations read only the old state, so the result is the same)
    if (!budget) {
      pass_b(dt_used, geff, kAllParts);
    } else {
      const double weight = -dt_used * geff * column_mass();
      mb.walls += walls;
      mb.gravity += weight;
      mb.time += dt_used;
      pass_b(dt_used, geff, kNodes);
      P += walls + weight;  // so that `update` is what the update adds beyond them
      book(mb.update, next_);
      pass_b(dt_used, geff, kDensityDissipation);
      book(mb.density_dissipation, next_);
      pass_b(dt_used, geff, kOtherDissipation);
      book(mb.other_dissipation, next_);
    }
    // 6. emergency smoothing: smoothed old fields + unsmoothed tendencies
    if (negative) emergency_smoothing();
    if (budget) book(mb.emergency, next_);
    // 7. density floor, then the boundary conditions again so that the stored state
    //    satisfies them (output, diagnostics)
    for (int f = 0; f < nf; ++f) std::swap(st_.fields[f], next_[f]);
    apply_density_floor();
    apply_bc();
    if (budget) book(mb.floor, st_.fields);
    st_.time = land ? t_stop : st_.time + dt_used;
    ++st_.steps;
    return dt_used;
  }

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

  // ------------------------------------------------------------------- pass A
  template <class T, int W>
  void node_a(const Column<D>& col, std::size_t k, Red<T>& red) {
    using std::abs;
    using std::sqrt;
    const std::size_t i = col.base + k;
    const T n = simd::load<T>(st_.fields[Fi::n].data() + i);
    const T t = simd::load<T>(st_.fields[Fi::T].data() + i);
    const LocalState<T> ls = closures_and_rates<Model>(n, t, prm_.model);
    const Closures<T>& cl = ls.cl;
    T du[D][D];  // du[a][b] = ∂_b u_a
    static_for<D>([&](auto a) {
      static_for<D>([&](auto b) {
        du[a][b] = d<T, W, b>(st_.fields[Fi::u0 + a].data(), col, k);
      });
    });
    T div = du[0][0];
    for (int a = 1; a < D; ++a) div = div + du[a][a];
    const T lam2 = cl.lambda - T(2.0 * inv_d) * cl.mu;
    const T two_mu = T(2.0) * cl.mu;
    T phi = T(0.0);
    for (int a = 0; a < D; ++a) {
      const T taa = two_mu * du[a][a] + lam2 * div;
      simd::store(tau_[a].data() + i, taa);
      phi = phi + taa * du[a][a];
    }
    for (int a = 0; a < D; ++a)
      for (int b = a + 1; b < D; ++b) {
        const T s = du[a][b] + du[b][a];
        const T tab = cl.mu * s;
        simd::store(tau_[sym<D>(a, b)].data() + i, tab);
        phi = phi + tab * s;
      }
    static_for<D>([&](auto a) {
      simd::store(q_[a].data() + i, -(cl.kappa * d<T, W, a>(st_.fields[Fi::T].data(), col, k)));
    });
    if (eps4_ > 0.0 || eps4v_ > 0.0 || eps2t_ > 0.0)
      simd::store(lam_.data() + i,
                  abs(simd::load<T>(st_.fields[Fi::uz].data() + i)) +
                      sqrt(ls.c2));
    if constexpr (D > 1) {
      if (eps4h_ > 0.0) {
        T umax = abs(simd::load<T>(st_.fields[Fi::u0].data() + i));
        for (int a = 1; a < vz; ++a)
          umax = simd::vmax(umax, abs(simd::load<T>(st_.fields[Fi::u0 + a].data() + i)));
        simd::store(lamh_.data() + i, umax + sqrt(ls.c2));
      }
    }
    if (compact_) {
      // coefficients of the vertical second-order terms, τ_az = c_a ∂_z u_a + r_a:
      // c_a = μ (a horizontal), c_z = 2μ + λ - 2μ/d; r_a collects the rest (cross terms)
      simd::store(kap_.data() + i, cl.kappa);
      static_for<D>([&](auto a) {
        const T c = a == vz ? two_mu + lam2 : cl.mu;
        simd::store(cz_[a].data() + i, c);
        if constexpr (D > 1)
          simd::store(rz_[a].data() + i,
                      simd::load<T>(tau_[sym<D>(a, vz)].data() + i) - c * du[a][vz]);
      });
    }
    simd::store(p_.data() + i, cl.p);
    simd::store(src_.data() + i, phi - cl.p * div - cl.gamma);
    // time-step reductions (n >= floor > 0 after every step)
    const T inv_n = T(1.0) / n;
    red.diff = simd::vmax(red.diff, simd::vmax(cl.kappa, simd::vmax(cl.lambda, cl.mu)) * inv_n);
    red.cool = simd::vmax(red.cool, ls.cool);
    T probe = n + t;
    for (int a = 0; a < D; ++a) {
      const T u = simd::load<T>(st_.fields[Fi::u0 + a].data() + i);
      red.umax = simd::vmax(red.umax, abs(u));
      probe = probe + u;
    }
    red.probe = red.probe + probe * T(0.0);  // NaN/inf anywhere -> NaN
  }

  template <class T>
  static void fold(Reductions& r, const Red<T>& x) {
    r.diff = std::max(r.diff, simd::Io<T>::reduce_max(x.diff));
    r.cool = std::max(r.cool, simd::Io<T>::reduce_max(x.cool));
    r.umax = std::max(r.umax, simd::Io<T>::reduce_max(x.umax));
    r.probe += simd::Io<T>::reduce_sum(x.probe);
  }

  /// Runs Kernel on every node of a column: wall nodes scalar, interior in batches.
  template <class F>
  void column_loop(F&& f) const {
    const int nz = grid_.nz();
    f(std::integral_constant<int, kBottom>{}, std::size_t{0}, std::false_type{});
    std::size_t k = 1;
    if constexpr (Simd) {
      for (; k + B::size <= static_cast<std::size_t>(nz - 1); k += B::size)
        f(std::integral_constant<int, kInterior>{}, k, std::true_type{});
    }
    for (; k < static_cast<std::size_t>(nz - 1); ++k)
      f(std::integral_constant<int, kInterior>{}, k, std::false_type{});
    f(std::integral_constant<int, kTop>{}, static_cast<std::size_t>(nz - 1), std::false_type{});
  }

  Reductions pass_a() {
    Reductions total;
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    [[maybe_unused]] const int nt = threads_ > 0 ? threads_ : 0;
    SHAKEN_HYDRO_PRAGMA(omp parallel if (nc > 1) num_threads(nt > 0 ? nt : omp_get_max_threads())) {
      Red<double> rs;
      Red<B> rb;
      SHAKEN_HYDRO_PRAGMA(omp for schedule(static))
      for (std::ptrdiff_t c = 0; c < nc; ++c) {
        const Column<D>& col = cols_[static_cast<std::size_t>(c)];
        column_loop([&](auto w, std::size_t k, auto vec) {
          if constexpr (decltype(vec)::value) node_a<B, decltype(w)::value>(col, k, rb);
          else node_a<double, decltype(w)::value>(col, k, rs);
        });
      }
      Reductions local;
      fold(local, rs);
      if constexpr (Simd) fold(local, rb);
      SHAKEN_HYDRO_PRAGMA(omp critical(shaken_hydro_reduce))
      total.combine(local);
    }
    return total;
  }

  // ------------------------------------------------------------------- pass B
  template <class T, int W>
  void node_b(const Column<D>& col, std::size_t k, double dt, double geff) {
    const std::size_t i = col.base + k;
    const T n = simd::load<T>(st_.fields[Fi::n].data() + i);
    const T t = simd::load<T>(st_.fields[Fi::T].data() + i);
    T u[D];
    for (int a = 0; a < D; ++a) u[a] = simd::load<T>(st_.fields[Fi::u0 + a].data() + i);
    // advection operator u·∇X and divergences
    T adv_n = T(0.0), adv_T = T(0.0), div = T(0.0), divq = T(0.0);
    T adv_u[D], divtau[D];
    for (int a = 0; a < D; ++a) adv_u[a] = divtau[a] = T(0.0);
    const bool compact = W == kInterior && compact_;
    static_for<D>([&](auto b) {
      adv_n = adv_n + u[b] * d<T, W, b>(st_.fields[Fi::n].data(), col, k);
      adv_T = adv_T + u[b] * d<T, W, b>(st_.fields[Fi::T].data(), col, k);
      div = div + d<T, W, b>(st_.fields[Fi::u0 + b].data(), col, k);
      if (b != vz || !compact) divq = divq + d<T, W, b>(q_[b].data(), col, k);
      static_for<D>([&](auto a) {
        adv_u[a] = adv_u[a] + u[b] * d<T, W, b>(st_.fields[Fi::u0 + a].data(), col, k);
        if (b != vz || !compact)
          divtau[a] = divtau[a] + d<T, W, b>(tau_[sym<D>(a, b)].data(), col, k);
      });
    });
    if constexpr (W == kInterior) {
      if (compact) {
        // ∂_z of the vertical fluxes from face values (k ± 1/2): F = c̄ ΔX/Δz + r̄
        const double hz = 2.0 * c2h_[vz];  // 1/Δz
        const T hh = T(0.5 * hz * hz), half_h = T(0.5 * hz);
        const auto flux_div = [&](const double* c, const double* x) {
          const T cm = simd::load<T>(c + i - 1), c0 = simd::load<T>(c + i),
                  cp = simd::load<T>(c + i + 1);
          const T xm = simd::load<T>(x + i - 1), x0 = simd::load<T>(x + i),
                  xp = simd::load<T>(x + i + 1);
          return hh * ((c0 + cp) * (xp - x0) - (cm + c0) * (x0 - xm));
        };
        divq = divq - flux_div(kap_.data(), st_.fields[Fi::T].data());
        static_for<D>([&](auto a) {
          T r = flux_div(cz_[a].data(), st_.fields[Fi::u0 + a].data());
          if constexpr (D > 1) {
            const double* rr = rz_[a].data();
            r = r + half_h * (simd::load<T>(rr + i + 1) - simd::load<T>(rr + i - 1));
          }
          divtau[a] = divtau[a] + r;
        });
      }
    }
    const T inv_n = T(1.0) / n;
    const T tdt = T(dt);
    simd::store(next_[Fi::n].data() + i, n - tdt * (adv_n + n * div));
    static_for<D>([&](auto a) {
      T r = (divtau[a] - d<T, W, a>(p_.data(), col, k)) * inv_n - adv_u[a];
      if constexpr (a == vz) r = r - T(geff);
      T un = u[a] + tdt * r;
      if constexpr (a == vz && W != kInterior) un = T(0.0);  // impenetrable walls
      simd::store(next_[Fi::u0 + a].data() + i, un);
    });
    const T src = simd::load<T>(src_.data() + i);
    simd::store(next_[Fi::T].data() + i,
                t + tdt * ((src - divq) * inv_n * T(1.0 / cv_) - adv_T));
  }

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

  /// The tendencies and the Euler update, column by column; the density dissipation of a
  /// column follows its update while the column is in cache. `parts` selects the node
  /// update and the dissipations (all, except for the momentum budget).
  void pass_b(double dt, double geff, unsigned parts) {
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    [[maybe_unused]] const int nt = threads_;
    SHAKEN_HYDRO_PRAGMA(omp parallel for schedule(static) if (nc > 1) num_threads(nt > 0 ? nt : omp_get_max_threads()))
    for (std::ptrdiff_t c = 0; c < nc; ++c) {
      const Column<D>& col = cols_[static_cast<std::size_t>(c)];
      if (parts & kNodes)
        column_loop([&](auto w, std::size_t k, auto vec) {
          if constexpr (decltype(vec)::value) node_b<B, decltype(w)::value>(col, k, dt, geff);
          else node_b<double, decltype(w)::value>(col, k, dt, geff);
        });
      if ((parts & kDensityDissipation) && eps4_ > 0.0) density_dissipation(col.base, dt);
      if (!(parts & kOtherDissipation)) continue;
      if (eps4v_ > 0.0)
        for (int f = Fi::u0; f < Fi::T; ++f) vertical_dissipation(f, col.base, dt, eps4v_);
      if (eps4v_ > 0.0 || eps2t_ > 0.0)
        vertical_dissipation(Fi::T, col.base, dt, eps4v_, false, eps2t_);
      if constexpr (D > 1)
        if (eps4h_ > 0.0) horizontal_density_dissipation(col, dt);
    }
  }

  /// Fourth-difference dissipation of n along the horizontal axes
  /// (ReferenceControls::horizontal_density_dissipation), added to the column's Euler
  /// update: n_c -= Δt ε₄/Δx_a [d_{c+1/2} - d_{c-1/2}] at every height, with the face flux
  /// d_{c+1/2} = λ̄ ((n_{c+2} - n_{c-1}) - 3 (n_{c+1} - n_c)), λ̄ the mean of λ_h on the
  /// face's two columns. Each face's flux is computed by the same expression from the same
  /// four columns by both of its columns, so the sum of n over every horizontal level (and
  /// the mass) is conserved to round-off; the grouping makes d exactly 0 for a laterally
  /// uniform field. Only old-state values are read and only this column's update written,
  /// so columns can run on any thread. Mode k: decay rate 16 ε₄ λ sin⁴(kΔx/2)/Δx.
  void horizontal_density_dissipation(const Column<D>& col, double dt) {
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    const double* n = st_.fields[Fi::n].data();
    const double* l = lamh_.data();
    double* o = next_[Fi::n].data() + col.base;
    for (int a = 0; a < vz; ++a) {
      const double c = dt * eps4h_ / grid_.spacing[a];
      const double *xm2 = n + col.minus2[a], *xm = n + col.minus[a], *x0 = n + col.base,
                   *xp = n + col.plus[a], *xp2 = n + col.plus2[a];
      const double *lm = l + col.minus[a], *l0 = l + col.base, *lp = l + col.plus[a];
      for (std::size_t k = 0; k < nz; ++k) {
        const double fp = 0.5 * (l0[k] + lp[k]) * ((xp2[k] - xm[k]) - 3.0 * (xp[k] - x0[k]));
        const double fm = 0.5 * (lm[k] + l0[k]) * ((xp[k] - xm2[k]) - 3.0 * (x0[k] - xm[k]));
        o[k] -= c * (fp - fm);
      }
    }
  }

  /// Fourth-difference dissipation of n along z (ReferenceControls::density_dissipation) in
  /// the column at `base`, added to its Euler update. Face fluxes d_{k+1/2} for
  /// k = 1 ... nz-3, and with ReferenceControls::density_dissipation_at_walls (the
  /// default) also the faces next to the walls (vertical_dissipation's ghost closure);
  /// either way the trapezoid mass is conserved exactly. 2Δz mode: decay rate 16 ε₄ λ/Δz;
  /// stable for Δt <= Δz/(8 ε₄ λ).
  void density_dissipation(std::size_t base, double dt) {
    vertical_dissipation(Fi::n, base, dt, eps4_, eps4_walls_);
  }

  /// The fourth-difference dissipation along z of field fi (coefficient eps) in the column
  /// at `base`, added to its Euler update; with `walls`, also through the faces next to the
  /// walls (the ghost closure below). With kappa2 > 0, the Jameson–Schmidt–Turkel switched
  /// form instead (ReferenceControls::temperature_sensor_dissipation): face flux
  /// λ̄ [ε₄ (X_{k+2} − 3X_{k+1} + 3X_k − X_{k−1}) − ε₂ (X_{k+1} − X_k)], ε₂ = κ₂ max(s_k,
  /// s_{k+1}), s_k = |X_{k+1} − 2X_k + X_{k−1}|/(X_{k+1} + 2X_k + X_{k−1}) (≈ 1 on a 2Δz
  /// ripple or a jump of a positive field, O(Δz²) where it is smooth), ε₄ = max(0, eps − ε₂):
  /// monotone where the sensor fires, the fourth difference elsewhere.
  void vertical_dissipation(int fi, std::size_t base, double dt, double eps, bool walls = false,
                            double kappa2 = 0.0) {
    const int nz = grid_.nz();
    const double* x = st_.fields[fi].data() + base;
    const double* l = lam_.data() + base;
    double* f = tmp1_.data() + base;  // f[k]: face k + 1/2
    f[0] = 0.0;
    f[nz - 2] = 0.0;
    double* o = next_[fi].data() + base;
    if (kappa2 > 0.0) {
      // The sensor s_k of nodes 1 ... nz-2, once per node, into f[k]; then each face flux
      // overwrites f[k] after reading s_k = f[k] and s_{k+1} = f[k+1] (not yet overwritten).
      // 2X_k is exact, so the sensor has the same value batched or scalar, fused or not.
      int k = 1;
      if constexpr (Simd) {
        for (; k + static_cast<int>(B::size) <= nz - 1; k += static_cast<int>(B::size)) {
          const B xm = B::load_unaligned(x + k - 1), x0 = B::load_unaligned(x + k),
                  xp = B::load_unaligned(x + k + 1);
          const B den = xp + B(2.0) * x0 + xm, num = xsimd::abs(xp - B(2.0) * x0 + xm);
          xsimd::select(den > B(0.0), num / den, B(0.0)).store_unaligned(f + k);
        }
      }
      for (; k < nz - 1; ++k) {
        const double den = x[k + 1] + 2.0 * x[k] + x[k - 1];
        f[k] = den > 0.0 ? std::abs(x[k + 1] - 2.0 * x[k] + x[k - 1]) / den : 0.0;
      }
      for (k = 1; k < nz - 2; ++k) {
        const double e2 = kappa2 * std::max(f[k], f[k + 1]);
        const double e4 = std::max(0.0, eps - e2);
        f[k] = 0.5 * (l[k] + l[k + 1]) *
               (e4 * (x[k + 2] - 3.0 * x[k + 1] + 3.0 * x[k] - x[k - 1]) - e2 * (x[k + 1] - x[k]));
      }
      f[nz - 2] = 0.0;
      const double c = dt / grid_.dz();
      for (k = 1; k < nz - 1; ++k) o[k] -= c * (f[k] - f[k - 1]);
      return;
    }
    const double c = dt * eps / grid_.dz();
    for (int k = 1; k < nz - 2; ++k)
      f[k] = 0.5 * (l[k] + l[k + 1]) * (x[k + 2] - 3.0 * x[k + 1] + 3.0 * x[k] - x[k - 1]);
    if (walls) {
      // Ghost x_{-1} = x_1 - 2Δz x'_0 with the wall slope from the even nodes alone,
      // x'_0 = (-3x_0 + 4x_2 - x_4)/(4Δz): the odd-even mode looks constant to it, so for
      // that mode the face flux is the interior one (8 per unit amplitude), while it is
      // O(Δz³) for a smooth profile (zero for quadratics), as in the interior. (A plain
      // mirror ghost, x_{-1} = x_1, gives 2Δz |x'_0| for a sloped profile such as the
      // hydrostatic one: a wall-node rate -4 ε₄ λ x'_0/x_0 that does not vanish with Δz.)
      // Mirrored at the ceiling (nz >= 5 is guaranteed by Solver::validate). The wall
      // node's control volume is half a cell and the wall face carries no flux, so the
      // wall node changes by 2c f.
      const int t = nz - 2;
      f[0] = 0.5 * (l[0] + l[1]) * (3.0 * x[2] - 4.0 * x[1] + 1.5 * x[0] - 0.5 * x[4]);
      f[t] = -0.5 * (l[t] + l[t + 1]) * (3.0 * x[t - 1] - 4.0 * x[t] + 1.5 * x[t + 1] - 0.5 * x[t - 3]);
      o[0] -= 2.0 * c * f[0];
      o[nz - 1] += 2.0 * c * f[t];
    }
    for (int k = 1; k < nz - 1; ++k) o[k] -= c * (f[k] - f[k - 1]);
  }

  // ------------------------------------------------------------ stabilisation
  int nthreads() const {
#if defined(_OPENMP)
    return threads_ > 0 ? threads_ : omp_get_max_threads();
#else
    return 1;
#endif
  }

  /// exp(c x) over an array (xsimd).
  static void exp_scaled(const double* x, double c, double* out, std::size_t N) {
    std::size_t i = 0;
    for (; i + B::size <= N; i += B::size)
      xsimd::exp(B(c) * B::load_unaligned(x + i)).store_unaligned(out + i);
    for (; i < N; ++i) out[i] = std::exp(c * x[i]);
  }

  /// §4.4 low-density smoothing of u and T: X <- X + s (X̄ - X), s = exp(-rate n), X̄ the
  /// separable three-point filter along z, y and x (periodic; filter_column); u by default
  /// in momentum-conserving flux form instead (smooth_u_flux_form). One parallel
  /// region; every `omp for` and `omp single` ends in a barrier, so each stage sees the
  /// previous one complete.
  void smooth_low_density() {
    const int nz = grid_.nz();
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    const std::size_t N = grid_.size();
    constexpr std::size_t block = 64 * B::size;  // keeps exp_scaled's batch boundaries global
    const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>((N + block - 1) / block);
    constexpr double third = 1.0 / 3.0;
    const double* s = s_.data();
    const bool conservative = prm_.reference.momentum_conserving_smoothing;
    [[maybe_unused]] const int nt = nthreads();
    SHAKEN_HYDRO_PRAGMA(omp parallel num_threads(nt) if (nc > 1)) {
      SHAKEN_HYDRO_PRAGMA(omp for schedule(static))
      for (std::ptrdiff_t j = 0; j < nb; ++j) {
        const std::size_t b = static_cast<std::size_t>(j) * block;
        const std::size_t m = std::min(block, N - b);
        const double* n = st_.fields[Fi::n].data() + b;
        exp_scaled(n, -prm_.reference.smoothing_rate, s_.data() + b, m);
        if (conservative)  // the flux form's a_i = n_i s_i / 3
          for (std::size_t i = 0; i < m; ++i) a_[b + i] = third * n[i] * s[b + i];
      }
      std::vector<double> h(static_cast<std::size_t>(nz)), bar(static_cast<std::size_t>(nz));
      if (conservative) smooth_u_flux_form(h.data());  // u; h as the kernels' scratch
      // The blended fields (T, and u in [RC]'s form): X̄ column by column (filter_column
      // reads only X), blended into tmp1_, and the arrays swapped. T < 0 counted per column
      // on the way (for clip_temperature, which then reads only columns with hits).
      for (int f = conservative ? Fi::T : Fi::u0; f <= Fi::T; ++f) {
        const double* x = st_.fields[f].data();
        double* o = tmp1_.data();
        SHAKEN_HYDRO_PRAGMA(omp for schedule(static))
        for (std::ptrdiff_t c = 0; c < nc; ++c) {
          const std::size_t cc = static_cast<std::size_t>(c), b = cols_[cc].base;
          filter_column(cols_, cc, nz, x, third, third, third, h.data(), bar.data());
          std::uint32_t neg = 0;
          for (int k = 0; k < nz; ++k) {
            const double y = x[b + k] + s[b + k] * (bar[k] - x[b + k]);
            o[b + k] = y;
            neg += y < 0.0 ? 1u : 0u;
          }
          if (f == Fi::T) negative_[cc] = neg;
        }
        SHAKEN_HYDRO_PRAGMA(omp single)
        std::swap(st_.fields[f], tmp1_);
      }
    }
  }

  /// The momentum-conserving low-density smoothing of u (ReferenceControls::
  /// momentum_conserving_smoothing; kernels and formula in detail/smoothing.hpp), each
  /// component along x, y, z in turn. The components are independent, so one sweep takes
  /// all of them: along each horizontal axis from the fields into su_ (swapped back), the
  /// last horizontal axis and z in the same column loop; along z in place. A node whose
  /// neighbours are denser is smoothed exactly as by [RC]'s blend u + s (ū − u) (weight
  /// s_i/3 per face), and the denser neighbours take up the momentum it gives away (weight
  /// a_thin/n_dense, small); on a uniform n it is [RC]'s blend. A face's weight is at most
  /// n_i/3 for either of its nodes, so node i's weights sum to at most 2/3: each stage is a
  /// convex average (no new extrema). Along z the faces next to the walls carry u_z's
  /// exchange with the wall node (u_z = 0 there; without it, and with min(a_i, a_{i+1}) as
  /// the face weight, a thin node between the plate's dense gas and the layer is left
  /// undamped and its u_z grows into the odd-even fault of docs/hydro.md, S = 50, Γ = 2.84
  /// at f t = 1.05), and nothing for the tangential components (free slip); the wall nodes
  /// are left to the boundary conditions. Called inside the parallel region of
  /// smooth_low_density (orphaned `omp for`); F is nz values of the thread's scratch.
  void smooth_u_flux_form(double* F) {
    const int nz = grid_.nz();
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    const double* n = st_.fields[Fi::n].data();
    const double* a = a_.data();
    const auto along_z = [&](std::size_t c, int f, double* x) {
      const double w = smooth_faces_along<Simd, Arch>(nz, n + cols_[c].base, a + cols_[c].base,
                                                      x, f == vz, F);
      if (f == vz) to_walls_[c] = w;
    };
    if constexpr (D == 1) {
      for (int f = 0; f < D; ++f) along_z(0, f, st_.fields[Fi::u0 + f].data());
    } else {
      for (int axis = 0; axis < D - 1; ++axis) {
        SHAKEN_HYDRO_PRAGMA(omp for schedule(static))
        for (std::ptrdiff_t c = 0; c < nc; ++c) {
          const std::size_t cc = static_cast<std::size_t>(c);
          const Column<D>& col = cols_[cc];
          const std::size_t b = col.base, bp = col.plus[axis], bm = col.minus[axis];
          std::array<const double*, D> x0, xp, xm;
          std::array<double*, D> o;
          for (int f = 0; f < D; ++f) {
            const double* x = st_.fields[Fi::u0 + f].data();
            x0[f] = x + b;
            xp[f] = x + bp;
            xm[f] = x + bm;
            o[f] = su_[f].data() + b;
          }
          smooth_faces_across<D, Simd, Arch>(nz, n + b, n + bp, n + bm, a + b, a + bp, a + bm,
                                             x0, xp, xm, o);
          if (axis == D - 2)
            for (int f = 0; f < D; ++f) along_z(cc, f, o[f]);
        }
        SHAKEN_HYDRO_PRAGMA(omp single)
        for (int f = 0; f < D; ++f) std::swap(st_.fields[Fi::u0 + f], su_[f]);
      }
    }
  }

  /// Sets every x[i] < bound to `value` (columns in parallel); returns the number of
  /// cells reset and the lowest such index (size() if none).
  std::pair<std::uint64_t, std::size_t> clamp_below(double* x, double bound, double value) const {
    const std::size_t N = grid_.size();
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    std::uint64_t hits = 0;
    std::size_t first = N;
    [[maybe_unused]] const int nt = nthreads();
    SHAKEN_HYDRO_PRAGMA(omp parallel for num_threads(nt) if (nc > 1) schedule(static) reduction(+ : hits) reduction(min : first))
    for (std::ptrdiff_t c = 0; c < nc; ++c) {
      const std::size_t b = cols_[static_cast<std::size_t>(c)].base;
      // a branch-free count first (it vectorises; most columns of most steps have no hit),
      // the reset only in a column that has hits
      std::uint64_t h = 0;
      for (std::size_t i = b; i < b + nz; ++i) h += x[i] < bound ? 1u : 0u;
      if (h == 0) continue;
      hits += h;
      for (std::size_t i = b; i < b + nz; ++i)
        if (x[i] < bound) {
          first = std::min(first, i);
          x[i] = value;
        }
    }
    return {hits, first};
  }

  /// T < 0 set to the clip value; `counted`: the smoothing has counted the T < 0 nodes of
  /// each column (negative_), so only columns with hits are read (the same result).
  bool clip_temperature(bool counted) {
    double* T = st_.fields[Fi::T].data();
    const double clip = prm_.reference.temperature_clip;
    std::uint64_t hits = 0;
    std::size_t first = grid_.size();
    if (counted) {
      const std::size_t nz = static_cast<std::size_t>(grid_.nz());
      for (std::size_t c = 0; c < cols_.size(); ++c) {
        if (negative_[c] == 0) continue;
        hits += negative_[c];
        for (std::size_t i = cols_[c].base; i < cols_[c].base + nz; ++i)
          if (T[i] < 0.0) {
            first = std::min(first, i);
            T[i] = clip;
          }
      }
    } else {
      std::tie(hits, first) = clamp_below(T, 0.0, clip);
    }
    if (hits == 0) return false;
    if (diag_.negative_T.count == 0) {
      diag_.negative_T.first_time = st_.time;
      diag_.negative_T.first_cell = first;
    }
    ++diag_.negative_T.count;
    return true;
  }

  /// Mean over columns of the trapezoid integral in z. Per-column sums in parallel, then
  /// added in column order, so the result does not depend on the thread count.
  double column_integral(const double* x) const {
    const int nz = grid_.nz();
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    std::vector<double> per_column(cols_.size());
    double* sums = per_column.data();
    [[maybe_unused]] const int nt = nthreads();
    SHAKEN_HYDRO_PRAGMA(omp parallel for num_threads(nt) if (nc > 1) schedule(static))
    for (std::ptrdiff_t c = 0; c < nc; ++c) {
      const double* xc = x + cols_[static_cast<std::size_t>(c)].base;
      double s = 0.5 * (xc[0] + xc[nz - 1]);
      for (int k = 1; k < nz - 1; ++k) s += xc[k];
      sums[c] = s;
    }
    return mean_of_columns(sums);
  }
  /// dz × the mean of per-column sums, added in column order.
  double mean_of_columns(const double* sums) const {
    double total = 0.0;
    for (std::size_t c = 0; c < cols_.size(); ++c) total += sums[c];
    return total * grid_.dz() / static_cast<double>(cols_.size());
  }

  /// Adds f w to n, with w = n exp(-100 (n - n_half)^2) (largest in the layer), so that the
  /// column mass is the target again. One sweep computes w and, from the column just
  /// written (in L1), the column integrals of n and w — in the order of column_integral,
  /// so the result is that of the separate integrals bit for bit; a second adds f w.
  void renormalise_mass(bool initial) {
    double* n = st_.fields[Fi::n].data();
    double nhalf = 0.5;
    if constexpr (requires { Model::nu_max; Model::volume; })
      nhalf = 0.5 * Model::nu_max / Model::volume;  // ν ≈ ν_max/2 (0.6207 for spheres)
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(cols_.size());
    [[maybe_unused]] const int nt = nthreads();
    double* w = tmp1_.data();
    std::vector<double> sums(2 * cols_.size());
    double* sn = sums.data();
    double* sw = sn + cols_.size();
    SHAKEN_HYDRO_PRAGMA(omp parallel for num_threads(nt) if (nc > 1) schedule(static))
    for (std::ptrdiff_t c = 0; c < nc; ++c) {
      const std::size_t b = cols_[static_cast<std::size_t>(c)].base;
      std::size_t k = 0;
      for (; k + B::size <= nz; k += B::size) {
        const B nn = B::load_unaligned(n + b + k), x = nn - B(nhalf);
        (nn * xsimd::exp(B(-100.0) * x * x)).store_unaligned(w + b + k);
      }
      for (; k < nz; ++k) {
        const double x = n[b + k] - nhalf;
        w[b + k] = n[b + k] * std::exp(-100.0 * x * x);
      }
      const double *ncol = n + b, *wcol = w + b;
      double a = 0.5 * (ncol[0] + ncol[nz - 1]), e = 0.5 * (wcol[0] + wcol[nz - 1]);
      for (std::size_t q = 1; q + 1 < nz; ++q) {
        a += ncol[q];
        e += wcol[q];
      }
      sn[c] = a;
      sw[c] = e;
    }
    const double m = mean_of_columns(sn);
    const double target = st_.mass_target;
    if (!initial && !(m > 0.5 * target && m < 2.0 * target)) {
      fault("column mass " + std::to_string(m) + " left [M/2, 2M] (M = " +
            std::to_string(target) + ")");
    }
    const double deficit = target - m;
    diag_.last_mass_correction = deficit;
    if (!initial)
      diag_.max_abs_mass_correction = std::max(diag_.max_abs_mass_correction, std::abs(deficit));
    const double W = mean_of_columns(sw);
    if (!(W > 0.0)) return;
    const double f = deficit / W;
    SHAKEN_HYDRO_PRAGMA(omp parallel for num_threads(nt) if (nc > 1) schedule(static))
    for (std::ptrdiff_t c = 0; c < nc; ++c) {
      const std::size_t b = cols_[static_cast<std::size_t>(c)].base;
      for (std::size_t i = b; i < b + nz; ++i) n[i] += f * w[i];
    }
  }

  void apply_bc() {
    const int nz = grid_.nz();
    for (const auto& c : cols_) {
      double* uz = st_.fields[Fi::uz].data() + c.base;
      uz[0] = 0.0;
      uz[nz - 1] = 0.0;
      for (int f = Fi::u0; f < Fi::uz; ++f) {  // free slip
        double* x = st_.fields[f].data() + c.base;
        x[0] = (4.0 * x[1] - x[2]) / 3.0;
        x[nz - 1] = (4.0 * x[nz - 2] - x[nz - 3]) / 3.0;
      }
      double* t = st_.fields[Fi::T].data() + c.base;  // adiabatic
      t[0] = std::max(0.0, (4.0 * t[1] - t[2]) / 3.0);
      t[nz - 1] = std::max(0.0, (4.0 * t[nz - 2] - t[nz - 3]) / 3.0);
    }
  }

  void emergency_smoothing() {
    const int nz = grid_.nz();
    std::vector<double> h(static_cast<std::size_t>(nz)), bar(static_cast<std::size_t>(nz));
    for (int f = 0; f < nf; ++f) {
      const double* x = st_.fields[f].data();  // the old fields (before the update)
      double* y = next_[f].data();
      for (std::size_t c = 0; c < cols_.size(); ++c) {
        const std::size_t b = cols_[c].base;
        filter_column(cols_, c, nz, x, 0.01 / 1.02, 0.25, 0.25, h.data(), bar.data());
        for (int k = 0; k < nz; ++k) y[b + k] += bar[k] - x[b + k];
      }
    }
  }

  void apply_density_floor() {
    const double fl = prm_.reference.density_floor;
    const auto [hits, first] = clamp_below(st_.fields[Fi::n].data(), fl, fl);
    if (hits) {
      if (diag_.density_floor.count == 0) {
        diag_.density_floor.first_time = st_.time;
        diag_.density_floor.first_cell = first;
      }
      diag_.density_floor.count += hits;
    }
  }

  template <int W>
  double node_stress(const Column<D>& col, std::size_t k) const {
    const std::size_t i = col.base + k;
    const auto cl = Model::closures(st_.fields[Fi::n][i], st_.fields[Fi::T][i], prm_.model);
    double du[D][D];
    static_for<D>([&](auto a) {
      static_for<D>([&](auto b) {
        du[a][b] = d<double, W, b>(st_.fields[Fi::u0 + a].data(), col, k);
      });
    });
    double div = 0.0;
    for (int a = 0; a < D; ++a) div += du[a][a];
    const double tzz = 2.0 * cl.mu * du[vz][vz] + (cl.lambda - 2.0 * inv_d * cl.mu) * div;
    return cl.p - tzz;
  }

  /// Returns dt (Π_zz(plate) - Π_zz(ceiling)).
  double accumulate_stress(double dt) {
    // Π_zz = p - τ_zz at the wall nodes, from pass A's arrays (state at the step start)
    const std::size_t top = static_cast<std::size_t>(grid_.nz() - 1);
    double pl = 0.0, ce = 0.0;
    for (const auto& c : cols_) {
      pl += p_[c.base] - tau_[vz][c.base];
      ce += p_[c.base + top] - tau_[vz][c.base + top];
    }
    const double nc = static_cast<double>(cols_.size());
    st_.plate_stress_integral += dt * pl / nc;
    st_.ceiling_stress_integral += dt * ce / nc;
    st_.stress_time += dt;
    return dt * (pl - ce) / nc;
  }

  void check_finite(const Reductions& r) {
    if (std::isfinite(r.probe) && std::isfinite(r.diff)) return;
    for (int f = 0; f < nf; ++f)
      for (std::size_t i = 0; i < grid_.size(); ++i)
        if (!std::isfinite(st_.fields[f][i])) {
          ++diag_.non_finite.count;
          diag_.non_finite.first_time = st_.time;
          diag_.non_finite.first_cell = i;
          diag_.non_finite_field = f;
          static const char* names[] = {"n", "u0", "u1", "u2", "T"};
          const char* nm = f == Fi::n ? "n" : (f == Fi::T ? "T" : names[f]);
          fault(std::string("non-finite ") + nm + " at cell " + std::to_string(i) + " (z = " +
                std::to_string(grid_.z(static_cast<int>(i % grid_.nz()))) + ") at t = " +
                std::to_string(st_.time) + ", step " + std::to_string(st_.steps));
          return;
        }
  }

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
  std::array<Array, D> su_;  // the flux-form smoothing's horizontal passes (D > 1)
  std::vector<double> to_walls_;  // per column: n u_z the smoothing gave the walls (Σ over nodes)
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
  int threads_ = 0;
};

}  // namespace detail

namespace scheme {
/// The reference scheme (R) of physics.md §4.2-§4.5. `Simd = false` selects the scalar
/// path (same kernels on double), for cross-checks and benchmarks.
template <bool Simd = true>
struct ReferenceT {
  template <class Stepper>
  static constexpr bool supports = std::is_same_v<Stepper, step::AdaptiveEuler>;
  template <int D, class Model, class Stepper>
  using Engine = detail::ReferenceEngine<D, Model, Simd>;
};
using Reference = ReferenceT<true>;
using ReferenceScalar = ReferenceT<false>;
}  // namespace scheme

}  // namespace shaken::hydro
