#pragma once
// The one interface every event-queue policy provides.

#include <concepts>
#include <cstddef>

#include "shaken/md/event.hpp"

namespace shaken::md {

template <class Q>
concept EventQueue = requires(Q q, const Q cq, const Event e) {
  q.push(e);
  { q.pop() } -> std::same_as<Event>;
  { q.top() } -> std::convertible_to<const Event&>;
  { cq.empty() } -> std::convertible_to<bool>;
  { cq.size() } -> std::convertible_to<std::size_t>;
  q.clear();
  q.tune(0.0, 1.0);
};

}  // namespace shaken::md
