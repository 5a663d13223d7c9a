#!/usr/bin/env bash
# stop_within.sh [--fresh DIR] CODE SECONDS DELAY SIGNALS REGEX CMD...
# Starts CMD; after DELAY seconds sends it SIGNALS stop signals (0: none; 1: SIGTERM; 2:
# SIGTERM, then SIGINT 0.2 s later). Passes if CMD exits with status CODE within SECONDS
# seconds of the first signal (of its start when SIGNALS = 0) and its output matches the
# extended regular expression REGEX (empty: not checked). A run still alive at the limit is killed and fails.
set -u
if [ "$1" = "--fresh" ]; then rm -rf "$2"; shift 2; fi  # DIR: the run's folder, made anew
code=$1; limit=$2; delay=$3; signals=$4; regex=$5; shift 5
out=$(mktemp)
"$@" >"$out" 2>&1 &
pid=$!
start=$(date +%s.%N)
if [ "$signals" -gt 0 ]; then
  sleep "$delay"
  if ! kill -0 "$pid" 2>/dev/null; then
    cat "$out"; echo "stop_within.sh: the command ended before the signal" >&2; exit 1
  fi
  start=$(date +%s.%N)
  kill -TERM "$pid"
  if [ "$signals" -gt 1 ]; then sleep 0.2; kill -INT "$pid" 2>/dev/null; fi
fi
while kill -0 "$pid" 2>/dev/null; do
  now=$(date +%s.%N)
  if awk -v a="$start" -v b="$now" -v l="$limit" 'BEGIN { exit !(b - a > l) }'; then
    kill -KILL "$pid"; wait "$pid" 2>/dev/null
    cat "$out"; echo "stop_within.sh: still running ${limit} s after the start or the signal" >&2
    exit 1
  fi
  sleep 0.1
done
wait "$pid"; rc=$?
took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
cat "$out"
echo "stop_within.sh: exit status $rc after ${took} s"
if [ "$rc" -ne "$code" ]; then echo "stop_within.sh: expected status $code" >&2; exit 1; fi
if [ -n "$regex" ] && ! grep -Eq -- "$regex" "$out"; then
  echo "stop_within.sh: output does not match /$regex/" >&2; exit 1
fi
rm -f "$out"
exit 0
