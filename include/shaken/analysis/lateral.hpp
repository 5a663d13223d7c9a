#pragma once
// Lateral structure of a 2-D or 3-D continuum field: the measures of the column-mode check
// (physics.md §4.7). The field is stored column by column, value f[c nz + k] for column
// c = 0..columns-1 and height index k = 0..nz-1 (the layout of shaken::hydro::Grid, the
// vertical index fastest), and the columns of a 3-D grid are ordered c = ix ny + iy.
//
// * lateral_spread: per height the horizontal r.m.s. deviation from the horizontal mean,
//   rms_k = sqrt(Σ_c (f_ck − f̄_k)² / columns); rms_max = max over heights whose mean ν is
//   at least nu_min of rms_k / f̄_k (the worst relative spread inside the layer, NaN when
//   no height qualifies: a fully expanded layer) with its height, and
//   rms_layer = Σ_k rms_k / Σ_k f̄_k (the mass-weighted relative spread over the column).
//   For f = f̄ (1 + a cos(2π m x / L)) on a grid holding mode m, rms_k / f̄_k = a / √2.
// * dominant_mode: the horizontal Fourier mode (kx, ky) of one height's deviations that
//   holds the largest share of their variance, with the share (mode and its mirror image
//   −k counted together, which carry equal power for a real field). Exact DFT (the grids
//   are small, 11 × 11 in production); kx, ky in 0..n-1, i.e. mode kx and nx − kx are
//   the same wavelength.
// * point_mode_amplitude: the same kind of measure for particles (MD), the relative
//   amplitude a = 2 |Σ_j exp(i k·x_j)| / N of mode k = 2π (kx/Lx, ky/Ly) of N points in the
//   periodic box. Points drawn from the density n̄ (1 + a cos(k·x + φ)) give back a as
//   N → ∞; N independent uniform points give E[a²] = 4/N (the noise floor, 2/√N).

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <string>

#include "shaken/analysis/profile.hpp"
#include "shaken/core/error.hpp"

namespace shaken::analysis {

struct LateralSpread {
  double rms_max = std::numeric_limits<double>::quiet_NaN();    ///< max_k rms_k / f̄_k in the layer
  double z_rms_max = std::numeric_limits<double>::quiet_NaN();  ///< height of rms_max
  std::size_t k_rms_max = 0;                                    ///< its index (if not NaN)
  double rms_layer = 0.0;                                       ///< Σ_k rms_k / Σ_k f̄_k
};

namespace detail {
inline void check_columns(std::span<const double> field, std::size_t columns, std::size_t nz) {
  if (columns == 0) throw InvalidParameter("columns", "0", "[1, inf)");
  if (field.size() != columns * nz)
    throw InvalidParameter("field size", std::to_string(field.size()),
                           "columns x nz = " + std::to_string(columns * nz));
}
}  // namespace detail

/// See the file comment. `mean` and `nu` are the horizontal means of f and of ν per height
/// (g.n values each).
inline LateralSpread lateral_spread(std::span<const double> field, std::size_t columns,
                                    const UniformGrid& g, std::span<const double> mean,
                                    std::span<const double> nu, double nu_min = 0.05) {
  detail::check_columns(field, columns, g.n);
  if (mean.size() != g.n || nu.size() != g.n)
    throw InvalidParameter("mean/nu size", std::to_string(mean.size()) + "/" + std::to_string(nu.size()),
                           "nz = " + std::to_string(g.n));
  LateralSpread s;
  double rms_total = 0.0, mean_total = 0.0;
  for (std::size_t k = 0; k < g.n; ++k) {
    double var = 0.0;
    for (std::size_t c = 0; c < columns; ++c) {
      const double d = field[c * g.n + k] - mean[k];
      var += d * d;
    }
    const double rms = std::sqrt(var / static_cast<double>(columns));
    rms_total += rms;
    mean_total += mean[k];
    // written so that the first qualifying height replaces the NaN start value
    if (nu[k] >= nu_min && !(rms / mean[k] <= s.rms_max)) {
      s.rms_max = rms / mean[k];
      s.z_rms_max = g.z(k);
      s.k_rms_max = k;
    }
  }
  s.rms_layer = mean_total > 0.0 ? rms_total / mean_total : 0.0;
  return s;
}

struct LateralMode {
  int kx = 0;
  int ky = 0;
  double share = 0.0;  ///< fraction of the height's lateral variance in ±(kx, ky); 0 if none
};

/// Dominant horizontal mode at height index k of a field on nx × ny columns (ny = 1 for a
/// 2-D grid). Ties go to the first mode in (kx, ky) order.
inline LateralMode dominant_mode(std::span<const double> field, std::size_t nx, std::size_t ny,
                                 std::size_t nz, std::size_t k) {
  detail::check_columns(field, nx * ny, nz);
  if (k >= nz) throw InvalidParameter("k", std::to_string(k), "[0, " + std::to_string(nz) + ")");
  const std::size_t nc = nx * ny;
  double mean = 0.0;
  for (std::size_t c = 0; c < nc; ++c) mean += field[c * nz + k];
  mean /= static_cast<double>(nc);
  const auto power = [&](std::size_t kx, std::size_t ky) {
    std::complex<double> a = 0.0;
    for (std::size_t ix = 0; ix < nx; ++ix)
      for (std::size_t iy = 0; iy < ny; ++iy) {
        const double phase = -2.0 * std::numbers::pi *
                             (static_cast<double>(kx * ix) / static_cast<double>(nx) +
                              static_cast<double>(ky * iy) / static_cast<double>(ny));
        a += (field[(ix * ny + iy) * nz + k] - mean) * std::polar(1.0, phase);
      }
    return std::norm(a);
  };
  double total = 0.0, best = -1.0;
  LateralMode m;
  for (std::size_t kx = 0; kx < nx; ++kx)
    for (std::size_t ky = 0; ky < ny; ++ky) {
      const double p = power(kx, ky);
      total += p;
      if (kx + ky > 0 && p > best) {
        best = p;
        m.kx = static_cast<int>(kx);
        m.ky = static_cast<int>(ky);
      }
    }
  if (!(total > 0.0)) return LateralMode{};
  // the mirror mode (−kx, −ky) carries the same power; count it unless it is the mode itself
  const bool self_mirror = (2 * static_cast<std::size_t>(m.kx)) % nx == 0 &&
                           (2 * static_cast<std::size_t>(m.ky)) % ny == 0;
  m.share = (self_mirror ? best : 2.0 * best) / total;
  return m;
}

/// See the file comment. `xy(point)` returns the horizontal position {x, y} (y ignored
/// when ky = 0); an empty range gives 0.
template <class Range, class Position>
double point_mode_amplitude(const Range& points, Position xy, double Lx, double Ly, int kx, int ky) {
  require_positive("Lx", Lx);
  require_positive("Ly", Ly);
  std::complex<double> a = 0.0;
  std::size_t n = 0;
  const double cx = 2.0 * std::numbers::pi * kx / Lx, cy = 2.0 * std::numbers::pi * ky / Ly;
  for (const auto& q : points) {
    const std::array<double, 2> r = xy(q);
    a += std::polar(1.0, cx * r[0] + (ky != 0 ? cy * r[1] : 0.0));
    ++n;
  }
  return n == 0 ? 0.0 : 2.0 * std::abs(a) / static_cast<double>(n);
}

}  // namespace shaken::analysis
