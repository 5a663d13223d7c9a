#pragma once
// The event-driven MD simulator (physics.md §2), composed at compile time from
//   Dim          1 (rods), 2 (disks), 3 (spheres)
//   Restitution  restitution::VelocityDependent (default), Constant, Elastic
//   Queue        queue::Calendar (default, O(1) amortised) or queue::BinaryHeap
//   Walls        walls::PlateCeiling (gravity, oscillating plate, fixed ceiling) or
//                walls::Periodic (every axis periodic, no gravity: bulk tests)
//   Neighbours   neighbours::Cells (default: σ-wide cells, crossings are events) or
//                neighbours::Shell (per-particle neighbour lists with a skin)
//
// Hot loop: compact AoS particle states (r, v, local time), lazy updates, one owned
// event per particle in the queue (the earliest of its predictions), stale events
// rejected by 32-bit per-particle collision counters, no virtual calls and no
// allocation per event. See docs/md.md for the design and its invariants.

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "shaken/core/error.hpp"
#include "shaken/core/layer.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/core/stall.hpp"
#include "shaken/md/cells.hpp"
#include "shaken/md/check.hpp"
#include "shaken/md/collide.hpp"
#include "shaken/md/event.hpp"
#include "shaken/md/pour.hpp"
#include "shaken/md/predict.hpp"
#include "shaken/md/queue/calendar.hpp"
#include "shaken/md/queue/concept.hpp"
#include "shaken/md/restitution.hpp"
#include "shaken/md/trajectory.hpp"

namespace shaken::md {

namespace walls {
/// Oscillating plate at the bottom, fixed ceiling at layer.height, gravity g.
struct PlateCeiling {
  static constexpr bool periodic_vertical = false;
};
/// Fully periodic box (vertical period layer.height); gravity must be 0, no plate.
struct Periodic {
  static constexpr bool periodic_vertical = true;
};
}  // namespace walls

namespace neighbours {
/// Pair predictions scan the 3^d cells (about σ wide) around the particle; a particle
/// leaving its cell is an event, after which only the newly adjacent slab is scanned.
struct Cells {
  static constexpr bool shell = false;
};
/// Per-particle neighbour lists with a skin (docs/md.md, "Neighbour lists"): each particle
/// has a skin sphere of radius δ = Params::skin around a centre (its position when the
/// list was built); its list holds every particle whose centre is closer than σ + 2δ to its
/// own. While both stay inside their spheres no other pair can touch, so pair predictions
/// scan the list only. Leaving the sphere is an event (exact for g = 0, a lower bound and
/// a re-check under gravity) that rebuilds the particle's list from cells at least σ + 2δ
/// wide, indexed by centre; there are no cell-crossing events.
struct Shell {
  static constexpr bool shell = true;
};
}  // namespace neighbours

/// The event loop polls its stop predicate and watchdog every kPollEvents popped events
/// (about 10 ms of work at 10^6 events/s).
inline constexpr std::uint64_t kPollEvents = std::uint64_t{1} << 14;

/// How run_until(t_end, stop) ended.
enum class RunEnd { reached, stopped };

template <int Dim, class Restitution = restitution::VelocityDependent>
struct Params {
  Layer<Dim> layer{};              ///< box, ceiling height (or vertical period), N
  Restitution restitution{};       ///< restitution law (holds e)
  Plate plate{};                   ///< plate motion (amplitude 0: static plate)
  double gravity = 1.0;            ///< g (must be 0 for walls::Periodic)
  std::uint64_t seed = 1;          ///< initial velocities
  double temperature = 1.0;        ///< initial T0
  double lattice_spacing = 1.05;   ///< initial lattice spacing (walls)
  double sample_start = 0.0;       ///< first sampling time t_0
  double sample_interval = 0.0;    ///< Δt between samples (0: no sampling)
  std::int64_t sample_count = -1;  ///< number of samples (-1: unlimited)
  double cycle_period = 0.0;       ///< cycle length for budget/sync (0: 2π/ω if the plate moves)
  int sync_every_cycles = 0;       ///< synchronize() every k cycles (0: never)
  double skin = 0.2;               ///< neighbours::Shell: skin radius δ (σ), in (0, 0.5]
  /// The event loop's watchdog: every 2^22 popped events the clock must have advanced by
  /// 10^-6 (√(σ/g)), else run_until throws Stalled (docs/robustness.md, "Runs that never
  /// end"). A window of 4·10^6 events covers tens of cycles of the reference layer; even
  /// 10^7 particles near jamming need about 0.04 time units for it. window 0: off.
  StallRule stall{std::uint64_t{1} << 22, 1e-6};

