// Hydrostatic equilibrium (physics.md §6.9): e = 1, adiabatic walls, static gravity, the
// 1-D column. The exact isothermal profile solves T d(nZ)/dz = -n g with ∫ n dz = M; it
// is computed here independently (RK4 + bisection on n(0)) and checked against the
// document's numbers before the solver is compared with it.
#include <cmath>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

#include "hydrostatic_profile.hpp"
#include "shaken/hydro.hpp"

using namespace shaken::hydro;

using namespace hydrostatic;

TEST_CASE("exact isothermal profiles reproduce physics.md 6.9") {
  const Profile p = equilibrium(M, 1.0, 40.0);
  CHECK(p.n[0] == doctest::Approx(0.787616).epsilon(2e-6));
  CHECK(pi * p.n[0] / 6.0 == doctest::Approx(0.412395).epsilon(2e-6));
  CHECK(at(p, 2.0) == doctest::Approx(0.697262).epsilon(2e-6));
  CHECK(at(p, 5.0) == doctest::Approx(0.501053).epsilon(2e-6));
  CHECK(p.zcm == doctest::Approx(3.776529).epsilon(2e-6));
  const Profile q = equilibrium(M, 10.0, 320.0);
  CHECK(q.n[0] == doctest::Approx(0.269746).epsilon(2e-6));
  CHECK(q.zcm == doctest::Approx(14.12734).epsilon(2e-6));
  // p(0) = n(0) T Z(0) = M g
  const double nu0 = pi * p.n[0] / 6.0;
  CHECK(p.n[0] * (1 + 4 * nu0 / (1 - std::pow(nu0 / 0.65, a))) == doctest::Approx(M).epsilon(1e-5));
}

// Why Δz = 0.0625 and a floor below the profile: see hydrostatic_profile.hpp.
TEST_CASE("hydrostatics (a): the exact profile stays at rest for 20 time units") {
  const Drift fine = hydrostatic_drift(0.0625, 1e-16, 20.0);
  const Drift mid = hydrostatic_drift(0.125, 1e-16, 20.0);
  const Drift def = hydrostatic_drift(0.25, 1e-5, 20.0);
  MESSAGE("where n > 1e-3: dz = 0.0625: max|u_z| " << fine.umax << ", profile change " << fine.dn
          << ", max|T-1| " << fine.tdev << "; dz = 0.125: " << mid.umax << ", " << mid.dn
          << ", " << mid.tdev << "; dz = 0.25 with the default floor: " << def.umax << ", "
          << def.dn << ", " << def.tdev);
  CHECK(fine.umax < 1e-3);
  CHECK(fine.dn < 1e-2);
  CHECK(fine.tdev < 1e-3);
  CHECK(mid.dn / fine.dn > 3.0);  // second order
}


