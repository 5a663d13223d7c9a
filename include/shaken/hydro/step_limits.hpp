#pragma once
// What set each step's Δt (docs/hydro.md, "What limits the step"): the stable limits of
// physics.md §4.3 (scheme R) and §4.9 (scheme M), the caps and the controller around them,
// counted per step in Diagnostics::step_limits and reported as shares in every `shake`
// manifest.

#include <algorithm>
#include <array>
#include <cstdint>

namespace shaken::hydro {

/// The bound that set one step's Δt.
enum class StepLimit : int {
  advective,  ///< R: c_A Δz / max|u|; M: the CFL limit with the sound speed
  diffusive,  ///< the explicit viscous / conductive limit (none vertically for an IMEX stepper)
  cooling,    ///< c_G over the fastest collisional cooling rate
  cap,        ///< Params' dt_max
  growth,     ///< R's controller: Δt grows by at most dt_growth per step
  floor,      ///< R's dt_min, above every stable limit
  landing,    ///< shortened to land on a sample or cycle time
};
inline constexpr int step_limit_count = 7;
inline constexpr std::array<const char*, step_limit_count> step_limit_names{
    "advective", "diffusive", "cooling", "cap", "growth", "floor", "landing"};

/// The stable limit that binds among the three, or the cap when it is below them (ties go
/// to the first in the enum's order).
constexpr StepLimit smallest_limit(double advective, double diffusive, double cooling,
                                   double cap) noexcept {
  StepLimit l = StepLimit::advective;
  double m = advective;
  if (diffusive < m) l = StepLimit::diffusive, m = diffusive;
  if (cooling < m) l = StepLimit::cooling, m = cooling;
  if (cap < m) l = StepLimit::cap;
  return l;
}

/// Scheme R's step (step::AdaptiveEuler's controller): `dt` the step the controller chose
/// from `target` = max(min(stable limits), dt_min); `landed` when it was then shortened to
/// land on t_stop.
constexpr StepLimit controller_limit(double advective, double diffusive, double cooling,
                                     double dt_min, double dt_max, double dt,
                                     bool landed) noexcept {
  if (landed) return StepLimit::landing;
  const double stable = std::min({advective, diffusive, cooling});
  const double target = std::max(stable, dt_min);
  if (dt >= dt_max && dt_max <= target) return StepLimit::cap;
  if (dt < target) return StepLimit::growth;
  if (dt_min > stable) return StepLimit::floor;
  return smallest_limit(advective, diffusive, cooling, dt_max);
}

/// Steps counted by the limit that set them (trivially copyable: checkpointed as bytes).
struct StepLimitCounts {
  std::array<std::uint64_t, step_limit_count> steps{};
  void record(StepLimit l) noexcept { ++steps[static_cast<int>(l)]; }
  std::uint64_t operator[](StepLimit l) const noexcept { return steps[static_cast<int>(l)]; }
  std::uint64_t total() const noexcept {
    std::uint64_t s = 0;
    for (auto c : steps) s += c;
    return s;
  }
};

}  // namespace shaken::hydro