  void validate(bool periodic_vertical) const {
    layer.validate();
    restitution.validate();
    require_non_negative("gravity", gravity);
    require_non_negative("plate.amplitude", plate.amplitude);
    require_non_negative("plate.omega", plate.omega);
    require_non_negative("temperature", temperature);
    require_non_negative("sample_interval", sample_interval);
    require_finite("sample_start", sample_start);
    require_non_negative("cycle_period", cycle_period);
    if (sync_every_cycles < 0)
      throw InvalidParameter("sync_every_cycles", std::to_string(sync_every_cycles), "[0, inf)");
    // δ <= 1/2: a listed pair's separation along an axis, |c_i - c_j| + 2δ < 1 + 4δ, stays
    // below half the shortest box the cells allow, 3(1 + 2δ), so its minimum image is the
    // right one (docs/md.md)
    if (!(skin > 0.0 && skin <= 0.5)) throw InvalidParameter("skin", skin, "(0, 0.5]");
    stall.validate("stall");
    if (stall.window % kPollEvents != 0)
      throw InvalidParameter("stall.window", std::to_string(stall.window),
                             "a multiple of " + std::to_string(kPollEvents));
    if (periodic_vertical) {
      if (gravity != 0.0) throw InvalidParameter("gravity", gravity, "{0} in a periodic box");
      if (plate.amplitude != 0.0)
        throw InvalidParameter("plate.amplitude", plate.amplitude, "{0} in a periodic box");
    } else {
      const double need = 2.0 * plate.amplitude + 1.0;
      if (!(layer.height > need))
        throw InvalidParameter("height", layer.height,
                               "(" + InvalidParameter::format(need) + ", inf) (above the plate)");
    }
  }
};

/// Executed events by kind, stale pops and other counters.
struct Counters {
  std::uint64_t pair = 0, plate = 0, ceiling = 0, cell = 0, sample = 0, cycle = 0;
  std::uint64_t stale = 0;            ///< stale events popped and discarded
  std::uint64_t same_time = 0;        ///< collisions at exactly the previous collision's time
  std::uint64_t not_approaching = 0;  ///< contact events found separating (no change)
  std::uint64_t syncs = 0;
  std::uint64_t hash = 1469598103934665603ull;  ///< FNV-style hash of the executed events
  std::uint64_t collisions() const noexcept { return pair + plate + ceiling; }
  std::uint64_t events() const noexcept { return pair + plate + ceiling + cell + sample + cycle; }
};

/// neighbours::Shell: what the skin events did. A skin event with the particle at least
/// δ/2 from its centre rebuilds its list; one that finds it nearer (possible only under
/// gravity, where the exit time is a lower bound) re-checks: it only re-schedules.
struct SkinCounts {
  std::uint64_t rebuilds = 0, rechecks = 0;
};

/// Cumulative momentum and energy bookkeeping (m = g = σ = 1 unless g is changed).
struct Diagnostics {
  double plate_impulse = 0.0;    ///< Σ momentum delivered by the plate to the particles (up)
  double ceiling_impulse = 0.0;  ///< Σ momentum delivered by the ceiling (downward, > 0)
  double plate_work = 0.0;       ///< work done by the plate on the particles
  double dissipated_pair = 0.0;  ///< kinetic energy lost in pair collisions
  double dissipated_wall = 0.0;  ///< kinetic energy lost in plate and ceiling collisions
  double virial = 0.0;           ///< Σ over pair collisions of r_ij·Δp_i = σ ½(1+ε)|v_n|
};

/// Energy budget at a cycle boundary (cumulative values at that time).
struct CycleBudget {
  std::int64_t cycle = 0;
  double time = 0.0;
  double energy = 0.0;      ///< kinetic + potential Σ(½v² + g z)
  double plate_work = 0.0;  ///< cumulative
  double dissipated = 0.0;  ///< cumulative (pair + wall)
};

/// Everything needed to continue a run bit-identically (after synchronize()).
template <int Dim>
struct State {
  double time = 0.0;
  std::vector<ParticleState<Dim>> particles;
  Counters counters{};
  Diagnostics diagnostics{};
  std::int64_t next_sample = 0;
  std::int64_t next_cycle = 1;
  double initial_energy = 0.0;
  std::vector<CycleBudget> budget;
};

/// What a sampling observer sees: every particle advanced to time t.
template <int Dim>
struct Snapshot {
  double time = 0.0;
  std::int64_t index = 0;  ///< sample number j (t = sample_start + j Δt)
  std::span<const ParticleState<Dim>> particles;
};

template <int Dim, RestitutionLaw Restitution = restitution::VelocityDependent,
          EventQueue Queue = queue::Calendar, class Walls = walls::PlateCeiling,
          class Neighbours = neighbours::Cells>
  requires SpatialDimension<Dim>
class EventDriven {
 public:
  using params_type = Params<Dim, Restitution>;
  using state_type = State<Dim>;
  using Observer = std::function<void(const Snapshot<Dim>&)>;
  static constexpr int dim = Dim;
  static constexpr bool periodic_vertical = Walls::periodic_vertical;
  static constexpr bool shell = Neighbours::shell;
  static constexpr double radius = 0.5;
  /// The axes that wrap (0 … periodic_axes − 1): the horizontal ones, and the vertical one
  /// in a fully periodic box. Only these get image shifts or a minimum image.
  static constexpr int periodic_axes = periodic_vertical ? Dim : Dim - 1;

  explicit EventDriven(const params_type& p) : EventDriven(p, initial_state(p)) {}

  /// Restore from a state (e.g. a checkpoint); calls synchronize().
  EventDriven(const params_type& p, state_type s) : p_(p) {
    p_.validate(periodic_vertical);
    if (static_cast<std::int64_t>(s.particles.size()) != p_.layer.N)
      throw InvalidParameter("state.particles", std::to_string(s.particles.size()),
                             "exactly layer.N = " + std::to_string(p_.layer.N) + " particles");
    validate_start_state<Dim>(s.particles, s.time, p_.layer,
                              periodic_vertical ? Plate{} : p_.plate, p_.gravity, periodic_vertical);
    // the schedule counters (pushed as 32-bit event indices; a negative sample index would
    // make the constructor count up to the present one by one)
    constexpr auto imax = std::numeric_limits<std::int32_t>::max();
    if (s.next_sample < 0 || s.next_sample > imax ||
        (p_.sample_count >= 0 && s.next_sample > p_.sample_count))
      throw InvalidParameter("state.next_sample", std::to_string(s.next_sample),
                             "[0, sample_count] (at most 2^31 - 1)");
    if (s.next_cycle < 1 || s.next_cycle > imax)
      throw InvalidParameter("state.next_cycle", std::to_string(s.next_cycle), "[1, 2^31 - 1]");
    require_finite("state.initial_energy", s.initial_energy);
    g_ = p_.gravity;
    law_ = p_.restitution;
    period_ = p_.cycle_period > 0.0
                  ? p_.cycle_period
                  : (p_.plate.omega > 0.0 ? 2.0 * std::numbers::pi / p_.plate.omega : 0.0);
    if constexpr (periodic_vertical) p_.plate = Plate{};
    plate_ = p_.plate;
    std::array<double, Dim> len{};
    std::array<bool, Dim> per{};
    for (int a = 0; a < Dim - 1; ++a) {
      len[a] = p_.layer.box[a];
      per[a] = true;
    }
    len[Dim - 1] = p_.layer.height;
    per[Dim - 1] = periodic_vertical;
    if constexpr (shell) {
      const double skin = p_.skin;
      // contact needs |c_i - c_j| <= σ + 2δ; the margin covers round-off at the sphere
      reach2_ = (1.0 + 2.0 * skin) * (1.0 + 2.0 * skin) * (1.0 + 1e-9);
      cells_ = CellList<Dim>(len, per, s.particles.size(), 1.0 + 2.0 * skin);
      centre_.assign(s.particles.size(), Vec<Dim>::Zero());
      nn_.assign(s.particles.size(), 0);
      ncap_ = 16;
      nbr_.assign(s.particles.size() * static_cast<std::size_t>(ncap_), -1);
    } else {
      cells_ = CellList<Dim>(len, per, s.particles.size());
    }
    ps_ = std::move(s.particles);
    now_ = s.time;
    counters_ = s.counters;
    diag_ = s.diagnostics;
    next_sample_ = s.next_sample;
    next_cycle_ = s.next_cycle;
    budget_ = std::move(s.budget);
    cnt_.assign(ps_.size(), 0);
    cand_.assign(ps_.size() * kCand, Candidate{never, 0, 0});
    ncand_.assign(ps_.size(), 0);
    dropped_.assign(ps_.size(), never);
    synchronize();
    initial_energy_ = s.initial_energy;
    if (counters_.events() == 0 && s.initial_energy == 0.0) initial_energy_ = energy();
  }

