// Pattern classification and the subharmonic test (analysis/pattern_class.hpp,
// physics.md §5.6) on synthetic fields with known answers, in 1-D and 2-D.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "analysis/pattern_fields.hpp"
#include "shaken/analysis/pattern_class.hpp"

using namespace shaken::analysis;
using namespace pattern_fields;

namespace {
PatternClass classify(const std::vector<double>& f, const PatternGrid& g, double noise_level) {
  ClassifyParams p;
  p.noise_level = noise_level;
  return classify_pattern(measure_pattern(f, g), p);
}

const PatternGrid square{48, 48, 30.0, 30.0};
const PatternGrid hex_box{32, 56, 20.0, 20.0 * std::sqrt(3.0)};  // Lx × √3 Lx
const double a = 0.1;

std::vector<double> squares(const PatternGrid& g) {
  return plane(g, a, 5, 0, 0.2) + plane(g, a, 0, 5, 1.1);
}
std::vector<double> hexagons(const PatternGrid& g) {  // three cosines at 120°, on grid modes
  return plane(g, a, 4, 0, 0.0) + plane(g, a, -2, 6, 0.0) + plane(g, a, -2, -6, 0.0);
}
}  // namespace

TEST_CASE("classify: stripes in 1-D and 2-D, with their direction") {
  const PatternGrid line{64, 1, 50.0, 1.0};
  CHECK(classify(plane(line, a, 5, 0), line, 0.01).kind == PatternKind::stripes);
  CHECK(classify(plane(line, a, 6.5, 0), line, 0.01).kind == PatternKind::stripes);
  for (const auto& [mx, my] : {std::pair{6, 0}, {0, 6}, {3, 4}, {-4, 3}}) {
    CAPTURE(mx);
    CAPTURE(my);
    const auto c = classify(plane(square, a, mx, my), square, 0.01);
    CHECK(c.kind == PatternKind::stripes);
    REQUIRE(c.directions.size() == 1);
    double t = std::atan2(my, mx);
    if (t < 0.0) t += std::numbers::pi;
    CHECK(c.directions[0] == doctest::Approx(t).epsilon(1e-12));
  }
}

TEST_CASE("classify: squares, also rotated, and hexagons on exact and near-grid modes") {
  CHECK(classify(squares(square), square, 0.01).kind == PatternKind::squares);
  const auto rotated = plane(square, a, 3, 4, 0.3) + plane(square, a, -4, 3, 0.9);
  CHECK(classify(rotated, square, 0.01).kind == PatternKind::squares);
  const auto h = classify(hexagons(hex_box), hex_box, 0.01);
  CHECK(h.kind == PatternKind::hexagons);
  CHECK(h.directions.size() == 3);
  // on a square box the nearest modes (8, 0), (−4, ±7) are 60.3° and 59.5° apart
  const PatternGrid sq64{64, 64, 40.0, 40.0};
  const auto near = plane(sq64, a, 8, 0, 0.0) + plane(sq64, a, -4, 7, 0.0) + plane(sq64, a, -4, -7, 0.0);
  CHECK(classify(near, sq64, 0.01).kind == PatternKind::hexagons);
}

TEST_CASE("classify: noise alone is flat below its level and disordered above it") {
  const PatternGrid g{64, 64, 40.0, 40.0};
  const double sigma = 0.01;
  const auto n = noise(g, sigma, 5u);
  // the r.m.s. of 4096 Gaussians is σ (1 ± 1.1 %): flat against a level of 1.5 σ
  CHECK(classify(n, g, 1.5 * sigma).kind == PatternKind::flat);
  // against a lower level its peak holds a few modes of 4096, far below half the variance
  CHECK(classify(n, g, 0.5 * sigma).kind == PatternKind::disordered);
  const PatternGrid line{256, 1, 100.0, 1.0};
  CHECK(classify(noise(line, sigma, 6u), line, 1.5 * sigma).kind == PatternKind::flat);
  // a pattern whose r.m.s. is below the level is flat too
  CHECK(classify(plane(g, a, 8, 0), g, a).kind == PatternKind::flat);
}

