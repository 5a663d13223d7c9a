# Sourced by the shell tests that stop a real run (tests/cli, tests/robustness):
#   signal_at_checkpoint PID SIGNAL GLOB
# waits until a file matches GLOB (the run's first checkpoint: the run is then mid-way),
# sends SIGNAL to PID and waits for it, leaving its exit status in $rc. If no file appears
# within 60 s the process is killed and the calling script exits with status 1.
signal_at_checkpoint() {
  _sac_pid=$1; _sac_sig=$2; _sac_glob=$3; _sac_i=0
  while [ -z "$(ls $_sac_glob 2>/dev/null)" ]; do
    _sac_i=$((_sac_i + 1))
    [ $_sac_i -gt 6000 ] && { echo "no checkpoint appeared"; kill -9 "$_sac_pid"; exit 1; }
    sleep 0.01
  done
  kill -"$_sac_sig" "$_sac_pid"
  wait "$_sac_pid"; rc=$?
}
