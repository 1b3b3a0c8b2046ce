#!/usr/bin/python3
"""Code-neutral end-of-run observables, the same computation for every code.

Reads the final state either from a LAMMPS/LIGGGHTS "dump custom" file with
the columns id x y z vx vy vz omegax omegay omegaz radius, or from the last
frame of a vedo-sim HDF5 result (/frames/position, /frames/velocity,
/frames/angular_velocity, /static/radius, /static/mass, /static/id; needs
h5py: run with Debian's /usr/bin/python3). Prints one line of key=value:

  n             number of spheres
  ke_trans      sum 1/2 m |v|^2   [J]   (m = rho 4/3 pi r^3; for HDF5: /static/mass)
  ke_rot        sum 1/2 I |w|^2, I = 2/5 m r^2   [J]
  contacts_pp   sphere pairs with |xi - xj| < ri + rj (geometric overlap > 0)
  contacts_wall sphere-plane pairs with distance(centre, face) < r, for the six
                faces of the box (the dump's box; --box for HDF5); 0 if periodic
  max_overlap   largest sphere-sphere overlap / r
  z_mean        mean centre height [m]

Options:
  --box LX LY LZ   box [0, L] (HDF5 input; overrides a dump's box)
  --periodic       the box is periodic in x, y, z: minimum-image pairs, no walls
  --rho RHO        density for a dump (default 2500)

Only spheres are analysed: in an HDF5 file, bodies with shape 'sphere'.
Standard library (plus h5py and numpy for HDF5 input).
"""
import math
import sys


