"""MuJoCo Warp batch (softsnake_mj.warp) against C MuJoCo's native model, on warp's CPU device.

Skipped without the ``warp`` extra. Warp compiles its kernels on the first run (30-70 s on the
CPU device, about 40 s of CPU time; cached on disk in ~/.cache/warp afterwards), once per model
step size: every test here takes whole steps of the derived step (``WHOLE``), so the file
compiles one set. The refined start on the device is the vector env's
(``test_warp_vector.py``) and the sweep executor's.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import softsnake_mj
from custom_model import Gait, SimulationError, scenarios
from softsnake_mj import warp as mjwarp
from softsnake_mj.simulate import SnakeModel

# slow: warp compiles its kernels for the CPU device in each process (make test runs them, in
# one process: the group). mujoco_warp is imported by the tests that run, not at collection
# (4.5 s in every process that collects).
pytestmark = [
    pytest.mark.skipif(
        not mjwarp.available(), reason="needs the 'warp' extra (mujoco-warp, warp-lang)"
    ),
    pytest.mark.slow,
    pytest.mark.xdist_group("warp"),
]

OPTIONS = softsnake_mj.MjcfOptions(water="native")
# The checks of the batch's own bookkeeping take whole steps from the start: on the CPU device a
# step costs its ~170 kernel launches, and the refined start's 16 substeps per step over its
# first 0.25 s would make a short run cost as much as 4 s of whole steps.
WHOLE = dataclasses.replace(OPTIONS, transient_substeps=1)
# Four serpentine waves fast enough (periods 1.3-1.6 s) that the SPEC-6 speed window of two
# periods fits in a short run on the slow CPU device.
GAITS = (
    Gait(1.5, 1.5, 4.0, math.pi / 8, name="w1"),
    Gait(1.5, 1.5, 4.0, math.pi / 3, name="w2"),
    Gait(1.0, 1.5, 4.5, math.pi / 4, name="w3"),
    Gait(1.5, 1.5, 5.0, math.pi / 2, name="w4"),
)
DURATION = 3.5  # s: 840 steps of 1/240 s
# The bit-for-bit checks need no speed window: three worlds of SHORT seconds of whole steps.
SHORT = 0.4  # s


@pytest.fixture(scope="module")
def batch():
    scs = [scenarios.gait_scenario(g.name, g, duration=DURATION) for g in GAITS]
    return scs, mjwarp.evaluate_batch(scs, WHOLE, device="cpu")


@pytest.fixture(scope="module")
def short_batch():
    scs = [scenarios.gait_scenario(g.name, g, duration=SHORT) for g in GAITS[:3]]
    return scs, mjwarp.evaluate_batch(scs, WHOLE, device="cpu")


def test_batch_matches_c_mujoco_native(batch):
    """Same model, states, controls and steps as softsnake_mj.simulate (whole steps from the
    start on both); only float32 vs float64 differs, so speed and final CoM agree far inside
    the batch's bounds, 0.5 % and 1 mm (measured: 1e-4 relative and 15 um, docs/warp.md)."""
    scs, trajs = batch
    swims = 0
    for sc, traj in zip(scs, trajs, strict=True):
        ref = softsnake_mj.simulate(sc, WHOLE)
        assert traj.metadata["solver"]["engine"] == "mujoco_warp"
        np.testing.assert_allclose(traj.t, ref.t, rtol=0, atol=1e-12)
        np.testing.assert_allclose(traj.pressure, ref.pressure, rtol=0, atol=1e-9)
        period = sc.gait.period
        v, v_ref = traj.swimming_speed(period), ref.swimming_speed(period)
        # 0.5 % of the speed, or of 2 mm/s for the waves that barely swim (measured at most
        # 4e-4 relative); two of the four swim faster than that
        swims += v_ref > 2e-3
        assert abs(v - v_ref) <= 5e-3 * max(v_ref, 2e-3), (sc.name, v, v_ref)
        assert np.linalg.norm(traj.com[-1] - ref.com[-1]) <= 1e-3, sc.name
        # The samples derive from the same C sampler: the skin and its forces follow the state.
        np.testing.assert_allclose(traj.skin, ref.skin, rtol=0, atol=1e-3)
        assert (
            np.abs(traj.water_force - ref.water_force).max() <= 0.01 * np.abs(ref.water_force).max()
        )
    assert swims >= 2


def test_world_does_not_depend_on_its_neighbours(short_batch):
    """At one batch size the worlds are independent: reversing the batch (every world gets
    other neighbours and another index) reproduces each world bit for bit."""
    scs, trajs = short_batch
    reverse = mjwarp.evaluate_batch(scs[::-1], WHOLE, device="cpu")[::-1]
    for traj, other in zip(trajs, reverse, strict=True):
        np.testing.assert_array_equal(other.com, traj.com)
        np.testing.assert_array_equal(other.bend, traj.bend)


def test_batch_equals_single_runs(short_batch):
    """The first and the last world each equal their scenario run alone, float for float: the
    native model has no constraint rows (its support is actuators), so no sum depends on the
    batch size (a contact support would have them: MuJoCo Warp splits the constraint
    Hessian's atomic sums by batch size, and the worlds then agree to ~1e-6 m only)."""
    scs, trajs = short_batch
    for i in (0, len(scs) - 1):
        (single,) = mjwarp.evaluate_batch([scs[i]], WHOLE, device="cpu")
        np.testing.assert_array_equal(single.com, trajs[i].com)
        np.testing.assert_array_equal(single.bend, trajs[i].bend)


