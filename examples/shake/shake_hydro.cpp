// `shake hydro`: option checks and dispatch to the grid dimension's translation unit.
#include "shake_hydro.hpp"

#include "resume.hpp"
#include "runs.hpp"

namespace shake {

nlohmann::json run_hydro(const HydroOptions& given, bool show_progress) {
  const HydroOptions o = resolve_point_options(given, "hydro");
  shaken::require_range("grid-dim", o.grid_dim, 1, 3, shaken::Bounds::closed);
  if (o.scheme != "R" && o.scheme != "M") throw shaken::InvalidParameter("scheme", o.scheme, "R or M");
  if (o.pressure_factor != "two" && o.pressure_factor != "one_plus_e")
    throw shaken::InvalidParameter("pressure-factor", o.pressure_factor, "two or one_plus_e");
  if (o.transport != "reference" && o.transport != "enskog_full")
    throw shaken::InvalidParameter("transport", o.transport, "reference or enskog_full");
  shaken::require_positive("dz", o.dz);
  shaken::require_positive("dx", o.dx);
  shaken::require_positive("lab_dz", o.lab_dz);
  switch (o.grid_dim) {
    case 1: return run_hydro_dim<1>(o, show_progress);
    case 2: return run_hydro_dim<2>(o, show_progress);
    default: return run_hydro_dim<3>(o, show_progress);
  }
}

}  // namespace shake
