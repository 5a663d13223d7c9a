#pragma once
// The interface of a walls policy (the `Walls` argument of md::EventDriven): what bounds the
// box along the vertical axis and the events it makes (physics.md §2.4, §2.5). A policy is a
// value type that owns its data (set from the Params by configure()) and provides
//
//   static constexpr bool periodic_vertical   the vertical axis wraps (no walls, g = 0)
//   static void validate(const Params<Dim, R>&)   its own checks (throws InvalidParameter)
//   void configure(const Params<Dim, R>&)         takes what it needs (plate, height)
//   Plate plate() const          the lower wall's motion (Plate{} if none): checks, samples
//   double floor() const         lowest height of the poured lattice's bottom (md/pour.hpp)
//   double top() const           the upper wall's height (+inf: none): pour fills and the
//                                configuration checks bound the layer below it
//   double top_contact() const   the centre height at which the upper wall is touched (+inf:
//                                none); the cell search evaluates top_time only from there up
//   double top_time(z, v, g) const           time to the upper wall's contact (+inf: never)
//   double bottom_time(z, v, t, g, horizon) const  time to the lower wall's contact at the
//                                latest `horizon`, from absolute time t (+inf: not before)
//   WallOutcome collide_top(double& vz, t, law) const     the collision, at time t (it may
//   WallOutcome collide_bottom(double& vz, t, law) const  use its own law instead of `law`)
//   double potential(z, g) const   potential energy per unit mass at height z
//
// for the particle's vertical position z and velocity v. The simulator counts a top contact
// as a ceiling event and a bottom contact as a plate event (Counters, Diagnostics).

#include <concepts>

#include "shaken/core/plate.hpp"
#include "shaken/md/collide.hpp"
#include "shaken/md/params.hpp"
#include "shaken/md/restitution.hpp"

namespace shaken::md {

template <class W, int Dim, class R>
concept WallsPolicy = std::default_initializable<W> &&
    requires(W w, const W cw, const Params<Dim, R>& p, const R& law, double& vz, double x) {
      { W::periodic_vertical } -> std::convertible_to<bool>;
      W::validate(p);
      w.configure(p);
      { cw.plate() } -> std::convertible_to<Plate>;
      { cw.floor() } -> std::convertible_to<double>;
      { cw.top() } -> std::convertible_to<double>;
      { cw.top_contact() } -> std::convertible_to<double>;
      { cw.top_time(x, x, x) } -> std::convertible_to<double>;
      { cw.bottom_time(x, x, x, x, x) } -> std::convertible_to<double>;
      { cw.collide_top(vz, x, law) } -> std::same_as<WallOutcome>;
      { cw.collide_bottom(vz, x, law) } -> std::same_as<WallOutcome>;
      { cw.potential(x, x) } -> std::convertible_to<double>;
    };

}  // namespace shaken::md
