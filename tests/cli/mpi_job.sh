# Sourced by the shell tests of mpirun jobs (mpi_sweep.sh, mpi_hydro.sh), after they set
# $work: Open MPI allowed to run as root the documented way (CI runs as root:
# OMPI_ALLOW_RUN_AS_ROOT and its confirmation), $mpi (oversubscribed, unbound: -np 4 on two
# cores), fail, and the helpers below. Oversubscribed, Open MPI yields the core at every
# poll of its progress loop (mpi_yield_when_idle); beside a process at nice 19 (the test
# command's background validation) a yield hands it the core for up to a scheduler tick,
# which made the 4-rank test 4x slower there (62.6 s against 15.0 s with the parameter 0).
# shake's waits sleep instead (ranks.cpp, shaken/mpi/exchange.hpp), so the yield is off.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=0
mpi="mpirun --oversubscribe --bind-to none"
fail() { echo "$1"; exit 1; }

# wait_for_file PID GLOB: until a file matches GLOB (60 s at most, then PID is killed)
wait_for_file() {
  _wf_i=0
  while [ -z "$(ls $2 2>/dev/null)" ]; do
    _wf_i=$((_wf_i + 1)); [ $_wf_i -gt 6000 ] && { kill -9 "$1"; fail "no $2 appeared"; }
    sleep 0.01
  done
}

# stop_ranks PID PATTERN GLOB LOG: once a file matches GLOB (the job's first checkpoint),
# SIGTERM to the ranks of the job whose mpirun is PID (its children matching PATTERN);
# requires exit status 130 and prints LOG.
stop_ranks() {
  wait_for_file "$1" "$3"
  pkill -TERM -P "$1" -f "$2"
  wait "$1"; _sr_rc=$?
  cat "$4"
  [ $_sr_rc -eq 130 ] || fail "a job whose ranks were stopped exited with $_sr_rc, expected 130"
}

# kill_a_rank PID PATTERN LOG: kills one rank of the job whose mpirun is PID (a child
# matching PATTERN) with SIGKILL, requires the job to end by itself within 30 s with a
# non-zero status and a message in LOG naming the killed rank, and prints LOG.
kill_a_rank() {
  _kr_pid=$1; _kr_log=$3
  _kr_victim=$(pgrep -P "$_kr_pid" -f "$2" | tail -1)
  [ -n "$_kr_victim" ] || { kill -9 "$_kr_pid"; fail "no rank process found"; }
  kill -KILL "$_kr_victim"
  _kr_i=0
  while kill -0 "$_kr_pid" 2>/dev/null; do   # the job must end by itself, within seconds
    _kr_i=$((_kr_i + 1))
    [ $_kr_i -gt 3000 ] && { kill -9 "$_kr_pid"; fail "mpirun still running 30 s after a rank was killed"; }
    sleep 0.01
  done
  wait "$_kr_pid"; _kr_rc=$?
  cat "$_kr_log"
  [ $_kr_rc -ne 0 ] || fail "a job with a killed rank exited with 0"
  grep -q -i "signal 9\|killed" "$_kr_log" || fail "no message names the killed rank"
}

# same_folders A B: true if folders A and B hold the same files, each equal byte for byte,
# except the manifests (manifest.json at any depth), compared as JSON without their wall
# times and the rank count of a divided run.
same_folders() {
  (cd "$1" && find . -type f | sort) > "$work/files.a"
  (cd "$2" && find . -type f | sort) > "$work/files.b"
  cmp -s "$work/files.a" "$work/files.b" || { diff "$work/files.a" "$work/files.b"; return 1; }
  while read -r f; do
    case "$f" in
      */manifest.json)
        python3 - "$1/$f" "$2/$f" <<'PY' || { echo "$f differs"; return 1; }
import json, sys
def load(p):
    m = json.load(open(p))
    for k in [k for k in m if "wall" in k or k.endswith("_seconds") or k in ("cpu_time_s", "ranks")]:
        del m[k]
    return m
sys.exit(0 if load(sys.argv[1]) == load(sys.argv[2]) else 1)
PY
        ;;
      *) cmp "$1/$f" "$2/$f" || return 1 ;;
    esac
  done < "$work/files.a"
}
