// Benchmark 2: bulk elastic hard spheres in a periodic cube (no gravity), N ≈ 1e4 and 1e5,
// packing fraction 0.3 and 0.5. Args: N, 1000 * packing fraction (BM_bulk_shell: and
// 1000 * skin of the neighbour lists).
//
// Every box is timed as a stationary fluid: the lattice start is melted by kMelt N
// collisions (at ν = 0.5 the collision-virial Z still climbs from 10.7 to 13.0 over the
// first ≈ 700 N at N = 10^4; bench/RESULTS.md, 2026-12-24), then Z is measured in kWindows
// consecutive windows of kWindow N collisions (printed once on stderr), and the state is
// cached in the build directory (bulk_N<N>_nu<1000ν>.ck, made on the first run, remade if
// unreadable). Counters beside the rates: Z over the timed collisions, Z / Z_CS − 1 against
// Carnahan–Starling (physics.md §6.5), and the late − early half difference of Z.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <shaken/io/checkpoint.hpp>
#include <shaken/io/fields.hpp>
#include <shaken/io/md_state.hpp>
#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/simulator.hpp>

#include "rates.hpp"

namespace md = shaken::md;

namespace {
constexpr std::uint64_t kMelt = 1000;   // collisions per particle from the lattice
constexpr int kWindows = 4;             // the stationarity check after the melt
constexpr std::uint64_t kWindow = 50;   // collisions per particle in each window

md::Params<3, md::restitution::Elastic> box_params(std::int64_t N, double nu) {
  const double L = std::cbrt(static_cast<double>(N) * shaken::DimTraits<3>::particle_volume() / nu);
  md::Params<3, md::restitution::Elastic> p;
  p.layer = shaken::Layer<3>::with_particles({L, L}, L, N);
  p.gravity = 0.0;
  return p;
}
double carnahan_starling(double nu) {
  return (1.0 + nu + nu * nu - nu * nu * nu) / std::pow(1.0 - nu, 3);
}
/// A point of a run: time and cumulative collision virial Σ r_ij·Δp_i.
struct Mark {
  double t, w;
};
template <class Sim>
Mark mark(const Sim& sim) {
  return {sim.time(), sim.diagnostics().virial};
}
/// Z = PV/(NT) = 1 + Σ r_ij·Δp_i / (3 N T Δt) between two marks.
double compressibility(Mark a, Mark b, double N, double T) {
  return 1.0 + (b.w - a.w) / (3.0 * N * T * (b.t - a.t));
}

/// The box's fluid state: from the cache, or melted, checked and cached.
md::State<3> fluid_state(std::int64_t N, double nu) {
  using Sim = md::EventDriven<3, md::restitution::Elastic, md::queue::Calendar, md::walls::Periodic>;
  const auto p = box_params(N, nu);
  std::string tag = "N";  // (appended: GCC 12 warns falsely on chained + here)
  tag.append(std::to_string(N)).append("_nu").append(std::to_string(std::lround(1000 * nu)));
  const auto path = std::filesystem::path(SHAKEN_BENCH_CACHE_DIR) / ("bulk_" + tag + ".ck");
  const std::string kind = "bench/bulk/1";
  std::string fingerprint = tag;
  fingerprint.append(" seed ").append(std::to_string(p.seed)).append(" melt ");
  fingerprint.append(std::to_string(kMelt)).append("N, lattice start, elastic");
  try {
    const auto ck = shaken::io::read_checkpoint(path, kind, fingerprint);
    shaken::io::Load in(ck.payload, path.string());
    md::State<3> st;
    shaken::io::md_state_fields<3>(in, st, static_cast<std::size_t>(N));
    return st;
  } catch (const shaken::io::IoError&) {  // absent or stale: make it
  }
  Sim sim(p);
  sim.run_collisions(kMelt * static_cast<std::uint64_t>(N));
  std::fprintf(stderr, "bulk %s: Z in %d windows of %d N collisions after %d N:", tag.c_str(), kWindows,
               static_cast<int>(kWindow), static_cast<int>(kMelt));
  for (int w = 0; w < kWindows; ++w) {
    const Mark a = mark(sim);
    sim.run_collisions(kWindow * static_cast<std::uint64_t>(N));
    std::fprintf(stderr, " %.4f", compressibility(a, mark(sim), static_cast<double>(N), sim.temperature()));
  }
  std::fprintf(stderr, " (Carnahan-Starling %.4f)\n", carnahan_starling(nu));
  sim.synchronize();
  const md::State<3> st = sim.state();
  shaken::io::Save out;
  shaken::io::md_state_fields<3>(out, st, static_cast<std::size_t>(N));
  shaken::io::write_checkpoint(path, shaken::io::Checkpoint{kind, fingerprint, out.take()});
  return st;
}
}  // namespace

template <class Queue, class Neighbours>
static void run_bulk(benchmark::State& state, std::optional<double> skin = {}) {
  using Sim = md::EventDriven<3, md::restitution::Elastic, Queue, md::walls::Periodic, Neighbours>;
  const auto N = state.range(0);
  const double nu = static_cast<double>(state.range(1)) / 1000.0;
  Sim sim(box_params(N, nu), fluid_state(N, nu), search_controls<Sim>(skin));
  const auto c0 = sim.counters();
  std::vector<Mark> marks{mark(sim)};
  for (auto _ : state) {
    sim.run_collisions(static_cast<std::uint64_t>(N));
    marks.push_back(mark(sim));
  }
  report_rates(state, sim, c0, static_cast<double>(N));
  const double n = static_cast<double>(N), T = sim.temperature();
  const double Z = compressibility(marks.front(), marks.back(), n, T);
  state.counters["Z"] = Z;
  state.counters["Z/Z_CS-1"] = Z / carnahan_starling(nu) - 1.0;
  if (marks.size() >= 3) {
    const Mark mid = marks[marks.size() / 2];
    state.counters["Z late-early"] =
        compressibility(mid, marks.back(), n, T) - compressibility(marks.front(), mid, n, T);
  }
}
template <class Queue>
static void BM_bulk(benchmark::State& state) {
  run_bulk<Queue, md::neighbours::Cells>(state);
}
static void BM_bulk_shell(benchmark::State& state) {
  run_bulk<md::queue::Calendar, md::neighbours::Shell>(state,
                                                        static_cast<double>(state.range(2)) / 1000.0);
}
BENCHMARK(BM_bulk<md::queue::Calendar>)
    ->Args({10000, 300})->Args({10000, 500})->Args({100000, 300})->Args({100000, 500})
    ->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_bulk<md::queue::BinaryHeap>)
    ->Args({10000, 300})->Args({100000, 300})->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK(BM_bulk_shell)
    ->ArgsProduct({{10000, 100000}, {300, 500}, {100, 200, 300}})
    ->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
