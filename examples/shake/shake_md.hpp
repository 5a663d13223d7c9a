#pragma once
#include "options.hpp"
#include <nlohmann/json.hpp>
namespace shake {
/// One MD run in Dim dimensions (options already checked by run_md); defined in
/// shake_md<Dim>.cpp.
template <int Dim>
nlohmann::json run_md_dim(const MdOptions& o, bool show_progress);
}  // namespace shake
