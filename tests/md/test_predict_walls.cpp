// Ceiling, cell-crossing and plate prediction (physics.md §2.5) against brute force.
#include <bit>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <random>

#include <shaken/core/plate.hpp>
#include <shaken/md/predict.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE("rise, fall and ceiling times: exact cases") {
  // z = 1 + 2τ - τ²/2 reaches 2.5 at τ = 1 (first root), falls to 0 at τ = 2 + sqrt(6).
  CHECK(rise_time(1.0, 2.0, 1.0, 2.5) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(rise_time(1.0, 2.0, 1.0, 3.0 + 1e-9) == never);  // apex at 3
  CHECK(fall_time(1.0, 2.0, 1.0, 0.0) == doctest::Approx(2.0 + std::sqrt(6.0)).epsilon(1e-15));
  CHECK(fall_time(1.0, -2.0, 1.0, 0.0) == doctest::Approx(-2.0 + std::sqrt(6.0)).epsilon(1e-14));
  CHECK(fall_time(1.0, 0.5, 0.0, 0.0) == never);
  CHECK(fall_time(1.0, -0.5, 0.0, 0.0) == doctest::Approx(2.0));
  // Just crossed upward (z a hair above the level, rising): returns when it comes back.
  CHECK(fall_time(2.0 + 1e-15, 1.0, 1.0, 2.0) == doctest::Approx(2.0).epsilon(1e-12));
  CHECK(fall_time(2.0 - 1e-15, 1.0, 1.0, 2.0) == doctest::Approx(2.0).epsilon(1e-12));
  CHECK(ceiling_time(300.0, 10.0, 1.0, 320.0, 0.5) ==
        doctest::Approx((10.0 - std::sqrt(100.0 - 39.0)) / 1.0).epsilon(1e-14));
  CHECK(ceiling_time(300.0, 6.0, 1.0, 320.0, 0.5) == never);
  CHECK(ceiling_time(300.0, 1.0, 0.0, 320.0, 0.5) == doctest::Approx(19.5));
}

TEST_CASE("cell exit time never misses the first boundary crossing (1e5 cases)") {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int bad = 0;
  for (int c = 0; c < 100000; ++c) {
    const double lo = 3.0, w = 1.0 + 0.1 * u(gen), hi = lo + w;
    const double x = lo + w * u(gen);
    const double g = (c % 2) ? 1.0 : 0.0;
    double v = 4.0 * (u(gen) - 0.5);
    if (c % 10 == 0 && g > 0) v = std::sqrt(2.0 * g * (hi - x)) * (1.0 + 1e-9 * (u(gen) - 0.5));
    bool up = false;
    const double tau = cell_exit_time(x, v, g, lo, hi, up);
    // Brute force on a fine grid up to a bound on the exit time.
    const double T = g > 0 ? 2.0 * std::abs(v) / g + std::sqrt(2.0 * (x - lo + 2.0 * w) / g) + 1
                           : (std::abs(v) > 1e-12 ? 2.0 * w / std::abs(v) : 1e6);
    const int steps = 400;
    double first = never;
    for (int s = 1; s <= steps; ++s) {
      const double t = T * s / steps;
      const double z = x + v * t - 0.5 * g * t * t;
      if (z > hi + 1e-9 || z < lo - 1e-9) {
        first = t;
        break;
      }
    }
    if (first < never && !(tau <= first)) ++bad;
    if (tau < never) {
      const double z = x + v * tau - 0.5 * g * tau * tau;
      if (std::abs(z - (up ? hi : lo)) > 1e-9) ++bad;
      if (up && !(v - g * tau >= -1e-12)) ++bad;
    } else if (g > 0 || std::abs(v) > 1e-12) {
      ++bad;  // with gravity or motion the particle always leaves eventually
    }
  }
  CHECK(bad == 0);
}

