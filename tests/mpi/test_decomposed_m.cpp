// Scheme M decomposed (muscl/decomposition.hpp, shaken/mpi/exchange.hpp) against the
// undecomposed solver, run under `mpirun -np K` (tests/mpi/CMakeLists.txt). As
// test_decomposed.cpp does for scheme R: rank 0 also runs the whole grid alone, and the
// decomposed run, gathered after each advance_to, must equal it bit for bit (fields, time,
// steps, Δt, stress integrals, wall stress, column mass, the floors' counts, first cells and
// mass). For the explicit SSP-RK2 and the IMEX ARS(2,2,2) steppers, in 2-D and 3-D, on every
// process grid that K allows; with the optional low-density smoothing (which reads the
// columns around); with a density floor high enough to act in the dilute top; and restored
// onto another process grid; then a fault in one rank's columns, thrown by every rank at the
// same step. On two ranks every rank runs two threads.
// Exits 1 naming the first difference.

#include "decomposed.hpp"

namespace {

using namespace decomposed;

/// The shared layer (decomposed.hpp) on scheme M's cells.
template <int D>
hy::Params<D, hy::model::Spheres> params(bool smoothing) {
  auto p = layer<D>();
  p.muscl.smoothing = smoothing;
  p.muscl.density_floor = 2e-3;  // acts in the dilute top of this layer (checked below)
  // two threads per rank on two ranks (on four, oversubscribed, one: 1, 2 and 5 threads in
  // one process are test_dims.cpp's)
  p.threads = size_ <= 2 ? 2 : 1;
  return p;
}

template <int D, class Stepper>
int run_case(std::array<int, 2> dims, bool smoothing, const std::string& stepper) {
  using Solver = hy::Solver<D, hy::model::Spheres, hy::scheme::Muscl, Stepper>;
  const auto p = params<D>(smoothing);
  const std::string what = "scheme M (" + stepper + "), " + std::to_string(D) + "-D, process grid " +
                           std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                           (smoothing ? ", smoothing" : "");
  Solver got(p);
  std::optional<Solver> want;
  if (rank_ == 0) want.emplace(p);
  const auto& g = got.grid();
  got.decompose(std::make_shared<shaken::mpi::CartesianExchange>(MPI_COMM_WORLD, hy::horizontal_counts(g), g.nz(), dims));
  const double f = p.shaking->frequency, t0 = got.time();
  const Solver* w = want ? &*want : nullptr;
  const auto floors_agree = [&](const std::string& when) {
    if (!want) return;
    const auto &eg = got.engine(), &ew = want->engine();
    check(same_bits(eg.floor_mass_added(), ew.floor_mass_added()) &&
              same_bits(eg.floor_mass_returned(), ew.floor_mass_returned()) &&
              got.diagnostics().negative_T.first_cell == want->diagnostics().negative_T.first_cell,
          what + ", " + when + ": the floors' mass or first cells");
  };
  for (int j = 1; j <= 2; ++j) {
    if (want) want->advance_to(t0 + 0.02 * j / f);
    got.advance_to(t0 + 0.02 * j / f);
    compare(got, w, what + ", sample " + std::to_string(j));
    floors_agree("sample " + std::to_string(j));
  }
  check(got.steps() > 20, what + ": a run of some steps (" + std::to_string(got.steps()) + ")");
  check(got.diagnostics().density_floor.count > 0, what + ": the density floor acted");
  restored_and_continued(p, got, want ? &*want : nullptr, dims, t0 + 0.06 / f, what);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  start(argc, argv);
  int cases = 0;
  for (const auto& dims : process_grids<3>()) {
    cases += run_case<3, hy::step::SspRk2>(dims, false, "SSP-RK2");
    cases += run_case<3, hy::step::Ars222>(dims, true, "ARS(2,2,2)");
  }
  for (const auto& dims : process_grids<2>()) {
    cases += run_case<2, hy::step::SspRk2>(dims, true, "SSP-RK2");
    cases += run_case<2, hy::step::Ars222>(dims, false, "ARS(2,2,2)");
  }
  return finish("decomposed continuum (scheme M)", cases);
}
