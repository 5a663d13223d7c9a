// `shake md`: option checks and dispatch to the dimension's translation unit.
#include "shake_md.hpp"

#include "resume.hpp"
#include "runs.hpp"

namespace shake {

nlohmann::json run_md(const MdOptions& given, bool show_progress) {
  const MdOptions o = resolve_point_options(given, "md");
  shaken::require_range("dim", o.dim, 1, 3, shaken::Bounds::closed);
  if (o.restitution != "velocity" && o.restitution != "constant" && o.restitution != "elastic")
    throw shaken::InvalidParameter("restitution", o.restitution, "velocity, constant or elastic");
  if (o.queue != "calendar" && o.queue != "heap")
    throw shaken::InvalidParameter("queue", o.queue, "calendar or heap");
  shaken::require_positive("bin", o.bin);
  switch (o.dim) {
    case 1: return run_md_dim<1>(o, show_progress);
    case 2: return run_md_dim<2>(o, show_progress);
    default: return run_md_dim<3>(o, show_progress);
  }
}

}  // namespace shake
