#!/bin/sh
# damaged_state.sh SHAKE WORKDIR: a checkpoint whose checksum is valid but whose state is
# damaged (a NaN, a clock of 1e300, an overlap, a particle below the plate) is refused on
# --resume with exit status 3 and a message naming the problem, and left as it was; the
# undamaged one resumes to the end.
set -u
shake=$1; work=$2
here=$(dirname "$0")
. "$here/../cli/signal_at_checkpoint.sh"
rm -rf "$work"; mkdir -p "$work"
# A checkpoint of a real run: the reference layer, stopped by SIGTERM once its first
# checkpoint exists (it checkpoints at every synchronised cycle end; 200 cycles take
# seconds, so it is mid-way).
"$shake" md --S 8 --Gamma 28.3 --transient 100 --cycles 100 --checkpoint-seconds 0 \
  --out "$work/run" >"$work/run.log" 2>&1 &
pid=$!
signal_at_checkpoint $pid TERM "$work/run/checkpoint.bin"
[ "$rc" -eq 130 ] || { cat "$work/run.log"; echo "the interrupted run exited with $rc"; exit 1; }
for edit in nan time overlap below; do
  case $edit in
    nan) want="invalid state: .*state.particles\[0\].r" ;;
    time) want="holds time 1e\+300" ;;
    overlap) want="invalid state: .*overlap" ;;
    below) want="invalid state: .*below the plate" ;;
  esac
  cp -r "$work/run" "$work/$edit"
  python3 "$here/edit_checkpoint.py" "$work/$edit/checkpoint.bin" 3 "$edit" || exit 1
  cp "$work/$edit/checkpoint.bin" "$work/$edit.bin"
  out=$("$shake" md --resume "$work/$edit" 2>&1); rc=$?
  printf '%s\n' "$out"
  [ "$rc" -eq 3 ] || { echo "$edit: exit status $rc, expected 3"; exit 1; }
  printf '%s\n' "$out" | grep -Eq -- "$want" || { echo "$edit: message does not match /$want/"; exit 1; }
  cmp "$work/$edit.bin" "$work/$edit/checkpoint.bin" || { echo "$edit: checkpoint changed"; exit 1; }
done
# the undamaged checkpoint still resumes, to the end
"$shake" md --resume "$work/run" >"$work/resume.log" 2>&1 || { cat "$work/resume.log"; exit 1; }
[ -f "$work/run/manifest.json" ] || { echo "the resumed run wrote no manifest"; exit 1; }
echo "damaged states: refused"
