#!/usr/bin/env bash
# The main job: installs missing packages, builds the examples (workflow preset `demo`)
# and runs them.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
shaken_install_missing "${shaken_packages_build[@]}" "${shaken_packages_plot[@]}"
cmake --workflow --preset demo
