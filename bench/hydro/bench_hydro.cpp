// Continuum solver throughput. A cell update = one full right-hand-side evaluation and
// stage update of all fields in one cell (scheme R: one Euler step of one node; scheme M:
// one RK stage of one cell). Counter `cell_updates` is per second of CPU time for the
// single-threaded cases and of real time (UseRealTime) for the threaded ones.
#include <benchmark/benchmark.h>

#include <csignal>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "shaken/hydro.hpp"

using namespace shaken::hydro;
namespace simd = shaken::simd;

namespace {
template <int D>
Params<D, model::Spheres> production(int threads) {
  Params<D, model::Spheres> p;
  p.shaking = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  p.dz = 0.25;  // the grid of bench/RESULTS.md's figures
  p.threads = threads;
  return p;
}

template <class S>
void run(benchmark::State& state, S& s, double stages) {
  for (int i = 0; i < 2000 / static_cast<int>(s.grid().columns()) + 5; ++i) s.step();  // warm up
  for (auto _ : state) {
    s.step();
    benchmark::ClobberMemory();
  }
  state.counters["cell_updates"] = benchmark::Counter(
      static_cast<double>(s.grid().size()) * stages, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["cells"] = static_cast<double>(s.grid().size());
  state.SetLabel(std::string(xsimd::default_arch::name()));
}
}  // namespace

template <class Scheme>
static void BM_R_column(benchmark::State& state) {
  Solver<1, model::Spheres, Scheme> s(production<1>(1));
  run(state, s, 1.0);
}
BENCHMARK_TEMPLATE(BM_R_column, scheme::Reference);
BENCHMARK_TEMPLATE(BM_R_column, scheme::ReferenceScalar);

template <class Scheme>
static void BM_R_2d(benchmark::State& state) {
  Solver<2, model::Spheres, Scheme> s(production<2>(1));
  run(state, s, 1.0);
}
BENCHMARK_TEMPLATE(BM_R_2d, scheme::Reference);

template <class Scheme>
static void BM_R_3d_production(benchmark::State& state) {
  Solver<3, model::Spheres, Scheme> s(production<3>(static_cast<int>(state.range(0))));
  run(state, s, 1.0);
}
BENCHMARK_TEMPLATE(BM_R_3d_production, scheme::Reference)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_TEMPLATE(BM_R_3d_production, scheme::ReferenceScalar)->Arg(1)->UseRealTime();

// The same beside range(1) busy processes (children spinning until killed), as on a
// laptop or a shared node: with spin-waiting barriers two threads ran 10x slower than one
// there (docs/hydro.md, "Threads"). Real time; compare with the one-thread row of the
// same run, not with the quiet rows.
static void BM_R_3d_production_beside_busy(benchmark::State& state) {
  Solver<3, model::Spheres> s(production<3>(static_cast<int>(state.range(0))));
  std::vector<pid_t> busy;
  for (int k = 0; k < state.range(1); ++k) {
    const pid_t pid = fork();
    if (pid == 0)
      for (;;) asm volatile("" ::: "memory");  // the competitor: a busy loop until SIGKILL
    if (pid > 0) busy.push_back(pid);
  }
  if (static_cast<int>(busy.size()) != state.range(1)) state.SkipWithError("fork failed");
  run(state, s, 1.0);
  for (const pid_t pid : busy) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
}
BENCHMARK(BM_R_3d_production_beside_busy)
    ->ArgsProduct({{1, 2}, {1}})
    ->ArgNames({"threads", "busy"})
    ->UseRealTime();

// The same two cases with [RC]'s blend for the low-density smoothing of u instead of the
// default momentum-conserving flux form (docs/hydro.md), to price the flux form.
static void BM_R_column_rc_smoothing(benchmark::State& state) {
  auto p = production<1>(1);
  p.reference.momentum_conserving_smoothing = false;
  Solver<1, model::Spheres> s(p);
  run(state, s, 1.0);
}
BENCHMARK(BM_R_column_rc_smoothing);
static void BM_R_3d_production_rc_smoothing(benchmark::State& state) {
  auto p = production<3>(static_cast<int>(state.range(0)));
  p.reference.momentum_conserving_smoothing = false;
  Solver<3, model::Spheres> s(p);
  run(state, s, 1.0);
}
BENCHMARK(BM_R_3d_production_rc_smoothing)->Arg(1)->Arg(2)->UseRealTime();

// The production columns cut to range(0) nodes (Lz = (nodes - 1) Δz): how much of the
// per-node cost is the cache traffic of a tall grid (161 nodes: 20 MB less working set).
static void BM_R_3d_height(benchmark::State& state) {
  auto p = production<3>(1);
  p.Lz = 0.25 * static_cast<double>(state.range(0) - 1);
  Solver<3, model::Spheres> s(p);
  run(state, s, 1.0);
}
BENCHMARK(BM_R_3d_height)->Arg(161)->Arg(1281)->UseRealTime();

static void BM_R_3d_large(benchmark::State& state) {
  auto p = production<3>(static_cast<int>(state.range(0)));
  p.box = {128.0, 128.0};  // 64 x 64 columns
  p.Lz = 127.75;           // 512 nodes
  Solver<3, model::Spheres> s(p);
  run(state, s, 1.0);
}
BENCHMARK(BM_R_3d_large)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

template <class Stepper>
static void BM_M_column(benchmark::State& state) {
  Solver<1, model::Spheres, scheme::Muscl, Stepper> s(production<1>(1));
  run(state, s, Stepper::stages);
}
BENCHMARK_TEMPLATE(BM_M_column, step::SspRk2);

// Time to solution of scheme M on the reproduction's column (S = 8, Γ = 5.68, Δz = 0.125),
// explicit SSP-RK2 against the IMEX ARS(2,2,2) (physics.md §4.10): one iteration = one
// shaking cycle after the 20 transient ones (the periodic state, hot dilute gas included);
// `cycles/s` per CPU second and the steps a cycle took.
template <class Stepper>
static void BM_M_column_cycle(benchmark::State& state) {
  auto p = production<1>(1);
  p.shaking = shaken::Shaking::from_S_Gamma(8.0, 5.68, 4.30);
  p.dz = 0.125;
  Solver<1, model::Spheres, scheme::Muscl, Stepper> s(p);
  const double period = p.shaking->period();
  double t = s.start_time() + 20.0 * period;
  s.advance_to(t);
  const auto steps0 = s.steps();
  for (auto _ : state) {
    t += period;
    s.advance_to(t);
  }
  state.counters["cycles/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps/cycle"] = static_cast<double>(s.steps() - steps0) / static_cast<double>(state.iterations());
  state.SetLabel(std::string(xsimd::default_arch::name()));
}
BENCHMARK_TEMPLATE(BM_M_column_cycle, step::SspRk2)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_M_column_cycle, step::Ars222)->Unit(benchmark::kMillisecond);

