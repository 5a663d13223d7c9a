// The kernels of the implicit vertical transport (physics.md §4.10), each alone:
//  - the tridiagonal solve against a dense Gaussian elimination, and its batch lanes against scalar calls;
//  - the implicit diffusion stage against the analytic eigenmodes of the column operator
//    (cosine modes with no-flux walls, half-shifted sine modes with a zero-value wall),
//    and its conservation of Σ m x with no-flux walls;
//  - the IMEX tables: order conditions, and the measured order in time on a forced, stiff
//    and non-stiff diffusion problem with an exact solution.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "shaken/core/xsimd.hpp"
#include "shaken/hydro/kernels/implicit_diffusion.hpp"
#include "shaken/hydro/step/ars222.hpp"

using namespace shaken::hydro;
using kernels::NoFluxWall;
using kernels::ZeroValueWall;

namespace {

struct System {
  std::vector<double> a, b, c, d;
};
System random_dominant(std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  System s{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t k = 0; k < n; ++k) {
    s.a[k] = k > 0 ? u(rng) : 0.0;
    s.c[k] = k + 1 < n ? u(rng) : 0.0;
    s.b[k] = (std::abs(s.a[k]) + std::abs(s.c[k])) * (1.0 + 0.5 * (u(rng) + 1.0)) + 1e-3;
    if (u(rng) < 0.0) s.b[k] = -s.b[k];
    s.d[k] = 10.0 * u(rng);
  }
  return s;
}
// Brute force: the full n × n matrix, Gaussian elimination with partial pivoting.
std::vector<double> dense_solve(const System& s) {
  const std::size_t n = s.b.size();
  std::vector<std::vector<double>> A(n, std::vector<double>(n + 1, 0.0));
  for (std::size_t k = 0; k < n; ++k) {
    A[k][k] = s.b[k];
    if (k > 0) A[k][k - 1] = s.a[k];
    if (k + 1 < n) A[k][k + 1] = s.c[k];
    A[k][n] = s.d[k];
  }
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t piv = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::abs(A[r][col]) > std::abs(A[piv][col])) piv = r;
    std::swap(A[col], A[piv]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = A[r][col] / A[col][col];
      for (std::size_t q = col; q <= n; ++q) A[r][q] -= f * A[col][q];
    }
  }
  std::vector<double> x(n);
  for (std::size_t r = n; r-- > 0;) {
    double v = A[r][n];
    for (std::size_t q = r + 1; q < n; ++q) v -= A[r][q] * x[q];
    x[r] = v / A[r][r];
  }
  return x;
}

}  // namespace

TEST_CASE("tridiagonal: the two-ended elimination equals dense Gaussian elimination (diagonally dominant)") {
  std::mt19937_64 rng(7);
  for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 64u, 641u}) {
    for (int rep = 0; rep < 20; ++rep) {
      auto s = random_dominant(n, rng);
      const auto ref = dense_solve(s);
      kernels::solve_tridiagonal(n, s.a.data(), s.b.data(), s.c.data(), s.d.data());
      double worst = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        worst = std::max(worst, std::abs(s.d[k] - ref[k]) / (1.0 + std::abs(ref[k])));
      CAPTURE(n);
      CHECK(worst < 1e-12);
    }
  }
}

TEST_CASE("tridiagonal: a batch of columns solves each lane exactly as the scalar call") {
  using B = xsimd::batch<double>;
  constexpr std::size_t L = B::size, n = 37;
  std::mt19937_64 rng(11);
  std::array<System, L> lanes;
  for (auto& s : lanes) s = random_dominant(n, rng);
  std::vector<B> a(n), b(n), c(n), d(n);
  for (std::size_t k = 0; k < n; ++k) {
    alignas(64) double ta[L], tb[L], tc[L], td[L];
    for (std::size_t l = 0; l < L; ++l) {
      ta[l] = lanes[l].a[k];
      tb[l] = lanes[l].b[k];
      tc[l] = lanes[l].c[k];
      td[l] = lanes[l].d[k];
    }
    a[k] = B::load_aligned(ta);
    b[k] = B::load_aligned(tb);
    c[k] = B::load_aligned(tc);
    d[k] = B::load_aligned(td);
  }
  kernels::solve_tridiagonal(n, a.data(), b.data(), c.data(), d.data());
  int differ = 0;
  for (std::size_t l = 0; l < L; ++l) {
    auto s = lanes[l];
    kernels::solve_tridiagonal(n, s.a.data(), s.b.data(), s.c.data(), s.d.data());
    for (std::size_t k = 0; k < n; ++k) {
      alignas(64) double out[L];
      d[k].store_aligned(out);
      differ += out[l] != s.d[k];
    }
  }
  CHECK(differ == 0);
}

