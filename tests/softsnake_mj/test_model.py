"""The generated MJCF: it compiles and runs, its mass and geometry match the reference, the
committed models are current and load in MuJoCo and dm_control."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest
from dm_control import mjcf as dm_mjcf

from custom_model import GAIT1, Scenario, SnakeParams, WaterParams
from custom_model.kinematics import SnakeKinematics
from softsnake_mj import (
    MjcfOptions,
    build_mjcf,
    qpos_from_reference,
    qvel_from_reference,
    reference_from_qpos,
    simulate,
)
from softsnake_mj.model import default_models, model_paths, pressure_count
from softsnake_mj.model.assemble import probe_model

FLOAT_Z = 0.0114  # m: the reference's floating base height (SPEC facts), a start near rest


@pytest.mark.parametrize(
    ("n", "links", "coupling", "water"),
    [
        (1, 2, "equality", "law"),
        (2, 3, "free", "native"),
        (3, 5, "equality", "native"),
        (3, 5, "free", "law"),
        (4, 8, "equality", "law"),
        (5, 4, "free", "native"),
        (2, 16, "equality", "native"),
    ],
)
def test_compiles_and_runs(n: int, links: int, coupling: str, water: str) -> None:
    params = SnakeParams(n_modules=n)
    q0 = np.zeros(params.n_dof)
    q0[2] = FLOAT_Z
    q0[6:] = 0.0325  # the gait's mean extension
    sc = Scenario("smoke", params, WaterParams(), GAIT1, 0.3, tuple(q0))
    tr = simulate(sc, MjcfOptions(links_per_module=links, coupling=coupling, water=water))
    n_pts = WaterParams().n_points(n)
    assert tr.backend == "mujoco"
    assert tr.skin.shape == (10, n_pts, 3) and tr.skin_force.shape == (10, n_pts, 3)
    assert tr.backbone.shape == (10, 10 * n + 1, 3)
    assert tr.bend.shape == (10, n) and tr.pressure.shape == (10, 2 * n)
    np.testing.assert_allclose(tr.t, np.arange(10) / 30.0)
    solver = tr.metadata["solver"]
    for key in ("wall_s", "realtime_factor", "timestep", "links_per_module", "water", "coupling"):
        assert key in solver
    assert solver["water"] == water and solver["links_per_module"] == links
    assert tr.metadata["scenario"]["name"] == "smoke"


def test_mass_and_inertia_equal_the_thin_disc_body() -> None:
    """Straight, the lumped links are uniform segments: mass n m, CoM at n L0 / 2 and the
    inertia of the continuous thin-disc rod, M r^2 / 2 about the axis and
    M ((n L0)^2 / 12 + r^2 / 4) across, to rounding."""
    p = SnakeParams()
    model = mujoco.MjModel.from_xml_string(build_mjcf(p, WaterParams(), MjcfOptions()))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    mass = model.body_mass[1:]
    assert mass.sum() == pytest.approx(p.total_mass, rel=1e-12)
    com = data.subtree_com[1]
    np.testing.assert_allclose(com, [p.n_modules * p.rest_length / 2, 0, 0], atol=1e-12)
    inertia = np.zeros((3, 3))
    for b in range(1, model.nbody):
        rot = data.ximat[b].reshape(3, 3)
        d = data.xipos[b] - com
        inertia += rot @ np.diag(model.body_inertia[b]) @ rot.T
        inertia += model.body_mass[b] * (d @ d * np.eye(3) - np.outer(d, d))
    total, r, length = p.total_mass, p.radius, p.n_modules * p.rest_length
    expected = np.diag([total * r * r / 2, *(2 * [total * (length**2 / 12 + r * r / 4)])])
    np.testing.assert_allclose(inertia, expected, rtol=1e-10, atol=1e-16)


@pytest.mark.parametrize("links", [2, 5, 10])
def test_coordinate_maps(links: int) -> None:
    """q0 -> qpos -> Q round-trips; node frames equal the reference's slice frames exactly;
    node positions are exact where the steps are symmetric and otherwise off by the tilt of
    asymmetric steps: with u - w = s - e, a step's chord turns by theta (u - w) / (2 (u + w))
    less than the arc's, so module j turns everything after it by at most
    delta_j = N theta_j |s_j - e| / (2 (a + s_j)) and the nodes move by at most
    sum_j delta_j (length from module j to the head) (an upper bound: measured 4-30 times
    below it, the tilts of consecutive steps partly cancel)."""
    p = SnakeParams()
    layout = ("spatial", "tail")  # the spatial tendons' chord map, bodies in chain order
    options = MjcfOptions(
        links_per_module=links, actuation="spatial", root="tail", integrator="implicitfast"
    )
    model = mujoco.MjModel.from_xml_string(build_mjcf(p, WaterParams(model="none"), options))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(links)
    kin = SnakeKinematics(p, np.arange(p.n_modules * links + 1) / links)
    e = 0.5 * p.free_extension / links
    a = p.rest_length / links
    for _ in range(5):
        q = np.zeros(p.n_dof)
        q[0:3] = rng.normal(size=3) * 0.1
        q[3:6] = rng.normal(size=3) * 0.3
        q[6:] = rng.uniform(0.0, p.free_extension, p.n_actuators)
        data.qpos[:] = qpos_from_reference(q, p, links, *layout)
        mujoco.mj_kinematics(model, data)
        back = reference_from_qpos(data.qpos, p, links, *layout)
        np.testing.assert_allclose(back, q, atol=1e-12)
        ref = kin.evaluate(q)
        np.testing.assert_allclose(data.xmat[1:].reshape(-1, 3, 3), ref.R, atol=1e-12)
        theta, slide = data.qpos[8::2][::links], data.qpos[7::2][::links]
        delta = links * np.abs(theta) * np.abs(slide - e) / (2 * (a + slide))
        length = p.rest_length + 0.5 * (q[6::2] + q[7::2])
        reach = np.cumsum(length[::-1])[::-1]
        bound = float(delta @ reach) + 1e-12
        err = np.abs(data.xpos[1:] - ref.x).max()
        assert err <= bound, (err, bound)


def test_initial_velocity_map() -> None:
    """qvel of Q' moves the chain as Q' moves the reference (finite difference of the map)."""
    p = SnakeParams()
    rng = np.random.default_rng(3)
    q = np.zeros(p.n_dof)
    q[3:6] = rng.normal(size=3) * 0.3
    q[6:] = rng.uniform(0.0, 0.05, p.n_actuators)
    qd = rng.normal(size=p.n_dof)
    model = mujoco.MjModel.from_xml_string(build_mjcf(p, WaterParams(model="none"), MjcfOptions()))
    eps = 1e-6
    qvel = qvel_from_reference(q, qd, p)
    moved = qpos_from_reference(q, p).copy()
    mujoco.mj_integratePos(model, moved, qvel, eps)
    back = reference_from_qpos(moved, p)
    np.testing.assert_allclose((back - q) / eps, qd, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize(("name", "water"), [("points", "law"), ("native", "native")])
def test_committed_models_are_current_and_load(name: str, water: str) -> None:
    """models/ holds the robot files and the scenes that include them, as generated for the
    defaults; regenerate with ``python -m softsnake_mj --write models/`` when this fails. The
    scene loaded from disk (the include resolved by MuJoCo and by dm_control) compiles to
    build_mjcf's model. The files are named by what they run: the points law itself
    ("points") and its native approximation."""
    robot, scene = model_paths(name)
    files = default_models()
    for path in (robot, scene):
        assert path.read_text() == files[path.name], "models/ is stale: python -m softsnake_mj"
    model = mujoco.MjModel.from_xml_path(str(scene))
    assert pressure_count(model) == 2 * SnakeParams().n_modules
    inline = mujoco.MjModel.from_xml_string(
        build_mjcf(SnakeParams(), WaterParams(), MjcfOptions(water=water))
    )
    for field in ("body_mass", "body_inertia", "qpos0", "geom_pos", "tendon_stiffness", "opt"):
        a, b = getattr(model, field), getattr(inline, field)
        if field == "opt":
            assert (a.timestep, a.density) == (b.timestep, b.density)
        else:
            np.testing.assert_array_equal(a, b)
    root = dm_mjcf.from_path(str(scene))
    assert len(root.find_all("tendon")) >= 2 * SnakeParams().n_modules
    physics = dm_mjcf.Physics.from_mjcf_model(root)
    physics.step()


@pytest.mark.parametrize("links", [5, 10])
def test_timestep_derivation(links: int) -> None:
    """The derived step is the smaller of half the linear stability limit and
    MAX_DAMPING_STEP over the support damping's rate, rounded down to a divisor of 1/30 s.
    With the tendons implicit (implicitfast) the limit is the water heave mode (semi-implicit
    Euler with explicit k_w, c_w on the 62 floating points: dt <= (sqrt(c^2 + 4 w^2) - c) / w^2
    with w^2 = 62 k_w / M, c = 62 c_w / M, = 7.1 ms) and nothing else; under Euler (the
    default) the coupling springs are explicit and may limit it sooner. The rate
    max_b c_w n_b / m_b grows with the links (lighter links, as many keel points per unit
    length): it is what the law's kernel reports (userdata[U_RATE]) with the keel rows wet."""
    from softsnake_mj.law.tables import MAX_DAMPING_STEP, U_RATE
    from softsnake_mj.model import derive_timestep, stability_limit
    from softsnake_mj.model.coordinates import floating_qpos
    from softsnake_mj.model.timestep import support_damping_rate
    from softsnake_mj.simulate import SnakeModel

    p, w, o = SnakeParams(), WaterParams(), MjcfOptions(links_per_module=links)
    model = probe_model(p, w, o, 1e-3)
    limit = stability_limit(model, p, w, o)
    w2 = 62 * w.support_stiffness / p.total_mass
    c = 62 * w.support_damping / p.total_mass
    heave = (np.sqrt(c * c + 4 * w2) - c) / w2
    assert limit <= heave * (1 + 1e-6)  # Euler's explicit coupling springs may limit sooner
    before = MjcfOptions(links_per_module=links, actuation="spatial", integrator="implicitfast")
    limit_before = stability_limit(probe_model(p, w, before, 1e-3), p, w, before)
    assert 0.85 * heave < limit_before <= heave * (1 + 1e-6)  # implicit tendons: the heave
    rate = support_damping_rate(model, p, w, links)
    snake = SnakeModel.build(Scenario("float", p, w, GAIT1, 0.1), o)
    snake.data.qpos[:] = floating_qpos(p, w, links)  # the keel rows just under the surface
    mujoco.mj_forward(snake.model, snake.data)
    assert snake.data.userdata[U_RATE] == pytest.approx(rate, rel=1e-12)
    bound = min(0.5 * limit, MAX_DAMPING_STEP / rate)
    dt = derive_timestep(p, w, o)
    # The full bisection's bound rounded down to a divisor of 1/30 s, to the last bit: the
    # derivation's early stop (test_the_bisection_stops_once_the_rounded_step_is_settled)
    # changes nothing.
    assert dt == 1 / (30 * math.ceil(1 / (30 * bound)))
    assert dt <= bound and dt > bound * 0.9
    dry_water = dataclasses.replace(w, model="none")
    dry = stability_limit(probe_model(p, dry_water, before, 1e-3), p, dry_water, before)
    assert dry == pytest.approx(0.05)  # the bisection's upper end: no limit without water


def test_the_bisection_stops_once_the_rounded_step_is_settled() -> None:
    """``stability_limit(settled=...)`` returns the lower end of the first bracket the caller
    accepts, and the full bisection's limit (40 halvings) lies in that bracket: a step that is
    the same at both ends of it (derive_timestep's rounding) is the step of the full limit."""
    from softsnake_mj.model import stability_limit

    p, w, o = SnakeParams(), WaterParams(), MjcfOptions(links_per_module=4)
    model = probe_model(p, w, o, 1e-3)
    full = stability_limit(model, p, w, o)
    brackets = []

    def settled(lo: float, hi: float) -> bool:
        brackets.append((lo, hi))
        return hi / lo < 1.05

    early = stability_limit(model, p, w, o, settled=settled)
    lo, hi = brackets[-1]
    assert early == lo <= full <= hi and hi / lo < 1.05
    assert all(a <= lo and hi <= b for a, b in brackets)  # each bracket inside the last
    assert len(brackets) < 20  # 40 halvings reach a relative width of 1e-11, this one 5 %
