#pragma once
// Event queue policy: a calendar queue / bounded priority queue (Brown 1988; the
// "bounded PQ" of Paul 2007 and DynamO). Time is cut into buckets of width w; a ring of
// nb buckets covers the window [cur, cur + nb) of absolute bucket indices, events further
// ahead wait in an overflow list that is merged once per turn of the ring. Push is O(1);
// pop scans the current bucket (a few events) for the exact minimum of (time, sequence),
// so the order is identical to a heap's. The width re-tunes itself from the observed
// mean time between pops (rebuild when off by more than 2×), giving O(1) amortised cost.
// Storage: every bucket is a singly linked list of nodes in one pooled array (free list,
// most recently freed node reused first, so the hot nodes stay in cache); a bucket costs
// 8 bytes (head, count, side by side) instead of a std::vector of its own.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "shaken/md/event.hpp"

namespace shaken::md::queue {

class Calendar {
 public:
  explicit Calendar(double width = 1.0, std::size_t buckets = 1024) { reset(width, buckets); }

  void push(const Event& e) {
    ++size_;
    place(e);
  }

  const Event& top() {
    find_min();
    top_ = pool_[min_node_].event();
    return top_;
  }

  Event pop() {
    find_min();
    const std::size_t slot = static_cast<std::size_t>(cur_ & mask_);
    const std::int32_t nd = min_node_;
    Node& node = pool_[nd];
    const Event e = node.event();
    if (min_prev_ < 0) slot_[slot].head = node.next;
    else pool_[min_prev_].next = node.next;
    node.next = free_;
    free_ = nd;
    --slot_[slot].count;
    --size_;
    --n_ring_;
    min_valid_ = false;
    ++pops_since_rebuild_;
    // Self-tuning from the observed pop rate.
    if (++pops_ == 1) t_first_ = e.t;
    if (pops_ >= check_at_) {
      const double mean_dt = (e.t - t_first_) / static_cast<double>(pops_ - 1);
      pops_ = 0;
      if (mean_dt > 0.0 && std::isfinite(mean_dt)) {
        const double ideal = kPerBucket * mean_dt;
        const std::size_t want = wanted_buckets();
        if (ideal > 2.0 * width_ || ideal < 0.5 * width_ || want > 2 * nb_) rebuild(ideal, want);
      }
      check_at_ = std::max<std::size_t>(1024, 2 * size_);
    }
    return e;
  }

  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  void clear() {
    std::fill(slot_.begin(), slot_.end(), Slot{});
    pool_.clear();
    free_ = -1;
    overflow_.clear();
    size_ = n_ring_ = 0;
    cur_ = 0;
    min_valid_ = false;
    pops_ = 0;
    check_at_ = 1024;
    pops_since_rebuild_ = 0;
    have_cur_ = false;
  }
  /// Hint from the simulator: mean time between pops (e.g. after a rebuild).
  /// Called by the simulator right after clear() (empty queue: start the window at `now`,
  /// so the first events pushed do not all pile into one bucket) and after refilling
  /// (re-estimate the width from the pending events).
  void tune(double now, double) {
    if (size_ == 0) {
      cur_ = bucket(now);
      have_cur_ = true;
      return;
    }
    rebuild(0.0, wanted_buckets());
  }
  double width() const noexcept { return width_; }
  std::size_t buckets() const noexcept { return nb_; }
  std::size_t memory_bytes() const noexcept {
    return slot_.capacity() * sizeof(Slot) + pool_.capacity() * sizeof(Node) +
           overflow_.capacity() * sizeof(Event);
  }

 private:
  static constexpr double kPerBucket = 2.0;     // target pops per bucket
  static constexpr std::size_t kCrowded = 256;  // bucket size that forces a re-tune

  // An event plus the link to the next node of its bucket (40 bytes: the link sits in
  // what is padding in Event).
  struct Node {
    double t;
    std::uint64_t seq;
    std::int32_t i, j;
    std::uint32_t ci, cj;
    std::int32_t next;
    EventKind kind;
    Event event() const noexcept { return Event{t, seq, i, j, ci, cj, kind}; }
  };

  std::size_t wanted_buckets() const {
    return std::bit_ceil(std::max<std::size_t>(1024, 2 * size_));
  }

  std::int64_t bucket(double t) const {
    const double b = std::floor(t * inv_width_);
    if (b > 4e18) return std::int64_t(4e18);
    if (b < -4e18) return std::int64_t(-4e18);
    return static_cast<std::int64_t>(b);
  }

  // Links e at the head of ring slot `slot`; returns its node.
  std::int32_t link(std::size_t slot, const Event& e) {
    std::int32_t nd = free_;
    if (nd >= 0) {
      free_ = pool_[nd].next;
    } else {
      nd = static_cast<std::int32_t>(pool_.size());
      pool_.emplace_back();
    }
    Slot& s = slot_[slot];
    pool_[nd] = Node{e.t, e.seq, e.i, e.j, e.ci, e.cj, s.head, e.kind};
    s.head = nd;
    ++s.count;
    ++n_ring_;
    return nd;
  }

  void place(const Event& e) {
    std::int64_t b = bucket(e.t);
    if (!have_cur_) {  // first event after a clear: the window starts here
      cur_ = b;
      have_cur_ = true;
    }
    if (b <= cur_) {
      b = cur_;
      if (min_valid_) {  // keep the cached minimum of the current bucket up to date
        const std::int32_t nd = link(static_cast<std::size_t>(cur_ & mask_), e);
        if (min_prev_ < 0) min_prev_ = nd;  // the old minimum was the head: nd precedes it
        const Node& m = pool_[min_node_];
        if (e.t < m.t || (e.t == m.t && e.seq < m.seq)) {
          min_node_ = nd;
          min_prev_ = -1;
        }
        return;
      }
    }
    if (b < cur_ + static_cast<std::int64_t>(nb_)) link(static_cast<std::size_t>(b & mask_), e);
    else overflow_.push_back(e);
  }

