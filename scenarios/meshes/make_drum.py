#!/usr/bin/env python3
"""Writes drum.obj: a closed drum (a tube of FACETS flat facets with both
end plates) of radius R and length 2 L about the local z axis, faces
inward-agnostic (mesh contact is two-sided). Used by ../mesh-drum.yaml.

    python3 make_drum.py [drum.obj]
"""
import math
import sys

R, L, FACETS = 0.1, 0.04, 48


def main(path):
    v, f = [], []
    for k in range(FACETS):
        a = 2 * math.pi * k / FACETS
        v.append((R * math.cos(a), R * math.sin(a), -L))
        v.append((R * math.cos(a), R * math.sin(a), L))
    for k in range(FACETS):
        a, b = 2 * k, 2 * ((k + 1) % FACETS)
        f += [(a, b, b + 1), (a, b + 1, a + 1)]
    # End plates: a fan about each end's centre.
    lo, hi = len(v), len(v) + 1
    v += [(0.0, 0.0, -L), (0.0, 0.0, L)]
    for k in range(FACETS):
        a, b = 2 * k, 2 * ((k + 1) % FACETS)
        f += [(lo, b, a), (hi, a + 1, b + 1)]
    with open(path, "w") as out:
        out.write("# drum: R = %g m, half length %g m, %d facets (make_drum.py)\n" % (R, L, FACETS))
        for x in v:
            out.write("v %.17g %.17g %.17g\n" % x)
        for t in f:
            out.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "drum.obj")
