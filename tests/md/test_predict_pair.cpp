// Pair contact prediction (physics.md §2.5): exact cases and a brute-force never-miss test.
#include <random>

#include <shaken/md/predict.hpp>
#include <shaken/md/trajectory.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE_TEMPLATE("approaching pair touches at the analytic time", D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  Vec<d> dr = Vec<d>::Zero(), dv = Vec<d>::Zero();
  dr[d - 1] = 3.0;
  dv[d - 1] = -2.0;
  if constexpr (d > 1) dr[0] = 0.6;
  const double expected = d == 1 ? 1.0 : 1.1;  // (3 - 2t)^2 + 0.36 = 1
  CHECK(pair_time<d>(dr, dv, 1.0) == doctest::Approx(expected).epsilon(1e-15));
  CHECK(pair_time<d>(dr, -dv, 1.0) == never);              // receding
  Vec<d> ov = dr * (0.999 / dr.norm());                    // overlapping by round-off
  CHECK(pair_time<d>(ov, dv, 1.0) == 0.0);
  if constexpr (d > 1) {
    Vec<d> miss = dr;
    miss[0] = 1.0 + 1e-12;  // impact parameter just above sigma: never
    CHECK(pair_time<d>(miss, dv, 1.0) == never);
  }
}

TEST_CASE("gravity cancels: both particles on parabolas meet at the predicted time") {
  // Independent check in the lab frame with g = 1.
  ParticleState<3> a, b;
  a.r = Vec<3>(0.2, 0.1, 5.0);
  a.v = Vec<3>(1.0, 0.05, 1.0);
  b.r = Vec<3>(3.2, 0.4, 5.3);
  b.v = Vec<3>(-1.0, 0.0, 1.2);
  const double tau = pair_time<3>(a.r - b.r, a.v - b.v, 1.0);
  REQUIRE(tau < never);
  const auto a1 = advanced(a, tau, 1.0), b1 = advanced(b, tau, 1.0);
  CHECK((a1.r - b1.r).norm() == doctest::Approx(1.0).epsilon(1e-13));
  CHECK((a1.r - b1.r).dot(a1.v - b1.v) < 0.0);
}

TEST_CASE_TEMPLATE("pair prediction never misses a contact (1e5 random cases)", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  std::mt19937_64 gen(7 + d);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int cases = 100000, steps = 200;
  int hits = 0, grazing = 0, missed = 0, early = 0;
  for (int c = 0; c < cases; ++c) {
    Vec<d> dr, dv;
    for (int a = 0; a < d; ++a) {
      dr[a] = 3.0 * u(gen);
      dv[a] = 2.0 * u(gen);
    }
    if (dr.norm() < 1.0) dr *= (1.0 + u01(gen)) / dr.norm();
    if (d > 1 && c % 4 == 0) {
      // Grazing: aim so that the closest approach is sigma (1 + δ), |δ| ≤ 1e-6.
      const Vec<d> vhat = dv.normalized();
      Vec<d> perp = dr - dr.dot(vhat) * vhat;
      if (perp.norm() > 1e-3) {
        const double delta = 1e-6 * u(gen);
        perp *= (1.0 + delta) / perp.norm();
        dr = perp - (1.5 + u01(gen)) * vhat;
        ++grazing;
      }
    }
    const double T = 4.0;
    const double tau = pair_time<d>(dr, dv, 1.0);
    // Brute force: first sampled overlap (with margin above round-off).
    double first = never;
    for (int s = 0; s <= steps; ++s) {
      const double t = T * s / steps;
      if ((dr + dv * t).squaredNorm() < 1.0 - 1e-9) {
        first = t;
        break;
      }
    }
    if (first < never) {
      ++hits;
      if (!(tau <= first)) ++missed;
    }
    if (tau < never) {
      const Vec<d> at = dr + dv * tau;
      if (std::abs(at.norm() - 1.0) > 1e-12 || at.dot(dv) >= 0.0) ++early;
      // No overlap strictly before tau (sampled).
      for (int s = 0; s < 50; ++s)
        if ((dr + dv * (tau * s / 50.0)).squaredNorm() < 1.0 - 1e-12) ++early;
    }
  }
  CHECK(hits > cases / 50);
  CHECK(missed == 0);
  CHECK(early == 0);
  if (d > 1) CHECK(grazing > cases / 8);
}