  void refill() {  // move overflow events that fall inside the window [cur_, cur_ + nb)
    const std::int64_t end = cur_ + static_cast<std::int64_t>(nb_);
    std::size_t k = 0;
    for (std::size_t n = 0; n < overflow_.size(); ++n) {
      const Event e = overflow_[n];
      const std::int64_t b = bucket(e.t);
      if (b < end) link(static_cast<std::size_t>(std::max(b, cur_) & mask_), e);
      else overflow_[k++] = e;
    }
    overflow_.resize(k);
  }

  void find_min() {
    if (min_valid_) return;
    // A crowded bucket means the width is far too large (e.g. before the first tuning):
    // rebuild with a width estimated from the pending events themselves.
    // If a rebuild does not help (many events at one time), wait twice as long each time.
    if (slot_[cur_ & mask_].count > kCrowded && pops_since_rebuild_ >= crowd_wait_) {
      rebuild(0.0, wanted_buckets());
      crowd_wait_ = slot_[cur_ & mask_].count > kCrowded ? 2 * crowd_wait_ + 1 : 0;
    }
    while (slot_[cur_ & mask_].head < 0) {
      if (n_ring_ == 0) {  // jump straight to the earliest overflow event
        std::int64_t b = bucket(overflow_.front().t);
        for (const Event& e : overflow_) b = std::min(b, bucket(e.t));
        cur_ = b;
        refill();
        continue;
      }
      ++cur_;
      if ((cur_ & mask_) == 0) refill();
    }
    std::int32_t m = slot_[cur_ & mask_].head, mprev = -1;
    double mt = pool_[m].t;
    std::uint64_t ms = pool_[m].seq;
    // with selects: which node of a bucket is earliest is a coin toss for the predictor
    for (std::int32_t nd = pool_[m].next, before = m; nd >= 0; before = nd, nd = pool_[nd].next) {
      const Node& x = pool_[nd];
      const bool less = (x.t < mt) | ((x.t == mt) & (x.seq < ms));
      m = less ? nd : m;
      mprev = less ? before : mprev;
      mt = less ? x.t : mt;
      ms = less ? x.seq : ms;
    }
    min_node_ = m;
    min_prev_ = mprev;
    min_valid_ = true;
  }

  void reset(double width, std::size_t buckets) {
    width_ = width;
    inv_width_ = 1.0 / width;
    nb_ = std::bit_ceil(std::max<std::size_t>(buckets, 16));
    mask_ = static_cast<std::int64_t>(nb_ - 1);
    slot_.assign(nb_, Slot{});
  }

  void rebuild(double width, std::size_t buckets) {
    std::vector<Event> all;
    all.reserve(size_);
    for (std::size_t b = 0; b < nb_; ++b)
      for (std::int32_t nd = slot_[b].head; nd >= 0; nd = pool_[nd].next)
        all.push_back(pool_[nd].event());
    all.insert(all.end(), overflow_.begin(), overflow_.end());
    const std::size_t keep_pops = pops_;
    const double keep_first = t_first_;
    const std::size_t keep_check = check_at_;
    // The new window must start at the earliest pending event so nothing lands behind it.
    std::sort(all.begin(), all.end(), earlier);
    if (!(width > 0.0)) {  // estimate: kPerBucket × spacing of the earliest pending events
      const std::size_t m = std::min<std::size_t>(all.size() > 0 ? all.size() - 1 : 0, 2048);
      const double w = m > 0 ? kPerBucket * (all[m].t - all[0].t) / static_cast<double>(m) : 0.0;
      width = (w > 0.0 && std::isfinite(w)) ? w : width_;
    }
    pops_since_rebuild_ = 0;
    if (buckets != nb_) {
      reset(width, buckets);
    } else {
      width_ = width;
      inv_width_ = 1.0 / width;
      std::fill(slot_.begin(), slot_.end(), Slot{});
    }
    pool_.clear();
    free_ = -1;
    overflow_.clear();
    size_ = n_ring_ = 0;
    min_valid_ = false;
    have_cur_ = false;
    for (const Event& e : all) push(e);
    pops_ = keep_pops;
    t_first_ = keep_first;
    check_at_ = keep_check;
  }

  // A ring slot: its first node (-1: empty) and its number of events, side by side, so a
  // push into a random future bucket touches one cache line of the ring, not two.
  struct Slot {
    std::int32_t head = -1;
    std::uint32_t count = 0;
  };
  std::vector<Slot> slot_;
  std::vector<Node> pool_;            // nodes; free ones chained from free_
  std::int32_t free_ = -1;
  std::vector<Event> overflow_;
  Event top_{};
  double width_ = 1.0, inv_width_ = 1.0;
  std::size_t nb_ = 0;
  std::int64_t mask_ = 0;
  std::int64_t cur_ = 0;
  bool have_cur_ = false;
  std::size_t size_ = 0, n_ring_ = 0;
  std::int32_t min_node_ = -1, min_prev_ = -1;
  bool min_valid_ = false;
  std::size_t pops_ = 0, check_at_ = 1024, pops_since_rebuild_ = 0, crowd_wait_ = 0;
  double t_first_ = 0.0;
};

}  // namespace shaken::md::queue