// Scheme M on the 3-D production grid (11 x 11 x 1280 cells; range(0) threads).
template <class Stepper>
static void BM_M_3d_production(benchmark::State& state) {
  Solver<3, model::Spheres, scheme::Muscl, Stepper> s(production<3>(static_cast<int>(state.range(0))));
  run(state, s, Stepper::stages);
}
BENCHMARK_TEMPLATE(BM_M_3d_production, step::SspRk2)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_TEMPLATE(BM_M_3d_production, step::Ars222)->Arg(1)->Arg(2)->UseRealTime();

// The closure kernel alone (p, μ, λ, κ, γ from n, T over SoA arrays), SIMD vs scalar
// (the execution-width policies of core/simd.hpp).
template <simd::Lanes Width>
static void BM_closures(benchmark::State& state) {
  const std::size_t N = 1281;
  Array n(N), T(N), out(N);
  for (std::size_t i = 0; i < N; ++i) {
    n[i] = 1e-5 + 1.1 * static_cast<double>(i) / N;
    T[i] = 0.02 + 10.0 * static_cast<double>(i % 97) / 97;
  }
  model::Spheres::Params prm;
  for (auto _ : state) {
    simd::for_batches<Width>(std::size_t{0}, N, [&]<class X>(std::size_t i, X) {
      const auto c = model::Spheres::closures(simd::load<X>(&n[i]), simd::load<X>(&T[i]), prm);
      simd::store(&out[i], c.p + c.mu + c.lambda + c.kappa + c.gamma);
    });
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["cells"] = benchmark::Counter(static_cast<double>(N),
                                               benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_TEMPLATE(BM_closures, simd::Batches<>);
BENCHMARK_TEMPLATE(BM_closures, simd::Scalar);

BENCHMARK_MAIN();
