#!/usr/bin/python3
"""Post-processing a result file (of vedo-sim or Simulation.run) with NumPy:
the energy series, the last frame's speeds and packing height, the
measurements with their units, and the contact forces if the run kept them;
a figure of the energies and the force distribution.

    PYTHONPATH=build/python python/examples/postprocess.py quickstart.h5 [-o figure.png]
"""
import argparse

import numpy as np

import vedo

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("result", help="a vedo result file (.h5)")
p.add_argument("-o", "--figure", help="write a figure (PNG) of the energies and contact forces")
a = p.parse_args()

with vedo.Results(a.result) as r:
    s = r.series
    print(f"{a.result}: {len(r.ids)} bodies, {len(r)} frames, t = {s['time'][0]:g} .. "
          f"{s['time'][-1]:g} {s.units['time']}")
    for name in ("kinetic_translational", "kinetic_rotational", "potential", "elastic",
                 "dissipated"):
        print(f"  {name:22s} {s[name][0]:12.5g} -> {s[name][-1]:12.5g} {s.units[name]}")

    last = r.frame(-1)
    mobile = r.static["mass"] > 0
    speed = np.linalg.norm(last["velocity"][mobile], axis=1)
    z = last["position"][mobile, 2]
    print(f"  last frame (t = {last.attrs['time']:g} s): speed median {np.nanmedian(speed):.4g}, "
          f"max {np.nanmax(speed):.4g} {r.frames.units['velocity']}; "
          f"top of the bodies {np.nanmax(z + r.static['radius'][mobile]):.4g} m")

    for name, m in r.measurements.items():
        cols = ", ".join(f"{c} [{m.units[c]}]" for c in m.names if c != "time")
        print(f"  measurement {name} ({m.attrs.get('type')}): {cols}")

    forces = None
    if r.has_contacts:
        c = r.contacts(-1)
        forces = np.linalg.norm(c["force"], axis=1)
        print(f"  contacts at the last frame: {len(forces)}, mean force {forces.mean():.4g} N, "
              f"max {forces.max():.4g} N")

    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2 if forces is not None else 1, figsize=(10, 4), squeeze=False)
        for name in ("kinetic_translational", "potential", "elastic", "dissipated"):
            ax[0, 0].plot(s["time"], s[name], label=name)
        ax[0, 0].set_xlabel(f"time ({s.units['time']})")
        ax[0, 0].set_ylabel("energy (J)")
        ax[0, 0].legend()
        if forces is not None and len(forces):
            mean = forces.mean()
            ax[0, 1].hist(forces / mean, bins=40, density=True)
            ax[0, 1].set_yscale("log")
            ax[0, 1].set_xlabel("contact force / mean")
            ax[0, 1].set_ylabel("probability density")
        fig.tight_layout()
        fig.savefig(a.figure, dpi=120)
        print(f"  figure: {a.figure}")
