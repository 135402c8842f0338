"""The dm_control suite task: dm_env conformance, determinism, substep water, rewards."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from absl.testing import absltest
from dm_env import test_utils

from custom_model import scenarios
from softsnake_mj import MjcfOptions, suite
from softsnake_mj.physics import SnakePhysics
from softsnake_mj.simulate import SnakeModel

SHORT = 0.5  # s: 15 control steps, so the conformance runs reach the end of episodes


def _load(task: str, **kwargs):
    kwargs.setdefault("time_limit", SHORT)
    kwargs.setdefault("random", 0)
    return suite.load("soft_snake", task, task_kwargs=kwargs)


class _Conformance(test_utils.EnvironmentTestMixin):
    task = "swim"
    water = "points"

    def make_object_under_test(self):
        return _load(self.task, water=self.water)

    def make_action_sequence(self):
        # Random pressures within the bounds for longer than one episode (15 steps), so the
        # LAST -> FIRST contract is exercised.
        spec = self.environment.action_spec()
        rng = np.random.default_rng(3)
        for _ in range(40):
            yield rng.uniform(spec.minimum, spec.maximum)


class SwimConformanceTest(_Conformance, absltest.TestCase):
    task = "swim"


class SwimToTargetConformanceTest(_Conformance, absltest.TestCase):
    task = "swim_to_target"


class SwimNativeConformanceTest(_Conformance, absltest.TestCase):
    task = "swim"
    water = "native"


def test_all_tasks_load_with_the_documented_specs():
    assert suite.ALL_TASKS == (("soft_snake", "swim"), ("soft_snake", "swim_to_target"))
    for domain, task in suite.ALL_TASKS:
        env = suite.load(domain, task, task_kwargs={"time_limit": SHORT})
        spec = env.action_spec()
        assert spec.shape == (6,)
        np.testing.assert_array_equal(spec.minimum, -1.0)  # benchmarking: normalised
        np.testing.assert_array_equal(spec.maximum, 1.0)
        obs = env.observation_spec()
        keys = ["joint_positions", "joint_velocities", "pressures", "direction"]
        keys += ["com_velocity", "mean_velocity"]
        keys += ["to_target"] if task == "swim_to_target" else []
        assert list(obs) == keys
        n_joints = 3 * MjcfOptions().links_per_module  # 3 modules x links, (slide, hinge) each
        assert obs["joint_positions"].shape == (2 * n_joints,)
        # The tasks' pressure lag (SPEC 4c): one actuator state per actuator.
        assert env.task.params.pressure_time_constant == 0.2
        assert env.physics.model.na == 6
        # 1/30 s in whole physics steps: the default step divides it exactly.
        n_sub = round(env.control_timestep() / env.physics.timestep())
        assert math.isclose(n_sub * env.physics.timestep(), 1 / 30, rel_tol=1e-9)
        env.close()


def test_episode_length_and_step_types():
    env = _load("swim", time_limit=0.4)
    ts = env.reset()
    types = [ts.step_type]
    while not ts.last():
        ts = env.step(np.zeros(6))
        types.append(ts.step_type)
    assert len(types) == 1 + 12  # 0.4 s / (1/30 s)
    assert types[0].first() and types[-1].last() and all(t.mid() for t in types[1:-1])
    assert ts.discount == 1.0  # a time limit truncates, it does not terminate
    assert math.isclose(env.physics.time(), 0.4, rel_tol=1e-9)


@pytest.mark.parametrize("water", ["points", "native", "volume"])
@pytest.mark.parametrize("task", ["swim", "swim_to_target"])
def test_random_policy_episode_stays_finite(task, water):
    env = _load(task, water=water, time_limit=2.0, random=5)
    spec = env.action_spec()
    rng = np.random.default_rng(11)
    ts = env.reset()
    while not ts.last():
        ts = env.step(rng.uniform(spec.minimum, spec.maximum))
        assert 0.0 <= ts.reward <= 1.0
        for name, value in ts.observation.items():
            assert np.all(np.isfinite(value)), name
    assert np.all(np.isfinite(env.physics.data.qpos))
    # Still afloat: the CoM stays within a body radius of the water surface.
    assert abs(env.physics.com_position()[2]) < 0.0125
    assert env.physics.config.water.model == ("volume" if water == "volume" else "points")


def _episode(task: str, seed: int, water: str = "points") -> tuple[list, np.ndarray]:
    env = _load(task, water=water, time_limit=1.0, random=seed)
    spec = env.action_spec()
    rng = np.random.default_rng(99)
    ts = env.reset()
    steps = [ts]
    while not ts.last():
        ts = env.step(rng.uniform(spec.minimum, spec.maximum))
        steps.append(ts)
    return steps, env.physics.data.qpos.copy()


@pytest.mark.parametrize("water", ["points", "native"])
def test_same_seed_same_episode_bit_for_bit(water):
    a, qa = _episode("swim_to_target", 7, water)
    b, qb = _episode("swim_to_target", 7, water)
    assert len(a) == len(b) == 31
    for sa, sb in zip(a, b, strict=True):
        assert sa.step_type == sb.step_type and sa.reward == sb.reward
        for key in sa.observation:
            assert np.array_equal(sa.observation[key], sb.observation[key]), key
    assert np.array_equal(qa, qb)
    # Another seed: another heading and target.
    c, qc = _episode("swim_to_target", 8, water)
    assert not np.array_equal(a[0].observation["to_target"], c[0].observation["to_target"])
    assert not np.array_equal(qa[3:7], qc[3:7])


def test_water_acts_at_every_physics_substep():
    """The suite's physics steps exactly as ``SnakeModel.advance`` (the MuJoCo backend's loop,
    mj_step1 -> points water -> mj_step2 at every step) given the same pressures held over
    each 1/30 s control step: same numbers bit for bit. Applying the water once per control
    step instead (the forces of the first substep held) gives another state (measured: the
    stale support springs diverge within 0.85 s)."""
    sc = scenarios.gait1(duration=1.0)
    env = _load("swim", time_limit=1.0, action_units="bar", pressure_time_constant=0.0)
    env.reset()
    env.task.heading = 0.0  # the scenario's heading, the rest of the start unchanged
    env.physics.data.qpos[:] = SnakeModel.build(sc).data.qpos
    env.physics.forward()
    snake = SnakeModel.build(sc, MjcfOptions())  # the suite's default path: the plugin
    np.testing.assert_array_equal(env.physics.data.qpos, snake.data.qpos)
    n_sub = round(env.control_timestep() / env.physics.timestep())
    actions = snake.controls(np.arange(30) / 30.0)
    for k, action in enumerate(actions):
        env.step(action)
        snake.advance(np.repeat(action[None], n_sub, axis=0), k / 30.0)
    np.testing.assert_array_equal(env.physics.data.qpos, snake.data.qpos)
    np.testing.assert_array_equal(env.physics.data.qvel, snake.data.qvel)

    held = SnakeModel.build(sc, MjcfOptions(law_path="numpy"))  # the kernel's forces, held
    m, d = held.model, held.data
    for action in actions:
        d.ctrl[:] = action
        mujoco.mj_step1(m, d)
        held.kernel.step_forces(d)  # once per control step, then held
        mujoco.mj_step2(m, d)
        for _ in range(n_sub - 1):
            mujoco.mj_step(m, d)  # xfrc_applied persists: the stale forces
    assert not np.allclose(d.qpos, snake.data.qpos, atol=1e-6)  # NaN also counts as different


def test_initial_state_is_the_floating_start_turned_by_the_seeded_heading():
    env = _load("swim", heading_range=0.5, random=4)
    ts = env.reset()
    heading, goal = env.task.heading, env.task.goal
    assert abs(goal - heading) <= 0.5 and goal != heading
    phys = env.physics
    backbone = phys.kernel.ring_centres(phys.data.ptr)
    d = backbone[-1] - backbone[0]
    assert math.isclose(math.atan2(d[1], d[0]), heading, abs_tol=1e-9)  # straight, turned
    z0 = scenarios.gait1().q0[2]
    assert math.isclose(backbone[0, 2], z0, abs_tol=1e-12)  # the reference's floating height
    np.testing.assert_array_equal(phys.data.act, 1.5)  # the lag starts at the gaits' mean
    np.testing.assert_array_equal(ts.observation["pressures"], 1.5)
    # The direction the policy must swim is observed, relative to the body's heading.
    rel = ts.observation["direction"]
    assert math.isclose(math.atan2(rel[1], rel[0]), goal - heading, abs_tol=1e-9)
    # Holding that mean pressure (action 0) the snake stays at rest: the start is (nearly)
    # static for the chain too (its equilibrium differs from the reference's by the
    # discretisation), and rests earn nothing.
    for _ in range(15):
        ts = env.step(np.zeros(6))
    assert np.abs(phys.com_velocity()).max() < 2e-3
    assert ts.reward < 0.1


def test_actions_map_affinely_to_pressures_and_the_lag_follows():
    """u in [-1, 1] commands (u + 1) / 2 x 3 bar; the actual pressures (observed) follow the
    command with tau = 0.2 s: after one control step of a held command the lag has covered
    1 - exp(-(1/30) / 0.2) of the way (filterexact: exact per physics step)."""
    env = _load("swim", random=1)
    env.reset()
    u = np.array([-1.0, 1.0, -0.5, 0.5, 0.0, 0.2])
    ts = env.step(u)
    p_cmd = (u + 1.0) / 2.0 * 3.0
    np.testing.assert_allclose(env.physics.data.ctrl, p_cmd, rtol=0, atol=1e-15)
    frac = 1.0 - math.exp(-env.control_timestep() / 0.2)
    expected = 1.5 + (p_cmd - 1.5) * frac
    np.testing.assert_allclose(ts.observation["pressures"], expected, rtol=0, atol=1e-12)
    # The raw interface: pressures in bar.
    raw = _load("swim", action_units="bar", pressure_time_constant=0.0)
    np.testing.assert_array_equal(raw.action_spec().maximum, 3.0)
    raw.reset()
    ts = raw.step(p_cmd)
    np.testing.assert_array_equal(ts.observation["pressures"], p_cmd)  # tau = 0: at once


def test_swim_reward_is_the_averaged_speed_along_the_direction_times_the_rate_factor():
    """The reward recomputed from the CoM: an exponential average (1 s) of the displacement
    along d per control step, in body lengths (0.45 m) per second, linear to 1 at the target
    speed, times 1 - mean(|du|) / 2."""
    env = _load("swim", target_speed=0.004, time_limit=2.0, random=2)
    env.reset()
    d = np.array([math.cos(env.task.goal), math.sin(env.task.goal), 0.0])
    rng = np.random.default_rng(0)
    com, mean, u_prev = env.physics.com_position(), 0.0, np.zeros(6)
    a = 1.0 - math.exp(-env.control_timestep() / 1.0)
    rewards_seen = []
    for _ in range(60):
        u = np.clip(u_prev + rng.normal(0.0, 0.3, 6), -1.0, 1.0)
        ts = env.step(u)
        new = env.physics.com_position()
        v = float(d @ (new - com)) / env.control_timestep() / 0.45
        mean += a * (v - mean)
        com = new
        speed = min(max(mean / 0.004, 0.0), 1.0)
        expected = speed * (1.0 - np.mean(np.abs(u - u_prev)) / 2.0)
        assert math.isclose(ts.reward, expected, rel_tol=1e-9, abs_tol=1e-12)
        assert math.isclose(ts.observation["mean_velocity"][0], mean, rel_tol=1e-9, abs_tol=1e-15)
        u_prev = u
        rewards_seen.append(ts.reward)
    assert max(rewards_seen) > 0.0  # the shaping is exercised


def test_swim_to_target_places_the_target_and_observes_it_in_the_head_frame():
    env = _load("swim_to_target", random=3)
    ts = env.reset()
    phys = env.physics
    head = phys.kernel.ring_centres(phys.data.ptr)[-1]
    target = phys.named.data.mocap_pos["target"].copy()
    # The rendered marker is there too (the geom follows the mocap body).
    np.testing.assert_array_equal(phys.named.data.geom_xpos["target"], target)
    dist = float(np.hypot(*(target[:2] - head[:2])))
    assert 0.1 <= dist <= 0.3
    rot = phys.data.xmat[phys.kernel.nb].reshape(3, 3)
    np.testing.assert_allclose(rot @ ts.observation["to_target"] + head, target, atol=1e-12)
    # Holding still earns nothing outside the disc; inside it the reward is the rate factor.
    ts = env.step(np.zeros(6))
    assert ts.reward < 0.05
    phys.named.data.mocap_pos["target", :2] = phys.head_frame()[0][:2]
    ts = env.step(np.full(6, 0.5))  # in the disc; the commands changed by 0.5
    assert math.isclose(ts.reward, 0.75, rel_tol=1e-12)


def test_bad_arguments_are_clear_errors():
    with pytest.raises(ValueError, match="unknown domain"):
        suite.load("swimmer", "swim")
    with pytest.raises(ValueError, match="unknown task 'run'"):
        suite.load("soft_snake", "run")
    with pytest.raises(ValueError, match="water must be one of"):
        _load("swim", water="mud")
    with pytest.raises(ValueError, match="links_per_module"):
        _load("swim", links_per_module=1)
    with pytest.raises(ValueError, match="target_speed"):
        _load("swim", target_speed=0.0)
    with pytest.raises(ValueError, match="time_limit"):
        _load("swim", time_limit=-1.0)
    with pytest.raises(ValueError, match="pressure_time_constant"):
        _load("swim", pressure_time_constant=-1.0)
    with pytest.raises(ValueError, match="action units"):
        _load("swim", action_units="psi")
    env = _load("swim")
    env.reset()
    with pytest.raises(ValueError, match=r"in \[-1, 1\]"):
        env.step(np.full(6, 1.5))
    with pytest.raises(ValueError, match="6 commands"):
        env.step(np.zeros(4))


def test_links_per_module_and_copy():
    env = _load("swim", links_per_module=4)
    assert env.physics.model.nq == 7 + 2 * 3 * 4
    twin = env.physics.copy()
    assert isinstance(twin, SnakePhysics) and twin.config == env.physics.config
    env.reset()
    twin = env.physics.copy()
    env.physics.step(5)
    twin.step(5)
    np.testing.assert_array_equal(twin.data.qpos, env.physics.data.qpos)


def test_law_path_reaches_the_model():
    """The default ``law_path="plugin"`` builds the compiled "points" law into the suite's
    model (a MuJoCo plugin: no Python per physics step); ``law_path="numpy"`` keeps the numpy
    law (its oracle) in Python."""
    assert _load("swim", law_path="numpy").physics.model.ptr.nplugin == 0
    env = _load("swim")
    if env.physics.model.ptr.nplugin == 0:
        pytest.skip("the compiled plugin could not be built here (MuJoCo fell back to numpy)")
    ts = env.reset()
    for _ in range(5):
        ts = env.step(np.zeros(6))
    assert all(np.all(np.isfinite(v)) for v in ts.observation.values())


def test_the_compiled_law_steps_the_suite_as_simulate():
    """With ``law_path="plugin"`` the suite's physics splits the same steps as
    ``SnakeModel.advance`` (the plugin's damping rate, ``water.step.finish_plugin_step``):
    the same numbers bit for bit."""
    sc = scenarios.gait1(duration=1.0)
    env = _load(
        "swim", time_limit=1.0, action_units="bar", pressure_time_constant=0.0, law_path="plugin"
    )
    env.reset()
    env.task.heading = 0.0
    snake = SnakeModel.build(sc, MjcfOptions(law_path="plugin"))
    assert env.physics.model.ptr.nplugin == 1 and snake.in_plugin
    env.physics.data.qpos[:] = snake.data.qpos
    env.physics.forward()
    n_sub = round(env.control_timestep() / env.physics.timestep())
    for k, action in enumerate(snake.controls(np.arange(30) / 30.0)):
        env.step(action)
        snake.advance(np.repeat(action[None], n_sub, axis=0), k / 30.0)
    np.testing.assert_array_equal(env.physics.data.qpos, snake.data.qpos)
    np.testing.assert_array_equal(env.physics.data.qvel, snake.data.qvel)


@pytest.mark.parametrize("task", ["swim", "swim_to_target"])
def test_fast_options_start_at_the_same_reference_pose(task):
    """``mjcf_options=MjcfOptions.fast()`` (fixed actuators, root "middle", Euler) reaches the
    model, and the episode starts at the same reference pose as with the defaults: CoM, head
    and tail, heading and the joint observations to 1e-9 (the start is straight, where both
    actuations map Q to the same joints; only the root's frames are reached otherwise)."""
    fast = MjcfOptions.fast()
    # The same links on both (MjcfOptions() now has 10, fast() 5): the joint layouts compare.
    envs = [_load(task, links_per_module=fast.links_per_module), _load(task, mjcf_options=fast)]
    o = envs[1].physics.config.options
    assert (o.actuation, o.root, o.integrator, o.water) == ("fixed", "middle", "Euler", "points")
    assert envs[0].physics.config.options.law_path == "plugin"  # the suite's default path
    obs = [env.reset().observation for env in envs]
    a, b = (env.physics for env in envs)
    assert b.model.body("link0").id != 1  # the links are renumbered: the test can fail
    np.testing.assert_allclose(b.com_position(), a.com_position(), rtol=0, atol=1e-9)
    np.testing.assert_allclose(b.head_frame()[0], a.head_frame()[0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(b.head_frame()[1], a.head_frame()[1], rtol=0, atol=1e-9)
    np.testing.assert_allclose(
        b.named.data.xpos["link0"], a.named.data.xpos["link0"], rtol=0, atol=1e-9
    )
    for key in ("joint_positions", "direction", "pressures"):
        np.testing.assert_allclose(obs[1][key], obs[0][key], rtol=0, atol=1e-9, err_msg=key)
    if task == "swim_to_target":
        np.testing.assert_allclose(obs[1]["to_target"], obs[0]["to_target"], atol=1e-9)
