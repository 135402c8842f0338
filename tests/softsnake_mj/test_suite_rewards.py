"""The tasks reward swimming, not exploiting: a seeded random policy earns under 10 % of the
maximum return (one reward per step) on every law and water, each law's fastest serpentine wave
(its target speed's) most of it, and the rate factor takes a jerky command's reward away. Full
default episodes (30 s, 900 control steps)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from custom_model.conventions import wave_pressures
from softsnake_mj import suite
from softsnake_mj.suite.soft_snake import TARGET_GAITS, TARGET_SPEEDS, rate_factor

pytestmark = pytest.mark.slow


def episode_fraction(env, policy) -> float:
    """Return / maximum return (the number of steps) of one episode."""
    ts, total, n = env.reset(), 0.0, 0
    while not ts.last():
        ts = env.step(policy(env))
        total += ts.reward
        n += 1
    return total / n


def _random(seed: int):
    rng = np.random.default_rng(seed)
    return lambda env: rng.uniform(-1.0, 1.0, 6)


def _wave(omega: float, delta: float = math.pi / 8):
    """SPEC 5's serpentine wave (1.5 +- 1.5 bar) at omega [rad/s], phase lag delta [rad]."""

    def policy(env):
        t = np.array([env.physics.time()])
        p = wave_pressures(t, 3, 1.5, 1.5, omega, delta, 0.0)[0]
        return env.task.action_from_pressures(p)

    return policy


@pytest.mark.parametrize(
    ("law", "water"), [("points", "law"), ("points", "native"), ("volume", "law")]
)
@pytest.mark.parametrize("task", ["swim", "swim_to_target"])
def test_random_policy_earns_under_ten_percent(task, law, water):
    """Measured (docs/suite.md, seeds 0-19, volume 0-15): mean 3.0 % (max 6.0 %) on the points
    law and its native water's swim, 4.0 % (max 8.8 %) on swim_to_target; the volume law 1.1 %
    (max 3.7 %) and 0.6 %. The bound is 10 %."""
    kwargs = {"random": 1, "law": law, "water": water}
    env = suite.load("soft_snake", task, task_kwargs=kwargs)
    assert episode_fraction(env, _random(1)) < 0.10


@pytest.mark.parametrize("law", ["points", "volume"])
def test_good_gaits_earn_what_random_actions_cannot(law):
    """Each law's target speed is its fastest wave's (TARGET_GAITS: "points" omega = 2 rad/s,
    delta = pi/8, 5.6 mm/s; "volume" omega = 5 rad/s, delta = pi/2, 168 mm/s), on the law
    water: that wave earns most of the maximum; gait 1 (omega = 0.5 rad/s, delta = pi/8) a
    fraction of it, still more than random actions."""
    kwargs = {"random": 0, "heading_range": 0.0, "law": law, "water": "law"}
    env = suite.load("soft_snake", "swim", task_kwargs=kwargs)
    assert env.task.target_speed == TARGET_SPEEDS[(law, "law")]
    fast, gait1 = (
        episode_fraction(env, _wave(*TARGET_GAITS[law])),
        episode_fraction(env, _wave(0.5)),
    )
    rand = episode_fraction(env, _random(0))
    assert fast > 0.7
    assert rand < gait1 < fast


def test_rate_factor_prices_jerk():
    assert rate_factor(np.zeros(6)) == 1.0
    assert rate_factor(np.full(6, 2.0)) == 0.0  # full-range bang-bang every step
    assert math.isclose(rate_factor(np.array([1.0, -1.0, 0, 0, 0, 0])), 1 - 2 / 12)
