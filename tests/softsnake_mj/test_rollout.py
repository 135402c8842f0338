"""``softsnake_mj.rollout``: several scenarios in one batched ``mujoco.rollout`` call give the
samples of ``softsnake_mj.simulate``, bit for bit; what it cannot batch is a clear error."""

from __future__ import annotations

import math

import numpy as np
import pytest

from custom_model import Gait, scenarios
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.rollout import rollout

NATIVE = MjcfOptions(water="native")


def _gait(delta: float, duration: float = 0.6):
    return scenarios.gait_scenario("batch", Gait(1.5, 1.5, 4.0, delta), duration=duration)


@pytest.mark.parametrize(
    ("options", "atol", "force_atol"),
    [
        (MjcfOptions(water="native", transient_substeps=1), 0.0, 0.0),
        (MjcfOptions(), 0.0, 0.0),  # the points plugin, the start refined: no constraint solve
        # The refined start is a second rollout call, which cannot carry the contact solver's
        # warmstart over, and a sample's native forces are re-solved from another warmstart:
        # states within round-off (measured 2e-13 m), contact forces within the CG solver's
        # convergence (measured 2e-4 N of ~0.05 N per point).
        (NATIVE, 1e-12, 1e-3),
    ],
    ids=["native", "points-plugin", "native-refined-start"],
)
def test_batch_reproduces_simulate_bit_for_bit(options, atol, force_atol):
    """Same compiled model, initial state, controls and step count as ``simulate``: every
    sample is the same float (two gaits in one call, on two threads), but for the refined
    start of a model with contacts (the parameters)."""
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
    with pytest.raises(ValueError, match=r"options.water must be one of \('native', 'none'\)"):
        rollout([_gait(0.3)], MjcfOptions(water="points", law_path="numpy"))
    with pytest.raises(ValueError, match="share one duration"):
        rollout([_gait(0.3), _gait(0.3, duration=0.9)], NATIVE)
    with pytest.raises(ValueError, match="threads must be an integer >= 1"):
        rollout([_gait(0.3)], NATIVE, threads=0)
    assert rollout([], NATIVE) == []
