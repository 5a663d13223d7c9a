#pragma once
// A walls policy and a restitution law defined here, in the consumer, not in shaken: the
// library's simulator is composed with them through its documented concepts
// (shaken/md/walls/concept.hpp, shaken/md/restitution.hpp) without editing a library header.
//
// Lid: the oscillating plate below (as walls::PlateCeiling) and, instead of the ceiling at
// layer.height, a fixed lid at its own height (below layer.height, so the cells above it
// stay empty) with its own restitution law, whatever law the particles use. Both are
// template arguments (C++20 allows a double and a structural class value there), so the
// simulator's default-constructed policy needs no extra data.

#include <cmath>
#include <string>

#include <shaken/core/error.hpp>
#include <shaken/core/plate.hpp>
#include <shaken/md/collide.hpp>
#include <shaken/md/params.hpp>
#include <shaken/md/predict.hpp>

namespace consumer {

/// A restitution law of the consumer's own: ε = e for every impact speed.
struct FixedLaw {
  double e = 1.0;
  double operator()(double) const noexcept { return e; }
  double nominal() const noexcept { return e; }
  void validate() const {
    if (!(e >= 0.0 && e <= 1.0)) throw shaken::InvalidParameter("lid.e", e, "[0, 1]");
  }
};

/// Height: the lid's height; LidLaw: its restitution law (a value, e.g. FixedLaw{0.5}).
template <double Height, auto LidLaw>
class Lid {
 public:
  static constexpr bool periodic_vertical = false;
  static constexpr double radius = 0.5;
  static constexpr double height = Height;
  static constexpr auto law = LidLaw;

  template <int Dim, class R>
  static void validate(const shaken::md::Params<Dim, R>& p) {
    law.validate();
    const double need = 2.0 * p.plate.amplitude + 1.0;
    if (!(height > need && height <= p.layer.height))
      throw shaken::InvalidParameter("lid.height", height, "above the plate, at most layer.height");
  }
  template <int Dim, class R>
  void configure(const shaken::md::Params<Dim, R>& p) {
    plate_ = p.plate;
  }

  const shaken::Plate& plate() const noexcept { return plate_; }
  double floor() const noexcept { return 2.0 * plate_.amplitude; }
  double top() const noexcept { return height; }
  double top_contact() const noexcept { return height - radius; }
  double top_time(double z, double v, double g) const {
    return shaken::md::ceiling_time(z, v, g, height, radius);
  }
  double bottom_time(double z, double v, double t, double g, double horizon) const {
    return shaken::md::plate_time(z, v, t, plate_, g, radius, horizon).tau;
  }
  template <class Law>
  shaken::md::WallOutcome collide_top(double& vz, double, const Law&) const {
    return shaken::md::collide_wall(vz, 0.0, -1.0, law);  // the lid's own law
  }
  template <class Law>
  shaken::md::WallOutcome collide_bottom(double& vz, double t, const Law& particles) const {
    return shaken::md::collide_wall(vz, plate_.velocity(t), 1.0, particles);
  }
  double potential(double z, double g) const noexcept { return g * z; }

 private:
  shaken::Plate plate_{};
};

}  // namespace consumer
