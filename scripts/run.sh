#!/usr/bin/env bash
# The main job: installs missing packages, builds the `demo` preset and reproduces the
# reference study.
#   scripts/run.sh           quick protocol  -> out/reproduce-quick/
#   scripts/run.sh --full    paper protocol  -> out/reproduce/
# Other arguments are passed to `shake reproduce` (see `shake reproduce --help`).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
shaken_install_missing "${shaken_packages_build[@]}" "${shaken_packages_plot[@]}"
cmake --preset demo >/dev/null
cmake --build --preset demo
out=out/reproduce-quick
mode=--quick
for a in "$@"; do [ "$a" = "--full" ] && { out=out/reproduce; mode=--full; }; done
args=()
for a in "$@"; do [ "$a" = "--full" ] || args+=("$a"); done
exec build/demo/examples/shake/shake reproduce "$mode" --out "$out" "${args[@]}"