  static state_type initial_state(const params_type& p) {
    p.validate(periodic_vertical);
    PourOptions o;
    o.spacing = p.lattice_spacing;
    o.temperature = p.temperature;
    o.seed = p.seed;
    o.floor = periodic_vertical ? 0.0 : 2.0 * p.plate.amplitude;
    o.periodic_vertical = periodic_vertical;
    state_type s;
    s.particles = pour<Dim>(p.layer, o);
    s.time = 0.0;
    return s;
  }

  // ------------------------------------------------------------------- running
  /// Processes every event with time <= t_end; afterwards time() == t_end.
  void run_until(double t_end) {
    run_until(t_end, [] { return false; });
  }
  /// As run_until(t_end), but polls `stop()` every kPollEvents popped events and returns
  /// RunEnd::stopped as soon as it says true, between two events (time() is then that of
  /// the last event, and the state is consistent: state() can be taken, the run can go on).
  template <class Stop>
    requires std::predicate<Stop&>
  RunEnd run_until(double t_end, Stop&& stop) {
    while (!queue_.empty() && queue_.top().t <= t_end) {
      step();
      if ((pops_ & (kPollEvents - 1)) == 0 && stop()) [[unlikely]]
        return RunEnd::stopped;
    }
    if (t_end > now_) now_ = t_end;
    return RunEnd::reached;
  }
  /// Runs k plate cycles (or k cycle_period) from the current time.
  void run_cycles(double k) {
    if (!(period_ > 0.0)) throw InvalidParameter("cycle_period", period_, "(0, inf) for run_cycles");
    run_until(now_ + k * period_);
  }
  /// Processes exactly one popped queue entry (stale or not). Returns false if empty.
  bool step() {
    if (queue_.empty()) return false;
    const Event e = queue_.pop();
    if (event_time_regressed(e.t, now_)) [[unlikely]] throw_event_time_regression(e, now_);
    process(e);
    if ((++pops_ & (kPollEvents - 1)) == 0) [[unlikely]] watch_progress();
    return true;
  }
  /// Popped queue entries since construction (stale ones included).
  std::uint64_t pops() const noexcept { return pops_; }
  /// Processes collisions until `n` more collisions have happened.
  void run_collisions(std::uint64_t n) {
    const std::uint64_t target = counters_.collisions() + n;
    while (counters_.collisions() < target && step()) {
    }
  }

  /// Advances every particle to the current time, resets local times, rebuilds the cell
  /// list and the event queue (sequence numbers restart at 0). Deterministic: a simulator
  /// restored from state() right after this call continues bit-identically.
  void synchronize() {
    for (auto& p : ps_) {
      advance(p, now_, g_);
      wrap_into_box(p);
    }
    cells_.clear();
    for (int i = 0; i < static_cast<int>(ps_.size()); ++i) cells_.insert_at(i, ps_[i].r);
    if constexpr (shell) build_all_lists();
    std::fill(cnt_.begin(), cnt_.end(), 0u);
    queue_.clear();
    queue_.tune(now_, 0.0);  // empty queue: window origin at now
    seq_ = 0;
    double sum_tau = 0.0;
    std::size_t finite = 0;
    for (int i = 0; i < static_cast<int>(ps_.size()); ++i) {
      const double t = predict(i);
      if (t < never) {
        sum_tau += t - now_;
        ++finite;
      }
    }
    push_sample();
    push_cycle();
    if (finite > 0) queue_.tune(now_, sum_tau / static_cast<double>(finite * finite) + 1e-300);
    ++counters_.syncs;
  }

  void add_observer(Observer f) { observers_.push_back(std::move(f)); }

  // ----------------------------------------------------------------- accessors
  double time() const noexcept { return now_; }
  const Counters& counters() const noexcept { return counters_; }
  const Diagnostics& diagnostics() const noexcept { return diag_; }
  const std::vector<CycleBudget>& budget() const noexcept { return budget_; }
  const params_type& params() const noexcept { return p_; }
  const Plate& plate() const noexcept { return plate_; }
  double gravity() const noexcept { return g_; }
  double period() const noexcept { return period_; }
  double initial_energy() const noexcept { return initial_energy_; }
  /// The restitution law in use; may be changed between runs (e.g. equilibrate elastically).
  Restitution& restitution() noexcept { return law_; }
  const CellList<Dim>& cells() const noexcept { return cells_; }
  /// neighbours::Shell: particle i's neighbour list (unordered) and its skin centre.
  std::span<const std::int32_t> neighbour_list(int i) const noexcept
    requires shell
  {
    return {nbr_.data() + static_cast<std::size_t>(i) * ncap_, static_cast<std::size_t>(nn_[i])};
  }
  const Vec<Dim>& skin_centre(int i) const noexcept
    requires shell
  {
    return centre_[i];
  }
  /// neighbours::Shell: the skin events since construction (not saved in State).
  const SkinCounts& skin_counts() const noexcept
    requires shell
  {
    return skin_counts_;
  }
  const Queue& queue() const noexcept { return queue_; }
  std::size_t size() const noexcept { return ps_.size(); }
  /// Lazily updated particle states (each at its own local time).
  std::span<const ParticleState<Dim>> particles() const noexcept { return ps_; }
  /// Copies of all particle states advanced to the current time.
  std::vector<ParticleState<Dim>> particles_now() const {
    std::vector<ParticleState<Dim>> out(ps_);
    for (auto& p : out) advance(p, now_, g_);
    return out;
  }
  /// The full state (positions at their local times; call synchronize() first for a
  /// checkpoint, ideally at a cycle boundary).
  state_type state() const {
    state_type s;
    s.time = now_;
    s.particles = ps_;
    s.counters = counters_;
    s.diagnostics = diag_;
    s.next_sample = next_sample_;
    s.next_cycle = next_cycle_;
    s.initial_energy = initial_energy_;
    s.budget = budget_;
    return s;
  }

