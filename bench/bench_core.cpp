// Core kernels: plate kinematics (one cosine and one sine per evaluation).
#include <benchmark/benchmark.h>

#include <shaken/core/plate.hpp>

static void BM_plate_state(benchmark::State& state) {
  const shaken::Plate p{0.1416, 19.976};
  double t = 0.0, acc = 0.0;
  for (auto _ : state) {
    acc += p.position(t) + p.velocity(t);
    t += 1e-3;
    benchmark::DoNotOptimize(acc);
  }
  state.counters["evaluations"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_plate_state);

BENCHMARK_MAIN();
