// `shake md --dim 3`.
#include "shake_md.hpp"
#include "shake_md_impl.hpp"

namespace shake {

template <>
nlohmann::json run_md_dim<3>(const MdOptions& o, bool show_progress) {
  namespace md = shaken::md;
  if (o.restitution == "elastic")
    return run_md_impl<3, md::restitution::Elastic, md::queue::Calendar>(o, {}, show_progress);
  if (o.restitution == "constant")
    return run_md_impl<3, md::restitution::Constant, md::queue::Calendar>(o, {o.e, o.collapse_speed}, show_progress);
  const md::restitution::VelocityDependent law{o.e, 1.0};
  if (o.queue == "heap")
    return run_md_impl<3, md::restitution::VelocityDependent, md::queue::BinaryHeap>(o, law, show_progress);
  return run_md_impl<3, md::restitution::VelocityDependent, md::queue::Calendar>(o, law, show_progress);
}

}  // namespace shake
