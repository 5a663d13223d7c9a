// Scheme M's implicit stage for one column (hydro/muscl/implicit_column.hpp, physics.md
// §4.10), alone: against the analytic eigenmodes of constant-coefficient diffusion; the
// conservation of tangential momentum and energy and the wall-stress balance of u_z; and the
// residual of the nonlinear stage equation U − h I(U) = r with I evaluated independently
// (brute force from the face-flux definitions), which falls as h² with one coefficient pass
// and as h³ with two.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include "shaken/hydro/model.hpp"
#include "shaken/hydro/muscl/implicit_column.hpp"

using namespace shaken::hydro;

namespace {

/// Constant transport coefficients (a linear diffusion problem), no cooling.
struct ConstantTransport {
  static constexpr int particle_dim = 3;
  static constexpr bool has_transport = true;
  struct Params {
    double mu = 0.3, lambda = 0.2, kappa = 0.7;
  };
  static void validate(const Params&) {}
  static double cv(const Params&) noexcept { return 1.5; }
  template <class T>
  static Closures<T> closures(const T& n, const T& t, const Params& p) noexcept {
    return {n * t, T(p.mu), T(p.lambda), T(p.kappa), T(0.0), T(0.0)};
  }
  template <class T>
  static T sound_speed2(const T&, const T& t, const Params&) noexcept {
    return T(5.0 / 3.0) * t;
  }
  template <class T>
  static T cooling_rate_bound(const T&, const T&, const Params&) noexcept {
    return T(0.0);
  }
};
static_assert(ContinuumModel<ConstantTransport>);

constexpr int D = 3;
constexpr std::size_t nz = 32;
constexpr double dz = 0.25;

using Fields = std::array<std::vector<double>, D + 2>;

std::array<double*, D + 2> pointers(Fields& U) {
  std::array<double*, D + 2> p{};
  for (int f = 0; f < D + 2; ++f) p[static_cast<std::size_t>(f)] = U[static_cast<std::size_t>(f)].data();
  return p;
}

std::array<const double*, D + 2> pointers(const Fields& U) {
  std::array<const double*, D + 2> p{};
  for (int f = 0; f < D + 2; ++f) p[static_cast<std::size_t>(f)] = U[static_cast<std::size_t>(f)].data();
  return p;
}

double x_of(std::size_t k) { return (static_cast<double>(k) + 0.5) * dz; }

/// A smooth state: n, u_a, T given as functions of the cell's height.
template <class N, class Ux, class Uz, class Temp>
Fields state(N n, Ux ux, Uz uz, Temp temp) {
  Fields U;
  for (auto& f : U) f.assign(nz, 0.0);
  for (std::size_t k = 0; k < nz; ++k) {
    const double z = x_of(k), nk = n(z);
    const std::array<double, D> u{ux(z), 0.5 * ux(z), uz(z)};
    U[0][k] = nk;
    double ke = 0.0;
    for (int a = 0; a < D; ++a) {
      U[1 + static_cast<std::size_t>(a)][k] = nk * u[static_cast<std::size_t>(a)];
      ke += u[static_cast<std::size_t>(a)] * u[static_cast<std::size_t>(a)];
    }
    U[D + 1][k] = nk * (0.5 * ke + 1.5 * temp(z));
  }
  return U;
}

}  // namespace

TEST_CASE("implicit column: constant coefficients decay each eigenmode by 1/(1 - h lambda)") {
  const ConstantTransport::Params prm;
  muscl::ImplicitColumn<D, ConstantTransport> col;
  col.resize(nz);
  const double pi = std::numbers::pi, n0 = 0.8, h = 0.05;
  const double L = static_cast<double>(nz) * dz;
  const int j = 3;
  // u_x, u_y: cosine modes (no flux); u_z: sine modes vanishing at both walls (mirror −u_z);
  // T is uniform, so its equation sees only the work of the decaying shear.
  const double kx = pi * j / L, kz = pi * j / L;
  auto U = state([&](double) { return n0; }, [&](double z) { return 0.1 * std::cos(kx * z); },
                 [&](double z) { return 0.1 * std::sin(kz * z); }, [](double) { return 1.0; });
  const Fields r = U;
  col.solve(pointers(r), pointers(U), nz, h, {dz, 1.5, 1e-5, 1e-10, &prm});
  const auto factor = [&](double c) {
    const double s = std::sin(0.5 * pi * j / static_cast<double>(nz));
    return 1.0 / (1.0 + h * 4.0 * c / (n0 * dz * dz) * s * s);
  };
  const double fx = factor(prm.mu), fz = factor(2.0 * prm.mu * (1.0 - 1.0 / 3.0) + prm.lambda);
  double worst = 0.0;
  for (std::size_t k = 0; k < nz; ++k) {
    worst = std::max(worst, std::abs(U[1][k] - fx * r[1][k]));
    worst = std::max(worst, std::abs(U[2][k] - fx * r[2][k]));
    worst = std::max(worst, std::abs(U[3][k] - fz * r[3][k]));
  }
  CHECK(worst < 1e-15);
  // T alone (u = 0): its cosine mode decays with κ/(c_v n)
  auto V = state([&](double) { return n0; }, [](double) { return 0.0; }, [](double) { return 0.0; },
                 [&](double z) { return 1.0 + 0.2 * std::cos(kx * z); });
  const Fields rv = V;
  col.solve(pointers(rv), pointers(V), nz, h, {dz, 1.5, 1e-5, 1e-10, &prm});
  const double s = std::sin(0.5 * pi * j / static_cast<double>(nz));
  const double fT = 1.0 / (1.0 + h * 4.0 * prm.kappa / (1.5 * n0 * dz * dz) * s * s);
  double worstT = 0.0;
  for (std::size_t k = 0; k < nz; ++k) {
    const double T0 = rv[D + 1][k] / (1.5 * n0), T1 = V[D + 1][k] / (1.5 * n0);
    worstT = std::max(worstT, std::abs((T1 - 1.0) - fT * (T0 - 1.0)));
  }
  CHECK(worstT < 1e-14);
}

