// The same Solver template on 1-D, 2-D and 3-D grids: a laterally uniform 3-D (and 2-D)
// run reproduces the 1-D column run to round-off; the SIMD path equals the scalar path.
#include <cmath>
#include <type_traits>

#include <doctest/doctest.h>

#include "shaken/hydro.hpp"

using namespace shaken::hydro;

namespace {
template <int D>
Params<D, model::Spheres> uniform_layer_params() {
  Params<D, model::Spheres> p;
  p.shaking = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  p.Lz = 40.0;
  p.dz = 0.25;
  p.initial = InitialLayer{false};  // no lateral noise
  for (int a = 0; a < D - 1; ++a) {
    p.box[a] = 6.0;
    p.dx[a] = 2.0;  // 3 columns per horizontal axis
  }
  return p;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b, double scale) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max(m, std::abs(a[i] - b[i]) / (std::abs(b[i]) + scale));
  return m;
}
}  // namespace

TEST_CASE("2-D and 3-D solvers are instantiations of the one Solver template") {
  using S2 = Solver<2, model::Spheres>;
  using S3 = Solver<3, model::Spheres>;
  static_assert(std::is_same_v<S2::Engine, detail::ReferenceEngine<2, model::Spheres>>);
  static_assert(std::is_same_v<S3::Engine, detail::ReferenceEngine<3, model::Spheres>>);
  static_assert(S3::particle_dim == 3 && S3::grid_dim == 3 && ReferenceColumn::grid_dim == 1);
  CHECK(S2::particle_dim == ReferenceColumn::particle_dim);
}

TEST_CASE("laterally uniform 2-D and 3-D runs equal the 1-D column for 1000 steps") {
  ReferenceColumn s1(uniform_layer_params<1>());
  Solver<2, model::Spheres> s2(uniform_layer_params<2>());
  Solver<3, model::Spheres> s3(uniform_layer_params<3>());
  for (int i = 0; i < 1000; ++i) {
    s1.step();
    s2.step();
    s3.step();
  }
  // the step sizes come from max-reductions over more nodes: equal to round-off
  CHECK(s2.time() == doctest::Approx(s1.time()).epsilon(1e-14));
  CHECK(s3.time() == doctest::Approx(s1.time()).epsilon(1e-14));
  const auto h1 = s1.profile(), h2 = s2.profile(), h3 = s3.profile();
  const double dn3 = max_rel_diff(h3.n, h1.n, 1e-12), dT3 = max_rel_diff(h3.T, h1.T, 1e-12);
  const double du3 = max_rel_diff(h3.u_z, h1.u_z, 1e-6);
  const double dn2 = max_rel_diff(h2.n, h1.n, 1e-12);
  MESSAGE("after 1000 steps (t - t0 = " << s1.time() - s1.start_time() << "): 3-D vs 1-D max rel. diff n "
          << dn3 << ", T " << dT3 << ", u_z " << du3 << "; 2-D vs 1-D n " << dn2);
  CHECK(dn3 < 1e-12);
  CHECK(dT3 < 1e-12);
  CHECK(du3 < 1e-12);
  CHECK(dn2 < 1e-12);
  // and the 3-D run stayed laterally uniform: horizontal velocities are exactly zero
  for (double v : s3.state().fields[1]) REQUIRE(v == 0.0);
  for (double v : s3.state().fields[2]) REQUIRE(v == 0.0);
}

TEST_CASE("SIMD path equals the scalar path (1-D column and 3-D box)") {
  auto p = reference_params<1>(8.0, 56.5);
  p.Lz = 40.0;
  p.dz = 0.25;
  Solver<1, model::Spheres, scheme::Reference> a(p);
  Solver<1, model::Spheres, scheme::ReferenceScalar> b(p);
  for (int i = 0; i < 1000; ++i) {
    a.step();
    b.step();
  }
  const auto ha = a.profile(), hb = b.profile();
  const double dn = max_rel_diff(ha.n, hb.n, 1e-12), dT = max_rel_diff(ha.T, hb.T, 1e-12);
  MESSAGE("SIMD vs scalar, 1000 steps: max rel. diff n " << dn << ", T " << dT);
  // xsimd's exp/log (in χ's power and the smoothing weight) differ from libm by a few ulp
  CHECK(dn < 1e-9);
  CHECK(dT < 1e-9);
  // 3-D, with seeded lateral noise, horizontal derivatives live
  Params<3, model::Spheres> q;
  q.shaking = p.shaking;
  q.Lz = 20.0;
  q.dz = 0.25;
  q.box = {6.0, 8.0};
  Solver<3, model::Spheres, scheme::Reference> c(q);
  Solver<3, model::Spheres, scheme::ReferenceScalar> d(q);
  for (int i = 0; i < 200; ++i) {
    c.step();
    d.step();
  }
  for (int f = 0; f < 5; ++f) {
    const auto& x = c.state().fields[f];
    const auto& y = d.state().fields[f];
    double m = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      m = std::max(m, std::abs(x[i] - y[i]) / (std::abs(y[i]) + 1e-6));
    CAPTURE(f);
    CHECK(m < 1e-9);
  }
}

