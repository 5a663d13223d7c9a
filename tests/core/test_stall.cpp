// The progress watchdog's rule and state (core/stall.hpp), alone.
#include <limits>

#include <shaken/core/stall.hpp>

#include "test_util.hpp"

using shaken::StallRule;
using shaken::StallWatch;

TEST_CASE("StallWatch: a window that advances the clock less than the rule is a stall") {
  const StallRule rule{100, 1e-3};
  StallWatch w;
  CHECK_FALSE(w.stalled(5.0, rule));    // the first call only starts a window
  CHECK_FALSE(w.stalled(5.001, rule));  // exactly the minimum advance: progress
  CHECK(w.last_advance() == doctest::Approx(1e-3));
  CHECK(w.stalled(5.0015, rule));       // 5e-4 < 1e-3
  CHECK(w.stalled(5.0015, rule));       // no advance at all
  CHECK(w.last_advance() == 0.0);
  CHECK_FALSE(w.stalled(7.0, rule));
  // a clock that went NaN never counts as progress
  CHECK(w.stalled(std::numeric_limits<double>::quiet_NaN(), rule));
  w.restart();  // e.g. after a restore: the next call starts a new window
  CHECK_FALSE(w.stalled(1.0, rule));
  CHECK(w.stalled(1.0, rule));
}

TEST_CASE("StallRule: an active rule needs a positive finite minimum advance") {
  CHECK_NOTHROW((StallRule{0, 0.0}.validate("stall")));  // off
  CHECK_NOTHROW((StallRule{10, 1e-6}.validate("stall")));
  CHECK_THROWS_WITH_AS((StallRule{10, 0.0}.validate("stall")),
                       doctest::Contains("stall.min_advance"), shaken::InvalidParameter);
  CHECK_THROWS_AS((StallRule{10, std::numeric_limits<double>::infinity()}.validate("stall")),
                  shaken::InvalidParameter);
}
