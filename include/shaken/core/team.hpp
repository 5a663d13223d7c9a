#pragma once
// A persistent team of threads for loops over columns (docs/hydro.md, "Threads"): fork, join
// and barriers that spin briefly and then sleep on a futex (C++20 atomic wait). A waiting
// thread that spins for long holds its core as if it were working; when another process
// shares that core, the scheduler then splits it evenly between the spinner and the other
// process, and every barrier waits up to a time slice for the team member that was
// descheduled: OpenMP's default (libgomp spins about 3×10⁵ times at each barrier) made two
// threads 10× slower than one beside a busy process. A thread that sleeps instead is woken
// with the scheduler's preference for sleepers and takes its core back at once.
//
//   Team team(2);
//   team.run([&](Team::Member& m) {
//     m.for_each(n, [&](std::ptrdiff_t i) { ... });   // static shares, then a barrier
//     m.for_each_nowait(n, ...);                      // the same without the barrier
//     m.single([&] { ... });                          // thread 0 alone, then a barrier
//   });
//
// The shares are those of OpenMP's schedule(static): contiguous, in thread order, the
// first n mod size() threads one item more. Results that depend only on which items each
// iteration touches are therefore the same for every team size.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <system_error>
#include <type_traits>
#include <thread>
#include <vector>

namespace shaken {

/// The contiguous share [begin, end) of n items that thread t of nt takes.
struct Share {
  std::ptrdiff_t begin = 0, end = 0;
};
constexpr Share static_share(std::ptrdiff_t n, int t, int nt) noexcept {
  const std::ptrdiff_t q = n / nt, r = n % nt;
  const std::ptrdiff_t b = t * q + std::min<std::ptrdiff_t>(t, r);
  return {b, b + q + (t < r ? 1 : 0)};
}

namespace team_detail {
inline void relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
/// Returns once `a` differs from `old`: `spins` polls first, then a futex wait.
inline void await_change(const std::atomic<std::uint32_t>& a, std::uint32_t old, int spins) noexcept {
  for (int i = 0; i < spins; ++i) {
    if (a.load(std::memory_order_acquire) != old) return;
    relax();
  }
  while (a.load(std::memory_order_acquire) == old) a.wait(old, std::memory_order_acquire);
}

/// A reusable barrier of n threads (a generation count; the last to arrive opens it).
class Barrier {
 public:
  Barrier(int n, int spins) noexcept : n_(n), spins_(spins) {}
  void arrive_and_wait() noexcept {
    const std::uint32_t g = gen_.load(std::memory_order_acquire);
    if (count_.fetch_add(1, std::memory_order_acq_rel) + 1 == n_) {
      count_.store(0, std::memory_order_relaxed);  // before the opening, seen by all after it
      gen_.fetch_add(1, std::memory_order_release);
      gen_.notify_all();
      return;
    }
    await_change(gen_, g, spins_);
  }

 private:
  std::atomic<int> count_{0};
  std::atomic<std::uint32_t> gen_{0};
  const int n_, spins_;
};
}  // namespace team_detail

class Team {
 public:
  /// Polls before a waiting thread sleeps: about 10-40 µs of pause instructions, longer
  /// than a barrier's usual wait in a step on an idle machine, far shorter than a time slice.
  static constexpr int default_spins = 1000;

  /// What the body of run() gets: its thread's index, the team size and the team's barrier.
  class Member {
   public:
    int index() const noexcept { return t_; }
    int size() const noexcept { return nt_; }
    Share share(std::ptrdiff_t n) const noexcept { return static_share(n, t_, nt_); }
    void barrier() noexcept {
      if (bar_) bar_->arrive_and_wait();
    }
    /// body(i) for this thread's share of [0, n), then a barrier (as `omp for`).
    template <class F>
    void for_each(std::ptrdiff_t n, F&& body) {
      for_each_nowait(n, body);
      barrier();
    }
    /// The same without the barrier (as `omp for nowait`): for a stage whose results no
    /// other thread reads before the run ends.
    template <class F>
    void for_each_nowait(std::ptrdiff_t n, F&& body) {
      const Share s = share(n);
      for (std::ptrdiff_t i = s.begin; i < s.end; ++i) body(i);
    }
    /// f() on thread 0 only, then a barrier (as `omp single`).
    template <class F>
    void single(F&& f) {
      if (t_ == 0) f();
      barrier();
    }

