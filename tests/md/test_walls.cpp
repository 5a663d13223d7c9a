// The walls policies alone (md/walls/): walls::PlateCeiling's events against analytic
// contact times and collision rules, walls::Periodic's absence of events, their
// validation, and the WallsPolicy concept, in every dimension (each is configured from
// the Params of that dimension).
#include <cmath>

#include <shaken/core/error.hpp>
#include <shaken/md/walls/concept.hpp>
#include <shaken/md/walls/periodic.hpp>
#include <shaken/md/walls/plate_ceiling.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

namespace {
template <int d>
Params<d, restitution::Elastic> params(double height, Plate plate, double gravity) {
  Params<d, restitution::Elastic> p;
  std::array<double, d - 1> box{};
  for (auto& b : box) b = 6.0;
  p.layer = Layer<d>::with_particles(box, height, 1);
  p.plate = plate;
  p.gravity = gravity;
  return p;
}
}  // namespace

static_assert(WallsPolicy<walls::PlateCeiling, 3, restitution::Elastic>);
static_assert(WallsPolicy<walls::Periodic, 2, restitution::Constant>);
static_assert(!WallsPolicy<double, 3, restitution::Elastic>);
static_assert(!WallsPolicy<restitution::Elastic, 1, restitution::Elastic>);

TEST_CASE_TEMPLATE("plate and ceiling: contact times, collisions, potential", D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  walls::PlateCeiling w;
  w.configure(params<d>(5.0, Plate{0.0, 0.0}, 1.0));
  CHECK(w.top_contact() == 4.5);
  CHECK(w.floor() == 0.0);
  // 2 + 3t - t²/2 = 4.5  ->  t = 1 (the first root)
  CHECK(w.top_time(2.0, 3.0, 1.0) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(w.top_time(2.0, -3.0, 1.0) == never);  // falling away
  CHECK(w.top_time(2.0, 2.0, 1.0) == never);   // turns at 4 < 4.5
  // static plate: 3 - t²/2 = 0.5  ->  t = √5
  CHECK(w.bottom_time(3.0, 0.0, 0.0, 1.0, never) == doctest::Approx(std::sqrt(5.0)).epsilon(1e-10));
  CHECK(w.bottom_time(3.0, 0.0, 0.0, 1.0, 2.0) == never);  // not before the horizon
  // elastic ceiling reverses v_z; the plate reflects in its own frame
  double vz = 2.0;
  const WallOutcome top = w.collide_top(vz, 0.0, restitution::Elastic{});
  CHECK(top.collided);
  CHECK(vz == -2.0);
  CHECK(top.impulse == -4.0);
  CHECK(w.potential(2.5, 1.0) == 2.5);
}

TEST_CASE_TEMPLATE("the moving plate: its motion, floor and collision in its frame", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  const Plate plate{0.3, 2.0};
  walls::PlateCeiling w;
  w.configure(params<d>(8.0, plate, 1.0));
  CHECK(w.plate().amplitude == 0.3);
  CHECK(w.plate().omega == 2.0);
  CHECK(w.floor() == doctest::Approx(0.6));
  const double t = 0.4, u = 0.3 * 2.0 * std::sin(2.0 * t);  // plate velocity at t
  double vz = -1.0;
  const WallOutcome o = w.collide_bottom(vz, t, restitution::Constant{0.5, 0.0});
  CHECK(o.collided);
  CHECK(vz == doctest::Approx(u - 0.5 * (-1.0 - u)).epsilon(1e-15));  // v' = u − e (v − u)
  // the contact found is one: z(τ) − 0.5 = z_p(τ)
  const double tau = w.bottom_time(2.0, 0.0, 0.0, 1.0, never);
  REQUIRE(tau < never);
  CHECK(2.0 - 0.5 * tau * tau - 0.5 == doctest::Approx(plate.position(tau)).epsilon(1e-9));
}

TEST_CASE_TEMPLATE("plate and ceiling: the ceiling must clear the plate by a diameter", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  CHECK_NOTHROW(walls::PlateCeiling::validate(params<d>(2.7, Plate{0.8, 1.0}, 1.0)));
  CHECK_THROWS_AS(walls::PlateCeiling::validate(params<d>(2.6, Plate{0.8, 1.0}, 1.0)),
                  InvalidParameter);
}

TEST_CASE_TEMPLATE("periodic box: no wall events, no potential, no gravity or plate", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  walls::Periodic w;
  w.configure(params<d>(6.0, Plate{}, 0.0));
  CHECK(w.top_contact() == never);
  CHECK(w.top_time(5.9, 10.0, 0.0) == never);
  CHECK(w.bottom_time(0.1, -10.0, 0.0, 0.0, never) == never);
  CHECK(w.potential(3.0, 1.0) == 0.0);
  CHECK(w.floor() == 0.0);
  CHECK(w.plate().amplitude == 0.0);
  CHECK_NOTHROW(walls::Periodic::validate(params<d>(6.0, Plate{0.0, 3.0}, 0.0)));
  CHECK_THROWS_AS(walls::Periodic::validate(params<d>(6.0, Plate{}, 1.0)), InvalidParameter);
  CHECK_THROWS_AS(walls::Periodic::validate(params<d>(6.0, Plate{0.1, 3.0}, 0.0)),
                  InvalidParameter);
}
