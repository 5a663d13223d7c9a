#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "shaken/analysis/spectrum.hpp"
#include "shaken/core/shaking.hpp"

using namespace shaken::analysis;

TEST_CASE("synthetic z_max spectrum: a drive-frequency oscillation gives (400 a)^2 at k = 100") {
  const auto s = shaken::Shaking::from_S_Gamma(8.0, 5.68, 4.30);
  const double dt = 1.0 / (8.0 * s.frequency);
  for (double a : {1.0, 2.5}) {
    for (double phi0 : {0.0, 0.7, -2.1}) {
      CAPTURE(a);
      CAPTURE(phi0);
      std::vector<double> z(800);
      for (int j = 0; j < 800; ++j) z[j] = 3.0 + a * std::cos(2 * std::numbers::pi * j / 8.0 + phi0);
      const Spectrum sp = power_spectrum(z, dt, 1, 400);
      REQUIRE(sp.power.size() == 400);
      CHECK(sp.bin_frequency == doctest::Approx(s.frequency / 100.0).epsilon(1e-14));
      CHECK(sp.power[99] == doctest::Approx(400.0 * 400.0 * a * a).epsilon(1e-12));
      for (std::size_t i = 0; i < 400; ++i)
        if (i != 99) CHECK(sp.power[i] < 1e-16 * sp.power[99]);  // machine zero
      const SpectralPeak peak = spectral_peak(sp);
      CHECK(peak.k == 100);
      CHECK(peak.frequency == doctest::Approx(s.frequency).epsilon(1e-13));
      // f*_{r,max} = f_{r,max} sqrt(H) = f*
      CHECK(peak.frequency * std::sqrt(4.30) == doctest::Approx(s.fstar).epsilon(1e-13));
    }
  }
}

TEST_CASE("spectrum agrees with a brute-force DFT with directly computed angles") {
  std::vector<double> x(64);
  for (int j = 0; j < 64; ++j) x[j] = std::sin(0.37 * j * j) + 0.1 * j;  // arbitrary signal
  const Spectrum sp = power_spectrum(x, 0.5, 0, 32);
  for (int k = 0; k <= 32; ++k) {
    double re = 0, im = 0;
    for (int j = 0; j < 64; ++j) {
      re += x[j] * std::cos(2 * std::numbers::pi * j * k / 64.0);
      im -= x[j] * std::sin(2 * std::numbers::pi * j * k / 64.0);
    }
    CHECK(sp.power[k] == doctest::Approx(re * re + im * im).epsilon(1e-10).scale(1.0));
  }
  CHECK(sp.frequency(3) == doctest::Approx(3.0 / 32.0));
  // Parseval: Σ_k |X_k|² over all k = M Σ x²; with real x, bins 1..31 count twice.
  double energy = 0, spectral = sp.power[0] + sp.power[32];
  for (double v : x) energy += v * v;
  for (int k = 1; k < 32; ++k) spectral += 2 * sp.power[k];
  CHECK(spectral == doctest::Approx(64.0 * energy).epsilon(1e-12));
}

TEST_CASE("spectrum refuses bad ranges") {
  std::vector<double> x(10, 1.0);
  CHECK_THROWS_WITH_AS(power_spectrum(x, 1.0, 1, 6), doctest::Contains("k_hi = 6"),
                       shaken::InvalidParameter);
  CHECK_THROWS_WITH_AS(power_spectrum(x, 0.0, 1, 5), doctest::Contains("dt = 0"),
                       shaken::InvalidParameter);
  CHECK_THROWS_AS(power_spectrum(std::vector<double>(1, 0.0), 1.0, 0, 0), shaken::InvalidParameter);
}
