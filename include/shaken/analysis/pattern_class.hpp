#pragma once
// Classification of a pattern and the subharmonic test (physics.md §5.6), on the measures
// of analysis/pattern.hpp.
//
// * classify_pattern: flat if A ≤ the caller's noise level; disordered if the peak holds
//   less than min_share of the variance (A_peak² < min_share A²: no dominant wavelength).
//   Otherwise the strong modes of the peak (S ≥ strong × the peak's largest S) are grouped
//   by direction modulo π (k and −k are one pair), strongest first: a mode joins a direction
//   within angle_tolerance of it, else starts one. One direction: stripes; two at 90° and
//   three pairwise at 60° (each within angle_tolerance): squares and hexagons; any other
//   count or angle (mixed, rhombic, more directions): disordered. The directions are
//   reported with the kind.
// * subharmonic_test: r = Σ δa δb / (Σ δa² Σ δb²)^{1/2} (means removed) of two fields a
//   whole drive period apart at the same phase: a standing wave at f/2 inverts (r → −1),
//   one at f repeats (r → +1). |r| ≤ threshold (default ½) is undetermined: with an
//   uncorrelated noise of variance σ² in each sample, r = ∓A²/(A² + σ²), so ½ is the
//   point where the pattern's variance equals the noise's.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "shaken/analysis/pattern.hpp"
#include "shaken/core/error.hpp"

namespace shaken::analysis {

enum class PatternKind { flat, stripes, squares, hexagons, disordered };

inline const char* to_string(PatternKind k) noexcept {
  switch (k) {
    case PatternKind::flat: return "flat";
    case PatternKind::stripes: return "stripes";
    case PatternKind::squares: return "squares";
    case PatternKind::hexagons: return "hexagons";
    case PatternKind::disordered: return "disordered";
  }
  return "?";
}

struct ClassifyParams {
  double noise_level = 0.0;  ///< flat if A ≤ this (the caller's: e.g. the r.m.s. of noise alone)
  double min_share = 0.5;    ///< the peak's least share of the variance
  double strong = 0.5;       ///< a strong mode has S ≥ strong × the peak's largest S
  double angle_tolerance = 15.0 * std::numbers::pi / 180.0;  ///< radians
};

struct PatternClass {
  PatternKind kind = PatternKind::flat;
  std::vector<double> directions;  ///< of the strong pairs, radians in [0, π), strongest first
};

namespace detail {
/// Distance of two directions modulo π, in [0, π/2].
inline double direction_distance(double a, double b) noexcept {
  const double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

/// Directions of the strong modes of the peak, grouped as in the file comment.
inline std::vector<double> peak_directions(const StructureFactor& sf, const DominantWavenumber& d,
                                           const ClassifyParams& p) {
  struct Mode { double s, dir; };
  std::vector<Mode> modes;
  double smax = 0.0;
  for (int ix = 0; ix < sf.grid.nx; ++ix)
    for (int iy = 0; iy < sf.grid.ny; ++iy) {
      const int b = sf.bin(ix, iy);
      if (b < d.bin_lo || b > d.bin_hi) continue;
      modes.push_back({sf.at(ix, iy), sf.direction(ix, iy)});
      smax = std::max(smax, sf.at(ix, iy));
    }
  std::erase_if(modes, [&](const Mode& m) { return m.s < p.strong * smax; });
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.s > b.s; });
  std::vector<double> dirs;
  for (const Mode& m : modes) {
    bool joined = false;
    for (const double t : dirs) joined = joined || direction_distance(t, m.dir) <= p.angle_tolerance;
    if (!joined) dirs.push_back(m.dir);
  }
  return dirs;
}

inline bool all_pairs_at(const std::vector<double>& dirs, double angle, double tol) noexcept {
  for (std::size_t i = 0; i < dirs.size(); ++i)
    for (std::size_t j = i + 1; j < dirs.size(); ++j)
      if (std::abs(direction_distance(dirs[i], dirs[j]) - angle) > tol) return false;
  return true;
}
}  // namespace detail

/// See the file comment.
inline PatternClass classify_pattern(const PatternMeasure& m, const ClassifyParams& p) {
  require_non_negative("noise_level", p.noise_level);
  require_range("min_share", p.min_share, 0.0, 1.0, Bounds::closed);
  require_range("strong", p.strong, 0.0, 1.0, Bounds::open_closed);
  // below 30°, half the angle between hexagonal directions, so that they stay apart
  require_range("angle_tolerance", p.angle_tolerance, 0.0, std::numbers::pi / 6.0);
  PatternClass c;
  const double a = m.amplitude.rms, ap = m.amplitude.peak_rms;
  if (!(a > p.noise_level) || std::isnan(m.dominant.k)) return c;  // flat
  c.directions = detail::peak_directions(m.sf, m.dominant, p);
  const std::size_t n = c.directions.size();
  const double tol = p.angle_tolerance;
  if (ap * ap < p.min_share * a * a) c.kind = PatternKind::disordered;
  else if (n == 1) c.kind = PatternKind::stripes;
  else if (n == 2 && detail::all_pairs_at(c.directions, std::numbers::pi / 2.0, tol))
    c.kind = PatternKind::squares;
  else if (n == 3 && detail::all_pairs_at(c.directions, std::numbers::pi / 3.0, tol))
    c.kind = PatternKind::hexagons;
  else c.kind = PatternKind::disordered;
  return c;
}

enum class Response { subharmonic, harmonic, undetermined };

inline const char* to_string(Response r) noexcept {
  switch (r) {
    case Response::subharmonic: return "subharmonic";
    case Response::harmonic: return "harmonic";
    case Response::undetermined: return "undetermined";
  }
  return "?";
}

struct SubharmonicTest {
  double correlation = std::numeric_limits<double>::quiet_NaN();  ///< r; NaN if a field is uniform
  Response verdict = Response::undetermined;
};

/// See the file comment: `a`, `b` the fields of two samples one drive period apart.
inline SubharmonicTest subharmonic_test(std::span<const double> a, std::span<const double> b,
                                        double threshold = 0.5) {
  require_range("threshold", threshold, 0.0, 1.0, Bounds::closed_open);
  if (a.empty() || a.size() != b.size())
    throw InvalidParameter("field sizes", std::to_string(a.size()) + "/" + std::to_string(b.size()),
                           "equal and >= 1");
  double ma = 0.0, mb = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    ma += a[j];
    mb += b[j];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    ab += (a[j] - ma) * (b[j] - mb);
    aa += (a[j] - ma) * (a[j] - ma);
    bb += (b[j] - mb) * (b[j] - mb);
  }
  SubharmonicTest t;
  if (!(aa > 0.0 && bb > 0.0)) return t;
  t.correlation = ab / std::sqrt(aa * bb);
  if (t.correlation < -threshold) t.verdict = Response::subharmonic;
  else if (t.correlation > threshold) t.verdict = Response::harmonic;
  return t;
}

}  // namespace shaken::analysis
