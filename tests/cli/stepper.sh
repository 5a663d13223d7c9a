#!/bin/sh
# stepper.sh SHAKE WORKDIR ARGS...: the same scheme M column run with --stepper explicit and
# --stepper imex. The manifests must name the stepper and count every step by its limit,
# and the limits must be the stepper's own: the explicit step of a column is set by the
# explicit diffusive limit on some steps, the IMEX step never (its vertical diffusion is
# implicit, and a column has no horizontal axis), and IMEX takes fewer steps.
set -u
shake=$1; work=$2; shift 2
rm -rf "$work"; mkdir -p "$work"
for s in explicit imex; do
  "$shake" hydro --scheme M --stepper "$s" "$@" --out "$work/$s" >"$work/$s.log" 2>&1 ||
    { cat "$work/$s.log"; echo "stepper.sh: the $s run failed"; exit 1; }
done
python3 - "$work/explicit/manifest.json" "$work/imex/manifest.json" <<'PY' || exit 1
import json, sys
ex, im = (json.load(open(p)) for p in sys.argv[1:3])
ok = True
def need(cond, what):
    global ok
    if not cond:
        print("stepper.sh:", what)
        ok = False
for name, m in (("explicit", ex), ("imex", im)):
    need(m["stepper"] == name, f"manifest stepper is {m['stepper']}, expected {name}")
    c = m["step_limits"]["counts"]
    need(sum(c.values()) == m["steps"], f"{name}: step_limits counts sum to {sum(c.values())}, steps = {m['steps']}")
    need(abs(sum(m["step_limits"]["shares"].values()) - 1) < 1e-12, f"{name}: shares do not sum to 1")
need(ex["step_limits"]["counts"]["diffusive"] > 0, "explicit: no step set by the diffusive limit")
need(im["step_limits"]["counts"]["diffusive"] == 0, "imex: a step set by an explicit vertical diffusive limit")
need(im["steps"] < ex["steps"], f"imex took {im['steps']} steps, explicit {ex['steps']}")
sys.exit(0 if ok else 1)
PY
echo "stepper: ok"