  /// Kinetic + potential energy Σ(½v² + g z) at the current time.
  double energy() const {
    double e = 0.0;
    for (const auto& q : ps_) {
      const auto p = advanced(q, now_, g_);
      e += 0.5 * p.v.squaredNorm() + (periodic_vertical ? 0.0 : g_ * p.r[Dim - 1]);
    }
    return e;
  }
  /// Total momentum at the current time.
  Vec<Dim> momentum() const {
    Vec<Dim> m = Vec<Dim>::Zero();
    for (const auto& q : ps_) m += flight_velocity<Dim>(q.v, now_ - q.t, g_);
    return m;
  }
  /// Granular temperature of the whole system, Σ|v − V_cm|²/(d N).
  double temperature() const {
    const Vec<Dim> vc = momentum() / static_cast<double>(ps_.size());
    double s = 0.0;
    for (const auto& q : ps_) s += (flight_velocity<Dim>(q.v, now_ - q.t, g_) - vc).squaredNorm();
    return s / (Dim * static_cast<double>(ps_.size()));
  }
  /// Bytes of particle, cell and queue storage.
  std::size_t memory_bytes() const {
    std::size_t q = 0;
    if constexpr (requires { queue_.memory_bytes(); }) q = queue_.memory_bytes();
    return ps_.capacity() * sizeof(ParticleState<Dim>) + cnt_.capacity() * 4 +
           cand_.capacity() * sizeof(Candidate) + ncand_.capacity() + dropped_.capacity() * 8 +
           cells_.memory_bytes() + q + centre_.capacity() * sizeof(Vec<Dim>) +
           nbr_.capacity() * 4 + nn_.capacity() * 4;
  }

 private:
  void mix(std::uint64_t x) noexcept {
    counters_.hash = (counters_.hash ^ x) * 1099511628211ull;
  }
  void record(const Event& e) noexcept {
    mix(std::bit_cast<std::uint64_t>(e.t));
    mix((static_cast<std::uint64_t>(static_cast<std::uint32_t>(e.i)) << 32) |
        static_cast<std::uint32_t>(e.j));
    mix(static_cast<std::uint64_t>(e.kind));
  }
  /// Periodic coordinates of p into [0, L): with cells a coordinate is wrapped when the
  /// particle crosses the box face, with neighbour lists only here (rebuilds, synchronize).
  void wrap_into_box(ParticleState<Dim>& p) const noexcept {
    for (int a = 0; a < periodic_axes; ++a) {
      const double L = cells_.length(a);
      if (p.r[a] < 0.0) p.r[a] += L;
      if (p.r[a] >= L) p.r[a] -= L;  // (two tests: -tiny + L may round to L)
    }
  }
  void note_collision_time(double t) noexcept {
    if (t == last_collision_t_) ++counters_.same_time;
    last_collision_t_ = t;
  }

  void push(double t, std::int32_t i, std::int32_t j, std::uint32_t ci, std::uint32_t cj,
            EventKind k) {
    queue_.push(Event{t, seq_++, i, j, ci, cj, k});
  }
  void push_sample() {
    if (!(p_.sample_interval > 0.0)) return;
    if (p_.sample_count >= 0 && next_sample_ >= p_.sample_count) return;
    double t = p_.sample_start + static_cast<double>(next_sample_) * p_.sample_interval;
    while (t < now_) {  // skip samples in the past (e.g. sample_start < 0)
      ++next_sample_;
      t = p_.sample_start + static_cast<double>(next_sample_) * p_.sample_interval;
    }
    push(t, -1, static_cast<std::int32_t>(next_sample_), 0, 0, EventKind::sample);
  }
  void push_cycle() {
    if (!(period_ > 0.0)) return;
    push(static_cast<double>(next_cycle_) * period_, -1, static_cast<std::int32_t>(next_cycle_),
         0, 0, EventKind::cycle);
  }

  // ------------------------------------------------------------ prediction
  // Each particle keeps its kCand earliest finite pair candidates (time, partner, partner's
  // counter at prediction), sorted by time. They stay exact while the partner's counter is
  // unchanged, so a stale-partner pop or a cell crossing does not need a full rescan of
  // the 3^d cells: the owner's next event is the earliest valid candidate (plus its own
  // cell/wall events, recomputed), and after a crossing only the newly entered slab of
  // cells is scanned. If candidates were dropped for lack of room, the earliest dropped
  // time is kept; a full rescan happens whenever the list cannot prove its minimum.
  static constexpr int kCand = 8;
  struct Candidate {
    double t;
    std::int32_t j;
    std::uint32_t cj;
  };

  // Scan in two passes: first gather every neighbour's relative position (before its
  // flight), velocity and flight time into structure-of-arrays scratch (walking the cell
  // lists), then evaluate all pairs in one loop without data-dependent branches (the
  // compiler vectorises it), then insert the finite ones in scan order. The arithmetic is
  // that of pair_time(), operation for operation.
  static constexpr int kFields = 2 * Dim + 2;  // dr0 (Dim), v (Dim), dt, tau
  void grow_scratch(std::size_t need) {
    std::size_t cap = std::max<std::size_t>(64, 2 * scratch_cap_);
    while (cap < need) cap *= 2;
    std::vector<double> s(kFields * cap);
    for (int f = 0; f < kFields; ++f)
      std::copy_n(scratch_.data() + f * scratch_cap_, scratch_cap_, s.data() + f * cap);
    scratch_ = std::move(s);
    scratch_j_.resize(cap);
    scratch_f_.resize(cap);
    scratch_cap_ = cap;
  }

