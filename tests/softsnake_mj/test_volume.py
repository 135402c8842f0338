"""The "volume" law (SPEC 4b) on the MuJoCo chain: what physics predicts of a floating hull.

The law is the reference's compiled formula, evaluated inside every physics step on slices
sampled from the chain (the passive callback, ``softsnake_mj.law.kernel``). Tolerances (1 % of
the draft, 0.1 % of the weight, 10 % on frequencies, 5 % on terminal speeds) are justified at
each test; the measured errors are in docs/volume.md ("MuJoCo").
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from custom_model import scenarios
from custom_model.hull import HullSlices
from custom_model.kinematics import SnakeKinematics
from custom_model.water import make_water_law
from custom_model.water.volume import hull_section, volume_forces
from softsnake_mj.law import kernel, slices, tables
from softsnake_mj.model import qpos_from_reference, qvel_from_reference
from softsnake_mj.model.controls import pressure_count
from softsnake_mj.options import MjcfOptions
from softsnake_mj.simulate import SnakeModel, simulate
from softsnake_mj.water import SUPPORTED_LAWS, acting_water
from tests.volume_cases import (
    BODY_LENGTH,
    MU,
    PARAMS,
    UNDAMPED,
    WATER,
    fitted_frequency,
    floating_depth,
    floating_q0,
    unactuated,
)


def history(snake: SnakeModel, duration: float, read) -> tuple[np.ndarray, np.ndarray]:
    """Step ``snake`` (unactuated) for ``duration`` [s], reading ``read(snake)`` every step."""
    dt = snake.model.opt.timestep
    n = int(round(duration / dt))
    ctrl = np.zeros((1, snake.model.nu))
    values = [read(snake)]
    for i in range(n):
        snake.advance(ctrl, i * dt)
        values.append(read(snake))
    return np.arange(n + 1) * dt, np.array(values)


def table(snake: SnakeModel, slot: int, less: int = 0) -> np.ndarray:
    """One per-link array of the readout's tables (nb - ``less`` entries), as ints."""
    tab = snake.readout.tables
    return tab[int(tab[slot]) :][: int(tab[tables.S_NB]) - less].astype(int)


def link_ids(snake: SnakeModel) -> np.ndarray:
    """MuJoCo body ids of the links link0 .. link{nb-1} (root "middle" renumbers them)."""
    return table(snake, tables.O_BODY)


def slide_dofs(snake: SnakeModel) -> np.ndarray:
    """MuJoCo dof addresses of the slides slide1 .. slide{nb-1}."""
    return table(snake, tables.O_SLIDE_DOF, less=1)


def hull(snake: SnakeModel) -> np.ndarray:
    """The kernel's slices at the state (after mj_forward): (N_SLICE_ROWS, S, 3), the samples
    (C, V, T, OMEGA, SCAL[:, 0] = ds), the law's FORCE, MOMENT and area (SCAL[:, 2])."""
    return snake.readout.hull(snake.data)[0]


def wrenches(snake: SnakeModel) -> tuple[np.ndarray, np.ndarray, float]:
    """The links' wrenches (nb, 6: force, moment about the world origin) and the slides'
    shares (nb - 1,) of the slices through the transpose of the sampling map, and the
    damping-rate bound the kernel reports."""
    sl, smp = snake.readout.hull(snake.data)
    nb = int(snake.readout.tables[tables.S_NB])
    body, slide = np.zeros((nb, 6)), np.zeros(nb - 1)
    rate = slices.hull_wrenches(snake.readout.tables, sl, smp, body, slide)
    return body, slide, rate


# -- the law path is the reference's law -----------------------------------------------------
def test_mujoco_runs_the_volume_law_at_every_step():
    """The "law" water carries the volume law's tables; its step is split where the damping
    needs it (Euler, the default); the readout reads the same tables."""
    assert "volume" in SUPPORTED_LAWS
    assert acting_water(WATER, MjcfOptions()) == "law"
    snake = SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER)))
    found = tables.find(snake.model)
    assert found[tables.S_LAW] == kernel.VOLUME and snake.readout.law == kernel.VOLUME
    assert snake.stepper.law and snake.stepper.split
    np.testing.assert_array_equal(snake.readout.tables, found)
    assert snake.data.userdata[tables.U_STATUS] == kernel.OK and snake.data.userdata[0] > 0


