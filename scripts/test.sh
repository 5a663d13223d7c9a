#!/usr/bin/env bash
# The test command. Installs the missing Debian packages, then
#   1. builds the `test` preset (optimised, assertions on) and runs the unit suite,
#   2. runs the long physics validation (ctest label `validation`),
#   3. builds the libFuzzer harnesses (clang) and runs a short fuzz smoke campaign.
#   scripts/test.sh              steps 1-3 (what CI runs)
#   scripts/test.sh --quick      step 1 only
#   scripts/test.sh --sanitize   steps 1-3, then the unit suite under ASan + UBSan
#                                (preset `sanitize`; about 30 minutes more on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
shaken_install_missing "${shaken_packages_build[@]}" "${shaken_packages_plot[@]}"
quick=0
sanitize=0
[ "${1:-}" = "--quick" ] && quick=1
[ "${1:-}" = "--sanitize" ] && sanitize=1
[ "$quick" = 1 ] || shaken_install_missing clang

t0=$(date +%s)
lap() { echo "shaken: $1 finished after $(( $(date +%s) - t0 )) s"; }
cmake --workflow --preset test
lap "unit suite"
if [ "$quick" = 0 ]; then
  ctest --preset validation
  lap "validation"
  cmake --workflow --preset fuzz
  lap "fuzz smoke run"
fi
if [ "$sanitize" = 1 ]; then
  cmake --workflow --preset sanitize
  lap "sanitizer suite"
fi
