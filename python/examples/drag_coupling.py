#!/usr/bin/python3
"""One-way coupling: beads settle through a viscous fluid whose velocity is a
prescribed field (a horizontal shear flow u = (S z, 0, 0)); each step the
Stokes drag F = 3 pi mu d (u(x) - v) is computed from the beads' positions
and velocities and pushed in through the coupling API.

Checks itself against the closed form: every bead reaches the Stokes settling
speed m g / (3 pi mu d) and drifts with the fluid at its height.

    PYTHONPATH=build/python python/examples/drag_coupling.py
"""
import numpy as np

import vedo

mu, radius, density, shear = 0.1, 1.0e-3, 2500.0, 2.0  # Pa s, m, kg/m^3, 1/s
g = 9.81
scenario = {
    "vedo": 1, "plugins": ["spheres"],
    "system": {"dt": 2.0e-5, "end_time": 0.06, "fields": [{"type": "gravity", "g": [0, 0, -g]}]},
    "models": {"bead": {"shape": "sphere", "radius": radius, "density": density}},
    # Far enough apart never to touch (no interactions are declared anyway).
    "objects": [{"lattice": {"model": "bead", "type": "sc", "origin": [0, 0, 0.01],
                             "spacing": 4 * radius, "count": [5, 5, 4]}}],
}


def fluid_velocity(x):
    u = np.zeros_like(x)
    u[:, 0] = shear * x[:, 2]
    return u


sim = vedo.from_dict(scenario)
drag = 3 * np.pi * mu * 2 * radius  # Stokes: F = drag (u - v)
while sim.step < sim.total_steps:
    x, v = sim.positions, sim.velocities
    sim.set_external_loads(forces=drag * (fluid_velocity(x) - v))
    sim.advance(1)

m = sim.masses[0]
x, v = sim.positions, sim.velocities
tau = m / drag
print(f"{len(sim)} beads, relaxation time m / (3 pi mu d) = {tau * 1e3:.2f} ms, "
      f"run {sim.time / tau:.1f} of them")
print(f"settling speed: simulated {-v[:, 2].mean():.6f} m/s, Stokes {m * g / drag:.6f} m/s")
lag = np.abs(v[:, 0] - fluid_velocity(x)[:, 0]).max()
print(f"horizontal slip against the fluid at each bead's height: at most {lag:.2e} m/s "
      f"(shear x settling speed x tau = {shear * m * g / drag * tau:.2e})")
