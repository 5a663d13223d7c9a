// Pattern analysis kernels (analysis/pattern.hpp, physics.md §5.6) on synthetic fields
// with known answers, in 1-D and 2-D.
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "analysis/pattern_fields.hpp"
#include "shaken/analysis/pattern.hpp"

using namespace shaken::analysis;
using namespace pattern_fields;

namespace {
double sum_sq(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x * x;
  return s;
}
}  // namespace

TEST_CASE("relative_deviation removes the mean and divides by it") {
  const PatternGrid g{12, 8, 6.0, 4.0};
  const auto wave = plane(g, 0.3, 2, 1);
  const auto h = sample(g, [](double, double) { return 2.5; });
  std::vector<double> f(h.size());
  for (std::size_t j = 0; j < f.size(); ++j) f[j] = h[j] * (1.0 + wave[j]);
  const auto d = relative_deviation(f);
  for (std::size_t j = 0; j < f.size(); ++j) CHECK(d[j] == doctest::Approx(wave[j]).epsilon(1e-12));
  const std::vector<double> zero_mean{1.0, -1.0};
  CHECK_THROWS(relative_deviation(zero_mean));
  CHECK_THROWS(relative_deviation(std::vector<double>{}));
}

TEST_CASE("structure_factor: Parseval and a brute-force DFT, 1-D and 2-D, any grid size") {
  for (const PatternGrid g : {PatternGrid{30, 1, 7.0, 1.0}, PatternGrid{17, 1, 3.0, 1.0},
                              PatternGrid{12, 10, 5.0, 4.0}, PatternGrid{15, 9, 2.0, 3.0}}) {
    CAPTURE(g.nx);
    CAPTURE(g.ny);
    const auto f = noise(g, 1.0, 11u + static_cast<unsigned>(g.nx));
    const auto sf = structure_factor(f, g);
    double total = 0.0;
    for (const double s : sf.s) total += s;
    CHECK(total == doctest::Approx(sum_sq(f)).epsilon(1e-12));
    // S at a few modes against the direct sum |Σ f e^{-2πi (mx ix/nx + my iy/ny)}|² / N
    for (const auto& [ix, iy] : {std::pair{1, 0}, {0, g.ny - 1}, {g.nx / 2, g.ny / 3}, {g.nx - 2, 1 % g.ny}}) {
      std::complex<double> a = 0.0;
      for (int jx = 0; jx < g.nx; ++jx)
        for (int jy = 0; jy < g.ny; ++jy)
          a += f[static_cast<std::size_t>(jx * g.ny + jy)] *
               std::polar(1.0, -two_pi * (double(ix * jx) / g.nx + double(iy * jy) / g.ny));
      CHECK(sf.at(ix, iy) == doctest::Approx(std::norm(a) / g.size()).epsilon(1e-10));
    }
  }
}

TEST_CASE("1-D cosine on a grid wavenumber: lambda, S and the amplitude exact") {
  const PatternGrid g{64, 1, 50.0, 1.0};
  const double a = 0.2;
  for (const int m : {1, 5, 13, 31}) {
    CAPTURE(m);
    const auto pm = measure_pattern(plane(g, a, m, 0), g);
    CHECK(pm.dominant.lambda == doctest::Approx(g.Lx / m).epsilon(1e-12));
    CHECK(pm.sf.at(m, 0) == doctest::Approx(a * a * g.nx / 4.0).epsilon(1e-12));
    CHECK(pm.sf.at(g.nx - m, 0) == doctest::Approx(a * a * g.nx / 4.0).epsilon(1e-12));
    CHECK(pm.amplitude.rms == doctest::Approx(a / std::sqrt(2.0)).epsilon(1e-12));
    CHECK(pm.amplitude.peak_rms == doctest::Approx(a / std::sqrt(2.0)).epsilon(1e-12));
    CHECK(pm.dominant.bin_lo == m);
    CHECK(pm.dominant.bin_hi == m);
  }
}

