#pragma once
// Umbrella header: everything in shaken.
#include "shaken/core.hpp"
#include "shaken/version.hpp"
