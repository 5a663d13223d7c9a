#pragma once
// Scheme (M): a conservative finite-volume scheme (physics.md §4.8).
// Cell-centred (z_k = (k + ½) Δz, walls on cell faces), conserved variables n, n u,
// E = n(|u|²/2 + c_v T); MUSCL reconstruction of (n, u, T) with a slope limiter; HLL or
// Rusanov inviscid flux with the model's adiabatic sound speed; centred viscous and heat
// fluxes on the faces (tangential derivatives averaged from the cells); gravity and
// collisional cooling as cell sources; SSP-RK1/2/3 with a stable step from the advective
// (sound speed), diffusive and cooling limits. The walls are reflecting, free-slip and
// adiabatic: mirror ghost cells, and the face fluxes of mass, energy and tangential
// momentum set exactly to zero, so the scheme conserves mass to round-off (while the
// density floor is not hit; floor additions are counted in the diagnostics).
//
// The engine works dimension by dimension on lines: each line along axis a is copied into
// a buffer with two ghost cells per side (periodic horizontally, mirror vertically), and
// the face fluxes of the line are computed on xsimd batches of consecutive faces (scalar
// tail); the per-cell pass (primitives, closures, sound speed) runs on batches of cells.
// scheme::MusclScalar runs the same kernels on double only.
//
// Density floor: raising a cell to the floor adds mass; by default the same amount is
// taken back from the dense cells of the same column in the same stage, so the column
// mass is conserved to round-off even where the floor acts (see apply_floors).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "shaken/hydro/detail/common.hpp"
#include "shaken/hydro/grid.hpp"
#include "shaken/hydro/model.hpp"
#include "shaken/hydro/params.hpp"
#include "shaken/hydro/simd.hpp"
#include "shaken/hydro/step.hpp"

namespace shaken::hydro {


namespace detail {

/// Limited slope from the one-sided differences a (left) and b (right), on double or an
/// xsimd batch; branch-free (0 where a b <= 0).
template <class T>
inline T limited_slope(Limiter l, const T& a, const T& b) noexcept {
  using std::abs;
  const auto pos = a * b > T(0.0);
  const T aa = abs(a), ab = abs(b);
  T m;
  switch (l) {
    case Limiter::minmod:
      m = simd::vmin(aa, ab);
      break;
    case Limiter::van_leer:
      // 2ab/(a+b) has the sign of a where ab > 0; written as |.| to share the sign step
      return simd::select(pos, T(2.0) * a * b / simd::select(pos, a + b, T(1.0)), T(0.0));
    case Limiter::monotonized_central:
    default:
      m = simd::vmin(simd::vmin(T(2.0) * aa, T(2.0) * ab), T(0.5) * (aa + ab));
      break;
  }
  return simd::select(pos, simd::select(a > T(0.0), m, -m), T(0.0));
}

/// Scheme M engine. Simd = true runs the per-cell primitives/closures and the face-flux
/// kernel (reconstruction, limiter, HLL/Rusanov, viscous and heat fluxes) on
/// xsimd::batch<double, Arch> along each line, with double for the tails; Simd = false runs
/// the same kernels on double only (the scalar path for checking).
template <int D, class Model, class Stepper, bool Simd = true, class Arch = xsimd::default_arch>
class MusclEngine {
 public:
  using Fi = FieldIndex<D>;
  using P = Params<D, Model>;
  using B = xsimd::batch<double, Arch>;
  static constexpr int nf = D + 2;
  static constexpr int vz = D - 1;
  static constexpr bool native_nodes_on_walls = false;
  static constexpr int stages = Stepper::stages;
  static constexpr double inv_d = 1.0 / Model::particle_dim;