TEST_CASE("scheme R: two and five threads give the one-thread state bit for bit (3-D, lateral noise)") {
  Params<3, model::Spheres> q;
  q.shaking = shaken::Shaking::from_S_Gamma(8.0, 2.84, 4.30);
  q.Lz = 20.0;
  q.dz = 0.25;
  q.box = {6.0, 8.0};
  q.threads = 1;
  Solver<3, model::Spheres, scheme::Reference> one(q);
  q.threads = 2;
  Solver<3, model::Spheres, scheme::Reference> two(q);
  q.threads = 5;  // 3 x 4 columns: unequal shares (3, 3, 2, 2, 2), more threads than cores
  Solver<3, model::Spheres, scheme::Reference> five(q);
  for (int i = 0; i < 300; ++i) {
    one.step();
    two.step();
    five.step();
  }
  for (const auto* s : {&two, &five}) {
    for (int f = 0; f < 5; ++f) {
      CAPTURE(f);
      CHECK(one.state().fields[f] == s->state().fields[f]);
    }
    CHECK(one.state().dt == s->state().dt);
    CHECK(one.column_mass() == s->column_mass());
    CHECK(one.diagnostics().density_floor.count == s->diagnostics().density_floor.count);
    CHECK(one.diagnostics().density_floor.first_cell == s->diagnostics().density_floor.first_cell);
    CHECK(one.diagnostics().negative_T.count == s->diagnostics().negative_T.count);
  }
  CHECK(one.diagnostics().density_floor.count > 0);  // the floor path was exercised
}

TEST_CASE("scheme M: laterally uniform 3-D run equals the 1-D column and conserves mass") {
  using M1 = Solver<1, model::Spheres, scheme::Muscl, step::SspRk2>;
  using M3 = Solver<3, model::Spheres, scheme::Muscl, step::SspRk2>;
  auto p1 = uniform_layer_params<1>();
  auto p3 = uniform_layer_params<3>();
  p1.muscl.density_floor = p3.muscl.density_floor = 1e-12;  // floors never act here
  // the multi-D stable step counts the horizontal sound crossing too: cap both runs at a
  // common step so that they take identical steps
  p1.muscl.dt_max = p3.muscl.dt_max = 1e-4;
  M1 s1(p1);
  M3 s3(p3);
  const double m0 = s1.column_mass();
  double drift = 0.0;
  for (int i = 0; i < 300; ++i) {
    s1.step();
    s3.step();
    drift = std::max(drift, std::abs(s1.column_mass() / m0 - 1.0));
  }
  const auto h1 = s1.profile(), h3 = s3.profile();
  const double dn = max_rel_diff(h3.n, h1.n, 1e-12), dT = max_rel_diff(h3.T, h1.T, 1e-12);
  MESSAGE("scheme M after 300 steps: 3-D vs 1-D n " << dn << ", T " << dT
          << "; largest column-mass drift " << drift << ", floor hits "
          << s1.diagnostics().density_floor.count);
  CHECK(s1.diagnostics().density_floor.count == 0);
  CHECK(drift < 1e-12);
  CHECK(dn < 1e-11);
  CHECK(dT < 1e-11);
  CHECK(std::abs(s3.column_mass() / m0 - 1.0) < 1e-12);
}

TEST_CASE("scheme M in 3-D with lateral noise conserves mass and stays finite") {
  using M3 = Solver<3, model::Spheres, scheme::Muscl, step::SspRk3>;
  Params<3, model::Spheres> q;
  q.shaking = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  q.Lz = 20.0;
  q.dz = 0.25;
  q.box = {6.0, 8.0};
  q.muscl.density_floor = 1e-12;
  M3 s(q);
  const double m0 = s.column_mass();
  for (int i = 0; i < 200; ++i) s.step();
  CHECK(s.diagnostics().density_floor.count == 0);
  CHECK(std::abs(s.column_mass() / m0 - 1.0) < 1e-12);
  // lateral structure is present and evolves
  const auto& n = s.state().fields[0];
  const std::size_t nz = static_cast<std::size_t>(s.grid().nz());
  CHECK(n[10] != n[nz + 10]);
}