namespace {

using Spheres = model::JenkinsRichman<3>;

/// I(U) of the column from the definitions (face means of the cells' closures, centred
/// differences, mirror ghosts at the walls), and Π_zz's implicit part at the walls.
struct Rate {
  Fields I;
  double plate = 0.0, ceiling = 0.0;
};
Rate brute_force_rate(const Fields& U, const Spheres::Params& prm) {
  const double cv = Spheres::cv(prm);
  std::vector<double> n(nz), T(nz), mu(nz), lam(nz), kap(nz);
  std::array<std::vector<double>, D> u;
  for (auto& x : u) x.assign(nz, 0.0);
  for (std::size_t k = 0; k < nz; ++k) {
    n[k] = U[0][k];
    double ke = 0.0;
    for (std::size_t b = 0; b < D; ++b) {
      u[b][k] = U[1 + b][k] / n[k];
      ke += u[b][k] * u[b][k];
    }
    T[k] = (U[D + 1][k] / n[k] - 0.5 * ke) / cv;
    const auto cl = Spheres::closures<double>(n[k], T[k], prm);
    mu[k] = cl.mu;
    lam[k] = cl.lambda;
    kap[k] = cl.kappa;
  }
  const auto coef = [&](std::size_t k, std::size_t b) {
    return b == D - 1 ? 2.0 * mu[k] * (1.0 - 1.0 / 3.0) + lam[k] : mu[k];
  };
  // face fluxes f = 0 … nz (τ_b: stress; Q: heat + work, both "into the cell above")
  std::array<std::vector<double>, D> tau;
  std::vector<double> Q(nz + 1, 0.0);
  for (auto& t : tau) t.assign(nz + 1, 0.0);
  for (std::size_t f = 1; f < nz; ++f) {
    double W = 0.0;
    for (std::size_t b = 0; b < D; ++b) {
      const double c = 0.5 * (coef(f - 1, b) + coef(f, b));
      tau[b][f] = c * (u[b][f] - u[b][f - 1]) / dz;
      W += tau[b][f] * 0.5 * (u[b][f] + u[b][f - 1]);
    }
    Q[f] = 0.5 * (kap[f - 1] + kap[f]) * (T[f] - T[f - 1]) / dz + W;
  }
  tau[D - 1][0] = coef(0, D - 1) * (u[D - 1][0] - (-u[D - 1][0])) / dz;
  tau[D - 1][nz] = coef(nz - 1, D - 1) * (-u[D - 1][nz - 1] - u[D - 1][nz - 1]) / dz;
  Rate r;
  for (auto& x : r.I) x.assign(nz, 0.0);
  for (std::size_t k = 0; k < nz; ++k) {
    for (std::size_t b = 0; b < D; ++b) r.I[1 + b][k] = (tau[b][k + 1] - tau[b][k]) / dz;
    r.I[D + 1][k] = (Q[k + 1] - Q[k]) / dz;
  }
  r.plate = -tau[D - 1][0];
  r.ceiling = -tau[D - 1][nz];
  return r;
}

Fields layer_state() {
  return state([](double z) { return 0.35 + 0.5 * std::exp(-0.5 * (z - 3.0) * (z - 3.0)); },
               [](double z) { return 0.3 * std::sin(0.9 * z); },
               [](double z) { return 0.4 * std::cos(0.7 * z) - 0.1; },
               [](double z) { return 0.8 + 0.6 * std::tanh(z - 4.0); });
}

double residual(const Fields& Ui, const Fields& r, double h, const Spheres::Params& prm) {
  const Rate I = brute_force_rate(Ui, prm);
  double worst = 0.0;
  for (std::size_t f = 1; f < D + 2; ++f)
    for (std::size_t k = 0; k < nz; ++k) worst = std::max(worst, std::abs(Ui[f][k] - h * I.I[f][k] - r[f][k]));
  return worst;
}

}  // namespace

