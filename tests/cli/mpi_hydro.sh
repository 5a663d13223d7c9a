#!/bin/sh
# mpi_hydro.sh SHAKE WORK: `mpirun -np K shake hydro --grid-dim 3` (the grid's columns
# divided over the ranks: hydro/partition.hpp, shaken/mpi/exchange.hpp) against the same run
# as one process:
#   (1) -np 2 and 4 (oversubscribed) write the same files, byte for byte (the profiles,
#       z_max, the spectrum, the horizontal r.m.s. series, the HDF5 field snapshots and
#       their index; manifests without wall times and the rank count), as one process;
#   (2) SIGTERM to the ranks of -np 2 at the first checkpoint: exit 130, rank 0 says how to
#       continue, and the run resumed on 3 ranks is bit-identical to the uninterrupted one;
#   (3) a rank killed outright (SIGKILL) ends the job with a message, and the resume as one
#       process is bit-identical;
#   (4) refused before anything is written, exit 2 with one message: scheme M, and a grid
#       too narrow for the ranks.
# Open MPI refuses to run as root unless told it may; CI runs as root, so the script says so
# the documented way (OMPI_ALLOW_RUN_AS_ROOT and its confirmation).
set -u
shake=$1; work=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi="mpirun --oversubscribe --bind-to none"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "$1"; exit 1; }
# wait_for_file PID GLOB: until a file matches GLOB (60 s at most)
wait_for_file() {
  i=0
  while [ -z "$(ls $2 2>/dev/null)" ]; do
    i=$((i + 1)); [ $i -gt 6000 ] && { kill -9 "$1"; fail "no $2 appeared"; }
    sleep 0.01
  done
}
# same_run A B: the same files in both folders, equal; manifests without wall times and ranks
same_run() {
  (cd "$1" && find . -type f | sort) > "$work/files.a"
  (cd "$2" && find . -type f | sort) > "$work/files.b"
  cmp -s "$work/files.a" "$work/files.b" || { diff "$work/files.a" "$work/files.b"; return 1; }
  while read -r f; do
    case "$f" in
      ./manifest.json)
        python3 - "$1/$f" "$2/$f" <<'EOF' || { echo "$f differs"; return 1; }
import json, sys
def load(p):
    m = json.load(open(p))
    for k in [k for k in m if "wall" in k or k == "ranks"]:
        del m[k]
    return m
sys.exit(0 if load(sys.argv[1]) == load(sys.argv[2]) else 1)
EOF
        ;;
      *) cmp "$1/$f" "$2/$f" || return 1 ;;
    esac
  done < "$work/files.a"
}

# 6 x 4 columns of 41 points: blocks of 3 x 4 on 2 ranks, 3 x 2 on 4, 2 x 4 on 3
grid="--grid-dim 3 --Lx 12 --Ly 8 --dx 2 --Lz 20 --dz 0.5 --S 8 --Gamma 5.68"
run="hydro $grid --transient 1 --cycles 1 --fields-every 4"
"$shake" $run --out "$work/one" >"$work/one.log" 2>&1 || { cat "$work/one.log"; fail "one-process run failed"; }
[ -s "$work/one/fields.xmf" ] || fail "the one-process run wrote no field snapshots"
for k in 2 4; do
  $mpi -np $k "$shake" $run --out "$work/np$k" >"$work/np$k.log" 2>&1 ||
    { cat "$work/np$k.log"; fail "mpirun -np $k shake hydro failed"; }
  same_run "$work/one" "$work/np$k" || { cat "$work/np$k.log"; fail "-np $k differs from one process"; }
done
python3 -c "import json,sys; sys.exit(0 if json.load(open('$work/np4/manifest.json'))['ranks'] == 4 else 1)" ||
  fail "the manifest of -np 4 does not say 4 ranks"
[ "$(grep -c 'shake hydro: ' "$work/np2.log")" = 1 ] || { cat "$work/np2.log"; fail "-np 2: not one report"; }

# a run of a few seconds, so that a stop at the first checkpoint finds it mid-way
long="hydro $grid --transient 3 --cycles 2 --checkpoint-seconds 0"
"$shake" $long --out "$work/ref" >"$work/ref.log" 2>&1 || { cat "$work/ref.log"; fail "reference failed"; }

# (2) SIGTERM to the ranks, the resume on 3 ranks
$mpi -np 2 "$shake" $long --out "$work/term" >"$work/term.log" 2>&1 &
pid=$!
wait_for_file $pid "$work/term/checkpoint.bin"
pkill -TERM -P $pid -f "shake hydro"
wait $pid; rc=$?
cat "$work/term.log"
[ $rc -eq 130 ] || fail "a run whose ranks were stopped exited with $rc, expected 130"
[ "$(grep -c "continue with --resume $work/term" "$work/term.log")" = 1 ] || fail "rank 0 did not say how to continue, once"
$mpi -np 3 "$shake" hydro --resume "$work/term" >"$work/term2.log" 2>&1 ||
  { cat "$work/term2.log"; fail "resume on 3 ranks failed"; }
same_run "$work/ref" "$work/term" || fail "stopped on 2 ranks and resumed on 3: differs"

# (3) one rank killed outright
$mpi -np 2 "$shake" $long --out "$work/kill" >"$work/kill.log" 2>&1 &
pid=$!
wait_for_file $pid "$work/kill/checkpoint.bin"
victim=$(pgrep -P $pid -f "shake hydro" | tail -1)
[ -n "$victim" ] || { kill -9 $pid; fail "no rank process found"; }
kill -KILL "$victim"
i=0
while kill -0 $pid 2>/dev/null; do   # the job must end by itself, within seconds
  i=$((i + 1)); [ $i -gt 3000 ] && { kill -9 $pid; fail "mpirun still running 30 s after a rank was killed"; }
  sleep 0.01
done
wait $pid; rc=$?
cat "$work/kill.log"
[ $rc -ne 0 ] || fail "a job with a killed rank exited with 0"
grep -q -i "signal 9\|killed" "$work/kill.log" || fail "no message names the killed rank"
"$shake" hydro --resume "$work/kill" >"$work/kill2.log" 2>&1 || { cat "$work/kill2.log"; fail "resume after the kill failed"; }
same_run "$work/ref" "$work/kill" || fail "killed and resumed: differs"

# (4) refusals, before anything is written
refused() {  # refused NAME MESSAGE ARGS...: exit 2, the message once, no folder
  name=$1; msg=$2; shift 2
  $mpi "$@" --out "$work/$name" >"$work/$name.log" 2>&1; rc=$?
  [ $rc -eq 2 ] && [ "$(grep -c "$msg" "$work/$name.log")" = 1 ] || { cat "$work/$name.log"; fail "$name: exit $rc"; }
  [ -z "$(ls -A "$work/$name" 2>/dev/null)" ] || fail "$name: files written: $(ls "$work/$name")"
}
refused schemeM "mpirun -np = 2: allowed 1 for shake hydro --scheme M" -np 2 "$shake" $run --scheme M
refused narrow "mpirun -np = 2: allowed a process grid whose blocks are at least 2 columns wide" \
  -np 2 "$shake" hydro --grid-dim 3 --Lx 6 --Ly 6 --dx 2 --Lz 20 --dz 0.5 --S 8 --Gamma 5.68 --cycles 1
echo "mpi hydro: same bytes at -np 2 and 4; stop on 2, resume on 3; kill and resume bit-identical; refusals"
