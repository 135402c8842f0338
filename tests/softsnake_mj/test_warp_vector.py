"""The swim task as a Gymnasium VectorEnv of MuJoCo Warp worlds (softsnake_mj.warp.vector_env).

Runs on Warp's CPU device (slow: few worlds, episodes of a fraction of a second). The single
environment it is checked against is ``SoftSnake-Swim-v0`` with water "native" (C MuJoCo,
float64); the batch is float32, so states agree to float32 error (docs/warp.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from custom_model.conventions import wave_pressures
from softsnake_mj import MjcfOptions
from softsnake_mj import warp as mjwarp
from softsnake_mj.suite.soft_snake import TARGET_SPEEDS

# slow: warp compiles its kernels for the CPU device in each process (make test runs them)
pytestmark = [
    pytest.mark.skipif(
        not mjwarp.available(),
        reason="the optional 'warp' extra (mujoco-warp, warp-lang) is missing",
    ),
    pytest.mark.slow,
    pytest.mark.xdist_group("warp"),  # one process compiles warp's kernels (make test)
]
gymnasium = pytest.importorskip("gymnasium", reason="the optional 'gym' extra is missing")
pytest.importorskip("softsnake_mj.gym")  # registers the SoftSnake ids every test makes

N_ENVS = 3
TARGET = TARGET_SPEEDS[("points", "native")]  # the vector env's task: the points law, native
T = 0.5  # s: 15 control steps of 8 physics steps
# The batch mechanics (seeding, divergence, autoreset) on an unrefined start: the refined one
# (by default the first 0.25 s at dt / 16) takes 16 times the steps of a short episode, and its
# agreement with the single environment is test_world_equals_the_single_gymnasium_env's.
UNREFINED = MjcfOptions(water="native", transient_substeps=1)
BRIEF_START = MjcfOptions(water="native", transient_time=0.05)  # refined, briefly


def _env(**kw):
    kw.setdefault("time_limit", T)
    return mjwarp.SwimVectorEnv(N_ENVS, device="cpu", **kw)


def _actions(rng, n=N_ENVS):
    return rng.uniform(-1.0, 1.0, (n, 6)).astype(np.float32)


@pytest.fixture(scope="module")
def env():
    e = _env(mjcf_options=UNREFINED)
    yield e
    e.close()


def _rollout(e, seed, steps, action_seed=0):
    rng = np.random.default_rng(action_seed)
    obs, _ = e.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        obs, r, term, trunc, info = e.step(_actions(rng))
        out.append((obs, r, term, trunc, e.com.copy()))
    return out


def test_spaces_shapes_and_registration(env):
    assert env.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    assert env.single_action_space.shape == (6,)
    assert env.action_space.shape == (N_ENVS, 6)
    single = gymnasium.make("SoftSnake-Swim-v0", task_kwargs={"water": "native"})
    assert env.single_observation_space == single.observation_space
    single.close()
    obs, info = env.reset(seed=0)
    assert obs in env.observation_space
    obs, r, term, trunc, info = env.step(env.action_space.sample())
    assert obs in env.observation_space
    assert r.shape == term.shape == trunc.shape == (N_ENVS,)
    assert r.dtype == np.float64 and term.dtype == trunc.dtype == bool
    assert info["diverged"].shape == (N_ENVS,)
    with pytest.raises(ValueError, match="world 1"):
        env.step(np.array([[0.0] * 6, [1.5] * 6, [0.0] * 6]))
    vec = gymnasium.make_vec(
        "SoftSnake-SwimFlat-v0",
        num_envs=2,
        vectorization_mode="vector_entry_point",
        task_kwargs={"time_limit": T},
        device="cpu",
    )
    assert isinstance(vec.unwrapped, mjwarp.SwimVectorEnv)
    n_joints = 2 * 3 * MjcfOptions().links_per_module  # slides and hinges, 3 modules
    size = n_joints + n_joints + 6 + 2 + 3 + 1
    assert vec.single_observation_space.shape == (size,)
    flat, _ = vec.reset(seed=0)
    assert flat.shape == (2, size)
    vec.close()
    with pytest.raises(ValueError, match="native"):
        mjwarp.make_swim_vector_env(2, task_kwargs={"water": "law"})


def test_same_seed_same_rollout(env):
    a = _rollout(env, seed=5, steps=4)
    b = _rollout(env, seed=5, steps=4)
    for key in a[0]:
        np.testing.assert_array_equal(a[0][key], b[0][key])
    for (oa, ra, *_, ca), (ob, rb, *_, cb) in zip(a[1:], b[1:], strict=True):
        np.testing.assert_array_equal(ra, rb)
        np.testing.assert_array_equal(ca, cb)
        for key in oa:
            np.testing.assert_array_equal(oa[key], ob[key])
    # other seeds give other initial states (the heading is drawn per world and observed)
    c = _rollout(env, seed=6, steps=0)
    assert not np.array_equal(a[0]["direction"], c[0]["direction"])
    assert not np.array_equal(a[0]["direction"][0], a[0]["direction"][1])


def test_world_equals_the_single_gymnasium_env():
    """World 0 of the batch (seeded s) against SoftSnake-Swim-v0 on native water seeded s, same
    float32 actions: the omega = 2 rad/s serpentine wave of docs/suite.md. The native snake
    swims it backwards, so the goal is drawn opposite the body (heading_range pi, a seed whose
    world 0 faces away) and the rewards are not all zero. Bounds: float32 states against
    float64 (docs/warp.md: CoM within ~1e-6 m per second of a smooth gait); the reward is
    tolerance(v, target) x the rate factor of the same commands on both sides, so its error
    is |dv| / target at most (the points law's native target, ``TARGET_SPEEDS``). Both sides
    refine the episode's start as ``BRIEF_START`` says (its first 0.05 s at dt / 16: the
    default 0.25 s would take most of the episode's steps). (Random 30 Hz bang-bang actions
    drift more: docs/warp.md.)"""
    e = _env(heading_range=math.pi, mjcf_options=BRIEF_START)
    seed = next(s for s in range(100) if e.reset(seed=s)[0]["direction"][0, 0] < -0.7)
    single = gymnasium.make(
        "SoftSnake-Swim-v0",
        task_kwargs={
            "water": "native",
            "time_limit": T,
            "heading_range": math.pi,
            "mjcf_options": BRIEF_START,
        },
    )
    so, _ = single.reset(seed=seed)
    obs, _ = e.reset(seed=seed)
    for key in so:  # the reset observation is the single env's own
        np.testing.assert_array_equal(obs[key][0], so[key])
    steps = int(round(T * 30))
    wave = wave_pressures(np.arange(steps) / 30.0, 3, 1.5, 1.5, 2.0, 2.0, 0.0)
    rewards = []
    for p in wave:
        a = np.tile(single.unwrapped.dm_env.task.action_from_pressures(p), (N_ENVS, 1))
        a = a.astype(np.float32)
        obs, r, term, trunc, _ = e.step(a)
        so, sr, sterm, strunc, _ = single.step(a[0])
        com = single.unwrapped.physics.com_position()
        np.testing.assert_allclose(e.com[0], com, rtol=0, atol=1e-5)
        dv = abs(obs["mean_velocity"][0, 0] - so["mean_velocity"][0])
        assert dv <= 2e-5  # body lengths/s: 9 um/s
        assert abs(r[0] - sr) <= dv / TARGET + 1e-12
        np.testing.assert_allclose(obs["pressures"][0], so["pressures"], atol=1e-5)
        np.testing.assert_allclose(obs["joint_positions"][0], so["joint_positions"], atol=1e-5)
        np.testing.assert_allclose(obs["direction"][0], so["direction"], atol=1e-4)
        np.testing.assert_allclose(obs["com_velocity"][0], so["com_velocity"], atol=1e-4)
        assert (term[0], trunc[0]) == (sterm, strunc)
        rewards.append((r[0], sr, dv))
    assert trunc.all() and not term.any()
    r_vec, r_single, dvs = np.array(rewards).T
    assert r_single.max() > 0.05  # the comparison saw non-zero rewards
    # the return: measured 4e-5 apart (1.22248 vs 1.22243), within the bound of the steps'
    assert abs(r_vec.sum() - r_single.sum()) <= dvs.sum() / TARGET + 1e-12
    e.close()
    single.close()


def test_a_diverging_world_leaves_the_others_alone(env):
    """Force world 1's state non-finite mid-episode: it ends (terminated, info["diverged"],
    reward 0, its last finite observation), is reset on the next step, and worlds 0 and 2 run
    bit for bit as in the same batch without the fault."""
    clean = _rollout(env, seed=11, steps=6)
    rng = np.random.default_rng(0)
    env.reset(seed=11)
    for k in range(6):
        if k == 3:
            qvel = env.batch.data.qvel.numpy()
            qvel[1, :] = np.nan
            env.batch.data.qvel.assign(qvel)
        obs, r, term, trunc, info = env.step(_actions(rng))
        c_obs, c_r, *_, c_com = clean[k + 1]
        for w in (0, 2):
            assert r[w] == c_r[w]
            np.testing.assert_array_equal(env.com[w], c_com[w])
            np.testing.assert_array_equal(obs["joint_velocities"][w], c_obs["joint_velocities"][w])
        if k == 3:
            assert term.tolist() == [False, True, False] and info["diverged"][1]
            assert r[1] == 0.0 and np.all(np.isfinite(obs["joint_velocities"][1]))
        if k == 4:  # next-step autoreset of world 1: the initial observation, reward 0
            assert not term.any() and r[1] == 0.0 and obs["mean_velocity"][1, 0] == 0.0
        if k == 5:
            assert np.all(np.isfinite(obs["joint_velocities"][1])) and not term[1]


def test_truncation_autoreset_continues_each_worlds_seed_stream():
    """Episodes of 2 control steps: step 2 truncates every world; step 3 (next-step autoreset)
    returns each world's second episode, the one SoftSnake-Swim-v0 seeded s + i gives on its
    second reset(), with reward 0; with autoreset disabled, stepping an ended world raises and
    reset(options={"reset_mask": ...}) restarts only the masked worlds."""
    e = _env(time_limit=2 / 30, mjcf_options=UNREFINED)
    rng = np.random.default_rng(0)
    e.reset(seed=20)
    for k in range(3):
        obs, r, term, trunc, info = e.step(_actions(rng))
        assert trunc.all() == (k == 1) and not term.any()
    assert np.all(r == 0.0) and np.all(info["time"] == 0.0)
    single = gymnasium.make("SoftSnake-Swim-v0", task_kwargs={"water": "native"})
    for i in range(N_ENVS):
        single.reset(seed=20 + i)
        second, _ = single.reset()
        for key in second:
            np.testing.assert_array_equal(obs[key][i], second[key])
    single.close()
    e.close()

    d = _env(time_limit=1 / 30, autoreset_mode="Disabled", mjcf_options=UNREFINED)
    first, _ = d.reset(seed=0)
    _, _, _, trunc, _ = d.step(_actions(rng))
    assert trunc.all()
    with pytest.raises(RuntimeError, match="autoreset disabled"):
        d.step(_actions(rng))
    mask = np.array([True, False, True])
    obs, _ = d.reset(seed=0, options={"reset_mask": mask})
    np.testing.assert_array_equal(obs["direction"][mask], first["direction"][mask])
    with pytest.raises(RuntimeError, match=r"ended worlds \[1\]"):
        d.step(_actions(rng))
    d.close()
