#!/bin/sh
# corrupt.sh SHAKE WORKDIR: a checkpoint with a bad checksum, and one whose run.json was
# edited to other parameters, are refused with a clear message and exit status 3, and the
# checkpoint file is left as it was.
set -u
shake=$1; work=$2
. "$(dirname "$0")/signal_at_checkpoint.sh"
rm -rf "$work"; mkdir -p "$work"
"$shake" hydro --S 8 --Gamma 56.5 --transient 30 --cycles 20 --checkpoint-seconds 0 --out "$work/a" >/dev/null 2>&1 &
pid=$!
signal_at_checkpoint $pid TERM "$work/a/checkpoint.bin"
cp -r "$work/a" "$work/b"
# (1) flip one byte in the middle of the checkpoint
size=$(stat -c %s "$work/a/checkpoint.bin")
printf '\377' | dd of="$work/a/checkpoint.bin" bs=1 seek=$((size / 2)) conv=notrunc 2>/dev/null
cp "$work/a/checkpoint.bin" "$work/a.bin"
out=$("$shake" hydro --resume "$work/a" 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] || { echo "exit $rc, expected 3"; exit 1; }
echo "$out" | grep -q "bad checksum" || exit 1
cmp "$work/a/checkpoint.bin" "$work/a.bin" || { echo "checkpoint was modified"; exit 1; }
# (2) other parameters than the checkpoint's
sed -i 's/"Gamma": 56.5/"Gamma": 28.3/' "$work/b/run.json"
out=$("$shake" hydro --resume "$work/b" 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] || { echo "exit $rc, expected 3"; exit 1; }
echo "$out" | grep -q "written with different parameters" || exit 1
echo "corrupt: refused"
