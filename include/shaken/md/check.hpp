#pragma once
// Reusable configuration check: no overlapping pair, no particle below the plate or above
// the ceiling (beyond a tolerance). Independent of the cell list: a sweep over particles
// sorted along the last axis, with minimum-image distances on periodic axes.
//
// Event-time check: the simulator refuses to process an event whose time lies before the
// current simulation time (beyond event_time_tolerance, relative) or is NaN, and throws
// EventTimeRegression naming the time, the event kind and the particle(s). Every
// prediction is at or after the time it is made, so this only fires if the queue order is
// broken or the state was corrupted (e.g. a restored state inconsistent with its time).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/core/layer.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/md/event.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

struct ConfigurationReport {
  double max_overlap = 0.0;      ///< max over pairs of σ − |r_ij| (≤ 0 if none overlap)
  double max_below_plate = 0.0;  ///< max of z_p + σ/2 − z (≤ 0 if fine), walls only
  double max_above_ceiling = 0.0;  ///< max of z + σ/2 − height, walls only
  bool ok(double tol = 1e-9) const noexcept {
    return max_overlap <= tol && max_below_plate <= tol && max_above_ceiling <= tol;
  }
};

/// The cell grid of check_configuration: on a periodic axis ⌊L⌋ cells of width L/⌊L⌋ >= 1
/// over [0, L) (wrapped); on the walled vertical axis cells of width 1 over [-1, height + 1]
/// (positions clamped there: anything beyond is reported by the wall checks).
template <int Dim>
struct CheckGrid {
  std::array<double, Dim> len{}, width{}, lo{};
  std::array<bool, Dim> per{};
  std::array<std::int64_t, Dim> cells{};

  CheckGrid(const Layer<Dim>& layer, bool periodic_vertical) {
    for (int a = 0; a < Dim - 1; ++a) {
      len[a] = layer.box[a];
      per[a] = true;
    }
    len[Dim - 1] = layer.height;
    per[Dim - 1] = periodic_vertical;
    for (int a = 0; a < Dim; ++a) {
      const double span = per[a] ? len[a] : len[a] + 2.0;
      cells[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(std::min(span, 1e6))));
      width[a] = span / static_cast<double>(cells[a]);
      lo[a] = per[a] ? 0.0 : -1.0;
    }
  }
  std::array<std::int64_t, Dim> cell_of(const Vec<Dim>& x) const {
    std::array<std::int64_t, Dim> c{};
    for (int a = 0; a < Dim; ++a) {
      double u = x[a] - lo[a];
      if (per[a]) u -= len[a] * std::floor(u / len[a]);
      else u = std::clamp(u, 0.0, len[a] + 2.0);
      c[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>(u / width[a]), 0, cells[a] - 1);
    }
    return c;
  }
  std::int64_t key_of(const std::array<std::int64_t, Dim>& c) const {
    std::int64_t k = 0;
    for (int a = 0; a < Dim; ++a) k = k * cells[a] + c[a];
    return k;
  }
  /// Squared distance, minimum image on the periodic axes.
  double dist2(const Vec<Dim>& x, const Vec<Dim>& y) const {
    double s = 0.0;
    for (int a = 0; a < Dim; ++a) {
      double d = x[a] - y[a];
      if (per[a]) d -= len[a] * std::nearbyint(d / len[a]);
      s += d * d;
    }
    return s;
  }
  /// The distinct neighbouring cell coordinates of c on axis a (fewer than 3 on a short axis).
  std::vector<std::int64_t> around(int a, std::int64_t c) const {
    std::vector<std::int64_t> v;
    for (std::int64_t o = -1; o <= 1; ++o) {
      std::int64_t x = c + o;
      if (per[a]) x = ((x % cells[a]) + cells[a]) % cells[a];
      else if (x < 0 || x >= cells[a]) continue;
      if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
    }
    return v;
  }
};

