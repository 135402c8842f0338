"""The crawl tasks: the snake on dry ground (SPEC 4d) as dm_control tasks and Gymnasium ids.

The physics carries the ground (its law inside MuJoCo's step, as ``softsnake_mj.simulate``
steps it), the episode starts at rest on it, the observations add the normal force per module,
the reward is the swim tasks' arithmetic on the crawling CoM, and a random policy earns little.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from custom_model import scenarios
from custom_model.conventions import wave_pressures
from custom_model.params import GroundParams, SnakeParams, WaterParams
from softsnake_mj import MjcfOptions, suite
from softsnake_mj.law import tables
from softsnake_mj.model import chain_geometry
from softsnake_mj.physics import native_contact_modules
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.suite.scene import scene_xml
from softsnake_mj.suite.soft_snake import (
    CRAWL_TARGET_GAITS,
    GROUND_LAW,
    TARGET_SPEEDS,
    start_scenario,
)
from tests.softsnake_mj.test_suite_rewards import episode_fraction

SHORT = 0.5  # s: 15 control steps
WEIGHT = SnakeParams().n_modules * SnakeParams().module_mass * SnakeParams().gravity  # 2.943 N


def _load(task: str = "crawl", **kwargs):
    kwargs.setdefault("time_limit", SHORT)
    kwargs.setdefault("random", 0)
    return suite.load("soft_snake", task, task_kwargs=kwargs)


def _wave(omega: float, delta: float, actuator_phase: float):
    """SPEC 5's wave (1.5 +- 1.5 bar) as actions, at the physics' time."""

    def policy(env):
        t = np.array([env.physics.time()])
        p = wave_pressures(t, 3, 1.5, 1.5, omega, delta, 0.0, actuator_phase)[0]
        return env.task.action_from_pressures(p)

    return policy


@pytest.mark.parametrize("task", ["crawl", "crawl_to_target"])
@pytest.mark.parametrize("ground", ["law", "native"])
def test_crawl_tasks_build_on_dry_ground_and_observe_finite_values(task, ground):
    env = _load(task, ground=ground, random=5)
    phys = env.physics
    c = phys.config
    assert (c.water_mode, c.ground_mode, c.ground) == ("none", ground, GroundParams())
    assert phys.stepper.ground == ground and phys.stepper.law == (ground == "law")
    assert env.task.target_speed == TARGET_SPEEDS[(GROUND_LAW, ground)]
    obs = env.observation_spec()
    assert obs["normal_force"].shape == (3,)
    spec = env.action_spec()
    rng = np.random.default_rng(2)
    ts = env.reset()
    while not ts.last():
        ts = env.step(rng.uniform(spec.minimum, spec.maximum))
        assert 0.0 <= ts.reward <= 1.0
        for name, value in ts.observation.items():
            assert value.shape == obs[name].shape and np.all(np.isfinite(value)), name
    # Dry land: no point is submerged (the renderer draws none).
    assert not phys.skin()[1].any()


def test_the_ground_law_acts_in_the_model_and_the_start_rests_on_it():
    """The ground law's tables are in the model and the callback runs them. The start is the
    reference's rest on the ground (``scenarios.crawl``'s, turned by the heading), so the law's
    normal forces carry the weight n m g from the first state; holding the mean command for
    1 s keeps the body at rest, and the straight body of uniform mass on a uniform elastic
    ground carries each module's weight m g on that module (static balance of each module:
    the elastic bending moments of a straight body are zero). Tolerance 1e-3 relative: the
    residual of the settling heave after 1 s (measured ~1e-6)."""
    env = _load(random=3)
    phys = env.physics
    found = tables.find(phys.model.ptr)
    assert found is not None and found[tables.S_GROUND] > 0.0
    ts = env.reset()
    q0 = start_scenario(env.task.params, phys.config.water, phys.config.ground).q0
    backbone = phys.readout.rings(phys.data.ptr)[0]
    assert math.isclose(backbone[0, 2], q0[2], abs_tol=1e-12)  # the reference's rest height
    np.testing.assert_allclose(ts.observation["normal_force"].sum(), WEIGHT, rtol=1e-3)
    for _ in range(30):
        ts = env.step(np.zeros(6))
    module_weight = WEIGHT / 3
    np.testing.assert_allclose(ts.observation["normal_force"], module_weight, rtol=1e-3)
    assert np.abs(phys.com_velocity()).max() < 1e-4
    assert ts.reward < 0.01
    contacts = phys.contacts()
    assert contacts["contact_normal"].shape == (2 * 3 * GroundParams().slices_per_module,)
    assert np.all(contacts["contact_point"][:, 2] < GroundParams().ground_z)  # penetrating


def test_native_ground_normal_forces_carry_the_weight():
    """MuJoCo's native contacts: their normal forces sum to the weight at rest (to 1e-3, the
    settling after 1 s); per module they are not uniform (the contacts lump the tubes at a few
    points per link), so only the total is physics' prediction."""
    env = _load(ground="native", random=3)
    env.reset()
    for _ in range(30):
        ts = env.step(np.zeros(6))
    np.testing.assert_allclose(ts.observation["normal_force"].sum(), WEIGHT, rtol=1e-3)
    # The observation's array-wise sums are the readout's contacts summed per module.
    phys = env.physics
    qpos = phys.data.qpos.copy()
    contacts = phys.contacts()  # on a scratch copy: the episode's state is not touched
    np.testing.assert_array_equal(phys.data.qpos, qpos)
    geo = chain_geometry(SnakeParams(), WaterParams(model="none"), MjcfOptions().links_per_module)
    modules = native_contact_modules(geo, 3)
    per_module = np.bincount(modules, weights=contacts["contact_normal"], minlength=3)
    np.testing.assert_allclose(phys.module_normal_forces(), per_module, rtol=1e-12)


