#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "shaken/core/plate.hpp"
#include "shaken/core/shaking.hpp"

using shaken::Plate;

TEST_CASE("plate extremes: lowest at ft = 0 (at rest, accelerating up), highest at ft = 1/2") {
  const auto s = shaken::Shaking::from_S_Gamma(8.0, 5.68, 4.30);
  const Plate p = s.plate();
  const double T = s.period();
  for (int k = 0; k < 3; ++k) {
    const double t0 = k * T, th = (k + 0.5) * T;
    CHECK(p.position(t0) == doctest::Approx(0.0).epsilon(1e-12).scale(1.0));
    CHECK(std::abs(p.velocity(t0)) < 1e-12);
    CHECK(p.acceleration(t0) == doctest::Approx(5.68).epsilon(1e-12));
    CHECK(p.position(th) == doctest::Approx(2.0 * s.amplitude).epsilon(1e-12));
    CHECK(std::abs(p.velocity(th)) < 1e-12);
    CHECK(p.acceleration(th) == doctest::Approx(-5.68).epsilon(1e-12));
  }
  CHECK(p.top() == doctest::Approx(2.0 * s.amplitude));
  CHECK(p.max_acceleration() == doctest::Approx(5.68).epsilon(1e-13));
  // The plate never leaves [0, 2A].
  for (int i = 0; i < 1000; ++i) {
    const double z = p.position(i * 0.01234);
    CHECK(z >= 0.0);
    CHECK(z <= p.top() * (1 + 1e-15));
  }
}

TEST_CASE("plate derivatives are consistent (central differences)") {
  const Plate p{0.7, 2.3};
  const double h = 1e-5;
  for (double t : {0.0, 0.31, 1.7, 4.2, 11.9}) {
    CAPTURE(t);
    const double dz = (p.position(t + h) - p.position(t - h)) / (2 * h);
    const double dv = (p.velocity(t + h) - p.velocity(t - h)) / (2 * h);
    CHECK(dz == doctest::Approx(p.velocity(t)).epsilon(1e-8).scale(1.0));
    CHECK(dv == doctest::Approx(p.acceleration(t)).epsilon(1e-8).scale(1.0));
  }
}

TEST_CASE("effective gravity in the plate frame is g[1 + Γ cos ωt]") {
  const auto s = shaken::Shaking::from_S_Gamma(50.0, 28.3, 4.30);
  const Plate p = s.plate();
  for (double t : {0.0, 0.1, 0.37, 1.0}) {
    CHECK(p.effective_gravity(t) ==
          doctest::Approx(1.0 + 28.3 * std::cos(2 * std::numbers::pi * s.frequency * t)));
  }
}
