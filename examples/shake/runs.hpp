#pragma once
// Entry points of the `shake` subcommands (one translation unit each).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "options.hpp"

namespace shake {

/// Runs one MD point and writes its folder; returns the manifest.
nlohmann::json run_md(const MdOptions& o, bool show_progress = true);
/// Runs one continuum point and writes its folder; returns the manifest.
nlohmann::json run_hydro(const HydroOptions& o, bool show_progress = true);

struct SweepOptions {
  HydroOptions point;             ///< everything but Γ
  std::vector<double> gammas;     ///< the Γ values
  int jobs = 2;                   ///< points run at once
};
/// Runs the points of a sweep, `jobs` at a time; returns their manifests.
std::vector<nlohmann::json> run_sweep(const SweepOptions& o);

struct ReproduceOptions {
  std::string out = "out/reproduce";
  bool quick = true;
  int jobs = 2;
  std::uint64_t seed = 1;
  bool md = true, hydro = true, sweeps = true, figures = true;
  bool analyse_only = false;  ///< no runs: tables, claims and figures from existing folders
};
int run_reproduce(const ReproduceOptions& o);

/// "S8_G56.5"
std::string case_name(double S, double Gamma);

}  // namespace shake