/// Largest overlap 1 − |r_i − r_j| over all pairs (−1e300 if none is closer than a cell).
template <int Dim>
double max_pair_overlap(const std::vector<Vec<Dim>>& r, const CheckGrid<Dim>& grid) {
  const std::size_t n = r.size();
  std::vector<std::pair<std::int64_t, std::size_t>> sorted(n);
  std::vector<std::array<std::int64_t, Dim>> cell(n);
  for (std::size_t q = 0; q < n; ++q) {
    cell[q] = grid.cell_of(r[q]);
    sorted[q] = {grid.key_of(cell[q]), q};
  }
  std::sort(sorted.begin(), sorted.end());
  double worst = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    std::array<std::vector<std::int64_t>, Dim> ax;
    for (int a = 0; a < Dim; ++a) ax[a] = grid.around(a, cell[i][a]);
    std::array<std::size_t, Dim> pick{};
    while (true) {
      std::array<std::int64_t, Dim> c{};
      for (int a = 0; a < Dim; ++a) c[a] = ax[a][pick[a]];
      const std::int64_t k = grid.key_of(c);
      auto it = std::lower_bound(sorted.begin(), sorted.end(), std::pair<std::int64_t, std::size_t>{k, 0});
      for (; it != sorted.end() && it->first == k; ++it)
        if (it->second > i) worst = std::max(worst, 1.0 - std::sqrt(grid.dist2(r[i], r[it->second])));
      int a = 0;
      while (a < Dim && ++pick[a] == ax[a].size()) pick[a++] = 0;
      if (a == Dim) break;
    }
  }
  return worst;
}

/// Checks particles (lazy states) advanced to time t. periodic_vertical: bulk box.
/// Pairs are found through a grid of cells at least σ wide (sorted cell keys, the 3^d
/// neighbouring cells of each particle), so the check is O(N log N) also for wide layers;
/// distances use minimum images on the periodic axes. Independent of md::CellList.
template <int Dim>
ConfigurationReport check_configuration(std::span<const ParticleState<Dim>> lazy, double t,
                                        const Layer<Dim>& layer, const Plate& plate, double g,
                                        bool periodic_vertical,
                                        double ceiling = std::numeric_limits<double>::infinity()) {
  const double top = std::min(layer.height, ceiling);  // a lid below layer.height bounds it
  const std::size_t n = lazy.size();
  std::vector<Vec<Dim>> r(n);
  for (std::size_t q = 0; q < n; ++q) r[q] = advanced(lazy[q], t, g).r;
  ConfigurationReport rep;
  rep.max_overlap = max_pair_overlap<Dim>(r, CheckGrid<Dim>(layer, periodic_vertical));
  rep.max_below_plate = -1e300;
  rep.max_above_ceiling = -1e300;
  if (!periodic_vertical)
    for (std::size_t i = 0; i < n; ++i) {
      rep.max_below_plate = std::max(rep.max_below_plate, plate.position(t) + 0.5 - r[i][Dim - 1]);
      rep.max_above_ceiling = std::max(rep.max_above_ceiling, r[i][Dim - 1] + 0.5 - top);
    }
  return rep;
}

/// Convenience overload for a simulator.
template <class Sim>
ConfigurationReport check_configuration(const Sim& sim) {
  return check_configuration<Sim::dim>(sim.particles(), sim.time(), sim.params().layer,
                                       sim.plate(), sim.gravity(), Sim::periodic_vertical,
                                       sim.walls().top());
}

// ------------------------------------------------------------ event-time regression
/// Relative tolerance of the event-time check (round-off only: predictions never go back).
inline constexpr double event_time_tolerance = 1e-12;

/// True if an event at time t cannot follow the current time `now`: earlier than
/// now − tol·(1 + |now|), or NaN. Inlined at the simulator's event-pop site.
inline bool event_time_regressed(double t, double now) noexcept {
  return !(t >= now - event_time_tolerance * (1.0 + std::abs(now)));
}

inline const char* event_kind_name(EventKind k) noexcept {
  switch (k) {
    case EventKind::pair: return "pair";
    case EventKind::plate: return "plate";
    case EventKind::ceiling: return "ceiling";
    case EventKind::cell: return "cell-crossing";
    case EventKind::sample: return "sample";
    case EventKind::cycle: return "cycle";
  }
  return "unknown";
}

/// An event popped with a time before the current simulation time (see above).
class EventTimeRegression : public std::runtime_error {
 public:
  EventTimeRegression(const Event& e, double now)
      : std::runtime_error(message(e, now)), event_(e), now_(now) {}
  const Event& event() const noexcept { return event_; }
  double now() const noexcept { return now_; }

