#!/usr/bin/env python3
"""Plot the horizontal r.m.s. series of 3-D continuum runs (horizontal_rms.csv files, or
the CSV written by hydro_checkpoint_rms.py --csv) against time in cycles.

  plot_column_check.py OUT.png LABEL=FILE.csv [LABEL=FILE.csv ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=110)
    for i, arg in enumerate(sys.argv[2:]):
        label, path = arg.rsplit("=", 1)  # the label may contain "="
        rows = list(csv.DictReader(open(path)))
        ft = [float(r["ft"]) for r in rows]
        col = f"C{i}"
        mx = [(f, float(r["rms_max"])) for f, r in zip(ft, rows) if r["rms_max"] and float(r["rms_max"]) > 0]
        ax.semilogy([f for f, _ in mx], [v for _, v in mx], "o", ms=3, color=col,
                    label=f"{label}: max over the layer (mean ν ≥ 0.05)")
        ax.semilogy(ft, [float(r["rms_layer"]) for r in rows], "-", color=col,
                    label=f"{label}: mass-weighted over the column")
    ax.axhline(0.01, color="k", ls="--", lw=0.8, label="criterion 1 % (physics.md §4.7)")
    ax.set_xlabel("time f t (cycles from the initial layer)")
    ax.set_ylabel("horizontal r.m.s. of n / horizontal mean")
    ax.set_title("3-D continuum (scheme R, 11 × 11 × 1281), Γ = 2.84: lateral structure")
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[1])


if __name__ == "__main__":
    main()