namespace {
/// Solver::primitive_field against the state itself: the stored fields (scheme R keeps
/// primitives) or the conserved ones (scheme M: n u_a and E = n (|u|^2/2 + c_v T), c_v = 3/2
/// for spheres), point by point in the grid's linear order, on a layer with lateral noise.
template <class S>
void check_primitive_fields(S& s, bool conserved) {
  using Fi = FieldIndex<S::grid_dim>;
  for (int i = 0; i < 40; ++i) s.step();
  const auto& U = s.state().fields;
  const auto n = s.primitive_field(Fi::n), T = s.primitive_field(Fi::T);
  std::vector<std::vector<double>> u;
  for (int a = 0; a < S::grid_dim; ++a) u.push_back(s.primitive_field(Fi::u0 + a));
  double worst = 0.0, spread = 0.0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double k = 0.0;
    for (int a = 0; a < S::grid_dim; ++a) {
      const double m = conserved ? n[i] * u[a][i] : u[a][i];
      worst = std::max(worst, std::abs(m - U[Fi::u0 + a][i]) / (std::abs(U[Fi::u0 + a][i]) + 1e-12));
      k += u[a][i] * u[a][i];
    }
    const double e = conserved ? n[i] * (0.5 * k + 1.5 * T[i]) : T[i];
    worst = std::max(worst, std::abs(e - U[Fi::T][i]) / std::abs(U[Fi::T][i]));
    worst = std::max(worst, std::abs(n[i] - U[Fi::n][i]) / U[Fi::n][i]);
    spread = std::max(spread, std::abs(n[i] - n[i % static_cast<std::size_t>(s.grid().nz())]));
  }
  CAPTURE(S::grid_dim);
  CHECK(worst < 1e-13);
  if (S::grid_dim > 1) CHECK(spread > 0.0);  // the columns differ: the layout is tested
}
}  // namespace

TEST_CASE("primitive_field: n, u and T of every point, both schemes, 1-D to 3-D") {
  auto noisy = [](auto p) {
    p.initial = InitialLayer{true};
    return p;
  };
  ReferenceColumn r1(uniform_layer_params<1>());
  Solver<2, model::Spheres> r2(noisy(uniform_layer_params<2>()));
  Solver<3, model::Spheres> r3(noisy(uniform_layer_params<3>()));
  check_primitive_fields(r1, false);
  check_primitive_fields(r2, false);
  check_primitive_fields(r3, false);
  Solver<1, model::Spheres, scheme::Muscl, step::SspRk2> m1(uniform_layer_params<1>());
  Solver<3, model::Spheres, scheme::Muscl, step::SspRk2> m3(noisy(uniform_layer_params<3>()));
  check_primitive_fields(m1, true);
  check_primitive_fields(m3, true);
}

namespace {
/// Scheme M with 1, 2 and 5 threads on a layer with lateral noise, the optional smoothing
/// and a density floor that acts: every field and counter equal bit for bit.
template <int D, class Stepper>
void check_muscl_threads() {
  using S = Solver<D, model::Spheres, scheme::Muscl, Stepper>;
  Params<D, model::Spheres> q;
  q.shaking = shaken::Shaking::from_S_Gamma(8.0, 2.84, 4.30);
  q.Lz = 20.0;
  q.dz = 0.25;
  if constexpr (D == 3) {
    q.box = {6.0, 8.0};  // 3 x 4 columns: unequal shares (3, 3, 2, 2, 2) over five threads
  } else {
    q.box = {9.0};
    q.dx = {1.0};  // one line of 9 columns, cut into one segment per thread
  }
  q.muscl.smoothing = true;
  q.muscl.density_floor = 2e-3;  // acts in the dilute top
  q.threads = 1;
  S one(q);
  q.threads = 2;
  S two(q);
  q.threads = 5;  // more threads than cores
  S five(q);
  for (int i = 0; i < 60; ++i) {
    one.step();
    two.step();
    five.step();
  }
  for (auto* s : {&two, &five}) {
    for (int f = 0; f < D + 2; ++f) {
      CAPTURE(f);
      CHECK(one.state().fields[f] == s->state().fields[f]);
    }
    CHECK(one.state().dt == s->state().dt);
    CHECK(one.state().plate_stress_integral == s->state().plate_stress_integral);
    CHECK(one.wall_stress().plate == s->wall_stress().plate);
    CHECK(one.diagnostics().density_floor.count == s->diagnostics().density_floor.count);
    CHECK(one.diagnostics().density_floor.first_cell == s->diagnostics().density_floor.first_cell);
    CHECK(one.diagnostics().negative_T.count == s->diagnostics().negative_T.count);
    CHECK(one.engine().floor_mass_added() == s->engine().floor_mass_added());
  }
  CHECK(one.diagnostics().density_floor.count > 0);  // the floor path was exercised
}
}  // namespace

TEST_CASE("scheme M: two and five threads give the one-thread state bit for bit (2-D and 3-D, both steppers)") {
  check_muscl_threads<2, step::SspRk2>();
  check_muscl_threads<3, step::SspRk2>();
  check_muscl_threads<2, step::Ars222>();
  check_muscl_threads<3, step::Ars222>();
}
