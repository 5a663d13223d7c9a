#pragma once
// The event-driven MD simulator (physics.md §2): the event loop and the dispatch, composed
// at compile time from policies that own their data and their events:
//   Dim          1 (rods), 2 (disks), 3 (spheres)
//   Restitution  restitution::VelocityDependent (default), Constant, Elastic (RestitutionLaw)
//   Queue        queue::Calendar (default, O(1) amortised), queue::BinaryHeap (EventQueue)
//   Walls        walls::PlateCeiling (gravity, oscillating plate, fixed ceiling), walls::Periodic
//                (every axis periodic, no gravity: bulk tests) or one's own (WallsPolicy)
//   Neighbours   neighbours::Cells (default: σ-wide cells, crossings are events),
//                neighbours::Shell (neighbour lists with a skin) or one's own (NeighboursPolicy)
// Hot loop: compact AoS particle states (r, v, local time), lazy updates, one owned event per
// particle in the queue (the earliest of its predictions), stale events rejected by 32-bit
// per-particle collision counters, no virtual calls and no allocation per event (docs/md.md).

#include <array>
#include <concepts>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "shaken/core/dim.hpp"
#include "shaken/core/error.hpp"
#include "shaken/core/stall.hpp"
#include "shaken/md/at_time.hpp"
#include "shaken/md/check.hpp"
#include "shaken/md/collide.hpp"
#include "shaken/md/event.hpp"
#include "shaken/md/neighbours/cells.hpp"
#include "shaken/md/neighbours/shell.hpp"
#include "shaken/md/observables.hpp"
#include "shaken/md/params.hpp"
#include "shaken/md/pour.hpp"
#include "shaken/md/queue/calendar.hpp"
#include "shaken/md/queue/concept.hpp"
#include "shaken/md/state.hpp"
#include "shaken/md/timetable.hpp"
#include "shaken/md/walls/concept.hpp"
#include "shaken/md/walls/periodic.hpp"
#include "shaken/md/walls/plate_ceiling.hpp"
#include "shaken/md/watchdog.hpp"

namespace shaken::md {

template <int Dim, RestitutionLaw Restitution = restitution::VelocityDependent,
          EventQueue Queue = queue::Calendar, class Walls = walls::PlateCeiling,
          class Neighbours = neighbours::Cells>
  requires SpatialDimension<Dim> && WallsPolicy<Walls, Dim, Restitution> &&
           NeighboursPolicy<Neighbours, Dim, Dim - 1 + int{Walls::periodic_vertical}>
class EventDriven {
 public:
  using params_type = Params<Dim, Restitution>;
  using state_type = State<Dim>;
  using walls_type = Walls;
  using Observer = typename Observers<Dim>::Observer;
  static constexpr int dim = Dim;
  static constexpr bool periodic_vertical = Walls::periodic_vertical;
  static constexpr double radius = 0.5;
  /// The axes that wrap (0 … periodic_axes − 1): the horizontal ones, and the vertical one
  /// in a fully periodic box. Only these get image shifts or a minimum image.
  static constexpr int periodic_axes = Dim - 1 + int{periodic_vertical};
  using search_type = typename Neighbours::template engine<Dim, periodic_axes>;
  /// The neighbour search's own controls (neighbours::Shell: the skin δ; Cells: none).
  using neighbour_controls = typename search_type::Controls;

  explicit EventDriven(const params_type& p, const neighbour_controls& nc = {})
      : EventDriven(p, initial_state(p), nc) {}

  /// Restore from a state (e.g. a checkpoint); calls synchronize().
  EventDriven(const params_type& p, state_type s, const neighbour_controls& nc = {}) : p_(p) {
    validate(p_);
    nc.validate();
    walls_.configure(p_);
    validate_restore<Dim>(s, p_.layer, walls_.plate(), p_.gravity, periodic_vertical,
                          p_.sample_count, walls_.top());
    g_ = p_.gravity;
    law_ = p_.restitution;
    const double period = p_.cycle_length();  // (before the walls' plate replaces p_.plate)
    p_.plate = walls_.plate();
    nb_.setup(p_.lengths(), p_.wrapping(periodic_axes), s.particles.size(), nc, walls_.top_contact());
    ps_ = std::move(s.particles);
    now_ = s.time;
    counters_ = s.counters;
    diag_ = s.diagnostics;
    tt_ = Timetable{p_.sample_start, p_.sample_interval, p_.sample_count, period,
                    p_.sync_every_cycles, s.next_sample, s.next_cycle};
    budget_ = std::move(s.budget);
    cnt_.assign(ps_.size(), 0);
    scan_.resize(ps_.size());
    synchronize();
    initial_energy_ = s.initial_energy;
    if (counters_.events() == 0 && s.initial_energy == 0.0) initial_energy_ = energy();
  }
  static state_type initial_state(const params_type& p) {
    validate(p);
    Walls w;
    w.configure(p);
    state_type s;
    s.particles = pour<Dim>(p.layer, p.pour_options(w.floor(), periodic_vertical, w.top()));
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
    if (!(tt_.period > 0.0)) throw InvalidParameter("cycle_period", tt_.period, "(0, inf) for run_cycles");
    run_until(now_ + k * tt_.period);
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
    while (counters_.collisions() < target && step()) continue;
  }