def test_divergence_names_world_and_time():
    """A world started beyond the divergence speed bound (100 m/s) fails at its first step,
    with that time, while its neighbour in the same batch runs on unharmed."""
    ok = scenarios.gait_scenario("ok", GAITS[0], duration=0.1)
    qd0 = np.zeros(len(ok.q0))
    qd0[0] = 300.0  # m/s along x
    bad = dataclasses.replace(ok, name="bad", qd0=tuple(qd0))
    good, err = mjwarp.evaluate_batch([ok, bad], WHOLE, device="cpu", on_error="return")
    assert isinstance(err, SimulationError)
    assert err.t == pytest.approx(good.metadata["solver"]["timestep"])  # its first step
    assert "bad" in str(err)
    assert np.all(np.isfinite(good.com))
    with pytest.raises(SimulationError, match="world 1"):
        mjwarp.evaluate_batch([ok, bad], WHOLE, device="cpu")


def test_run_samples_a_window_as_the_trajectory():
    """run_batch's lazy samples (a sweep's speed window) are the Trajectory's samples."""
    sc = scenarios.gait_scenario("s", GAITS[2], duration=0.2)
    (run,) = mjwarp.run_batch([sc], WHOLE, device="cpu")
    traj = run.trajectory()
    window = run.samples(3)
    np.testing.assert_array_equal(window["com"], traj.com[3:])
    np.testing.assert_array_equal(window["skin_force"], traj.skin_force[3:])
    per_sample = round(1 / (30 * traj.metadata["solver"]["timestep"]))  # steps per sample
    assert len(traj.t) == 7 and run.steps[-1] == 6 * per_sample  # 30 Hz samples on steps


def test_mixed_durations_in_one_batch():
    """Worlds of different durations and output rates share a batch: each keeps its own
    output times, and the common part of a longer run equals the shorter run of the same gait
    bit for bit (same batch size, so the same float32 sums)."""
    short = scenarios.gait_scenario("short", GAITS[0], duration=0.1)
    slow = dataclasses.replace(short, name="slow", output_rate=15.0)  # samples at steps 0, 16
    long = scenarios.gait_scenario("long", GAITS[1], duration=0.2)
    cut = dataclasses.replace(long, duration=0.1)
    a_short, a_long, a_slow = mjwarp.evaluate_batch([short, long, slow], WHOLE, device="cpu")
    b_short, b_cut, _ = mjwarp.evaluate_batch([short, cut, slow], WHOLE, device="cpu")
    assert len(a_short.t) == 4 and len(a_long.t) == 7 and len(a_slow.t) == 2
    np.testing.assert_array_equal(a_short.com, b_short.com)
    np.testing.assert_array_equal(a_long.com[:4], b_cut.com)
    np.testing.assert_array_equal(a_long.pressure[:4], b_cut.pressure)
    np.testing.assert_array_equal(a_slow.com, a_short.com[[0, 2]])


def test_warp_batch_reset_reproduces_a_run():
    """The RL hook: set_state restarts every world completely (no warm start or step count
    carried over), and splitting the steps into blocks does not change them."""
    sc = scenarios.gait_scenario("r", GAITS[0], duration=0.1)
    snake = SnakeModel.build(sc, OPTIONS)
    engine = mjwarp.WarpBatch(snake.model, snake.data, 2, device="cpu")
    qpos, qvel = np.tile(snake.data.qpos, (2, 1)), np.tile(snake.data.qvel, (2, 1))
    ctrl = np.repeat(mjwarp.gait_controls(sc, np.arange(16) * engine.timestep)[:, None], 2, axis=1)
    engine.set_state(qpos, qvel)
    engine.advance(ctrl)
    first = engine.qpos
    engine.advance(ctrl)
    engine.set_state(qpos, qvel)
    engine.advance(ctrl[:5])
    engine.advance(ctrl[5:])
    np.testing.assert_array_equal(engine.qpos, first)
    assert engine.steps == 16 and engine.first_bad_step.tolist() == [-1, -1]
    assert np.abs(first - qpos).max() > 1e-6  # it moved


def test_controls_are_the_gait_pressures():
    """The per-step pressures are SPEC 5's wave, sampled at the step times."""
    sc = scenarios.gait_scenario("c", GAITS[1], duration=0.5)
    t = np.arange(10) / 240.0
    expected = np.array([sc.gait.pressures(float(x), sc.params.n_modules) for x in t])
    np.testing.assert_allclose(mjwarp.gait_controls(sc, t), expected, rtol=0, atol=1e-12)


def test_rejects_the_law_water():
    sc = scenarios.gait_scenario("p", GAITS[0], duration=0.1)
    with pytest.raises(ValueError, match="water='native'"):
        mjwarp.evaluate_batch([sc], softsnake_mj.MjcfOptions(water="law"), device="cpu")


def test_batch_starts_in_the_layout_of_its_options():
    """``actuation="fixed"``, ``root="middle"``: the device worlds start at SnakeModel's
    state of the same options (float32 rounding: 1e-6), and the first sample's CoM and
    skin are simulate's (the free joint holds the middle link: a tail-rooted start would
    put the snake half a body away)."""
    options = dataclasses.replace(WHOLE, actuation="fixed", root="middle")
    sc = scenarios.gait_scenario("s", GAITS[0], duration=1 / 30)  # the start and one sample
    (run,) = mjwarp.run_batch([sc], options, device="cpu")
    snake = SnakeModel.build(sc, options)
    np.testing.assert_allclose(run.qpos[0], snake.data.qpos, rtol=0, atol=1e-6)
    np.testing.assert_allclose(run.qvel[0], snake.data.qvel, rtol=0, atol=1e-6)
    first = run.samples()
    ref = softsnake_mj.simulate(sc, options)
    np.testing.assert_allclose(first["com"][0], ref.com[0], rtol=0, atol=1e-6)
    np.testing.assert_allclose(first["skin"][0], ref.skin[0], rtol=0, atol=1e-6)
