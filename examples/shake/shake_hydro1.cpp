// `shake hydro --grid-dim 1`.
#include "shake_hydro.hpp"
#include "shake_hydro_impl.hpp"

namespace shake {

template <>
nlohmann::json run_hydro_dim<1>(const HydroOptions& o, bool show_progress) {
  namespace hy = shaken::hydro;
  if (o.scheme == "M") return run_hydro_impl<1, hy::scheme::Muscl, hy::step::SspRk2>(o, show_progress);
  return run_hydro_impl<1, hy::scheme::Reference, hy::step::AdaptiveEuler>(o, show_progress);
}

}  // namespace shake
