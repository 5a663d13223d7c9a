#pragma once
// Every particle at one time without touching the stored states (physics.md §2.2, §2.7):
// the copies a sample hands to its observers and particles_now() return.

#include <cstddef>
#include <span>
#include <vector>

#include "shaken/md/trajectory.hpp"

namespace shaken::md {

/// out[i] = ps[i] advanced to time t by free flight (advance()'s arithmetic, branch-free);
/// `out` is resized to ps.size() and keeps its capacity.
template <int Dim>
void states_at(std::span<const ParticleState<Dim>> ps, double t, double g,
               std::vector<ParticleState<Dim>>& out) {
  out.resize(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ParticleState<Dim> q = ps[i];
    const double dt = t - q.t;
    q.r += q.v * dt;
    q.r[Dim - 1] -= 0.5 * g * dt * dt;
    q.v[Dim - 1] -= g * dt;
    q.t = t;
    out[i] = q;
  }
}

}  // namespace shaken::md
