"""The compiled per-step volume law (softsnake_mj.water.volume_compiled) against its oracle, the
numpy ``HullKernel.step_forces``: equal wrenches and damping-rate bounds to 1e-12 at random
chain states (bent, rolled, moving; dry, crossing and wet; both actuation layouts), the same
error for a vertical slice, and whole runs that step the same trajectory."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from custom_model import SnakeParams, WaterParams
from custom_model.errors import KinematicsError
from custom_model.gaits import Gait
from custom_model.scenarios import Scenario
from softsnake_mj.model import chain_geometry, qpos_from_reference
from softsnake_mj.options import MjcfOptions
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water import volume_compiled
from softsnake_mj.water.volume import HullKernel

ROOT = Path(__file__).resolve().parents[2]
PARAMS = SnakeParams()
WATER = WaterParams(model="volume")
ODD = WaterParams(
    model="volume", surface_z=0.01, density=1020.0, hull_radius=0.017, hull_offset=0.006,
    normal_drag_coefficient=1.4, tangential_drag_coefficient=0.03, heave_damping=35.0,
    roll_damping=0.02, slices_per_module=7,
)  # fmt: skip
TOL = 1e-12  # relative to the largest entry: the same sums in another order (~1e-16)


def build(water: WaterParams, options: MjcfOptions | None = None) -> SnakeModel:
    gait = Gait.constant((0.0,) * PARAMS.n_actuators, name="unactuated")
    return SnakeModel.build(Scenario("float", PARAMS, water, gait, 0.1), options)


def numpy_twin(snake: SnakeModel) -> HullKernel:
    """A second HullKernel of the same model that runs the numpy path."""
    k = snake.kernel
    twin = HullKernel(snake.model, geometry(snake), PARAMS, k.water, k.actuation)
    volume_compiled.use_numpy(twin)
    return twin


def geometry(snake: SnakeModel):
    return chain_geometry(PARAMS, snake.scenario.water, snake.options.links_per_module)


def random_state(snake: SnakeModel, rng, dz: float) -> None:
    """A bent, rolled, pitched, moving pose with the hull dz [m] above its floating height."""
    d, m, w = snake.data, snake.model, snake.scenario.water
    q = np.zeros(PARAMS.n_dof)
    q[2] = w.surface_z - w.hull_offset + dz
    q[3:6] = rng.uniform(-3, 3), rng.uniform(-0.1, 0.1), rng.uniform(-0.3, 0.3)
    q[6:] = rng.uniform(-0.01, 0.03, PARAMS.n_dof - 6)
    o = snake.options
    d.qpos[:] = qpos_from_reference(q, PARAMS, o.links_per_module, o.actuation, o.root)
    d.qpos[7:] += rng.normal(0.0, 2e-3, m.nq - 7)
    d.qvel[:] = rng.normal(0.0, 0.3, m.nv)
    mujoco.mj_forward(m, d)


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def compare_forces(fast, slow) -> None:
    """HullKernel.forces (samples, law result, sampling map) of both paths, to 1e-12."""
    (sa, fa, ba), (sb, fb, bb) = fast, slow
    for name in ("x", "v", "tangent", "omega", "length"):
        assert rel_err(getattr(sa, name), getattr(sb, name)) < TOL, name
    for name in ("force", "moment", "area", "depth"):
        b = getattr(fb, name)
        assert np.abs(getattr(fa, name) - b).max() <= TOL * max(np.abs(b).max(), 1e-30), name
    np.testing.assert_array_equal(fa.submerged, fb.submerged)
    for field in dataclasses.fields(bb):
        assert rel_err(getattr(ba, field.name), getattr(bb, field.name)) < TOL, field.name


@pytest.mark.parametrize(
    "water, actuation, root",
    [
        (WATER, "spatial", "tail"),
        (ODD, "spatial", "tail"),
        (WATER, "fixed", "tail"),
        (ODD, "spatial", "middle"),  # the links are not bodies 1 .. nb there
        (WATER, "fixed", "middle"),  # MjcfOptions.fast()'s layout
    ],
)
def test_compiled_step_equals_the_numpy_kernel(water, actuation, root):
    snake = build(water, MjcfOptions(actuation=actuation, root=root))
    assert volume_compiled.compiled_step(snake.kernel), "numba is installed: the kernel runs"
    twin = numpy_twin(snake)
    d = snake.data
    rng = np.random.default_rng(7)
    r = water.hull_radius
    seen = set()
    for dz in (0.4, 0.3 * r, -0.3 * r, 0.0, -0.4, 0.5 * r):
        random_state(snake, rng, dz)
        d.xfrc_applied[:] = np.nan
        rate = snake.kernel.step_forces(d)
        fast = d.xfrc_applied.copy()
        d.xfrc_applied[:] = np.nan
        expected_rate = twin.step_forces(d)
        slow = d.xfrc_applied.copy()
        assert np.isnan(fast[0]).all() and np.isnan(slow[0]).all()  # the world row untouched
        area = twin.forces(d)[1].area
        compare_forces(snake.kernel.forces(d), twin.forces(d))
        full = np.pi * r * r
        seen.add("dry" if not area.any() else "wet" if np.all(area == full) else "crossing")
        if area.any():
            assert rel_err(fast[1:], slow[1:]) < TOL
            assert rate == pytest.approx(expected_rate, rel=TOL) and rate > 0.0
        else:
            np.testing.assert_array_equal(fast[1:], 0.0)
            assert rate == expected_rate == 0.0
    assert seen == {"dry", "crossing", "wet"}


def test_a_vertical_slice_raises_the_numpy_kernels_error():
    """Pitched up by pi/2 about the chain's own frame every slice's tangent is vertical."""
    snake = build(WATER)
    twin = numpy_twin(snake)
    d, m = snake.data, snake.model
    q = np.zeros(PARAMS.n_dof)
    q[4] = 0.5 * np.pi  # the tail link's z axis along world z: straight chain, all vertical
    d.qpos[:] = qpos_from_reference(q, PARAMS)
    mujoco.mj_forward(m, d)
    for kernel in (snake.kernel, twin):
        with pytest.raises(KinematicsError, match="of the hull stands vertically"):
            kernel.step_forces(d)


def test_runs_step_the_same_trajectory():
    """Half a second of gait-1 pressures on both paths: the same states to round-off growth."""
    gait = Gait(amplitude=1.0, offset=1.5, omega=2.0, delta=0.4)
    s = Scenario("wave", PARAMS, WATER, gait, 0.5, (0.0, 0.0, -0.012, 0, 0, 0) + (0.0,) * 6)
    runs = []
    for compiled in (True, False):
        snake = SnakeModel.build(s)
        if not compiled:
            volume_compiled.use_numpy(snake.kernel)
        dt = snake.model.opt.timestep
        snake.advance(snake.controls(np.arange(int(round(s.duration / dt))) * dt), 0.0)
        runs.append(snake.data.qpos.copy())
    assert np.abs(runs[0] - runs[1]).max() < 1e-9


def test_without_numba_the_numpy_path_runs(monkeypatch):
    """No numba: compiled_step gives False and step_forces is the numpy kernel's."""
    snake = build(WATER)
    monkeypatch.setattr(volume_compiled, "_BUILT", [False])
    kernel = HullKernel(snake.model, geometry(snake), PARAMS, WATER)
    assert volume_compiled.compiled_step(kernel) is False
    random_state(snake, np.random.default_rng(2), 0.0)
    twin = numpy_twin(snake)
    kernel.step_forces(snake.data)
    a = snake.data.xfrc_applied.copy()
    twin.step_forces(snake.data)
    np.testing.assert_array_equal(a, snake.data.xfrc_applied)


def test_the_kernel_is_loaded_from_numbas_disk_cache():
    """A new process loads the compiled step from the on-disk cache (filled by this session)
    instead of compiling it again."""
    code = (
        "import numpy as np\n"
        "from custom_model import SnakeParams, WaterParams\n"
        "from custom_model.gaits import Gait\n"
        "from custom_model.scenarios import Scenario\n"
        "from softsnake_mj.simulate import SnakeModel\n"
        "from softsnake_mj.water import volume_compiled as vc\n"
        "p = SnakeParams()\n"
        "g = Gait.constant((0.0,) * p.n_actuators)\n"
        "s = SnakeModel.build(Scenario('f', p, WaterParams(model='volume'), g, 0.1))\n"
        "s.kernel.step_forces(s.data)\n"
        "k = vc._kernel\n"
        "print(len(k.stats.cache_hits), len(k.stats.cache_misses))\n"
    )
    snake = build(WATER)
    snake.kernel.step_forces(snake.data)  # compiles and writes the cache if it must
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert tuple(map(int, out.stdout.split())) == (1, 0)
