"""The examples run and their printed checks hold."""

import os
import re
import subprocess
import sys

import pytest

from conftest import pour, run_vedo_sim, write_scenario

EXAMPLES = os.path.join(os.environ.get("VEDO_SOURCE_DIR", ""), "python", "examples")


def example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_restitution_sweep_gives_the_restitution_asked_for():
    rows = re.findall(r"^\s*([0-9.]+)\s+([0-9.]+)$", example("restitution_sweep.py"), re.M)
    assert len(rows) == 5
    for asked, measured in rows:
        # Linear spring-dashpot: the rebound ratio is e up to the time step's error.
        assert float(measured) == pytest.approx(float(asked), abs=0.005)


def test_drag_coupling_reaches_the_stokes_settling_speed():
    out = example("drag_coupling.py")
    sim, stokes = map(float, re.search(r"simulated ([0-9.]+) m/s, Stokes ([0-9.]+)", out).groups())
    assert sim == pytest.approx(stokes, rel=1e-4)  # after 10.8 relaxation times: e^-10.8
    slip, expected = map(float, re.search(r"at most ([0-9.e+-]+) m/s \(shear x settling speed "
                                          r"x tau = ([0-9.e+-]+)\)", out).groups())
    assert slip == pytest.approx(expected, rel=0.02)


def test_postprocess_reads_a_run(tmp_path, vedo_sim):
    path = write_scenario(tmp_path, pour(contacts=True))
    run_vedo_sim(vedo_sim, "run", "--quiet", "--output", str(tmp_path / "r.h5"), str(path))
    out = example("postprocess.py", str(tmp_path / "r.h5"), "-o", str(tmp_path / "f.png"))
    assert "61 bodies, 11 frames" in out and "contacts at the last frame" in out
    assert (tmp_path / "f.png").stat().st_size > 1000
