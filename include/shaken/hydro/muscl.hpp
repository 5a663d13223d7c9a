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
// a buffer with two ghost cells per side (periodic horizontally, mirror vertically).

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
#include "shaken/hydro/step.hpp"

namespace shaken::hydro {


namespace detail {

inline double limited_slope(Limiter l, double a, double b) noexcept {
  if (a * b <= 0.0) return 0.0;
  const double s = a > 0.0 ? 1.0 : -1.0;
  const double aa = std::abs(a), ab = std::abs(b);
  switch (l) {
    case Limiter::minmod:
      return s * std::min(aa, ab);
    case Limiter::van_leer:
      return 2.0 * a * b / (a + b);
    case Limiter::monotonized_central:
    default:
      return s * std::min({2.0 * aa, 2.0 * ab, 0.5 * (aa + ab)});
  }
}

template <int D, class Model, class Stepper>
class MusclEngine {
 public:
  using Fi = FieldIndex<D>;
  using P = Params<D, Model>;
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
    if constexpr (D > 1)
      for (auto& r : grad_)
        for (auto& c : r) c.assign(N, 0.0);
    cv_ = Model::cv(prm.model);
    int mmax = 0;
    for (int a = 0; a < D; ++a) mmax = std::max(mmax, g.count[a]);
    for (auto& b : buf_) b.assign(static_cast<std::size_t>(mmax + 4), 0.0);
    flux_.assign(static_cast<std::size_t>(mmax + 1) * nf, 0.0);
    if constexpr (D > 1)
      for (auto& r : gbuf_)
        for (auto& c : r) c.assign(static_cast<std::size_t>(mmax + 4), 0.0);
  }

  State<D>& state() noexcept { return st_; }
  const State<D>& state() const noexcept { return st_; }
  const Grid<D>& grid() const noexcept { return grid_; }
  Diagnostics& diagnostics() noexcept { return diag_; }
  const Diagnostics& diagnostics() const noexcept { return diag_; }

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
    const double nfl = prm_.muscl.density_floor, tfl = prm_.muscl.temperature_floor;
    for (std::size_t i = 0; i < N; ++i) {
      const double n = std::max(U[Fi::n][i], nfl);
      double k = 0.0;
      for (int a = 0; a < D; ++a) {
        const double u = U[Fi::u0 + a][i] / n;
        u_[a][i] = u;
        k += u * u;
      }
      n_[i] = n;
      T_[i] = std::max((U[Fi::T][i] / n - 0.5 * k) / cv_, tfl);
      const auto cl = Model::closures(n, T_[i], prm_.model);
      mu_[i] = cl.mu;
      lam_[i] = cl.lambda;
      kap_[i] = cl.kappa;
      gam_[i] = cl.gamma;
    }
    if constexpr (D > 1) cell_gradients();
  }

