#!/usr/bin/python3
"""The collapse guard's effect (docs/md.md, "Constant restitution and its collapse guard"):
time-averaged nu(z) of `shake md` runs, one curve per run folder.
Usage: plot_guard.py OUT.png TITLE LABEL=DIR [LABEL=DIR ...]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    out, title, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
    fig, (ax, dx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ref = None
    for spec in runs:
        label, folder = spec.split("=", 1)
        rows = list(csv.DictReader(open(folder + "/profile_mean.csv")))
        z = [float(r["z"]) for r in rows]
        nu = [float(r["nu"]) for r in rows]
        ax.plot(z, nu, label=label, lw=1.2)
        if ref is None:
            ref = nu
        else:
            dx.plot(z, [a - b for a, b in zip(nu, ref)], label=label + " − " + runs[0].split("=")[0], lw=1.0)
    ax.set_xlim(0, 20)
    ax.set_xlabel("z / σ (lab frame)")
    ax.set_ylabel("time-averaged ν")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    dx.set_xlim(0, 20)
    dx.axhline(0, color="k", lw=0.5)
    dx.set_xlabel("z / σ")
    dx.set_ylabel("Δν against the first run")
    dx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