@pytest.mark.slow
def test_the_suite_steps_the_ground_as_the_stepper():
    """The crawl task's physics and ``softsnake_mj.simulate``'s snake of the same crawl
    scenario (``SnakeModel``, ``Stepper.run`` with the commands held over each control step)
    give the same state bit for bit over the refined start and beyond (0.5 s): the ground law
    acts at every physics step of the task as it does in the backend. Pressures in bar (the
    normalised round trip P -> u -> P costs an ulp), with the task's lag."""
    env = _load(random=1, action_units="bar")
    env.reset()
    task, phys = env.task, env.physics
    start = start_scenario(task.params, phys.config.water, phys.config.ground)
    q0 = start.q0_array.copy()
    q0[3] += task.heading
    scenario = scenarios.Scenario(
        "crawl", task.params, phys.config.water, start.gait, 1.0, tuple(q0),
        p0=tuple(start.initial_pressures), ground=phys.config.ground,
    )  # fmt: skip
    snake = SnakeModel.build(scenario, phys.config.options)
    np.testing.assert_array_equal(phys.data.qpos, snake.data.qpos)
    n_sub = round(env.control_timestep() / phys.timestep())
    assert 0 < snake.stepper.transient_steps() < 15 * n_sub
    actions = scenarios.PAPER_GAITS["gait2"].sampled(np.arange(15) / 30.0, 3, 3.0, 1.0)
    for k, action in enumerate(actions):
        env.step(action)
        snake.stepper.run(snake.data, np.repeat(action[None], n_sub, axis=0), k * n_sub)
    np.testing.assert_array_equal(phys.data.qpos, snake.data.qpos)
    np.testing.assert_array_equal(phys.data.qvel, snake.data.qvel)


def test_crawl_reward_is_the_averaged_speed_along_the_direction_times_the_rate_factor():
    """The reward recomputed from the measured CoM: an exponential average (1 s) of the
    displacement along d per control step, in body lengths (0.45 m) per second, linear to 1 at
    the target speed, times 1 - mean(|du|) / 2 (the swim tasks' arithmetic,
    ``swim_measures``). The target wave crawls, so the shaping is exercised."""
    target = 0.01
    env = _load(target_speed=target, time_limit=2.0, random=2, heading_range=0.0)
    env.reset()
    d = np.array([math.cos(env.task.goal), math.sin(env.task.goal), 0.0])
    wave = _wave(*CRAWL_TARGET_GAITS["law"])
    com, mean, u_prev = env.physics.com_position(), 0.0, np.zeros(6)
    a = 1.0 - math.exp(-env.control_timestep() / 1.0)
    seen = []
    for _ in range(60):
        u = wave(env)
        ts = env.step(u)
        new = env.physics.com_position()
        v = float(d @ (new - com)) / env.control_timestep() / 0.45
        mean += a * (v - mean)
        com = new
        expected = min(max(mean / target, 0.0), 1.0) * (1.0 - np.mean(np.abs(u - u_prev)) / 2)
        assert math.isclose(ts.reward, expected, rel_tol=1e-9, abs_tol=1e-12)
        assert math.isclose(ts.observation["mean_velocity"][0], mean, rel_tol=1e-9, abs_tol=1e-15)
        u_prev = u
        seen.append(ts.reward)
    assert max(seen) > 0.5


def test_crawl_to_target_places_the_target_on_the_ground():
    env = _load("crawl_to_target", random=3)
    ts = env.reset()
    phys = env.physics
    head, rot = phys.head_frame()
    target = phys.named.data.mocap_pos["target"].copy()
    assert target[2] == GroundParams().ground_z  # on the ground, where there is no water
    lo, hi = env.task.target_distance
    assert lo <= float(np.hypot(*(target[:2] - head[:2]))) <= hi
    np.testing.assert_allclose(rot @ ts.observation["to_target"] + head, target, atol=1e-12)
    ts = env.step(np.zeros(6))
    assert ts.reward < 0.05
    phys.named.data.mocap_pos["target", :2] = phys.head_frame()[0][:2]
    ts = env.step(np.full(6, 0.5))  # in the disc: the rate factor, the commands changed by 0.5
    assert math.isclose(ts.reward, 0.75, rel_tol=1e-12)