  void init(const P& prm, const Grid<D>& g) {
    prm_ = prm;
    grid_ = g;
    cols_ = make_columns(g);
    const std::size_t N = g.size();
    for (auto& f : st_.fields) f.assign(N, 0.0);
    for (auto& f : u0_) f.assign(N, 0.0);
    for (auto& f : rhs_) f.assign(N, 0.0);
    n_.assign(N, 0.0);
    T_.assign(N, 0.0);
    for (auto& u : u_) u.assign(N, 0.0);
    mu_.assign(N, 0.0);
    lam_.assign(N, 0.0);
    kap_.assign(N, 0.0);
    gam_.assign(N, 0.0);
    c_.assign(N, 0.0);
    if constexpr (D > 1)
      for (auto& r : grad_)
        for (auto& c : r) c.assign(N, 0.0);
    cv_ = Model::cv(prm.model);
    int mmax = 0;
    for (int a = 0; a < D; ++a) mmax = std::max(mmax, g.count[a]);
    for (auto& b : buf_) b.assign(static_cast<std::size_t>(mmax + 4), 0.0);
    for (auto& f : flux_) f.assign(static_cast<std::size_t>(mmax + 1), 0.0);
    if constexpr (D > 1)
      for (auto& r : gbuf_)
        for (auto& c : r) c.assign(static_cast<std::size_t>(mmax + 4), 0.0);
  }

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
  double floor_mass_added() const noexcept { return floor_mass_added_; }
  double floor_mass_returned() const noexcept { return floor_mass_returned_; }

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
  void renormalise() {
    auto& U = st_.fields;
    const double deficit = st_.mass_target - column_mass();
    double nhalf = 0.5;
    if constexpr (requires { Model::nu_max; Model::volume; })
      nhalf = 0.5 * Model::nu_max / Model::volume;
    const std::size_t N = grid_.size();
    std::vector<double> w(N);
    double W = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double x = U[Fi::n][i] - nhalf;
      w[i] = U[Fi::n][i] * std::exp(-100.0 * x * x);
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
  void apply_boundary_conditions() {}
  /// The floors applied once to the initial state (called by Solver after the initial
  /// condition): every later stage starts from a floored state, and so must the first. A
  /// state with cells below the floor (an initial table with a dilute tail, n ~ 1e-15) is
  /// otherwise advanced with primitives taken at n_floor — gravity then adds n_floor g Δt of
  /// momentum to a cell holding 10⁻¹⁰ of that mass (|u| ~ 10⁶ in one step).
  void apply_initial_floors() { apply_floors(); }

  WallStress wall_stress() const {
    auto* self = const_cast<MusclEngine*>(this);  // workspace only; the state is unchanged
    self->primitives(st_.fields);
    self->evaluate_rhs(0.0);
    return self->wall_now_;
  }

  template <class Gravity>
  double step(double t_stop, const Gravity& gravity) {
    auto& U = st_.fields;
    primitives(U);
    const double dt_stable = stable_dt();
    st_.dt = dt_stable;
    double dt = dt_stable;
    bool land = false;
    if (dt >= t_stop - st_.time) {
      dt = t_stop - st_.time;
      land = true;
    }
    const double t = st_.time;
    for (int f = 0; f < nf; ++f) std::copy(U[f].begin(), U[f].end(), u0_[f].begin());
    constexpr std::array<double, 3> w2 = {0.5, 0.5, 0.0}, w3 = {1.0 / 6, 1.0 / 6, 2.0 / 3};
    WallStress acc;
    for (int s = 0; s < stages; ++s) {
      double ts = t, a = 0.0, b = 1.0, w = 1.0;
      if constexpr (stages == 2) {
        ts = s == 0 ? t : t + dt;
        a = s == 0 ? 0.0 : 0.5;
        w = w2[s];
      } else if constexpr (stages == 3) {
        ts = s == 0 ? t : (s == 1 ? t + dt : t + 0.5 * dt);
        a = s == 0 ? 0.0 : (s == 1 ? 0.75 : 1.0 / 3.0);
        w = w3[s];
      }
      b = 1.0 - a;
      if (s > 0) primitives(U);
      evaluate_rhs(gravity(ts));
      acc.plate += w * wall_now_.plate;
      acc.ceiling += w * wall_now_.ceiling;
      const std::size_t N = grid_.size();
      for (int f = 0; f < nf; ++f) {
        double* x = U[f].data();
        const double* x0 = u0_[f].data();
        const double* r = rhs_[f].data();
        for (std::size_t i = 0; i < N; ++i) x[i] = a * x0[i] + b * (x[i] + dt * r[i]);
      }
      apply_floors();
    }
    if (prm_.muscl.smoothing) smooth_low_density();
    st_.plate_stress_integral += dt * acc.plate;
    st_.ceiling_stress_integral += dt * acc.ceiling;
    st_.stress_time += dt;
    st_.time = land ? t_stop : st_.time + dt;
    ++st_.steps;
    check_finite();
    return dt;
  }

 private:
  // ------------------------------------------------------------ primitives
  void primitives(const std::array<Array, nf>& U) {
    const std::size_t N = grid_.size();
    std::size_t i = 0;
    if constexpr (Simd)
      for (; i + B::size <= N; i += B::size) cell_primitives<B>(U, i);
    for (; i < N; ++i) cell_primitives<double>(U, i);
    if constexpr (D > 1) cell_gradients();
  }

  /// n (floored), u, T (floored), the transport coefficients, γ and c_s at cell(s) i.
  template <class T>
  void cell_primitives(const std::array<Array, nf>& U, std::size_t i) {
    using std::sqrt;
    const double nfl = prm_.muscl.density_floor, tfl = prm_.muscl.temperature_floor;
    const T n = simd::vmax(simd::load<T>(U[Fi::n].data() + i), T(nfl));
    T k = T(0.0);
    for (int a = 0; a < D; ++a) {
      const T u = simd::load<T>(U[Fi::u0 + a].data() + i) / n;
      simd::store(u_[a].data() + i, u);
      k = k + u * u;
    }
    simd::store(n_.data() + i, n);
    const T t = simd::vmax((simd::load<T>(U[Fi::T].data() + i) / n - T(0.5) * k) / T(cv_), T(tfl));
    simd::store(T_.data() + i, t);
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
    simd::store(mu_.data() + i, cl.mu);
    simd::store(lam_.data() + i, cl.lambda);
    simd::store(kap_.data() + i, cl.kappa);
    simd::store(gam_.data() + i, cl.gamma);
    simd::store(c_.data() + i, sqrt(c2));
  }

  double stable_dt() {
    const std::size_t N = grid_.size();
    const auto& mc = prm_.muscl;
    double adv = 0.0, diff = 0.0, cool = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double c = c_[i];
      double s = 0.0;
      for (int a = 0; a < D; ++a) s += (std::abs(u_[a][i]) + c) / grid_.spacing[a];
      adv = std::max(adv, s);
      if constexpr (Model::has_transport) {
        diff = std::max(diff, std::max(kap_[i] / cv_, 2.0 * mu_[i] + lam_[i]) / n_[i]);
        cool = std::max(cool, gam_[i] / (cv_ * n_[i] * T_[i]));
      }
    }
    double hmin = *std::min_element(grid_.spacing.begin(), grid_.spacing.end());
    const double dtA = mc.cfl / adv;
    const double dtD = mc.c_diffusive * hmin * hmin / (D * diff);
    const double dtG = mc.c_cooling / cool;
    diag_.dt_diffusive = dtD;
    diag_.dt_advective = dtA;
    diag_.dt_cooling = dtG;
    return std::min({dtA, dtD, dtG, mc.dt_max});
  }