def moving_bent_state(snake: SnakeModel, seed: int = 3) -> None:
    """A bent, rolled, pitched, moving, partly wet pose of the chain (unequal joints too)."""
    rng = np.random.default_rng(seed)
    d, m = snake.data, snake.model
    q = np.array(floating_q0(WATER, dz=0.03))  # the tail dry, the head wet
    q[3:6] = (0.3, 0.1, 0.15)
    q[6:] = rng.uniform(0.0, 0.03, PARAMS.n_dof - 6)
    d.qpos[:] = qpos_from_reference(q, PARAMS)
    d.qpos[7:] += rng.normal(0.0, 2e-3, m.nq - 7)
    d.qvel[:] = rng.normal(0.0, 0.3, m.nv)
    mujoco.mj_forward(m, d)


def test_slice_forces_are_the_reference_law_at_the_chain_samples():
    """What acts is F's law (custom_model.water.volume) at the kernel's samples, to round-off
    (the same formulas, 1e-12); the readout reports it; the links' wrenches carry the slices'
    total force and moment, and do their work: with the sampling map's transpose,
    sum_b (f_b . v_b(origin) + tau_b . w_b) = sum_s (F_s . v_s + M_s . omega_s) (1e-10: sums
    of ~100 products of a few 1e-2 in another order)."""
    snake = SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER)))
    moving_bent_state(snake)
    d = snake.data
    sl = hull(snake)
    x, v, t, omega, ds = (
        sl[slices.C],
        sl[slices.V],
        sl[slices.T],
        sl[slices.OMEGA],
        sl[slices.SCAL, :, 0],
    )
    out = volume_forces(x, v, t, omega, ds, WATER, PARAMS.gravity)
    assert out.submerged.any() and not out.submerged.all()
    np.testing.assert_allclose(sl[slices.FORCE], out.force, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(sl[slices.MOMENT], out.moment, rtol=1e-12, atol=1e-18)
    fields = snake.readout.slices(d)
    np.testing.assert_array_equal(fields["slice_force"], sl[slices.FORCE])
    np.testing.assert_array_equal(fields["slice_moment"], sl[slices.MOMENT])
    wrench, slide, _ = wrenches(snake)
    np.testing.assert_allclose(wrench[:, :3].sum(axis=0), out.force.sum(axis=0), atol=1e-12)
    expected = (np.cross(x, out.force) + out.moment).sum(axis=0)
    np.testing.assert_allclose(wrench[:, 3:].sum(axis=0), expected, atol=1e-12)
    # The links' velocities at the world origin from cvel (at subtree_com of the root).
    cvel = d.cvel[link_ids(snake)]
    v_origin = cvel[:, 3:] + np.cross(cvel[:, :3], -d.subtree_com[snake.readout.root])
    power_bodies = np.sum(wrench[:, :3] * v_origin) + np.sum(wrench[:, 3:] * cvel[:, :3])
    power_bodies += slide @ d.qvel[slide_dofs(snake)]
    power_slices = np.sum(out.force * v) + np.sum(out.moment * omega)
    assert power_bodies == pytest.approx(power_slices, rel=1e-10, abs=1e-14)


def test_slice_samples_match_the_reference_kinematics():
    """Straight (any extension and rigid motion), the chain's slices are the reference's to
    round-off (the Bezier parameter corrected for unequal hinge sides puts them at their xi);
    bent (0.1 rad per link), the interpolation between the nodes adds at most 0.1 mm to the
    chain's own node error (its discretisation, docs/mujoco.md), the tangents are within
    theta / 40 and the velocities within 1 % (blended rigid motions of the two links) of the
    chain's own node velocity error."""
    law = make_water_law(WATER, gravity=PARAMS.gravity, samples=("hull",))
    hull_slices = HullSlices(PARAMS, law)
    kin = SnakeKinematics(PARAMS, hull_slices.xi)
    snake = SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER)))
    d, m = snake.data, snake.model
    links = snake.options.links_per_module
    ids = link_ids(snake)
    nodes = SnakeKinematics(PARAMS, np.arange(ids.size) / links)
    rng = np.random.default_rng(1)
    for bend in (0.0, 0.5):
        q = np.array(floating_q0(WATER))
        q[3:6] = (0.4, 0.1, -0.05)
        ext = rng.uniform(0.005, 0.03, PARAMS.n_modules)
        q[6::2] = ext + bend * PARAMS.radius
        q[7::2] = ext - bend * PARAMS.radius
        qd = rng.normal(0.0, 0.1, PARAMS.n_dof)
        qd[6:] *= 0.0 if bend == 0.0 else 0.1
        d.qpos[:] = qpos_from_reference(q, PARAMS)
        d.qvel[:] = qvel_from_reference(q, qd, PARAMS)
        mujoco.mj_forward(m, d)
        sl = hull(snake)
        x, v, t, omega = sl[slices.C], sl[slices.V], sl[slices.T], sl[slices.OMEGA]
        ref = hull_slices.state(kin.evaluate(q, qd), q).samples
        np.testing.assert_allclose(sl[slices.SCAL, :, 0], ref.length, rtol=1e-9)
        scale = np.abs(ref.v).max()
        if bend == 0.0:
            for a, b in ((x, ref.x), (t, ref.tangent), (v, ref.v), (omega, ref.omega)):
                np.testing.assert_allclose(a, b, atol=1e-12)
            continue
        at_nodes = nodes.evaluate(q, qd)
        node_error = np.abs(at_nodes.x - d.xpos[ids]).max()
        axes = d.xmat[ids].reshape(-1, 3, 3)[:, :, 2]
        node_turn = np.abs(at_nodes.R[:, :, 2] - axes).max()
        assert np.abs(x - ref.x).max() < node_error + 1e-4
        assert np.abs(t - ref.tangent).max() < node_turn + 0.1 / 40
        cvel = d.cvel[ids]
        v_nodes = cvel[:, 3:] + np.cross(cvel[:, :3], d.xpos[ids] - d.subtree_com[1])
        node_v_error = np.abs(at_nodes.v - v_nodes).max()
        assert np.abs(v - ref.v).max() < node_v_error + 1e-2 * scale
        assert np.abs(omega - ref.omega).max() < 1e-2 * np.abs(ref.omega).max()


