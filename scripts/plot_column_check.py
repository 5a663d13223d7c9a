#!/usr/bin/env python3
"""Plot the horizontal r.m.s. series of 2-D/3-D continuum runs (horizontal_rms.csv files,
or the CSV written by hydro_checkpoint_rms.py --csv) against time in cycles, and the
lateral box-mode amplitudes of MD runs (lateral_modes.csv) for comparison.

  plot_column_check.py OUT.png [--layer-only] [--title TEXT] LABEL=FILE.csv [...]

--layer-only draws only the mass-weighted series. For an MD file the per-sample r.m.s. of
the amplitudes a_10, a_01 (a_10 alone in 2-D) is drawn divided by sqrt(2) — for a density
n(1 + a cos k.x) that is the r.m.s./mean of n — with the level sqrt(2/N) that N random
points give (E a^2 = 4/N).
"""
import csv
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    args = sys.argv[1:]
    layer_only = "--layer-only" in args
    args = [a for a in args if a != "--layer-only"]
    title = "3-D continuum (scheme R, 11 × 11 columns), Γ = 2.84: lateral structure"
    if "--title" in args:
        i = args.index("--title")
        title = args[i + 1]
        del args[i:i + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=110)
    for i, arg in enumerate(args[1:]):
        label, path = arg.rsplit("=", 1)  # the label may contain "="
        rows = list(csv.DictReader(open(path)))
        ft = [float(r["ft"]) for r in rows]
        col = f"C{i}"
        if "a_10" in rows[0]:  # MD lateral_modes.csv
            keys = [k for k in ("a_10", "a_01") if k in rows[0]]
            rms = [math.sqrt(sum(float(r[k]) ** 2 for k in keys) / len(keys)) / math.sqrt(2.0) for r in rows]
            ax.semilogy(ft, rms, ".", ms=2, color=col, label=f"{label}: box modes (1,0), (0,1)")
            n = json.load(open(pathlib.Path(path).parent / "manifest.json"))["N"]
            ax.axhline(math.sqrt(2.0 / n), color=col, ls=":", lw=1.0,
                       label=f"{label}: random-point level √(2/N)")
            continue
        if not layer_only:
            mx = [(f, float(r["rms_max"])) for f, r in zip(ft, rows) if r["rms_max"] and float(r["rms_max"]) > 0]
            ax.semilogy([f for f, _ in mx], [v for _, v in mx], "o", ms=3, color=col,
                        label=f"{label}: max over the layer (mean ν ≥ 0.05)")
        ax.semilogy(ft, [float(r["rms_layer"]) for r in rows], "-", color=col,
                    label=f"{label}" + ("" if layer_only else ": mass-weighted over the column"))
    ax.axhline(0.01, color="k", ls="--", lw=0.8, label="criterion 1 % (physics.md §4.7)")
    ax.set_xlabel("time f t (cycles from the initial layer)")
    ax.set_ylabel("horizontal r.m.s. of n / horizontal mean" + (" (mass-weighted)" if layer_only else ""))
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(args[0])


if __name__ == "__main__":
    main()
