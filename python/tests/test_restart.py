"""Checkpoints from Python: a run written with output: {checkpoint: true}
restarted with vedo.restart continues bit for bit (as vedo-sim run --restart)."""

import numpy as np
import pytest

import vedo
from conftest import pour, run_vedo_sim, write_scenario


def test_restart_continues_bit_for_bit(tmp_path, vedo_sim):
    scenario = pour(checkpoint=True)
    whole = vedo.from_dict(scenario)
    whole.run(output=tmp_path / "whole.h5")
    # Restart from frame 4 (step 400) and run to the end.
    again = vedo.restart(tmp_path / "whole.h5", frame=4)
    assert again.restart_frame == 4 and again.step == 400
    again.run(output=tmp_path / "again.h5")
    assert np.array_equal(again.positions, whole.positions)
    assert np.array_equal(again.angular_velocities, whole.angular_velocities)
    # vedo-sim restarts the file Python wrote, to the same end state.
    run_vedo_sim(vedo_sim, "run", "--quiet", "--restart", str(tmp_path / "whole.h5"),
                 "--restart-frame", "4", "--output", str(tmp_path / "cli.h5"))
    with vedo.Results(tmp_path / "cli.h5") as r:
        assert np.array_equal(r.frame(-1)["position"], whole.positions)


def test_restart_errors(tmp_path):
    sim = vedo.from_dict(pour())
    sim.run(output=tmp_path / "plain.h5")
    with pytest.raises(vedo.InputError, match="plain.h5"):
        vedo.restart(tmp_path / "plain.h5")
    with pytest.raises(vedo.InputError, match="missing.h5"):
        vedo.restart(tmp_path / "missing.h5")
