#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "shaken/analysis/lateral.hpp"

using namespace shaken::analysis;

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

/// n(ix, iy, k) = mean_k (1 + a cos(2π (mx ix / nx + my iy / ny) + phi)) on nx × ny columns.
std::vector<double> plane_wave(std::size_t nx, std::size_t ny, const std::vector<double>& mean,
                               double a, int mx, int my, double phi = 0.3) {
  const std::size_t nz = mean.size();
  std::vector<double> f(nx * ny * nz);
  for (std::size_t ix = 0; ix < nx; ++ix)
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t k = 0; k < nz; ++k) {
        const double arg = two_pi * (mx * static_cast<double>(ix) / static_cast<double>(nx) +
                                     my * static_cast<double>(iy) / static_cast<double>(ny)) + phi;
        f[(ix * ny + iy) * nz + k] = mean[k] * (1.0 + a * std::cos(arg));
      }
  return f;
}
}  // namespace

TEST_CASE("lateral_spread of a single cosine mode is a / sqrt 2 at every height") {
  const UniformGrid g{0.0, 0.5, 6};
  const std::vector<double> mean{1.0, 0.8, 0.5, 0.3, 0.1, 0.02};
  const std::vector<double> nu{0.2, 0.15, 0.1, 0.06, 0.02, 0.004};
  for (auto [nx, ny, mx, my] : {std::array<int, 4>{11, 1, 1, 0}, {11, 1, 5, 0}, {11, 11, 2, 3},
                                 {8, 6, 4, 0}, {8, 6, 1, 2}}) {
    const double a = 0.2;
    const auto f = plane_wave(nx, ny, mean, a, mx, my);
    const auto s = lateral_spread(f, static_cast<std::size_t>(nx * ny), g, mean, nu);
    CAPTURE(nx);
    CAPTURE(ny);
    CAPTURE(mx);
    CAPTURE(my);
    // the Nyquist mode (4, 0) on 8 points is cos(π ix + φ): amplitude a cos φ, no sine part
    const double expected = (2 * mx == nx) ? a * std::abs(std::cos(0.3)) : a / std::sqrt(2.0);
    CHECK(s.rms_max == doctest::Approx(expected).epsilon(1e-12));
    CHECK(s.rms_layer == doctest::Approx(expected).epsilon(1e-12));
    CHECK(s.k_rms_max < 4);  // only heights with nu >= 0.05 compete
  }
}

TEST_CASE("lateral_spread: the layer criterion and the mass weighting") {
  // heights 0..2 dense with relative spread 0.1, 0.3, 0.2; height 3 dilute with spread 0.9
  const UniformGrid g{0.0, 1.0, 4};
  const std::vector<double> mean{2.0, 1.0, 1.0, 0.01};
  const std::vector<double> nu{0.3, 0.2, 0.1, 0.001};
  const std::vector<double> rel{0.1, 0.3, 0.2, 0.9};
  const std::size_t nc = 2;  // two columns: mean (1 ± rel), rms = rel mean exactly
  std::vector<double> f(nc * g.n);
  for (std::size_t k = 0; k < g.n; ++k) {
    f[0 * g.n + k] = mean[k] * (1.0 + rel[k]);
    f[1 * g.n + k] = mean[k] * (1.0 - rel[k]);
  }
  const auto s = lateral_spread(f, nc, g, mean, nu);
  CHECK(s.rms_max == doctest::Approx(0.3).epsilon(1e-14));
  CHECK(s.k_rms_max == 1);
  CHECK(s.z_rms_max == 1.0);
  const double weighted = (0.1 * 2.0 + 0.3 * 1.0 + 0.2 * 1.0 + 0.9 * 0.01) / (2.0 + 1.0 + 1.0 + 0.01);
  CHECK(s.rms_layer == doctest::Approx(weighted).epsilon(1e-14));

  SUBCASE("no height in the layer: rms_max is NaN, rms_layer still defined") {
    const std::vector<double> dilute(g.n, 0.01);
    const auto e = lateral_spread(f, nc, g, mean, dilute);
    CHECK(std::isnan(e.rms_max));
    CHECK(std::isnan(e.z_rms_max));
    CHECK(e.rms_layer == doctest::Approx(weighted).epsilon(1e-14));
  }
  SUBCASE("a laterally uniform field has no spread") {
    std::vector<double> u(nc * g.n);
    for (std::size_t c = 0; c < nc; ++c)
      for (std::size_t k = 0; k < g.n; ++k) u[c * g.n + k] = mean[k];
    const auto e = lateral_spread(u, nc, g, mean, nu);
    CHECK(e.rms_max == 0.0);
    CHECK(e.rms_layer == 0.0);
  }
}

TEST_CASE("lateral_spread and dominant_mode refuse inconsistent sizes") {
  const UniformGrid g{0.0, 1.0, 3};
  const std::vector<double> mean(3, 1.0), f(6, 1.0);
  CHECK_THROWS_AS(lateral_spread(f, 0, g, mean, mean), shaken::InvalidParameter);
  CHECK_THROWS_AS(lateral_spread(f, 3, g, mean, mean), shaken::InvalidParameter);
  CHECK_THROWS_AS(lateral_spread(f, 2, g, std::vector<double>(2, 1.0), mean), shaken::InvalidParameter);
  CHECK_THROWS_AS(dominant_mode(f, 2, 2, 3, 0), shaken::InvalidParameter);
  CHECK_THROWS_AS(dominant_mode(f, 2, 1, 3, 3), shaken::InvalidParameter);
}

