#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "shaken/core/error.hpp"
#include "shaken/core/shaking.hpp"

using shaken::InvalidParameter;
using shaken::Shaking;

TEST_CASE("InvalidParameter message names parameter, value and allowed range") {
  try {
    shaken::require_range("e", 1.5, 0.0, 1.0, shaken::Bounds::open_closed);
    FAIL("no exception");
  } catch (const InvalidParameter& err) {
    CHECK(std::string(err.what()) == "shaken: invalid parameter e = 1.5: allowed (0, 1]");
    CHECK(err.name() == "e");
    CHECK(err.value() == "1.5");
    CHECK(err.allowed() == "(0, 1]");
  }
}

TEST_CASE("range checks: every bound kind, inclusive and exclusive") {
  using shaken::Bounds;
  using shaken::require_range;
  CHECK(require_range("x", 0.0, 0.0, 1.0, Bounds::closed) == 0.0);
  CHECK(require_range("x", 1.0, 0.0, 1.0, Bounds::closed) == 1.0);
  CHECK_THROWS_AS(require_range("x", 0.0, 0.0, 1.0, Bounds::open), InvalidParameter);
  CHECK_THROWS_AS(require_range("x", 1.0, 0.0, 1.0, Bounds::open), InvalidParameter);
  CHECK_THROWS_AS(require_range("x", 0.0, 0.0, 1.0, Bounds::open_closed), InvalidParameter);
  CHECK(require_range("x", 1.0, 0.0, 1.0, Bounds::open_closed) == 1.0);
  CHECK(require_range("x", 0.0, 0.0, 1.0, Bounds::closed_open) == 0.0);
  CHECK_THROWS_AS(require_range("x", 1.0, 0.0, 1.0, Bounds::closed_open), InvalidParameter);
  CHECK_THROWS_WITH(require_range("x", 2.0, -1.0, 1.0, Bounds::closed_open),
                    "shaken: invalid parameter x = 2: allowed [-1, 1)");
}

TEST_CASE("non-finite values are refused everywhere") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(shaken::require_positive("A", inf), "shaken: invalid parameter A = inf: allowed (0, inf)",
                       InvalidParameter);
  CHECK_THROWS_WITH_AS(shaken::require_finite("t", nan), "shaken: invalid parameter t = nan: allowed finite values",
                       InvalidParameter);
  CHECK(shaken::require_finite("t", -3.0) == -3.0);
  CHECK(shaken::require_non_negative("t", 0.0) == 0.0);
  CHECK_THROWS_AS(shaken::require_non_negative("t", -1e-300), InvalidParameter);
  CHECK_THROWS_AS(Shaking::from_S_Gamma(nan, 2.0, 4.3), InvalidParameter);
}

TEST_CASE("shaking parameters: every invalid input is refused with its name") {
  CHECK_THROWS_WITH_AS(Shaking::from_S_Gamma(8.0, 0.0, 4.3),
                       "shaken: invalid parameter Gamma = 0: allowed (0, inf)", InvalidParameter);
  CHECK_THROWS_WITH_AS(Shaking::from_S_Gamma(8.0, -2.0, 4.3),
                       "shaken: invalid parameter Gamma = -2: allowed (0, inf)", InvalidParameter);
  CHECK_THROWS_WITH_AS(Shaking::from_S_Gamma(-8.0, 2.0, 4.3),
                       "shaken: invalid parameter S = -8: allowed (0, inf)", InvalidParameter);
  CHECK_THROWS_WITH_AS(Shaking::from_S_Gamma(8.0, 2.0, 0.0),
                       "shaken: invalid parameter H = 0: allowed (0, inf)", InvalidParameter);
  CHECK_THROWS_WITH_AS(Shaking::from_Gamma_fstar(2.0, -0.1, 4.3),
                       "shaken: invalid parameter fstar = -0.1: allowed (0, inf)",
                       InvalidParameter);
  CHECK_THROWS_WITH_AS(Shaking::from_amplitude_frequency(0.0, 1.0, 4.3),
                       "shaken: invalid parameter A = 0: allowed (0, inf)", InvalidParameter);
  CHECK_THROWS_WITH_AS(Shaking::from_amplitude_frequency(1.0, -1.0, 4.3),
                       "shaken: invalid parameter f = -1: allowed (0, inf)", InvalidParameter);
}
