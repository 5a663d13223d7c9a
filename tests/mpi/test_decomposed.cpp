// The decomposed continuum (hydro/partition.hpp, shaken/mpi/exchange.hpp) against the
// undecomposed solver, run under `mpirun -np K` (tests/mpi/CMakeLists.txt: K = 1 ... 4).
// Rank 0 also runs the whole grid alone, and the decomposed run, gathered after each
// advance_to, must equal it bit for bit: every field on every point, the time, the step
// count and the controller's Δt, the stress integrals, the diagnostics (counts, the limits
// of the steps, the momentum budget), the wall stress and the column mass. In 2-D and 3-D,
// for every process grid that K allows, with one and two threads per rank, for both of the
// smoothing's forms, and for a run restored from a checkpoint on another process grid (its
// state; its counters start at the restore); then a fault in one rank's columns, thrown by
// every rank at the same step.
// Exits 1 naming the first difference.

#include "decomposed.hpp"

namespace {

using namespace decomposed;

/// The shared layer (decomposed.hpp) with scheme R's switches.
template <int D>
hy::Params<D, hy::model::Spheres> params(int threads, bool conservative, bool budget) {
  auto p = layer<D>();
  p.threads = threads;
  p.reference.momentum_conserving_smoothing = conservative;
  p.reference.momentum_budget = budget;
  return p;
}

template <int D>
void run_case(std::array<int, 2> dims, int threads, bool conservative, bool budget) {
  using Solver = hy::Solver<D, hy::model::Spheres>;
  const auto p = params<D>(threads, conservative, budget);
  const std::string what = std::to_string(D) + "-D, process grid " + std::to_string(dims[0]) + " x " +
                           std::to_string(dims[1]) + ", " + std::to_string(threads) + " thread(s), " +
                           (conservative ? "flux-form" : "blended") + " smoothing" + (budget ? ", budget" : "");
  Solver got(p);
  std::optional<Solver> want;
  if (rank_ == 0) want.emplace(p);
  const auto& g = got.grid();
  got.decompose(std::make_shared<shaken::mpi::CartesianExchange>(MPI_COMM_WORLD, hy::horizontal_counts(g), g.nz(), dims));
  const double f = p.shaking->frequency, t0 = got.time();
  if (budget) {
    if (want) want->reset_momentum_budget();
    got.reset_momentum_budget();
  }
  const Solver* w = want ? &*want : nullptr;
  for (int j = 1; j <= 2; ++j) {
    if (want) want->advance_to(t0 + 0.03 * j / f);
    got.advance_to(t0 + 0.03 * j / f);
    compare(got, w, what + ", sample " + std::to_string(j));
  }
  check(got.steps() > 100, what + ": a run of some steps (" + std::to_string(got.steps()) + ")");
  restored_and_continued(p, got, want ? &*want : nullptr, dims, t0 + 0.1 / f, what);
}

}  // namespace

int main(int argc, char** argv) {
  start(argc, argv);
  int cases = 0;
  for (const auto& dims : process_grids<3>()) {
    run_case<3>(dims, 1, true, false);
    run_case<3>(dims, 2, false, true);
    cases += 2;
  }
  for (const auto& dims : process_grids<2>()) {
    run_case<2>(dims, 1, true, true);
    run_case<2>(dims, 2, false, false);
    cases += 2;
  }
  // a grid too narrow for the ranks is refused, naming the process grid
  if (size_ > 1) {
    bool refused = false;
    try {
      shaken::mpi::CartesianExchange x(MPI_COMM_WORLD, {2 * size_ - 1, 1}, 5, {size_, 1});
    } catch (const shaken::InvalidParameter& e) {
      refused = std::string(e.what()).find("at least 2 columns wide") != std::string::npos;
    }
    check(refused, "a process grid of blocks narrower than 2 columns refused");
  }
  return finish("decomposed continuum (scheme R)", cases);
}
