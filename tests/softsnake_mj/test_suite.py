"""The dm_control suite task: dm_env conformance, determinism, substep water, the refined
start, rewards."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from absl.testing import absltest
from dm_env import test_utils

from custom_model import scenarios
from softsnake_mj import MjcfOptions, suite
from softsnake_mj.law import kernel, tables
from softsnake_mj.physics import SnakePhysics
from softsnake_mj.simulate import SnakeModel

SHORT = 0.5  # s: 15 control steps, so the conformance runs reach the end of episodes


def _load(task: str, **kwargs):
    kwargs.setdefault("time_limit", SHORT)
    kwargs.setdefault("random", 0)
    return suite.load("soft_snake", task, task_kwargs=kwargs)


class _Conformance(test_utils.EnvironmentTestMixin):
    task = "swim"
    water = "law"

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
    names = ("swim", "swim_to_target", "crawl", "crawl_to_target")
    assert suite.ALL_TASKS == tuple(("soft_snake", name) for name in names)
    for domain, task in suite.ALL_TASKS:
        env = suite.load(domain, task, task_kwargs={"time_limit": SHORT})
        spec = env.action_spec()
        assert spec.shape == (6,)
        np.testing.assert_array_equal(spec.minimum, -1.0)  # benchmarking: normalised
        np.testing.assert_array_equal(spec.maximum, 1.0)
        obs = env.observation_spec()
        keys = ["joint_positions", "joint_velocities", "pressures", "direction"]
        keys += ["com_velocity", "mean_velocity"]
        keys += ["normal_force"] if task.startswith("crawl") else []  # per module, on the ground
        keys += ["to_target"] if task.endswith("_to_target") else []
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


@pytest.mark.parametrize(
    ("law", "water"), [("points", "law"), ("points", "native"), ("volume", "law")]
)
@pytest.mark.parametrize("task", ["swim", "swim_to_target"])
def test_random_policy_episode_stays_finite(task, law, water):
    env = _load(task, law=law, water=water, time_limit=2.0, random=5)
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
    assert env.physics.config.water.model == law
    assert env.physics.config.options.water == water


def _episode(task: str, seed: int, water: str = "law") -> tuple[list, np.ndarray]:
    env = _load(task, water=water, time_limit=1.0, random=seed)
    spec = env.action_spec()
    rng = np.random.default_rng(99)
    ts = env.reset()
    steps = [ts]
    while not ts.last():
        ts = env.step(rng.uniform(spec.minimum, spec.maximum))
        steps.append(ts)
    return steps, env.physics.data.qpos.copy()


@pytest.mark.parametrize("water", ["law", "native"])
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


def _suite_and_snake(law: str = "points", water: str = "law"):
    """The swim task (pressures in bar, no lag) and a SnakeModel of gait 1 on the same law and
    water, both at gait 1's start."""
    from custom_model import WaterParams

    sc = scenarios.gait1(duration=1.0)
    sc = scenarios.gait_scenario("g", sc.gait, sc.params, WaterParams(model=law), 1.0)
    env = _load(
        "swim", law=law, water=water, time_limit=1.0, action_units="bar",
        pressure_time_constant=0.0,
    )  # fmt: skip
    env.reset()
    env.task.heading = 0.0  # the scenario's heading, the rest of the start unchanged
    snake = SnakeModel.build(sc, MjcfOptions(water=water))
    env.physics.data.qpos[:] = snake.data.qpos
    env.physics.forward()
    np.testing.assert_array_equal(env.physics.data.qpos, snake.data.qpos)
    return env, snake


def test_water_acts_at_every_physics_substep():
    """The suite's physics steps exactly as the MuJoCo backend's stepper (``Stepper.run``: the
    refined start's substeps, then mj_step1 -> the law in MuJoCo's callback -> mj_step2 at
    every step) given the same pressures held over each 1/30 s control step: the same numbers
    bit for bit. Applying the law's force once per control step instead (the callback's
    generalised force of the control step's first state, held in qfrc_applied with the law
    switched off) gives another state (measured: the stale support springs diverge within
    0.85 s)."""
    env, snake = _suite_and_snake()
    n_sub = round(env.control_timestep() / env.physics.timestep())
    actions = snake.controls(np.arange(30) / 30.0)
    for k, action in enumerate(actions):
        env.step(action)
        snake.stepper.run(snake.data, np.repeat(action[None], n_sub, axis=0), k * n_sub)
    np.testing.assert_array_equal(env.physics.data.qpos, snake.data.qpos)
    np.testing.assert_array_equal(env.physics.data.qvel, snake.data.qvel)

    held = snake.sibling(snake.scenario)
    m, d = held.model, held.data
    tab = tables.find(m)
    code = tab[tables.S_LAW]
    try:
        for action in actions:
            d.ctrl[: len(action)] = action
            tab[tables.S_LAW] = code
            mujoco.mj_forward(m, d)
            with_law = d.qfrc_passive.copy()
            tab[tables.S_LAW] = -1.0  # the law off: its force of this state held below
            mujoco.mj_forward(m, d)
            d.qfrc_applied[:] = with_law - d.qfrc_passive
            for _ in range(n_sub):
                mujoco.mj_step(m, d)
    finally:
        tab[tables.S_LAW] = code
    assert not np.allclose(d.qpos, snake.data.qpos, atol=1e-6)  # NaN also counts as different