namespace {

// A uniform column: m = m0, κ = k0 on every face (walls included), n cells of height dz.
struct Column {
  std::size_t n = 40;
  double dz = 0.25, m0 = 0.7, k0 = 1.3;
  std::vector<double> m = std::vector<double>(n, m0), kf = std::vector<double>(n + 1, k0);
  static Column with_kappa(double k) {
    Column c;
    c.k0 = k;
    c.kf.assign(c.n + 1, k);
    return c;
  }
  /// Eigenvalue of M⁻¹K for the mode of wavenumber θ: -(4κ/(m Δz²)) sin²(θ/2).
  double eigenvalue(double theta) const {
    return -4.0 * k0 / (m0 * dz * dz) * std::sin(0.5 * theta) * std::sin(0.5 * theta);
  }
  template <class Lo, class Hi>
  std::vector<double> solve(std::vector<double> x, double h) const {
    std::vector<double> a(n), b(n), c(n);
    kernels::implicit_diffusion_solve<Lo, Hi>(n, m.data(), kf.data(), dz, h, x.data(), a.data(),
                                              b.data(), c.data());
    return x;
  }
};

}  // namespace

TEST_CASE("implicit diffusion: the column's eigenmodes decay by 1/(1 - h λ) exactly") {
  const Column col;
  const double pi = std::numbers::pi;
  for (const double h : {1e-4, 0.01, 1.0, 1e4}) {
    for (int j : {1, 3, 17}) {
      // No flux at both walls: cos(θ(k + ½)), θ = πj/n.
      const double tc = pi * j / static_cast<double>(col.n);
      // Zero value at the plate, no flux at the top: sin(θ(k + ½)), θ = π(j + ½)/n.
      const double ts = pi * (j + 0.5) / static_cast<double>(col.n);
      std::vector<double> rc(col.n), rs(col.n);
      for (std::size_t k = 0; k < col.n; ++k) {
        rc[k] = std::cos(tc * (static_cast<double>(k) + 0.5));
        rs[k] = std::sin(ts * (static_cast<double>(k) + 0.5));
      }
      const auto xc = col.solve<NoFluxWall, NoFluxWall>(rc, h);
      const auto xs = col.solve<ZeroValueWall, NoFluxWall>(rs, h);
      const double fc = 1.0 / (1.0 - h * col.eigenvalue(tc)), fs = 1.0 / (1.0 - h * col.eigenvalue(ts));
      double worst = 0.0;
      for (std::size_t k = 0; k < col.n; ++k)
        worst = std::max({worst, std::abs(xc[k] - fc * rc[k]), std::abs(xs[k] - fs * rs[k])});
      CAPTURE(h);
      CAPTURE(j);
      CHECK(worst < 1e-13);
    }
  }
}