  // Pass 1: indices and image shifts of the members of the cells that `for_cells` visits,
  // into scratch_j_ (member), scratch_f_ (cell ordinal) and shifts_ (per axis and ordinal;
  // the last two only with Shifts).
  // The first CellList::slots members of every cell are read from its slot record without
  // branches (a cell rarely holds more), so the end of a short list is neither a
  // mispredicted jump nor a chain of dependent loads; entries past a list's end are written
  // but not counted. Returns the number gathered.
  template <bool Shifts = true, class CellsOf>
  std::size_t gather_cells(CellsOf&& for_cells) {
    std::size_t n = 0, cap = scratch_cap_;
    std::int32_t* js = scratch_j_.data();
    std::int32_t* ks = scratch_f_.data();
    int ncells = 0;
    const auto reserve = [&](std::size_t need) {
      if (need > cap) {
        grow_scratch(need);
        cap = scratch_cap_;
        js = scratch_j_.data();
        ks = scratch_f_.data();
      }
    };
    // room for every cell's S-entry block: cap >= n + S × (cells still to come) holds
    // throughout (a block adds at most S; an overflowing cell restores it)
    constexpr int S = CellList<Dim>::slots;
    constexpr std::size_t all_blocks = CellList<Dim>::n_neighbours * S;
    reserve(all_blocks);
    for_cells([&](int flat, const Vec<Dim>& shift) {
      const int k = ncells++;
      // one scalar at a time: a vector copy of the callee's freshly stored shift is a
      // store-forwarding stall (~20 % of a scan)
      // (with walls the vertical shift is always 0 and is neither stored nor applied)
      if constexpr (Shifts)
        for (int a = 0; a < periodic_axes; ++a) shifts_[a][k] = shift[a];
      // the record as one 16-byte block (members first, then the -1 padding), so its
      // count is S minus the number of negative entries (sign bits)
      static_assert(S == 4);
      using V = std::int32_t __attribute__((vector_size(16)));
      const typename CellList<Dim>::Slots& first = cells_.first(flat);
      V rec;
      std::memcpy(&rec, first.data(), sizeof(rec));
      std::memcpy(js + n, &rec, sizeof(rec));
      if constexpr (Shifts) {
        const V kk = V{} + k;
        std::memcpy(ks + n, &kk, sizeof(kk));
      }
#if defined(__SSE2__)
      // the four sign bits in one instruction, counted in another
      const int negative = _mm_movemask_ps(_mm_castsi128_ps(std::bit_cast<__m128i>(rec)));
      n += static_cast<std::size_t>(S - std::popcount(static_cast<unsigned>(negative)));
#else
      const V neg = rec >> 31;  // -1 where negative
      n += static_cast<std::size_t>(S + neg[0] + neg[1] + neg[2] + neg[3]);
#endif
      if (first[S - 1] >= 0) [[unlikely]] {
        for (int j = cells_.next(first[S - 1]); j >= 0; j = cells_.next(j)) {
          reserve(n + 1);
          js[n] = j;
          if constexpr (Shifts) ks[n] = k;
          ++n;
        }
        reserve(n + all_blocks);
      }
    });
    return n;
  }

  /// Pair candidates of particle i with the members of the cells `for_cells` visits.
  /// Away from the periodic faces (no neighbouring cell wraps) every image shift is 0, so
  /// neither the gather nor the pair loop handles shifts there (x − 0 = x: same values).
  template <class CellsOf>
  void scan_pairs(int i, CellsOf&& for_cells) {
    if (!cells_.wraps_around(cells_.coord(i))) {
      const std::size_t n = gather_cells<false>(for_cells);
      evaluate_pairs(i, n, scratch_j_.data(), [](std::size_t, int, double dr) { return dr; });
      return;
    }
    const std::size_t n = gather_cells(for_cells);
    const std::int32_t* ks = scratch_f_.data();
    evaluate_pairs(i, n, scratch_j_.data(), [&](std::size_t m, int a, double dr) {
      return a < periodic_axes ? dr - shifts_[a][ks[m]] : dr;
    });
  }

  /// neighbours::Shell: pair candidates of particle i with its list (minimum image).
  void scan_list(int i) {
    const std::size_t n = static_cast<std::size_t>(nn_[i]);
    if (n > scratch_cap_) grow_scratch(n);
    evaluate_pairs(i, n, nbr_.data() + static_cast<std::size_t>(i) * ncap_,
                   [&](std::size_t, int a, double dr) {
                     if (a >= periodic_axes) return dr;
                     return cells_.minimum_image(a, dr);
                   });
  }

