// analysis/binning.hpp: height bins and the per-bin moments of a sample, against counts
// and sums done by hand.
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <doctest/doctest.h>

#include "shaken/analysis/binning.hpp"
#include "shaken/core/vec.hpp"

using namespace shaken::analysis;

template <int D>
using Dim = std::integral_constant<int, D>;
TYPE_TO_STRING_AS("1D", Dim<1>);
TYPE_TO_STRING_AS("2D", Dim<2>);
TYPE_TO_STRING_AS("3D", Dim<3>);

TEST_CASE("height bins: edges, centres and the grid of centres") {
  const HeightBins b = HeightBins::covering(3.2, 0.5);  // 7 bins, the last [3, 3.5)
  CHECK(b.n == 7);
  CHECK(HeightBins::covering(3.0, 0.5).n == 6);  // exactly 6 widths: no empty seventh bin
  CHECK(b.centre(0) == 0.25);
  CHECK(b.centre(6) == 3.25);
  CHECK(b.bin(0.0) == 0);
  CHECK(b.bin(0.4999) == 0);
  CHECK(b.bin(0.5) == 1);
  CHECK(b.bin(3.4999) == 6);
  CHECK(b.bin(3.5) == -1);
  CHECK(b.bin(-1e-300) == -1);
  CHECK(b.bin(std::numeric_limits<double>::quiet_NaN()) == -1);
  const UniformGrid g = b.centres();
  CHECK(g.z0 == 0.25);
  CHECK(g.dz == 0.5);
  CHECK(g.n == 7);
  CHECK(g.z(6) == b.centre(6));
  CHECK_THROWS_AS(HeightBins::covering(3.0, 0.0), shaken::InvalidParameter);
  CHECK_THROWS_AS(HeightBins::covering(-1.0, 0.5), shaken::InvalidParameter);
}

namespace {
template <int D>
struct Point {
  shaken::Vec<D> r, v;
};
}  // namespace

TEST_CASE_TEMPLATE("bin moments are the counts and sums of the particles in each bin", D, Dim<1>, Dim<2>,
                   Dim<3>) {
  constexpr int dim = D::value;
  const HeightBins b{1.0, 0.5, 4};  // [1, 3)
  std::vector<Point<dim>> ps(5);
  const double heights[5] = {1.1, 1.3, 2.2, 0.9, 3.0};  // bins 0, 0, 2, below, above
  for (int i = 0; i < 5; ++i) {
    ps[i].r.setConstant(7.0);
    ps[i].r[dim - 1] = heights[i];
    for (int a = 0; a < dim; ++a) ps[i].v[a] = 0.5 * (i + 1) - 0.25 * a;  // distinct per axis
  }
  BinMoments<dim> m(4);
  add_moments(b, ps, m);
  CHECK(m.count == std::vector<double>{2.0, 0.0, 1.0, 0.0});
  for (int a = 0; a < dim; ++a) {
    CAPTURE(a);
    const double v0 = 0.5 - 0.25 * a, v1 = 1.0 - 0.25 * a, v2 = 1.5 - 0.25 * a;
    CHECK(m.sum_v[a] == std::vector<double>{v0 + v1, 0.0, v2, 0.0});
    CHECK(m.sum_vv[a] == std::vector<double>{v0 * v0 + v1 * v1, 0.0, v2 * v2, 0.0});
  }
  add_moments(b, ps, m);  // adds
  CHECK(m.count[0] == 4.0);
  m.clear();
  CHECK(m.count == std::vector<double>(4, 0.0));
  for (int a = 0; a < dim; ++a) CHECK(m.sum_vv[a] == std::vector<double>(4, 0.0));
}
