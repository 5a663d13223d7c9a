#!/usr/bin/python3
"""Figures 1-4 of the reference study from the output folders of `shake reproduce`.

usage: plot_figures.py REPRODUCE_DIR

REPRODUCE_DIR holds md/<case>/ and hydro/<case>/ run folders (case = S<S>_G<Gamma>) and
sweep/S<S>/G<Gamma>/ folders; each run folder has manifest.json, profile_mean.csv,
profile_phase.csv, zmax.csv and spectrum.csv. Writes REPRODUCE_DIR/figures/fig{1,2,3,4}.png.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GAMMAS = [2.84, 5.68, 28.3, 56.5]
COLOURS = {2.84: "tab:blue", 5.68: "tab:orange", 28.3: "tab:green", 56.5: "tab:red"}
FIG2_CASES = [(8, 5.68), (8, 56.5), (50, 5.68), (50, 56.5)]
FIG2_PHASES = [0, 2, 4, 6]  # f t = 0, 1/4, 1/2, 3/4 with 8 phases per cycle


def case_name(S, G):
    return "S%g_G%g" % (S, G)


def read_table(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    names = rows[0]
    cols = {n: [] for n in names}
    for r in rows[1:]:
        for n, v in zip(names, r):
            cols[n].append(float(v) if v != "" else math.nan)
    return cols


def load_run(path):
    if not os.path.isfile(os.path.join(path, "manifest.json")):
        return None
    with open(os.path.join(path, "manifest.json")) as f:
        run = {"manifest": json.load(f)}
    for name in ("profile_mean", "profile_phase", "zmax", "spectrum"):
        p = os.path.join(path, name + ".csv")
        if os.path.isfile(p):
            run[name] = read_table(p)
    return run


def masked(xs, ys, zmax=40.0):
    out = [(x, y) for x, y in zip(xs, ys) if not math.isnan(y) and x <= zmax]
    return [p[0] for p in out], [p[1] for p in out]


def fig1(root, out):
    fig, axes = plt.subplots(1, 2, figsize=(9, 5.5), sharey=True)
    for ax, S in zip(axes, (8, 50)):
        for G in GAMMAS:
            c = COLOURS[G]
            hydro = load_run(os.path.join(root, "hydro", case_name(S, G)))
            md = load_run(os.path.join(root, "md", case_name(S, G)))
            if hydro:
                z, nu = masked(hydro["profile_mean"]["z"], hydro["profile_mean"]["nu"])
                ax.plot(nu, z, "-", color=c, lw=1.6, label="Γ = %g continuum" % G)
            if md:
                z, nu = masked(md["profile_mean"]["z"], md["profile_mean"]["nu"])
                ax.plot(nu, z, "o", color=c, ms=3.0, mfc="none", label="Γ = %g MD" % G)
        ax.set_title("(%s) S = %g" % ("a" if S == 8 else "b", S))
        ax.set_xlabel("time-averaged volume fraction ν")
        ax.set_ylim(0, 40)
        ax.set_xlim(left=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[0].set_ylabel("height z/σ (lab frame)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig1.png"), dpi=130)
    plt.close(fig)


def fig2(root, out):
    fig, axes = plt.subplots(4, 4, figsize=(13, 13), sharey="col")
    letters = "abcdefghijklmnop"
    for col, (S, G) in enumerate(FIG2_CASES):
        hydro = load_run(os.path.join(root, "hydro", case_name(S, G)))
        md = load_run(os.path.join(root, "md", case_name(S, G)))
        runs = [r for r in (hydro, md) if r]
        man = runs[0]["manifest"] if runs else {}
        for row, p in enumerate(FIG2_PHASES):
            ax = axes[row][col]
            phases = man.get("protocol", {}).get("phases", 8)
            for run, style, lab in ((hydro, "-", "continuum"), (md, "o", "MD")):
                if not run or "profile_phase" not in run:
                    continue
                tab = run["profile_phase"]
                z = tab["z"]
                kw = dict(ms=2.5, mfc="none") if style == "o" else dict(lw=1.4)
                zz, nu = masked(z, tab["nu_p%d" % p])
                ax.plot(nu, zz, style, color="tab:blue", label="ν " + lab, **kw)
                zz, T = masked(z, tab["T_p%d" % p])
                ax.plot([t / 100.0 for t in T], zz, style, color="tab:red", label="T/(100gσ) " + lab, **kw)
            if man:
                A = man["amplitude"]
                zp = A * (1.0 - math.cos(2.0 * math.pi * p / phases))
                ax.axhline(zp, color="k", lw=2.0)
            ax.set_ylim(0, 40 if S == 8 else 60)
            ax.set_xlim(left=0)
            ax.grid(alpha=0.3)
            ax.set_title("(%s) S=%g Γ=%g, f t = %g" % (letters[4 * col + row], S, G, p / phases), fontsize=9)
            if col == 0:
                ax.set_ylabel("z/σ (lab frame)")
            if row == 3:
                ax.set_xlabel("ν and T/(100 gσ)")
            if row == 0 and col == 0:
                ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig2.png"), dpi=110)
    plt.close(fig)


def load_sweep(root, S):
    base = os.path.join(root, "sweep", "S%g" % S)
    runs = []
    if not os.path.isdir(base):
        return runs
    for d in sorted(os.listdir(base)):
        r = load_run(os.path.join(base, d))
        if r:
            runs.append(r["manifest"])
    runs.sort(key=lambda m: m["Gamma"])
    return runs


def fig3(root, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    for ax, S in zip(axes, (8, 50)):
        runs = load_sweep(root, S)
        if not runs:
            continue
        fs = [m["fstar"] for m in runs]
        P = [m["summary"]["Pstar_max"] / 1e6 for m in runs]
        fr = [m["summary"]["fstar_r_max"] for m in runs]
        ax.plot(fs, P, "o-", label="P*_max / 10⁶")
        ax.plot(fs, fr, "^", label="f*_r,max")
        ax.plot(fs, fs, "k:", lw=0.8, label="f*_r,max = f*")
        ax.set_xlabel("driving frequency f*")
        ax.set_title("S = %g (continuum)" % S)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("P*_max/10⁶ and f*_r,max")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3.png"), dpi=130)
    plt.close(fig)


def fig4(root, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5), sharey=True)
    for ax, S in zip(axes, (8, 50)):
        runs = load_sweep(root, S)
        if not runs:
            continue
        G = [m["Gamma"] for m in runs]
        z = [m["summary"]["zmax_mean"] for m in runs]
        e = [m["summary"]["zmax_std"] for m in runs]
        ax.errorbar(G, z, yerr=e, fmt="o-", capsize=3)
        ax.set_xlabel("Γ")
        ax.set_title("(%s) S = %g (continuum)" % ("a" if S == 8 else "b", S), pad=28)
        ax.grid(alpha=0.3)
        ratio = runs[0]["fstar"] / runs[0]["Gamma"]  # f* = ratio Γ at fixed S (bound now, not late)
        top = ax.secondary_xaxis("top", functions=(lambda g, r=ratio: g * r, lambda f, r=ratio: f / r))
        top.set_xlabel("f*")
    axes[0].set_ylabel("z_max/σ (mean ± std over samples)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4.png"), dpi=130)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = sys.argv[1]
    out = os.path.join(root, "figures")
    os.makedirs(out, exist_ok=True)
    for f in (fig1, fig2, fig3, fig4):
        f(root, out)
        print("wrote", os.path.join(out, f.__name__ + ".png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
