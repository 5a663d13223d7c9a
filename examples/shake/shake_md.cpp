// `shake md`: option checks and dispatch to the dimension's translation unit.
#include "shake_md.hpp"

#include "resume.hpp"
#include "runs.hpp"

namespace shake {

nlohmann::json run_md(const MdOptions& given, bool show_progress) {
  MdOptions o = given;
  if (!given.resume.empty()) {  // the options the killed run started with
    o = read_run_options<MdOptions>(given.resume, "md");
    o.resume = o.out = given.resume;
    o.checkpoint_seconds = given.checkpoint_seconds;
  }
  o.shaking();
  o.protocol = protocol_of(o);
  o.quick = false;  // resolved: run.json records the protocol actually run
  o.protocol.validate();
  shaken::require_range("e", o.e, 0.0, 1.0, shaken::Bounds::open_closed);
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