TEST_CASE("implicit diffusion: no-flux walls conserve the column's content, and the rate is K x") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  Column col;
  for (auto& v : col.m) v = u(rng);
  for (auto& v : col.kf) v = u(rng);
  std::vector<double> r(col.n);
  for (auto& v : r) v = u(rng) - 1.0;
  double before = 0.0;
  for (std::size_t k = 0; k < col.n; ++k) before += col.m[k] * r[k];
  for (const double h : {1e-3, 1.0, 1e6}) {
    const auto x = col.solve<NoFluxWall, NoFluxWall>(r, h);
    double after = 0.0;
    for (std::size_t k = 0; k < col.n; ++k) after += col.m[k] * x[k];
    // Round-off grows with the condition number, ~ h κ/(m Δz²).
    CHECK(std::abs(after - before) < 1e-14 * (1.0 + std::abs(before)) * (1.0 + h));
    // The solution satisfies m x - h K x = m r, with K evaluated independently.
    for (const bool zero_value : {false, true}) {
      const auto y = zero_value ? col.solve<ZeroValueWall, NoFluxWall>(r, h)
                                : col.solve<NoFluxWall, NoFluxWall>(r, h);
      std::vector<double> Ky(col.n);
      if (zero_value)
        kernels::diffusion_divergence<ZeroValueWall, NoFluxWall>(col.n, col.kf.data(), y.data(), col.dz, Ky.data());
      else
        kernels::diffusion_divergence<NoFluxWall, NoFluxWall>(col.n, col.kf.data(), y.data(), col.dz, Ky.data());
      double res = 0.0;
      for (std::size_t k = 0; k < col.n; ++k)
        res = std::max(res, std::abs(col.m[k] * y[k] - h * Ky[k] - col.m[k] * r[k]) /
                                (col.m[k] * (1.0 + std::abs(r[k]))));
      CHECK(res < 1e-13 * (1.0 + h));
    }
  }
  // As h → ∞ the no-flux solution tends to the uniform state of the same content, and the
  // zero-value one to zero.
  const auto flat = col.solve<NoFluxWall, NoFluxWall>(r, 1e8);
  double msum = 0.0;
  for (double v : col.m) msum += v;
  for (std::size_t k = 0; k < col.n; ++k) CHECK(std::abs(flat[k] - before / msum) < 1e-6);
  const auto gone = col.solve<ZeroValueWall, NoFluxWall>(r, 1e8);
  for (std::size_t k = 0; k < col.n; ++k) CHECK(std::abs(gone[k]) < 1e-6);
}

TEST_CASE("IMEX tables: the order conditions of each pair") {
  // Order 1: Σb = Σb̃ = 1 (valid_imex_table). Order 2 for a partitioned pair with shared
  // abscissae: b·c = b̃·c = ½ (the coupling conditions b·c̃ = b̃·c = ½ coincide with these).
  const auto dot = [](const auto& x, const auto& y) {
    double s = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) s += x[i] * y[i];
    return s;
  };
  using step::Ars222;
  CHECK(dot(Ars222::explicit_b, Ars222::c) == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(dot(Ars222::implicit_b, Ars222::c) == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(Ars222::gamma == doctest::Approx(1.0 - 1.0 / std::sqrt(2.0)).epsilon(1e-16));
  // Stiffly accurate: the last rows equal the weights (the result is the last stage).
  for (int j = 0; j < Ars222::stages; ++j) {
    CHECK(Ars222::implicit_a[2][static_cast<std::size_t>(j)] == Ars222::implicit_b[static_cast<std::size_t>(j)]);
    CHECK(Ars222::explicit_a[2][static_cast<std::size_t>(j)] == Ars222::explicit_b[static_cast<std::size_t>(j)]);
  }
  // IMEX Euler is first order only: b·c = 0 for its explicit part.
  CHECK(dot(step::ImexEuler::explicit_b, step::ImexEuler::c) == 0.0);
}

namespace {

// dx/dt = M⁻¹K x (implicit) + λ_E x + φ sin(ω t) (explicit) on one cosine mode φ of the
// no-flux column, x(0) = φ: x(t) = a(t) φ with a' = (λ + λ_E) a + sin ωt, whose exact
// solution is a = (1 - p(0)) e^{Λt} + p(t), p = -(Λ sin ωt + ω cos ωt)/(Λ² + ω²), Λ = λ + λ_E.
template <step::ImexStepper S>
double imex_error(const Column& col, int j, double lambda_e, double omega, double t_end, int steps) {
  const std::size_t n = col.n;
  const double theta = std::numbers::pi * j / static_cast<double>(n);
  std::vector<double> phi(n);
  for (std::size_t k = 0; k < n; ++k) phi[k] = std::cos(theta * (static_cast<double>(k) + 0.5));
  std::vector<double> x = phi, a(n), b(n), c(n);
  std::array<std::vector<double>, S::stages> e, m;
  const double dt = t_end / steps;
  double t = 0.0;
  for (int s = 0; s < steps; ++s, t = dt * s) {
    const std::vector<double> x0 = x;
    for (int i = 0; i < S::stages; ++i) {
      std::vector<double> xi(n);
      for (std::size_t k = 0; k < n; ++k) {
        std::array<double, S::stages> ek{}, mk{};
        for (int q = 0; q < i; ++q) {
          ek[static_cast<std::size_t>(q)] = e[static_cast<std::size_t>(q)][k];
          mk[static_cast<std::size_t>(q)] = m[static_cast<std::size_t>(q)][k];
        }
        xi[k] = step::stage_value<S>(i, dt, x0[k], ek, mk);
      }
      const double hii = dt * S::implicit_a[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)];
      if (hii > 0.0)
        kernels::implicit_diffusion_solve<NoFluxWall, NoFluxWall>(n, col.m.data(), col.kf.data(), col.dz, hii,
                                                                  xi.data(), a.data(), b.data(), c.data());
      const double ti = t + S::c[static_cast<std::size_t>(i)] * dt;
      auto& ei = e[static_cast<std::size_t>(i)];
      auto& mi = m[static_cast<std::size_t>(i)];
      ei.resize(n);
      mi.resize(n);
      kernels::diffusion_divergence<NoFluxWall, NoFluxWall>(n, col.kf.data(), xi.data(), col.dz, mi.data());
      for (std::size_t k = 0; k < n; ++k) {
        mi[k] /= col.m[k];
        ei[k] = lambda_e * xi[k] + phi[k] * std::sin(omega * ti);
      }
      x = xi;  // both tables are stiffly accurate: the step ends with the last stage
    }
  }
  const double L = col.eigenvalue(theta) + lambda_e;
  const auto p = [&](double tt) { return -(L * std::sin(omega * tt) + omega * std::cos(omega * tt)) / (L * L + omega * omega); };
  const double amp = (1.0 - p(0.0)) * std::exp(L * t_end) + p(t_end);
  double worst = 0.0;
  for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, std::abs(x[k] - amp * phi[k]));
  return worst;
}

}  // namespace