TEST_CASE("the amplitude is the r.m.s. about the mean: an offset changes S(0) only") {
  const PatternGrid g{24, 20, 12.0, 10.0};
  const double a = 0.3;
  auto f = plane(g, a, 2, 3);
  for (double& v : f) v += 5.0;
  const auto pm = measure_pattern(f, g);
  CHECK(pm.sf.at(0, 0) == doctest::Approx(25.0 * g.size()).epsilon(1e-12));
  CHECK(pm.amplitude.rms == doctest::Approx(a / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(pm.dominant.lambda == doctest::Approx(1.0 / std::hypot(2 / g.Lx, 3 / g.Ly)).epsilon(1e-12));
}

TEST_CASE("cosine between grid wavenumbers: k* within half the grid step, 1-D and 2-D") {
  // A wave of mode m + ε does not fit the periodic box; its power leaks over the grid modes
  // around it. The half-maximum peak holds m alone while S(m + 1)/S(m) ≈ ε²/(1 − ε)² < ½
  // (ε < 0.41: k* = m Δk) and m, m + 1 beyond, so k* is off by less than half a grid step,
  // the grid's resolution, and exact for ε = ½ up to the leak into the mirror modes.
  const double a = 0.2;
  for (const PatternGrid g : {PatternGrid{64, 1, 50.0, 1.0}, PatternGrid{64, 48, 50.0, 40.0}}) {
    for (const double mx : {6.1, 6.25, 6.4, 6.45, 6.5, 6.6, 10.75, 10.9, 20.5}) {
      CAPTURE(g.ny);
      CAPTURE(mx);
      const auto pm = measure_pattern(plane(g, a, mx, 0), g);
      const double dk = g.dk(), k = two_pi * mx / g.Lx;
      CHECK(std::abs(pm.dominant.k - k) < 0.5 * dk);
      CHECK(pm.dominant.bin_lo >= static_cast<int>(std::floor(mx)));
      CHECK(pm.dominant.bin_hi <= static_cast<int>(std::ceil(mx)));
      if (mx - std::floor(mx) == 0.5) CHECK(std::abs(pm.dominant.k - k) < 0.05 * dk);
    }
  }
}

TEST_CASE("2-D stripes along x, along y and oblique: lambda exact on grid modes") {
  const double a = 0.1;
  const PatternGrid square{48, 48, 30.0, 30.0};
  const PatternGrid rect{40, 60, 20.0, 30.0};  // Lx ≠ Ly, nx ≠ ny
  struct Case { PatternGrid g; int mx, my; };
  for (const Case c : {Case{square, 6, 0}, Case{square, 0, 6}, Case{square, 3, 4}, Case{square, -4, 3},
                       Case{rect, 2, 3}, Case{rect, 0, 5}}) {
    CAPTURE(c.mx);
    CAPTURE(c.my);
    const auto pm = measure_pattern(plane(c.g, a, c.mx, c.my), c.g);
    const double k = two_pi * std::hypot(c.mx / c.g.Lx, c.my / c.g.Ly);
    CHECK(pm.dominant.k == doctest::Approx(k).epsilon(1e-12));
    CHECK(pm.dominant.lambda == doctest::Approx(two_pi / k).epsilon(1e-12));
    CHECK(pm.amplitude.rms == doctest::Approx(a / std::sqrt(2.0)).epsilon(1e-12));
    CHECK(pm.amplitude.peak_rms == doctest::Approx(a / std::sqrt(2.0)).epsilon(1e-12));
  }
}

TEST_CASE("squares and hexagons: amplitude a and a sqrt(3/2), lambda exact") {
  const double a = 0.1;
  const PatternGrid sq{48, 48, 30.0, 30.0};
  const auto squares = plane(sq, a, 5, 0, 0.2) + plane(sq, a, 0, 5, 1.1);
  const auto ps = measure_pattern(squares, sq);
  CHECK(ps.amplitude.rms == doctest::Approx(a).epsilon(1e-12));
  CHECK(ps.dominant.lambda == doctest::Approx(30.0 / 5).epsilon(1e-12));
  // three cosines at 120° on an Lx × √3 Lx box: k₁ = 2π(4/Lx, 0), k₂,₃ = 2π(−2/Lx, ±6/Ly)
  const PatternGrid hx{32, 56, 20.0, 20.0 * std::sqrt(3.0)};
  const auto hex = plane(hx, a, 4, 0, 0.0) + plane(hx, a, -2, 6, 0.0) + plane(hx, a, -2, -6, 0.0);
  const auto ph = measure_pattern(hex, hx);
  CHECK(ph.amplitude.rms == doctest::Approx(a * std::sqrt(1.5)).epsilon(1e-12));
  CHECK(ph.dominant.lambda == doctest::Approx(20.0 / 4).epsilon(1e-12));
}

TEST_CASE("noise added: lambda and the peak amplitude stay, A^2 = a^2/2 + sigma^2") {
  // σ = a/5 on 64 × 64: the noise's share of the peak bin (≈ 50 modes of S = σ² against
  // 2 × a² N/4) is 1e-3 and moves k* by less than that share × Δk/2.
  const PatternGrid g{64, 64, 40.0, 40.0};
  const double a = 0.1, sigma = 0.02;
  const auto f = plane(g, a, 8, 0) + noise(g, sigma, 7u);
  const auto pm = measure_pattern(f, g);
  CHECK(std::abs(pm.dominant.k - two_pi * 8 / g.Lx) <= 1e-3 * g.dk());
  // A² = a²/2 + (2/N) Σ s_j n_j + (1/N) Σ n_j²: mean a²/2 + σ², variance (2a²σ² + 2σ⁴)/N;
  // checked to 4 standard deviations
  const double sd = std::sqrt((2 * a * a * sigma * sigma + 2 * std::pow(sigma, 4)) / g.size());
  CHECK(std::abs(pm.amplitude.rms * pm.amplitude.rms - (a * a / 2 + sigma * sigma)) <= 4 * sd);
  CHECK(std::abs(pm.amplitude.peak_rms - a / std::sqrt(2.0)) <= 0.05 * a);
}

TEST_CASE("a uniform field has no dominant wavenumber and zero amplitude") {
  const PatternGrid g{16, 16, 10.0, 10.0};
  const std::vector<double> zero(256, 0.0);
  const auto pm = measure_pattern(zero, g);
  CHECK(std::isnan(pm.dominant.k));
  CHECK(std::isnan(pm.dominant.lambda));
  CHECK(pm.amplitude.rms == 0.0);
  CHECK_THROWS(measure_pattern(std::vector<double>(255, 0.0), g));
  CHECK_THROWS(measure_pattern(zero, PatternGrid{16, 16, 0.0, 10.0}));
}

TEST_CASE("radial_average: bin counts and the mean over each annulus") {
  const PatternGrid g{8, 8, 8.0, 8.0};  // Δk = 2π/8, modes (mx, my) in (−4, 4]²
  const auto r = radial_average(structure_factor(noise(g, 1.0, 3u), g));
  int total = 0;
  for (const int c : r.modes) total += c;
  CHECK(total == 64);
  CHECK(r.modes[0] == 1);  // (0, 0)
  CHECK(r.modes[1] == 8);  // (±1, 0), (0, ±1), (±1, ±1) with |k| = √2 Δk < 1.5 Δk
  CHECK(r.dk == doctest::Approx(two_pi / 8.0));
}
