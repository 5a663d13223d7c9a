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


// Scheme M on the same case and grids. With the default floor (10⁻⁵) the tail above
// z ≈ 11.5 starts floored (uniform n, no pressure gradient) and falls onto the layer, as in
// scheme R; before the initial state was floored (Solver -> apply_initial_floors), M was
// advanced from sub-floor cells with primitives taken at the floor and blew up in one step
// (|u_z| ~ 10⁶ at the ceiling, T ~ 10¹⁴), which is why this test was once too slow to run.
TEST_CASE("hydrostatics (a), scheme M: the exact profile stays at rest for 20 time units") {
  using M2 = Solver<1, model::Spheres, scheme::Muscl, step::SspRk2>;
  const Drift fine = hydrostatic_drift<M2>(0.0625, 1e-16, 20.0);
  const Drift mid = hydrostatic_drift<M2>(0.125, 1e-16, 20.0);
  const Drift def = hydrostatic_drift<M2>(0.25, 1e-5, 20.0);
  MESSAGE("scheme M, where n > 1e-3: dz = 0.0625: max|u_z| " << fine.umax << ", profile change "
          << fine.dn << ", max|T-1| " << fine.tdev << "; dz = 0.125: " << mid.umax << ", "
          << mid.dn << ", " << mid.tdev << "; dz = 0.25 with the default floor: " << def.umax
          << ", " << def.dn << ", " << def.tdev);
  CHECK(fine.umax < 1e-3);
  CHECK(fine.dn < 1e-2);
  CHECK(fine.tdev < 1e-3);
  CHECK(mid.umax / fine.umax > 2.0);  // converging
  CHECK(mid.tdev / fine.tdev > 3.0);
  CHECK(std::isfinite(def.tdev));
  CHECK(def.tdev < 1.0);  // the floored tail falls and heats, but nothing blows up
}
