"""The coupling API: external forces and torques per body, set between steps,
against the closed-form motion under a constant load."""

import numpy as np
import pytest

import vedo


def free_bodies(positions, velocities, end_time=0.01, dt=1.0e-4, first_id=10):
    """Spheres far apart, no fields, no interactions: only the external loads act."""
    return {
        "vedo": 1,
        "plugins": ["spheres"],
        "system": {"dt": dt, "end_time": end_time},
        "models": {"ball": {"shape": "sphere", "radius": 0.01, "density": 1000,
                            "behavior": "mobile"}},
        "objects": [{"model": "ball", "position": list(x), "velocity": list(v), "id": first_id + k}
                    for k, (x, v) in enumerate(zip(positions, velocities))],
    }


X0 = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.5]])
V0 = np.array([[0.1, 0.0, -0.2], [0.0, 0.0, 0.0], [-0.3, 0.2, 0.1]])
F = np.array([[0.0, 0.0, 1.0e-3], [2.0e-3, -1.0e-3, 0.0], [0.0, 0.0, 0.0]])
TQ = np.array([[0.0, 0.0, 1.0e-6], [0.0, 0.0, 0.0], [3.0e-7, 0.0, 0.0]])


@pytest.mark.parametrize("first_id", [10, 10 ** 7])  # dense ids, and ids the copies sort
def test_constant_load_gives_the_closed_form_trajectory(first_id):
    sim = vedo.from_dict(free_bodies(X0, V0, first_id=first_id))
    assert list(sim.ids) == [first_id, first_id + 1, first_id + 2]
    m = sim.masses
    assert np.allclose(m, 1000 * 4 / 3 * np.pi * 0.01 ** 3, rtol=1e-14)
    inertia = 0.4 * m * 0.01 ** 2  # solid sphere
    # Set before the first step: the first half kick already feels it.
    sim.set_external_loads(forces=F, torques=TQ)
    assert np.array_equal(sim.external_forces, F)
    for _ in range(10):
        sim.advance(10)
        t = sim.time
        x = X0 + V0 * t + 0.5 * F / m[:, None] * t * t
        v = V0 + F / m[:, None] * t
        w = TQ / inertia[:, None] * t
        # Velocity Verlet is exact for a constant acceleration: round-off only.
        assert np.allclose(sim.positions, x, rtol=0, atol=1e-14), t
        assert np.allclose(sim.velocities, v, rtol=1e-12, atol=1e-15), t
        assert np.allclose(sim.angular_velocities, w, rtol=1e-12, atol=1e-15), t
        assert np.allclose(sim.forces, F, rtol=0, atol=0)


def test_load_changed_between_steps_and_cleared():
    sim = vedo.from_dict(free_bodies(X0[:1], np.zeros((1, 3))))
    m = sim.masses[0]
    f = np.array([0.0, 0.0, 2.0e-3])
    sim.set_external_load(10, f)
    sim.advance(20)
    t1 = sim.time
    sim.set_external_load(10, -f)  # reversed from t1 on
    sim.advance(30)
    t = sim.time
    a = f / m
    x1, v1 = 0.5 * a * t1 ** 2, a * t1
    x = x1 + v1 * (t - t1) - 0.5 * a * (t - t1) ** 2
    assert np.allclose(sim.positions[0], x, rtol=1e-12, atol=1e-16)
    sim.clear_external_loads()
    v = sim.velocities[0].copy()
    sim.advance(10)
    assert np.allclose(sim.velocities[0], v, rtol=1e-12, atol=1e-18)  # free flight again
    assert not sim.external_forces.any()


def test_bad_loads_raise():
    sim = vedo.from_dict(free_bodies(X0, V0))
    with pytest.raises(ValueError, match=r"external forces: expected shape \(3, 3\).*got \(2, 3\)"):
        sim.set_external_loads(forces=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="external forces: expected an array of numbers"):
        sim.set_external_loads(forces=[["a", "b", "c"]] * 3)
    with pytest.raises(vedo.Error, match="external load: no body has id 99"):
        sim.set_external_load(99, [0, 0, 1])
    with pytest.raises(vedo.Error, match="must be finite"):
        sim.set_external_load(10, [0, 0, np.nan])
    assert not sim.external_forces.any()  # nothing half-applied


def test_a_bad_row_leaves_every_load_as_it_was():
    sim = vedo.from_dict(free_bodies(X0, V0))
    sim.set_external_loads(forces=F)
    bad = F.copy()
    bad[2, 1] = np.inf
    with pytest.raises(vedo.Error, match=r"row 2 \(body id 12\) is not finite"):
        sim.set_external_loads(forces=np.zeros((3, 3)), torques=bad)
    assert np.array_equal(sim.external_forces, F)
