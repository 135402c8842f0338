"""The Gymnasium environments: registration, the env checker, seeding, rendering."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from softsnake_mj.gym import ENV_IDS, FLAT_ENV_IDS, SoftSnakeEnv  # noqa: E402

SMALL = (160, 120)
KWARGS = {"task_kwargs": {"time_limit": 0.3}, "size": SMALL}


@pytest.mark.slow
@pytest.mark.parametrize("env_id", sorted(ENV_IDS) + sorted(FLAT_ENV_IDS))
def test_check_env_passes(env_id):
    env = gymnasium.make(env_id, render_mode="rgb_array", **KWARGS)
    assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)
    with warnings.catch_warnings():
        # The checker's advice on infinite observation bounds does not fit unbounded
        # velocities; errors still raise.
        warnings.simplefilter("ignore", UserWarning)
        check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize("env_id", sorted(ENV_IDS))
def test_rgb_array_rendering_and_episode_end(env_id):
    env = gymnasium.make(env_id, render_mode="rgb_array", **KWARGS)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    frame = env.render()
    assert frame.shape == (SMALL[1], SMALL[0], 3) and frame.dtype == np.uint8
    steps, truncated, terminated = 0, False, False
    while not (truncated or terminated):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert 0.0 <= reward <= 1.0 and env.observation_space.contains(obs)
        steps += 1
    assert truncated and not terminated and steps == 9  # 0.3 s at 30 Hz
    assert np.any(env.render() != frame)
    env.close()


def test_same_seed_same_episode_bit_for_bit():
    def episode(seed: int) -> list:
        env = SoftSnakeEnv("swim_to_target", task_kwargs={"time_limit": 0.5})
        env.action_space.seed(0)
        out = [env.reset(seed=seed)[0]]
        done = False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
            out.append((obs, reward))
            done = terminated or truncated
        env.close()
        return out

    a, b, c = episode(5), episode(5), episode(6)
    assert len(a) == len(b) == 16
    for x, y in zip(a[1:], b[1:], strict=True):
        assert x[1] == y[1]
        assert all(np.array_equal(x[0][k], y[0][k]) for k in x[0])
    assert not np.array_equal(a[0]["to_target"], c[0]["to_target"])


def test_bad_render_mode_is_a_clear_error():
    with pytest.raises(ValueError, match="render_mode must be None or one of"):
        SoftSnakeEnv("swim", render_mode="human")
    with pytest.raises(ValueError, match="on_divergence must be one of"):
        SoftSnakeEnv("swim", on_divergence="ignore")
    env = SoftSnakeEnv("swim", task_kwargs={"time_limit": 0.1})
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="render_mode=None"):
        assert env.render() is None  # no render mode: nothing drawn (Gymnasium's convention)
    env.close()
