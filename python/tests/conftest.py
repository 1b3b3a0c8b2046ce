"""Shared fixtures: the vedo-sim binary and small scenarios as dicts.

ctest sets PYTHONPATH (the built package), VEDO_SIM and VEDO_SOURCE_DIR."""

import os
import subprocess

import pytest

import vedo


@pytest.fixture(scope="session")
def vedo_sim():
    path = os.environ.get("VEDO_SIM")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("VEDO_SIM must name the vedo-sim binary (ctest sets it)")
    return path


def run_vedo_sim(vedo_sim, *args, check=True):
    p = subprocess.run([vedo_sim, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"vedo-sim {' '.join(args)} exited {p.returncode}:\n{p.stderr}")
    return p


def pour(n=60, end_time=0.02, every=0.002, restitution=0.5, **output):
    """Beads poured into a box with friction: contacts between beads and with
    walls, rebuilds and re-sorting within a few hundred steps."""
    return {
        "vedo": 1,
        "plugins": ["spheres", "walls", "contact-laws"],
        "system": {
            "dt": 2.0e-5,
            "end_time": end_time,
            "output": {"every": every, **output},
            "fields": [{"type": "gravity", "g": [0, 0, -9.81]}],
            "skin": 1.0e-4,
        },
        "models": {
            "bead": {"shape": "sphere", "radius": 1.0e-3, "density": 2500,
                     "behavior": "mobile", "group": "beads"},
            "floor": {"shape": "plane", "behavior": "fixed", "group": "walls", "density": 0},
        },
        "objects": [
            {"random_fill": {"models": [{"model": "bead", "count": n}],
                             "box": {"lo": [-0.006, -0.006, 0.001], "hi": [0.006, 0.006, 0.012]},
                             "seed": 3}},
            {"model": "floor", "position": [0, 0, 0]},
        ],
        "interactions": [
            {"between": ["beads", "beads"], "solver": "hertz-mindlin",
             "params": {"youngs_modulus": 5.0e6, "poisson_ratio": 0.3,
                        "restitution": restitution, "friction": 0.5}},
            {"between": ["beads", "walls"], "solver": "hertz-mindlin",
             "params": {"youngs_modulus": 5.0e6, "poisson_ratio": 0.3,
                        "restitution": restitution, "friction": 0.5}},
        ],
    }


def write_scenario(tmp_path, scenario, name="scenario.yaml"):
    path = tmp_path / name
    path.write_text(vedo.to_yaml(scenario))
    return path
