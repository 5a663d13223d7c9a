// Benchmark 1: the reference layer of the study. N = 2311 spheres, 22 x 22 x 320, S = 8,
// Gamma = 56.5 (f* = 6.6), velocity-dependent e = 0.9, measured after settling.
// Arg: synchronize() every k cycles (0 = never);
// BM_reference_layer_sampled: 8 samples per cycle to an observer; binning:1 bins them as
// `shake md` does (md::PooledPhaseProfiles, Δz = 0.5, 8 phases), binning:0 does nothing
// (the snapshot's own cost); shake_sync:0 never synchronises, shake_sync:1 at shake's
// cadence, every k = ceil(5 f) cycles (here 16);
// BM_reference_layer_shell: 1000 * skin of the neighbour lists (no synchronisation).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include <shaken/core/shaking.hpp>
#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/sample.hpp>
#include <shaken/md/simulator.hpp>

#include "rates.hpp"

namespace md = shaken::md;

template <class Queue, class Neighbours = md::neighbours::Cells>
static void run_layer(benchmark::State& state, int sync, std::optional<double> skin = {},
                      int observer = -1) {  // -1: no sampling, 0: empty observer, 1: binning
  const auto sh = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  md::Params<3> p;
  p.layer = shaken::Layer<3>::from_poured_depth({22.0, 22.0}, 320.0, 4.30);
  p.plate = sh.plate();
  p.restitution = {0.9, 1.0};
  p.sync_every_cycles = sync;
  if (observer >= 0) {  // from the end of the settling, as the study samples after its transient
    p.sample_start = 150.0 * sh.period();
    p.sample_interval = sh.period() / 8.0;
  }
  using Sim = md::EventDriven<3, md::restitution::VelocityDependent, Queue, md::walls::PlateCeiling, Neighbours>;
  Sim sim(p, search_controls<Sim>(skin));
  md::PooledPhaseProfiles<3> profiles(p.layer, 0.5, 8);
  if (observer == 1)
    sim.add_observer(
        [&](const md::Snapshot<3>& s) { profiles.add(s.particles, static_cast<int>(s.index % 8)); });
  if (observer == 0) sim.add_observer([](const md::Snapshot<3>&) {});
  sim.run_cycles(150);  // settle (the study's transient)
  const auto c0 = sim.counters();
  for (auto _ : state) sim.run_cycles(5);
  report_rates(state, sim, c0, static_cast<double>(p.layer.N));
  state.counters["coll/cycle"] = static_cast<double>(sim.counters().collisions() - c0.collisions()) /
                                 (5.0 * static_cast<double>(state.iterations()));
  state.counters["samples/cycle"] = static_cast<double>(sim.counters().sample - c0.sample) /
                                    (5.0 * static_cast<double>(state.iterations()));
  state.counters["sync every"] = sync;
}
template <class Queue>
static void BM_reference_layer(benchmark::State& state) {
  run_layer<Queue>(state, static_cast<int>(state.range(0)));
}
static void BM_reference_layer_sampled(benchmark::State& state) {
  // `shake md`'s cadence (examples/shake/shake_md_impl.hpp): k cycles with k·period >= 5.
  const double f = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30).frequency;
  const int shake_sync = static_cast<int>(std::clamp(std::ceil(5.0 * f), 1.0, 20.0));
  run_layer<md::queue::Calendar>(state, state.range(0) == 0 ? 0 : shake_sync, {},
                                 static_cast<int>(state.range(1)));
}
static void BM_reference_layer_shell(benchmark::State& state) {
  run_layer<md::queue::Calendar, md::neighbours::Shell>(
      state, 0, static_cast<double>(state.range(0)) / 1000.0);
}
BENCHMARK(BM_reference_layer<md::queue::Calendar>)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_reference_layer_sampled)
    ->ArgNames({"shake_sync", "binning"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_reference_layer<md::queue::BinaryHeap>)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(3.0);

BENCHMARK(BM_reference_layer_shell)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond)->MinTime(3.0);

BENCHMARK_MAIN();
