#!/bin/sh
# manifest.sh SHAKE DIR REGEX ARGS...: a fresh run `SHAKE ARGS --out DIR` must exit 0 and its
# DIR/manifest.json (one line per key) must match the extended regular expression REGEX.
set -u
shake=$1; dir=$2; regex=$3; shift 3
rm -rf "$dir"
"$shake" "$@" --out "$dir" || { echo "manifest.sh: exit $?, expected 0"; exit 1; }
grep -Eq -- "$regex" "$dir/manifest.json" || { echo "manifest.sh: manifest.json does not match /$regex/"; cat "$dir/manifest.json"; exit 1; }
echo "manifest: ok"
