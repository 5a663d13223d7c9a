// Collision rules and restitution laws (physics.md §2.3, §2.4, §6.3).
#include <random>

#include <shaken/md/collide.hpp>
#include <shaken/md/restitution.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE("velocity-dependent restitution: limits, continuity, slow value") {
  restitution::VelocityDependent law{0.9, 1.0};
  CHECK(law(0.0) == 1.0);
  CHECK(law(2.0) == 0.9);
  CHECK(law(1.0) == doctest::Approx(0.9).epsilon(1e-15));
  CHECK(law(1.0 - 1e-12) == doctest::Approx(0.9).epsilon(1e-10));
  CHECK(law(0.5) == doctest::Approx(1.0 - 0.1 * std::pow(0.5, 0.75)).epsilon(1e-15));
  CHECK(law(0.5) == doctest::Approx(0.940540).epsilon(1e-6));
  CHECK_THROWS_AS((restitution::VelocityDependent{1.5, 1.0}.validate()), InvalidParameter);
  CHECK_THROWS_AS((restitution::VelocityDependent{0.9, 0.0}.validate()), InvalidParameter);
  CHECK_THROWS_AS((restitution::Constant{-0.1}.validate()), InvalidParameter);
  CHECK(restitution::Elastic{}(3.0) == 1.0);
}

TEST_CASE("head-on pair, |v_n| = 2 > v0 (physics.md 6.3)") {
  Vec<3> v1(0, 0, 1), v2(0, 0, -1), k(0, 0, -1);  // particle 1 below 2: k from 2 to 1
  const double e = 0.9;
  const auto o = collide_pair<3>(v1, v2, k, restitution::VelocityDependent{e, 1.0});
  REQUIRE(o.collided);
  CHECK(v1[2] == doctest::Approx(-e).epsilon(1e-15));
  CHECK(v2[2] == doctest::Approx(e).epsilon(1e-15));
  CHECK(v1[0] == 0.0);
  CHECK((v1 + v2).norm() == 0.0);
  CHECK(o.dissipated == doctest::Approx(0.25 * (1 - e * e) * 4).epsilon(1e-15));
  // Energy before 1, after e^2.
  CHECK(1.0 - 0.5 * (v1.squaredNorm() + v2.squaredNorm()) == doctest::Approx(o.dissipated));
}

TEST_CASE("slow collision |v_n| = 0.5 uses eps = 0.940540") {
  Vec<2> v1(0.3, 0.25), v2(0.3, -0.25), k(0, -1);
  const auto o = collide_pair<2>(v1, v2, k, restitution::VelocityDependent{0.9, 1.0});
  CHECK(o.eps == doctest::Approx(0.940540).epsilon(1e-6));
  CHECK(v1[1] == doctest::Approx(-0.25 * o.eps));
  CHECK(v1[0] == 0.3);  // tangential unchanged
}

TEST_CASE("plate: v_z = -3 at w = +1 gives 4.6, ceiling reflects with w = 0") {
  double vz = -3.0;
  const auto o = collide_wall(vz, 1.0, 1.0, restitution::VelocityDependent{0.9, 1.0});
  CHECK(o.collided);
  CHECK(vz == doctest::Approx(4.6).epsilon(1e-15));
  CHECK(o.impulse == doctest::Approx(7.6));
  CHECK(o.dissipated == doctest::Approx(0.5 * (1 - 0.81) * 16));
  CHECK(o.work == doctest::Approx(0.5 * (4.6 * 4.6 - 9.0) + o.dissipated));
  double up = 2.0;
  const auto c = collide_wall(up, 0.0, -1.0, restitution::Constant{0.5});
  CHECK(c.collided);
  CHECK(up == -1.0);
  double away = 2.0;  // moving away from the plate: nothing happens
  CHECK_FALSE(collide_wall(away, 1.0, 1.0, restitution::Elastic{}).collided);
  CHECK(away == 2.0);
}

TEST_CASE_TEMPLATE("random oblique collisions: momentum, energy loss, tangential parts", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  std::mt19937_64 gen(42 + d);
  std::normal_distribution<double> n01;
  restitution::VelocityDependent law{0.9, 1.0};
  for (int c = 0; c < 20000; ++c) {
    Vec<d> vi, vj, k;
    for (int a = 0; a < d; ++a) {
      vi[a] = n01(gen) * (c % 3 + 0.1);
      vj[a] = n01(gen);
      k[a] = n01(gen);
    }
    k.normalize();
    const Vec<d> pi = vi, pj = vj;
    const double vn = (vi - vj).dot(k);
    const auto o = collide_pair<d>(vi, vj, k, law);
    if (vn >= 0.0) {
      CHECK_FALSE(o.collided);
      CHECK(vi == pi);
      continue;
    }
    CHECK(((vi + vj) - (pi + pj)).norm() <= 1e-14 * (1.0 + (pi - pj).norm()));
    const double e0 = 0.5 * (pi.squaredNorm() + pj.squaredNorm());
    const double e1 = 0.5 * (vi.squaredNorm() + vj.squaredNorm());
    CHECK(e0 - e1 == doctest::Approx(0.25 * (1 - o.eps * o.eps) * vn * vn).epsilon(1e-9).scale(e0));
    // Tangential parts unchanged, normal part reversed and scaled by eps.
    const Vec<d> ti = vi - vi.dot(k) * k, t0 = pi - pi.dot(k) * k;
    CHECK((ti - t0).norm() <= 1e-13 * (1.0 + pi.norm()));
    CHECK((vi - vj).dot(k) == doctest::Approx(-o.eps * vn).epsilon(1e-12).scale(1.0));
    CHECK(o.eps == doctest::Approx(law(-vn)));
  }
}
