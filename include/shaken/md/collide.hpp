#pragma once
// Collision rules for smooth inelastic hard particles (physics.md §2.3, §2.4).
// Pure functions: they change only the velocities passed in and return what the
// bookkeeping needs (the restitution used, the energy dissipated, the impulse).

#include "shaken/core/vec.hpp"

namespace shaken::md {

struct PairOutcome {
  double vn = 0.0;           ///< normal relative velocity before (negative: approaching)
  double eps = 1.0;          ///< restitution applied
  double impulse = 0.0;      ///< |Δp| given to each particle, ½(1+ε)|v_n| (m = 1)
  double dissipated = 0.0;   ///< ¼(1−ε²) v_n²
  bool collided = false;     ///< false if the pair was not approaching (nothing changed)
};

/// Pair collision with unit normal k (from j to i). Momentum is conserved to round-off and
/// the kinetic energy drops by exactly ¼(1−ε²)v_n² (m = 1). Tangential parts are unchanged.
template <int Dim, class Restitution>
PairOutcome collide_pair(Vec<Dim>& vi, Vec<Dim>& vj, const Vec<Dim>& k, const Restitution& law) {
  PairOutcome o;
  o.vn = (vi - vj).dot(k);
  if (!(o.vn < 0.0)) return o;
  o.eps = law(-o.vn);
  const double d = 0.5 * (1.0 + o.eps) * o.vn;  // negative
  vi -= d * k;
  vj += d * k;
  o.impulse = -d;
  o.dissipated = 0.25 * (1.0 - o.eps * o.eps) * o.vn * o.vn;
  o.collided = true;
  return o;
}

struct WallOutcome {
  double vrel = 0.0;        ///< v_z − w before (negative: approaching)
  double eps = 1.0;
  double impulse = 0.0;     ///< v_z' − v_z (positive: upward push on the particle)
  double dissipated = 0.0;  ///< ½(1−ε²) v_rel² (energy lost in the wall's frame)
  double work = 0.0;        ///< work done by the wall on the particle = ΔKE + dissipated
  bool collided = false;
};

/// Collision of a particle's velocity component `vz` along the wall normal `normal`
/// (+1: the wall is below, the plate; −1: the wall is above, the ceiling) with a wall moving
/// at velocity `w`. v_z' = w − ε v_rel with v_rel = v_z − w (physics.md §2.4).
template <class Restitution>
WallOutcome collide_wall(double& vz, double w, double normal, const Restitution& law) {
  WallOutcome o;
  o.vrel = vz - w;
  if (!(o.vrel * normal < 0.0)) return o;  // not approaching
  o.eps = law(std::abs(o.vrel));
  const double before = vz;
  vz = w - o.eps * o.vrel;
  o.impulse = vz - before;
  o.dissipated = 0.5 * (1.0 - o.eps * o.eps) * o.vrel * o.vrel;
  o.work = 0.5 * (vz * vz - before * before) + o.dissipated;
  o.collided = true;
  return o;
}

}  // namespace shaken::md
