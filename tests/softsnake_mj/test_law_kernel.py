"""The water law's compiled kernel inside MuJoCo's step (``softsnake_mj.law.kernel``) on what
no conformance pair checks: the step-aware damping of a Python-free step, batches that step as
``simulate`` does, the vertical slice's error on every path, the kernels loaded from numba's
disk cache, the power conjugacy of both samplers' forces and velocities, and the skin of a
rigid straight chain against the reference's.

The law's forces at the kernel's own samples are compared with the numpy oracle in
tests/test_conformance.py; this file checks how the kernel maps them to MuJoCo.
"""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from custom_model import GAIT1, Gait, Scenario, SimulationError, SnakeParams, WaterParams
from custom_model.conventions import actuator_lengths
from custom_model.kinematics import skin_points
from custom_model.scenarios import drop, gait_scenario
from custom_model.water import PointsLaw
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.law import kernel, slices, tables
from softsnake_mj.model import qpos_from_reference
from softsnake_mj.model.controls import pressure_count
from softsnake_mj.rollout import rollout
from softsnake_mj.simulate import SnakeModel

ROOT = Path(__file__).resolve().parents[2]
PARAMS = SnakeParams()
VOLUME = WaterParams(model="volume")
# A step where the floating snake's explicit damping stays below MAX_DAMPING_STEP: simulate
# never splits there, which a Python-free batch cannot do either.
BATCHABLE = MjcfOptions.fast(timestep=1 / 360, transient_substeps=4)


def law_qfrc(snake: SnakeModel) -> np.ndarray:
    """What the callback adds to qfrc_passive at the state: with the tables' law, less with
    the law switched off (the model's own springs and dampers)."""
    m, d = snake.model, snake.data
    tab = tables.find(m)
    mujoco.mj_forward(m, d)
    with_law = d.qfrc_passive.copy()
    code = tab[tables.S_LAW]
    tab[tables.S_LAW] = -1.0
    try:
        mujoco.mj_forward(m, d)
        without = d.qfrc_passive.copy()
    finally:
        tab[tables.S_LAW] = code
        mujoco.mj_forward(m, d)
    return with_law - without


def hull(snake: SnakeModel) -> np.ndarray:
    """The kernel's own slice samples and forces at the state (after mj_forward)."""
    return snake.readout.hull(snake.data)[0]


def unactuated(water: WaterParams, q0, duration: float = 0.1) -> Scenario:  # noqa: ANN001
    gait = Gait.constant((0.0,) * PARAMS.n_actuators, name="unactuated")
    return Scenario("still", PARAMS, water, gait, duration, tuple(q0))


# -- (a) the step-aware damping of a Python-free step ---------------------------------------------
def test_deep_points_damping_is_scaled_to_the_step():
    """Deep in the water and sinking (base 4 mm under the surface at 0.5 m/s), the support
    damping's rate x dt exceeds MAX_DAMPING_STEP: the callback (the only law a Python-free step
    has) scales c_w by MAX_DAMPING_STEP / (rate dt), so the vertical force on the free joint is
    the support and drag plus a smaller damping share than the unscaled law's, exactly the
    numpy PointsLaw's with c_w so scaled at the readout's points. Tolerance 1e-12 relative:
    the free joint's passive force is the law's alone (no spring or damper on it), and the
    same sums over ~100 wet points in another order differ by ~1e-15."""
    sc = drop(duration=1.0)
    snake = SnakeModel.build(sc, MjcfOptions(links_per_module=5, timestep=1 / 360))
    m, d = snake.model, snake.data
    d.qpos[2] = -0.004  # submerged well beyond the floating depth
    d.qvel[2] = -0.5  # sinking: the damping pushes up
    got = law_qfrc(snake)[2]
    rate, dt = d.userdata[tables.U_RATE], m.opt.timestep
    assert rate * dt > tables.MAX_DAMPING_STEP
    _, x, v = snake.readout.rings(d)
    w = sc.water

    def lift(damping: float) -> float:
        law = PointsLaw(dataclasses.replace(w, support_damping=damping))
        return float(law.forces(x, v).force[:, 2].sum())

    unscaled, undamped = lift(w.support_damping), lift(0.0)
    scaled = lift(w.support_damping * tables.MAX_DAMPING_STEP / (rate * dt))
    assert undamped < got < unscaled
    assert got == pytest.approx(scaled, rel=1e-12)


