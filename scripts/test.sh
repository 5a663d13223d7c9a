#!/usr/bin/env bash
# The test command. Installs the missing Debian packages, then
#   1. builds the `test` preset (optimised, assertions on) at the fixed x86-64 level this CPU
#      runs (x86-64-v4 on an AVX-512 CPU, x86-64-v3 on an AVX2 one; glibc's own check) with
#      every warning an error, and runs the unit suite,
#   2. runs the long physics validation (ctest label `validation`),
#   3. compiles the same tree at the other fixed level (preset strict-avx2 or strict-avx512,
#      compile only: nothing built is run, since this CPU may not run that level), so that both levels are built warning-strict on every CPU and the
#      verdict does not depend on the CPU the command meets (docs/robustness.md),
#   4. builds the libFuzzer harnesses (clang) and runs a short fuzz smoke campaign
#      (fuzz_csv, fuzz_checkpoint, fuzz_state, fuzz_options, 5 s each; docs/robustness.md),
#   5. builds the `sanitize` preset (ASan + UBSan, -O2) and runs the unit suite under it.
#   scripts/test.sh           all five (what CI runs). Timings: docs/robustness.md,
#                             "The test command's time".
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
# The highest fixed level this CPU runs, as the dynamic loader reports it.
# (awk reads to the end: an early exit could kill the loader with SIGPIPE under pipefail)
level=$(/lib64/ld-linux-x86-64.so.2 --help 2>/dev/null |
        awk '/^ *x86-64-v[34] \(supported/ && !found {print $1; found = 1}')
case "$level" in
  x86-64-v4) other=strict-avx2 ;;
  x86-64-v3) other=strict-avx512 ;;
  *) echo "shaken: this CPU runs neither x86-64-v3 nor x86-64-v4 code" >&2; exit 1 ;;
esac
echo "shaken: the test build targets $level; $other is compiled only"
cmake --preset test -DSHAKEN_MARCH="$level" -DSHAKEN_FLOW_WARNINGS_FATAL=ON
cmake --build --preset test
ctest --preset test
lap "unit suite"
if [ "$quick" = 0 ]; then
  ctest --preset validation
  lap "validation"
  cmake --preset "$other"
  cmake --build --preset "$other"
  lap "compile-only build $other"
  cmake --workflow --preset fuzz
  lap "fuzz smoke run"
  cmake --workflow --preset sanitize
  lap "sanitizer suite"
fi
