// Must-not-compile cases, one per SHAKEN_CASE_<name> macro (see CMakeLists.txt).
#include "shaken/core.hpp"

#if defined(SHAKEN_CASE_control)
// Valid code: proves the harness builds this file when nothing is wrong.
[[maybe_unused]] static shaken::Vec<3> v = shaken::up<3>();
[[maybe_unused]] static shaken::Layer<2> l{};
[[maybe_unused]] static constexpr int k = shaken::DimTraits<1>::vertical;
#elif defined(SHAKEN_CASE_dim0_vec)
[[maybe_unused]] static shaken::Vec<0> v;
#elif defined(SHAKEN_CASE_dim4_vec)
[[maybe_unused]] static shaken::Vec<4> v;
#elif defined(SHAKEN_CASE_dim0_traits)
[[maybe_unused]] static constexpr int k = shaken::DimTraits<0>::vertical;
#elif defined(SHAKEN_CASE_dim4_layer)
[[maybe_unused]] static shaken::Layer<4> l{};
#elif defined(SHAKEN_CASE_dim_negative_up)
[[maybe_unused]] static auto v = shaken::up<-1>();
#elif defined(SHAKEN_CASE_hydro_rods_model)
// physics.md 3.6: no continuum transport model for d = 1 rods.
#include "shaken/hydro/model.hpp"
[[maybe_unused]] static shaken::hydro::model::JenkinsRichman<1>::Params p;
#else
#error "no SHAKEN_CASE_<name> defined"
#endif