# -- (b) a batch steps as simulate ----------------------------------------------------------------
@pytest.mark.parametrize("law", ["points", "volume"])
def test_a_law_water_batch_is_simulate_bit_for_bit(law):
    """mujoco.rollout of a law-water model (two gaits on two threads, the start refined by 4
    substeps) reproduces simulate bit for bit: the same model, states, controls and step
    sequence, at a step where simulate needs no split (BATCHABLE). The volume law's slices
    too."""
    water = WaterParams(model=law)
    scenarios = [
        gait_scenario("a", Gait(1.5, 1.5, 2.0, math.pi / 8), water=water, duration=1.0),
        gait_scenario("b", Gait(1.5, 1.5, 4.0, math.pi / 2), water=water, duration=1.0),
    ]
    runs = rollout(scenarios, BATCHABLE, threads=2)
    for run, scenario in zip(runs, scenarios, strict=True):
        assert run.ok
        ref = simulate(scenario, BATCHABLE)
        samples = run.samples()
        np.testing.assert_array_equal(samples["com"], ref.com)
        np.testing.assert_array_equal(samples["skin_force"], ref.skin_force)
        if law == "volume":
            np.testing.assert_array_equal(samples["slice_force"], ref.slice_force)
            assert np.abs(ref.slice_force).max() > 0.0  # the law acted


# -- (c) a vertical hull slice --------------------------------------------------------------------
def vertical_scenario() -> Scenario:
    """Rolled by pi/2 (the bending plane vertical) with module 1 bent so that its last slice
    (slice 19 of 20, 9.75 link steps of 10 from the tail) turns by exactly pi/2: that slice's
    tangent is vertical, |t x z| ~ 1e-16 < VERTICAL_LIMIT, while the base's pitch stays 0
    (a start ``Scenario`` accepts)."""
    links = MjcfOptions().links_per_module
    slices = VOLUME.slices_per_module
    turn = (slices - 0.5) / slices * links  # the last slice's position in link steps
    theta = 0.5 * math.pi / turn
    q = np.zeros(PARAMS.n_dof)
    q[5] = 0.5 * math.pi
    l1, l2 = actuator_lengths(np.array([links * theta, 0.0, 0.0]), np.zeros(3), PARAMS.radius)
    q[6::2], q[7::2] = l1, l2
    return unactuated(VOLUME, q)


def test_the_stepper_stops_at_a_vertical_slice():
    """The callback leaves VERTICAL in userdata (with the slice and |t x z|) and a NaN in
    qfrc_passive; the stepper raises SimulationError with the law's message."""
    snake = SnakeModel.build(vertical_scenario())
    d = snake.data
    assert d.userdata[tables.U_STATUS] == kernel.VERTICAL
    assert d.userdata[tables.U_INDEX] == VOLUME.slices_per_module - 1
    assert d.userdata[tables.U_VALUE] < kernel.VERTICAL_LIMIT
    assert np.isnan(d.qfrc_passive).any()
    with pytest.raises(SimulationError, match="of the hull stands vertically"):
        snake.run_steps(np.zeros((3, pressure_count(snake.model))), 0)


def test_simulate_raises_a_simulation_error_at_a_vertical_slice():
    """simulate reports the vertical slice as the run's failure (SimulationError, the law's
    message), as it reports any other stop of the law."""
    with pytest.raises(SimulationError, match="of the hull stands vertically"):
        simulate(vertical_scenario())


def test_rollout_reports_a_vertical_slice_with_the_laws_message():
    """A batch cannot raise mid-step: the run carries the error, with simulate's message."""
    (run,) = rollout([vertical_scenario()], threads=1)
    assert not run.ok
    assert "of the hull stands vertically" in str(run.error)


