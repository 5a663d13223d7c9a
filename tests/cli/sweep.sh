#!/bin/sh
# sweep.sh SHAKE WORK: (1) folder names are exact: Gamma = 5.68 and 5.680001 (alike in %g)
# get a folder each, with that Gamma in its manifest; (2) a sweep stopped by SIGTERM and
# continued with `sweep --resume DIR` finishes every point in its own folder, with result
# tables bit-identical to those of an uninterrupted sweep.
set -u
shake=$1; work=$2
. "$(dirname "$0")/signal_at_checkpoint.sh"
rm -rf "$work"; mkdir -p "$work"
small="--S 8 --Lz 20 --dz 0.25"
"$shake" sweep $small --Gammas 5.68 5.680001 --transient 1 --cycles 1 --out "$work/names" \
  >"$work/names.log" 2>&1 || { cat "$work/names.log"; echo "sweep failed"; exit 1; }
for g in 5.68 5.680001; do
  grep -q "\"Gamma\": $g,\$" "$work/names/G$g/manifest.json" ||
    { ls -R "$work/names"; echo "no manifest with Gamma = $g in G$g"; exit 1; }
done
args="sweep $small --Gammas 5 6 --transient 30 --cycles 10 --jobs 1"
"$shake" $args --out "$work/ref" >"$work/ref.log" 2>&1 || { cat "$work/ref.log"; exit 1; }
"$shake" $args --checkpoint-seconds 0 --out "$work/cut" >"$work/cut.log" 2>&1 &
pid=$!
signal_at_checkpoint $pid TERM "$work/cut/G*/checkpoint.bin"
cat "$work/cut.log"
[ $rc -eq 130 ] || { echo "stopped sweep exited with $rc, expected 130"; exit 1; }
"$shake" sweep --resume "$work/cut" || { echo "sweep --resume failed"; exit 1; }
for g in 5 6; do
  for f in profile_mean profile_phase zmax spectrum; do
    cmp "$work/ref/G$g/$f.csv" "$work/cut/G$g/$f.csv" || { echo "G$g/$f.csv differs"; exit 1; }
  done
  grep -q "\"Gamma\": $g.0,\$" "$work/cut/G$g/manifest.json" || { echo "G$g: wrong Gamma"; exit 1; }
  [ ! -f "$work/cut/G$g/checkpoint.bin" ] || { echo "G$g: checkpoint left behind"; exit 1; }
done
echo "sweep: exact names, resumed bit-identical"
