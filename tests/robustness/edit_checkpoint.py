#!/usr/bin/env python3
"""edit_checkpoint.py FILE DIM EDIT: rewrites an MD checkpoint of `shake md --dim DIM` with a
valid checksum but a damaged state, to test that a restored state is validated like a new
one (docs/robustness.md). EDIT is one of: nan (x of particle 0), time (clock 1e300), overlap
(particle 1 put on particle 0), below (particle 0 below the plate).
Layout (include/shaken/io/checkpoint.hpp): "SHAKENCK", u32 version, u32 kind length, kind,
u64-length-prefixed fingerprint and payload, then the FNV-1a 64 checksum of all before it.
The MD payload (examples/shake/shake_md_impl.hpp) starts with the time (f64) and the
u64-length-prefixed particle array (r[DIM], v[DIM], t per particle)."""
import struct
import sys


def fnv1a64(data: bytes) -> int:
    h = 1469598103934665603
    for b in data:
        h ^= b
        h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def main() -> int:
    path, dim, edit = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    raw = bytearray(open(path, "rb").read())
    body = raw[:-8]
    if bytes(body[:8]) != b"SHAKENCK" or struct.unpack("<Q", raw[-8:])[0] != fnv1a64(body):
        print("edit_checkpoint.py: not a valid checkpoint", file=sys.stderr)
        return 1
    pos = 12
    (kind_len,) = struct.unpack_from("<I", body, pos)
    pos += 4 + kind_len
    (fp_len,) = struct.unpack_from("<Q", body, pos)
    pos += 8 + fp_len
    pos += 8  # the payload's length
    time_at = pos
    n_at = pos + 8
    first = n_at + 8  # particle 0's r[0]
    stride = 2 * dim + 1
    f64 = lambda at: struct.unpack_from("<d", body, at)[0]
    put = lambda at, v: struct.pack_into("<d", body, at, v)
    if edit == "nan":
        put(first, float("nan"))
    elif edit == "time":
        put(time_at, 1e300)
    elif edit == "overlap":
        for a in range(dim):
            put(first + 8 * (stride + a), f64(first + 8 * a))
    elif edit == "below":
        put(first + 8 * (dim - 1), -3.0)
    else:
        print("edit_checkpoint.py: unknown edit " + edit, file=sys.stderr)
        return 2
    out = bytes(body) + struct.pack("<Q", fnv1a64(bytes(body)))
    open(path, "wb").write(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