TEST_CASE("line exit time raises no floating-point exception at rest (v = +0 and -0)") {
  // Inputs and results volatile: read at run time, and each result stored before the flags
  // are read (g++ does not implement FENV_ACCESS, so it could otherwise move the divisions
  // past fetestexcept).
  volatile double vp = 0.0, vm = -0.0, x = 0.25;
  volatile double a = 0.0, b = 0.0, c = 0.0;
  bool up = true;
  std::feclearexcept(FE_ALL_EXCEPT);
  a = line_exit_time(x, vp, 0.0, 1.0, up);
  b = line_exit_time(x, vm, 0.0, 1.0, up);
  c = line_exit_time(0.0, vp, 0.0, 1.0, up);  // on the boundary: 0 / 0 before
  const int raised = std::fetestexcept(FE_DIVBYZERO | FE_INVALID);
  CHECK(raised == 0);
  CHECK(a == never);
  CHECK(b == never);
  CHECK(c == never);
}

TEST_CASE("line exit time (g = 0) is cell_exit_time bit for bit, without branches (1e5 cases)") {
  // The branch-free kernel of the horizontal axes against the general one with g = 0 (itself
  // checked against brute force above): the same τ to the last bit and the same side, for
  // random positions inside, on and one ulp outside the cell, and v = ±0; for |v| ~ 1e-300
  // and for 1e-154 <= |v| < 2^-511 (v² subnormal) against distance / speed.
  std::mt19937_64 gen(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int bad = 0, finite = 0, compared = 0, at_rest = 0;
  for (int c = 0; c < 100000; ++c) {
    const double lo = std::floor(40.0 * u(gen)) * 1.0000001, w = 1.0000001, hi = lo + w;
    double x = lo + w * u(gen);
    if (c % 9 == 0) x = (c % 2) ? hi : lo;
    if (c % 11 == 0) x = std::nextafter((c % 2) ? hi : lo, (c % 4 < 2) ? -never : never);
    double v = 4.0 * (u(gen) - 0.5);
    if (c % 13 == 0) v = (c % 2) ? 0.0 : -0.0;
    const bool tiny = c % 17 == 0 || c % 19 == 0;
    if (c % 17 == 0) v *= 1e-300;
    else if (c % 19 == 0) v = std::copysign(1e-154 + 0.49e-154 * u(gen), v);
    bool up_line = false, up_cell = false;
    const double a = line_exit_time(x, v, lo, hi, up_line);
    const double b = cell_exit_time(x, v, 0.0, lo, hi, up_cell);
    if (tiny) {
      // |v| ~ 1e-300: v² underflows, so rise_time's 2d / (v + √(v²)) is 2d / v there (twice
      // the time); just below 2^-511, v² is subnormal and √(v²) no longer |v| exactly;
      // line_exit_time stays the exact distance / speed
      const double d = v > 0.0 ? hi - x : x - lo;
      const double exact = v == 0.0 ? never : (d > 0.0 ? d : 0.0) / std::abs(v);
      if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(exact)) ++bad;
      if (v != 0.0 && up_line != (v > 0.0)) ++bad;
      continue;
    }
    if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b)) ++bad;
    ++compared;
    if (v == 0.0) ++at_rest;
    if (b < never) {
      ++finite;
      if (up_line != up_cell) ++bad;
    }
  }
  CHECK(bad == 0);
  CHECK(compared > 80000);
  CHECK(finite == compared - at_rest);  // every moving particle leaves the cell
  CHECK(select_bits(true, 1.5, -2.0) == 1.5);
  CHECK(select_bits(false, 1.5, -2.0) == -2.0);
  CHECK(std::signbit(select_bits(true, -0.0, 0.0)));
  CHECK(select_bits(false, 0.0, never) == never);
}

namespace {
double h_of(double z, double v, double t0, const Plate& p, double g, double tau) {
  return z + v * tau - 0.5 * g * tau * tau - 0.5 - p.position(t0 + tau);
}
}  // namespace

