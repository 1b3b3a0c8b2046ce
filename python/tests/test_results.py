"""vedo.Results gives the values h5py reads, with names and units."""

import h5py
import numpy as np
import pytest

import vedo
from conftest import pour, run_vedo_sim, write_scenario


@pytest.fixture(scope="module")
def result_file(tmp_path_factory, vedo_sim):
    tmp = tmp_path_factory.mktemp("results")
    scenario = pour(contacts=True)
    scenario["measurements"] = {
        "below": {"type": "plane-passage", "group": "beads", "point": [0, 0, 0.004],
                  "normal": [0, 0, -1], "fraction": 0.5},
        "agitation": {"type": "granular-temperature", "group": "beads"},
        "grid": {"type": "grid-average", "group": "beads", "lo": [-0.006, -0.006, 0],
                 "hi": [0.006, 0.006, 0.012], "cells": [2, 1, 3]},
    }
    path = write_scenario(tmp, scenario)
    out = tmp / "run.h5"
    run_vedo_sim(vedo_sim, "run", "--quiet", "--output", str(out), str(path))
    return out


def test_series_frames_and_static(result_file):
    with vedo.Results(result_file) as r, h5py.File(result_file, "r") as f:
        assert len(r) == f["series/time"].shape[0] == 11
        for name, d in f["series"].items():
            assert np.array_equal(r.series[name], d[()])
            assert r.series.units[name] == d.attrs["unit"]
        assert r.series.units["time"] == "s" and r.series.units["kinetic_translational"] == "J"
        for name in ("position", "velocity", "angular_velocity", "orientation"):
            assert np.array_equal(r.frames[name], f["frames"][name][()])
            assert np.array_equal(r.frame(-1)[name], f["frames"][name][-1])
        assert r.frames.units["velocity"] == "m/s"
        assert r.frame(3).attrs == {"time": f["series/time"][3], "step": f["series/step"][3]}
        assert np.array_equal(r.ids, f["static/id"][()])
        assert np.array_equal(r.static["mass"], f["static/mass"][()])
        assert r.static.units["radius"] == "m"
        assert r.names("group") == ["beads", "walls"]
        assert "random_fill" in r.scenario
        with pytest.raises(IndexError, match="frame 11 out of range"):
            r.frame(11)


def test_measurements(result_file):
    with vedo.Results(result_file) as r, h5py.File(result_file, "r") as f:
        ms = r.measurements
        assert set(ms) == {"below", "agitation", "grid"}
        for name, table in ms.items():
            g = f["measurements"][name]
            assert table.names == list(g.keys())
            for col, d in g.items():
                assert np.array_equal(table[col], d[()]), (name, col)
                assert table.units[col] == d.attrs["unit"]
            assert table.attrs["type"] == g.attrs["type"]
        assert ms["below"]["time"].shape == (11,)
        assert ms["grid"].units["time"] == "s"
        assert any(v.ndim == 5 or v.ndim == 4 for v in ms["grid"].values())  # [T, nx, ny, nz(, 6)]


def test_contacts(result_file):
    with vedo.Results(result_file) as r, h5py.File(result_file, "r") as f:
        counts = r.contact_counts()
        assert np.array_equal(counts, f["contacts/count"][()])
        assert counts[-1] > 0
        k = len(r) - 1
        c = r.contacts(k)
        lo = f["contacts/offset"][k]
        for name in ("body_ids", "rows", "group", "point", "normal", "force", "overlap"):
            assert np.array_equal(c[name], f["contacts"][name][lo:lo + counts[k]])
        assert c["force"].shape == (counts[k], 3) and c.units["force"] == "N"
        # The rows point into the frames: both bodies of a bead-bead contact are beads.
        assert (c["rows"] < len(r.ids)).all()


def test_python_run_reads_back(tmp_path):
    sim = vedo.from_dict(pour())
    sim.run(output=tmp_path / "py.h5")
    with vedo.Results(tmp_path / "py.h5") as r:
        assert np.array_equal(r.frame(-1)["position"], sim.positions)
        assert np.isclose(r.series["kinetic_translational"][-1],
                          sim.energies()["kinetic_translational"], rtol=1e-12)
