// Scheme M against scheme R on the two cases of physics.md §4.8 (S = 8, Γ = 5.68 and
// Γ = 56.5): time-averaged lab-frame ν(Z) within 0.02 for Z <= 40 and z̄_max within 0.25σ.
// Lab mapping and z_max as in §5.2-§5.3 (linear interpolation, 3-point parabola).
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "column_averages.hpp"
#include "shaken/hydro.hpp"

using namespace shaken::hydro;

namespace {
using column_averages::Averages;
using column_averages::max_dnu;
using column_averages::sample;

void compare(double Gamma, double dz_reference, double dz_muscl, int first, int cycles) {
  auto pr = reference_params<1>(8.0, Gamma);
  auto pm = pr;
  pr.dz = dz_reference;
  pm.dz = dz_muscl;
  const double f = pr.shaking->frequency;
  ReferenceColumn r(pr);
  Solver<1, model::Spheres, scheme::Muscl, step::SspRk2> m(pm);
  const Averages ar = sample(r, f, first, cycles);
  const Averages am = sample(m, f, first, cycles);
  const double dnu = max_dnu(ar, am);
  MESSAGE("S = 8, Gamma = " << Gamma << ", R at dz = " << dz_reference
          << ", M at dz = " << dz_muscl << ", cycles " << first << "-" << first + cycles
          << ": max |nu_M - nu_R| (Z <= 40) = " << dnu << ", zmax R = " << ar.zmax
          << ", M = " << am.zmax << "; steps R " << ar.steps << " (" << ar.seconds << " s), M "
          << am.steps << " (" << am.seconds << " s); M mass change "
          << m.column_mass() / pm.column_mass - 1.0 << "; M density floor "
          << m.diagnostics().density_floor.count << " cell hits");
  CHECK(std::abs(m.column_mass() / pm.column_mass - 1.0) < 1e-12);  // §6.11, conservative
  CHECK(dnu < 0.02);
  CHECK(std::abs(ar.zmax - am.zmax) < 0.25);
}

/// What halving Δz changes (physics.md §6.12's two criteria).
struct GridStep {
  double dzmax;  ///< z̄_max(Δz/2) − z̄_max(Δz)
  double dnu;    ///< max |Δν| of the time-averaged profiles (Z <= 40)
};

/// The solver S on the grid p.dz and with Δz halved, sampled over cycles [first, first +
/// cycles).
template <class S>
GridStep grid_step(const std::string& what, Params<1, model::Spheres> p, int first, int cycles) {
  const double f = p.shaking->frequency, dz = p.dz;
  S a(p);
  p.dz = dz / 2;
  S b(p);
  const Averages x = sample(a, f, first, cycles), y = sample(b, f, first, cycles);
  const GridStep r{y.zmax - x.zmax, max_dnu(x, y)};
  MESSAGE(what << ", dz " << dz << " -> " << dz / 2 << ": zmax " << x.zmax << " -> " << y.zmax
          << ", max |d nu| (Z <= 40) = " << r.dnu);
  return r;
}
}  // namespace

// Scheme R on its production grid, Δz = 0.125 (on the paper's 0.25 it is not converged at
// Γ = 56.5: halving Δz moves its z̄_max from 5.74 to 6.01, see below). M at Δz = 0.25
// gives 6.13 (measured with the flux-form smoothing of u: R 6.006, Δν 0.0072, Δz̄_max
// 0.13; with [RC]'s blend: Δν 0.008, Δz̄_max 0.09; before the density dissipation of R:
// Δν 0.013, Δz̄_max 0.17).
TEST_CASE("scheme M reproduces scheme R: S = 8, Gamma = 56.5") {
  compare(56.5, 0.125, 0.25, 50, 50);
}

// physics.md §6.12 as it is written: halving Δz from the paper's 0.25 to 0.125 changes
// z̄_max by < 0.25σ and the time-averaged ν by < 0.02 (S = 8, Γ = 56.5; cycles 50-100
// sampled instead of 150-250, for cost). Scheme R misses it on the paper's grid, which is
// why its production grid is Δz = 0.125 (the next test checks §6.12 there). This test
// checks the known failure as measured, so that it turns red if the failure changes
// in either direction or the run fails: z̄_max moves by 0.262σ (5.744 -> 6.006, default
// controls with the flux-form smoothing of u; 0.275σ with [RC]'s blend, 0.29σ before the
// density dissipation), more than §6.12's 0.25σ and less than 0.3σ, while max |Δν| = 0.017
// meets its criterion. (A first, mirror-ghost wall closure passed §6.12 here at 0.243σ,
// but only through an O(1) error at the wall node that does not vanish with Δz; it failed
// hydrostatics (a), see docs/hydro.md.)
TEST_CASE("scheme R on the paper's grid dz = 0.25 misses grid convergence by the known "
          "margin (0.25-0.30 sigma), S = 8, Gamma = 56.5") {
  auto p = reference_params<1>(8.0, 56.5);
  p.dz = 0.25;
  const GridStep r = grid_step<ReferenceColumn>("scheme R", p, 50, 50);
  CHECK(r.dzmax > 0.25);  // §6.12 fails on this grid ...
  CHECK(r.dzmax < 0.30);  // ... by the measured margin, toward the finer grid
  CHECK(r.dnu < 0.02);    // the profile criterion holds
}