# -- (d) numba's disk cache -----------------------------------------------------------------------
@pytest.mark.slow
def test_the_kernel_is_loaded_from_numbas_disk_cache():
    """A new process loads the callback and the readout's kernels from the on-disk cache
    (filled by this test run) instead of compiling them again: the cfunc reports a cache hit,
    and the njit kernels the readout calls one cache hit each and no miss."""
    code = (
        "from custom_model import GAIT1, Scenario, SnakeParams, WaterParams\n"
        "from softsnake_mj.law import kernel\n"
        "from softsnake_mj.simulate import SnakeModel\n"
        "s = SnakeModel.build(Scenario('c', SnakeParams(), WaterParams(), GAIT1, 0.1))\n"
        "s.stepper.step(s.data)\n"
        "s.sample()\n"
        "stats = [kernel.skin_points.stats, kernel.points_forces.stats]\n"
        "print(kernel.passive.cache_hits, *(len(x.cache_hits) for x in stats),"
        " *(len(x.cache_misses) for x in stats))\n"
    )
    snake = SnakeModel.build(Scenario("c", PARAMS, WaterParams(), GAIT1, 0.1))
    snake.stepper.step(snake.data)
    snake.sample()  # compiles and writes the cache if it must
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert tuple(map(int, out.stdout.split())) == (1, 1, 1, 0, 0)


# -- (e) power conjugacy --------------------------------------------------------------------------
def moving_bent_states(snake: SnakeModel, rng: np.random.Generator, water: WaterParams):  # noqa: ANN201
    """Bent (each module its own bend and extension, equal joints: the model's coupling
    springs carry nothing, so the law's share of qfrc_passive is a difference of forces of
    its own size), rolled, pitched, moving (every dof): the base 0.4 m above the water (dry),
    at the surface and a body radius below it (the pitched body crossing the surface), and
    0.4 m under it (wet)."""
    o = snake.options
    d, m = snake.data, snake.model
    size = water.hull_radius if water.model == "volume" else PARAMS.radius
    for dz in (0.4, 0.0, -size, -0.4):
        q = np.zeros(PARAMS.n_dof)
        q[2] = water.surface_z + dz - (water.hull_offset if water.model == "volume" else 0.0)
        q[3:6] = rng.uniform(-3, 3), rng.uniform(-0.1, 0.1), rng.uniform(-0.3, 0.3)
        q[6:] = rng.uniform(-0.01, 0.03, PARAMS.n_dof - 6)
        d.qpos[:] = qpos_from_reference(q, PARAMS, o.links_per_module, o.actuation, o.root)
        d.qvel[:] = rng.normal(0.0, 0.3, m.nv)
        mujoco.mj_forward(m, d)
        yield


def assert_power(generalised: np.ndarray, terms: np.ndarray) -> None:
    """qfrc . qvel equals the sum of the samples' powers to 1e-10 of the sum of their sizes:
    both are exact images of one another (the callback's J^T of the samples' wrenches, the
    samples' velocities J qvel), evaluated in double precision in another order (~1e-14
    measured); a wrong weight, sign or lever arm differs by O(1)."""
    scale = np.abs(terms).sum()
    assert scale > 0.0
    assert abs(generalised - terms.sum()) <= 1e-10 * scale, (generalised, terms.sum(), scale)


@pytest.mark.parametrize("root", ["middle", "tail"])
def test_the_hull_sampler_is_power_conjugate(root):
    """The volume law's generalised force through the transpose of the sampling map does the
    slices' work: qfrc_law . qvel = sum_s (F_s . v_s + M_s . omega_s) at the kernel's samples,
    the slice velocities the sampling map's time derivative (the slides' rates included)."""
    snake = SnakeModel.build(unactuated(VOLUME, np.zeros(PARAMS.n_dof)), MjcfOptions(root=root))
    rng = np.random.default_rng(5)
    seen = set()
    for _ in moving_bent_states(snake, rng, VOLUME):
        sl = hull(snake)
        area = sl[slices.SCAL, :, 2]
        under = sl[slices.C][:, 2] + VOLUME.hull_radius < VOLUME.surface_z  # whole sections
        seen.add("dry" if not area.any() else "wet" if under.all() else "crossing")
        if not area.any():
            np.testing.assert_array_equal(law_qfrc(snake), 0.0)
            continue
        terms = np.concatenate(
            [
                (sl[slices.FORCE] * sl[slices.V]).sum(axis=1),
                (sl[slices.MOMENT] * sl[slices.OMEGA]).sum(axis=1),
            ]
        )
        assert_power(law_qfrc(snake) @ snake.data.qvel, terms)
    assert seen == {"dry", "crossing", "wet"}