TEST_CASE("implicit column: tangential momentum and energy conserved, u_z's change is the wall stress") {
  const Spheres::Params prm;
  muscl::ImplicitColumn<D, Spheres> col;
  col.resize(nz);
  for (const double h : {1e-3, 0.1, 10.0}) {
    auto U = layer_state();
    const Fields r = U;
    const WallStress w = col.solve(pointers(r), pointers(U), nz, h, {dz, Spheres::cv(prm), 1e-5, 1e-10, &prm});
    std::array<double, D + 2> before{}, after{};
    for (std::size_t f = 0; f < D + 2; ++f)
      for (std::size_t k = 0; k < nz; ++k) {
        before[f] += r[f][k];
        after[f] += U[f][k];
      }
    CAPTURE(h);
    CHECK(after[0] == before[0]);  // mass untouched
    CHECK(std::abs(after[1] - before[1]) < 1e-13);
    CHECK(std::abs(after[2] - before[2]) < 1e-13);
    CHECK(std::abs(after[D + 1] - before[D + 1]) < 1e-12 * std::abs(before[D + 1]));
    CHECK(after[D] - before[D] == doctest::Approx(h * (w.plate - w.ceiling) / dz).epsilon(1e-10));
  }
}

TEST_CASE("implicit column: the stage residual falls as h^2 with one pass and h^3 with two") {
  const Spheres::Params prm;
  muscl::ImplicitColumn<D, Spheres> col;
  col.resize(nz);
  const Fields r = layer_state();
  std::array<std::vector<double>, 2> res;
  for (const double h : {0.001, 0.0005, 0.00025, 0.000125}) {
    for (int passes = 1; passes <= 2; ++passes) {
      col.passes = passes;
      auto U = r;
      col.solve(pointers(r), pointers(U), nz, h, {dz, Spheres::cv(prm), 1e-5, 1e-10, &prm});
      res[static_cast<std::size_t>(passes - 1)].push_back(residual(U, r, h, prm));
    }
  }
  // measured: rates 1.978, 1.989, 1.994 (one pass) and 2.928, 2.963, 2.981 (two); coarser
  // steps are pre-asymptotic (h λ_max ≈ 1.4 at h = 0.016 for this state)
  for (std::size_t i = 1; i < 4; ++i) {
    const double p1 = std::log2(res[0][i - 1] / res[0][i]), p2 = std::log2(res[1][i - 1] / res[1][i]);
    CAPTURE(p1);
    CAPTURE(p2);
    CHECK(std::abs(p1 - 2.0) < 0.1);
    CHECK(std::abs(p2 - 3.0) < 0.1);
  }
}

TEST_CASE("implicit column: a cell below the density floor keeps a velocity of the column's size") {
  // The stage solves such a cell with the floor as its capacity; its u and T must be stored
  // with its own n, so that U_m/U_n is that u (the floors after the stage keep it). Storing
  // them with the floor's n made u appear n_floor/n = 100 times larger.
  const Spheres::Params prm;
  muscl::ImplicitColumn<D, Spheres> col;
  col.resize(nz);
  Fields r = layer_state();
  const std::size_t k = nz - 3;
  const double n_low = 1e-7, scale = n_low / r[0][k];
  for (auto& f : r) f[k] *= scale;  // the same u and T at a density 100 times below the floor
  auto U = r;
  const Fields& r0 = r;
  col.solve(pointers(r0), pointers(U), nz, 0.01, {dz, Spheres::cv(prm), 1e-5, 1e-10, &prm});
  double umax = 0.0;
  for (std::size_t i = 0; i < nz; ++i)
    for (std::size_t b = 0; b < D; ++b) umax = std::max(umax, std::abs(r[1 + b][i] / r[0][i]));
  CHECK(U[0][k] == n_low);
  for (std::size_t b = 0; b < D; ++b) CHECK(std::abs(U[1 + b][k] / U[0][k]) < 2.0 * umax);
}

