#pragma once
// shaken analysis: plain profiles from either method, lab-frame mapping, phase averages,
// z_max, power spectra, MD-vs-continuum distance, pattern analysis of horizontal fields.
#include "shaken/analysis/binning.hpp"
#include "shaken/analysis/compare.hpp"
#include "shaken/analysis/lab_frame.hpp"
#include "shaken/analysis/lateral.hpp"
#include "shaken/analysis/pattern.hpp"
#include "shaken/analysis/pattern_class.hpp"
#include "shaken/analysis/phase_average.hpp"
#include "shaken/analysis/profile.hpp"
#include "shaken/analysis/spectrum.hpp"
#include "shaken/analysis/zmax.hpp"
