#!/bin/sh
# mpi_hydro.sh SHAKE WORK: `mpirun -np K shake hydro --grid-dim 3` (the grid's columns
# divided over the ranks: hydro/partition.hpp, shaken/mpi/exchange.hpp) against the same run
# as one process:
#   (1) -np 2 and 4 (oversubscribed) write the same files, byte for byte (the profiles,
#       z_max, the spectrum, the horizontal r.m.s. series, the HDF5 field snapshots and
#       their index; manifests without wall times and the rank count), as one process;
#   (1') the same for scheme M: its explicit stepper on 2 ranks, its IMEX stepper on 3;
#   (2) SIGTERM to the ranks of -np 2 at the first checkpoint: exit 130, rank 0 says how to
#       continue, and the run resumed on 3 ranks is bit-identical to the uninterrupted one;
#   (3) a rank killed outright (SIGKILL) ends the job with a message, and the resume as one
#       process is bit-identical;
#   (4) refused before anything is written, exit 2 with one message: a grid too narrow for
#       the ranks.
# (mpi_job.sh: running as root, the helpers.)
set -u
shake=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
. "$(dirname "$0")/mpi_job.sh"

# 6 x 4 columns of 41 points: blocks of 3 x 4 on 2 ranks, 3 x 2 on 4, 2 x 4 on 3; Γ = 28.3
# takes 925 steps per cycle (5.68: 2840), each with about fifteen exchanges, which beside
# the test command's background validation cost milliseconds on 3 or 4 ranks
grid="--grid-dim 3 --Lx 12 --Ly 8 --dx 2 --Lz 20 --dz 0.5 --S 8 --Gamma 28.3"
run="hydro $grid --transient 0 --cycles 1 --fields-every 4"
"$shake" $run --out "$work/one" >"$work/one.log" 2>&1 || { cat "$work/one.log"; fail "one-process run failed"; }
[ -s "$work/one/fields.xmf" ] || fail "the one-process run wrote no field snapshots"
for k in 2 4; do
  $mpi -np $k "$shake" $run --out "$work/np$k" >"$work/np$k.log" 2>&1 ||
    { cat "$work/np$k.log"; fail "mpirun -np $k shake hydro failed"; }
  same_folders "$work/one" "$work/np$k" || { cat "$work/np$k.log"; fail "-np $k differs from one process"; }
done
python3 -c "import json,sys; sys.exit(0 if json.load(open('$work/np4/manifest.json'))['ranks'] == 4 else 1)" ||
  fail "the manifest of -np 4 does not say 4 ranks"
[ "$(grep -c 'shake hydro: ' "$work/np2.log")" = 1 ] || { cat "$work/np2.log"; fail "-np 2: not one report"; }

# (1') scheme M, explicit on 2 ranks and IMEX on 3
for m in "2 explicit" "3 imex"; do
  set -- $m
  "$shake" $run --scheme M --stepper $2 --out "$work/M$2" >"$work/M$2.log" 2>&1 ||
    { cat "$work/M$2.log"; fail "scheme M ($2), one process, failed"; }
  $mpi -np $1 "$shake" $run --scheme M --stepper $2 --out "$work/M$2np$1" >"$work/M$2np$1.log" 2>&1 ||
    { cat "$work/M$2np$1.log"; fail "mpirun -np $1 shake hydro --scheme M --stepper $2 failed"; }
  same_folders "$work/M$2" "$work/M$2np$1" || fail "scheme M ($2): -np $1 differs from one process"
done

# a run of a few seconds, so that a stop at the first checkpoint finds it mid-way
long="hydro $grid --transient 3 --cycles 1 --checkpoint-seconds 0"
"$shake" $long --out "$work/ref" >"$work/ref.log" 2>&1 || { cat "$work/ref.log"; fail "reference failed"; }

# (2) SIGTERM to the ranks, the resume on 3 ranks
$mpi -np 2 "$shake" $long --out "$work/term" >"$work/term.log" 2>&1 &
stop_ranks $! "shake hydro" "$work/term/checkpoint.bin" "$work/term.log"
[ "$(grep -c "continue with --resume $work/term" "$work/term.log")" = 1 ] || fail "rank 0 did not say how to continue, once"
$mpi -np 3 "$shake" hydro --resume "$work/term" >"$work/term2.log" 2>&1 ||
  { cat "$work/term2.log"; fail "resume on 3 ranks failed"; }
same_folders "$work/ref" "$work/term" || fail "stopped on 2 ranks and resumed on 3: differs"

# (3) one rank killed outright
$mpi -np 2 "$shake" $long --out "$work/kill" >"$work/kill.log" 2>&1 &
pid=$!
wait_for_file $pid "$work/kill/checkpoint.bin"
kill_a_rank $pid "shake hydro" "$work/kill.log"
"$shake" hydro --resume "$work/kill" >"$work/kill2.log" 2>&1 || { cat "$work/kill2.log"; fail "resume after the kill failed"; }
same_folders "$work/ref" "$work/kill" || fail "killed and resumed: differs"

# (4) refusals, before anything is written
refused() {  # refused NAME MESSAGE ARGS...: exit 2, the message once, no folder
  name=$1; msg=$2; shift 2
  $mpi "$@" --out "$work/$name" >"$work/$name.log" 2>&1; rc=$?
  [ $rc -eq 2 ] && [ "$(grep -c "$msg" "$work/$name.log")" = 1 ] || { cat "$work/$name.log"; fail "$name: exit $rc"; }
  [ -z "$(ls -A "$work/$name" 2>/dev/null)" ] || fail "$name: files written: $(ls "$work/$name")"
}
refused narrow "mpirun -np = 2: allowed a process grid whose blocks are at least 2 columns wide" \
  -np 2 "$shake" hydro --grid-dim 3 --Lx 6 --Ly 6 --dx 2 --Lz 20 --dz 0.5 --S 8 --Gamma 28.3 --cycles 1
echo "mpi hydro: same bytes at -np 2 and 4 (scheme M: 2 and 3); stop on 2, resume on 3; kill and resume bit-identical; refusals"
