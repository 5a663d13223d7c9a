#!/usr/bin/env bash
# The test command. Installs the missing Debian packages, then
#   1. builds the `test` preset (optimised, assertions on) and runs the unit suite,
#   2. runs the long physics validation (ctest label `validation`),
#   3. builds the libFuzzer harnesses (clang) and runs a short fuzz smoke campaign
#      (fuzz_csv, fuzz_checkpoint, fuzz_options, 5 s each; campaigns: docs/robustness.md),
#   4. builds the `sanitize` preset (ASan + UBSan, -O2) and runs the unit suite under it.
#   scripts/test.sh           all four (what CI runs; about 50-55 minutes on 2 cores, 3202 s
#                             on 2026-12-16 19:10-20:04: step 1 5 min, step 2 20 min (its
#                             two 250-cycle continuum runs 18.5 and 12 min), step 3 1 min,
#                             step 4 27.5 min)
#   scripts/test.sh --quick   step 1 only
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
shaken_install_missing "${shaken_packages_build[@]}" "${shaken_packages_plot[@]}"
quick=0
[ "${1:-}" = "--quick" ] && quick=1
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
  cmake --workflow --preset sanitize
  lap "sanitizer suite"
fi
