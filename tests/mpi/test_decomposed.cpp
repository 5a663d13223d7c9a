// The decomposed continuum (hydro/partition.hpp, shaken/mpi/exchange.hpp) against the
// undecomposed solver, run under `mpirun -np K` (tests/mpi/CMakeLists.txt: K = 1 ... 4).
// Rank 0 also runs the whole grid alone, and the decomposed run, gathered after each
// advance_to, must equal it bit for bit: every field on every point, the time, the step
// count and the controller's Δt, the stress integrals, the diagnostics (counts, the limits
// of the steps, the momentum budget), the wall stress and the column mass. In 2-D and 3-D,
// for every process grid that K allows, with one and two threads per rank, for both of the
// smoothing's forms, and for a run restored from a checkpoint on another process grid (its
// state; its counters start at the restore).
// Exits 1 naming the first difference.

#include <mpi.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <shaken/hydro.hpp>
#include <shaken/mpi/exchange.hpp>

namespace hy = shaken::hydro;

namespace {

int rank_ = 0, size_ = 1, failures_ = 0;

void check(bool ok, const std::string& what) {
  if (ok) return;
  ++failures_;
  std::fprintf(stderr, "rank %d of %d: FAILED: %s\n", rank_, size_, what.c_str());
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// got (decomposed, on every rank) against want (rank 0's undecomposed solver; null on the
/// other ranks, which take part in the collective calls only).
template <class Solver>
void compare(const Solver& got, const Solver* want_or_null, const std::string& what, bool counters = true) {
  const double mass = got.column_mass();  // collective
  const auto sg = got.wall_stress();      // collective
  if (!want_or_null) return;
  const Solver& want = *want_or_null;
  const auto &g = got.state(), &w = want.state();
  for (std::size_t f = 0; f < g.fields.size(); ++f)
    for (std::size_t i = 0; i < g.fields[f].size(); ++i)
      if (!same_bits(g.fields[f][i], w.fields[f][i])) {
        check(false, what + ": field " + std::to_string(f) + " at cell " + std::to_string(i) + ": " +
                         std::to_string(g.fields[f][i]) + " against " + std::to_string(w.fields[f][i]));
        return;
      }
  check(same_bits(g.time, w.time) && g.steps == w.steps && same_bits(g.dt, w.dt), what + ": time, steps or dt");
  check(same_bits(g.plate_stress_integral, w.plate_stress_integral) &&
            same_bits(g.ceiling_stress_integral, w.ceiling_stress_integral) && same_bits(g.stress_time, w.stress_time),
        what + ": stress integrals");
  check(same_bits(mass, want.column_mass()), what + ": column mass");
  const auto sw = want.wall_stress();
  check(same_bits(sg.plate, sw.plate) && same_bits(sg.ceiling, sw.ceiling), what + ": wall stress");
  if (!counters) return;  // a restored solver counts from its restore
  const auto &dg = got.diagnostics(), &dw = want.diagnostics();
  check(dg.negative_T.count == dw.negative_T.count && dg.density_floor.count == dw.density_floor.count &&
            dg.density_floor.first_cell == dw.density_floor.first_cell && dg.step_limits.steps == dw.step_limits.steps &&
            same_bits(dg.max_abs_mass_correction, dw.max_abs_mass_correction),
        what + ": diagnostics");
  const auto &mg = dg.momentum, &mw = dw.momentum;
  check(same_bits(mg.walls, mw.walls) && same_bits(mg.update, mw.update) && same_bits(mg.smoothing, mw.smoothing) &&
            same_bits(mg.smoothing_walls, mw.smoothing_walls) && same_bits(mg.renormalisation, mw.renormalisation) &&
            same_bits(mg.density_dissipation, mw.density_dissipation) && same_bits(mg.floor, mw.floor),
        what + ": momentum budget");
}

/// A small layer of S = 8, Γ = 5.68 with the lateral noise of the initial layer, so that
/// every column differs from its neighbours.
template <int D>
hy::Params<D, hy::model::Spheres> params(int threads, bool conservative, bool budget) {
  auto p = hy::reference_params<D>(8.0, 5.68);
  p.Lz = 24.0;
  p.dz = 0.5;
  if constexpr (D == 3) {
    p.box = {7.0, 6.0};  // 7 x 6 columns: uneven blocks for 2 and 4 ranks
    p.dx = {1.0, 1.0};
  } else {
    p.box = {9.0};
    p.dx = {1.0};
  }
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
  // restored from the whole state (3-D: on the transposed process grid), and continued
  Solver again(p);
  again.restore(got.state());
  const std::array<int, 2> other = D == 3 ? std::array<int, 2>{dims[1], dims[0]} : std::array<int, 2>{0, 0};
  again.decompose(std::make_shared<shaken::mpi::CartesianExchange>(MPI_COMM_WORLD, hy::horizontal_counts(g), g.nz(), other));
  if (want) want->advance_to(t0 + 0.1 / f);
  again.advance_to(t0 + 0.1 / f);
  compare(again, w, what + ", restored and continued", false);
}

/// Every process grid of size_ ranks whose blocks are at least two columns wide.
template <int D>
std::vector<std::array<int, 2>> process_grids() {
  const std::array<int, 2> n = D == 3 ? std::array<int, 2>{7, 6} : std::array<int, 2>{9, 1};
  std::vector<std::array<int, 2>> out;
  for (int px = 1; px <= size_; ++px)
    if (size_ % px == 0) {
      const int py = size_ / px;
      if (n[0] / px >= 2 && (py == 1 || n[1] / py >= 2)) out.push_back({px, py});
    }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;  // the solvers' threads never call MPI (core/team.hpp: Team::single)
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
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
  int total = failures_;
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (rank_ == 0)
    std::printf("decomposed continuum, %d ranks: %d cases, %s\n", size_, cases, total ? "FAILED" : "all bit-identical");
  MPI_Finalize();
  return total == 0 && cases > 0 ? 0 : 1;
}