TEST_CASE("classify with noise at a fifth of the amplitude: the kind stays") {
  const double sigma = 0.2 * a;
  CHECK(classify(plane(square, a, 3, 4) + noise(square, sigma, 1u), square, 0.5 * sigma).kind ==
        PatternKind::stripes);
  CHECK(classify(squares(square) + noise(square, sigma, 2u), square, 0.5 * sigma).kind ==
        PatternKind::squares);
  CHECK(classify(hexagons(hex_box) + noise(hex_box, sigma, 3u), hex_box, 0.5 * sigma).kind ==
        PatternKind::hexagons);
}

TEST_CASE("classify: mixed and rhombic states are disordered, a weak second pair is stripes") {
  // four directions (two square sets at 45°)
  const auto four = squares(square) + plane(square, a, 4, 3, 0.5) + plane(square, a, -3, 4, 0.7);
  CHECK(classify(four, square, 0.01).kind == PatternKind::disordered);
  // two pairs at 53° (modes (5, 0) and (3, 4)): neither squares nor hexagons
  const auto rhombs = plane(square, a, 5, 0) + plane(square, a, 3, 4, 1.0);
  const auto r = classify(rhombs, square, 0.01);
  CHECK(r.kind == PatternKind::disordered);
  CHECK(r.directions.size() == 2);
  // a second pair with S below half the first's (amplitude ratio 0.6 < 1/√2) is not strong
  const auto weak = plane(square, a, 5, 0) + plane(square, 0.6 * a, 0, 5, 1.0);
  CHECK(classify(weak, square, 0.01).kind == PatternKind::stripes);
  CHECK_THROWS(classify_pattern(measure_pattern(weak, square), ClassifyParams{-1.0}));
}

TEST_CASE("subharmonic_test: a field and its negative invert, a repeated field stays") {
  const auto f = squares(square);
  const auto s = subharmonic_test(f, -1.0 * f);
  CHECK(s.correlation == doctest::Approx(-1.0).epsilon(1e-12));
  CHECK(s.verdict == Response::subharmonic);
  const auto h = subharmonic_test(f, 2.0 * f);
  CHECK(h.correlation == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(h.verdict == Response::harmonic);
  // orthogonal patterns (cos 5x against cos 5y) and the 1-D case
  const auto o = subharmonic_test(plane(square, a, 5, 0), plane(square, a, 0, 5));
  CHECK(std::abs(o.correlation) < 1e-12);
  CHECK(o.verdict == Response::undetermined);
  const PatternGrid line{64, 1, 50.0, 1.0};
  CHECK(subharmonic_test(plane(line, a, 5, 0), plane(line, a, 5, 0, 0.4 + std::numbers::pi)).verdict ==
        Response::subharmonic);
  const auto u = subharmonic_test(std::vector<double>(4, 1.0), std::vector<double>{1.0, 2.0, 3.0, 4.0});
  CHECK(std::isnan(u.correlation));  // a uniform field has no pattern to correlate
  CHECK(u.verdict == Response::undetermined);
  CHECK_THROWS(subharmonic_test(f, std::vector<double>(3, 0.0)));
}

TEST_CASE("subharmonic_test with independent noise in each sample: r = -A^2/(A^2 + sigma^2)") {
  const PatternGrid g{64, 64, 40.0, 40.0};
  const auto f = plane(g, a, 8, 0);  // A² = a²/2
  for (const double sigma : {0.3 * a, a / std::sqrt(2.0), 2.0 * a}) {
    CAPTURE(sigma);
    const auto t = subharmonic_test(f + noise(g, sigma, 21u), -1.0 * f + noise(g, sigma, 22u));
    const double expected = -(a * a / 2) / (a * a / 2 + sigma * sigma);
    // the sample correlation of N = 4096 pairs has s.d. ≤ (1 − r²)/√N + σ-terms ≤ 0.016
    CHECK(std::abs(t.correlation - expected) <= 0.05);
  }
  // pattern variance equal to the noise's (σ = a/√2) gives r = −½: the threshold; well above
  // and well below it the verdict is subharmonic and undetermined
  CHECK(subharmonic_test(f + noise(g, 0.3 * a, 1u), -1.0 * f + noise(g, 0.3 * a, 2u)).verdict ==
        Response::subharmonic);
  CHECK(subharmonic_test(f + noise(g, 2.0 * a, 3u), -1.0 * f + noise(g, 2.0 * a, 4u)).verdict ==
        Response::undetermined);
}