TEST_CASE("IMEX: ARS(2,2,2) converges at second order, IMEX Euler at first (forced diffusion)") {
  const Column col = Column::with_kappa(0.02);  // λ ≈ -0.57 for j = 3: a non-stiff mode, so the order is the asymptotic one
  const double le = -0.4, om = 3.0, T = 2.0;
  std::vector<double> e2, e1;
  for (int steps : {20, 40, 80, 160, 320, 640}) {
    e2.push_back(imex_error<step::Ars222>(col, 3, le, om, T, steps));
    e1.push_back(imex_error<step::ImexEuler>(col, 3, le, om, T, steps));
  }
  for (std::size_t i = 1; i < e2.size(); ++i) {
    const double p2 = std::log2(e2[i - 1] / e2[i]), p1 = std::log2(e1[i - 1] / e1[i]);
    CAPTURE(i);
    CAPTURE(p2);
    CAPTURE(p1);
    CHECK(std::abs(p2 - 2.0) < 0.05);
    // IMEX Euler's error terms of its two parts partly cancel at coarse steps (measured
    // rates 0.42, 0.79, 0.91, 0.96, 0.98), so its asymptotic rate shows from Δt = 1/80 on.
    if (i >= 4) CHECK(std::abs(p1 - 1.0) < 0.05);
  }
}

TEST_CASE("IMEX: a stiff mode (Δt |λ| = 10⁴) stays bounded and decays (L-stable implicit part)") {
  const Column col = Column::with_kappa(50.0);  // j = 17: λ ≈ -1.3e5
  const double err = imex_error<step::Ars222>(col, 17, -0.4, 3.0, 1.0, 10);
  // The mode's unit amplitude is gone after ten steps (an A- but not L-stable implicit part,
  // Crank–Nicolson's, would keep ((1 - z/2)/(1 + z/2))^10 ≈ 1 of it); what is left is the
  // error of the forced response p(t) ~ 1e-5, which Δt = 0.1 does not resolve.
  CHECK(err < 1e-3);
  CHECK(std::isfinite(err));
}
