#!/bin/sh
# mpi_sweep.sh SHAKE WORK: `mpirun -np K shake sweep` (examples/shake/ranks.hpp) against
# the same sweep run as one process:
#   (1) -np 2 and -np 4 (oversubscribed) write the same files, byte for byte (manifests
#       compared without their wall times), as the one-process sweep, and so does -np 1;
#   (2) SIGTERM to the ranks stops each with its checkpoint, rank 0 says how to continue,
#       the job exits 130, and `mpirun -np 2 shake sweep --resume` finishes bit-identical to
#       the uninterrupted sweep; SIGTERM to mpirun (which passes it on and kills the ranks
#       1 s later; docs/parallel.md) leaves checkpoints that a one-process resume finishes
#       bit-identically;
#   (3) a rank killed mid-run (SIGKILL: no checkpoint, no goodbye) ends the job with a
#       message instead of leaving the others waiting, and the resume is bit-identical;
#   (4) shake hydro on a column under -np 2 and sweep --jobs under -np 2 are refused with
#       exit 2.
# (mpi_job.sh: running as root, the helpers.)
set -u
shake=$1; work=$2
. "$(dirname "$0")/signal_at_checkpoint.sh"
rm -rf "$work"; mkdir -p "$work"
. "$(dirname "$0")/mpi_job.sh"

small="--S 8 --Lz 20 --dz 0.25 --transient 2 --cycles 1"
gammas="--Gammas 2.84 4 5.68 8 11.3"
"$shake" sweep $small $gammas --jobs 1 --out "$work/one" >"$work/one.log" 2>&1 ||
  { cat "$work/one.log"; fail "one-process sweep failed"; }
for k in 1 2 4; do
  $mpi -np $k "$shake" sweep $small $gammas --out "$work/np$k" >"$work/np$k.log" 2>&1 ||
    { cat "$work/np$k.log"; fail "mpirun -np $k sweep failed"; }
  same_folders "$work/one" "$work/np$k" || { cat "$work/np$k.log"; fail "-np $k differs from one process"; }
done
grep -q "on rank 1" "$work/np2.log" || { cat "$work/np2.log"; fail "-np 2: no point ran on rank 1"; }
grep -q "on rank 0" "$work/np2.log" || { cat "$work/np2.log"; fail "-np 2: no point ran on rank 0"; }
[ "$(grep -c '^shake: done' "$work/np4.log")" = 5 ] || { cat "$work/np4.log"; fail "-np 4: not 5 points done"; }

# points of a few seconds each, so that a stop at the first checkpoint finds them mid-way
long="sweep --S 8 --Lz 20 --dz 0.25 --Gammas 5 6 --transient 300 --cycles 10"
"$shake" $long --jobs 2 --out "$work/ref" >"$work/ref.log" 2>&1 || { cat "$work/ref.log"; fail "reference failed"; }

# (2) SIGTERM to the ranks, then the resume under mpirun
$mpi -np 2 "$shake" $long --checkpoint-seconds 0 --out "$work/term" >"$work/term.log" 2>&1 &
stop_ranks $! "shake sweep" "$work/term/G*/checkpoint.bin" "$work/term.log"
[ "$(grep -c '^shake: stopped hydro' "$work/term.log")" = 2 ] || fail "not both ranks stopped with a checkpoint"
grep -q "^shake: interrupted; checkpoint written, continue with --resume $work/term\$" "$work/term.log" ||
  fail "rank 0 did not say how to continue"
$mpi -np 2 "$shake" sweep --resume "$work/term" >"$work/term2.log" 2>&1 ||
  { cat "$work/term2.log"; fail "mpirun sweep --resume failed"; }
same_folders "$work/ref" "$work/term" || fail "stopped and resumed under mpirun: differs"

# (2b) SIGTERM to mpirun
$mpi -np 2 "$shake" $long --checkpoint-seconds 0 --out "$work/mterm" >"$work/mterm.log" 2>&1 &
pid=$!
signal_at_checkpoint $pid TERM "$work/mterm/G*/checkpoint.bin"
cat "$work/mterm.log"
[ $rc -ne 0 ] || fail "a sweep stopped through mpirun exited with 0"
"$shake" sweep --resume "$work/mterm" >"$work/mterm2.log" 2>&1 ||
  { cat "$work/mterm2.log"; fail "sweep --resume after mpirun's stop failed"; }
same_folders "$work/ref" "$work/mterm" || fail "stopped through mpirun and resumed: differs"

# (3) one rank killed outright
$mpi -np 2 "$shake" $long --checkpoint-seconds 0 --out "$work/kill" >"$work/kill.log" 2>&1 &
pid=$!
wait_for_file $pid "$work/kill/G*/checkpoint.bin"
kill_a_rank $pid "shake sweep" "$work/kill.log"
"$shake" sweep --resume "$work/kill" >"$work/kill2.log" 2>&1 || { cat "$work/kill2.log"; fail "resume after the kill failed"; }
same_folders "$work/ref" "$work/kill" || fail "killed and resumed: differs"

# (4) refusals
$mpi -np 2 "$shake" hydro --S 8 --Gamma 5 --out "$work/no" >"$work/no.log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "mpirun -np = 2: allowed 1 for shake hydro" "$work/no.log" ||
  { cat "$work/no.log"; fail "hydro under -np 2: exit $rc"; }
[ "$(grep -c 'allowed 1 for shake hydro' "$work/no.log")" = 1 ] || { cat "$work/no.log"; fail "said more than once"; }
$mpi -np 2 "$shake" sweep $small $gammas --jobs 2 --out "$work/no2" >"$work/no2.log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "invalid parameter jobs = 2: allowed not with mpirun -np 2" "$work/no2.log" ||
  { cat "$work/no2.log"; fail "sweep --jobs under -np 2: exit $rc"; }
echo "mpi sweep: same bytes at -np 1, 2, 4; stop, kill and resume bit-identical; refusals"
