#pragma once
// Event queue policy: a binary min-heap over (time, sequence). O(log n) push and pop.
//
// Queue interface (shared by every queue policy, see md/queue/concept.hpp):
//   void push(const Event&);  Event pop();  const Event& top();  bool empty() const;
//   std::size_t size() const;  void clear();
//   void tune(double now, double mean_dt);  // re-tune after a rebuild (hint may be ignored)

#include <algorithm>
#include <cstddef>
#include <vector>

#include "shaken/md/event.hpp"

namespace shaken::md::queue {

class BinaryHeap {
 public:
  void push(const Event& e) {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), later);
  }
  const Event& top() { return heap_.front(); }
  Event pop() {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    Event e = heap_.back();
    heap_.pop_back();
    return e;
  }
  bool empty() const noexcept { return heap_.empty(); }
  std::size_t size() const noexcept { return heap_.size(); }
  void clear() noexcept { heap_.clear(); }
  void tune(double, double) noexcept {}
  std::size_t memory_bytes() const noexcept { return heap_.capacity() * sizeof(Event); }

 private:
  static bool later(const Event& a, const Event& b) noexcept { return earlier(b, a); }
  std::vector<Event> heap_;
};

}  // namespace shaken::md::queue
