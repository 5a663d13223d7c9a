#!/usr/bin/python3
"""Checks the claims of the reference study against a `shake reproduce` folder.

usage: claims.py REPRODUCE_DIR   (prints a Markdown report; also writes REPRODUCE_DIR/claims.md)
"""
import csv
import json
import math
import os
import sys


def load(path):
    p = os.path.join(path, "manifest.json")
    return json.load(open(p)) if os.path.isfile(p) else None


def table(path, name):
    with open(os.path.join(path, name + ".csv"), newline="") as f:
        rows = list(csv.reader(f))
    cols = {n: [] for n in rows[0]}
    for r in rows[1:]:
        for n, v in zip(rows[0], r):
            cols[n].append(float(v) if v != "" else math.nan)
    return cols


def argmax_height(path):
    t = table(path, "profile_mean")
    k = max(range(len(t["nu"])), key=lambda i: t["nu"][i])
    return t["z"][k], t["nu"][k]


def on_plate_fraction(path, within=1.0):
    """Fraction of samples whose z_max lies within `within` σ of the plate surface."""
    t = table(path, "zmax")
    n = sum(1 for zp, z in zip(t["plate_z"], t["z_max"]) if z - zp < within)
    return n / len(t["z_max"])


def sweep(root, S):
    base = os.path.join(root, "sweep", "S%g" % S)
    out = []
    for d in os.listdir(base) if os.path.isdir(base) else []:
        m = load(os.path.join(base, d))
        if m:
            out.append(m)
    return sorted(out, key=lambda m: m["Gamma"])


def ok(b):
    return "**reproduced**" if b else "**not reproduced**"


def claim_inversion(root):
    """1. Density inversion at high Γ."""
    lines = ["## 1. Density inversion at high Γ (S = 8, Γ = 56.5: maximum of ν above 5σ)"]
    for method in ("md", "hydro"):
        d = os.path.join(root, method, "S8_G56.5")
        if load(d):
            z, nu = argmax_height(d)
            m = load(d)["summary"]
            lines.append("* %s: time-averaged ν peaks at z = %.2fσ (ν = %.3f); z̄_max = %.2f ± %.2f σ — %s"
                         % (method, z, nu, m["zmax_mean"], m["zmax_std"], ok(z > 5.0)))
    for G in (28.3, 56.5):
        for S in (8, 50):
            for method in ("md", "hydro"):
                d = os.path.join(root, method, "S%g_G%g" % (S, G))
                if load(d):
                    z, nu = argmax_height(d)
                    lines.append("  * S = %g, Γ = %g, %s: peak of time-averaged ν at z = %.2fσ, on the plate "
                                 "(z_max within 1σ of the plate) in %.0f %% of samples"
                                 % (S, G, method, z, 100 * on_plate_fraction(d)))
    return lines


def claim_low_gamma(root):
    """2. Low Γ: the maximum at the plate for part of the cycle, large σ_zmax."""
    lines = ["## 2. Low Γ: the maximum touches the plate during part of each cycle; large σ_zmax"]
    for S in (8, 50):
        for G in (2.84, 5.68):
            for method in ("md", "hydro"):
                d = os.path.join(root, method, "S%g_G%g" % (S, G))
                m = load(d)
                if not m:
                    continue
                hi = load(os.path.join(root, method, "S%g_G56.5" % S))
                frac = on_plate_fraction(d)
                big = hi is None or m["summary"]["zmax_std"] > 3 * hi["summary"]["zmax_std"]
                lines.append("* S = %g, Γ = %g, %s: z_max within 1σ of the plate in %.0f %% of samples; "
                             "σ_zmax = %.2f σ (Γ = 56.5: %s) — %s"
                             % (S, G, method, 100 * frac, m["summary"]["zmax_std"],
                                "%.2f" % hi["summary"]["zmax_std"] if hi else "—", ok(frac > 0.05 and big)))
    return lines


