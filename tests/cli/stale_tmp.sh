#!/bin/sh
# stale_tmp.sh SHAKE WORK: temporaries "<file>.tmp.<pid>" left by a writer that was killed
# between writing and renaming them (here made by hand with the pid of a finished process,
# besides a real checkpoint of a stopped run) are removed when the run is resumed; the
# temporary of a live process is left alone.
set -u
shake=$1; work=$2
. "$(dirname "$0")/signal_at_checkpoint.sh"
rm -rf "$work"; mkdir -p "$work"
"$shake" hydro --S 8 --Gamma 5 --Lz 20 --dz 0.25 --transient 20 --cycles 10 --checkpoint-seconds 0 \
  --out "$work/a" >"$work/a.log" 2>&1 &
pid=$!
signal_at_checkpoint $pid TERM "$work/a/checkpoint.bin"
[ $rc -eq 130 ] || { cat "$work/a.log"; echo "stopped run exited with $rc, expected 130"; exit 1; }
sh -c 'exit 0' & dead=$!; wait $dead   # a pid whose process has ended
kill -0 $dead 2>/dev/null && { echo "pid $dead was reused at once; rerun the test"; exit 1; }
for f in checkpoint.bin manifest.json profile_mean.csv; do echo partial > "$work/a/$f.tmp.$dead"; done
echo live > "$work/a/checkpoint.bin.tmp.$$"
"$shake" hydro --resume "$work/a" >"$work/b.log" 2>&1 || { cat "$work/b.log"; echo "resume failed"; exit 1; }
ls -a "$work/a"
left=$(ls "$work/a" | grep "\.tmp\.$dead\$")
[ -z "$left" ] || { echo "stale temporaries left: $left"; exit 1; }
[ -f "$work/a/checkpoint.bin.tmp.$$" ] || { echo "the live process's temporary was removed"; exit 1; }
[ -f "$work/a/manifest.json" ] || { echo "no manifest"; exit 1; }
echo "stale temporaries: removed"
