#!/bin/sh
# rerun.sh SHAKE WORK ARGS...: a run's folder holds one run's files only. A second fresh run
# into the folder of a finished run, and a run into a folder holding other files, are refused
# with exit 3 and a message, and leave the folder exactly as it was.
set -u
shake=$1; work=$2; shift 2
rm -rf "$work"; mkdir -p "$work/other"
"$shake" "$@" --out "$work/a" >/dev/null 2>&1 || { echo "first run failed"; exit 1; }
before=$(ls -l --time-style=full-iso "$work/a"; cat "$work/a"/*)
out=$("$shake" "$@" --out "$work/a" 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] || { echo "rerun: exit $rc, expected 3"; exit 1; }
echo "$out" | grep -q "already holds a finished run" || exit 1
[ "$before" = "$(ls -l --time-style=full-iso "$work/a"; cat "$work/a"/*)" ] || { echo "the finished run's folder was changed"; exit 1; }
echo "notes" > "$work/other/notes.txt"
out=$("$shake" "$@" --out "$work/other" 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] || { echo "run into a used folder: exit $rc, expected 3"; exit 1; }
echo "$out" | grep -q "already holds files (notes.txt" || exit 1
[ "$(ls "$work/other")" = "notes.txt" ] || { echo "files were added to the used folder"; exit 1; }
echo "rerun: refused"
