"""simulate(): outputs, persistence, loud failures and the swimming studies."""

import dataclasses
import math

import numpy as np
import pytest

from custom_model import (
    Gait,
    Scenario,
    SimulationError,
    SnakeParams,
    Trajectory,
    WaterParams,
    scenarios,
    simulate,
)
from custom_model.trajectory import ARRAY_FIELDS


@pytest.fixture(scope="module")
def short_gait1():
    return simulate(scenarios.gait1(duration=2.0))


def test_trajectory_has_every_field_at_30_hz(short_gait1):
    tr = short_gait1
    T = 61
    shapes = {
        "t": (T,),
        "com": (T, 3),
        "head": (T, 3),
        "tail": (T, 3),
        "backbone": (T, 31, 3),
        "bend": (T, 3),
        "extension": (T, 3),
        "pressure": (T, 6),
        "skin": (T, 310, 3),
        "skin_force": (T, 310, 3),
        "submerged": (T, 310),
    }
    for name, shape in shapes.items():
        assert getattr(tr, name).shape == shape, name
    np.testing.assert_allclose(np.diff(tr.t), 1 / 30)
    assert tr.backend == "reference"
    np.testing.assert_allclose(tr.head, tr.backbone[:, -1])
    # The skin surrounds the backbone at distance r.
    dist = np.linalg.norm(tr.skin.reshape(T, 31, 10, 3) - tr.backbone[:, :, None], axis=-1)
    np.testing.assert_allclose(dist, 0.0125, rtol=1e-12)
    # Forces only on submerged points.
    assert np.all(tr.skin_force[~tr.submerged] == 0)
    assert tr.metadata["solver"]["method"] == "BDF"
    # The keys (and their order) reports have always stored for the reference's solver.
    assert list(tr.metadata["solver"]) == [
        "method",
        "rtol",
        "atol",
        "n_quad",
        "series_terms",
        "nfev",
        "njev",
        "nlu",
        "wall_s",
        "realtime_factor",
        "n_steps",  # appended by the compiled path: its step count, and which path ran
        "path",
    ]


def test_save_load_round_trip(tmp_path, short_gait1):
    path = short_gait1.save(tmp_path / "run.npz")
    back = Trajectory.load(path)
    for name in ARRAY_FIELDS:
        np.testing.assert_array_equal(getattr(back, name), getattr(short_gait1, name))
    assert back.metadata["scenario"]["name"] == "gait1"
    assert back.metadata["scenario"]["params"]["stiffness"] == 1900.0
    assert not list(tmp_path.glob("*.tmp"))  # atomic write leaves nothing behind


def test_trajectory_rejects_nan(short_gait1):
    fields = {name: getattr(short_gait1, name).copy() for name in ARRAY_FIELDS}
    fields["com"][3, 1] = np.nan
    with pytest.raises(ValueError, match="com contains non-finite"):
        Trajectory(**fields, backend="reference")


def test_euler_singularity_is_a_loud_error_with_its_time():
    """A pitch rate of 5 rad/s with nothing to stop it reaches beta = pi/2 at t ~ pi/10 s."""
    qd0 = np.zeros(12)
    qd0[4] = 5.0
    s = Scenario(
        "tumble", SnakeParams(gravity=0.0), WaterParams(model="none"), duration=1.0, qd0=tuple(qd0)
    )
    with pytest.raises(SimulationError, match="Euler singularity") as info:
        simulate(s)
    assert info.value.t == pytest.approx(math.pi / 10, abs=0.02)
    assert "at t = 0.3" in str(info.value)


def test_bad_pressure_function_fails_at_its_time():
    def pressures(t):
        return [1.0] * 5 + [1.0 if t < 0.5 else 9.0]

    with pytest.raises(ValueError, match="outside the allowed range"):
        simulate(Scenario("bad", gait=Gait.from_function(pressures), duration=1.0))


@pytest.mark.slow
def test_mirror_gait_mirrors_the_swim():
    """Swapping the two actuators of every module reflects the snake about the x-z plane."""
    s = scenarios.gait1(duration=6.0)
    g = s.gait
    mirrored = Gait.from_function(
        lambda t: g.pressures(t, 3, 3.0).reshape(3, 2)[:, ::-1].reshape(-1)
    )
    a = simulate(s)
    b = simulate(dataclasses.replace(s, gait=mirrored))
    assert np.abs(a.com[:, 1]).max() > 1e-3  # it does move sideways
    np.testing.assert_allclose(b.com[:, 0], a.com[:, 0], atol=1e-7)
    np.testing.assert_allclose(b.com[:, 1], -a.com[:, 1], atol=1e-7)
    np.testing.assert_allclose(b.bend, -a.bend, atol=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["gait1", "gait2"])
def test_gait_studies_swim(name):
    """The paper's gait studies, full length: the travelling wave propels the snake."""
    s = scenarios.by_name(name)
    tr = simulate(s)
    speed = tr.swimming_speed(s.gait.period)
    assert 1e-4 < speed < 0.1  # m/s: propelled, and far below the wave's own speed
    assert np.abs(tr.water_force[:, 2].mean() - s.params.weight) < 0.01 * s.params.weight
    assert (
        np.abs(tr.bend).max() < 2.7
    )  # |phi| stays below the static maximum 0.065 / (2 r) = 2.6 rad + 4 %


def test_ramped_gait_runs_and_starts_at_the_mean():
    """A faded-in gait: the reference applies the ramped wave (pressures reported at the output
    times are the formula's), starting from the equilibrium's mean pressure."""
    from custom_model.conventions import wave_pressures
    from custom_model.gaits import GAIT1

    gait = dataclasses.replace(GAIT1, ramp_time=0.5)
    s = scenarios.gait_scenario("ramped", gait, duration=0.6)
    tr = simulate(s)
    g = gait
    expect = wave_pressures(tr.t, 3, g.amplitude, g.offset, g.omega, g.delta, g.ramp_time)
    np.testing.assert_array_equal(tr.pressure, expect)
    np.testing.assert_array_equal(tr.pressure[0], np.full(6, g.offset))
    assert tr.metadata["scenario"]["gait"]["ramp_time"] == 0.5
