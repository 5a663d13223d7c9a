// The separable three-point filter of the stabilisations (detail::filter_column: the §4.4
// low-density smoothing and the emergency smoothing of scheme R, the optional smoothing of
// scheme M) against its definition evaluated by brute force: the product of the 1-D
// weights (w, 1 - 2w, w) along each periodic horizontal axis and (w_z, 1 - 2w_z, w_z) along
// z, (1 - w', w') at the wall nodes, summed over the 3^D neighbours.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "shaken/hydro.hpp"

using namespace shaken::hydro;

namespace {
double weight_z(int k, int kk, int nz, double w, double w_wall) {
  if (k == 0) return kk == 0 ? 1.0 - w_wall : (kk == 1 ? w_wall : 0.0);
  if (k == nz - 1) return kk == nz - 1 ? 1.0 - w_wall : (kk == nz - 2 ? w_wall : 0.0);
  const int d = kk - k;
  return d == 0 ? 1.0 - 2.0 * w : (d == 1 || d == -1 ? w : 0.0);
}

/// Largest deviation of filter_column from the brute-force filter over every node of a
/// D-grid (count: the horizontal counts, then nz).
template <int D>
double max_error(const std::array<int, D>& count, std::uint32_t seed) {
  constexpr double wh = 0.21, wz = 0.3, ww = 0.4;  // distinct, so a swapped weight shows
  Grid<D> g;
  g.count = count;
  const int nz = g.nz();
  const auto cols = detail::make_columns(g);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 2.0);
  std::vector<double> x(g.size());
  for (auto& v : x) v = U(rng);
  const int nx = D > 1 ? count[0] : 1, ny = D > 2 ? count[1] : 1;
  const auto at = [&](int ix, int iy, int k) {
    const int cx = (ix % nx + nx) % nx, cy = (iy % ny + ny) % ny;
    return x[static_cast<std::size_t>((cx * ny + cy) * nz + k)];
  };
  const auto w1 = [](int d) { return d == 0 ? 1.0 - 2.0 * wh : wh; };
  std::vector<double> h(static_cast<std::size_t>(nz)), out(static_cast<std::size_t>(nz));
  double err = 0.0;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const std::size_t c = static_cast<std::size_t>(ix * ny + iy);
      detail::filter_column(cols, c, nz, x.data(), wh, wz, ww, h.data(), out.data());
      for (int k = 0; k < nz; ++k) {
        double ref = 0.0;
        for (int dx = (D > 1 ? -1 : 0); dx <= (D > 1 ? 1 : 0); ++dx)
          for (int dy = (D > 2 ? -1 : 0); dy <= (D > 2 ? 1 : 0); ++dy)
            for (int kk = 0; kk < nz; ++kk)
              ref += (D > 1 ? w1(dx) : 1.0) * (D > 2 ? w1(dy) : 1.0) *
                     weight_z(k, kk, nz, wz, ww) * at(ix + dx, iy + dy, kk);
        err = std::max(err, std::abs(out[static_cast<std::size_t>(k)] - ref));
      }
    }
  return err;
}
}  // namespace

TEST_CASE("the separable three-point filter equals its brute-force definition, D = 1, 2, 3") {
  CHECK(max_error<1>({9}, 1) < 1e-14);
  CHECK(max_error<2>({5, 7}, 2) < 1e-14);
  CHECK(max_error<3>({4, 3, 7}, 3) < 1e-14);
  CHECK(max_error<3>({2, 5, 6}, 4) < 1e-14);  // two columns along x: both neighbours are one
  CHECK(max_error<3>({1, 1, 6}, 5) < 1e-14);  // one column: the horizontal means are the identity
}

TEST_CASE("the separable filter leaves a laterally uniform field to the column filter exactly") {
  Grid<3> g;
  g.count = {3, 4, 8};
  const int nz = g.nz();
  const auto cols = detail::make_columns(g);
  std::vector<double> col(static_cast<std::size_t>(nz)), x(g.size());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (auto& v : col) v = U(rng);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = col[i % static_cast<std::size_t>(nz)];
  std::vector<double> ref(static_cast<std::size_t>(nz)), h(ref.size()), out(ref.size());
  detail::filter_z(col.data(), ref.data(), nz, 1.0 / 3.0, 1.0 / 3.0);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    detail::filter_column(cols, c, nz, x.data(), 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, h.data(),
                          out.data());
    CHECK(out == ref);
  }
}
