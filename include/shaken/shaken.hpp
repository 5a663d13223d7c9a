#pragma once
// Umbrella header: everything public in shaken (core, the two engines, analysis, io).
#include "shaken/analysis.hpp"
#include "shaken/core.hpp"
#include "shaken/hydro.hpp"
#include "shaken/io/atomic_file.hpp"
#include "shaken/io/checkpoint.hpp"
#include "shaken/io/csv.hpp"
#include "shaken/md.hpp"
#include "shaken/version.hpp"
