#pragma once
// Pattern analysis of a horizontal field of the layer (physics.md §5.6): structure factor,
// azimuthal average, dominant wavenumber and wavelength, amplitude. Engine-agnostic: the
// field is the caller's (column mass, layer height, ... per horizontal bin), a plain array
// on a periodic nx × ny grid over Lx × Ly, value f[ix ny + iy] (the column order of
// analysis/lateral.hpp), ny = 1 for a 1-D field.
//
// * relative_deviation: δ_j = (f_j − f̄)/f̄, the field with its mean removed, in units of it.
// * structure_factor: S(k) = |Σ_j δ_j e^{−i k·x_j}|² / N, N = nx ny, by Eigen's FFT (rows,
//   then columns). With this normalisation Σ_k S(k) = Σ_j δ_j² (Parseval), and a cosine
//   a cos(k₀·x) on a grid mode puts S = a² N / 4 on each of ±k₀.
// * radial_average: S̄(b) = mean of S over the modes with |k| in [(b − ½)Δk, (b + ½)Δk),
//   Δk = 2π / max(Lx, Ly) (2π / Lx in 1-D).
// * dominant_wavenumber: the peak is the bin b* ≥ 1 of largest S̄ with its contiguous
//   neighbours whose S̄ ≥ S̄(b*)/2; k* = Σ S(k)|k| / Σ S(k) over the modes of the peak (the
//   S-weighted mean, no parabolic refinement), λ = 2π / k*.
// * pattern_amplitude: A = (Σ_{k≠0} S / N)^{1/2}, the r.m.s. of δ about its mean (the order
//   parameter), and A_peak = (Σ_peak S / N)^{1/2}, the r.m.s. of the part of δ in the peak.

#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "shaken/core/error.hpp"

namespace shaken::analysis {

/// A periodic nx × ny grid over Lx × Ly (ny = 1: a 1-D field, Ly unused).
struct PatternGrid {
  int nx = 1;
  int ny = 1;
  double Lx = 1.0;
  double Ly = 1.0;

  int size() const noexcept { return nx * ny; }
  /// Width of the radial bins, the smallest grid wavenumber of the longer side.
  double dk() const noexcept {
    return 2.0 * std::numbers::pi / (ny == 1 || Lx >= Ly ? Lx : Ly);
  }
};

namespace detail {
inline void check_pattern_grid(const PatternGrid& g, std::size_t values) {
  if (g.nx < 1) throw InvalidParameter("nx", std::to_string(g.nx), "[1, inf)");
  if (g.ny < 1) throw InvalidParameter("ny", std::to_string(g.ny), "[1, inf)");
  require_positive("Lx", g.Lx);
  if (g.ny > 1) require_positive("Ly", g.Ly);
  if (values != static_cast<std::size_t>(g.size()))
    throw InvalidParameter("field size", std::to_string(values),
                           "nx x ny = " + std::to_string(g.size()));
}
/// Signed grid mode of FFT index i on n points, in (−n/2, n/2].
inline int signed_mode(int i, int n) noexcept { return 2 * i <= n ? i : i - n; }
}  // namespace detail

/// δ_j = (f_j − f̄)/f̄ (see the file comment); the mean must be positive (a mass, a height).
inline std::vector<double> relative_deviation(std::span<const double> f) {
  if (f.empty()) throw InvalidParameter("field size", "0", "[1, inf)");
  double mean = 0.0;
  for (const double v : f) mean += v;
  mean /= static_cast<double>(f.size());
  require_positive("field mean", mean);
  std::vector<double> d(f.size());
  for (std::size_t j = 0; j < f.size(); ++j) d[j] = (f[j] - mean) / mean;
  return d;
}

/// S(k) on the FFT's index grid: s[ix ny + iy] belongs to the mode (mode_x(ix), mode_y(iy)).
struct StructureFactor {
  PatternGrid grid;
  std::vector<double> s;

