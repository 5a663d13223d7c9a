// `shake hydro`: option checks and dispatch to the grid dimension's translation unit.
#include "shake_hydro.hpp"

#include "resume.hpp"
#include "runs.hpp"

namespace shake {

nlohmann::json run_hydro(const HydroOptions& given, bool show_progress) {
  const HydroOptions o = resolve_hydro_options(given);  // resume.hpp
  switch (o.grid_dim) {
    case 1: return run_hydro_dim<1>(o, show_progress);
    case 2: return run_hydro_dim<2>(o, show_progress);
    default: return run_hydro_dim<3>(o, show_progress);
  }
}

}  // namespace shake