TEST_CASE("plate at rest (Gamma = 0): conservative advancement gives the exact parabola root") {
  const Plate p{0.0, 0.0};
  // Particle centre at 3.5, v = 0: touches at z = 0.5 when 3 = τ²/2.
  const auto h = plate_time(3.5, 0.0, 0.0, p, 1.0, 0.5, never);
  CHECK(h.tau == doctest::Approx(std::sqrt(6.0)).epsilon(1e-14));
  CHECK(h.iterations <= 3);
  // Just bounced (h = 0, moving up at 2): next contact after 4 time units.
  const auto b = plate_time(0.5, 2.0, 0.0, p, 1.0, 0.5, never);
  CHECK(b.tau == doctest::Approx(4.0).epsilon(1e-13));
  // Horizon cuts the search.
  CHECK(plate_time(3.5, 0.0, 0.0, p, 1.0, 0.5, 2.0).tau == never);
}

TEST_CASE("plate prediction never misses a contact (1e5 random cases)") {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double g = 1.0;
  int bad_miss = 0, bad_root = 0, bad_pen = 0, contacts = 0, rehits = 0, resting = 0;
  long iters = 0;
  for (int c = 0; c < 100000; ++c) {
    const double Gamma = (c % 5 == 0) ? 2.84 : 60.0 * u(gen);
    const double S = 1.0 + 49.0 * u(gen);
    const double A = S / Gamma, om = Gamma / std::sqrt(S);
    const Plate p{A, om};
    const double t0 = 10.0 * u(gen);
    const double zp = p.position(t0), w = p.velocity(t0);
    double z, v;
    const int kind = c % 4;
    if (kind == 0) {  // anywhere above, random velocity
      z = zp + 0.5 + 3.0 * u(gen) * (2.0 * A + 0.5);
      v = 6.0 * (u(gen) - 0.5);
    } else if (kind == 1) {  // just after an impact, slowly separating: immediate re-hit
      z = zp + 0.5;
      v = w + 1e-3 * u(gen) * (c % 8 == 1 ? 1e-6 : 1.0);
      ++rehits;
    } else if (kind == 2) {  // resting on the plate (moving with it)
      z = zp + 0.5;
      v = w;
      ++resting;
    } else {  // grazing: a little above the plate, nearly co-moving
      z = zp + 0.5 + 1e-6 * u(gen);
      v = w + 1e-4 * (u(gen) - 0.3);
    }
    const double horizon = (c % 3 == 0) ? 0.2 / (om / 6.283) : 2.0 / (om / 6.283);
    const PlateHit hit = plate_time(z, v, t0, p, g, 0.5, horizon);
    iters += hit.iterations;
    const double end = hit.tau < never ? hit.tau : horizon;
    // Brute force over [0, end): h must not go below -1e-10 (a missed contact).
    const int steps = 400;
    const double hmin_allowed = -1e-10 - (g + Gamma) * std::pow(end / steps, 2) / 8.0 * 0.0;
    for (int s = 1; s < steps; ++s) {
      const double t = end * s / steps;
      if (h_of(z, v, t0, p, g, t) < hmin_allowed) {
        ++bad_miss;
        break;
      }
    }
    if (hit.tau < never) {
      ++contacts;
      const double h = h_of(z, v, t0, p, g, hit.tau);
      const double hd = v - g * hit.tau - p.velocity(t0 + hit.tau);
      if (std::abs(h) > 1e-10) ++bad_root;
      if (!(hd < 0.0)) ++bad_root;
    } else {
      if (h_of(z, v, t0, p, g, horizon) < -1e-10) ++bad_pen;
    }
  }
  CHECK(bad_miss == 0);
  CHECK(bad_root == 0);
  CHECK(bad_pen == 0);
  CHECK(contacts > 20000);
  CHECK(rehits > 0);
  CHECK(resting > 0);
  MESSAGE("mean bound iterations per plate prediction: " << double(iters) / 1e5);
}
