// Scheme M's IMEX stepper ARS(2,2,2) (physics.md §4.10) against its explicit SSP-RK2 on the
// same column, the stepper the only difference: issue 27's criteria, z̄_max within 0.05σ,
// the time-averaged lab-frame ν within 0.01 over 1 <= Z <= 40 and the cycle-averaged plate
// stress balance within 1 %. Production grid Δz = 0.125, 10 sampled cycles after 20, on the
// reproduction's cases cheap enough for the test command (docs/hydro.md, "The IMEX stepper
// of scheme M", has all eight; the others cost 1-4 CPU minutes each explicitly).
#include <doctest/doctest.h>

#include <cmath>

#include "column_averages.hpp"
#include "shaken/hydro.hpp"

using namespace shaken::hydro;

namespace {
struct Run {
  column_averages::Averages avg;
  double balance = 0.0;  ///< (Π_zz(plate) − Π_zz(ceiling)) / (M g), over the sampled cycles
};

template <class Stepper>
Run run(const Params<1, model::Spheres>& p, int first, int cycles) {
  Solver<1, model::Spheres, scheme::Muscl, Stepper> s(p);
  const double f = p.shaking->frequency;
  s.advance_to(first / f);
  s.reset_stress_average();
  Run r;
  r.avg = column_averages::sample(s, f, first, cycles);
  const auto w = s.stress_average();
  r.balance = (w.plate - w.ceiling) / p.column_mass;
  CHECK(std::abs(s.column_mass() / p.column_mass - 1.0) < 1e-12);  // both conserve mass
  return r;
}

void compare(double S, double Gamma) {
  const auto p = reference_params<1>(S, Gamma);
  const Run ex = run<step::SspRk2>(p, 20, 10);
  const Run im = run<step::Ars222>(p, 20, 10);
  const double dnu = column_averages::max_dnu(ex.avg, im.avg, 1.0);
  MESSAGE("S = " << S << ", Gamma = " << Gamma << ": zmax explicit " << ex.avg.zmax << ", IMEX "
          << im.avg.zmax << "; max |d nu| (1 <= Z <= 40) " << dnu << "; stress balance "
          << ex.balance << " / " << im.balance << "; steps " << ex.avg.steps << " / "
          << im.avg.steps << " (" << ex.avg.seconds << " s / " << im.avg.seconds << " s)");
  CHECK(std::abs(ex.avg.zmax - im.avg.zmax) < 0.05);
  CHECK(dnu < 0.01);
  CHECK(std::abs(im.balance / ex.balance - 1.0) < 0.01);
  CHECK(im.avg.steps < ex.avg.steps);  // what the stepper is for
}
}  // namespace

TEST_CASE("IMEX scheme M against explicit scheme M: S = 8, Gamma = 56.5") { compare(8.0, 56.5); }
TEST_CASE("IMEX scheme M against explicit scheme M: S = 8, Gamma = 28.3") { compare(8.0, 28.3); }
TEST_CASE("IMEX scheme M against explicit scheme M: S = 50, Gamma = 56.5") { compare(50.0, 56.5); }
