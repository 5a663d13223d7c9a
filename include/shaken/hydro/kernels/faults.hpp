#pragma once
// Fault and safeguard bookkeeping shared by schemes R and M: the first-hit record of a
// Diagnostics Event and the scan for a non-finite value.

#include <cmath>
#include <cstddef>

#include "shaken/hydro/grid.hpp"

namespace shaken::hydro::kernels {

/// Notes that a safeguard acted (at time t, first cell `cell`): the time and cell of the
/// first occasion are kept; the count is the caller's (steps or cells).
inline void note_first(Event& e, double t, std::size_t cell) noexcept {
  if (e.count == 0) {
    e.first_time = t;
    e.first_cell = cell;
  }
}

/// The first non-finite value of the fields, in field order then index order.
struct NonFinite {
  bool found = false;
  int field = -1;
  std::size_t cell = 0;
};
template <std::size_t NF>
inline NonFinite first_non_finite(const std::array<Array, NF>& fields, std::size_t N) noexcept {
  for (std::size_t f = 0; f < NF; ++f)
    for (std::size_t i = 0; i < N; ++i)
      if (!std::isfinite(fields[f][i])) return {true, static_cast<int>(f), i};
  return {};
}

/// Records a non-finite value in the diagnostics (Diagnostics::non_finite).
inline void record_non_finite(Diagnostics& d, const NonFinite& nf, double t) noexcept {
  ++d.non_finite.count;
  d.non_finite.first_time = t;
  d.non_finite.first_cell = nf.cell;
  d.non_finite_field = nf.field;
}

}  // namespace shaken::hydro::kernels
