// `shake md`: option checks and dispatch to the dimension's translation unit.
#include "shake_md.hpp"

#include "resume.hpp"
#include "runs.hpp"

namespace shake {

nlohmann::json run_md(const MdOptions& given, bool show_progress) {
  const MdOptions o = resolve_md_options(given);  // resume.hpp
  switch (o.dim) {
    case 1: return run_md_dim<1>(o, show_progress);
    case 2: return run_md_dim<2>(o, show_progress);
    default: return run_md_dim<3>(o, show_progress);
  }
}

}  // namespace shake