  double stable_dt() {
    const std::size_t N = grid_.size();
    const auto& mc = prm_.muscl;
    double adv = 0.0, diff = 0.0, cool = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double c = std::sqrt(Model::sound_speed2(n_[i], T_[i], prm_.model));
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
    auto src = [&](int j, int slot) -> double {
      int jj = j;
      double sign = 1.0;
      if constexpr (wall) {
        if (j < 0) {
          jj = -1 - j;
          if (slot == kU + A) sign = -1.0;
        } else if (j >= m) {
          jj = 2 * m - 1 - j;
          if (slot == kU + A) sign = -1.0;
        }
      } else {
        jj = ((j % m) + m) % m;
      }
      const std::size_t i = start + static_cast<std::size_t>(jj) * stride;
      double v;
      if (slot == kN) v = n_[i];
      else if (slot == kT) v = T_[i];
      else if (slot == kMu) v = mu_[i];
      else if (slot == kLam) v = lam_[i];
      else if (slot == kKap) v = kap_[i];
      else v = u_[slot - kU][i];
      return sign * v;
    };
    for (int s = 0; s < nbuf; ++s)
      for (int j = -2; j < m + 2; ++j) buf_[s][static_cast<std::size_t>(j + 2)] = src(j, s);
    if constexpr (D > 1) {
      // tangential gradients ∂_c u_b (c != A); under the mirror along A they change
      // sign with u_b when b == A
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) {
          if (c == A) continue;
          for (int j = -2; j < m + 2; ++j) {
            int jj = j;
            double sign = 1.0;
            if constexpr (wall) {
              if (j < 0 || j >= m) {
                jj = j < 0 ? -1 - j : 2 * m - 1 - j;
                if (b == A) sign = -1.0;
              }
            } else {
              jj = ((j % m) + m) % m;
            }
            gbuf_[b][c][static_cast<std::size_t>(j + 2)] =
                sign * grad_[b][c][start + static_cast<std::size_t>(jj) * stride];
          }
        }
    }
    const int jfirst = wall ? -1 : 0;
    for (int j = jfirst; j < m; ++j) {  // face j + ½ between cells j and j + 1
      double F[nf];
      face_flux<A>(j + 2, h, F);
      if constexpr (wall) {
        if (j == -1 || j == m - 1) {
          const double pi_zz = F[Fi::u0 + A];
          for (int f = 0; f < nf; ++f) F[f] = 0.0;  // impenetrable, free slip, adiabatic
          F[Fi::u0 + A] = pi_zz;
          (j == -1 ? wall_now_.plate : wall_now_.ceiling) += pi_zz;
        }
      }
      const double inv_h = 1.0 / h;
      if (j >= 0) {
        const std::size_t i = start + static_cast<std::size_t>(j) * stride;
        for (int f = 0; f < nf; ++f) rhs_[f][i] -= F[f] * inv_h;
      }
      const int jr = (!wall && j == m - 1) ? 0 : j + 1;
      if (jr < m) {
        const std::size_t i = start + static_cast<std::size_t>(jr) * stride;
        for (int f = 0; f < nf; ++f) rhs_[f][i] += F[f] * inv_h;
      }
    }
  }

  template <int A>
  void face_flux(int jb, double h, double* F) const {
    const auto& mc = prm_.muscl;
    const std::size_t l = static_cast<std::size_t>(jb), r = l + 1;
    auto recon = [&](int s, double& xl, double& xr) {
      const auto& x = buf_[s];
      const double sl = limited_slope(mc.limiter, x[l] - x[l - 1], x[l + 1] - x[l]);
      const double sr = limited_slope(mc.limiter, x[r] - x[r - 1], x[r + 1] - x[r]);
      xl = x[l] + 0.5 * sl;
      xr = x[r] - 0.5 * sr;
    };
    double nL, nR, TL, TR, uL[D], uR[D];
    recon(kN, nL, nR);
    recon(kT, TL, TR);
    for (int b = 0; b < D; ++b) recon(kU + b, uL[b], uR[b]);
    nL = std::max(nL, mc.density_floor);
    nR = std::max(nR, mc.density_floor);
    TL = std::max(TL, mc.temperature_floor);
    TR = std::max(TR, mc.temperature_floor);
    const double pL = Model::closures(nL, TL, prm_.model).p;
    const double pR = Model::closures(nR, TR, prm_.model).p;
    const double cL = std::sqrt(Model::sound_speed2(nL, TL, prm_.model));
    const double cR = std::sqrt(Model::sound_speed2(nR, TR, prm_.model));
    double UL[nf], UR[nf], FL[nf], FR[nf];
    double kL = 0.0, kR = 0.0;
    for (int b = 0; b < D; ++b) {
      kL += uL[b] * uL[b];
      kR += uR[b] * uR[b];
    }
    UL[Fi::n] = nL;
    UR[Fi::n] = nR;
    FL[Fi::n] = nL * uL[A];
    FR[Fi::n] = nR * uR[A];
    for (int b = 0; b < D; ++b) {
      UL[Fi::u0 + b] = nL * uL[b];
      UR[Fi::u0 + b] = nR * uR[b];
      FL[Fi::u0 + b] = nL * uL[A] * uL[b] + (b == A ? pL : 0.0);
      FR[Fi::u0 + b] = nR * uR[A] * uR[b] + (b == A ? pR : 0.0);
    }
    UL[Fi::T] = nL * (0.5 * kL + cv_ * TL);
    UR[Fi::T] = nR * (0.5 * kR + cv_ * TR);
    FL[Fi::T] = (UL[Fi::T] + pL) * uL[A];
    FR[Fi::T] = (UR[Fi::T] + pR) * uR[A];
    if (mc.flux == RiemannFlux::hll) {
      const double SL = std::min(uL[A] - cL, uR[A] - cR);
      const double SR = std::max(uL[A] + cL, uR[A] + cR);
      if (SL >= 0.0) {
        for (int f = 0; f < nf; ++f) F[f] = FL[f];
      } else if (SR <= 0.0) {
        for (int f = 0; f < nf; ++f) F[f] = FR[f];
      } else {
        const double inv = 1.0 / (SR - SL);
        for (int f = 0; f < nf; ++f)
          F[f] = (SR * FL[f] - SL * FR[f] + SL * SR * (UR[f] - UL[f])) * inv;
      }
    } else {
      const double S = std::max(std::abs(uL[A]) + cL, std::abs(uR[A]) + cR);
      for (int f = 0; f < nf; ++f) F[f] = 0.5 * (FL[f] + FR[f]) - 0.5 * S * (UR[f] - UL[f]);
    }
    if constexpr (Model::has_transport) {
      const double mu = 0.5 * (buf_[kMu][l] + buf_[kMu][r]);
      const double lam = 0.5 * (buf_[kLam][l] + buf_[kLam][r]);
      const double kap = 0.5 * (buf_[kKap][l] + buf_[kKap][r]);
      double du[D][D];  // du[b][c] = ∂_c u_b at the face
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) {
          if (c == A) du[b][c] = (buf_[kU + b][r] - buf_[kU + b][l]) / h;
          else if constexpr (D > 1) du[b][c] = 0.5 * (gbuf_[b][c][l] + gbuf_[b][c][r]);
        }
      double div = 0.0;
      for (int c = 0; c < D; ++c) div += du[c][c];
      double work = 0.0;
      for (int b = 0; b < D; ++b) {
        const double tau = b == A ? 2.0 * mu * du[A][A] + (lam - 2.0 * inv_d * mu) * div
                                  : mu * (du[A][b] + du[b][A]);
        F[Fi::u0 + b] -= tau;
        work += tau * 0.5 * (buf_[kU + b][l] + buf_[kU + b][r]);
      }
      const double q = -kap * (buf_[kT][r] - buf_[kT][l]) / h;
      F[Fi::T] += q - work;
    }
  }

  void apply_floors() {
    auto& U = st_.fields;
    const double nfl = prm_.muscl.density_floor, tfl = prm_.muscl.temperature_floor;
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      double n = U[Fi::n][i];
      if (n < nfl) {
        const double r = nfl / std::max(n, 1e-300);
        if (diag_.density_floor.count == 0) {
          diag_.density_floor.first_time = st_.time;
          diag_.density_floor.first_cell = i;
        }
        ++diag_.density_floor.count;
        if (n > 0.0) {
          for (int f = 0; f < nf; ++f) U[f][i] *= r;  // keep u and T
        } else {
          U[Fi::n][i] = nfl;
          for (int a = 0; a < D; ++a) U[Fi::u0 + a][i] = 0.0;
          U[Fi::T][i] = nfl * cv_ * tfl;
        }
        n = nfl;
      }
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
    Array tmp1(N), tmp2(N);
    for (int f = 0; f <= D; ++f) {  // u_0..u_{D-1}, then T
      Array& x = f < D ? u_[f] : T_;
      for (const auto& c : cols_)
        filter_z(x.data() + c.base, tmp1.data() + c.base, nz, 1.0 / 3.0, 1.0 / 3.0);
      for (int a = D - 2; a >= 0; --a) {
        filter_h(cols_, a, nz, tmp1.data(), tmp2.data(), 1.0 / 3.0);
        std::swap(tmp1, tmp2);
      }
      for (std::size_t i = 0; i < N; ++i)
        x[i] += std::exp(-prm_.muscl.smoothing_rate * n_[i]) * (tmp1[i] - x[i]);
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
  Array n_, T_, mu_, lam_, kap_, gam_;
  std::array<Array, D> u_;
  std::array<std::array<Array, D>, D> grad_;
  std::array<std::vector<double>, nbuf> buf_;
  std::array<std::array<std::vector<double>, D>, D> gbuf_;
  std::vector<double> flux_;
  double cv_ = 1.5;
  WallStress wall_now_{};
};

}  // namespace detail

namespace scheme {
/// The conservative finite-volume scheme (M) of physics.md §4.8; limiter and Riemann
/// flux are chosen by Params::muscl.
struct Muscl {
  template <class Stepper>
  static constexpr bool supports = Stepper::stages >= 1 && !std::is_same_v<Stepper, step::AdaptiveEuler>;
  template <int D, class Model, class Stepper>
  using Engine = detail::MusclEngine<D, Model, Stepper>;
};
}  // namespace scheme

}  // namespace shaken::hydro
