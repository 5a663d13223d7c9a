// Benchmark 3: queue microbenchmarks (hold model: pop the minimum, push a successor at
// t + exponential; plus far-future pushes) and prediction kernels (ns per prediction).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <shaken/core/shaking.hpp>
#include <shaken/md/pair_kernel.hpp>
#include <shaken/md/predict.hpp>
#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/queue/calendar.hpp>

namespace md = shaken::md;

template <class Queue>
static void BM_queue_hold(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 gen(1);
  std::exponential_distribution<double> ex(1.0);
  Queue q;
  std::uint64_t seq = 0;
  for (std::size_t k = 0; k < n; ++k) q.push(md::Event{ex(gen), seq++, 0, 0, 0, 0, md::EventKind::pair});
  std::vector<double> inc(1 << 16);
  for (auto& x : inc) x = ex(gen) * (gen() % 16 == 0 ? 20.0 : 1.0);  // some far ahead
  std::size_t k = 0;
  for (auto _ : state) {
    const md::Event e = q.pop();
    q.push(md::Event{e.t + inc[k++ & 0xffff], seq++, 0, 0, 0, 0, md::EventKind::pair});
    benchmark::DoNotOptimize(e);
  }
  state.counters["pop+push/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_queue_hold<md::queue::BinaryHeap>)->Arg(2311)->Arg(10000)->Arg(100000)->Arg(1000000);
BENCHMARK(BM_queue_hold<md::queue::Calendar>)->Arg(2311)->Arg(10000)->Arg(100000)->Arg(1000000);

static void BM_pair_time(benchmark::State& state) {
  std::mt19937_64 gen(2);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<shaken::Vec<3>> dr(4096), dv(4096);
  for (int k = 0; k < 4096; ++k) {
    dr[k] = shaken::Vec<3>(u(gen), u(gen), u(gen));
    dv[k] = shaken::Vec<3>(u(gen), u(gen), u(gen));
    if (dr[k].norm() < 1.0) dr[k] *= 1.2 / dr[k].norm();
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(md::pair_time<3>(dr[k & 4095], dv[k & 4095], 1.0));
    ++k;
  }
  state.counters["predictions/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_pair_time);

// The simulator's scan kernel: pair times of one particle with n neighbours in the scan's
// structure-of-arrays layout (md/pair_kernel.hpp, xsimd batches + scalar tail), the same
// kernel as BM_pair_time's; n = 30 is a 3-D cell scan at ν ≈ 0.5, 11 a neighbour list.
static void BM_pair_times(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 gen(4);
  std::uniform_real_distribution<double> u(-1.5, 1.5), t(0.0, 0.2);
  const std::size_t cap = n + 8;
  std::vector<double> buf(8 * cap);  // rows: dr0 (3), v (3), dt, tau
  for (std::size_t m = 0; m < n; ++m) {
    for (int a = 0; a < 6; ++a) buf[a * cap + m] = u(gen);
    buf[6 * cap + m] = t(gen);
  }
  const double pv[3] = {0.3, -0.2, 0.5};
  for (auto _ : state) {
    md::pair_times<3>(buf.data(), cap, n, pv, 1.0, buf.data() + 7 * cap);
    benchmark::ClobberMemory();
  }
  state.counters["predictions/s"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(xsimd::default_arch::name());
}
BENCHMARK(BM_pair_times)->Arg(11)->Arg(30);

static void BM_plate_time(benchmark::State& state) {
  const auto sh = shaken::Shaking::from_S_Gamma(8.0, 56.5, 4.30);
  const shaken::Plate p = sh.plate();
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> z(4096), v(4096), t(4096);
  for (int k = 0; k < 4096; ++k) {
    t[k] = 10.0 * u(gen);
    z[k] = p.position(t[k]) + 0.5 + 1.5 * u(gen);
    v[k] = 4.0 * (u(gen) - 0.5);
  }
  std::size_t k = 0;
  long iters = 0;
  for (auto _ : state) {
    const auto h = md::plate_time(z[k & 4095], v[k & 4095], t[k & 4095], p, 1.0, 0.5, 1.0);
    iters += h.iterations;
    benchmark::DoNotOptimize(h);
    ++k;
  }
  state.counters["predictions/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bound steps"] = static_cast<double>(iters) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_plate_time);

static void BM_cell_exit_time(benchmark::State& state) {
  std::mt19937_64 gen(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(4096), v(4096);
  for (int k = 0; k < 4096; ++k) {
    x[k] = 3.0 + u(gen);
    v[k] = 4.0 * (u(gen) - 0.5);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    bool up;
    benchmark::DoNotOptimize(md::cell_exit_time(x[k & 4095], v[k & 4095], 1.0, 3.0, 4.0, up));
    ++k;
  }
  state.counters["predictions/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_cell_exit_time);

BENCHMARK_MAIN();