  void cell_gradients() {
    if constexpr (D > 1) {
      const int nz = grid_.nz();
      for (const auto& c : cols_) {
        for (int b = 0; b < D; ++b) {
          const double* u = u_[b].data();
          // vertical derivative, mirror ghosts (u_z odd, others even)
          const double sg = b == vz ? -1.0 : 1.0;
          const double c2 = 0.5 / grid_.spacing[vz];
          double* g = grad_[b][vz].data() + c.base;
          const double* uc = u + c.base;
          g[0] = (uc[1] - sg * uc[0]) * c2;
          for (int k = 1; k < nz - 1; ++k) g[k] = (uc[k + 1] - uc[k - 1]) * c2;
          g[nz - 1] = (sg * uc[nz - 1] - uc[nz - 2]) * c2;
          for (int a = 0; a < D - 1; ++a) {
            const double ch = 0.5 / grid_.spacing[a];
            double* gh = grad_[b][a].data() + c.base;
            const double* up = u + c.plus[a];
            const double* um = u + c.minus[a];
            for (int k = 0; k < nz; ++k) gh[k] = (up[k] - um[k]) * ch;
          }
        }
      }
    }
  }

  // ------------------------------------------------------------ right-hand side
  void evaluate_rhs(double geff) {
    const std::size_t N = grid_.size();
    for (auto& r : rhs_) std::fill(r.begin(), r.end(), 0.0);
    wall_now_ = {};
    static_for<D>([&](auto ax) { sweep<ax>(); });
    // sources: gravity and collisional cooling
    const auto& U = st_.fields;
    for (std::size_t i = 0; i < N; ++i) {
      rhs_[Fi::uz][i] -= n_[i] * geff;
      rhs_[Fi::T][i] -= n_[i] * u_[vz][i] * geff + gam_[i];
    }
    (void)U;
    wall_now_.plate /= static_cast<double>(cols_.size());
    wall_now_.ceiling /= static_cast<double>(cols_.size());
  }

