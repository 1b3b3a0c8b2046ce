#!/usr/bin/python3
"""A parameter sweep in a few lines: a bead thrown at a floor with the
restitution of the contact law set from 0.1 to 0.9; the measured ratio of
rebound to impact speed against the one asked for.

    PYTHONPATH=build/python python/examples/restitution_sweep.py
"""
import vedo


def drop(e):
    return {"vedo": 1, "plugins": ["spheres", "walls", "contact-laws"],
            "system": {"dt": 1.0e-6, "end_time": 2.0e-3},  # no gravity: speeds stay put off contact
            "models": {"bead": {"shape": "sphere", "radius": 1.0e-3, "density": 2500, "group": "beads"},
                       "floor": {"shape": "plane", "behavior": "fixed", "group": "walls"}},
            "objects": [{"model": "bead", "position": [0, 0, 1.2e-3], "velocity": [0, 0, -0.5]},
                        {"model": "floor", "position": [0, 0, 0]}],
            "interactions": [{"between": ["beads", "walls"], "solver": "spring-dashpot-friction",
                              "params": {"kn": 1.0e3, "restitution": e, "friction": 0}}]}


print("restitution   rebound/impact speed")
for e in (0.1, 0.3, 0.5, 0.7, 0.9):
    sim = vedo.from_dict(drop(e))
    vz = []  # the bead's vertical velocity after every step
    sim.run(output=False, callback=lambda s: vz.append(s.velocities[0, 2]), every=1)
    impact, rebound = vz[0], vz[-1]  # before and well after the contact
    print(f"{e:11.2f}   {rebound / -impact:.4f}")
