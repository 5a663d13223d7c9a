#include <doctest/doctest.h>

#include "shaken/core/layer.hpp"
#include "test_util.hpp"

using shaken::Layer;

TEST_CASE("reference layer: H = 4.30 in a 22 x 22 box holds N = 2311 spheres") {
  const auto l = Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, 4.30);
  CHECK(l.N == 2311);
  // N = round(15 * 484 / pi) (physics.md §6.1) and m_t = N pi / (6 C) ≈ 2.5.
  CHECK(l.N == std::llround(15.0 * 484.0 / M_PI));
  CHECK(l.mass_holdup() == doctest::Approx(2.5).epsilon(1e-3));
  CHECK(l.column_density() == doctest::Approx(4.7748).epsilon(1e-4));
  CHECK(l.poured_depth() == doctest::Approx(4.30).epsilon(1e-3));
}

TEST_CASE_TEMPLATE("poured depth and particle count convert both ways", D, SHAKEN_ALL_DIMS) {
  constexpr int dim = D::value;
  std::array<double, dim - 1> box{};
  for (int a = 0; a < dim - 1; ++a) box[a] = 17.0 + 6.0 * a;  // different sizes per axis
  const auto l = Layer<dim>::from_poured_depth(box, 100.0, 6.0);
  const double C = dim == 1 ? 1.0 : (dim == 2 ? 17.0 : 17.0 * 23.0);
  CHECK(l.cross_section() == doctest::Approx(C));
  const double expected_N = shaken::DimTraits<dim>::nu_poured * 6.0 * C /
                            shaken::DimTraits<dim>::particle_volume();
  CHECK(static_cast<double>(l.N) == doctest::Approx(expected_N).epsilon(0.5 / expected_N));
  // The depth recomputed from the rounded N differs by the rounding only.
  CHECK(l.poured_depth() == doctest::Approx(6.0).epsilon(0.5 / expected_N));
  const auto m = Layer<dim>::with_particles(box, 100.0, l.N);
  CHECK(m.poured_depth() == doctest::Approx(l.poured_depth()));
}

TEST_CASE("1-D poured depth is N sigma / 0.9") {
  const auto l = Layer<1>::with_particles({}, 50.0, 9);
  CHECK(l.poured_depth() == doctest::Approx(10.0));
}

TEST_CASE_TEMPLATE("layer validation names the parameter", D, SHAKEN_ALL_DIMS) {
  constexpr int dim = D::value;
  std::array<double, dim - 1> box{};
  box.fill(10.0);
  CHECK_THROWS_WITH_AS(Layer<dim>::from_poured_depth(box, 0.5, 4.3),
                       doctest::Contains("height = 0.5"), shaken::InvalidParameter);
  CHECK_THROWS_WITH_AS(Layer<dim>::from_poured_depth(box, 100.0, -1.0),
                       doctest::Contains("H = -1"), shaken::InvalidParameter);
  CHECK_THROWS_WITH_AS(Layer<dim>::with_particles(box, 100.0, 0), doctest::Contains("N = 0"),
                       shaken::InvalidParameter);
  if constexpr (dim > 1) {
    box[0] = 0.5;  // box smaller than a particle
    CHECK_THROWS_WITH_AS(Layer<dim>::from_poured_depth(box, 100.0, 4.3),
                         doctest::Contains("Lx = 0.5: allowed [1, inf)"),
                         shaken::InvalidParameter);
  }
  if constexpr (dim > 2) {
    box[0] = 10.0;
    box[1] = std::nan("");
    CHECK_THROWS_WITH_AS(Layer<dim>::from_poured_depth(box, 100.0, 4.3),
                         doctest::Contains("Ly = nan"), shaken::InvalidParameter);
  }
}