  /// All lines along axis A.
  template <int A>
  void sweep() {
    const int m = grid_.count[A];
    const std::size_t stride = grid_.stride(A);
    const std::size_t N = grid_.size();
    // a line starts at every index whose coordinate along A is 0
    const std::size_t block = stride * static_cast<std::size_t>(m);
    for (std::size_t outer = 0; outer < N; outer += block)
      for (std::size_t inner = 0; inner < stride; ++inner) line<A>(outer + inner, stride, m);
  }

  // buffer slots: 0 n, 1..D u, D+1 T, D+2 mu, D+3 lambda, D+4 kappa
  static constexpr int kN = 0, kU = 1, kT = D + 1, kMu = D + 2, kLam = D + 3, kKap = D + 4;
  static constexpr int nbuf = D + 5;

  template <int A>
  void line(std::size_t start, std::size_t stride, int m) {
    constexpr bool wall = (A == vz);
    const double h = grid_.spacing[A];
    // fill the line buffers (index j + 2 for cell j, two ghosts per side)
    const Array* srcs[nbuf];
    srcs[kN] = &n_;
    for (int b = 0; b < D; ++b) srcs[kU + b] = &u_[b];
    srcs[kT] = &T_;
    srcs[kMu] = &mu_;
    srcs[kLam] = &lam_;
    srcs[kKap] = &kap_;
    for (int s = 0; s < nbuf; ++s) {
      const double* x = srcs[s]->data() + start;
      double* o = buf_[s].data() + 2;
      if (stride == 1) {
        std::copy(x, x + m, o);
      } else {
        for (int j = 0; j < m; ++j) o[j] = x[static_cast<std::size_t>(j) * stride];
      }
      if constexpr (wall) {  // mirror ghosts; the normal velocity changes sign
        const double sg = (s == kU + A) ? -1.0 : 1.0;
        o[-1] = sg * o[0];
        o[-2] = sg * o[1];
        o[m] = sg * o[m - 1];
        o[m + 1] = sg * o[m - 2];
      } else {  // periodic
        o[-1] = o[m - 1];
        o[-2] = o[m - 2];
        o[m] = o[0];
        o[m + 1] = o[1];
      }
    }
    if constexpr (D > 1) {
      // tangential gradients ∂_c u_b (c != A); under the mirror along A they change
      // sign with u_b when b == A
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) {
          if (c == A) continue;
          const double* x = grad_[b][c].data() + start;
          double* o = gbuf_[b][c].data() + 2;
          for (int j = 0; j < m; ++j) o[j] = x[static_cast<std::size_t>(j) * stride];
          if constexpr (wall) {
            const double sg = (b == A) ? -1.0 : 1.0;
            o[-1] = sg * o[0];
            o[-2] = sg * o[1];
            o[m] = sg * o[m - 1];
            o[m + 1] = sg * o[m - 2];
          } else {
            o[-1] = o[m - 1];
            o[-2] = o[m - 2];
            o[m] = o[0];
            o[m + 1] = o[1];
          }
        }
    }
    // face fluxes: flux index jf = 0 ... m is the face between cells jf - 1 and jf
    // (buffer index jf + 1 on its left); periodic lines compute faces 1 ... m and copy m to 0
    line_fluxes<A>(wall ? 0 : 1, m, h);
    if constexpr (wall) {
      for (int side = 0; side < 2; ++side) {
        const std::size_t jf = side == 0 ? 0 : static_cast<std::size_t>(m);
        const double pi_zz = flux_[Fi::u0 + A][jf];
        for (int f = 0; f < nf; ++f) flux_[f][jf] = 0.0;  // impenetrable, free slip, adiabatic
        flux_[Fi::u0 + A][jf] = pi_zz;
        (side == 0 ? wall_now_.plate : wall_now_.ceiling) += pi_zz;
      }
    } else {
      for (int f = 0; f < nf; ++f) flux_[f][0] = flux_[f][static_cast<std::size_t>(m)];
    }
    const double inv_h = 1.0 / h;
    for (int f = 0; f < nf; ++f) {
      double* r = rhs_[f].data() + start;
      const double* F = flux_[f].data();
      if (stride == 1) {
        for (int j = 0; j < m; ++j) {
          r[j] += F[j] * inv_h;
          r[j] -= F[j + 1] * inv_h;
        }
      } else {
        for (int j = 0; j < m; ++j) {
          double& x = r[static_cast<std::size_t>(j) * stride];
          x += F[j] * inv_h;
          x -= F[j + 1] * inv_h;
        }
      }
    }
  }