@pytest.mark.parametrize(("law", "water"), [("volume", "law"), ("points", "native")])
def test_the_suite_steps_as_the_stepper(law, water):
    """The volume law and the native water too: the suite's physics and ``Stepper.run`` with
    the commands held, bit for bit over the refined start and beyond (1 s: the start's 0.25 s
    at dt / 16, then the plain steps). Without the refined start (``Stepper.advance``) the
    first control step already ends elsewhere: the physics applies it."""
    env, snake = _suite_and_snake(law, water)
    n_sub = round(env.control_timestep() / env.physics.timestep())
    assert 0 < snake.stepper.transient_steps() < 30 * n_sub
    plain = snake.sibling(snake.scenario)
    actions = snake.controls(np.arange(30) / 30.0)
    for k, action in enumerate(actions):
        env.step(action)
        snake.stepper.run(snake.data, np.repeat(action[None], n_sub, axis=0), k * n_sub)
        if k == 0:
            plain.stepper.advance(plain.data, np.repeat(action[None], n_sub, axis=0), 0.0)
            assert not np.array_equal(plain.data.qpos, env.physics.data.qpos)
    np.testing.assert_array_equal(env.physics.data.qpos, snake.data.qpos)
    np.testing.assert_array_equal(env.physics.data.qvel, snake.data.qvel)


def test_initial_state_is_the_floating_start_turned_by_the_seeded_heading():
    env = _load("swim", heading_range=0.5, random=4)
    ts = env.reset()
    heading, goal = env.task.heading, env.task.goal
    assert abs(goal - heading) <= 0.5 and goal != heading
    phys = env.physics
    backbone = phys.readout.rings(phys.data.ptr)[0]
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
    head = phys.readout.rings(phys.data.ptr)[0][-1]
    target = phys.named.data.mocap_pos["target"].copy()
    # The rendered marker is there too (the geom follows the mocap body).
    np.testing.assert_array_equal(phys.named.data.geom_xpos["target"], target)
    dist = float(np.hypot(*(target[:2] - head[:2])))
    assert 0.1 <= dist <= 0.3
    head_link = f"link{phys.readout.n_rings - 1}"  # the ring centres are the nodes here
    rot = phys.named.data.xmat[head_link].reshape(3, 3)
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
    with pytest.raises(ValueError, match="law must be one of"):
        _load("swim", law="mud")
    with pytest.raises(ValueError, match=r"water='volume' names the law 'volume'.*law='none'"):
        _load("swim", law="none", water="volume")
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


def test_the_law_reaches_the_model():
    """The suite's "law" water carries the law's tables in its model, resolved (the law acts
    inside MuJoCo's step, the compiled callback installed); the "native" water carries none."""
    env = _load("swim")
    model = env.physics.model.ptr
    found = tables.find(model)
    assert found is not None and found[tables.S_RESOLVED] == 1.0
    assert found[tables.S_LAW] == kernel.POINTS and kernel.installed()
    assert tables.find(_load("swim", water="native").physics.model.ptr) is None
    ts = env.reset()
    for _ in range(5):
        ts = env.step(np.zeros(6))
    assert all(np.all(np.isfinite(v)) for v in ts.observation.values())
    assert env.physics.data.userdata[tables.U_STATUS] == 0.0


@pytest.mark.parametrize("law", ["points", "volume"])
def test_the_old_water_words_warn_and_name_the_law(law):
    """``water="points"`` or ``"volume"`` (the law executed at every step) is still accepted:
    law=that, water="law", with a DeprecationWarning."""
    with pytest.warns(DeprecationWarning, match=f"law={law!r}, water='law'"):
        env = _load("swim", water=law)
    assert env.physics.config.water.model == law and env.physics.config.options.water == "law"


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
    assert (o.actuation, o.root, o.integrator, o.water) == ("fixed", "middle", "Euler", "law")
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