namespace {

/// Lane l's column of a batch test in Dd dimensions: a layer whose shape moves with l.
template <int Dd>
std::array<std::vector<double>, Dd + 2> lane_state(std::size_t l) {
  std::array<std::vector<double>, Dd + 2> U;
  for (auto& f : U) f.assign(nz, 0.0);
  const double s = static_cast<double>(l);
  for (std::size_t k = 0; k < nz; ++k) {
    const double z = x_of(k);
    const double n = 0.3 + 0.05 * s + 0.5 * std::exp(-0.5 * (z - 2.0 - 0.3 * s) * (z - 2.0 - 0.3 * s));
    double ke = 0.0;
    U[0][k] = n;
    for (int a = 0; a < Dd; ++a) {
      const double u = 0.3 * std::sin(0.9 * z + a + 0.4 * s) - (a == Dd - 1 ? 0.1 : 0.0);
      U[1 + static_cast<std::size_t>(a)][k] = n * u;
      ke += u * u;
    }
    U[Dd + 1][k] = n * (0.5 * ke + 1.5 * (0.8 + 0.1 * s + 0.6 * std::tanh(z - 4.0)));
  }
  return U;
}

/// A batch of columns: each lane's result depends on its own column only (the same bits
/// whichever lane it takes and whatever the other lanes hold, and lanes past `count`
/// write nothing), and equals the one-column stage to round-off (the batch's closures
/// take exp and log from xsimd, the scalar ones from the C library).
template <int Dd>
void check_batch_lanes() {
  using B = shaken::simd::Batches<>::batch;
  using Batch = muscl::ImplicitColumns<Dd, Spheres, shaken::simd::Batches<>, B>;
  constexpr std::size_t L = Batch::lanes;
  static_assert(L > 1);
  const Spheres::Params prm;
  const typename Batch::Constants k{dz, Spheres::cv(prm), 1e-5, 1e-10, &prm};
  using F = std::array<std::vector<double>, Dd + 2>;
  const auto ptrs = [](auto& U) {
    std::array<std::remove_reference_t<decltype(U[0].data())>, Dd + 2> p{};
    for (std::size_t f = 0; f < Dd + 2; ++f) p[f] = U[f].data();
    return p;
  };
  std::vector<F> r(L), one(L);
  std::array<WallStress, L> w_one;
  muscl::ImplicitColumn<Dd, Spheres> column;
  column.resize(nz);
  for (std::size_t l = 0; l < L; ++l) {
    r[l] = lane_state<Dd>(l);
    one[l] = r[l];
    const F& rl = r[l];
    w_one[l] = column.solve(ptrs(rl), ptrs(one[l]), nz, 0.05, k);
  }
  Batch batch;
  batch.resize(nz);
  // lane l solves column src(l): in order, in reverse, and with the last lanes repeating
  const auto run = [&](auto src, std::size_t count, std::vector<F>& out, std::array<WallStress, L>& w) {
    std::array<typename Batch::In, L> in;
    std::array<typename Batch::Out, L> o;
    out.assign(L, F{});
    for (std::size_t l = 0; l < L; ++l) {
      for (auto& f : out[l]) f.assign(nz, -7.0);  // a sentinel the unused lanes must keep
      const F& rs = r[src(l)];
      in[l] = ptrs(rs);
      o[l] = ptrs(out[l]);
    }
    w = batch.solve(in, o, count, nz, 0.05, k);
  };
  std::vector<F> fwd, rev, part;
  std::array<WallStress, L> wf, wr, wp;
  run([](std::size_t l) { return l; }, L, fwd, wf);
  run([](std::size_t l) { return L - 1 - l; }, L, rev, wr);
  run([](std::size_t l) { return std::min(l, L - 2); }, L - 1, part, wp);
  double worst = 0.0;
  for (std::size_t c = 0; c < L; ++c) {
    CAPTURE(c);
    const std::size_t lr = L - 1 - c;
    for (std::size_t f = 0; f < Dd + 2; ++f)
      for (std::size_t i = 0; i < nz; ++i) {
        REQUIRE(rev[lr][f][i] == fwd[c][f][i]);
        if (c < L - 1)
          REQUIRE(part[c][f][i] == fwd[c][f][i]);
        else
          REQUIRE(part[c][f][i] == -7.0);
        worst = std::max(worst, std::abs(fwd[c][f][i] - one[c][f][i]) / (std::abs(one[c][f][i]) + 1e-3));
      }
    CHECK(wr[lr].plate == wf[c].plate);
    CHECK(wr[lr].ceiling == wf[c].ceiling);
    CHECK(wf[c].plate == doctest::Approx(w_one[c].plate).epsilon(1e-12));
    CHECK(wf[c].ceiling == doctest::Approx(w_one[c].ceiling).epsilon(1e-12));
  }
  MESSAGE("largest relative difference from the one-column stage: " << worst);
  CHECK(worst < 1e-14);  // measured 3.4e-16 (2-D), 2.9e-16 (3-D)
}

}  // namespace

TEST_CASE("implicit columns: each lane of a batch is its own column's stage, 2-D and 3-D") {
  check_batch_lanes<2>();
  check_batch_lanes<3>();
}
