#pragma once
// Helpers shared by the test suites.
#include <type_traits>

#include <doctest/doctest.h>

namespace shaken::test {
template <int D>
using Dim = std::integral_constant<int, D>;
}  // namespace shaken::test

TYPE_TO_STRING_AS("1D", shaken::test::Dim<1>);
TYPE_TO_STRING_AS("2D", shaken::test::Dim<2>);
TYPE_TO_STRING_AS("3D", shaken::test::Dim<3>);

/// The three dimensions, for TEST_CASE_TEMPLATE.
#define SHAKEN_ALL_DIMS shaken::test::Dim<1>, shaken::test::Dim<2>, shaken::test::Dim<3>
