#!/bin/sh
# damaged_state.sh SHAKE WORKDIR: a checkpoint whose checksum is valid but whose state is
# damaged (a NaN, a clock of 1e300, an overlap, a particle below the plate) is refused on
# --resume with exit status 3 and a message naming the problem, and left as it was; the
# undamaged one resumes faithfully.
set -u
shake=$1; work=$2
here=$(dirname "$0")
rm -rf "$work"; mkdir -p "$work"
# A deterministic checkpoint: the reference layer without the collapse guard stalls in
# cycle 53 and the watchdog writes the checkpoint of cycle 48 (status 5).
"$shake" md --S 8 --Gamma 56.5 --restitution constant --collapse-speed 0 \
  --out "$work/run" >"$work/run.log" 2>&1
rc=$?
[ "$rc" -eq 5 ] && [ -f "$work/run/checkpoint.bin" ] ||
  { cat "$work/run.log"; echo "the stalled run exited with $rc, or left no checkpoint"; exit 1; }
culprit=$(sed -n 's/.*\(particles of the next events (count): [0-9 ()]*\)\..*/\1/p' "$work/run.log")
[ -n "$culprit" ] || { cat "$work/run.log"; echo "no culprit named"; exit 1; }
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
# the undamaged checkpoint still resumes, and runs into the same stall (the same particle;
# the time it is detected depends on where the watchdog's windows fall)
"$shake" md --resume "$work/run" >"$work/resume.log" 2>&1; rc=$?
grep -qF "$culprit" "$work/resume.log" && [ "$rc" -eq 5 ] ||
  { cat "$work/resume.log"; echo "the resumed run did not stall on: $culprit (status $rc)"; exit 1; }
echo "damaged states: refused"
