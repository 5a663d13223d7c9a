#pragma once
// Whole-system observables of lazily updated particle states (physics.md §2.7): energy,
// momentum and granular temperature at one time, each particle advanced on the fly.

#include <span>

#include "shaken/core/vec.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

/// Kinetic + potential energy Σ(½v² + φ(z)) at time `now`, φ the walls' potential
/// (g z for a layer, 0 in a periodic box).
template <int Dim, class Walls>
double total_energy(std::span<const ParticleState<Dim>> ps, double now, double g,
                    const Walls& walls) {
  double e = 0.0;
  for (const auto& q : ps) {
    const auto p = advanced(q, now, g);
    e += 0.5 * p.v.squaredNorm() + walls.potential(p.r[Dim - 1], g);
  }
  return e;
}

/// Total momentum Σ v at time `now` (m = 1).
template <int Dim>
Vec<Dim> total_momentum(std::span<const ParticleState<Dim>> ps, double now, double g) {
  Vec<Dim> m = Vec<Dim>::Zero();
  for (const auto& q : ps) m += flight_velocity<Dim>(q.v, now - q.t, g);
  return m;
}

/// Granular temperature Σ|v − V_cm|²/(d N) at time `now`.
template <int Dim>
double granular_temperature(std::span<const ParticleState<Dim>> ps, double now, double g) {
  const Vec<Dim> vc = total_momentum<Dim>(ps, now, g) / static_cast<double>(ps.size());
  double s = 0.0;
  for (const auto& q : ps) s += (flight_velocity<Dim>(q.v, now - q.t, g) - vc).squaredNorm();
  return s / (Dim * static_cast<double>(ps.size()));
}

}  // namespace shaken::md