  // Pass 2: each of the n neighbours js[m]'s position relative to i (before its flight;
  // image(m, axis, raw difference) applies the periodic image), velocity and flight time,
  // in structure-of-arrays scratch; then every pair time in one loop without
  // data-dependent branches (the compiler vectorises it), with the arithmetic of
  // pair_time() operation for operation; then the finite ones inserted in scan order.
  template <class Image>
  void evaluate_pairs(int i, std::size_t n, const std::int32_t* js, Image&& image) {
    const ParticleState<Dim>& p = ps_[i];
    const double now = now_, g = g_;
    const std::size_t cap = scratch_cap_;
    // i's candidate list is needed after the pair times: its cache line is fetched now
    __builtin_prefetch(&cand_[static_cast<std::size_t>(i) * kCand], 1);
    double* buf = scratch_.data();
    const ParticleState<Dim>* ps = ps_.data();
    for (std::size_t m = 0; m < n; ++m) {
      const ParticleState<Dim>& q = ps[js[m]];
      for (int a = 0; a < Dim; ++a) {
        buf[a * cap + m] = image(m, a, p.r[a] - q.r[a]);
        buf[(Dim + a) * cap + m] = q.v[a];
      }
      buf[2 * Dim * cap + m] = now - q.t;
    }
    double* taus = buf + (2 * Dim + 1) * cap;
    const double* dts = buf + 2 * Dim * cap;
    const Vec<Dim> pv = p.v;
    for (std::size_t m = 0; m < n; ++m) {
      const double dt = dts[m];
      double dr[Dim], dv[Dim];
      for (int a = 0; a < Dim; ++a) {
        const double qv = buf[(Dim + a) * cap + m];
        dr[a] = buf[a * cap + m] - qv * dt;
        dv[a] = pv[a] - qv;
      }
      dr[Dim - 1] += 0.5 * g * dt * dt;
      dv[Dim - 1] += g * dt;
      double b = dr[0] * dv[0], c = dr[0] * dr[0], a2 = dv[0] * dv[0];
      for (int a = 1; a < Dim; ++a) {
        b += dr[a] * dv[a];
        c += dr[a] * dr[a];
        a2 += dv[a] * dv[a];
      }
      c -= 1.0;
      const double disc = b * b - a2 * c;
      // pair_time()'s τ = c <= 0 ? 0 : c / (√disc - b), written so that the loop is
      // vectorised with AVX2 too: a select after the division lets the compiler make the
      // division conditional, which -ftrapping-math (the default) then forbids to
      // vectorise (AVX-512's masked division is allowed). So the numerator is selected
      // (for c <= 0 it gives 0 / (√disc - b) = +0, the denominator being >= -b > 0 where
      // ok holds), and the result through a bit mask.
      const double tau = (c > 0.0 ? c : 0.0) / (std::sqrt(disc > 0.0 ? disc : 0.0) - b);
      const std::uint64_t ok =
          std::uint64_t{0} - static_cast<std::uint64_t>((b < 0.0) & (disc >= 0.0) & (js[m] != i));
      taus[m] = std::bit_cast<double>((std::bit_cast<std::uint64_t>(tau) & ok) |
                                      (std::bit_cast<std::uint64_t>(never) & ~ok));
    }
    // Compact the finite ones (branch-free), then insert them in scan order with the list
    // length and the dropped bound held in registers.
    std::int32_t* fin = scratch_f_.data();  // (pass 1's cell ordinals are no longer needed)
    std::size_t nf = 0;
    for (std::size_t m = 0; m < n; ++m) {
      fin[nf] = static_cast<std::int32_t>(m);
      nf += taus[m] < never ? 1 : 0;
    }
    if (nf == 0) return;
    Candidate* c = &cand_[static_cast<std::size_t>(i) * kCand];
    const std::uint32_t* cnt = cnt_.data();
    int nc = ncand_[i];
    double dropped = dropped_[i];
    for (std::size_t k = 0; k < nf; ++k) {
      const std::size_t m = static_cast<std::size_t>(fin[k]);
      const double t = now + taus[m];
      if (nc == kCand) {
        if (!(t < c[nc - 1].t)) {
          if (t < dropped) dropped = t;
          continue;
        }
        if (c[nc - 1].t < dropped) dropped = c[nc - 1].t;
        --nc;
      }
      int q = nc;
      while (q > 0 && t < c[q - 1].t) {
        // Field by field: a 16-byte copy of an entry just stored in pieces is a
        // store-forwarding stall.
        c[q].t = c[q - 1].t;
        c[q].j = c[q - 1].j;
        c[q].cj = c[q - 1].cj;
        --q;
      }
      c[q] = Candidate{t, js[m], cnt[js[m]]};
      ++nc;
    }
    ncand_[i] = static_cast<std::uint8_t>(nc);
    dropped_[i] = dropped;
  }

  // ------------------------------------------------- neighbour lists (neighbours::Shell)
  // Invariant: j is in i's list iff i is in j's iff |c_i - c_j| (minimum image) < σ + 2δ
  // (times the round-off margin of reach2_), where c is the skin centre; every particle is
  // within δ of its centre, so a pair outside the lists cannot touch.
  std::int32_t* list_of(int i) noexcept { return nbr_.data() + static_cast<std::size_t>(i) * ncap_; }
  void grow_lists() {
    const int cap = 2 * ncap_;
    std::vector<std::int32_t> v(ps_.size() * static_cast<std::size_t>(cap), -1);
    for (std::size_t i = 0; i < ps_.size(); ++i)
      std::copy_n(nbr_.data() + i * ncap_, nn_[i], v.data() + i * cap);
    nbr_ = std::move(v);
    ncap_ = cap;
  }
  void link(int i, int j) {
    if (nn_[i] == ncap_ || nn_[j] == ncap_) grow_lists();
    list_of(i)[nn_[i]++] = j;
    list_of(j)[nn_[j]++] = i;
  }
  /// Appends to i's list (and i to theirs) the gathered particles j != i whose centres are
  /// within reach of c_i; with `only_higher`, only j > i (each pair once when building all).
  void link_gathered(int i, std::size_t n, bool only_higher) {
    const std::int32_t* js = scratch_j_.data();
    const std::int32_t* ks = scratch_f_.data();
    const Vec<Dim> ci = centre_[i];
    for (std::size_t m = 0; m < n; ++m) {
      const int j = js[m];
      if (j == i || (only_higher && j < i)) continue;
      double d2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double d = ci[a] - centre_[j][a] - shifts_[a][ks[m]];
        d2 += d * d;
      }
      if (d2 < reach2_) link(i, j);
    }
  }
  /// Moves i's skin centre to its position (wrapped into the box) and rebuilds its list.
  void rebuild_list(int i) {
    ParticleState<Dim>& p = ps_[i];
    wrap_into_box(p);
    std::int32_t* li = list_of(i);
    for (int k = 0; k < nn_[i]; ++k) {  // i leaves its old neighbours' lists
      const int j = li[k];
      std::int32_t* lj = list_of(j);
      int q = 0;
      while (lj[q] != i) ++q;
      lj[q] = lj[--nn_[j]];
    }
    nn_[i] = 0;
    centre_[i] = p.r;
    cells_.remove(i);
    cells_.insert_at(i, p.r);
    link_gathered(i, gather_cells([&](auto&& f) { cells_.for_neighbour_cells(cells_.coord(i), f); }),
                  false);
  }
  /// All lists from scratch (synchronize: positions wrapped, cells filled).
  void build_all_lists() {
    std::fill(nn_.begin(), nn_.end(), 0);
    for (std::size_t i = 0; i < ps_.size(); ++i) centre_[i] = ps_[i].r;
    for (int i = 0; i < static_cast<int>(ps_.size()); ++i)
      link_gathered(
          i, gather_cells([&](auto&& f) { cells_.for_neighbour_cells(cells_.coord(i), f); }),
          true);
  }

