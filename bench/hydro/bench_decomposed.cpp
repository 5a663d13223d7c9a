// The decomposed continuum (hydro/partition.hpp over shaken/mpi/exchange.hpp; scheme R, and
// scheme M's SSP-RK2 on the strong-scaling grid's cells, `BM_M_strong_44x44x640`):
// time per step of a 3-D grid whose columns are divided over the ranks of
//   mpirun -np K bench_decomposed [--benchmark_filter=...]
// Strong scaling: 44 × 44 columns of 641 nodes (88σ × 88σ, Δx = 2, L_z = 160, Δz = 0.25;
// S = 8, Γ = 56.5, after a warm-up), the grid of docs/parallel.md §6, on one thread per
// rank, or two threads in one rank for comparison. Weak scaling: 22 × 44 columns per rank.
// `cell_updates` counts the whole grid's nodes per second of real time; the halo benchmark
// times the ghost-column exchanges of one step alone (the arrays and depths of
// ReferenceEngine::step: 5 + 3 + 4 fields at depth 1, n at depth 2, 11 of pass A's arrays
// at depth 1).
//
// Google Benchmark chooses its iteration count from the time it measures, which differs
// between ranks and would leave their collective calls unmatched: every benchmark here runs
// a fixed count, and only rank 0 reports.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "shaken/hydro.hpp"
#include "shaken/mpi/exchange.hpp"

using namespace shaken::hydro;

namespace {

int ranks() {
  int k = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &k);
  return k;
}

Params<3, model::Spheres> grid(int nx, int ny, int threads) {
  Params<3, model::Spheres> p;
  p.shaking = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  p.Lz = 160.0;
  p.dz = 0.25;
  p.box = {2.0 * nx, 2.0 * ny};
  p.threads = threads;
  return p;
}

template <class Solver = Solver<3, model::Spheres>>
void steps(benchmark::State& state, const Params<3, model::Spheres>& p) {
  Solver s(p);
  const auto& g = s.grid();
  s.decompose(std::make_shared<shaken::mpi::CartesianExchange>(MPI_COMM_WORLD, horizontal_counts(g), g.nz()));
  for (int i = 0; i < 10; ++i) s.step();  // warm up
  // the engine's step: Solver::step() also gathers the whole state onto every rank after
  // each step (as advance_to does once per call, at sample times in shake)
  const auto gravity = [&s](double t) { return s.effective_gravity(t); };
  constexpr double no_stop = std::numeric_limits<double>::infinity();
  MPI_Barrier(MPI_COMM_WORLD);
  for (auto _ : state) s.engine().step(no_stop, gravity);
  state.counters["cell_updates"] =
      benchmark::Counter(static_cast<double>(g.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ranks"] = ranks();
  state.counters["columns_per_rank"] = static_cast<double>(g.columns()) / ranks();
}

// range(0): threads per rank
void BM_strong_44x44x641(benchmark::State& state) { steps(state, grid(44, 44, static_cast<int>(state.range(0)))); }
BENCHMARK(BM_strong_44x44x641)->Arg(1)->Arg(2)->Iterations(40)->Repetitions(3)->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// scheme M, one thread per rank; cells count 2 stages per step
void BM_M_strong_44x44x640(benchmark::State& state) {
  steps<Solver<3, model::Spheres, scheme::Muscl, step::SspRk2>>(state, grid(44, 44, 1));
}
BENCHMARK(BM_M_strong_44x44x640)->Iterations(10)->Repetitions(3)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_weak_22x44_per_rank(benchmark::State& state) { steps(state, grid(22 * ranks(), 44, 1)); }
BENCHMARK(BM_weak_22x44_per_rank)->Iterations(40)->Repetitions(3)->UseRealTime()->Unit(benchmark::kMillisecond);

/// The exchanges of one step alone, on arrays of the strong-scaling grid.
void BM_halo_44x44x641(benchmark::State& state) {
  const std::array<int, 2> counts{44, 44};
  const int nz = 641;
  shaken::mpi::CartesianExchange x(MPI_COMM_WORLD, counts, nz);
  std::vector<std::vector<double>> store(12, std::vector<double>(44u * 44u * nz, 1.0));
  std::vector<double*> a;
  for (auto& v : store) a.push_back(v.data());
  const std::span<double* const> all(a);
  MPI_Barrier(MPI_COMM_WORLD);
  for (auto _ : state) {
    x.halo(all.first(5), 1);   // the state, before the smoothing
    x.halo(all.first(3), 1);   // the flux form's swept u
    x.halo(all.first(4), 1);   // u and T, before pass A
    x.halo(all.first(1), 2);   // n, before pass B
    x.halo(all.first(11), 1);  // pass A's τ, q, p, λ_h
  }
  // sent per step by this rank: each call sends 2 depth-deep slabs along each divided axis
  const Block b = x.block();
  const auto d = x.dims();
  const auto columns_sent = [&](int depth) {
    double c = 0.0;
    if (d[0] > 1) c += 2.0 * depth * b.extent(1);
    if (d[1] > 1) c += 2.0 * depth * (b.extent(0) + (d[0] > 1 ? 2 * depth : 0));
    return c;
  };
  const double fields = (5 + 3 + 4 + 11) * columns_sent(1) + columns_sent(2);
  state.counters["MB_sent_per_step"] = fields * nz * 8.0 / 1e6;
  state.counters["ranks"] = ranks();
}
BENCHMARK(BM_halo_44x44x641)->Iterations(40)->Repetitions(3)->UseRealTime()->Unit(benchmark::kMillisecond);

/// Rank 0 reports; the others run the same benchmarks silently.
class Silent : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;  // the solvers' threads never call MPI (core/team.hpp: Team::single)
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  benchmark::Initialize(&argc, argv);
  if (rank == 0) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    Silent silent;
    benchmark::RunSpecifiedBenchmarks(&silent);
  }
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
