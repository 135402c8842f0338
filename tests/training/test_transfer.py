"""The transfer check: the reference replays exactly the commands MuJoCo was given."""

from __future__ import annotations

import math

import numpy as np
import pytest

from custom_model.params import GroundParams, SnakeParams
from softsnake_mj.suite.soft_snake import CRAWL_TARGET_GAITS
from training.policy import PeriodicPolicy, wave_theta
from training.report import write_report
from training.search import TrainConfig, TrainResult
from training.transfer import held, run_transfer


def test_zero_order_hold_is_the_suite_s():
    cmd = np.arange(12.0).reshape(4, 3)
    f = held(np.arange(4) / 30, cmd, 1 / 30)
    np.testing.assert_array_equal(f(0.0), cmd[0])
    np.testing.assert_array_equal(f(1 / 30 - 1e-6), cmd[0])
    np.testing.assert_array_equal(f(1 / 30), cmd[1])  # a step starts at its own time
    np.testing.assert_array_equal(f(10.0), cmd[-1])  # held after the end


@pytest.mark.slow
def test_replay_on_the_reference(tmp_path):
    """A 1 s episode of the omega = 2 rad/s wave: the reference sees the same commands at
    every sample, starts where MuJoCo's chain starts (the same floating start turned by the
    episode's heading) with the same lag (its actual pressures 1.5 bar at t = 0), and its
    path goes the same way (the first second is the start-up surge of both)."""
    cfg = TrainConfig(time_limit=1.0, iterations=1, seed=2)
    policy = PeriodicPolicy(6)
    tr = run_transfer(TrainResult(cfg, wave_theta(policy, 2.0)))
    ref = tr.reference
    assert len(ref.t) == len(tr.t) == 31
    np.testing.assert_array_equal(ref.pressure_command[:-1], tr.command)
    np.testing.assert_allclose(ref.pressure[0], 1.5)
    np.testing.assert_allclose(ref.com[0, :2], tr.mujoco_com[0, :2], atol=2e-3)
    assert SnakeParams().pressure_time_constant == 0.0
    assert ref.metadata["scenario"]["params"]["pressure_time_constant"] == 0.2
    d_mj = tr.mujoco_com[-1, :2] - tr.mujoco_com[0, :2]
    d_ref = ref.com[-1, :2] - ref.com[0, :2]
    cos = d_mj @ d_ref / (np.linalg.norm(d_mj) * np.linalg.norm(d_ref))
    assert cos > math.cos(math.radians(45))
    s = write_report(tmp_path, TrainResult(cfg, wave_theta(policy, 2.0)), tr, {"x": 0.1})
    assert s["transfer"]["transfer_ratio"] > 0
    for name in ("report.json", "report.html", "learning_curve.png", "transfer.png"):
        assert (tmp_path / name).stat().st_size > 100


@pytest.mark.slow
def test_crawl_replays_on_the_reference_crawling():
    """The crawl task's learnt commands replay on the reference crawling on the same ground
    (``Scenario.ground``, the start at rest on it: its contact normal forces carry the weight
    n m g = 2.943 N at t = 0, to the rest equilibrium's 1e-3), and both backends' CoM paths
    go the same way at the same speed. A 1 s episode of the ground's target wave (~16 s of
    CPU: the reference's numpy path at omega = 5 rad/s). Both run the one ground law; what
    differs is the chain's discretisation, measured 0.3 % on this run (transfer ratio 0.997)
    and 0.2 % on gait 2's 13 s crawl (docs/training.md): 5 % bounds it with margin."""
    cfg = TrainConfig(task="crawl", time_limit=1.0, iterations=1, seed=2)
    policy = PeriodicPolicy(6)
    tr = run_transfer(TrainResult(cfg, wave_theta(policy, *CRAWL_TARGET_GAITS["law"])))
    ref = tr.reference
    assert ref.metadata["scenario"]["ground"]["mu_lateral"] == GroundParams().mu_lateral
    assert ref.metadata["scenario"]["water"]["model"] == "none"
    weight = 3 * SnakeParams().module_mass * SnakeParams().gravity
    np.testing.assert_allclose(ref.contact_normal[0].sum(), weight, rtol=1e-3)
    np.testing.assert_array_equal(ref.pressure_command[:-1], tr.command)
    np.testing.assert_allclose(ref.com[0, :2], tr.mujoco_com[0, :2], atol=2e-3)
    d_mj = tr.mujoco_com[-1, :2] - tr.mujoco_com[0, :2]
    d_ref = ref.com[-1, :2] - ref.com[0, :2]
    cos = d_mj @ d_ref / (np.linalg.norm(d_mj) * np.linalg.norm(d_ref))
    assert cos > math.cos(math.radians(45))
    assert abs(tr.summary()["transfer_ratio"] - 1.0) < 0.05