@pytest.mark.parametrize("root", ["middle", "tail"])
def test_the_skin_sampler_is_power_conjugate(root):
    """The points law's force on each skin point is shared by its ring's two links with the
    weights its velocity blends theirs with: qfrc_law . qvel = sum_i F_i . v_i over the
    readout's points and forces (1e-4 s: the callback's damping is never scaled there)."""
    snake = SnakeModel.build(
        Scenario("c", PARAMS, WaterParams(), GAIT1, 0.1), MjcfOptions(root=root, timestep=1e-4)
    )
    d, m = snake.data, snake.model
    rng = np.random.default_rng(6)
    wet_seen = []
    for _ in moving_bent_states(snake, rng, WaterParams()):
        assert d.userdata[tables.U_RATE] * m.opt.timestep <= tables.MAX_DAMPING_STEP
        _, x, v = snake.readout.rings(d)
        force, wet = snake.readout.point_forces(x, v)
        wet_seen.append(wet.mean())
        if not wet.any():
            np.testing.assert_array_equal(law_qfrc(snake), 0.0)
            continue
        assert_power(law_qfrc(snake) @ d.qvel, (force * v).sum(axis=1))
    assert wet_seen[0] == 0.0 and 0.0 < min(wet_seen[1:3]) < 1.0 and wet_seen[3] == 1.0


# -- (f) the skin of a rigid straight chain -------------------------------------------------------
@pytest.mark.parametrize("root", ["tail", "middle"])
def test_a_rigid_straight_chain_carries_the_reference_skin(root):
    """Straight (every module extended, not bent) and moving rigidly (the free joint's
    velocity alone), the chain's skin points are the reference's at the same Q
    (custom_model.kinematics.skin_points) and move as the rigid body: v0 + omega x (x - com),
    v0 the CoM's velocity. Straight, the chain and the reference's arcs are the same lines
    and the rings sit at their xi exactly, so only round-off of the frames' products
    separates them (~4e-16 m measured): 1e-12 m and 1e-12 m/s."""
    snake = SnakeModel.build(
        Scenario("c", PARAMS, WaterParams(), GAIT1, 0.1), MjcfOptions(root=root)
    )
    m, d, o = snake.model, snake.data, snake.options
    rng = np.random.default_rng(7)
    for _ in range(3):
        q = np.zeros(PARAMS.n_dof)
        q[0:3] = rng.normal(scale=0.1, size=3)
        q[3:6] = rng.uniform(-0.5, 0.5, 3)
        q[6:] = np.repeat(rng.uniform(0.0, 0.03, PARAMS.n_modules), 2)  # l1 = l2: straight
        d.qpos[:] = qpos_from_reference(q, PARAMS, o.links_per_module, o.actuation, o.root)
        d.qvel[:] = 0.0
        d.qvel[:6] = rng.normal(scale=0.3, size=6)
        mujoco.mj_forward(m, d)
        _, x, v = snake.readout.rings(d)
        np.testing.assert_allclose(x, skin_points(q, PARAMS, WaterParams()), rtol=0, atol=1e-12)
        base = m.jnt_bodyid[0]  # the free joint: world linear velocity, local angular
        omega = d.xmat[base].reshape(3, 3) @ d.qvel[3:6]
        com = d.subtree_com[base]
        v0 = d.qvel[:3] + np.cross(omega, com - d.xpos[base])
        np.testing.assert_allclose(v, v0 + np.cross(omega, x - com), rtol=0, atol=1e-12)
        assert np.abs(v).max() > 0.05  # it moves
