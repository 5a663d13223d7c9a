#pragma once
#include "options.hpp"
#include <nlohmann/json.hpp>
namespace shake {
/// One continuum run on a GD-dimensional grid (options checked by run_hydro); defined in
/// shake_hydro<GD>.cpp, which hands `--stepper imex` to run_hydro_imex_dim.
template <int GD>
nlohmann::json run_hydro_dim(const HydroOptions& o, bool show_progress);
/// The same with scheme M's IMEX stepper; defined in shake_hydro_imex<GD>.cpp (the IMEX
/// engine is the largest instantiation: its own unit, compiled beside the explicit ones).
template <int GD>
nlohmann::json run_hydro_imex_dim(const HydroOptions& o, bool show_progress);
}  // namespace shake