TEST_CASE("dominant_mode finds the strongest mode and its share of the variance") {
  const std::vector<double> mean{1.0, 0.5};
  const std::size_t nz = mean.size();
  SUBCASE("two superposed modes on 11 x 11: share a^2 / (a^2 + b^2)") {
    const auto f1 = plane_wave(11, 11, mean, 0.3, 2, 3);
    const auto f2 = plane_wave(11, 11, mean, 0.1, 5, 0, 1.1);
    std::vector<double> f(f1.size());
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = f1[i] + f2[i] - mean[i % nz];
    for (std::size_t k = 0; k < nz; ++k) {
      const auto m = dominant_mode(f, 11, 11, nz, k);
      // (2, 3) or its mirror (9, 8)
      CHECK(((m.kx == 2 && m.ky == 3) || (m.kx == 9 && m.ky == 8)));
      CHECK(m.share == doctest::Approx(0.09 / 0.10).epsilon(1e-12));
    }
    const auto w = plane_wave(11, 11, mean, 0.05, 2, 3);  // now (5, 0) is the stronger
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = w[i] + f2[i] - mean[i % nz];
    const auto m = dominant_mode(f, 11, 11, nz, 0);
    CHECK(((m.kx == 5 && m.ky == 0) || (m.kx == 6 && m.ky == 0)));
    CHECK(m.share == doctest::Approx(0.01 / 0.0125).epsilon(1e-12));
  }
  SUBCASE("2-D grid (ny = 1) and the self-mirrored Nyquist mode") {
    const auto f = plane_wave(8, 1, mean, 0.2, 4, 0);
    const auto m = dominant_mode(f, 8, 1, nz, 1);
    CHECK(m.kx == 4);
    CHECK(m.ky == 0);
    CHECK(m.share == doctest::Approx(1.0).epsilon(1e-12));
    const auto b = dominant_mode(plane_wave(11, 1, mean, 0.2, 1, 0), 11, 1, nz, 0);
    CHECK(((b.kx == 1 || b.kx == 10) && b.ky == 0));
    CHECK(b.share == doctest::Approx(1.0).epsilon(1e-12));
  }
  SUBCASE("a uniform field has no mode") {
    const std::vector<double> u(4 * 3 * nz, 0.75);  // its mean is exact
    const auto m = dominant_mode(u, 4, 3, nz, 0);
    CHECK(m.share == 0.0);
  }
}

TEST_CASE("point_mode_amplitude recovers the modulation of a point density and has the 2/sqrt N floor") {
  struct P {
    double x, y;
  };
  const auto xy = [](const P& p) { return std::array<double, 2>{p.x, p.y}; };
  const double Lx = 22.0, Ly = 11.0, a = 0.3, phi = 0.7;
  SUBCASE("deterministic quantiles of n(x) ~ 1 + a cos(2 pi x / Lx + phi)") {
    // inverse of the cumulative F(x) = x/Lx + a (sin(2πx/Lx + φ) − sin φ)/(2π) by bisection
    const int N = 20000;
    std::vector<P> pts;
    for (int j = 0; j < N; ++j) {
      const double u = (j + 0.5) / N;
      double lo = 0.0, hi = Lx;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double F = mid / Lx + a * (std::sin(two_pi * mid / Lx + phi) - std::sin(phi)) / two_pi;
        (F < u ? lo : hi) = mid;
      }
      pts.push_back({0.5 * (lo + hi), 3.0 + 0.001 * j});
    }
    CHECK(point_mode_amplitude(pts, xy, Lx, Ly, 1, 0) == doctest::Approx(a).epsilon(1e-3));
    CHECK(point_mode_amplitude(pts, xy, Lx, Ly, 2, 0) < 1e-3);  // cos has no second harmonic
  }
  SUBCASE("uniform random points: mean a^2 is 4/N") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(0.0, Lx), uy(0.0, Ly);
    const int N = 2311, trials = 400;
    double mean_a2 = 0.0;
    for (int t = 0; t < trials; ++t) {
      std::vector<P> pts(N);
      for (auto& p : pts) p = {ux(rng), uy(rng)};
      const double am = point_mode_amplitude(pts, xy, Lx, Ly, 1, 1);
      mean_a2 += am * am / trials;
    }
    // a² N / 4 is exponential with mean 1: the mean of 400 has relative s.d. 0.05
    CHECK(mean_a2 * N / 4.0 == doctest::Approx(1.0).epsilon(0.2));
  }
  CHECK(point_mode_amplitude(std::vector<P>{}, xy, Lx, Ly, 1, 0) == 0.0);
  CHECK_THROWS_AS(point_mode_amplitude(std::vector<P>{}, xy, 0.0, Ly, 1, 0), shaken::InvalidParameter);
}
