"""The "points" law compiled as a MuJoCo plugin against its numpy oracle (``SkinKernel``)."""

from __future__ import annotations

import sys

import mujoco
import numpy as np
import pytest

from custom_model.scenarios import drop, gait1
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.rollout import rollout
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water import plugin
from softsnake_mj.water.step import MAX_DAMPING_STEP

STEP = 1 / 360  # s: where the floating snake's explicit damping stays below MAX_DAMPING_STEP
LINKS = 5  # floating at STEP, the 5-link chain needs no split (10 links: rate x STEP > 0.9)

pytestmark = pytest.mark.skipif(not plugin.available(), reason="no C compiler for the plugin")


def numpy_generalised(snake: SnakeModel) -> tuple[np.ndarray, float]:
    """The numpy kernel's water force in qvel space at the state, and its damping rate."""
    m, d = snake.model, snake.data
    rate = snake.kernel.step_forces(d)
    out = np.zeros(m.nv)
    for b in range(1, snake.kernel.nb + 1):
        f, t = d.xfrc_applied[b, :3].copy(), d.xfrc_applied[b, 3:].copy()
        mujoco.mj_applyFT(m, d, f, t, d.xipos[b].copy(), b, out)
    return out, rate


def test_plugin_forces_equal_the_numpy_law() -> None:
    """At perturbed states (floating, deeper, moving, partly dry) the plugin adds to
    qfrc_passive exactly the numpy kernel's forces: the same law, the same operations in
    double precision, so only summation order differs (~1e-15 relative)."""
    sc = gait1(duration=1.0)
    a = SnakeModel.build(sc, MjcfOptions(links_per_module=LINKS, timestep=STEP, law_path="numpy"))
    b = SnakeModel.build(sc, MjcfOptions(links_per_module=LINKS, timestep=STEP, law_path="plugin"))
    assert a.model.nplugin == 0 and b.model.nplugin == 1
    rng = np.random.default_rng(1)
    checked = 0
    for depth in (0.0, 0.002, 0.004, -0.008):
        for _ in range(3):
            qvel = rng.normal(scale=0.3, size=a.model.nv)
            for s in (a, b):
                s.reset()
                s.data.qpos[2] -= depth
                s.data.qvel[:] += qvel
                mujoco.mj_forward(s.model, s.data)
            expected, rate = numpy_generalised(a)
            if rate * STEP > MAX_DAMPING_STEP:
                continue  # the plugin scales the damping there (tested below)
            got = b.data.qfrc_passive - a.data.qfrc_passive
            # The plugin's share is read as a difference of the whole passive forces (tendon
            # springs up to ~1e3): round-off relative to those.
            scale = np.abs(a.data.qfrc_passive).max() + np.abs(expected).max()
            np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13 * scale)
            checked += np.abs(expected).max() > 0.01  # wet states (the raised one is dry)
    assert checked >= 6


def test_plugin_damping_is_step_aware() -> None:
    """Deep in the water (damping rate x step > MAX_DAMPING_STEP) the plugin scales the
    support damping to MAX_DAMPING_STEP / (h rate): its force differs from the unscaled law
    only in the damping's direction, and less so."""
    sc = drop(duration=1.0)
    a = SnakeModel.build(sc, MjcfOptions(links_per_module=LINKS, timestep=STEP, law_path="numpy"))
    b = SnakeModel.build(sc, MjcfOptions(links_per_module=LINKS, timestep=STEP, law_path="plugin"))
    for s in (a, b):
        s.reset()
        s.data.qpos[2] = -0.004  # submerged well beyond the floating depth
        s.data.qvel[2] = -0.5  # sinking: the damping pushes up
        mujoco.mj_forward(s.model, s.data)
    expected, rate = numpy_generalised(a)
    assert rate * STEP > MAX_DAMPING_STEP
    got = b.data.qfrc_passive - a.data.qfrc_passive
    # The world-z force on the free joint: support minus a smaller damping share.
    assert 0 < got[2] < expected[2]


@pytest.mark.parametrize("step", [STEP, 1 / 300], ids=["no-substeps", "default-step"])
@pytest.mark.parametrize(
    "scenario", [gait1(duration=2.0), drop(duration=1.5)], ids=["gait1", "drop"]
)
def test_plugin_trajectory_equals_the_numpy_path(scenario, step) -> None:
    """Both paths step the same law on the same states and split the same steps (at 1/300 s,
    the derived step, dt x rate ~ 1 when floating: most steps are split in two): trajectories
    equal to round-off."""
    numpy_run = simulate(scenario, MjcfOptions(timestep=step, law_path="numpy"))
    plugin_run = simulate(scenario, MjcfOptions(timestep=step, law_path="plugin"))
    np.testing.assert_allclose(plugin_run.com, numpy_run.com, rtol=0, atol=1e-10)
    np.testing.assert_allclose(plugin_run.skin_force, numpy_run.skin_force, rtol=0, atol=1e-9)


def test_plugin_path_keeps_the_derived_step() -> None:
    """The law path changes how, not what: the same derived step as the numpy path."""
    sc = gait1(duration=1.0)
    a = SnakeModel.build(sc, MjcfOptions(law_path="numpy"))
    b = SnakeModel.build(sc, MjcfOptions(law_path="plugin"))
    assert a.model.opt.timestep == b.model.opt.timestep


def test_points_plugin_rolls_out_as_simulate_steps() -> None:
    """mujoco.rollout of the plugin model (with the start's transient substeps) reproduces
    simulate bit for bit: the same model, states, controls and step sequence (at a step
    where simulate needs no damping substeps, which a Python-free rollout cannot take)."""
    options = MjcfOptions.fast(timestep=STEP, transient_substeps=4)
    scenarios = [gait1(duration=1.0), gait1(duration=1.0)]
    runs = rollout(scenarios, options, threads=2)
    ref = simulate(scenarios[0], options)
    for run in runs:
        samples = run.samples()
        np.testing.assert_array_equal(samples["com"], ref.com)
        np.testing.assert_array_equal(samples["skin_force"], ref.skin_force)


def test_missing_compiler_falls_back_to_numpy(monkeypatch) -> None:
    """Without the plugin the points water runs the numpy kernel, with a warning."""
    monkeypatch.setattr(plugin, "_state", {"error": plugin.PluginUnavailable("no cc (test)")})
    with pytest.warns(RuntimeWarning, match="numpy kernel"):
        snake = SnakeModel.build(gait1(duration=1.0), MjcfOptions(law_path="plugin"))
    assert snake.model.nplugin == 0 and not snake.in_plugin


def test_build_writes_a_library_keyed_by_source_and_version(tmp_path, monkeypatch) -> None:
    """The builder compiles into the cache folder atomically (a shared object, no leftover
    temporary file), and the cached name changes with the cache folder's setting."""
    monkeypatch.setenv(plugin.CACHE_ENV, str(tmp_path))
    path = plugin.library_path()
    assert path.parent == tmp_path and plugin.SOURCE.exists()
    plugin.build(path)
    head = path.read_bytes()[:4]
    assert head == b"\x7fELF" if sys.platform.startswith("linux") else len(head) == 4
    assert [p.name for p in tmp_path.iterdir()] == [path.name]
