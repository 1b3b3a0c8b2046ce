"""Bad input from Python raises Python exceptions carrying vedo-sim's
messages (file:line:column), never a crash."""

import re

import numpy as np
import pytest

import vedo
from conftest import pour, run_vedo_sim

BAD_SHAPE = "vedo: 1\nplugins: [spheres]\nsystem:\n  dt: 1e-5\n  end_time: 0.1\n" \
            "models:\n  b: {shape: shpere, radius: 1}\n"


def same_message(got, expected):
    """Equal, but for the plugin search path a missing plugin lists: the
    folder "beside the binary" is beside the interpreter for the module."""
    path = re.compile(r"not found in the plugin path \([^)]*\)")
    return path.sub("not found in the plugin path (...)", got) == \
        path.sub("not found in the plugin path (...)", expected)


def vedo_sim_error(vedo_sim, path):
    p = run_vedo_sim(vedo_sim, "run", "--quiet", str(path), check=False)
    assert p.returncode == 1
    m = re.match(r"vedo-sim: (?:plugin )?error: (.*)", p.stderr.strip().splitlines()[-1])
    return m.group(1)


@pytest.mark.parametrize("text", [
    BAD_SHAPE,
    "vedo: 1\nplugins: [spheres, nosuch]\nsystem: {dt: 1e-5, end_time: 1}\n",
    "vedo: 1\nsystem: {dt: 1e-5, end_time: 1\n",
    "vedo: 1\nplugins: [spheres]\nsystem: {dt: -1, end_time: 1}\n",
])
def test_file_errors_match_vedo_sim(tmp_path, vedo_sim, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    expected = vedo_sim_error(vedo_sim, path)
    with pytest.raises(vedo.InputError) as e:
        vedo.load(path)
    assert same_message(str(e.value), expected)
    assert e.value.file == str(path) and e.value.line > 0 and e.value.column > 0
    assert str(e.value) == f"{path}:{e.value.line}:{e.value.column}: {e.value.message}"
    # The same text given as a string names <string>.
    with pytest.raises(vedo.InputError) as e2:
        vedo.from_yaml(text)
    assert same_message(str(e2.value), expected.replace(str(path), "<string>", 1))


def test_dict_errors_point_into_its_yaml():
    scenario = pour()
    scenario["interactions"][0]["params"]["restitution"] = 1.5
    with pytest.raises(vedo.InputError) as e:
        vedo.from_dict(scenario)
    assert e.value.file == "<dict>"
    assert "restitution" in e.value.message
    line = vedo.to_yaml(scenario).splitlines()[e.value.line - 1]
    assert "restitution: 1.5" in line


def test_unreadable_inputs():
    with pytest.raises(vedo.InputError, match="no-such.yaml: cannot open the scenario file"):
        vedo.load("no-such.yaml")
    with pytest.raises(TypeError, match="cannot write a set as YAML"):
        vedo.from_dict({"vedo": 1, "plugins": {"spheres"}})
    with pytest.raises(TypeError, match="expected a dict, a path or YAML text"):
        vedo.load(42)


def test_a_blow_up_raises_and_spends_the_simulation(tmp_path):
    scenario = pour(n=60)
    scenario["system"]["dt"] = 2.0e-3  # far too large for the stiffness
    sim = vedo.from_dict(scenario)
    with pytest.raises(vedo.SimulationFault, match="the run blew up|overlap"):
        sim.run(output=tmp_path / "blown.h5")
    with pytest.raises(vedo.Error, match="this simulation stopped"):
        sim.advance(1)
    with vedo.Results(tmp_path / "blown.h5") as r:  # the frames before it stay readable
        assert len(r) >= 1


def test_a_failing_callback_propagates_and_the_file_is_closed(tmp_path):
    sim = vedo.from_dict(pour())

    def boom(s):
        raise RuntimeError(f"stop at {s.step}")

    with pytest.raises(RuntimeError, match="stop at 50"):
        sim.run(output=tmp_path / "cb.h5", callback=boom, every=50)
    assert sim.step == 50
    sim.advance(10)  # the state is complete: stepping goes on
    with vedo.Results(tmp_path / "cb.h5") as r:
        assert r.series["step"][0] == 0
    with pytest.raises(ValueError, match="every must be >= 1"):
        sim.run(output=False, callback=boom, every=0)


def test_results_refuse_other_files(tmp_path):
    (tmp_path / "x.h5").write_bytes(b"not hdf5")
    with pytest.raises(OSError, match="not a readable HDF5 result file"):
        vedo.Results(tmp_path / "x.h5")
    import h5py
    with h5py.File(tmp_path / "y.h5", "w") as f:
        f["a"] = np.zeros(3)
    with pytest.raises(ValueError, match="not a vedo result file"):
        vedo.Results(tmp_path / "y.h5")
