#pragma once
// Collision prediction kernels (physics.md §2.5). Each is a pure function returning the
// time τ ≥ 0 from "now" to the first contact, or +inf for "never" (or "not before the
// horizon"). Roots are taken in cancellation-free form; an approaching configuration
// that already overlaps by round-off gets τ = 0 (stable event detection).
// docs/md.md derives the plate bound and the cell-crossing quadratic.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "shaken/core/plate.hpp"
#include "shaken/core/vec.hpp"
#include "shaken/md/arch/simd.hpp"
#include "shaken/md/pair_kernel.hpp"

namespace shaken::md {

inline constexpr double never = std::numeric_limits<double>::infinity();

/// c ? a : b through an integer bit mask (arch/simd.hpp).
using arch::select_bits;

/// Pair contact: smallest τ ≥ 0 with |dr + dv τ| = sigma, given relative position dr and
/// relative velocity dv at the same instant (gravity cancels). Only approaching pairs
/// (dr·dv < 0) can collide; +inf if they do not (or the input is NaN). The kernel is the
/// one the simulator's scan runs on batches (pair_kernel.hpp).
template <int Dim>
inline double pair_time(const Vec<Dim>& dr, const Vec<Dim>& dv, double sigma) {
  double r[Dim], v[Dim];
  for (int a = 0; a < Dim; ++a) {
    r[a] = dr[a];
    v[a] = dv[a];
  }
  return pair_time_kernel<Dim, double>(r, v, sigma * sigma);
}

/// First time the height z + v τ − ½ g τ² (g ≥ 0) reaches `level` from below
/// (level ≥ z), or +inf if it never does. Used for the ceiling and upward cell crossings.
inline double rise_time(double z, double v, double g, double level) {
  const double d = level - z;
  if (d <= 0.0) return v > 0.0 ? 0.0 : never;
  if (v <= 0.0) return never;
  const double disc = v * v - 2.0 * g * d;
  if (disc < 0.0) return never;
  return 2.0 * d / (v + std::sqrt(disc));
}

/// First time the height z + v τ − ½ g τ² (g ≥ 0) falls to `level` (level ≤ z). Always
/// finite if g > 0; for g = 0 only if v < 0.
inline double fall_time(double z, double v, double g, double level) {
  const double d = z - level;
  if (d <= 0.0) {
    // At or below the level: falling through it now, or (rising, g > 0) the later root,
    // when it comes back down. This keeps a particle that has just crossed upward from
    // being sent straight back by round-off.
    if (v < 0.0) return 0.0;
    if (g == 0.0) return never;
    const double disc = v * v + 2.0 * g * d;
    return disc > 0.0 ? (v + std::sqrt(disc)) / g : 0.0;
  }
  if (g == 0.0) return v < 0.0 ? d / -v : never;
  const double s = std::sqrt(v * v + 2.0 * g * d);
  return v > 0.0 ? (v + s) / g : 2.0 * d / (s - v);
}

/// Ceiling at height zc: contact when z + radius = zc.
inline double ceiling_time(double z, double v, double g, double zc, double radius) {
  return rise_time(z, v, g, zc - radius);
}

/// Crossing of a cell's boundaries [lo, hi] along one axis. Horizontal axes: straight
/// lines (g = 0). Vertical axis: the parabola of free flight. Returns τ and sets `up` to
/// true if the exit is through hi.
inline double cell_exit_time(double x, double v, double g, double lo, double hi, bool& up) {
  const double tu = rise_time(x, v, g, hi);
  if (tu < never) {
    up = true;
    return tu;
  }
  up = false;
  return fall_time(x, v, g, lo);
}

/// cell_exit_time for g = 0 (horizontal axes; bulk boxes): one division, no square root.
/// The same value bit for bit whenever v² is a normal number (2⁻⁵¹¹ ≤ |v| < 2⁵¹²): there
/// rise_time's 2d / (v + √(v²)) is 2d / (2v) (√(v²) = |v| exactly in binary floating point,
/// and the factors 2 are exact), i.e. d / v; outside that range this one is the exact d / |v|.
/// A NaN distance gives a NaN time (never the earliest), as in cell_exit_time.
/// Without branches: the sign of v is a coin toss, so a branch on it mispredicts every other
/// time (and g++ turns a plain `?:` on it into one). For v = ±0 the divisor is replaced by 1
/// (the quotient is discarded): no division by zero, so no floating-point exception flag.
inline double line_exit_time(double x, double v, double lo, double hi, bool& up) {
  up = v > 0.0;
  const double d = select_bits(up, hi - x, x - lo);  // distance to the wall ahead
  const double s = std::abs(v);                      // speed towards it (> 0 unless v = 0)
  const bool moving = s > 0.0;
  const double tau = (d < 0.0 ? 0.0 : d) / select_bits(moving, s, 1.0);  // d < 0: past it, +0
  return select_bits(moving, tau, never);
}

/// Skin of a neighbour list (the simulator's neighbours::Shell): a particle at offset d
/// from the centre of its skin sphere of radius delta (|d| < delta), velocity v, gravity g
/// along the last axis. Returns τ ≥ 0 such that the particle stays inside the sphere for
/// all of [0, τ). For g = 0 the exact exit time, the positive root of |d + v τ| = delta
/// (roots of opposite sign since |d| < delta; taken without cancellation). For g > 0 a
/// lower bound: the displacement v τ − ½ g τ² e_z is at most |v| τ + ½ g τ² long, which
/// reaches the room delta − |d| at τ = 2 room / (|v| + √(v² + 2 g room)). A particle on or
/// outside the sphere (round-off) gets 0.
template <int Dim>
inline double skin_exit_time(const Vec<Dim>& d, const Vec<Dim>& v, double g, double delta) {
  const double d2 = d.squaredNorm();
  const double c = d2 - delta * delta;
  if (!(c < 0.0)) return 0.0;
  const double a = v.squaredNorm();
  if (g == 0.0) {
    if (a == 0.0) return never;
    const double b = d.dot(v);
    const double s = std::sqrt(b * b - a * c);
    return b > 0.0 ? -c / (b + s) : (s - b) / a;
  }
  const double room = delta - std::sqrt(d2);
  const double s = std::sqrt(a);
  return 2.0 * room / (s + std::sqrt(a + 2.0 * g * room));
}

/// Result of the plate search, with the number of bound evaluations (for tests/benchmarks).
struct PlateHit {
  double tau = never;
  int iterations = 0;
};

/// Plate contact: earliest root τ ∈ [0, horizon] of
///   h(τ) = z + v τ − ½ g τ² − radius − z_p(t0 + τ)
/// with h' < 0 at the root (approaching). Conservative advancement: since
/// h'' = −g − z̈_p ≥ −(g + Γg) =: −a, h(τ+s) ≥ h + h' s − ½ a s², whose smallest positive
/// root is a lower bound on the time to contact; step by it until h < tol, then one
/// Newton step. A root at τ = 0 with h' ≥ 0 (just after an impact) is skipped
/// automatically. A horizon of +inf is allowed only if g > 0 or the plate moves.
inline PlateHit plate_time(double z, double v, double t0, const Plate& plate, double g,
                           double radius, double horizon, double tol = 1e-12) {
  PlateHit hit;
  const double a = g + plate.max_acceleration();
  double tau = 0.0;
  // Quick reject: if the particle's lowest point on [0, horizon] stays above the top of
  // the plate's travel, there is no contact (the "plate zone" test, physics.md §2.5).
  {
    const double zone = plate.top() + radius;
    double zmin;
    if (std::isinf(horizon)) {
      zmin = (g > 0.0 || v < 0.0) ? -never : z;
    } else {
      const double zend = z + v * horizon - 0.5 * g * horizon * horizon;
      zmin = std::min(z, zend);
    }
    if (zmin > zone) return hit;
    // Start the search where the particle enters the zone.
    if (z > zone) tau = fall_time(z, v, g, zone);
  }
  if (a <= 0.0) {  // no gravity, static plate: straight line
    const double d = z - radius - plate.position(t0);
    if (v >= 0.0) return hit;
    hit.tau = d <= 0.0 ? 0.0 : d / -v;
    if (hit.tau > horizon) hit.tau = never;
    return hit;
  }
  double nudge = 0.0;
  for (int it = 0; it < 100000; ++it) {
    if (tau > horizon) return hit;
    // the plate's z_p and ż_p (core/plate.hpp) at t0 + τ: one argument ω (t0 + τ), whose
    // cosine and sine the compiler computes together
    const double h = z + (v - 0.5 * g * tau) * tau - radius - plate.position(t0 + tau);
    const double hd = v - g * tau - plate.velocity(t0 + tau);
    hit.iterations = it + 1;
    if (h < tol) {
      if (hd < 0.0) {
        // Newton polish (only when the step is tiny: the bound brought us to within tol).
        const double step = h / hd;
        if (std::abs(step) < 1e-6) tau = std::max(tau, tau - step);
        hit.tau = tau <= horizon ? tau : never;
        return hit;
      }
      // At contact but separating (or co-moving): skip ahead by the bound for h = 0,
      // 2h'/a, or by a geometrically growing nudge if that is zero (a particle resting
      // on a plate that falls away faster than g). The nudge can only step over a
      // re-contact shallower than ~a·nudge², i.e. within round-off.
      nudge = nudge == 0.0 ? 1e-13 * (1.0 + tau) : 2.0 * nudge;
      tau += std::max(2.0 * hd / a, nudge);
      continue;
    }
    nudge = 0.0;
    const double disc = std::sqrt(hd * hd + 2.0 * a * h);
    tau += hd >= 0.0 ? (hd + disc) / a : 2.0 * h / (disc - hd);
  }
  hit.tau = tau <= horizon ? tau : never;
  return hit;
}

}  // namespace shaken::md
