"""``softsnake_mj.rollout``: several scenarios in one batched ``mujoco.rollout`` call give the
samples of ``softsnake_mj.simulate``, bit for bit; what it cannot batch is a clear error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from custom_model import Gait, scenarios
from custom_model.params import WaterParams
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.rollout import rollout

NATIVE = MjcfOptions(water="native")


def _gait(delta: float, duration: float = 0.6):
    return scenarios.gait_scenario("batch", Gait(1.5, 1.5, 4.0, delta), duration=duration)


@pytest.mark.parametrize(
    ("options", "atol", "force_atol"),
    [
        (MjcfOptions(water="native", transient_substeps=1), 0.0, 0.0),
        # the law in MuJoCo's callback, the start refined: no constraint solve; at the derived
        # step the floating snake never needs a split, which a batch cannot take
        (MjcfOptions(), 0.0, 0.0),
        # The refined start is a second rollout call; the native support is actuators (no
        # constraint solve, no warmstart to carry over): the same floats.
        (NATIVE, 0.0, 0.0),
    ],
    ids=["native", "law", "native-refined-start"],
)
def test_batch_reproduces_simulate_bit_for_bit(options, atol, force_atol):
    """Same compiled model, initial state, controls and step count as ``simulate``: every
    sample is the same float (two gaits in one call, on two threads)."""
    batch = [_gait(math.pi / 4), _gait(math.pi / 2)]
    runs = rollout(batch, options, threads=2)
    assert [r.scenario for r in runs] == batch
    for run, scenario in zip(runs, batch, strict=True):
        traj = simulate(scenario, options)
        assert run.ok and np.array_equal(run.t, traj.t)
        s = run.samples()
        for key, value in (("com", traj.com), ("skin", traj.skin), ("bend", traj.bend)):
            np.testing.assert_allclose(s[key], value, rtol=0, atol=atol, err_msg=key)
        np.testing.assert_allclose(s["skin_force"], traj.skin_force, rtol=0, atol=force_atol)
        np.testing.assert_allclose(s["backbone"][:, -1], traj.head, rtol=0, atol=atol)
        tail = run.samples(start=len(run.t) - 3)  # a window: the last three samples only
        np.testing.assert_allclose(tail["com"], traj.com[-3:], rtol=0, atol=atol)


def test_what_cannot_be_batched_is_a_clear_error():
    with pytest.raises(ValueError, match="share one duration"):
        rollout([_gait(0.3), _gait(0.3, duration=0.9)], NATIVE)
    with pytest.raises(ValueError, match="threads must be an integer >= 1"):
        rollout([_gait(0.3)], NATIVE, threads=0)
    assert rollout([], NATIVE) == []


def test_runs_of_one_robot_share_one_compiled_model():
    """Scenarios with equal params and water compile once (``SnakeModel.sibling``), each with
    its own data and gait; another water gets its own model; a sibling of another robot or
    water is a clear error."""
    other = scenarios.gait_scenario(
        "draggy", Gait(1.5, 1.5, 4.0, 0.5), water=WaterParams(drag_coefficient=2.0), duration=0.6
    )
    runs = rollout([_gait(0.3), _gait(0.9), other], NATIVE, threads=1)
    assert runs[0].snake.model is runs[1].snake.model
    assert runs[2].snake.model is not runs[0].snake.model
    assert runs[0].snake.data is not runs[1].snake.data
    assert all(r.ok for r in runs)
    assert not np.array_equal(runs[0].states[-1], runs[1].states[-1])  # their own gaits
    with pytest.raises(ValueError, match="params, water and ground must be this snake's"):
        runs[0].snake.sibling(other)
