#!/usr/bin/env bash
# The test command. Installs the missing Debian packages, then
#   1. builds the `test` preset (optimised, assertions on) and runs the unit suite,
#   2. runs the long physics validation (ctest label `validation`),
#   3. builds the libFuzzer harnesses (clang) and runs a short fuzz smoke campaign
#      (fuzz_csv, fuzz_checkpoint, fuzz_options, 5 s each; campaigns: docs/robustness.md),
#   4. builds the `sanitize` preset (ASan + UBSan, -O2) and runs the unit suite under it.
#   scripts/test.sh           all four (what CI runs). On the 2-core Zen 3 machine, clean
#                             clone at e784b92 (2026-12-17, `CI=true bash .ci/run`): 3269 s,
#                             step 1 418 s, step 2 1865 s, step 3 67 s, step 4 919 s (at
#                             0cd9bcf 3120 s; at c514630 3388 s; at
#                             1fa9301: 3582 s, step 2 2242 s with its continuum long runs,
#                             150 and 130 cycles, 1912 and 1061 s; step 4 807 s since the
#                             sanitize preset dropped ASan's use-after-scope poisoning, 2864 s
#                             before). The AVX-512 machine took 3202 s (2026-12-16) before
#                             these changes.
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
