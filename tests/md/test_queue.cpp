// One shared test suite for every event-queue policy, against a std::sort reference.
#include <algorithm>
#include <random>
#include <vector>

#include <shaken/md/queue/binary_heap.hpp>
#include <shaken/md/queue/calendar.hpp>
#include <shaken/md/queue/concept.hpp>

#include "test_util.hpp"

using namespace shaken::md;

TYPE_TO_STRING_AS("BinaryHeap", queue::BinaryHeap);
TYPE_TO_STRING_AS("Calendar", queue::Calendar);

static_assert(EventQueue<queue::BinaryHeap>);
static_assert(EventQueue<queue::Calendar>);

namespace {
Event ev(double t, std::uint64_t seq) {
  Event e;
  e.t = t;
  e.seq = seq;
  e.i = static_cast<std::int32_t>(seq % 1000);
  return e;
}
}  // namespace

TEST_CASE_TEMPLATE("queue pops in (time, seq) order: bulk fill", Q, queue::BinaryHeap,
                   queue::Calendar) {
  std::mt19937_64 gen(3);
  std::exponential_distribution<double> ex(1.0);
  std::vector<Event> ref;
  Q q;
  for (std::uint64_t s = 0; s < 20000; ++s) {
    // Realistic spread: mostly short times, some far ahead, some exact ties.
    double t = (s % 7 == 0) ? 1e3 * ex(gen) : ex(gen);
    if (s % 13 == 0) t = 0.5;
    ref.push_back(ev(t, s));
    q.push(ref.back());
  }
  std::sort(ref.begin(), ref.end(), earlier);
  CHECK(q.size() == ref.size());
  for (const Event& e : ref) {
    REQUIRE_FALSE(q.empty());
    CHECK(q.top().seq == e.seq);
    const Event p = q.pop();
    CHECK(p.t == e.t);
    CHECK(p.seq == e.seq);
  }
  CHECK(q.empty());
}

TEST_CASE_TEMPLATE("queue as a simulation uses it: interleaved push and pop (hold model)", Q,
                   queue::BinaryHeap, queue::Calendar) {
  // Every pop at time t pushes 0-2 events at t + exponential; compare with a reference
  // multiset kept sorted by std::sort after each round.
  std::mt19937_64 gen(9);
  std::exponential_distribution<double> ex(50.0);
  std::uniform_int_distribution<int> k(0, 2);
  Q q;
  std::vector<Event> ref;
  std::uint64_t seq = 0;
  for (int n = 0; n < 3000; ++n) {
    ref.push_back(ev(ex(gen), seq++));
    q.push(ref.back());
  }
  q.tune(0.0, 1.0 / (50.0 * 3000));
  std::sort(ref.begin(), ref.end(), earlier);
  std::size_t head = 0;
  double now = 0.0;
  int mismatches = 0;
  for (int round = 0; round < 200000 && !q.empty(); ++round) {
    const Event p = q.pop();
    // Reference: the minimum of the remaining set.
    auto it = std::min_element(ref.begin() + head, ref.end(), earlier);
    if (it->seq != p.seq) ++mismatches;
    std::iter_swap(ref.begin() + head, it);
    ++head;
    CHECK(p.t >= now);
    now = p.t;
    const int m = (round < 150000) ? k(gen) : 0;
    for (int a = 0; a < m; ++a) {
      Event e = ev(now + ((a == 1) ? 0.0 : ex(gen)), seq++);  // includes events at "now"
      if (round % 1000 == 0) e.t = now + 5.0;                  // far future (overflow)
      ref.push_back(e);
      q.push(e);
    }
    if (head > 100000) {  // compact the reference
      ref.erase(ref.begin(), ref.begin() + head);
      head = 0;
    }
  }
  CHECK(mismatches == 0);
  CHECK(q.size() == ref.size() - head);
}

TEST_CASE_TEMPLATE("queue clear and reuse, times far apart, single element", Q,
                   queue::BinaryHeap, queue::Calendar) {
  Q q;
  q.push(ev(1e6, 1));
  q.push(ev(1e-6, 2));
  q.push(ev(3.0, 3));
  CHECK(q.pop().seq == 2);
  CHECK(q.pop().seq == 3);
  CHECK(q.pop().seq == 1);
  CHECK(q.empty());
  q.push(ev(7.0, 4));
  q.clear();
  CHECK(q.empty());
  q.push(ev(2.0, 5));
  CHECK(q.top().seq == 5);
  CHECK(q.size() == 1);
}
