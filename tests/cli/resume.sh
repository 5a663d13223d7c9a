#!/bin/sh
# resume.sh SHAKE SIGNAL WORKDIR ARGS...: a run killed by SIGNAL mid-way and resumed with
# --resume must produce result tables bit-identical to an uninterrupted run, and the same
# manifest but for the wall time.
set -u
shake=$1; sig=$2; work=$3; shift 3
. "$(dirname "$0")/signal_at_checkpoint.sh"
rm -rf "$work"; mkdir -p "$work"
"$shake" "$@" --out "$work/ref" >"$work/ref.log" 2>&1 || { cat "$work/ref.log"; exit 1; }
"$shake" "$@" --checkpoint-seconds 0 --out "$work/cut" >"$work/cut.log" 2>&1 &
pid=$!
# Kill once the first checkpoint exists (the run is then mid-way).
signal_at_checkpoint $pid "$sig" "$work/cut/checkpoint.bin"
cat "$work/cut.log"
if [ -f "$work/cut/manifest.json" ]; then echo "the run finished before the signal arrived"; exit 1; fi
[ "$rc" -eq 130 ] || { echo "interrupted run exited with $rc, expected 130"; exit 1; }
"$shake" "$1" --resume "$work/cut" || exit 1
for f in profile_mean profile_phase zmax spectrum; do
  cmp "$work/ref/$f.csv" "$work/cut/$f.csv" || { echo "$f.csv differs after resume"; exit 1; }
done
if [ -f "$work/ref/horizontal_rms.csv" ]; then  # 2-D/3-D continuum runs
  cmp "$work/ref/horizontal_rms.csv" "$work/cut/horizontal_rms.csv" ||
    { echo "horizontal_rms.csv differs after resume"; exit 1; }
  [ "$(wc -l < "$work/ref/horizontal_rms.csv")" -gt 1 ] || { echo "horizontal_rms.csv is empty"; exit 1; }
fi
if [ -f "$work/ref/lateral_modes.csv" ]; then  # 2-D/3-D MD runs
  cmp "$work/ref/lateral_modes.csv" "$work/cut/lateral_modes.csv" ||
    { echo "lateral_modes.csv differs after resume"; exit 1; }
  [ "$(wc -l < "$work/ref/lateral_modes.csv")" -gt 1 ] || { echo "lateral_modes.csv is empty"; exit 1; }
fi
[ ! -f "$work/cut/checkpoint.bin" ] || { echo "checkpoint left behind after completion"; exit 1; }
# the manifests are equal but for the wall time (issue 26, item 3)
python3 - "$work/ref/manifest.json" "$work/cut/manifest.json" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for m in (a, b):
    m.pop("wall_time_s")
diff = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
if diff:
    for k in diff:
        print("manifest.json differs after resume in", k, ":", a.get(k), "vs", b.get(k))
    sys.exit(1)
PY
echo "resume: bit-identical tables after $sig"
