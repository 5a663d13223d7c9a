// Must-not-compile cases of the hydro policies (tests/hydro/CMakeLists.txt): each
// HYDRO_CASE_* names a policy that does not satisfy its concept and must be refused by
// the constraint; HYDRO_CASE_control is the same file with valid policies and must build.
#include "shaken/hydro.hpp"

using namespace shaken::hydro;

#if defined(HYDRO_CASE_flux_not_a_flux)
using S = scheme::MusclWith<limiter::Minmod, limiter::Minmod>;  // a limiter is no flux
#elif defined(HYDRO_CASE_limiter_not_a_limiter)
struct NoSlope {};
using S = scheme::MusclWith<flux::Hll, NoSlope>;
#elif defined(HYDRO_CASE_stepper_bad_table)
struct ShortTable {
  static constexpr int stages = 3;
  static constexpr std::array<step::Stage, 2> table{{{0.0, 0.0, 0.5}, {1.0, 0.5, 0.5}}};
};
using S = scheme::Muscl;
template class muscl::MusclEngine<1, model::Spheres, ShortTable>;
#else  // control
using S = scheme::MusclWith<flux::Rusanov, limiter::VanLeer>;
template class muscl::MusclEngine<1, model::Spheres, step::SspRk3>;
#endif

S::Engine<1, model::Spheres, step::SspRk2>* engine_pointer = nullptr;
