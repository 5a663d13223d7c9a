// Compile-time checks of the dimension traits: this file is built with the suite, so a
// failing static_assert fails the build.
#include <type_traits>

#include "shaken/core.hpp"

namespace {
using namespace shaken;

static_assert(SpatialDimension<1> && SpatialDimension<2> && SpatialDimension<3>);
static_assert(!SpatialDimension<0> && !SpatialDimension<4> && !SpatialDimension<-1>);

static_assert(DimTraits<1>::vertical == 0 && DimTraits<2>::vertical == 1 &&
              DimTraits<3>::vertical == 2);
static_assert(DimTraits<1>::n_horizontal == 0 && DimTraits<3>::n_horizontal == 2);
static_assert(DimTraits<1>::particle_volume() == 1.0);
static_assert(DimTraits<2>::particle_volume(2.0) == std::numbers::pi);
static_assert(DimTraits<3>::particle_volume(1.0) == std::numbers::pi / 6.0);
static_assert(DimTraits<3>::nu_max == 0.65 && DimTraits<2>::nu_max == 0.82 &&
              DimTraits<1>::nu_max == 1.0);

static_assert(Vec<1>::RowsAtCompileTime == 1 && Vec<3>::RowsAtCompileTime == 3);
static_assert(std::is_same_v<Vec<2>::Scalar, double>);
static_assert(sizeof(Vec<3>) == 3 * sizeof(double), "no heap, no padding");
static_assert(std::tuple_size_v<decltype(Layer<1>{}.box)> == 0);
static_assert(std::tuple_size_v<decltype(Layer<3>{}.box)> == 2);

// A constrained template is not viable for a bad dimension (SFINAE-friendly concept).
template <int D>
concept HasVec = requires { typename Vec<D>; };
static_assert(HasVec<3> && !HasVec<4> && !HasVec<0>);
}  // namespace