  /// Face fluxes jf = j0 ... m of the current line into flux_: batches, then a scalar tail.
  template <int A>
  void line_fluxes(int j0, int m, double h) {
    int jf = j0;
    if constexpr (Simd) {
      constexpr int w = static_cast<int>(B::size);
      for (; jf + w <= m + 1; jf += w) face_flux<B, A>(static_cast<std::size_t>(jf), h);
    }
    for (; jf <= m; ++jf) face_flux<double, A>(static_cast<std::size_t>(jf), h);
  }

  /// p and c_s² at a reconstructed face state, sharing χ when the model can.
  template <class T>
  void pressure_and_sound_speed(const T& n, const T& t, T& p, T& c2) const noexcept {
    if constexpr (requires { Model::template closures_and_rates<T>(n, t, prm_.model); }) {
      const auto ls = Model::template closures_and_rates<T>(n, t, prm_.model);
      p = ls.cl.p;
      c2 = ls.c2;
    } else {
      p = Model::template closures<T>(n, t, prm_.model).p;
      c2 = Model::template sound_speed2<T>(n, t, prm_.model);
    }
  }

  /// The flux through the face(s) starting at flux index jf (cells jf - 1 | jf, buffer
  /// indices l = jf + 1 and r = jf + 2), on double or on a batch of consecutive faces.
  template <class T, int A>
  void face_flux(std::size_t jf, double h) {
    using std::abs;
    using std::sqrt;
    const auto& mc = prm_.muscl;
    const std::size_t l = jf + 1, r = l + 1;
    auto ld = [&](int s, std::size_t i) { return simd::load<T>(buf_[s].data() + i); };
    auto recon = [&](int s, T& xl, T& xr) {
      const T xm = ld(s, l - 1), x0 = ld(s, l), x1 = ld(s, r), x2 = ld(s, r + 1);
      const T d1 = x1 - x0;
      const T sl = limited_slope<T>(mc.limiter, x0 - xm, d1);
      const T sr = limited_slope<T>(mc.limiter, d1, x2 - x1);
      xl = x0 + T(0.5) * sl;
      xr = x1 - T(0.5) * sr;
    };
    T nL, nR, TL, TR, uL[D], uR[D];
    recon(kN, nL, nR);
    recon(kT, TL, TR);
    for (int b = 0; b < D; ++b) recon(kU + b, uL[b], uR[b]);
    nL = simd::vmax(nL, T(mc.density_floor));
    nR = simd::vmax(nR, T(mc.density_floor));
    TL = simd::vmax(TL, T(mc.temperature_floor));
    TR = simd::vmax(TR, T(mc.temperature_floor));
    T pL, pR, cL, cR;
    pressure_and_sound_speed(nL, TL, pL, cL);
    pressure_and_sound_speed(nR, TR, pR, cR);
    cL = sqrt(cL);
    cR = sqrt(cR);
    T UL[nf], UR[nf], FL[nf], FR[nf], F[nf];
    T kL = uL[0] * uL[0], kR = uR[0] * uR[0];
    for (int b = 1; b < D; ++b) {
      kL = kL + uL[b] * uL[b];
      kR = kR + uR[b] * uR[b];
    }
    UL[Fi::n] = nL;
    UR[Fi::n] = nR;
    FL[Fi::n] = nL * uL[A];
    FR[Fi::n] = nR * uR[A];
    for (int b = 0; b < D; ++b) {
      UL[Fi::u0 + b] = nL * uL[b];
      UR[Fi::u0 + b] = nR * uR[b];
      FL[Fi::u0 + b] = nL * uL[A] * uL[b];
      FR[Fi::u0 + b] = nR * uR[A] * uR[b];
    }
    FL[Fi::u0 + A] = FL[Fi::u0 + A] + pL;
    FR[Fi::u0 + A] = FR[Fi::u0 + A] + pR;
    UL[Fi::T] = nL * (T(0.5) * kL + T(cv_) * TL);
    UR[Fi::T] = nR * (T(0.5) * kR + T(cv_) * TR);
    FL[Fi::T] = (UL[Fi::T] + pL) * uL[A];
    FR[Fi::T] = (UR[Fi::T] + pR) * uR[A];
    if (mc.flux == RiemannFlux::hll) {
      const T SL = simd::vmin(uL[A] - cL, uR[A] - cR);
      const T SR = simd::vmax(uL[A] + cL, uR[A] + cR);
      const auto left = SL >= T(0.0), right = SR <= T(0.0);
      const T inv = T(1.0) / simd::select(SR > SL, SR - SL, T(1.0));
      for (int f = 0; f < nf; ++f) {
        const T mid = (SR * FL[f] - SL * FR[f] + SL * SR * (UR[f] - UL[f])) * inv;
        F[f] = simd::select(left, FL[f], simd::select(right, FR[f], mid));
      }
    } else {
      const T S = simd::vmax(abs(uL[A]) + cL, abs(uR[A]) + cR);
      for (int f = 0; f < nf; ++f) F[f] = T(0.5) * (FL[f] + FR[f]) - T(0.5) * S * (UR[f] - UL[f]);
    }
    if constexpr (Model::has_transport) {
      const T mu = T(0.5) * (ld(kMu, l) + ld(kMu, r));
      const T lam = T(0.5) * (ld(kLam, l) + ld(kLam, r));
      const T kap = T(0.5) * (ld(kKap, l) + ld(kKap, r));
      T du[D][D];  // du[b][c] = ∂_c u_b at the face
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) {
          if (c == A) {
            du[b][c] = (ld(kU + b, r) - ld(kU + b, l)) / T(h);
          } else if constexpr (D > 1) {
            du[b][c] = T(0.5) * (simd::load<T>(gbuf_[b][c].data() + l) +
                                 simd::load<T>(gbuf_[b][c].data() + r));
          }
        }
      T div = du[0][0];
      for (int c = 1; c < D; ++c) div = div + du[c][c];
      T work = T(0.0);
      for (int b = 0; b < D; ++b) {
        const T tau = b == A ? T(2.0) * mu * du[A][A] + (lam - T(2.0 * inv_d) * mu) * div
                             : mu * (du[A][b] + du[b][A]);
        F[Fi::u0 + b] = F[Fi::u0 + b] - tau;
        work = work + tau * (T(0.5) * (ld(kU + b, l) + ld(kU + b, r)));
      }
      const T q = -(kap * (ld(kT, r) - ld(kT, l)) / T(h));
      F[Fi::T] = F[Fi::T] + (q - work);
    }
    for (int f = 0; f < nf; ++f) simd::store(flux_[f].data() + jf, F[f]);
  }