  /// "MD fault: event time regression: pair event of particles 3 and 7 at t = ... is
  /// 0.25 before the current time t = ... (event queue order broken or state corrupted)"
  static std::string message(const Event& e, double now) {
    char who[96];
    switch (e.kind) {
      case EventKind::pair: std::snprintf(who, sizeof who, "particles %d and %d", e.i, e.j); break;
      case EventKind::plate:
      case EventKind::ceiling: std::snprintf(who, sizeof who, "particle %d", e.i); break;
      case EventKind::cell:
        if (e.j < 0)  // neighbours::Shell: the particle leaves its skin sphere
          std::snprintf(who, sizeof who, "particle %d (skin exit)", e.i);
        else
          std::snprintf(who, sizeof who, "particle %d (axis %d, %s)", e.i, e.j >> 1,
                        (e.j & 1) ? "up" : "down");
        break;
      case EventKind::sample: std::snprintf(who, sizeof who, "sample %d", e.j); break;
      case EventKind::cycle: std::snprintf(who, sizeof who, "cycle %d", e.j); break;
      default: std::snprintf(who, sizeof who, "i = %d, j = %d", e.i, e.j); break;
    }
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "MD fault: event time regression: %s event of %s at t = %.17g is %.3g before "
                  "the current time t = %.17g (event queue order broken or state corrupted)",
                  event_kind_name(e.kind), who, e.t, now - e.t, now);
    return buf;
  }

 private:
  Event event_;
  double now_;
};

/// Out of line, so that the event-pop site stays one compare and a cold call.
[[noreturn, gnu::cold, gnu::noinline]] inline void throw_event_time_regression(const Event& e,
                                                                               double now) {
  throw EventTimeRegression(e, now);
}

// ------------------------------------------------------------------ start states
/// The largest clock a state may hold: ulp(10^9) = 1.2e-7, still far below any event gap
/// that matters (a clock of 10^300 would make every prediction land on the same time).
inline constexpr double max_state_time = 1e9;

/// A state to start from -- a new pour or a restored checkpoint -- checked as strictly as
/// the simulator's own states: |t| <= max_state_time; every position, velocity and local
/// time finite, with v² finite and local times not after t; advanced to t, each particle
/// within one box length of the box horizontally (synchronize() wraps it in), none
/// overlapping, below the plate or above the ceiling by more than `tol`. Throws
/// InvalidParameter naming the first bad value.
template <int Dim>
void validate_start_state(std::span<const ParticleState<Dim>> ps, double t,
                          const Layer<Dim>& layer, const Plate& plate, double g,
                          bool periodic_vertical, double tol = 1e-9,
                          double ceiling = std::numeric_limits<double>::infinity()) {
  require_range("state.time", t, -max_state_time, max_state_time, Bounds::closed);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& q = ps[i];
    const std::string at = "state.particles[" + std::to_string(i) + "]";
    for (int a = 0; a < Dim; ++a) {
      require_finite(at + ".r", q.r[a]);
      require_finite(at + ".v", q.v[a]);
    }
    require_finite(at + ".v²", q.v.squaredNorm());
    require_range(at + ".t", q.t, -max_state_time, t + event_time_tolerance * (1.0 + std::abs(t)),
                  Bounds::closed);
    const auto now = advanced(q, t, g).r;
    for (int a = 0; a < Dim - 1 || (periodic_vertical && a < Dim); ++a) {
      const double L = a < Dim - 1 ? layer.box[a] : layer.height;
      require_range(at + ".r (advanced to the state's time)", now[a], -L, 2.0 * L, Bounds::closed);
    }
  }
  const auto rep = check_configuration<Dim>(ps, t, layer, plate, g, periodic_vertical, ceiling);
  if (!(rep.max_overlap <= tol))
    throw InvalidParameter("state.particles", "an overlap of " + InvalidParameter::format(rep.max_overlap),
                           "no overlapping pair");
  if (!(rep.max_below_plate <= tol))
    throw InvalidParameter("state.particles", InvalidParameter::format(rep.max_below_plate) + " below the plate",
                           "every particle above the plate");
  if (!(rep.max_above_ceiling <= tol))
    throw InvalidParameter("state.particles", InvalidParameter::format(rep.max_above_ceiling) + " above the ceiling",
                           "every particle below the ceiling");
}

}  // namespace shaken::md
