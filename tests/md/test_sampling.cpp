// Sampling does not perturb the run (docs/md.md, "Sampling"; physics.md §2.7): a sample
// reads copies of the particles advanced to t_j, the stored states and the queue untouched.
// Truths: the same run without samples (bit for bit), and a second simulator run to t_j.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include <shaken/core/shaking.hpp>
#include <shaken/md/check.hpp>
#include <shaken/md/sample.hpp>
#include <shaken/md/simulator.hpp>

#include "test_util.hpp"

using namespace shaken;
using namespace shaken::md;

namespace {
// A vibrated layer (S = 8, Γ = 20; box 12 × 12 in 3-D, 40 in 2-D), 8 samples per cycle from
// t = 0 if `sampled`, synchronised every `sync` cycles.
template <int d>
Params<d> layer_params(bool sampled, int sync) {
  Params<d> p;
  std::array<double, d - 1> box{};
  box.fill(d == 2 ? 40.0 : 12.0);
  p.layer = Layer<d>::from_poured_depth(box, 100.0, d == 1 ? 30.0 : 4.3);
  const auto sh = Shaking::from_S_Gamma(8.0, 20.0, 4.3);
  p.plate = sh.plate();
  p.seed = 5;
  p.sync_every_cycles = sync;
  if (sampled) p.sample_interval = sh.period() / 8.0;
  return p;
}

template <int d>
bool same_particles(std::span<const ParticleState<d>> a, std::span<const ParticleState<d>> b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].r == b[i].r && a[i].v == b[i].v && a[i].t == b[i].t)) return false;
  return true;
}

template <int d>
bool same_bits(const Diagnostics& a, const Diagnostics& b) {
  const auto eq = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  return eq(a.plate_impulse, b.plate_impulse) && eq(a.ceiling_impulse, b.ceiling_impulse) &&
         eq(a.plate_work, b.plate_work) && eq(a.dissipated_pair, b.dissipated_pair) &&
         eq(a.dissipated_wall, b.dissipated_wall) && eq(a.virial, b.virial);
}
}  // namespace

TEST_CASE_TEMPLATE("a run with 8 samples per cycle is bit-identical to the same run without", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  for (const int sync : {0, 3}) {
    CAPTURE(sync);
    EventDriven<d> plain(layer_params<d>(false, sync));
    EventDriven<d> sampled(layer_params<d>(true, sync));
    // An observer that bins like `shake md` does.
    PooledPhaseProfiles<d> prof(sampled.params().layer, 0.5, 8);
    std::int64_t seen = 0;
    sampled.add_observer([&](const Snapshot<d>& s) {
      prof.add(s.particles, static_cast<int>(s.index % 8));
      ++seen;
    });
    plain.run_cycles(12);
    sampled.run_cycles(12);
    CHECK(seen == 8 * 12 + 1);  // t = 0, T/8, …, 12 T
    CHECK(sampled.counters().sample == 8 * 12 + 1);
    CHECK(prof.total().snapshots == seen);
    const auto& a = plain.counters();
    const auto& b = sampled.counters();
    CHECK(a.collisions() > 2000);
    CHECK(a.pair == b.pair);
    CHECK(a.plate == b.plate);
    CHECK(a.ceiling == b.ceiling);
    CHECK(a.cell == b.cell);
    CHECK(a.stale == b.stale);
    CHECK(a.syncs == b.syncs);
    CHECK(plain.time() == sampled.time());
    CHECK(same_bits<d>(plain.diagnostics(), sampled.diagnostics()));
    // The stored (lazy) states, local times included, and the states at the end.
    CHECK(same_particles<d>(plain.particles(), sampled.particles()));
    const auto pa = plain.particles_now(), pb = sampled.particles_now();
    CHECK(same_particles<d>(pa, pb));
  }
}

TEST_CASE_TEMPLATE("a sample event leaves every stored particle state as it was", D,
                   SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  EventDriven<d> sim(layer_params<d>(true, 0));
  sim.add_observer([](const Snapshot<d>&) {});
  const double t_end = 4.0 * sim.period();
  int samples = 0;
  bool untouched = true;
  while (sim.time() < t_end) {
    const std::vector<ParticleState<d>> before(sim.particles().begin(), sim.particles().end());
    const auto s0 = sim.counters().sample;
    REQUIRE(sim.step());
    if (sim.counters().sample == s0) continue;
    ++samples;
    untouched = untouched && same_particles<d>(before, sim.particles());
  }
  CHECK(samples >= 31);
  CHECK(untouched);
}

TEST_CASE_TEMPLATE("the snapshot equals particles_now() of a run without samples stopped at t_j",
                   D, SHAKEN_ALL_DIMS) {
  constexpr int d = D::value;
  EventDriven<d> sim(layer_params<d>(true, 0));
  std::vector<double> times;
  std::vector<std::vector<ParticleState<d>>> snaps;
  bool configurations_ok = true;
  sim.add_observer([&](const Snapshot<d>& s) {
    times.push_back(s.time);
    snaps.emplace_back(s.particles.begin(), s.particles.end());
    configurations_ok = configurations_ok && check_configuration<d>(s.particles, s.time, sim.params().layer,
                                                                    sim.plate(), 1.0, false).ok(1e-9);
  });
  sim.run_cycles(6);
  REQUIRE(times.size() == 8 * 6 + 1);
  CHECK(configurations_ok);
  // The brute-force route: a second simulator, no samples, run to each t_j in turn.
  EventDriven<d> ref(layer_params<d>(false, 0));
  int equal = 0;
  double worst = 0.0;
  for (std::size_t j = 0; j < times.size(); ++j) {
    ref.run_until(times[j]);
    const auto now = ref.particles_now();
    REQUIRE(now.size() == snaps[j].size());
    bool same = true;
    for (std::size_t i = 0; i < now.size(); ++i) {
      same = same && now[i].r == snaps[j][i].r && now[i].v == snaps[j][i].v && snaps[j][i].t == times[j];
      worst = std::max(worst, (now[i].r - snaps[j][i].r).norm());
    }
    equal += same ? 1 : 0;
  }
  CAPTURE(worst);
  CHECK(equal == static_cast<int>(times.size()));
}
