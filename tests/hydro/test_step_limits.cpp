// What set each step's Δt (hydro/step_limits.hpp): the classification alone, then the counts
// the solvers keep (Diagnostics::step_limits), checked against steps forced to one limit.
#include <doctest/doctest.h>

#include <limits>

#include "shaken/hydro.hpp"

using namespace shaken::hydro;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

Params<1, model::Spheres> short_column() {
  auto p = reference_params<1>(8.0, 56.5);
  p.Lz = 40.0;
  p.dz = 0.25;
  return p;
}
using MusclColumn = Solver<1, model::Spheres, scheme::Muscl, step::SspRk2>;
using ImexColumn = Solver<1, model::Spheres, scheme::Muscl, step::Ars222>;
}  // namespace

TEST_CASE("smallest_limit: the smallest of the three stable limits, or the cap below them") {
  CHECK(smallest_limit(1.0, 2.0, 3.0, 10.0) == StepLimit::advective);
  CHECK(smallest_limit(2.0, 1.0, 3.0, 10.0) == StepLimit::diffusive);
  CHECK(smallest_limit(3.0, 2.0, 1.0, 10.0) == StepLimit::cooling);
  CHECK(smallest_limit(3.0, 2.0, 1.0, 0.5) == StepLimit::cap);
  CHECK(smallest_limit(1.0, inf, inf, inf) == StepLimit::advective);  // an IMEX column
  CHECK(smallest_limit(1.0, 1.0, 1.0, 1.0) == StepLimit::advective);  // ties: enum order
  CHECK(smallest_limit(2.0, 1.0, 1.0, 1.0) == StepLimit::diffusive);
}

TEST_CASE("controller_limit: scheme R's controller, its clamps and the landing") {
  // stable limits A = 1e-3, D = 2e-3, G = 3e-3; dt_min 1e-5, dt_max 2e-3
  const double A = 1e-3, D = 2e-3, G = 3e-3, lo = 1e-5, hi = 2e-3;
  CHECK(controller_limit(A, D, G, lo, hi, A, false) == StepLimit::advective);
  CHECK(controller_limit(D, A, G, lo, hi, A, false) == StepLimit::diffusive);
  CHECK(controller_limit(G, D, A, lo, hi, A, false) == StepLimit::cooling);
  CHECK(controller_limit(A, D, G, lo, hi, A, true) == StepLimit::landing);
  CHECK(controller_limit(A, D, G, lo, hi, 0.5 * A, false) == StepLimit::growth);
  CHECK(controller_limit(A, D, G, lo, 5e-4, 5e-4, false) == StepLimit::cap);
  CHECK(controller_limit(1e-7, D, G, lo, hi, lo, false) == StepLimit::floor);
}

TEST_CASE("every step is counted once, by the limit that set it") {
  SUBCASE("scheme R: the controller grows from dt_initial, then a stable limit binds") {
    auto p = short_column();
    ReferenceColumn s(p);
    s.step();
    // dt_initial is far below every limit: the first steps are growth-limited
    CHECK(s.diagnostics().step_limits[StepLimit::growth] == 1);
    for (int i = 0; i < 2000; ++i) s.step();
    const auto& c = s.diagnostics().step_limits;
    CHECK(c.total() == s.steps());
    CHECK(c[StepLimit::landing] == 0);  // step() never lands
    CHECK(c[StepLimit::advective] + c[StepLimit::diffusive] + c[StepLimit::cooling] > 0);
  }
  SUBCASE("scheme R: a cap below the stable limits sets every step once the controller reaches it") {
    auto p = short_column();
    p.reference.dt_min = 1e-7;
    p.reference.dt_initial = p.reference.dt_max = 1e-6;
    ReferenceColumn s(p);
    for (int i = 0; i < 100; ++i) s.step();
    CHECK(s.diagnostics().step_limits[StepLimit::cap] == 100);
  }
  SUBCASE("scheme M: a cap below the stable limits sets every step") {
    auto p = short_column();
    p.muscl.dt_max = 1e-7;
    MusclColumn s(p);
    for (int i = 0; i < 50; ++i) s.step();
    CHECK(s.diagnostics().step_limits[StepLimit::cap] == 50);
    CHECK(s.diagnostics().step_limits.total() == 50);
  }
  SUBCASE("landing: each stop inside a step shortens exactly that step") {
    auto p = short_column();
    MusclColumn s(p);
    const double f = p.shaking->frequency;
    for (int j = 1; j <= 16; ++j) s.advance_to(s.start_time() + (j / 8.0) / f);
    const auto& c = s.diagnostics().step_limits;
    CHECK(c.total() == s.steps());
    CHECK(c[StepLimit::landing] == 16);  // Δt ≪ 1/(8f): no stop falls on a step's end
  }
  SUBCASE("IMEX in a column: no explicit diffusive limit") {
    auto p = short_column();
    ImexColumn s(p);
    MusclColumn e(p);
    for (int i = 0; i < 500; ++i) s.step(), e.step();
    CHECK(s.diagnostics().step_limits[StepLimit::diffusive] == 0);
    CHECK(s.diagnostics().step_limits.total() == 500);
    // the same column stepped explicitly is held by it (the initial dense, cold layer)
    CHECK(e.diagnostics().step_limits[StepLimit::diffusive] > 0);
  }
}