# -- hydrostatics -----------------------------------------------------------------------------
def test_drop_settles_at_the_floating_depth_with_water_force_equal_to_weight():
    """The depth within 1 % of the draft R + d (0.21 mm; the chain's straight
    slices are exact, so only the settling is left, measured 2e-8 m), the vertical water force
    = weight to 0.1 % (the damped float is at rest after 4 s: heave ~25 % of critical)."""
    traj = simulate(scenarios.drop(water=WATER, duration=4.0))
    assert traj.slice_centre is not None and traj.slice_force is not None
    depth = WATER.surface_z - traj.slice_centre[-1, :, 2]
    expected = floating_depth()
    assert np.abs(depth - expected).max() < 0.01 * (WATER.hull_radius + expected)
    total = traj.water_force[-1]
    assert total[2] == pytest.approx(PARAMS.weight, rel=1e-3)
    assert np.abs(total[:2]).max() < 1e-3 * PARAMS.weight
    assert traj.slice_length[-1].sum() == pytest.approx(BODY_LENGTH, rel=1e-12)


# -- small-motion frequencies (drag and damping off) ------------------------------------------
def free_oscillation(dz: float = 0.0, roll: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Heave (hull-centre mean height) and roll (the root link's roll) of the undamped float
    released from the level equilibrium raised by dz or rolled by roll, over 1.6 s."""
    snake = SnakeModel.build(unactuated(UNDAMPED, 1.6, floating_q0(UNDAMPED, dz, roll)))

    def read(sn: SnakeModel) -> tuple[float, float]:
        x = sn.data.xmat[1].reshape(3, 3)[:, 0]  # the section's x: world y when level
        return sn.data.subtree_com[1][2], math.atan2(x[2], x[1])

    t, values = history(snake, 1.6, read)
    return t, values


def test_heave_frequency_is_sqrt_rho_g_w_over_mu():
    """SPEC 4b: omega_h = sqrt(rho g w / mu) = 24.25 rad/s. MuJoCo is held to 10 %:
    the explicit step (omega dt = 0.08) shifts a frequency by O((omega dt)^2 / 24) ~ 3e-4;
    the rest is the chain's lumping of a uniform body into links (measured in docs)."""
    d = floating_depth(UNDAMPED)
    width = hull_section(np.array([d]), UNDAMPED.hull_radius).width[0]
    expected = math.sqrt(UNDAMPED.density * PARAMS.gravity * width / MU)
    t, values = free_oscillation(dz=5e-4)
    assert fitted_frequency(t, values[:, 0]) == pytest.approx(expected, rel=0.10)


def test_roll_frequency_is_sqrt_rho_g_a_e_over_mu_r2_half():
    """SPEC 4b: omega_r = sqrt(rho g A e / (mu r^2 / 2)) = 22.41 rad/s, within 10 %."""
    area = PARAMS.total_mass / (UNDAMPED.density * BODY_LENGTH)
    expected = math.sqrt(
        UNDAMPED.density
        * PARAMS.gravity
        * area
        * UNDAMPED.hull_offset
        / (MU * PARAMS.radius**2 / 2)
    )
    t, values = free_oscillation(roll=0.02)
    assert fitted_frequency(t, values[:, 1]) == pytest.approx(expected, rel=0.10)


# -- resistive drag: terminal speeds ----------------------------------------------------------
def pulled_com_velocity(pull: np.ndarray, duration: float) -> np.ndarray:
    """CoM velocity (3,) over the last 0.5 s of the float pulled from rest by ``pull`` [N].

    The pull is a horizontal component of MuJoCo's gravity, g_h = pull / (n m): it acts on
    the mass only (the law's buoyancy has its own vertical g), so it is a force through the
    centre of mass, as the reference's test applies it (docs/volume.md); the law acts through
    its callback's passive forces.
    """
    snake = SnakeModel.build(unactuated(WATER, duration, floating_q0(WATER)))
    snake.model.opt.gravity[:2] = np.asarray(pull, float)[:2] / PARAMS.total_mass
    t, com = history(snake, duration, lambda sn: sn.data.subtree_com[1].copy())
    late = t >= duration - 0.5 - 1e-9
    return (com[-1] - com[late][0]) / (t[-1] - t[late][0])


@pytest.mark.parametrize("axis", ["along", "across"])
def test_terminal_speed_of_a_pulled_floating_body(axis: str):
    """SPEC 4b's closed forms within 5 %: along F = 1/2 rho C_t P L v^2, across
    F = 1/2 rho C_n h L v^2 (P, h at the floating depth). From rest v = v_T tanh(t / tau),
    tau = n m v_T / F (1.8 s along, 0.43 s across): 8 s and 3 s leave < 3e-4 of v_T."""
    pull = 0.1
    sec = hull_section(np.array([floating_depth()]), WATER.hull_radius)
    if axis == "along":
        direction = np.array([1.0, 0.0, 0.0])
        gain = WATER.density * WATER.tangential_drag_coefficient * sec.perimeter[0]
        duration = 8.0
    else:
        direction = np.array([0.0, 1.0, 0.0])
        gain = WATER.density * WATER.normal_drag_coefficient * sec.draft[0]
        duration = 3.0
    expected = math.sqrt(2 * pull / (gain * BODY_LENGTH))
    velocity = pulled_com_velocity(pull * direction, duration)
    assert velocity @ direction == pytest.approx(expected, rel=0.05)
    assert abs(velocity @ np.cross(direction, [0.0, 0.0, 1.0])) < 0.05 * expected


def test_dm_control_physics_steps_the_same_law():
    """The suite's physics (its steps shifted by half a step: mj_step2, or the split, then
    mj_step1; the refined start's substeps first) reproduces the stepper's run
    (``Stepper.run``) from the same state after mj_forward, as for the points law, into the
    splash, where steps are split: the same operations, 1e-12."""
    from softsnake_mj.physics import SnakePhysics

    scenario = scenarios.drop(water=WATER, duration=0.5)
    snake = SnakeModel.build(scenario)
    physics = SnakePhysics.build(PARAMS, WATER, MjcfOptions())
    assert physics.readout.law == kernel.VOLUME
    physics.data.qpos[:] = snake.data.qpos
    physics.forward()
    n = int(round(0.4 / snake.model.opt.timestep))  # 0.4 s: into the splash
    physics.step(n)
    snake.stepper.run(snake.data, np.zeros((n, pressure_count(snake.model))), 0)
    np.testing.assert_allclose(physics.data.qpos, snake.data.qpos, atol=1e-12)
    assert physics.skin()[0].shape == (WATER.n_points(PARAMS.n_modules), 3)


def test_trajectory_slice_fields_round_trip(tmp_path):
    """The MuJoCo Trajectory carries the law's slice fields (S = 60) and saves them."""
    traj = simulate(unactuated(WATER, 0.2, floating_q0(WATER)))
    n_slices = PARAMS.n_modules * WATER.slices_per_module
    assert traj.slice_force.shape == (traj.t.size, n_slices, 3)
    assert traj.slice_area.shape == traj.slice_length.shape == (traj.t.size, n_slices)
    assert np.all(traj.skin_force == 0.0)  # no point forces under a slice law
    np.testing.assert_allclose(traj.water_force[:, 2], PARAMS.weight, rtol=1e-6)
    loaded = type(traj).load(traj.save(tmp_path / "float.npz"))
    for name in ("slice_centre", "slice_force", "slice_moment", "slice_area", "slice_length"):
        np.testing.assert_array_equal(getattr(loaded, name), getattr(traj, name))


# -- any root and actuation (MjcfOptions.root, .actuation) -----------------------------------
def layout_of(options: MjcfOptions) -> tuple[int, str, str]:
    return options.links_per_module, options.actuation, options.root


def at_reference_pose(snake: SnakeModel, q: np.ndarray, qd: np.ndarray) -> None:
    d = snake.data
    d.qpos[:] = qpos_from_reference(q, PARAMS, *layout_of(snake.options))
    d.qvel[:] = qvel_from_reference(q, qd, PARAMS, *layout_of(snake.options))
    mujoco.mj_forward(snake.model, d)


def copy_motion(src: SnakeModel, dst: SnakeModel, q: np.ndarray) -> None:
    """``dst`` (another root) at ``src``'s state: the pose q mapped, the joint rates copied and
    the root link's motion read from ``src`` (exact, where mapping Q' differentiates
    numerically to ~1e-9)."""
    d, m = dst.data, dst.model
    d.qpos[:] = qpos_from_reference(q, PARAMS, *layout_of(dst.options))
    root = m.body_rootid[m.body("link0").id]
    at_src = src.model.body(m.body(root).name).id
    vel = np.empty(6)  # [angular, linear] at the body's origin, world axes
    mujoco.mj_objectVelocity(src.model, src.data, mujoco.mjtObj.mjOBJ_BODY, at_src, vel, 0)
    d.qvel[0:3] = vel[3:]
    d.qvel[3:6] = src.data.xmat[at_src].reshape(3, 3).T @ vel[:3]  # the free joint's body axes
    for k in range(1, link_ids(src).size):  # dof address = qpos address - 1 after the free joint
        for kind in ("slide", "hinge"):
            a, b = src.model.joint(f"{kind}{k}"), m.joint(f"{kind}{k}")
            d.qvel[b.dofadr[0]] = src.data.qvel[a.dofadr[0]]
    mujoco.mj_forward(m, d)


def bent_moving_pose(bend: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """A bent (0.1 rad per link), extended, rolled, moving pose, the head wet, the tail dry."""
    rng = np.random.default_rng(1)
    q = np.array(floating_q0(WATER, dz=0.03))
    q[3:6] = (0.4, 0.1, -0.05)
    ext = rng.uniform(0.005, 0.03, PARAMS.n_modules)
    q[6::2], q[7::2] = ext + bend * PARAMS.radius, ext - bend * PARAMS.radius
    return q, rng.normal(0.0, 0.1, PARAMS.n_dof)


def layout(actuation: str, root: str = "middle") -> MjcfOptions:
    """Options of one actuation and root (spatial tendons need an implicit integrator)."""
    integrator = "implicitfast" if actuation == "spatial" else "Euler"
    return MjcfOptions(actuation=actuation, root=root, integrator=integrator)


@pytest.mark.parametrize("actuation", ["spatial", "fixed"])
def test_the_hull_kernel_follows_the_root(actuation):
    """Root "middle" renumbers bodies and joints; at the same state the slices, their forces,
    the sampling map's terms and every link's wrench are the tail root's to round-off (1e-12
    of the largest entry: the same chain, its frames reached through other products)."""
    q, qd = bent_moving_pose()
    start = unactuated(WATER, 0.1, floating_q0(WATER))
    tail = SnakeModel.build(start, layout(actuation, "tail"))
    middle = SnakeModel.build(start, layout(actuation, "middle"))
    assert np.array_equal(link_ids(tail), np.arange(1, link_ids(tail).size + 1))
    assert not np.array_equal(link_ids(middle), link_ids(tail))  # renumbered: the test can fail
    at_reference_pose(tail, q, qd)
    copy_motion(tail, middle, q)
    sa, sb = hull(tail), hull(middle)
    area = sa[slices.SCAL, :, 2]
    assert area.any() and not area.all()
    for row in range(slices.N_SLICE_ROWS):
        a, b = sa[row], sb[row]
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-12 * np.abs(a).max(), err_msg=row)
    (wa, ga, ra), (wb, gb, rb) = wrenches(tail), wrenches(middle)
    assert rb == pytest.approx(ra, rel=1e-12) and ra > 0
    np.testing.assert_allclose(wb, wa, rtol=0, atol=1e-12 * np.abs(wa).max())
    np.testing.assert_allclose(gb, ga, rtol=0, atol=1e-12 * np.abs(ga).max())


def test_fixed_actuation_samples_the_same_hull():
    """Straight, "fixed" and "spatial" map Q to the same joints (slide e / N either way), so
    the slices agree to round-off, velocities too (the same joint rates, e' / N). Bent, the
    module lengths (what both read from their joints) and the tangents (the same hinge
    angles) still agree to 1e-12; the
    centres move by the slides' difference (fixed: e / N; spatial: the arc's chord, ~ theta^2
    L / 24 N): each step's node by at most the sum of |ds| before it, its slices by one more
    |ds| (the Bezier parameter), so at most 2 sum |ds| (docs/mujoco.md, "Fixed actuators")."""
    snakes = [
        SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER)), layout(a))
        for a in ("spatial", "fixed")
    ]
    for bend in (0.0, 0.5):
        q, qd = bent_moving_pose(bend)
        if bend:
            qd[6:] = 0.0  # the joint rates map differently where bent; compare positions
        for sn in snakes:
            at_reference_pose(sn, q, qd)
        if bend == 0.0:  # exact rates: fixed's map is linear, spatial's a difference quotient
            snakes[0].data.qvel[:] = snakes[1].data.qvel
            mujoco.mj_forward(snakes[0].model, snakes[0].data)
        sa, sb = (hull(sn) for sn in snakes)
        length = slices.SCAL
        np.testing.assert_allclose(sb[length, :, 0], sa[length, :, 0], rtol=1e-12)
        np.testing.assert_allclose(sb[slices.T], sa[slices.T], rtol=0, atol=1e-12)
        if bend == 0.0:
            for row in (slices.C, slices.V, slices.OMEGA):
                a, b = sa[row], sb[row]
                np.testing.assert_allclose(b, a, rtol=0, atol=1e-12 * max(np.abs(a).max(), 1))
            continue
        slides = [sn.data.qpos[table(sn, tables.O_SLIDE_QPOS, less=1)] for sn in snakes]
        bound = 2 * np.abs(slides[1] - slides[0]).sum()
        error = np.abs(sb[slices.C] - sa[slices.C]).max()
        assert 0 < error <= bound, (error, bound)


def test_drop_with_the_fast_options_floats_at_the_floating_depth():
    """MjcfOptions.fast() (fixed actuators, Euler, root "middle", refined start) on the
    volume water: the drop settles within 1 % of the draft (as the default options do)."""
    traj = simulate(scenarios.drop(water=WATER, duration=4.0), MjcfOptions.fast())
    depth = WATER.surface_z - traj.slice_centre[-1, :, 2]
    expected = floating_depth()
    assert np.abs(depth - expected).max() < 0.01 * (WATER.hull_radius + expected)
    assert traj.water_force[-1, 2] == pytest.approx(PARAMS.weight, rel=1e-3)
