#!/usr/bin/env bash
# The test command: installs missing packages, builds the test preset and runs the unit
# suite, then the long physics validation (ctest label `validation`).
#   scripts/test.sh           everything (what CI runs)
#   scripts/test.sh --quick   unit suite only
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
shaken_install_missing "${shaken_packages_build[@]}" "${shaken_packages_plot[@]}"

start=$(date +%s)
cmake --workflow --preset test
if [ "${1:-}" != "--quick" ]; then
  ctest --preset validation
fi
echo "shaken: tests finished in $(( $(date +%s) - start )) s"