  /// Density and temperature floors after every stage. The density floor raises a cell
  /// to n_floor keeping u and T (all conserved variables scaled). When
  /// floor_mass_conservation() is on (default) the mass it adds to a column is taken back
  /// from the same column, in the same stage, from the cells with n > 100 n_floor, each
  /// scaled by the common factor 1 - ΔM/Σn (u and T kept), so that the column mass is
  /// conserved to round-off although the floor acts (the §4.8 scheme has no §4.4
  /// renormalisation). Momentum and energy are not conserved by either step.
  void apply_floors() {
    auto& U = st_.fields;
    const double nfl = prm_.muscl.density_floor, tfl = prm_.muscl.temperature_floor;
    const int nz = grid_.nz();
    for (const auto& c : cols_) {
      double added = 0.0;
      for (int k = 0; k < nz; ++k) {
        const std::size_t i = c.base + static_cast<std::size_t>(k);
        const double n = U[Fi::n][i];
        if (!(n < nfl)) continue;
        if (diag_.density_floor.count == 0) {
          diag_.density_floor.first_time = st_.time;
          diag_.density_floor.first_cell = i;
        }
        ++diag_.density_floor.count;
        added += nfl - n;
        if (n > 0.0) {
          const double r = nfl / n;
          for (int f = 0; f < nf; ++f) U[f][i] *= r;  // keep u and T
          U[Fi::n][i] = nfl;
        } else {
          U[Fi::n][i] = nfl;
          for (int a = 0; a < D; ++a) U[Fi::u0 + a][i] = 0.0;
          U[Fi::T][i] = nfl * cv_ * tfl;
        }
      }
      floor_mass_added_ += added;
      if (added > 0.0 && conserve_floor_mass_) {
        const double donor = 100.0 * nfl;
        double W = 0.0;
        for (int k = 0; k < nz; ++k) {
          const double n = U[Fi::n][c.base + static_cast<std::size_t>(k)];
          if (n > donor) W += n;
        }
        // the factor stays above 1/2 (ΔM < W/2): otherwise the column is essentially
        // all floor and the mass is left unconserved (counted in floor_mass_added)
        if (W > 2.0 * added) {
          const double r = 1.0 - added / W;
          for (int k = 0; k < nz; ++k) {
            const std::size_t i = c.base + static_cast<std::size_t>(k);
            if (U[Fi::n][i] > donor)
              for (int f = 0; f < nf; ++f) U[f][i] *= r;
          }
          floor_mass_returned_ += added;
        }
      }
    }
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      const double n = U[Fi::n][i];
      double k = 0.0;
      for (int a = 0; a < D; ++a) k += U[Fi::u0 + a][i] * U[Fi::u0 + a][i];
      const double kin = 0.5 * k / n;
      if (U[Fi::T][i] - kin < cv_ * n * tfl) {
        if (diag_.negative_T.count == 0) {
          diag_.negative_T.first_time = st_.time;
          diag_.negative_T.first_cell = i;
        }
        ++diag_.negative_T.count;
        U[Fi::T][i] = kin + cv_ * n * tfl;
      }
    }
  }

  void smooth_low_density() {
    primitives(st_.fields);
    const std::size_t N = grid_.size();
    const int nz = grid_.nz();
    constexpr double third = 1.0 / 3.0;
    Array out(N);
    std::vector<double> h(static_cast<std::size_t>(nz)), bar(static_cast<std::size_t>(nz));
    for (int f = 0; f <= D; ++f) {  // u_0..u_{D-1}, then T
      Array& x = f < D ? u_[f] : T_;
      for (std::size_t c = 0; c < cols_.size(); ++c) {
        const std::size_t b = cols_[c].base;
        filter_column(cols_, c, nz, x.data(), third, third, third, h.data(), bar.data());
        for (int k = 0; k < nz; ++k) {
          const std::size_t i = b + static_cast<std::size_t>(k);
          out[i] = x[i] + std::exp(-prm_.muscl.smoothing_rate * n_[i]) * (bar[k] - x[i]);
        }
      }
      std::swap(x, out);
    }
    for (std::size_t i = 0; i < N; ++i) {
      std::array<double, D> u;
      for (int a = 0; a < D; ++a) u[a] = u_[a][i];
      set_primitive(i, st_.fields[Fi::n][i], u, T_[i]);
    }
  }

  void check_finite() {
    for (int f = 0; f < nf; ++f)
      for (std::size_t i = 0; i < grid_.size(); ++i)
        if (!std::isfinite(st_.fields[f][i])) {
          ++diag_.non_finite.count;
          diag_.non_finite.first_time = st_.time;
          diag_.non_finite.first_cell = i;
          diag_.non_finite_field = f;
          if (prm_.stop_on_fault)
            throw SolverFault("shaken::hydro: non-finite conserved field " + std::to_string(f) +
                              " at cell " + std::to_string(i) + " at t = " +
                              std::to_string(st_.time) + ", step " + std::to_string(st_.steps));
          return;
        }
  }

  P prm_{};
  Grid<D> grid_{};
  std::vector<Column<D>> cols_;
  State<D> st_;
  Diagnostics diag_;
  std::array<Array, nf> u0_, rhs_;
  Array n_, T_, mu_, lam_, kap_, gam_, c_;
  std::array<Array, D> u_;
  std::array<std::array<Array, D>, D> grad_;
  std::array<std::vector<double>, nbuf> buf_;
  std::array<std::array<std::vector<double>, D>, D> gbuf_;
  std::array<std::vector<double>, nf> flux_;  // face fluxes of the current line
  double cv_ = 1.5;
  WallStress wall_now_{};
  bool conserve_floor_mass_ = true;
  double floor_mass_added_ = 0.0, floor_mass_returned_ = 0.0;
};

}  // namespace detail

namespace scheme {
/// The conservative finite-volume scheme (M) of physics.md §4.8; limiter and Riemann
/// flux are chosen by Params::muscl.
/// `Simd = false` selects the scalar path (the same kernels on double).
template <bool Simd = true>
struct MusclT {
  template <class Stepper>
  static constexpr bool supports =
      Stepper::stages >= 1 && !std::is_same_v<Stepper, step::AdaptiveEuler>;
  template <int D, class Model, class Stepper>
  using Engine = detail::MusclEngine<D, Model, Stepper, Simd>;
};
using Muscl = MusclT<true>;
using MusclScalar = MusclT<false>;
}  // namespace scheme

}  // namespace shaken::hydro
