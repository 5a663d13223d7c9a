#pragma once
// shaken core: dimension, vectors, plate motion, shaking parameters, layer geometry.
#include "shaken/core/dim.hpp"
#include "shaken/core/error.hpp"
#include "shaken/core/layer.hpp"
#include "shaken/core/plate.hpp"
#include "shaken/core/shaking.hpp"
#include "shaken/core/stall.hpp"
#include "shaken/core/vec.hpp"
