#!/usr/bin/env bash
# The test command. Installs the missing Debian packages, then
#   1. builds the `test` preset (optimised, assertions on) at the fixed x86-64 level this CPU
#      runs (x86-64-v4 on an AVX-512 CPU, x86-64-v3 on an AVX2 one; glibc's own check) with
#      every warning an error except GCC's flow-sensitive ones, whose firing depends on the
#      instruction set (they are printed and counted, never fatal: the verdict is the same
#      on every CPU), and runs the unit suite (after stage 2 has started),
#   2. starts the long physics validation (ctest label `validation`) in the background at
#      the lowest CPU priority (nice 19), before the unit suite runs: it runs on the cycles
#      the other stages leave idle and cannot slow their timing-sensitive tests (stop-signal
#      deadlines),
#   3. builds the libFuzzer harnesses (clang) and runs a short fuzz smoke campaign
#      (fuzz_csv, fuzz_checkpoint, fuzz_state, fuzz_options, 5 s each; docs/robustness.md),
#   4. builds the `sanitize` preset (ASan + UBSan, -O1 -g1) and runs the unit suite under it,
#   5. waits for the validation of stage 2, prints its log and fails if it failed.
#   scripts/test.sh           all of it (what CI runs). Timings: docs/robustness.md,
#                             "The test command's time".
#   scripts/test.sh --quick   step 1's unit suite only (no header-alone check, no validation build)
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
  x86-64-v[34]) echo "shaken: the test build targets $level" ;;
  *) echo "shaken: this CPU runs neither x86-64-v3 nor x86-64-v4 code" >&2; exit 1 ;;
esac
# --quick builds what the unit suite runs: not the validation executables (which only stage 2
# runs) nor the compile-alone check of every header (step 1 of the full command); both are
# switched on again explicitly here, as the build tree keeps what a --quick run set.
if [ "$quick" = 1 ]; then full_only=OFF; else full_only=ON; fi
cmake --preset test -DSHAKEN_MARCH="$level" -DSHAKEN_FLOW_WARNINGS_FATAL=OFF \
  -DSHAKEN_BUILD_VALIDATION=$full_only -DSHAKEN_HEADER_CHECK=$full_only
blog=build/test/build.log
cmake --build --preset test 2>&1 | tee "$blog"
nflow=$(grep -c -E 'warning: .*\[-W(maybe-uninitialized|array-bounds|stringop-over(flow|read)|restrict|free-nonheap-object|dangling-pointer|use-after-free)' "$blog" || true)
echo "shaken: $nflow flow-sensitive warning(s) in the test build (not fatal; $blog)"
if [ "$quick" = 1 ]; then
  ctest --preset test
  lap "unit suite"
  exit 0
fi

# Stage 2 in the background, in the script's own process group (a kill of the group, as a
# CI timeout sends, reaches it too). Its ctest output goes to a log that is printed however
# the script ends: on success at the end, and if a foreground stage fails or the script is
# interrupted, with the validation stopped first and its exit status named, so that nothing
# it found is hidden.
vlog=build/test/validation.log
vpid=
kill_tree() {   # stop a process, then its descendants, then kill them all, leaves first
  kill -STOP "$1" 2>/dev/null || return 0
  local c
  for c in $(pgrep -P "$1"); do kill_tree "$c"; done
  kill -KILL "$1" 2>/dev/null || true
}
end_validation() {
  [ -n "$vpid" ] || return 0
  local rc=0
  if kill -0 "$vpid" 2>/dev/null; then
    kill_tree "$vpid"
    echo "shaken: the script is ending early; the background validation was stopped" >&2
  fi
  wait "$vpid" 2>/dev/null || rc=$?
  vpid=
  echo "shaken: validation log ($vlog; ctest exit status $rc):" >&2
  cat "$vlog" >&2 || true
}
trap end_validation EXIT
trap 'exit 130' INT TERM HUP
nice -n 19 ctest --preset validation > "$vlog" 2>&1 &
vpid=$!
echo "shaken: validation started in the background (nice 19), log $vlog"

ctest --preset test
lap "unit suite"
cmake --workflow --preset fuzz
lap "fuzz smoke run"
cmake --workflow --preset sanitize
lap "sanitizer suite"

vrc=0
wait "$vpid" || vrc=$?
vpid=
trap - EXIT
cat "$vlog"
lap "validation (run beside stages 1, 3 and 4)"
if [ "$vrc" != 0 ]; then
  echo "shaken: the validation failed (ctest exit status $vrc)" >&2
  exit "$vrc"
fi
elapsed=$(( $(date +%s) - t0 ))
if [ "$elapsed" -gt 1800 ]; then
  echo "shaken: warning: the test command took $elapsed s, over its 30-minute budget" \
       "(docs/robustness.md, section 8)" >&2
fi
