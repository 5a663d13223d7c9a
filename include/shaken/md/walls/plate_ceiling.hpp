#pragma once
// walls::PlateCeiling, the vertically shaken layer (physics.md §2.4): the oscillating plate
// at the bottom, a fixed ceiling at layer.height, gravity g. Satisfies WallsPolicy
// (walls/concept.hpp).

#include "shaken/core/error.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/md/collide.hpp"
#include "shaken/md/params.hpp"
#include "shaken/md/predict.hpp"

namespace shaken::md::walls {

class PlateCeiling {
 public:
  static constexpr bool periodic_vertical = false;
  static constexpr double radius = 0.5;

  /// The ceiling must clear the plate's highest position by a diameter.
  template <int Dim, class R>
  static void validate(const Params<Dim, R>& p) {
    const double need = 2.0 * p.plate.amplitude + 1.0;
    if (!(p.layer.height > need))
      throw InvalidParameter("height", p.layer.height,
                             "(" + InvalidParameter::format(need) + ", inf) (above the plate)");
  }
  template <int Dim, class R>
  void configure(const Params<Dim, R>& p) {
    plate_ = p.plate;
    height_ = p.layer.height;
  }

  const Plate& plate() const noexcept { return plate_; }
  double floor() const noexcept { return 2.0 * plate_.amplitude; }
  double top() const noexcept { return height_; }
  double top_contact() const noexcept { return height_ - radius; }
  double top_time(double z, double v, double g) const {
    return ceiling_time(z, v, g, height_, radius);
  }
  double bottom_time(double z, double v, double t, double g, double horizon) const {
    return plate_time(z, v, t, plate_, g, radius, horizon).tau;
  }
  template <class Law>
  WallOutcome collide_top(double& vz, double, const Law& law) const {
    return collide_wall(vz, 0.0, -1.0, law);
  }
  template <class Law>
  WallOutcome collide_bottom(double& vz, double t, const Law& law) const {
    return collide_wall(vz, plate_.velocity(t), 1.0, law);
  }
  double potential(double z, double g) const noexcept { return g * z; }

 private:
  Plate plate_{};
  double height_ = 0.0;
};

}  // namespace shaken::md::walls