  /// Full prediction of particle i (at time now_): rescans all neighbouring cells (or,
  /// with neighbours::Shell, its list).
  double predict(int i) {
    ncand_[i] = 0;
    dropped_[i] = never;
    if constexpr (shell) scan_list(i);
    else scan_pairs(i, [&](auto&& f) { cells_.for_neighbour_cells(cells_.coord(i), f); });
    return schedule(i);
  }

  /// Prediction after a cell crossing along axis `axis` in direction `dir`: only the slab
  /// of cells newly in range is scanned; earlier candidates stay valid.
  double predict_crossed(int i, int axis, int dir) {
    scan_pairs(i, [&](auto&& f) { cells_.for_slab_cells(cells_.coord(i), axis, dir, f); });
    return schedule(i);
  }

  /// Pushes i's earliest event: its cell exit, ceiling and plate events (recomputed) and
  /// the earliest valid pair candidate (falls back to a full rescan if unprovable).
  double schedule(int i) {
    // Earliest valid pair candidate; drop invalid ones from the front.
    Candidate* c = &cand_[static_cast<std::size_t>(i) * kCand];
    int n = ncand_[i];
    int first = 0;
    while (first < n && cnt_[c[first].j] != c[first].cj) ++first;
    if (first > 0) {
      for (int k = first; k < n; ++k) c[k - first] = c[k];
      n -= first;
      ncand_[i] = static_cast<std::uint8_t>(n);
    }
    if (dropped_[i] < never && (n == 0 || c[0].t > dropped_[i])) return predict(i);

    const ParticleState<Dim>& p = ps_[i];
    double best = never;
    EventKind kind = EventKind::cell;
    std::int32_t partner = -1;
    const auto& cc = cells_.coord(i);
    if constexpr (shell) best = skin_exit_time<Dim>(p.r - centre_[i], p.v, g_, p_.skin);
    else {
      // cell exits, axis by axis (the first strictly earliest wins); horizontal axes are
      // straight lines, taken without branches
      for (int a = 0; a < Dim - 1; ++a) {
        const double lo = cc[a] * cells_.width(a);
        bool up = false;
        const double tau = line_exit_time(p.r[a], p.v[a], lo, lo + cells_.width(a), up);
        const bool take = tau < best;
        best = select_bits(take, tau, best);
        partner = take ? 2 * a + (up ? 1 : 0) : partner;
      }
      constexpr int a = Dim - 1;
      const double lo = cc[a] * cells_.width(a);
      const double hi = lo + cells_.width(a);
      bool up = false;
      const double tau = g_ == 0.0 ? line_exit_time(p.r[a], p.v[a], lo, hi, up)
                                   : cell_exit_time(p.r[a], p.v[a], g_, lo, hi, up);
      // with walls, no exit through the top of the top row or the bottom of the bottom row
      const bool wall = !periodic_vertical && (up ? cc[a] == cells_.cells(a) - 1 : cc[a] == 0);
      if (!wall && tau < best) {
        best = tau;
        partner = 2 * a + (up ? 1 : 0);
      }
    }
    // With cells, the ceiling contact (at height − radius, inside the top row: cells are
    // wider than σ) can come first only from the top row; from any lower row the exit
    // through the cell's top comes first. (With lists it is always evaluated.)
    if (!periodic_vertical && (shell || cc[Dim - 1] == cells_.cells(Dim - 1) - 1)) {
      const double tau = ceiling_time(p.r[Dim - 1], p.v[Dim - 1], g_, p_.layer.height, radius);
      if (tau < best) {
        best = tau;
        kind = EventKind::ceiling;
        partner = -1;
      }
    }
    if (n > 0 && c[0].t - now_ < best) {
      best = c[0].t - now_;
      kind = EventKind::pair;
      partner = c[0].j;
    }
    if constexpr (!periodic_vertical) {
      const PlateHit h = plate_time(p.r[Dim - 1], p.v[Dim - 1], now_, plate_, g_, radius, best);
      if (h.tau <= best && h.tau < never) {
        best = h.tau;
        kind = EventKind::plate;
        partner = -1;
      }
    }
    if (!(best < never)) return never;
    const double t = (kind == EventKind::pair) ? c[0].t : now_ + best;
    const std::uint32_t cj = (kind == EventKind::pair) ? c[0].cj : 0u;
    push(t, i, partner, cnt_[i], cj, kind);
    return t;
  }

