"""Robust under every allowed action: antagonistic 0/3-bar square waves from 0.5 to 15 Hz and
uniformly random actions, on every law and water the suite offers and a spread of link counts,
run without divergence with the tasks' pressure lag (tau = 0.2 s). Measured without the lag
(docs/suite.md): on the points law 5-15 Hz square waves diverged within 1.9-4.7 s for 3, 5
and 8 links; the episodes here are 5 s."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softsnake_mj import suite

pytestmark = pytest.mark.slow

FREQUENCIES = (0.5, 2.0, 5.0, 8.0, 15.0)  # Hz
LINKS = (2, 3, 5, 8)  # of the suite's [2, 32]: 3, 5, 8 and the coarsest
WATERS = (("points", "law"), ("points", "native"), ("volume", "law"))  # (law, water)
ANTAGONIST = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])  # actuator 1 full, 2 empty, swapped


def _episode(water: tuple[str, str], links: int, policy) -> tuple:
    law, mode = water
    kwargs = {"law": law, "water": mode, "links_per_module": links, "time_limit": 5.0}
    env = suite.load("soft_snake", "swim", task_kwargs={**kwargs, "random": 0})
    ts = env.reset()
    act = [env.physics.data.act.copy()]
    while not ts.last():
        ts = env.step(policy(env))
        assert 0.0 <= ts.reward <= 1.0
        act.append(env.physics.data.act.copy())
    return env, np.array(act)


def _square(f: float):
    return lambda env: (
        ANTAGONIST * (1.0 if math.sin(2 * math.pi * f * env.physics.time()) >= 0 else -1.0)
    )


@pytest.mark.parametrize("links", LINKS)
@pytest.mark.parametrize("water", WATERS, ids=["/".join(w) for w in WATERS])
def test_square_waves_and_random_actions_do_not_diverge(water, links):
    rng = np.random.default_rng(links)
    policies = [_square(f) for f in FREQUENCIES] + [lambda env: rng.uniform(-1.0, 1.0, 6)]
    for policy in policies:
        env, act = _episode(water, links, policy)
        phys = env.physics
        assert np.all(np.isfinite(phys.data.qpos)) and np.all(np.isfinite(phys.data.qvel))
        # Afloat: the CoM within a body radius (12.5 mm) of the surface.
        assert abs(phys.com_position()[2]) < 0.0125
        # The lag bounds the pressure rate: per control step of a held command, at most the
        # exact filter's 1 - exp(-dt / tau) of the full 3 bar range.
        bound = 3.0 * (1.0 - math.exp(-env.control_timestep() / 0.2)) + 1e-12
        assert np.abs(np.diff(act, axis=0)).max() <= bound
