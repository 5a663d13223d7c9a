#!/usr/bin/env python3
"""Inspect a running (or stopped) 2-D/3-D `shake hydro` run from its checkpoint.bin.

  hydro_checkpoint_rms.py RUN_DIR [--csv OUT.csv] [--modes]

Prints the per-sample horizontal r.m.s. series recorded so far (the columns of the
horizontal_rms.csv that the run writes when it finishes) and, with --modes, the dominant
horizontal Fourier mode of n at heights in the layer and the whole-layer box-mode
amplitudes 2|sum n exp(ik.x)|/sum n (as the MD's lateral_modes.csv) from the checkpointed
fields (needs numpy). Reads the payload of checkpoint kind "hydro/<GD>/<scheme>/<L>", L = 2
or 3, written by examples/shake/shake_hydro_impl.hpp: the fields (n, u..., T) as
length-prefixed double vectors, then t, dt, steps, mass target, plate/ceiling stress
integrals, stress time, cycles done, wall time, and the series j, rms_max, z_rms_max,
rms_layer (NaN = no height with mean nu >= 0.05), and for L = 3 mode_kx, mode_ky,
mode_share (the dominant lateral mode at z_rms_max). The file's checksum is verified.
"""
import argparse
import json
import math
import pathlib
import struct
import sys


def fnv1a64(b):
    h = 1469598103934665603
    for c in b:
        h ^= c
        h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


class Reader:
    def __init__(self, data, offset=0):
        self.d, self.o = data, offset

    def get(self, fmt):
        v = struct.unpack_from("<" + fmt, self.d, self.o)
        self.o += struct.calcsize("<" + fmt)
        return v[0] if len(v) == 1 else v

    def vector(self):
        n = self.get("Q")
        v = struct.unpack_from("<%dd" % n, self.d, self.o)
        self.o += 8 * n
        return list(v)

    def text(self, fmt):
        n = self.get(fmt)
        s = self.d[self.o:self.o + n].decode()
        self.o += n
        return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=pathlib.Path)
    ap.add_argument("--csv", type=pathlib.Path, help="write the series as CSV")
    ap.add_argument("--modes", action="store_true", help="dominant horizontal mode of n per height")
    a = ap.parse_args()
    path = a.run_dir / "checkpoint.bin"
    data = path.read_bytes()
    if data[:8] != b"SHAKENCK":
        sys.exit(f"{path}: not a shaken checkpoint")
    if struct.unpack_from("<Q", data, len(data) - 8)[0] != fnv1a64(data[:-8]):
        sys.exit(f"{path}: checksum mismatch (file being written? try again)")
    r = Reader(data, 12)
    kind = r.text("I")
    parts = kind.split("/")
    if len(parts) != 4 or parts[0] != "hydro" or parts[3] not in ("2", "3") or parts[1] == "1":
        sys.exit(f"{path}: kind '{kind}' is not a 2-D/3-D hydro checkpoint of payload layout 2 or 3")
    run = json.loads(r.text("Q"))
    r.get("Q")  # payload length
    gd = int(parts[1])
    fields = [r.vector() for _ in range(gd + 2)]
    t, _dt, steps = r.get("d"), r.get("d"), r.get("Q")
    for _ in range(4):
        r.get("d")
    cycles, wall = r.get("q"), r.get("d")
    j, rms_max, z_max, rms_layer = r.vector(), r.vector(), r.vector(), r.vector()
    modes = list(zip(r.vector(), r.vector(), r.vector())) if parts[3] == "3" else []
    phases, transient = run["phases"], run["transient"]
    print(f"{a.run_dir}: S = {run['S']}, Gamma = {run['Gamma']}, t = {t:.2f}, {cycles} cycles done "
          f"of {transient + run['cycles']}, {steps} steps, {wall:.0f} s, {len(j)} samples")
    rows = [(int(jj), transient + jj / phases, m, z, l) for jj, m, z, l in zip(j, rms_max, z_max, rms_layer)]
    fmt = lambda x: "" if math.isnan(x) else repr(x)
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("j,ft,rms_max,z_rms_max,rms_layer\n")
            for row in rows:
                f.write(",".join([str(row[0]), repr(row[1])] + [fmt(x) for x in row[2:]]) + "\n")
    for c in range(0, len(rows), phases):
        chunk = rows[c:c + phases]
        show = lambda i: " ".join("  -  " if math.isnan(x[i]) else f"{x[i]:.3f}" for x in chunk)
        print(f"cycle {chunk[0][1]:6.2f}: rms_max {show(2)} | rms_layer {show(4)}")
        if modes:
            print("              mode at z_rms_max " + " ".join(
                "  -  " if math.isnan(m[2]) else f"({m[0]:.0f},{m[1]:.0f}) {m[2]:.0%}"
                for m in modes[c:c + phases]))
    if a.modes:
        import numpy as np
        nz = int(round(run["Lz"] / run["dz"])) + 1
        nc = len(fields[0]) // nz
        nx = int(round(run["Lx"] / run["dx"]))
        n = np.array(fields[0]).reshape(nx, nc // nx, nz)
        mean = n.mean(axis=(0, 1))
        vol = math.pi / 6.0
        # whole-layer amplitudes a = 2 |sum n e^{ik.x}| / sum n of the box modes, the
        # continuum counterpart of the MD's lateral_modes.csv
        col = n.sum(axis=2)
        ny = nc // nx
        ph = lambda kx, ky: np.exp(2j * np.pi * (kx * np.arange(nx)[:, None] / nx + ky * np.arange(ny)[None, :] / ny))
        amp = {f"a_{kx}{ky if ky >= 0 else 'm1'}": 2 * abs((col * ph(kx, ky)).sum()) / col.sum()
               for kx, ky in ((1, 0), (0, 1), (1, 1), (1, -1)) if ny > 1 or ky == 0}
        print("whole-layer box-mode amplitudes: " + ", ".join(f"{k} = {v:.4f}" for k, v in amp.items()))
        print(f"dominant horizontal mode (kx, ky) of n, {nx} x {nc // nx} columns:")
        for k in range(0, nz, max(1, int(round(2.0 / run["dz"])))):
            if vol * mean[k] < 0.01:
                continue
            p = np.abs(np.fft.fft2(n[:, :, k] - mean[k])) ** 2
            total = p.sum()
            p[0, 0] = 0.0
            i, jj = np.unravel_index(p.argmax(), p.shape)
            mirror = (-i % p.shape[0], -jj % p.shape[1])
            pair = p[i, jj] if mirror == (i, jj) else p[i, jj] + p[mirror]
            share = pair / total if total > 0 else 0.0
            print(f"  z = {k * run['dz']:6.2f}: nu = {vol * mean[k]:.3f}, rms/mean = "
                  f"{(n[:, :, k] - mean[k]).std() / mean[k]:.3f}, mode ({i}, {jj}) holds {share:.0%}")


if __name__ == "__main__":
    main()
