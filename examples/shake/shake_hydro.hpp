#pragma once
#include "options.hpp"
#include <nlohmann/json.hpp>
namespace shake {
/// One continuum run on a GD-dimensional grid (options checked by run_hydro); defined in
/// shake_hydro<GD>.cpp.
template <int GD>
nlohmann::json run_hydro_dim(const HydroOptions& o, bool show_progress);
}  // namespace shake