def claim_depth_order(s8, s50):
    """3. S = 50 above S = 8 at every Γ."""
    common = sorted(set(s8) & set(s50))
    higher = [G for G in common if s50[G]["summary"]["zmax_mean"] > s8[G]["summary"]["zmax_mean"]]
    return ["## 3. S = 50 gives a higher z̄_max than S = 8 at every Γ (continuum sweeps)",
            "* %d of %d values of Γ: %s — %s" % (
                len(higher), len(common),
                ", ".join("Γ=%g: %.1f vs %.1f" % (G, s50[G]["summary"]["zmax_mean"], s8[G]["summary"]["zmax_mean"])
                          for G in common), ok(len(higher) == len(common)))]


def claim_response_at_drive(s8, s50):
    """4. f*_r,max = f*."""
    lines = ["## 4. The dominant response is at the drive, f*_r,max = f*"]
    for S, runs in ((8, s8), (50, s50)):
        at = [G for G in sorted(runs) if abs(runs[G]["summary"]["fstar_r_max"] - runs[G]["fstar"]) < 1e-9 * runs[G]["fstar"] + 1e-12]
        lines.append("* S = %g: at the drive for %d of %d points; elsewhere: %s" % (
            S, len(at), len(runs),
            ", ".join("Γ=%g (f*=%.2f): f*_r,max=%.3f, P*_max=%.3g" % (G, runs[G]["fstar"], runs[G]["summary"]["fstar_r_max"],
                                                                    runs[G]["summary"]["Pstar_max"])
                      for G in sorted(runs) if G not in at) or "none"))
    return lines


def claim_power_drop(s8, s50):
    """5. The drop of P*_max above a critical f*."""
    lines = ["## 5. P*_max drops to near zero above a critical f* (≈ 2 for S = 8, higher for S = 50)"]
    for S, runs in ((8, s8), (50, s50)):
        lines.append("* S = %g: " % S + ", ".join("f*=%.2f: %.3g" % (runs[G]["fstar"], runs[G]["summary"]["Pstar_max"] / 1e6)
                                                  for G in sorted(runs)) + "  (P*_max/10⁶)")
        pmax = max(runs[G]["summary"]["Pstar_max"] for G in runs) if runs else 0
        first_low = next((runs[G]["fstar"] for G in sorted(runs) if runs[G]["summary"]["Pstar_max"] < 0.01 * pmax), None)
        lines.append("  * first f* with P*_max below 1 %% of the sweep's largest: %s" % (
            "%.2f" % first_low if first_low else "none"))
    return lines


def claim_md_vs_continuum(res):
    """6. MD and continuum agree within 0.05 in ν."""
    lines = ["## 6. MD and continuum time-averaged ν agree within 0.05 for z ≤ 40σ"]
    for c in res["cases"]:
        if "distance" in c:
            d = c["distance"]
            lines.append("* S = %g, Γ = %g: max |Δν| = %.3f at z = %.2f, mean |Δν| = %.4f — %s"
                         % (c["S"], c["Gamma"], d["max_abs"], d["z_at_max"], d["mean_abs"], ok(d["max_abs"] <= 0.05)))
    return lines


def main():
    root = sys.argv[1]
    res = json.load(open(os.path.join(root, "results.json")))
    s8 = {m["Gamma"]: m for m in sweep(root, 8)}
    s50 = {m["Gamma"]: m for m in sweep(root, 50)}
    sections = [claim_inversion(root), claim_low_gamma(root), claim_depth_order(s8, s50),
                claim_response_at_drive(s8, s50), claim_power_drop(s8, s50), claim_md_vs_continuum(res)]
    lines = ["# Claims of the reference study, checked (%s protocol)" % res["protocol"], ""]
    for k, section in enumerate(sections):
        lines += section + ([""] if k + 1 < len(sections) else [])
    text = "\n".join(lines) + "\n"
    open(os.path.join(root, "claims.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    sys.exit(main())