// physics.md §6.12 on scheme R's production grid: Δz = 0.125 halved to 0.0625. The failure
// above is the size of R's error constant, not a lack of convergence: on three
// grids z̄_max converges at second order, as a centred scheme should (first-order terms,
// e.g. a smoothing whose strength does not fall with Δz, would give an observed order near
// 1). Measured (cycles 50-100, default controls, flux-form smoothing of u): 5.744, 6.006,
// 6.070 for Δz = 0.25, 0.125, 0.0625, observed order log2(0.262/0.064) = 2.04, Richardson
// error of Δz = 0.25 ≈ 0.35σ, of Δz = 0.125 ≈ 0.085σ; the §6.12 criterion holds one level
// finer (0.125 -> 0.0625: 0.064σ, max |Δν| 0.0037). With [RC]'s blend for u: 5.767, 6.042,
// 6.106, order 2.1. See docs/hydro.md.
TEST_CASE("grid convergence of scheme R on its production grid dz = 0.125 (second order over "
          "three grids), S = 8, Gamma = 56.5") {
  auto p = reference_params<1>(8.0, 56.5);
  const double f = p.shaking->frequency;
  std::vector<Averages> r;
  for (const double dz : {0.25, 0.125, 0.0625}) {
    p.dz = dz;
    ReferenceColumn s(p);
    r.push_back(sample(s, f, 50, 50));
  }
  const double d1 = r[1].zmax - r[0].zmax, d2 = r[2].zmax - r[1].zmax;
  const double order = std::log2(std::abs(d1 / d2));
  const double dnu = max_dnu(r[1], r[2]);
  MESSAGE("scheme R, zmax at dz 0.25, 0.125, 0.0625: " << r[0].zmax << ", " << r[1].zmax << ", "
          << r[2].zmax << "; observed order " << order << "; dz 0.125 -> 0.0625: max |d nu| "
          << dnu << " (" << r[2].seconds << " s at 0.0625)");
  CHECK(d1 * d2 > 0.0);  // monotone approach
  CHECK(order > 1.5);
  CHECK(std::abs(d2) < 0.25);
  CHECK(dnu < 0.02);
}

TEST_CASE("grid convergence of scheme M, S = 8, Gamma = 56.5") {
  using M2 = Solver<1, model::Spheres, scheme::Muscl, step::SspRk2>;
  auto p = reference_params<1>(8.0, 56.5);
  p.dz = 0.25;
  const GridStep r = grid_step<M2>("scheme M", p, 30, 30);
  CHECK(std::abs(r.dzmax) < 0.25);
  CHECK(r.dnu < 0.02);
}

// Γ = 5.68: the motion is periodic (after ~15 cycles the per-cycle means of z_max vary by
// 0.002σ in both schemes, over cycles 30-130), so z̄_max differences are not averaging noise.
// With both on Δz = 0.25, z̄_max differed by 1.06σ (R 4.153, M 5.210 over cycles 30-130;
// max |Δν| 0.008), all of it at one of the 8 sample phases, f t = 0 mod 1, when the layer
// lands: the profile then has two nearly equal maxima, the compressed gas at the plate and
// the layer at ≈ 8σ. R's wall node (a point value on the plate, ν = 0.201) is above the
// layer's peak (0.185), so z_max = 0; M's first cell (the mean over [0, Δz], ν = 0.181) is
// just below it (0.183), so z_max = 8.25 at that phase (8.25/8 = 1.03σ of the mean); the
// other seven phase means agree within 0.13σ. The mass-conserving floor (M used to gain
// 1.3 % over 130 cycles) moved M's z̄_max by only 0.005. Halving M's cells resolves the
// plate layer: M at Δz = 0.125 gives ν = 0.189 in its first cell (above the layer's 0.184)
// and z̄_max = 4.166 over cycles 30-40, against R 4.153 (Δz = 0.25) and 4.146 (Δz = 0.125,
// R is converged here); max |Δν| 0.009. So the test compares M at Δz = 0.125 with R on its
// production grid, Δz = 0.125, as in the Γ = 56.5 case (measured, cycles 20-30: M 4.168,
// R 4.151, max |Δν| 0.0016; with [RC]'s blend for R's u: R 4.148, max |Δν| 0.0089).
TEST_CASE("scheme M reproduces scheme R: S = 8, Gamma = 5.68") {
  compare(5.68, 0.125, 0.125, 20, 10);
}
