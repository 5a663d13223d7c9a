#pragma once
// Events of the event-driven MD and their total order (physics.md §2.5).
//
// An event is owned by particle `i` (or by nobody for scheduled events such as samples).
// It records the collision counters of the particles it involves; when popped, it is
// stale if a counter has changed since the prediction. Events are ordered by time, ties
// broken by the push sequence number, so every queue yields the same sequence.

#include <cstdint>

namespace shaken::md {

enum class EventKind : std::uint8_t {
  pair = 0,     ///< particle-particle contact (i with partner j)
  plate = 1,    ///< particle i hits the oscillating plate
  ceiling = 2,  ///< particle i hits the ceiling
  cell = 3,     ///< particle i leaves its cell (j = axis * 2 + (upward ? 1 : 0)) or, with
                ///< neighbours::Shell, its skin sphere (j = -1)
  sample = 4,   ///< scheduled sampling time (no owner)
  cycle = 5,    ///< plate-cycle boundary: energy budget, optional synchronisation
};
inline constexpr int n_event_kinds = 6;

struct Event {
  double t = 0.0;             ///< absolute time of the event
  std::uint64_t seq = 0;      ///< push sequence number (tie-break)
  std::int32_t i = -1;        ///< owner particle (-1 for scheduled events)
  std::int32_t j = -1;        ///< partner particle, cell-crossing code or schedule index
  std::uint32_t ci = 0;       ///< owner's collision counter at prediction
  std::uint32_t cj = 0;       ///< partner's collision counter at prediction
  EventKind kind = EventKind::pair;
};

/// Strict total order used by every queue: earlier time first, then lower sequence number.
inline bool earlier(const Event& a, const Event& b) noexcept {
  return a.t < b.t || (a.t == b.t && a.seq < b.seq);
}

}  // namespace shaken::md
