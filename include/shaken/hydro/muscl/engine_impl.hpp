#pragma once
// Member functions of muscl::MusclEngine (muscl/engine.hpp), physics.md §4.8.

#include <tuple>

#include "shaken/hydro/muscl/engine.hpp"

namespace shaken::hydro::muscl {

#define SHAKEN_MUSCL_TEMPLATE                                                               \
  template <int D, class Model, SchemeStepper Stepper, simd::Lanes Width, class Policies>
#define SHAKEN_MUSCL MusclEngine<D, Model, Stepper, Width, Policies>

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::init(const P& prm, const Grid<D>& g) {
  if (g.nz() < 3)  // the wall faces read three cells (fill_wall_buffers; Solver asks for 5)
    throw InvalidParameter("nz", std::to_string(g.nz()), ">= 3 cells per column (scheme M)");
  prm_ = prm;
  grid_ = g;
  cols_ = make_columns(g);
  const std::size_t N = g.size();
  for (auto& f : st_.fields) f.assign(N, 0.0);
  for (auto& f : u0_) f.assign(N, 0.0);
  for (auto& f : rhs_) f.assign(N, 0.0);
  team_ = Team(prm.threads);
  const auto nt = static_cast<std::size_t>(team_.size());
  const auto nz = static_cast<std::size_t>(g.nz());
  if constexpr (imex) {
    for (auto* rates : {&erate_, &irate_})
      for (auto& stage : *rates)
        for (auto& f : stage) f.assign(N, 0.0);
    implicit_.resize(nt);
    for (auto& s : implicit_) s.resize(nz);
  }
  cf_.assign(N);
  cv_ = Model::cv(prm.model);
  scratch_.resize(nt);
  for (auto& w : scratch_) w.assign(nz);
  walls_.assign(2 * cols_.size(), 0.0);
  floor_cols_.assign(2 * cols_.size(), 0.0);
  choose_policies();
  decompose(std::make_shared<Alone>(horizontal_counts(g), g.nz()));
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::renormalise() {
  auto& U = st_.fields;
  const double deficit = st_.mass_target - column_mass();
  const double nhalf = kernels::renormalisation_centre<Model>();
  const std::size_t N = grid_.size();
  std::vector<double> w(N);
  double W = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    w[i] = kernels::renormalisation_weight(U[Fi::n][i], nhalf);
    W += w[i];
  }
  W *= grid_.dz() / static_cast<double>(cols_.size());
  if (!(W > 0.0)) return;
  for (std::size_t i = 0; i < N; ++i) {
    const double n = U[Fi::n][i];
    const double r = (n + deficit * w[i] / W) / n;
    for (int f = 0; f < nf; ++f) U[f][i] *= r;
  }
}

SHAKEN_MUSCL_TEMPLATE
typename SHAKEN_MUSCL::StepStart SHAKEN_MUSCL::begin_step(double t_stop) {
  auto& U = st_.fields;
  primitives(U);
  const double dt_stable = stable_dt();
  st_.dt = dt_stable;
  StepStart s{dt_stable, false, st_.time};
  if (s.dt >= t_stop - st_.time) {
    s.dt = t_stop - st_.time;
    s.land = true;
  }
  diag_.step_limits.record(s.land ? StepLimit::landing
                                  : smallest_limit(diag_.dt_advective, diag_.dt_diffusive,
                                                   diag_.dt_cooling, prm_.muscl.dt_max));
  for (int f = 0; f < nf; ++f) for_my_cells([&](std::size_t i) { u0_[f][i] = U[f][i]; });
  return s;
}

SHAKEN_MUSCL_TEMPLATE
double SHAKEN_MUSCL::end_step(const StepStart& s, double t_stop, const WallStress& acc) {
  if (prm_.muscl.smoothing) smooth_low_density();
  st_.plate_stress_integral += s.dt * acc.plate;
  st_.ceiling_stress_integral += s.dt * acc.ceiling;
  st_.stress_time += s.dt;
  st_.time = s.land ? t_stop : st_.time + s.dt;
  ++st_.steps;
  check_finite();
  return s.dt;
}

SHAKEN_MUSCL_TEMPLATE
template <class Gravity>
double SHAKEN_MUSCL::step_explicit(double t_stop, const Gravity& gravity)
  requires(!imex)
{
  auto& U = st_.fields;
  const StepStart start = begin_step(t_stop);
  const double dt = start.dt, t = start.t;
  WallStress acc;
  for (int s = 0; s < stages; ++s) {
    // the stepper's stage s: U <- a U⁰ + (1 - a)(U + Δt L(U, t + c Δt))
    const step::Stage& stage = Stepper::table[static_cast<std::size_t>(s)];
    const double ts = stage.c == 0.0 ? t : t + stage.c * dt, a = stage.a, b = 1.0 - a;
    if (s > 0) primitives(U);
    evaluate_rhs(gravity(ts));
    acc.plate += stage.w * wall_now_.plate;
    acc.ceiling += stage.w * wall_now_.ceiling;
    const std::size_t nz = static_cast<std::size_t>(grid_.nz());
    for_columns(mine_, [&](int, std::size_t c) {
      const std::size_t o = cols_[c].base;
      for (int f = 0; f < nf; ++f) {
        double* x = U[f].data() + o;
        const double* x0 = u0_[f].data() + o;
        const double* r = rhs_[f].data() + o;
        for (std::size_t i = 0; i < nz; ++i) x[i] = a * x0[i] + b * (x[i] + dt * r[i]);
      }
    });
    apply_floors();
  }
  return end_step(start, t_stop, acc);
}

/// n (floored), u, T (floored), the transport coefficients, γ and c_s at cell(s) i.
SHAKEN_MUSCL_TEMPLATE
template <class T>
void SHAKEN_MUSCL::cell_primitives(const std::array<Array, nf>& U, std::size_t i) {
  using std::sqrt;
  const double nfl = prm_.muscl.density_floor, tfl = prm_.muscl.temperature_floor;
  const T n = simd::vmax(simd::load<T>(U[Fi::n].data() + i), T(nfl));
  T k = T(0.0);
  for (int a = 0; a < D; ++a) {
    const T u = simd::load<T>(U[Fi::u0 + a].data() + i) / n;
    simd::store(cf_.u[a].data() + i, u);
    k = k + u * u;
  }
  simd::store(cf_.n.data() + i, n);
  const T t = simd::vmax((simd::load<T>(U[Fi::T].data() + i) / n - T(0.5) * k) / T(cv_), T(tfl));
  simd::store(cf_.T.data() + i, t);
  T c2;
  Closures<T> cl;
  if constexpr (requires { Model::template closures_and_rates<T>(n, t, prm_.model); }) {
    const auto ls = Model::template closures_and_rates<T>(n, t, prm_.model);
    cl = ls.cl;
    c2 = ls.c2;
  } else {
    cl = Model::template closures<T>(n, t, prm_.model);
    c2 = Model::template sound_speed2<T>(n, t, prm_.model);
  }
  simd::store(cf_.mu.data() + i, cl.mu);
  simd::store(cf_.lam.data() + i, cl.lambda);
  simd::store(cf_.kap.data() + i, cl.kappa);
  simd::store(cf_.gam.data() + i, cl.gamma);
  simd::store(cf_.c.data() + i, sqrt(c2));
}

SHAKEN_MUSCL_TEMPLATE
double SHAKEN_MUSCL::stable_dt() {
  const auto& mc = prm_.muscl;
  // the three rates' maxima over this process's cells, on batches of cells, per thread
  // (maxima are exact in any order; a NaN rate is passed over, as the check after the
  // step finds it)
  std::vector<std::array<double, 3>> part(static_cast<std::size_t>(team_.size()), {0.0, 0.0, 0.0});
  const auto nz = static_cast<std::size_t>(grid_.nz());
  for_columns(mine_, [&](int t, std::size_t col) {
    B adv_b(0.0), diff_b(0.0), cool_b(0.0);
    auto& r = part[static_cast<std::size_t>(t)];
    const std::size_t b0 = cols_[col].base;
    simd::for_batches<Width>(b0, b0 + nz, [&](std::size_t i, auto x) {
      using T = decltype(x);
      using std::abs;  // (xsimd::abs by argument-dependent lookup)
      const T c = simd::load<T>(cf_.c.data() + i);
      T s(0.0);
      for (int a = 0; a < D; ++a) s = s + (abs(simd::load<T>(cf_.u[a].data() + i)) + c) / T(grid_.spacing[a]);
      T dr(0.0), cr(0.0);
      if constexpr (Model::has_transport) {
        const T n = simd::load<T>(cf_.n.data() + i);
        const T kap = simd::load<T>(cf_.kap.data() + i), mu = simd::load<T>(cf_.mu.data() + i);
        dr = simd::vmax(kap / T(cv_), T(2.0) * mu + simd::load<T>(cf_.lam.data() + i)) / n;
        cr = simd::load<T>(cf_.gam.data() + i) / (T(cv_) * n * simd::load<T>(cf_.T.data() + i));
      }
      if constexpr (std::is_same_v<T, B>) {
        adv_b = simd::vmax(s, adv_b);
        diff_b = simd::vmax(dr, diff_b);
        cool_b = simd::vmax(cr, cool_b);
      } else {
        r[0] = simd::vmax(s, r[0]);
        r[1] = simd::vmax(dr, r[1]);
        r[2] = simd::vmax(cr, r[2]);
      }
    });
    r[0] = std::max(r[0], simd::Io<B>::reduce_max(adv_b));
    r[1] = std::max(r[1], simd::Io<B>::reduce_max(diff_b));
    r[2] = std::max(r[2], simd::Io<B>::reduce_max(cool_b));
  });
  double adv = 0.0, diff = 0.0, cool = 0.0;
  for (const auto& r : part) {
    adv = std::max(adv, r[0]);
    diff = std::max(diff, r[1]);
    cool = std::max(cool, r[2]);
  }
  std::array<double, 3> rates{adv, diff, cool};  // exact in any order
  comm_->max(rates);
  std::tie(adv, diff, cool) = std::tuple{rates[0], rates[1], rates[2]};
  // IMEX: the vertical diffusion is implicit, so only the horizontal axes limit (none in 1-D)
  constexpr int explicit_axes = imex ? D - 1 : D;
  double dtD = std::numeric_limits<double>::infinity();
  if constexpr (explicit_axes > 0) {
    const double hmin =
        *std::min_element(grid_.spacing.begin(), grid_.spacing.begin() + explicit_axes);
    dtD = mc.c_diffusive * hmin * hmin / (explicit_axes * diff);
  }
  const double dtA = mc.cfl / adv;
  const double dtG = mc.c_cooling / cool;
  diag_.dt_diffusive = dtD;
  diag_.dt_advective = dtA;
  diag_.dt_cooling = dtG;
  return std::min({dtA, dtD, dtG, mc.dt_max});
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::cell_gradients() {
  if constexpr (D > 1) {
    const int nz = grid_.nz();
    for_columns(near1_, [&](int, std::size_t j) {
      const Column<D>& c = cols_[j];
      for (int b = 0; b < D; ++b) {
        const double* u = cf_.u[b].data();
        // vertical derivative, mirror ghosts (u_z odd, others even)
        const double sg = b == vz ? -1.0 : 1.0;
        const double c2 = 0.5 / grid_.spacing[vz];
        double* g = cf_.grad[b][vz].data() + c.base;
        const double* uc = u + c.base;
        g[0] = (uc[1] - sg * uc[0]) * c2;
        for (int k = 1; k < nz - 1; ++k) g[k] = (uc[k + 1] - uc[k - 1]) * c2;
        g[nz - 1] = (sg * uc[nz - 1] - uc[nz - 2]) * c2;
        for (int a = 0; a < D - 1; ++a) {
          const double ch = 0.5 / grid_.spacing[a];
          double* gh = cf_.grad[b][a].data() + c.base;
          const double* up = u + c.plus[a];
          const double* um = u + c.minus[a];
          for (int k = 0; k < nz; ++k) gh[k] = (up[k] - um[k]) * ch;
        }
      }
    });
  }
}

SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::evaluate_rhs(double geff) {
  // the first sweep writes every cell of this process's columns: no zeroing pass
  static_for<D>([&](auto ax) {
    if constexpr (ax == 0)
      sweep<ax, Assign>();
    else
      sweep<ax, Accumulate>();
  });
  // sources: gravity and collisional cooling
  for_my_cells([&](std::size_t i) {
    rhs_[Fi::uz][i] -= cf_.n[i] * geff;
    rhs_[Fi::T][i] -= cf_.n[i] * cf_.u[vz][i] * geff + cf_.gam[i];
  });
  wall_now_ = mean_walls();
}

/// The two ends of the column at `start` with their ghosts, into the line buffers: cells
/// -2 … 2 at 0 … 4 and cells m-3 … m+1 at 5 … 9 (m ≥ 3 cells: init), mirrored at the walls (u_z
/// and, for the tangential gradients ∂_c u_z, the gradient change sign).
SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::fill_wall_buffers(LineScratch<D>& w, std::size_t start) {
  const int m = grid_.nz();
  const auto ends = [m](const double* x, double* o, double sg) {
    o[2] = x[0];
    o[3] = x[1];
    o[4] = x[2];
    o[1] = sg * x[0];
    o[0] = sg * x[1];
    o[5] = x[m - 3];
    o[6] = x[m - 2];
    o[7] = x[m - 1];
    o[8] = sg * x[m - 1];
    o[9] = sg * x[m - 2];
  };
  const LB src = cell_view(start);
  for (int s = 0; s < LB::nbuf; ++s)
    ends(src.buf[s], w.buf[static_cast<std::size_t>(s)].data(), s == LB::kU + vz ? -1.0 : 1.0);
  if constexpr (D > 1)
    for (int b = 0; b < D; ++b)
      for (int c = 0; c < D - 1; ++c)
        ends(src.grad[b][c], w.gbuf[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)].data(),
             b == vz ? -1.0 : 1.0);
}

SHAKEN_MUSCL_TEMPLATE
template <DivergenceInto Into>
void SHAKEN_MUSCL::line(LineScratch<D>& w, std::size_t start) {
  const int m = grid_.nz();
  const double h = grid_.spacing[vz];
  auto& flux = w.flux;
  // face fluxes: flux index jf = 0 ... m is the face between cells jf - 1 and jf. The faces
  // 2 … m-2 read cells inside the column, from the arrays themselves (face jf as line face
  // jf - 2 of a view that starts at the column's first cell); the two at each wall read
  // ghosts, from the ends copied with them (fill_wall_buffers).
  static constexpr std::size_t unused[4] = {};
  LB in = cell_view(start);  // the column's cells themselves
  for (int f = 0; f < nf; ++f) in.flux[f] = flux[static_cast<std::size_t>(f)].data() + 2;
  call_faces<vz>(in, unused, 0, m - 3, h);
  fill_wall_buffers(w, start);
  LB bottom = w.line_view();  // cells -2 … 2: faces 0 and 1
  call_faces<vz>(bottom, unused, 0, 2, h);
  LB top = w.line_view();  // cells m-3 … m+1: faces m-1 and m
  for (int s = 0; s < LB::nbuf; ++s) top.buf[s] += 5;
  for (int b = 0; b < D; ++b)
    for (int c = 0; c < D - 1; ++c) top.grad[b][c] += 5;
  for (int f = 0; f < nf; ++f) top.flux[f] += m - 1;
  call_faces<vz>(top, unused, 0, 2, h);
  const std::size_t col = start / static_cast<std::size_t>(m);
  for (int side = 0; side < 2; ++side) {
    const std::size_t jf = side == 0 ? 0 : static_cast<std::size_t>(m);
    const double pi_zz = flux[Fi::u0 + vz][jf];
    for (int f = 0; f < nf; ++f) flux[f][jf] = 0.0;  // impenetrable, free slip, adiabatic
    flux[Fi::u0 + vz][jf] = pi_zz;
    walls_[2 * col + static_cast<std::size_t>(side)] = pi_zz;
  }
  const double inv_h = 1.0 / h;
  for (int f = 0; f < nf; ++f) add_divergence<Into>(rhs_[f].data() + start, m, flux[f].data(), inv_h);
}

/// The optional low-density smoothing of u and T (MusclControls::smoothing): [RC]'s blend
/// of §4.4 on the primitives, then the conserved variables rebuilt.
SHAKEN_MUSCL_TEMPLATE
void SHAKEN_MUSCL::smooth_low_density() {
  primitives(st_.fields);
  const std::size_t N = grid_.size();
  const int nz = grid_.nz();
  constexpr double third = 1.0 / 3.0;
  Array out(N);
  for (int f = 0; f <= D; ++f) {  // u_0..u_{D-1}, then T
    Array& x = f < D ? cf_.u[f] : cf_.T;
    // (reads the columns around: their primitives are current)
    for_columns(mine_, [&](int t, std::size_t c) {
      auto& w = scratch_[static_cast<std::size_t>(t)];
      const std::size_t b = cols_[c].base;
      filter_column(cols_, c, nz, x.data(), third, third, third, w.h.data(), w.bar.data());
      for (int k = 0; k < nz; ++k) {
        const std::size_t i = b + static_cast<std::size_t>(k);
        const double s = kernels::smoothing_weight(cf_.n[i], prm_.muscl.smoothing_rate);
        out[i] = kernels::smoothing_blend(x[i], s, w.bar[static_cast<std::size_t>(k)]);
      }
    });
    std::swap(x, out);
  }
  for_my_cells([&](std::size_t i) {
    std::array<double, D> u;
    for (int a = 0; a < D; ++a) u[a] = cf_.u[a][i];
    set_primitive(i, st_.fields[Fi::n][i], u, cf_.T[i]);
  });
}

#undef SHAKEN_MUSCL
#undef SHAKEN_MUSCL_TEMPLATE

}  // namespace shaken::hydro::muscl