  // The watchdog (Params::stall): called every kPollEvents pops.
  void watch_progress() {
    const StallRule& rule = p_.stall;
    if (rule.window == 0 || pops_ % rule.window != 0) return;
    if (watch_.stalled(now_, rule)) [[unlikely]] throw_stalled();
    window_start_ = counters_;
  }
  [[noreturn, gnu::cold, gnu::noinline]] void throw_stalled() {
    const Counters a = window_start_, b = counters_;  // the window, before the look below
    const double advance = watch_.last_advance();
    // the particles of the next events name the culprits (the stuck state repeats)
    std::vector<std::pair<std::int32_t, int>> who;
    auto note = [&](std::int32_t i) {
      if (i < 0) return;
      for (auto& w : who)
        if (w.first == i) return void(++w.second);
      who.emplace_back(i, 1);
    };
    for (int k = 0; k < 64 && !queue_.empty(); ++k) {
      const Event& e = queue_.top();
      if (e.kind != EventKind::sample && e.kind != EventKind::cycle) {
        note(e.i);
        if (e.kind == EventKind::pair) note(e.j);
      }
      const Event x = queue_.pop();
      process(x);
    }
    std::sort(who.begin(), who.end(), [](auto& x, auto& y) { return x.second > y.second; });
    std::string names;
    for (std::size_t k = 0; k < who.size() && k < 6; ++k)
      names += (k ? ", " : "") + std::to_string(who[k].first) + " (" +
               std::to_string(who[k].second) + ")";
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "MD stalled at t = %.17g: %llu events advanced the clock by %.3g (less than "
                  "stall.min_advance = %.3g): %llu pair, %llu plate, %llu ceiling collisions, "
                  "%llu at the previous collision's time, %llu stale; particles of the next "
                  "events (count): %s. Inelastic collapse (a constant restitution without a "
                  "collapse guard?) or events that do not advance the clock.",
                  now_, static_cast<unsigned long long>(p_.stall.window), advance,
                  p_.stall.min_advance, static_cast<unsigned long long>(b.pair - a.pair),
                  static_cast<unsigned long long>(b.plate - a.plate),
                  static_cast<unsigned long long>(b.ceiling - a.ceiling),
                  static_cast<unsigned long long>(b.same_time - a.same_time),
                  static_cast<unsigned long long>(b.stale - a.stale),
                  names.empty() ? "none" : names.c_str());
    throw Stalled(buf);
  }

  void process(const Event& e) {
    if (e.t > now_) now_ = e.t;
    switch (e.kind) {
      case EventKind::pair: {
        const int i = e.i, j = e.j;
        if (cnt_[i] != e.ci) {
          ++counters_.stale;
          return;
        }
        if (cnt_[j] != e.cj) {  // partner changed: i's next event from its candidates
          ++counters_.stale;
          advance(ps_[i], now_, g_);
          schedule(i);
          return;
        }
        auto& a = ps_[i];
        auto& b = ps_[j];
        advance(a, now_, g_);
        advance(b, now_, g_);
        Vec<Dim> dr = a.r - b.r;
        for (int ax = 0; ax < periodic_axes; ++ax) dr[ax] = cells_.minimum_image(ax, dr[ax]);
        const double dist = dr.norm();
        const Vec<Dim> k = dr / dist;
        const PairOutcome o = collide_pair<Dim>(a.v, b.v, k, law_);
        record(e);
        if (o.collided) {
          ++counters_.pair;
          note_collision_time(now_);
          diag_.dissipated_pair += o.dissipated;
          diag_.virial += dist * o.impulse;
        } else {
          ++counters_.not_approaching;
        }
        ++cnt_[i];
        ++cnt_[j];
        predict(i);
        predict(j);
        return;
      }
      case EventKind::plate:
      case EventKind::ceiling: {
        const int i = e.i;
        if (cnt_[i] != e.ci) {
          ++counters_.stale;
          return;
        }
        auto& a = ps_[i];
        advance(a, now_, g_);
        const bool is_plate = e.kind == EventKind::plate;
        const double w = is_plate ? plate_.velocity(now_) : 0.0;
        const WallOutcome o = collide_wall(a.v[Dim - 1], w, is_plate ? 1.0 : -1.0, law_);
        record(e);
        if (o.collided) {
          note_collision_time(now_);
          diag_.dissipated_wall += o.dissipated;
          if (is_plate) {
            ++counters_.plate;
            diag_.plate_impulse += o.impulse;
            diag_.plate_work += o.work;
          } else {
            ++counters_.ceiling;
            diag_.ceiling_impulse -= o.impulse;
          }
        } else {
          ++counters_.not_approaching;
        }
        ++cnt_[i];
        predict(i);
        return;
      }
      case EventKind::cell: {
        const int i = e.i;
        if (cnt_[i] != e.ci) {
          ++counters_.stale;
          return;
        }
        auto& a = ps_[i];
        advance(a, now_, g_);
        ++counters_.cell;
        record(e);
        if constexpr (shell) {
          // exact exit (g = 0) or, under gravity, the end of a lower bound: rebuild once the
          // particle is at least δ/2 from its centre, else only re-schedule (the next
          // bound then has at least δ/2 of room, so re-checks cannot pile up)
          if ((a.r - centre_[i]).squaredNorm() >= 0.25 * p_.skin * p_.skin) {
            ++skin_counts_.rebuilds;
            rebuild_list(i);
            predict(i);
          } else {
            ++skin_counts_.rechecks;
            schedule(i);
          }
        } else {
          const int ax = e.j >> 1;
          const int dir = (e.j & 1) ? 1 : -1;
          a.r[ax] += cells_.move(i, ax, dir);
          predict_crossed(i, ax, dir);
        }
        return;
      }
      case EventKind::sample: {
        ++counters_.sample;
        record(e);
        for (auto& p : ps_) advance(p, now_, g_);
        const Snapshot<Dim> snap{now_, next_sample_, std::span<const ParticleState<Dim>>(ps_)};
        for (auto& f : observers_) f(snap);
        ++next_sample_;
        push_sample();
        return;
      }
      case EventKind::cycle: {
        ++counters_.cycle;
        record(e);
        budget_.push_back(CycleBudget{next_cycle_, now_, energy(), diag_.plate_work,
                                      diag_.dissipated_pair + diag_.dissipated_wall});
        const bool sync = p_.sync_every_cycles > 0 && next_cycle_ % p_.sync_every_cycles == 0;
        ++next_cycle_;
        if (sync) synchronize();
        else push_cycle();
        return;
      }
    }
  }

  params_type p_;
  Restitution law_{};
  Plate plate_{};
  double g_ = 1.0;
  double period_ = 0.0;
  double now_ = 0.0;
  double last_collision_t_ = -1.0;
  double initial_energy_ = 0.0;
  std::vector<ParticleState<Dim>> ps_;
  std::vector<std::uint32_t> cnt_;
  std::vector<Candidate> cand_;
  std::vector<std::uint8_t> ncand_;
  std::vector<double> dropped_;
  std::vector<double> scratch_;  // scan_pairs: kFields arrays of scratch_cap_ doubles
  std::vector<std::int32_t> scratch_j_, scratch_f_;
  std::size_t scratch_cap_ = 0;
  // gather_cells: image shifts per axis and cell ordinal (with walls the vertical row is
  // never written and stays 0, which link_gathered() relies on)
  double shifts_[Dim][CellList<Dim>::n_neighbours] = {};
  // neighbours::Shell: skin centres, lists (ncap_ entries per particle), list lengths
  std::vector<Vec<Dim>> centre_;
  std::vector<std::int32_t> nbr_;
  std::vector<int> nn_;
  int ncap_ = 0;
  double reach2_ = 0.0;
  SkinCounts skin_counts_{};
  CellList<Dim> cells_;
  Queue queue_{};
  std::uint64_t seq_ = 0;
  Counters counters_{};
  Diagnostics diag_{};
  std::int64_t next_sample_ = 0;
  std::int64_t next_cycle_ = 1;
  std::vector<CycleBudget> budget_;
  std::vector<Observer> observers_;
  std::uint64_t pops_ = 0;
  StallWatch watch_{};
  Counters window_start_{};
};

}  // namespace shaken::md
