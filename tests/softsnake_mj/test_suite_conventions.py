"""dm_control's own suite contract (``dm_control/suite/suite_test.py``), adapted to the
soft-snake suite: constants and tags, named components, two cameras, the specs of benchmarking
tasks (actions in [-1, 1], rewards in [0, 1]), determinism, reward visualisation, environment
kwargs, unshared observation arrays, no constant observation elements, randomised initial
states visible in the observations. Episodes are shortened (the contract's random-policy runs
are 10 steps x 5 episodes; the constant-element check 2 x 200 steps instead of 2 x 1000)."""

from __future__ import annotations

from unittest import mock

import numpy as np
import pytest
from dm_control.rl import control

from softsnake_mj import suite

TASKS = list(suite.ALL_TASKS)


def uniform_random_policy(action_spec, random=None):
    rng = np.random.RandomState(random)
    return lambda time_step: rng.uniform(action_spec.minimum, action_spec.maximum)


def step_environment(env, policy, num_episodes=5, max_steps_per_episode=10):
    for _ in range(num_episodes):
        step_count = 0
        time_step = env.reset()
        yield time_step
        while not time_step.last():
            time_step = env.step(policy(time_step))
            step_count += 1
            yield time_step
            if step_count >= max_steps_per_episode:
                break


def make_trajectory(domain, task, seed, **kwargs):
    env = suite.load(domain, task, task_kwargs={"random": seed})
    return step_environment(env, uniform_random_policy(env.action_spec(), random=seed), **kwargs)


def test_constants():
    num_tasks = sum(len(tasks) for tasks in suite.TASKS_BY_DOMAIN.values())
    assert len(suite.ALL_TASKS) == num_tasks
    assert set(suite.BENCHMARKING) | set(suite.EXTRA) == set(suite.ALL_TASKS)
    assert set(suite.REWARD_VIZ) | set(suite.NO_REWARD_VIZ) == set(suite.ALL_TASKS)


@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_components_have_names(domain, task):
    model = suite.load(domain, task).physics.model
    kinds = [
        ("body", "nbody"),
        ("joint", "njnt"),
        ("geom", "ngeom"),
        ("site", "nsite"),
        ("camera", "ncam"),
        ("light", "nlight"),
        ("mesh", "nmesh"),
        ("hfield", "nhfield"),
        ("texture", "ntex"),
        ("material", "nmat"),
        ("equality", "neq"),
        ("tendon", "ntendon"),
        ("actuator", "nu"),
        ("sensor", "nsensor"),
        ("numeric", "nnumeric"),
        ("text", "ntext"),
        ("tuple", "ntuple"),
    ]
    for kind, size in kinds:
        for idx in range(getattr(model, size)):
            assert model.id2name(idx, kind) != "", f"unnamed {kind} {idx}"
    assert model.nlight >= 1  # the scene is lit by a named light, not the headlight only
    assert model.ncam >= 2


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_task_conforms_to_spec(domain, task):
    env = suite.load(domain, task)
    obs_spec, action_spec = env.observation_spec(), env.action_spec()
    if (domain, task) in suite.BENCHMARKING:
        assert np.all(action_spec.minimum == -1.0) and np.all(action_spec.maximum == 1.0)
    for ts in step_environment(env, uniform_random_policy(action_spec)):
        obs = dict(ts.observation)
        for name, spec in obs_spec.items():
            arr = obs.pop(name)
            assert arr.shape == spec.shape and arr.dtype == spec.dtype, name
            assert np.all(np.isfinite(arr)), name
        assert not obs
        if ts.first():
            assert ts.reward is None and ts.discount is None
        else:
            assert isinstance(ts.reward, float) and 0.0 <= ts.reward <= 1.0
            assert isinstance(ts.discount, float) and 0.0 <= ts.discount <= 1.0


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_environment_is_deterministic(domain, task):
    a = make_trajectory(domain, task, seed=0)
    b = make_trajectory(domain, task, seed=0)
    for s1, s2 in zip(a, b, strict=True):
        assert s1.step_type == s2.step_type and s1.reward == s2.reward
        assert s1.discount == s2.discount
        for key in s1.observation:
            np.testing.assert_array_equal(s1.observation[key], s2.observation[key], key)


def _assert_colors(physics, reward):
    colors = physics.named.model.mat_rgba
    for name in ("self", "effector", "target"):
        blend = reward**4
        expected = blend * colors[name + "_highlight"] + (1 - blend) * colors[name + "_default"]
        np.testing.assert_array_almost_equal(expected, colors[name], err_msg=name)


@pytest.mark.parametrize(("domain", "task"), list(suite.REWARD_VIZ))
def test_visualize_reward(domain, task):
    env = suite.load(domain, task, visualize_reward=True)
    assert env.task.visualize_reward
    action = np.zeros(env.action_spec().shape)
    with mock.patch.object(env.task, "get_reward") as get_reward:
        for value, shown, call in ((-3.0, 0.0, "reset"), (0.5, 0.5, "step"), (2.0, 1.0, "step")):
            get_reward.reset_mock()
            get_reward.return_value = value
            env.reset() if call == "reset" else env.step(action)
            get_reward.assert_called_with(env.physics)
            _assert_colors(env.physics, shown)
    # The body wears "self" in the suite's scene: visualisation colours the snake.
    model = env.physics.model
    mat = model.geom_matid[model.name2id("capsule0", "geom")]
    assert model.id2name(mat, "material") == "self"


@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_task_supports_environment_kwargs(domain, task):
    env = suite.load(domain, task, environment_kwargs={"flat_observation": True})
    assert set(env.observation_spec()) == {control.FLAT_OBSERVATION_KEY}


@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_observation_arrays_dont_share_memory(domain, task):
    env = suite.load(domain, task)
    first = env.reset()
    second = env.step(np.zeros(env.action_spec().shape))
    for name, arr in first.observation.items():
        assert not np.may_share_memory(arr, second.observation[name]), name


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_observations_dont_contain_constant_elements(domain, task):
    env = suite.load(domain, task)
    seen = {name: [] for name in env.observation_spec()}
    trajectory = make_trajectory(domain, task, 0, num_episodes=2, max_steps_per_episode=200)
    for ts in trajectory:
        for name, arr in ts.observation.items():
            seen[name].append(arr)
    for name, arrays in seen.items():
        stacked = np.array(arrays)
        assert not np.any(np.all(stacked == stacked[0], axis=0)), name


@pytest.mark.parametrize(("domain", "task"), TASKS)
def test_initial_state_is_randomized(domain, task):
    env = suite.load(domain, task, task_kwargs={"random": 42})
    obs1 = env.reset().observation
    obs2 = env.reset().observation
    assert not all(np.all(obs1[k] == obs2[k]) for k in obs1)
    # Visible in what the policy sees of the task, not only in world coordinates.
    assert not np.array_equal(obs1["direction"], obs2["direction"])