   private:
    friend class Team;
    Member(int t, int nt, team_detail::Barrier* bar) noexcept : t_(t), nt_(nt), bar_(bar) {}
    int t_, nt_;
    team_detail::Barrier* bar_;
  };

  /// A team of `threads` (>= 1; 0: the hardware's concurrency). Its threads start with the
  /// first parallel run().
  explicit Team(int threads = 1, int spins = default_spins)
      : n_(threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
        spins_(spins) {}
  Team(const Team& o) : Team(o.n_, o.spins_) {}  // a copy has its own threads
  Team& operator=(const Team& o) {
    if (this != &o) {
      stop();
      n_ = o.n_;
      spins_ = o.spins_;
    }
    return *this;
  }
  ~Team() { stop(); }

  int size() const noexcept { return n_; }

  /// body(member) on every thread of the team (the caller is thread 0) if `parallel`, else on
  /// the caller alone as a team of one; returns when every thread has finished. The body
  /// must not throw: an exception ends the program (std::terminate) rather than leave the
  /// other members waiting at a barrier for ever. If the threads cannot be started
  /// (std::system_error), the team runs on the caller alone from then on: the results are
  /// the same.
  template <class F>
  void run(bool parallel, F&& body) {
    if (parallel && n_ > 1 && !shared_) start();
    if (!parallel || n_ == 1) {
      Member m(0, 1, nullptr);
      call(body, m);
      return;
    }
    shared_->task = &body;
    shared_->invoke = [](void* f, Member& m) noexcept {
      (*static_cast<std::remove_reference_t<F>*>(f))(m);
    };
    shared_->go.fetch_add(1, std::memory_order_release);
    shared_->go.notify_all();
    Member m(0, n_, &shared_->barrier);
    call(body, m);
    shared_->done.arrive_and_wait();
  }

 private:
  struct Shared {
    Shared(int n, int spins) : barrier(n, spins), done(n, spins) {}
    std::atomic<std::uint32_t> go{0};
    std::atomic<bool> stop{false};
    void* task = nullptr;
    void (*invoke)(void*, Member&) noexcept = nullptr;
    team_detail::Barrier barrier, done;
  };

  template <class F>
  static void call(F& body, Member& m) noexcept {
    body(m);
  }
  void start() {
    shared_ = std::make_unique<Shared>(n_, spins_);
    try {
      for (int t = 1; t < n_; ++t) workers_.emplace_back([this, t] { work(t); });
    } catch (const std::system_error&) {
      stop();  // the threads started so far
      n_ = 1;
    }
  }
  void work(int t) {
    Shared& s = *shared_;
    std::uint32_t seen = 0;
    for (;;) {
      team_detail::await_change(s.go, seen, spins_);
      seen = s.go.load(std::memory_order_acquire);
      if (s.stop.load(std::memory_order_acquire)) return;
      Member m(t, n_, &s.barrier);
      s.invoke(s.task, m);
      s.done.arrive_and_wait();
    }
  }
  void stop() noexcept {
    if (!shared_) return;
    shared_->stop.store(true, std::memory_order_release);
    shared_->go.fetch_add(1, std::memory_order_release);
    shared_->go.notify_all();
    for (auto& w : workers_) w.join();
    workers_.clear();
    shared_.reset();
  }

  int n_, spins_;
  std::unique_ptr<Shared> shared_;
  std::vector<std::thread> workers_;
};

}  // namespace shaken
