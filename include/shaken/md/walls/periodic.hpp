#pragma once
// walls::Periodic, the fully periodic box of the bulk tests: the vertical axis wraps with
// period layer.height, no plate, gravity 0 (physics.md §2.5). No wall events ever happen.
// Satisfies WallsPolicy (walls/concept.hpp).

#include "shaken/core/error.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/md/collide.hpp"
#include "shaken/md/params.hpp"
#include "shaken/md/predict.hpp"

namespace shaken::md::walls {

class Periodic {
 public:
  static constexpr bool periodic_vertical = true;

  template <int Dim, class R>
  static void validate(const Params<Dim, R>& p) {
    if (p.gravity != 0.0) throw InvalidParameter("gravity", p.gravity, "{0} in a periodic box");
    if (p.plate.amplitude != 0.0)
      throw InvalidParameter("plate.amplitude", p.plate.amplitude, "{0} in a periodic box");
  }
  template <int Dim, class R>
  void configure(const Params<Dim, R>&) noexcept {}

  Plate plate() const noexcept { return Plate{}; }
  double floor() const noexcept { return 0.0; }
  double top() const noexcept { return never; }
  double top_contact() const noexcept { return never; }
  double top_time(double, double, double) const noexcept { return never; }
  double bottom_time(double, double, double, double, double) const noexcept { return never; }
  // never called: no wall event is ever scheduled
  template <class Law>
  WallOutcome collide_top(double&, double, const Law&) const noexcept {
    return {};
  }
  template <class Law>
  WallOutcome collide_bottom(double&, double, const Law&) const noexcept {
    return {};
  }
  double potential(double, double) const noexcept { return 0.0; }
};

}  // namespace shaken::md::walls