def read_dump(path):
    with open(path) as f:
        lines = f.read().split("\n")
    box = None
    cols = None
    rows = []
    i = 0
    while i < len(lines):
        ln = lines[i]
        if ln.startswith("ITEM: BOX BOUNDS"):
            box = [tuple(float(v) for v in lines[i + k].split()[:2]) for k in (1, 2, 3)]
            i += 4
            continue
        if ln.startswith("ITEM: ATOMS"):
            cols = ln.split()[2:]
            i += 1
            while i < len(lines) and lines[i].strip() and not lines[i].startswith("ITEM:"):
                rows.append(lines[i].split())
                i += 1
            continue
        i += 1
    need = ["id", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz", "radius"]
    idx = [cols.index(c) for c in need]
    data = [[float(r[k]) for k in idx] for r in rows]
    return box, data, None


def read_h5(path):
    import h5py
    import numpy as np
    with h5py.File(path, "r") as f:
        pos = f["/frames/position"][-1]
        vel = f["/frames/velocity"][-1]
        ang = f["/frames/angular_velocity"][-1]
        rad = f["/static/radius"][...]
        mass = f["/static/mass"][...]
        ids = f["/static/id"][...]
        sel = np.ones(len(ids), dtype=bool)
        if "shape" in f["/static"]:
            shape = f["/static/shape"][...]
            names = None
            if "shape_names" in f["/static"]:
                names = [s.decode() if isinstance(s, bytes) else str(s) for s in f["/static/shape_names"][...]]
            if names is not None and shape.dtype.kind in "iu":
                sel = np.array([names[int(s)] == "sphere" for s in shape])
            elif shape.dtype.kind in "SOU":
                sel = np.array([(s.decode() if isinstance(s, bytes) else str(s)) == "sphere" for s in shape])
        data = []
        for k in np.nonzero(sel)[0]:
            data.append([float(ids[k])] + [float(v) for v in pos[k]] + [float(v) for v in vel[k]]
                        + [float(v) for v in ang[k]] + [float(rad[k])])
        masses = [float(mass[k]) for k in np.nonzero(sel)[0]]
    return None, data, masses


def analyze(box, data, masses, rho, periodic):
    n = len(data)
    ke_t = ke_r = zsum = 0.0
    for k, (_, x, y, z, vx, vy, vz, wx, wy, wz, r) in enumerate(data):
        m = masses[k] if masses is not None else rho * 4.0 / 3.0 * math.pi * r ** 3
        ke_t += 0.5 * m * (vx * vx + vy * vy + vz * vz)
        ke_r += 0.5 * (0.4 * m * r * r) * (wx * wx + wy * wy + wz * wz)
        zsum += z
    (x0, x1), (y0, y1), (z0, z1) = box
    span = (x1 - x0, y1 - y0, z1 - z0)
    rmax = max(d[10] for d in data)
    h = 2.0 * rmax                                   # cell size >= largest contact distance
    nc = [max(1, int(span[c] // h)) for c in range(3)] if periodic else None
    if periodic:
        h3 = [span[c] / nc[c] for c in range(3)]     # >= h; at least 3 cells per axis needed
        if min(nc) < 3:
            sys.exit("analyze.py: periodic box needs at least 3 cells of 2 r_max per axis")
    cells = {}
    for k, d in enumerate(data):
        if periodic:
            key = tuple(int(math.floor((d[1 + c] - (x0, y0, z0)[c]) / h3[c])) % nc[c] for c in range(3))
        else:
            key = (int(math.floor(d[1] / h)), int(math.floor(d[2] / h)), int(math.floor(d[3] / h)))
        cells.setdefault(key, []).append(k)
    stencil = [(dx, dy, dz) for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
               if (dx, dy, dz) > (0, 0, 0)]
    npp = 0
    maxov = 0.0

    def pair(i, j):
        nonlocal npp, maxov
        dx = data[i][1] - data[j][1]
        dy = data[i][2] - data[j][2]
        dz = data[i][3] - data[j][3]
        if periodic:
            dx -= span[0] * round(dx / span[0])
            dy -= span[1] * round(dy / span[1])
            dz -= span[2] * round(dz / span[2])
        rs = data[i][10] + data[j][10]
        d2 = dx * dx + dy * dy + dz * dz
        if d2 < rs * rs:
            npp += 1
            maxov = max(maxov, (rs - math.sqrt(d2)) / data[i][10])

    for key, members in cells.items():
        for a in range(len(members)):
            for b in range(a + 1, len(members)):
                pair(members[a], members[b])
        for (ox, oy, oz) in stencil:
            nb = (key[0] + ox, key[1] + oy, key[2] + oz)
            if periodic:
                nb = (nb[0] % nc[0], nb[1] % nc[1], nb[2] % nc[2])
            other = cells.get(nb)
            if not other:
                continue
            for i in members:
                for j in other:
                    pair(i, j)
    nwall = 0
    if not periodic:
        for d in data:
            x, y, z, r = d[1], d[2], d[3], d[10]
            nwall += (x - x0 < r) + (x1 - x < r) + (y - y0 < r) + (y1 - y < r) + (z - z0 < r) + (z1 - z < r)
    return dict(n=n, ke_trans=ke_t, ke_rot=ke_r, contacts_pp=npp, contacts_wall=nwall,
                max_overlap=maxov, z_mean=zsum / n)


def main():
    args = sys.argv[1:]
    rho = 2500.0
    box = None
    periodic = False
    if "--rho" in args:
        k = args.index("--rho")
        rho = float(args[k + 1])
        del args[k:k + 2]
    if "--box" in args:
        k = args.index("--box")
        box = [(0.0, float(v)) for v in args[k + 1:k + 4]]
        del args[k:k + 4]
    if "--periodic" in args:
        periodic = True
        args.remove("--periodic")
    if len(args) != 1:
        sys.exit(__doc__)
    path = args[0]
    if path.endswith(".h5") or path.endswith(".hdf5"):
        fbox, data, masses = read_h5(path)
    else:
        fbox, data, masses = read_dump(path)
    box = box or fbox
    if box is None:
        sys.exit("analyze.py: no box: pass --box LX LY LZ")
    res = analyze(box, data, masses, rho, periodic)
    print("n=%d ke_trans=%.9e ke_rot=%.9e contacts_pp=%d contacts_wall=%d max_overlap=%.6e z_mean=%.9e"
          % (res["n"], res["ke_trans"], res["ke_rot"], res["contacts_pp"], res["contacts_wall"],
             res["max_overlap"], res["z_mean"]))


if __name__ == "__main__":
    main()