@pytest.mark.slow
def test_random_policy_earns_under_ten_percent():
    """Measured (docs/suite.md, 30 s episodes, seeds 0-19): uniformly random actions earn
    3.0 % of the maximum return on average, 3.6 % on the worst seed, under the bound of 10 %;
    here three seeded episodes of 10 s (seed 0 earns 3.0 % at 10 s as at 30 s)."""
    env = _load(time_limit=10.0)
    for seed in range(3):
        env.task.random.seed(seed)
        rng = np.random.default_rng(seed)
        assert episode_fraction(env, lambda e, r=rng: r.uniform(-1.0, 1.0, 6)) < 0.10


@pytest.mark.slow
@pytest.mark.parametrize("ground", ["law", "native"])
def test_the_target_wave_earns_most_of_the_maximum(ground):
    """The target speed is the fastest wave's on that ground (``CRAWL_TARGET_GAITS``): it
    earns most of a default (30 s) episode's maximum return (measured 0.91 under the law),
    gait 2 (omega = 0.5 rad/s, delta = pi/3: 3.9 mm/s under the law) a small fraction, random
    actions less (measured 0.06 and 0.03; docs/suite.md)."""
    env = _load(ground=ground, time_limit=30.0, heading_range=0.0)
    fast = episode_fraction(env, _wave(*CRAWL_TARGET_GAITS[ground]))
    gait2 = episode_fraction(env, _wave(0.5, math.pi / 3, math.pi))
    rng = np.random.default_rng(0)
    rand = episode_fraction(env, lambda e: rng.uniform(-1.0, 1.0, 6))
    assert fast > 0.7
    assert rand < gait2 < fast


def test_dry_scene_shows_the_carpet_not_the_water():
    """On dry land the suite's scene has the generator's carpet floor (visual only under the
    ground law) and no water: no surface geom, no grid texture; the target marker lies on the
    ground, where its reward's disc is."""
    p, w, g = SnakeParams(), WaterParams(model="none"), GroundParams()
    root = ET.fromstring(scene_xml(p, w, MjcfOptions(timestep=0.001), ground=g, target=True))
    geoms = {e.get("name"): e for e in root.iter("geom")}
    assert "water_surface" not in geoms and geoms["ground"].get("material") == "carpet"
    assert geoms["ground"].get("conaffinity") == "0"
    assert {t.get("name") for t in root.iter("texture")} == {"carpet"}
    target = next(b for b in root.iter("body") if b.get("name") == "target")
    assert float(target.get("pos").split()[2]) == g.ground_z


def test_the_top_camera_sees_the_carpet():
    """The tracking camera looks down on the floor: the frame is mostly the carpet's brown
    (red over blue), not the water's blue."""
    env = _load(random=0)
    env.reset()
    frame = env.physics.render(48, 64, camera_id="top").astype(float)
    r, b = frame[..., 0].mean(), frame[..., 2].mean()
    assert r > 1.3 * b


def test_bad_arguments_are_clear_errors():
    with pytest.raises(ValueError, match="ground must be one of"):
        _load(ground="mud")
    with pytest.raises(ValueError, match=r"ground='law' but mjcf_options has MjcfOptions.ground"):
        _load(mjcf_options=MjcfOptions(ground="native"))
    with pytest.raises(ValueError, match="MjcfOptions.water='native'"):
        _load(mjcf_options=MjcfOptions(water="native"))
    with pytest.raises(ValueError, match="ground_params must be a GroundParams"):
        _load(ground_params={"mu_lateral": 0.3})
    with pytest.raises(ValueError, match="target_distance"):
        _load("crawl_to_target", target_distance=(0.01, 0.2))


def test_gym_ids_step():
    gymnasium = pytest.importorskip("gymnasium")
    import softsnake_mj.gym  # noqa: F401  (registers the ids)

    for env_id in ("SoftSnake-Crawl-v0", "SoftSnake-CrawlToTarget-v0"):
        env = gymnasium.make(env_id, task_kwargs={"time_limit": 0.2})
        obs, _ = env.reset(seed=0)
        assert env.observation_space.contains(obs) and obs["normal_force"].shape == (3,)
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs) and 0.0 <= reward <= 1.0
        assert not terminated and info["time"] > 0
        env.close()
    flat = gymnasium.make("SoftSnake-CrawlFlat-v0", task_kwargs={"time_limit": 0.2})
    obs, _ = flat.reset(seed=0)
    joints = 2 * 3 * MjcfOptions().links_per_module  # (slide, hinge) per link
    assert obs.shape == (2 * joints + 6 + 2 + 3 + 1 + 3,)  # the Dict's keys concatenated
    flat.close()
