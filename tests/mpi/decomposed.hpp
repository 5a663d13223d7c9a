#pragma once
// The checks the decomposed-continuum programs share (test_decomposed.cpp: scheme R;
// test_decomposed_m.cpp: scheme M): a failure counter, bit-for-bit comparison of a
// decomposed solver with the undecomposed one, the process grids a rank count allows, and
// the end of the program.

#include <mpi.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <shaken/hydro.hpp>
#include <shaken/mpi/exchange.hpp>

namespace decomposed {

namespace hy = shaken::hydro;

inline int rank_ = 0, size_ = 1, failures_ = 0;

inline void check(bool ok, const std::string& what) {
  if (ok) return;
  ++failures_;
  std::fprintf(stderr, "rank %d of %d: FAILED: %s\n", rank_, size_, what.c_str());
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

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
/// every column differs from its neighbours: 7 x 6 columns in 3-D (uneven blocks for 2 and
/// 4 ranks), 9 in 2-D, 48 cells or nodes of 0.5 high.
template <int D>
inline hy::Params<D, hy::model::Spheres> layer() {
  auto p = hy::reference_params<D>(8.0, 5.68);
  p.Lz = 24.0;
  p.dz = 0.5;
  if constexpr (D == 3) {
    p.box = {7.0, 6.0};
    p.dx = {1.0, 1.0};
  } else {
    p.box = {9.0};
    p.dx = {1.0};
  }
  return p;
}

/// Every process grid of size_ ranks whose blocks are at least two columns wide.
template <int D>
inline std::vector<std::array<int, 2>> process_grids() {
  const std::array<int, 2> n = D == 3 ? std::array<int, 2>{7, 6} : std::array<int, 2>{9, 1};
  std::vector<std::array<int, 2>> out;
  for (int px = 1; px <= size_; ++px)
    if (size_ % px == 0) {
      const int py = size_ / px;
      if (n[0] / px >= 2 && (py == 1 || n[1] / py >= 2)) out.push_back({px, py});
    }
  return out;
}

/// A non-finite density in one column of the last rank's block only (put into every rank's
/// copy of the state, as a fault found there would be): every rank must throw SolverFault
/// at the same step, not only the rank that owns the column (a rank that went on would wait
/// for the others in its next exchange for ever: the test's timeout).
template <class Solver>
void fault_everywhere(Solver& s, const std::string& what) {
  const auto& g = s.grid();
  const auto counts = hy::horizontal_counts(g);
  const auto b = s.engine().exchange().block();
  std::array<int, 2> last{b.begin[0], b.begin[1]};  // this rank's first column ...
  MPI_Allreduce(MPI_IN_PLACE, last.data(), 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);  // ... the last rank's
  const std::size_t col = static_cast<std::size_t>(last[0]) * static_cast<std::size_t>(counts[1]) +
                          static_cast<std::size_t>(last[1]);
  const std::size_t cell = col * static_cast<std::size_t>(g.nz()) + static_cast<std::size_t>(g.nz() / 2);
  s.engine().state().fields[Solver::Fi::n][cell] = std::numeric_limits<double>::quiet_NaN();
  unsigned long long steps = 0;
  int threw = 0;
  try {
    s.advance_to(s.time() + 1.0);
  } catch (const hy::SolverFault&) {
    threw = 1;
    steps = s.steps();
  }
  int all = threw;
  MPI_Allreduce(MPI_IN_PLACE, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  check(all == 1, what + ": a non-finite value in the last rank's columns thrown on every rank");
  unsigned long long lo = steps, hi = steps;
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_UNSIGNED_LONG_LONG, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  check(lo == hi, what + ": the fault thrown at the same step on every rank");
}

/// A solver restored from got's whole state and divided over the transposed process grid
/// (3-D; 2-D: MPI_Dims_create's), run on to t beside want (rank 0's undecomposed solver, or
/// null) and compared; then the fault check on it.
template <class Solver>
void restored_and_continued(const typename Solver::ParamsType& p, const Solver& got, Solver* want,
                            std::array<int, 2> dims, double t, const std::string& what) {
  constexpr int D = Solver::grid_dim;
  Solver again(p);
  again.restore(got.state());
  const auto& g = again.grid();
  const std::array<int, 2> other = D == 3 ? std::array<int, 2>{dims[1], dims[0]} : std::array<int, 2>{0, 0};
  again.decompose(std::make_shared<shaken::mpi::CartesianExchange>(MPI_COMM_WORLD, hy::horizontal_counts(g), g.nz(), other));
  if (want) want->advance_to(t);
  again.advance_to(t);
  compare(again, want, what + ", restored and continued", false);
  fault_everywhere(again, what);
}

/// MPI started, the rank and size kept.
inline void start(int& argc, char**& argv) {
  int provided = 0;  // the solvers' threads never call MPI (core/team.hpp: Team::single)
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

/// The verdict over every rank (printed by rank 0), MPI finalised; the exit status.
inline int finish(const char* what, int cases) {
  int total = failures_;
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (rank_ == 0)
    std::printf("%s, %d ranks: %d cases, %s\n", what, size_, cases, total ? "FAILED" : "all bit-identical");
  MPI_Finalize();
  return total == 0 && cases > 0 ? 0 : 1;
}

}  // namespace decomposed