  int mode_x(int ix) const noexcept { return detail::signed_mode(ix, grid.nx); }
  int mode_y(int iy) const noexcept { return detail::signed_mode(iy, grid.ny); }
  double kx(int ix) const noexcept { return 2.0 * std::numbers::pi * mode_x(ix) / grid.Lx; }
  double ky(int iy) const noexcept {
    return grid.ny == 1 ? 0.0 : 2.0 * std::numbers::pi * mode_y(iy) / grid.Ly;
  }
  double k(int ix, int iy) const noexcept { return std::hypot(kx(ix), ky(iy)); }
  /// Direction of the wave vector modulo π (k and −k are one pair), in [0, π).
  double direction(int ix, int iy) const noexcept {
    double t = std::atan2(ky(iy), kx(ix));
    if (t < 0.0) t += std::numbers::pi;
    return t >= std::numbers::pi ? 0.0 : t;
  }
  /// Radial bin of the mode, round(|k| / Δk).
  int bin(int ix, int iy) const noexcept {
    return static_cast<int>(std::floor(k(ix, iy) / grid.dk() + 0.5));
  }
  double at(int ix, int iy) const noexcept {
    return s[static_cast<std::size_t>(ix * grid.ny + iy)];
  }
};

/// See the file comment. Any grid size (Eigen's kissfft handles every factor).
inline StructureFactor structure_factor(std::span<const double> field, const PatternGrid& g) {
  detail::check_pattern_grid(g, field.size());
  using C = std::complex<double>;
  const auto n = static_cast<std::size_t>(g.size());
  const auto nx = static_cast<std::size_t>(g.nx), ny = static_cast<std::size_t>(g.ny);
  std::vector<C> a(field.begin(), field.end());
  Eigen::FFT<double> fft;
  std::vector<C> in, out;
  if (ny > 1)  // rows: along y, contiguous
    for (std::size_t ix = 0; ix < nx; ++ix) {
      in.assign(a.begin() + static_cast<std::ptrdiff_t>(ix * ny),
                a.begin() + static_cast<std::ptrdiff_t>((ix + 1) * ny));
      fft.fwd(out, in);
      for (std::size_t iy = 0; iy < ny; ++iy) a[ix * ny + iy] = out[iy];
    }
  if (nx > 1) {  // columns: along x, stride ny
    in.resize(nx);
    for (std::size_t iy = 0; iy < ny; ++iy) {
      for (std::size_t ix = 0; ix < nx; ++ix) in[ix] = a[ix * ny + iy];
      fft.fwd(out, in);
      for (std::size_t ix = 0; ix < nx; ++ix) a[ix * ny + iy] = out[ix];
    }
  }
  StructureFactor sf{g, std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) sf.s[i] = std::norm(a[i]) / static_cast<double>(n);
  return sf;
}

/// Azimuthal average: s[b] = mean S over the modes of bin b (0 if it has none).
struct RadialSpectrum {
  double dk = 0.0;
  std::vector<double> s;
  std::vector<int> modes;  ///< number of grid modes in each bin
};

inline RadialSpectrum radial_average(const StructureFactor& sf) {
  RadialSpectrum r;
  r.dk = sf.grid.dk();
  for (int ix = 0; ix < sf.grid.nx; ++ix)
    for (int iy = 0; iy < sf.grid.ny; ++iy) {
      const auto b = static_cast<std::size_t>(sf.bin(ix, iy));
      if (b >= r.s.size()) {
        r.s.resize(b + 1, 0.0);
        r.modes.resize(b + 1, 0);
      }
      r.s[b] += sf.at(ix, iy);
      ++r.modes[b];
    }
  for (std::size_t b = 0; b < r.s.size(); ++b)
    if (r.modes[b] > 0) r.s[b] /= r.modes[b];
  return r;
}

struct DominantWavenumber {
  double k = std::numeric_limits<double>::quiet_NaN();       ///< k*; NaN for a uniform field
  double lambda = std::numeric_limits<double>::quiet_NaN();  ///< 2π / k*
  int bin_lo = 0;  ///< the peak's radial bins, bin_lo..bin_hi (0..0 if none)
  int bin_hi = 0;
  double peak_power = 0.0;  ///< Σ S over the modes of the peak
};

/// See the file comment. Ties between bins go to the lower one.
inline DominantWavenumber dominant_wavenumber(const StructureFactor& sf, const RadialSpectrum& r) {
  DominantWavenumber d;
  int best = 0;
  for (int b = 1; b < static_cast<int>(r.s.size()); ++b)
    if (r.s[static_cast<std::size_t>(b)] > (best == 0 ? 0.0 : r.s[static_cast<std::size_t>(best)]))
      best = b;
  if (best == 0) return d;
  const double half = 0.5 * r.s[static_cast<std::size_t>(best)];
  const auto in_peak = [&](int b) {
    return b >= 1 && b < static_cast<int>(r.s.size()) && r.s[static_cast<std::size_t>(b)] >= half;
  };
  d.bin_lo = d.bin_hi = best;
  while (in_peak(d.bin_lo - 1)) --d.bin_lo;
  while (in_peak(d.bin_hi + 1)) ++d.bin_hi;
  double weighted = 0.0;
  for (int ix = 0; ix < sf.grid.nx; ++ix)
    for (int iy = 0; iy < sf.grid.ny; ++iy) {
      const int b = sf.bin(ix, iy);
      if (b < d.bin_lo || b > d.bin_hi) continue;
      d.peak_power += sf.at(ix, iy);
      weighted += sf.at(ix, iy) * sf.k(ix, iy);
    }
  d.k = weighted / d.peak_power;
  d.lambda = 2.0 * std::numbers::pi / d.k;
  return d;
}

struct PatternAmplitude {
  double rms = 0.0;       ///< A = (Σ_{k≠0} S / N)^{1/2}
  double peak_rms = 0.0;  ///< A_peak = (Σ_peak S / N)^{1/2}
};

inline PatternAmplitude pattern_amplitude(const StructureFactor& sf, const DominantWavenumber& d) {
  double total = -sf.s[0];  // k = 0 left out: the r.m.s. about the mean, whatever δ's mean
  for (const double v : sf.s) total += v;
  const double n = sf.grid.size();
  return {std::sqrt(total / n), std::sqrt(d.peak_power / n)};
}

/// The whole measure of one field δ (already relative: see relative_deviation).
struct PatternMeasure {
  StructureFactor sf;
  RadialSpectrum radial;
  DominantWavenumber dominant;
  PatternAmplitude amplitude;
};

inline PatternMeasure measure_pattern(std::span<const double> delta, const PatternGrid& g) {
  PatternMeasure m{structure_factor(delta, g), {}, {}, {}};
  m.radial = radial_average(m.sf);
  m.dominant = dominant_wavenumber(m.sf, m.radial);
  m.amplitude = pattern_amplitude(m.sf, m.dominant);
  return m;
}

}  // namespace shaken::analysis
