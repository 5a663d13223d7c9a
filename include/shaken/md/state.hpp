#pragma once
// What the event-driven MD simulator counts and saves: event counters, the skin-event
// counts of neighbours::Shell, momentum and energy bookkeeping, the energy budget per
// cycle, the restorable State and the Snapshot a sampling observer sees (docs/md.md).

#include <bit>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "shaken/core/error.hpp"
#include "shaken/core/layer.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/md/check.hpp"
#include "shaken/md/collide.hpp"
#include "shaken/md/event.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

/// Executed events by kind, stale pops and other counters.
struct Counters {
  std::uint64_t pair = 0, plate = 0, ceiling = 0, cell = 0, sample = 0, cycle = 0;
  std::uint64_t stale = 0;            ///< stale events popped and discarded
  std::uint64_t same_time = 0;        ///< collisions at exactly the previous collision's time
  std::uint64_t not_approaching = 0;  ///< contact events found separating (no change)
  std::uint64_t syncs = 0;
  std::uint64_t hash = 1469598103934665603ull;  ///< FNV-style hash of the executed events
  std::uint64_t collisions() const noexcept { return pair + plate + ceiling; }
  /// Mixes an executed event (time, particles or schedule index, kind) into the hash.
  void record(const Event& e) noexcept {
    mix(std::bit_cast<std::uint64_t>(e.t));
    mix((static_cast<std::uint64_t>(static_cast<std::uint32_t>(e.i)) << 32) |
        static_cast<std::uint32_t>(e.j));
    mix(static_cast<std::uint64_t>(e.kind));
  }
  void mix(std::uint64_t x) noexcept { hash = (hash ^ x) * 1099511628211ull; }
  std::uint64_t events() const noexcept { return pair + plate + ceiling + cell + sample + cycle; }
};

/// neighbours::Shell: what the skin events did. A skin event with the particle at least
/// δ/2 from its centre rebuilds its list; one that finds it nearer (possible only under
/// gravity, where the exit time is a lower bound) re-checks: it only re-schedules.
struct SkinCounts {
  std::uint64_t rebuilds = 0, rechecks = 0;
};

/// Cumulative momentum and energy bookkeeping (m = g = σ = 1 unless g is changed).
struct Diagnostics {
  double plate_impulse = 0.0;    ///< Σ momentum delivered by the plate to the particles (up)
  double ceiling_impulse = 0.0;  ///< Σ momentum delivered by the ceiling (downward, > 0)
  double plate_work = 0.0;       ///< work done by the plate on the particles
  double dissipated_pair = 0.0;  ///< kinetic energy lost in pair collisions
  double dissipated_wall = 0.0;  ///< kinetic energy lost in plate and ceiling collisions
  double virial = 0.0;           ///< Σ over pair collisions of r_ij·Δp_i = σ ½(1+ε)|v_n|
};

/// Books a pair collision's outcome (dist: the distance of the centres).
inline void tally_pair(Counters& c, Diagnostics& d, const PairOutcome& o, double dist) noexcept {
  if (!o.collided) return void(++c.not_approaching);
  ++c.pair;
  d.dissipated_pair += o.dissipated;
  d.virial += dist * o.impulse;
}
/// Books a wall collision's outcome (the plate's, or the ceiling's).
inline void tally_wall(Counters& c, Diagnostics& d, const WallOutcome& o, bool plate) noexcept {
  if (!o.collided) return void(++c.not_approaching);
  d.dissipated_wall += o.dissipated;
  if (plate) {
    ++c.plate;
    d.plate_impulse += o.impulse;
    d.plate_work += o.work;
  } else {
    ++c.ceiling;
    d.ceiling_impulse -= o.impulse;
  }
}

/// Energy budget at a cycle boundary (cumulative values at that time).
struct CycleBudget {
  std::int64_t cycle = 0;
  double time = 0.0;
  double energy = 0.0;      ///< kinetic + potential Σ(½v² + g z)
  double plate_work = 0.0;  ///< cumulative
  double dissipated = 0.0;  ///< cumulative (pair + wall)
};

/// Everything needed to continue a run bit-identically (after synchronize()).
template <int Dim>
struct State {
  double time = 0.0;
  std::vector<ParticleState<Dim>> particles;
  Counters counters{};
  Diagnostics diagnostics{};
  std::int64_t next_sample = 0;
  std::int64_t next_cycle = 1;
  double initial_energy = 0.0;
  std::vector<CycleBudget> budget;
};

/// Every check of a state to restore: exactly layer.N particles, each valid at the state's
/// time (validate_start_state, check.hpp), and the schedule counters, pushed as 32-bit event
/// indices (a negative sample index would make the simulator count up to the present one by
/// one), and a finite initial energy.
template <int Dim>
void validate_restore(const State<Dim>& s, const Layer<Dim>& layer, const Plate& plate, double g,
                      bool periodic_vertical, std::int64_t sample_count,
                      double ceiling = std::numeric_limits<double>::infinity()) {
  if (static_cast<std::int64_t>(s.particles.size()) != layer.N)
    throw InvalidParameter("state.particles", std::to_string(s.particles.size()),
                           "exactly layer.N = " + std::to_string(layer.N) + " particles");
  validate_start_state<Dim>(s.particles, s.time, layer, plate, g, periodic_vertical, 1e-9, ceiling);
  constexpr auto imax = std::numeric_limits<std::int32_t>::max();
  if (s.next_sample < 0 || s.next_sample > imax || (sample_count >= 0 && s.next_sample > sample_count))
    throw InvalidParameter("state.next_sample", std::to_string(s.next_sample),
                           "[0, sample_count] (at most 2^31 - 1)");
  if (s.next_cycle < 1 || s.next_cycle > imax)
    throw InvalidParameter("state.next_cycle", std::to_string(s.next_cycle), "[1, 2^31 - 1]");
  require_finite("state.initial_energy", s.initial_energy);
}

/// What a sampling observer sees: every particle advanced to time t.
template <int Dim>
struct Snapshot {
  double time = 0.0;
  std::int64_t index = 0;  ///< sample number j (t = sample_start + j Δt)
  std::span<const ParticleState<Dim>> particles;
};

}  // namespace shaken::md
