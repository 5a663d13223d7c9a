#pragma once
// Time-stepping policies (one per header in step/, concept in step/concept.hpp). Scheme R
// is driven by AdaptiveEuler (forward Euler with the adaptive step of physics.md §4.3);
// scheme M by the Shu–Osher strong-stability-preserving Runge–Kutta schemes of order 1-3
// with a stable step from the advective (sound speed), diffusive and cooling limits, or by
// the IMEX pairs (step/imex.hpp, step/ars222.hpp: physics.md §4.10), which treat its
// vertical viscous and heat fluxes implicitly.

#include "shaken/hydro/step/adaptive_euler.hpp"
#include "shaken/hydro/step/ars222.hpp"
#include "shaken/hydro/step/concept.hpp"
#include "shaken/hydro/step/imex.hpp"
#include "shaken/hydro/step/ssp_rk1.hpp"
#include "shaken/hydro/step/ssp_rk2.hpp"
#include "shaken/hydro/step/ssp_rk3.hpp"
