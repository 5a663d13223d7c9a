#pragma once
// Small fixed-size vectors: stack storage, fully unrolled expressions.

#include <Eigen/Core>

#include "shaken/core/dim.hpp"

namespace shaken {

template <int Dim>
  requires SpatialDimension<Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// Unit vector along the vertical (last) axis.
template <int Dim>
  requires SpatialDimension<Dim>
inline Vec<Dim> up() {
  Vec<Dim> e = Vec<Dim>::Zero();
  e[Dim - 1] = 1.0;
  return e;
}

}  // namespace shaken
