// Cell list and initial state.
#include <cmath>
#include <random>
#include <set>

#include <shaken/core/layer.hpp>
#include <shaken/md/cells.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/pour.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

TEST_CASE("cell list: widths >= sigma, wrap shifts, neighbours cover every contact") {
  CellList<3> c({22.0, 22.0, 320.0}, {true, true, false}, 3);
  for (int a = 0; a < 3; ++a) CHECK(c.width(a) >= 1.0);
  CHECK(c.cells(0) == 21);
  CHECK(c.cells(2) == 319);
  c.insert(0, {0, 5, 0});
  c.insert(1, {20, 5, 0});  // periodic neighbour of particle 0 along x
  c.insert(2, {10, 10, 10});
  std::set<int> seen;
  double shiftx = 0.0;
  c.for_neighbours({0, 5, 0}, [&](int j, const Vec<3>& s) {
    seen.insert(j);
    if (j == 1) shiftx = s[0];
  });
  CHECK(seen == std::set<int>{0, 1});
  CHECK(shiftx == -22.0);
  CHECK(c.move(1, 0, 1) == -22.0);  // crossing x = L wraps to cell 0
  CHECK(c.coord(1)[0] == 0);
  CHECK(c.move(1, 0, -1) == 22.0);
  CHECK_THROWS_AS((CellList<2>({2.5, 10.0}, {true, false}, 1)), InvalidParameter);
}

TEST_CASE("cell list: the minimum image is the nearest image (1e5 separations)") {
  // Against the images dx + kL, k = -3 … 3, searched by brute force: the same magnitude
  // (ties at exactly ±L/2 may go either way) and an integer number of box lengths away.
  CellList<3> c({22.0, 7.3, 320.0}, {true, true, false}, 1);
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  int bad = 0;
  for (int n = 0; n < 100000; ++n) {
    const int a = n % 2;
    const double L = c.length(a), dx = L * u(gen);
    double best = dx;
    for (int k = -3; k <= 3; ++k)
      if (std::abs(dx + k * L) < std::abs(best)) best = dx + k * L;
    const double m = c.minimum_image(a, dx);
    const double k = (m - dx) / L;
    if (std::abs(std::abs(m) - std::abs(best)) > 1e-12 * L) ++bad;
    if (std::abs(k - std::round(k)) > 1e-12) ++bad;
  }
  CHECK(bad == 0);
  CHECK(c.minimum_image(0, 0.0) == 0.0);
  CHECK(c.minimum_image(0, 21.0) == doctest::Approx(-1.0).epsilon(1e-15));
  CHECK(c.minimum_image(1, -7.0) == doctest::Approx(0.3).epsilon(1e-14));
}

TEST_CASE_TEMPLATE("cell list: wraps_around(c) iff a shift of c's neighbourhood is non-zero", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int Dim = D::value;
  // every cell of a small box, the last axis periodic or walled
  for (const bool periodic_last : {true, false}) {
    std::array<double, Dim> len{};
    std::array<bool, Dim> per{};
    for (int a = 0; a < Dim; ++a) {
      len[a] = 3.5 + a;  // 3 (the fewest a periodic axis may have), 4, 5 cells
      per[a] = a < Dim - 1 || periodic_last;
    }
    const CellList<Dim> c(len, per, 0);
    int n_wrap = 0, n_cells = 0;
    std::array<int, Dim> x{};
    for (;;) {
      bool shifted = false;
      c.for_neighbour_cells(x, [&](int, const Vec<Dim>& s) { shifted |= s.cwiseAbs().sum() > 0.0; });
      for (int axis = 0; axis < Dim; ++axis)
        for (const int dir : {-1, 1})
          c.for_slab_cells(x, axis, dir, [&](int, const Vec<Dim>& s) {
            CHECK((s.cwiseAbs().sum() == 0.0 || c.wraps_around(x)));
          });
      CHECK(c.wraps_around(x) == shifted);
      n_wrap += shifted;
      ++n_cells;
      int a = 0;
      while (a < Dim && ++x[a] == c.cells(a)) x[a++] = 0;
      if (a == Dim) break;
    }
    int interior = 1, all = 1;
    for (int a = 0; a < Dim; ++a) {
      all *= c.cells(a);
      interior *= per[a] ? c.cells(a) - 2 : c.cells(a);
    }
    CHECK(n_cells == all);
    CHECK(n_wrap == all - interior);
  }
}

TEST_CASE_TEMPLATE("pour: N from H, no overlap, zero momentum, exact T0, seeded", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  std::array<double, d - 1> box{};
  box.fill(12.0);
  const auto layer = Layer<d>::from_poured_depth(box, 80.0, 4.3);
  PourOptions o;
  o.seed = 17;
  o.floor = 0.3;
  const auto ps = pour<d>(layer, o);
  CHECK(static_cast<std::int64_t>(ps.size()) == layer.N);
  const auto rep = check_configuration<d>(ps, 0.0, layer, Plate{0.15, 1.0}, 1.0, false);
  CHECK(rep.ok(0.0));
  CHECK(rep.max_overlap <= -0.05 + 1e-12);
  Vec<d> m = Vec<d>::Zero();
  double ke = 0.0;
  for (const auto& p : ps) {
    m += p.v;
    ke += p.v.squaredNorm();
  }
  CHECK(m.norm() < 1e-10);
  CHECK(ke / (d * (layer.N - 1)) == doctest::Approx(1.0).epsilon(1e-12));
  const auto again = pour<d>(layer, o);
  CHECK(again[layer.N / 2].v == ps[layer.N / 2].v);
  o.seed = 18;
  CHECK(pour<d>(layer, o)[0].v != ps[0].v);
  // Too many particles for the box: InvalidParameter.
  auto full = layer;
  full.N = 100000;
  CHECK_THROWS_AS(pour<d>(full, o), InvalidParameter);
}

TEST_CASE("pour in a periodic box at packing fraction 0.5 (3-D) fits without overlap") {
  const double N = 4096, nu = 0.5;
  const double L = std::cbrt(N * DimTraits<3>::particle_volume() / nu);
  const auto layer = Layer<3>::with_particles({L, L}, L, 4096);
  PourOptions o;
  o.periodic_vertical = true;
  const auto ps = pour<3>(layer, o);
  CHECK(check_configuration<3>(ps, 0.0, layer, Plate{}, 0.0, true).ok(0.0));
}
