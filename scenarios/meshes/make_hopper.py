#!/usr/bin/env python3
"""Writes hopper.stl (binary STL): a conical hopper with a cylindrical bin on
top, open at both ends, about the z axis, in millimetres (as CAD exports
usually are; the scenario scales by 0.001). The cone runs from the outlet
(radius R_OUT at z = 0) to radius R_BIN at z = H_CONE (half angle
atan((R_BIN - R_OUT) / H_CONE) = 31 degrees from the axis); the bin goes on
to z = H_CONE + H_BIN. Used by ../hopper.yaml.

    python3 make_hopper.py [hopper.stl]
"""
import math
import struct
import sys

R_OUT, R_BIN, H_CONE, H_BIN, FACETS = 20.0, 80.0, 100.0, 60.0, 64


def ring(r, z):
    return [(r * math.cos(2 * math.pi * k / FACETS), r * math.sin(2 * math.pi * k / FACETS), z)
            for k in range(FACETS)]


def band(lo, hi):
    """Two triangles per facet between two rings of the same count."""
    t = []
    for k in range(FACETS):
        a, b = lo[k], lo[(k + 1) % FACETS]
        c, d = hi[k], hi[(k + 1) % FACETS]
        t += [(a, b, d), (a, d, c)]
    return t


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    s = math.sqrt(sum(x * x for x in n))
    return tuple(x / s for x in n)


def main(path):
    outlet, shoulder, top = ring(R_OUT, 0.0), ring(R_BIN, H_CONE), ring(R_BIN, H_CONE + H_BIN)
    tris = band(outlet, shoulder) + band(shoulder, top)
    with open(path, "wb") as out:
        header = b"hopper: cone %g-%g mm over %g mm, bin %g mm (make_hopper.py)" % (
            R_OUT, R_BIN, H_CONE, H_BIN)
        out.write(header.ljust(80, b" ")[:80])
        out.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            out.write(struct.pack("<12fH", *normal(a, b, c), *a, *b, *c, 0))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "hopper.stl")