  /// Advances every particle to the current time, resets local times, rebuilds the cell
  /// list and the event queue (sequence numbers restart at 0). Deterministic: a simulator
  /// restored from state() right after this call continues bit-identically.
  void synchronize() {
    for (auto& p : ps_) advance(p, now_, g_);
    nb_.rebuild(ps_, scan_);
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
  void add_observer(Observer f) { observers_.add(std::move(f)); }
  // ----------------------------------------------------------------- accessors
  double time() const noexcept { return now_; }
  const Counters& counters() const noexcept { return counters_; }
  const Diagnostics& diagnostics() const noexcept { return diag_; }
  const std::vector<CycleBudget>& budget() const noexcept { return budget_; }
  const params_type& params() const noexcept { return p_; }
  const Plate& plate() const noexcept { return p_.plate; }
  const Walls& walls() const noexcept { return walls_; }
  double gravity() const noexcept { return g_; }
  double period() const noexcept { return tt_.period; }
  double initial_energy() const noexcept { return initial_energy_; }
  /// The restitution law in use; may be changed between runs (e.g. equilibrate elastically).
  Restitution& restitution() noexcept { return law_; }
  const CellList<Dim>& cells() const noexcept { return nb_.cells(); }
  /// The neighbour search (e.g. neighbours::Shell's neighbour_list(i), skin_centre(i) and
  /// skin_counts()).
  const search_type& neighbours() const noexcept { return nb_; }
  const Queue& queue() const noexcept { return queue_; }
  std::size_t size() const noexcept { return ps_.size(); }
  /// Lazily updated particle states (each at its own local time).
  std::span<const ParticleState<Dim>> particles() const noexcept { return ps_; }
  /// Copies of all particle states advanced to the current time.
  std::vector<ParticleState<Dim>> particles_now() const {
    std::vector<ParticleState<Dim>> out;
    states_at<Dim>(ps_, now_, g_, out);
    return out;
  }
  /// The full state (positions at their local times; call synchronize() first for a
  /// checkpoint, ideally at a cycle boundary).
  state_type state() const {
    return state_type{now_,         ps_,          counters_,       diag_,
                      tt_.next_sample, tt_.next_cycle, initial_energy_, budget_};
  }
  /// Kinetic + potential energy Σ(½v² + g z) at the current time (the walls' potential).
  double energy() const { return total_energy<Dim>(particles(), now_, g_, walls_); }
  /// Total momentum at the current time.
  Vec<Dim> momentum() const { return total_momentum<Dim>(particles(), now_, g_); }
  /// Granular temperature of the whole system, Σ|v − V_cm|²/(d N).
  double temperature() const { return granular_temperature<Dim>(particles(), now_, g_); }
  /// Bytes of particle (stored and sampled), candidate, neighbour-search and queue storage.
  std::size_t memory_bytes() const {
    std::size_t q = 0;
    if constexpr (requires { queue_.memory_bytes(); }) q = queue_.memory_bytes();
    return ps_.capacity() * sizeof(ParticleState<Dim>) + observers_.memory_bytes() +
           cnt_.capacity() * 4 + scan_.memory_bytes() + nb_.memory_bytes() + q;
  }

 private:
  using Scan = PairScan<Dim, periodic_axes>;
  using Candidate = typename Scan::Candidate;
  static void validate(const params_type& p) { p.validate(); Walls::validate(p); }
  bool stale(const Event& e) noexcept {  // e's owner collided since e was predicted
    counters_.stale += cnt_[e.i] != e.ci ? 1 : 0;
    return cnt_[e.i] != e.ci;
  }
  void note_collision_time(double t) noexcept {
    if (t == last_collision_t_) ++counters_.same_time;
    last_collision_t_ = t;
  }
  Frame<Dim> frame() const noexcept { return {ps_.data(), cnt_.data(), now_, g_}; }
  void push(double t, std::int32_t i, std::int32_t j, std::uint32_t ci, std::uint32_t cj,
            EventKind k) {
    queue_.push(Event{t, seq_++, i, j, ci, cj, k});
  }
  void push_sample() {
    double t;
    if (tt_.sample_time(now_, t))
      push(t, -1, static_cast<std::int32_t>(tt_.next_sample), 0, 0, EventKind::sample);
  }
  void push_cycle() {
    double t;
    if (tt_.cycle_time(t)) push(t, -1, static_cast<std::int32_t>(tt_.next_cycle), 0, 0, EventKind::cycle);
  }

  // ------------------------------------------------------------ prediction
  /// Full prediction of particle i (at time now_): a full scan of its neighbours.
  double predict(int i) {
    scan_.reset(i);
    nb_.scan(i, scan_, frame());
    return schedule(i);
  }

  /// Pushes i's earliest event: its neighbour event, wall events (recomputed) and the
  /// earliest valid pair candidate (falls back to a full rescan if unprovable). Ties go to
  /// the neighbour event, then the upper wall, then the pair; the lower wall (searched up to
  /// the best time so far) wins ties.
  double schedule(int i) {
    const Candidate* c = scan_.front(i, cnt_.data());
    if (!scan_.proven(i, c)) return predict(i);
    const ParticleState<Dim>& p = ps_[i];
    const NeighbourExit x = nb_.next_exit(i, p, g_);
    double best = x.tau;
    EventKind kind = EventKind::cell;
    std::int32_t partner = x.code;
    constexpr int z = Dim - 1;
    if (nb_.may_reach_top(i)) {
      const double tau = walls_.top_time(p.r[z], p.v[z], g_);
      if (tau < best) {
        best = tau;
        kind = EventKind::ceiling;
        partner = -1;
      }
    }
    if (c != nullptr && c->t - now_ < best) {
      best = c->t - now_;
      kind = EventKind::pair;
      partner = c->j;
    }
    const double tau = walls_.bottom_time(p.r[z], p.v[z], now_, g_, best);
    if (tau <= best && tau < never) {
      best = tau;
      kind = EventKind::plate;
      partner = -1;
    }
    if (!(best < never)) return never;
    const double t = (kind == EventKind::pair) ? c->t : now_ + best;
    const std::uint32_t cj = (kind == EventKind::pair) ? c->cj : 0u;
    push(t, i, partner, cnt_[i], cj, kind);
    return t;
  }

  // The watchdog (Params::stall): called every kPollEvents pops.
  void watch_progress() {
    watchdog_.poll(pops_, now_, p_.stall, counters_, queue_, [&](const Event& x) { process(x); },
                   [&] { return now_; });
  }

  // ------------------------------------------------------------ dispatch
  void process(const Event& e) {
    if (e.t > now_) now_ = e.t;
    switch (e.kind) {
      case EventKind::pair: return process_pair(e);
      case EventKind::plate:
      case EventKind::ceiling: return process_wall(e);
      case EventKind::cell: return process_exit(e);
      case EventKind::sample: return process_sample(e);
      case EventKind::cycle: return process_cycle(e);
    }
  }
  void process_pair(const Event& e) {
    const int i = e.i, j = e.j;
    if (stale(e)) return;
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
    for (int ax = 0; ax < periodic_axes; ++ax) dr[ax] = nb_.cells().minimum_image(ax, dr[ax]);
    const double dist = dr.norm();
    const Vec<Dim> k = dr / dist;
    const PairOutcome o = collide_pair<Dim>(a.v, b.v, k, law_);
    counters_.record(e);
    if (o.collided) note_collision_time(now_);
    tally_pair(counters_, diag_, o, dist);
    ++cnt_[i];
    ++cnt_[j];
    predict(i);
    predict(j);
  }
  void process_wall(const Event& e) {
    const int i = e.i;
    if (stale(e)) return;
    auto& a = ps_[i];
    advance(a, now_, g_);
    const bool is_plate = e.kind == EventKind::plate;
    const WallOutcome o = is_plate ? walls_.collide_bottom(a.v[Dim - 1], now_, law_)
                                   : walls_.collide_top(a.v[Dim - 1], now_, law_);
    counters_.record(e);
    if (o.collided) note_collision_time(now_);
    tally_wall(counters_, diag_, o, is_plate);
    ++cnt_[i];
    predict(i);
  }
  void process_exit(const Event& e) {
    const int i = e.i;
    if (stale(e)) return;
    auto& a = ps_[i];
    advance(a, now_, g_);
    ++counters_.cell;
    counters_.record(e);
    if (nb_.on_exit(i, e.j, a, scan_, frame()) == AfterExit::rescan) predict(i);
    else schedule(i);
  }
  // A sample reads copies at t_j (at_time.hpp): the run's states and queue stay as they were.
  void process_sample(const Event& e) {
    ++counters_.sample;
    counters_.record(e);
    observers_.notify(ps_, now_, g_, tt_.next_sample);
    ++tt_.next_sample;
    push_sample();
  }
  void process_cycle(const Event& e) {
    ++counters_.cycle;
    counters_.record(e);
    budget_.push_back(CycleBudget{tt_.next_cycle, now_, energy(), diag_.plate_work,
                                  diag_.dissipated_pair + diag_.dissipated_wall});
    if (tt_.end_cycle()) synchronize();
    else push_cycle();
  }

  params_type p_;
  Restitution law_{};
  Walls walls_{};
  double g_ = 1.0;
  double now_ = 0.0;
  double last_collision_t_ = -1.0;
  double initial_energy_ = 0.0;
  std::vector<ParticleState<Dim>> ps_;
  std::vector<std::uint32_t> cnt_;
  Scan scan_;
  search_type nb_;
  Queue queue_{};
  std::uint64_t seq_ = 0;
  Counters counters_{};
  Diagnostics diag_{};
  Timetable tt_{};
  std::vector<CycleBudget> budget_;
  Observers<Dim> observers_;
  std::uint64_t pops_ = 0;
  Watchdog watchdog_{};
};

}  // namespace shaken::md
