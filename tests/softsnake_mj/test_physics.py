"""Physics of the MuJoCo backend against what the model predicts."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from custom_model import Gait, Scenario, SimulationError, SnakeParams, WaterParams, scenarios
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.law import tables
from softsnake_mj.model import rest_shape_prediction, stability_limit
from softsnake_mj.model.assemble import probe_model
from softsnake_mj.model.root import joint_addresses
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water.coefficients import VERTICAL_DRAG_FRACTION
from tests.softsnake_mj.test_law_kernel import law_qfrc

REST_PRESSURES = (3.0, 0.0, 2.4, 0.6, 0.5, 2.0)  # bar: the largest bend and two others


def _ramp(pressures: tuple[float, ...], rise: float = 0.5) -> Gait:
    """Pressures eased in over ``rise`` seconds ((1 - cos) ramp): a step would excite joint
    rates of ~20 rad/s whose O(dt) angular-momentum error leaves the free snake spinning."""
    target = np.asarray(pressures)

    def f(t: float) -> np.ndarray:
        return target * 0.5 * (1 - math.cos(math.pi * min(t / rise, 1.0)))

    return Gait.from_function(f, name="ramp")


@pytest.mark.parametrize("links", [5, 8])
def test_rest_shape_under_constant_pressure(links: int) -> None:
    """Gravity and water off: the tendons settle at L0 + k_p P / K exactly, so the chain rests
    where the chord equations put it (rest_shape_prediction; the residual is the tendon
    relaxation after 2.5 s, exp(-50) of the 47 ms time constant, and the slight spin-up
    the transient leaves: < 1e-4 rad, < 1e-6 m measured ~2e-5 and 1e-7). Against the
    reference's l = k_p P / K the chain over-bends by phi^3 / (24 N^2) and over-extends by
    L (phi/N)^2 / 24 (mjcf docstring); the next terms are 3 phi^5 / (640 N^4) (3 % of the
    first at phi = 2.6, N = 5) and the asymmetry of off-mid steps, so the leading term must
    predict the discrepancy to 10 % (+ the 1e-4 rad / 1e-6 m residual)."""
    p = SnakeParams(gravity=0.0)
    sc = Scenario("rest", p, WaterParams(model="none"), _ramp(REST_PRESSURES), 2.5)
    spatial = MjcfOptions(links_per_module=links, actuation="spatial", integrator="implicitfast")
    tr = simulate(sc, spatial)  # the chord equations are the spatial tendons' (fixed: exact)
    bend, ext = tr.bend[-1], tr.extension[-1]
    phi_pred, ext_pred = rest_shape_prediction(p, np.array(REST_PRESSURES), links)
    np.testing.assert_allclose(bend, phi_pred, atol=1e-4)
    np.testing.assert_allclose(ext, ext_pred, atol=1e-6)
    ell = p.pressure_gain * np.array(REST_PRESSURES) / p.stiffness
    phi_ref = (ell[0::2] - ell[1::2]) / (2 * p.radius)
    ext_ref = 0.5 * (ell[0::2] + ell[1::2])
    lead_phi = phi_ref**3 / (24 * links**2)
    lead_ext = (p.rest_length + ext_ref) * (phi_ref / links) ** 2 / 24
    assert np.all(np.abs(bend - phi_ref - lead_phi) <= 0.1 * np.abs(lead_phi) + 1e-4)
    assert np.all(np.abs(ext - ext_ref - lead_ext) <= 0.1 * lead_ext + 1e-6)


@pytest.mark.parametrize("water", ["law", "native"])
def test_free_fall_before_contact(water: str) -> None:
    """Until the lowest skin row (r sin 252 deg below the base) reaches the surface at
    t = sqrt(2 (0.3 - 0.951 r) / g) = 0.242 s, the points law falls freely: semi-implicit Euler
    gives exactly z_n = z0 - g dt^2 n (n + 1) / 2, i.e. z0 - g t^2/2 - g t dt / 2. "native"
    has MuJoCo's fluid drag everywhere (no free surface), but its drag needles give a vertical
    motion VERTICAL_DRAG_FRACTION of the keel drag k = 62 C_D rho A / 2 = 3.1 kg/m, so
    z = z0 - ln(cosh(t sqrt(g k' / M))) M / k' with k' = k / 100, within the same O(dt)
    bound: nearly a free fall, as the reference's."""
    sc = scenarios.drop(duration=0.2)
    # one step size; the native drag implicit (implicitfast), the scheme of the bound below
    integrator = "implicitfast" if water == "native" else "Euler"
    tr = simulate(sc, MjcfOptions(water=water, integrator=integrator, transient_substeps=1))
    dt = tr.metadata["solver"]["timestep"]
    t, z = tr.t, tr.com[:, 2]
    g, z0 = sc.params.gravity, sc.q0[2]
    assert not tr.submerged.any()
    if water == "law":
        assert np.all(tr.skin_force == 0.0)
        n = np.rint(t / dt)
        np.testing.assert_allclose(z, z0 - g * dt * dt * n * (n + 1) / 2, atol=1e-12)
        assert np.all(np.abs(z - (z0 - g * t * t / 2)) <= g * t * dt / 2 + 1e-12)
    else:
        water_p = sc.water
        k = 62 * 0.5 * water_p.drag_coefficient * water_p.density * water_p.point_area
        kappa = VERTICAL_DRAG_FRACTION * k / sc.params.total_mass
        exact = z0 - np.log(np.cosh(t * np.sqrt(g * kappa))) / kappa
        assert np.all(np.abs(z - exact) <= g * t * dt / 2 + 1e-9)


@pytest.mark.parametrize(("water", "tol"), [("law", 0.005), ("native", 0.02)])
def test_drop_equilibrium(water: str, tol: float) -> None:
    """After the drop the total vertical water force carries the weight n m g = 2.943 N, and
    the snake floats where the reference does (base z 0.0114 m on the 62 lowest points)."""
    sc = scenarios.drop()
    tr = simulate(sc, MjcfOptions(water=water))
    fz = tr.water_force[-1, 2]
    assert abs(fz / sc.params.weight - 1) < tol
    assert tr.n_submerged[-1] == 62
    # Floating flat on the 62 lowest points (r sin 252 deg below the axis), each a spring
    # k_w: the base sits at r |sin 252| - n m g / (62 k_w) = 0.011413 m; within 1 % of the
    # 0.47 mm depth this checks the native contact stiffness derivation too.
    depth = sc.params.weight / (62 * sc.water.support_stiffness)
    z_float = sc.water.surface_z + sc.params.radius * abs(math.sin(math.radians(252))) - depth
    assert abs(tr.tail[-1, 2] - z_float) < 0.01 * depth


def _swimming_snake(water: str, seconds: float = 0.6) -> SnakeModel:
    sc = scenarios.gait1(duration=1.0)
    snake = SnakeModel.build(sc, MjcfOptions(water=water))
    dt = snake.model.opt.timestep
    n = int(round(seconds / dt))
    snake.advance(snake.controls(np.arange(n) * dt), 0.0)
    return snake


def test_points_forces_follow_the_law() -> None:
    """Mid-swim, the per-point forces are SPEC 4 on the points' positions and velocities
    (evaluated here independently), the generalised force MuJoCo receives on the free joint
    adds up to them (world force; moment about the root body's origin, in its frame), and the
    reported velocities are the time derivative of the reported positions."""
    snake = _swimming_snake("law")
    m, d, w = snake.model, snake.data, snake.scenario.water
    mujoco.mj_forward(m, d)
    # floating at the derived step: the callback applies the law unscaled
    assert d.userdata[tables.U_RATE] * m.opt.timestep <= tables.MAX_DAMPING_STEP
    _, x, v = snake.readout.rings(d)
    force, sub = snake.readout.point_forces(x, v)
    assert sub.sum() >= 40
    # Independent evaluation of SPEC 4.
    expected = np.zeros_like(x)
    for i in np.flatnonzero(x[:, 2] < w.surface_z):
        drag = -0.5 * w.drag_coefficient * w.density * w.point_area * np.linalg.norm(v[i]) * v[i]
        support = max(
            0.0, -w.support_stiffness * (x[i, 2] - w.surface_z) - w.support_damping * v[i, 2]
        )
        expected[i] = drag + np.array([0.0, 0.0, support])
    np.testing.assert_allclose(force, expected, rtol=1e-12, atol=1e-15)
    assert np.abs(force[:, :2]).max() > 1e-6  # the swimming drag is non-zero
    # The applied generalised force on the free joint: the same total force and moment (the
    # free joint has no spring or damper, so its passive force is the law's alone).
    qfrc = law_qfrc(snake)
    root = m.jnt_bodyid[0]
    np.testing.assert_allclose(qfrc[:3], force.sum(0), rtol=1e-10, atol=1e-14)
    moment = d.xmat[root].reshape(3, 3) @ qfrc[3:6]
    expected_moment = np.cross(x - d.xpos[root], force).sum(0)
    np.testing.assert_allclose(moment, expected_moment, rtol=1e-10, atol=1e-14)
    # Velocities: central difference of the positions along qvel (the blend of the two
    # bodies' rigid velocities is exact at nodes and off by O(h theta') between them:
    # 2 % of the largest point speed bounds it at N = 5).
    eps = 1e-6
    q0, qv = d.qpos.copy(), d.qvel.copy()
    pos = []
    for sign in (1.0, -1.0):
        d.qpos[:] = q0
        mujoco.mj_integratePos(m, d.qpos, qv, sign * eps)
        mujoco.mj_fwdPosition(m, d)
        pos.append(snake.readout.rings(d)[1])
    d.qpos[:] = q0
    fd = (pos[0] - pos[1]) / (2 * eps)
    assert np.abs(fd - v).max() <= 0.02 * np.abs(v).max()


def test_native_forces_are_mujocos() -> None:
    """The native per-point forces add up to MuJoCo's own: the support actuators' and the
    fluid's generalised forces on the free joint's translations (world frame: the totals;
    the pressure actuators act on the chain's joints alone)."""
    snake = _swimming_snake("native")
    m, d = snake.model, snake.data
    mujoco.mj_forward(m, d)
    per_point = snake.native_point_forces()
    total = d.qfrc_actuator[0:3] + d.qfrc_fluid[0:3]
    # Exact to rounding: SnakeModel strips the spheres' added mass (water.strip_added_mass),
    # so MuJoCo's fluid force is the blunt drag alone, as the per-point report assumes.
    assert np.all(m.geom_fluid[m.geom_fluid[:, 0] > 0, 6:12] == 0.0)
    np.testing.assert_allclose(per_point.sum(0), total, rtol=1e-10, atol=1e-14)
    assert np.abs(d.qfrc_fluid[0:2]).max() > 1e-6
    assert per_point[:, 2].sum() > 0.5 * snake.scenario.params.weight


@pytest.mark.slow
@pytest.mark.parametrize("water", ["law", "native"])
def test_gaits_stay_finite(water: str) -> None:
    """Both paper gaits at the default step without NaN (Trajectory rejects non-finite data):
    the full 3 periods for the law, one period for the slower "native"."""
    for make in (scenarios.gait1, scenarios.gait2):
        sc = make()
        if water == "native":
            sc = dataclasses.replace(sc, duration=sc.gait.period)
        tr = simulate(sc, MjcfOptions(water=water))
        assert np.all(np.isfinite(tr.com)) and tr.n_submerged.min() >= 40
        assert np.abs(tr.bend).max() > 2.0  # the gait really bends the modules


def test_divergence_names_the_time() -> None:
    """Undamped (eta = 0), every spring is explicit and the step limit is the stiffest mode's
    2 / omega (0.09 ms here, the equal-joint coupling's uneven modes); at 3 times it those
    modes grow 34-fold a step, and SimulationError must name the simulated time: the end of
    the output interval in which the state left its bounds (the check runs per output, 30 Hz).
    Constant pressures load a module's joints evenly, so only round-off seeds the uneven modes
    (measured: caught at 5/30 s)."""
    p, w, o = SnakeParams(damping=0.0, gravity=0.0), WaterParams(model="none"), MjcfOptions()
    model = probe_model(p, w, o, 1e-3)
    dt = 3.0 * stability_limit(model, p, w, o)
    sc = Scenario("diverge", p, w, Gait.constant((2.0, 1.0) * p.n_modules), 1.0)
    with pytest.raises(SimulationError, match=r"t = \d") as info:
        simulate(sc, MjcfOptions(timestep=dt))
    t = info.value.t
    assert 0.0 < t < sc.duration
    rate = sc.output_rate  # an output time, on the step nearest to it
    assert abs(t - round(t * rate) / rate) <= dt


def test_equality_coupling_keeps_modules_even() -> None:
    """During gait 1, once the start's violent joint rates have decayed (from 0.5 s), the
    modal coupling holds each module's hinges within 0.1 % of the largest hinge angle
    (measured 0.008 %, 0.0035 % from 1 s on; 0.23 % in the first 0.25 s at 10 links, where
    a neighbour coupling leaves 9 % and 0.4 % after 0.5 s) and its slides within
    1 um (measured 0.03 um); "free" coupling has no stiffness against uneven bending and
    spreads a thousand times wider (measured 10 %), which is what the coupling is for."""
    spreads = {}
    for coupling in ("equality", "free"):
        snake = SnakeModel.build(scenarios.gait1(duration=2.0), MjcfOptions(coupling=coupling))
        dt, o = snake.model.opt.timestep, snake.options
        slide_adr, hinge_adr = joint_addresses(
            snake.scenario.params.n_modules * o.links_per_module, o.root
        )
        ctrl = snake.controls(np.arange(int(round(2.0 / dt))) * dt)
        hinge = slide = largest = 0.0
        for i in range(0, len(ctrl), 30):
            snake.advance(ctrl[i : i + 30], i * dt)
            if (i + 30) * dt < 0.5:
                continue
            th = snake.data.qpos[hinge_adr].reshape(-1, o.links_per_module)
            sl = snake.data.qpos[slide_adr].reshape(-1, o.links_per_module)
            hinge = max(hinge, np.ptp(th, axis=1).max())
            slide = max(slide, np.ptp(sl, axis=1).max())
            largest = max(largest, np.abs(th).max())
        spreads[coupling] = (hinge, slide, largest)
    hinge, slide, largest = spreads["equality"]
    assert hinge < 1e-3 * largest and slide < 1e-6
    assert spreads["free"][0] > 100 * hinge


def test_points_drop_lands_without_a_numerical_bounce() -> None:
    """At the default step the drop reaches the water at 2.4 m/s and wets up to ~10 points per
    link at once: explicit support damping would reverse the heave (dt c_w n / m > 1) and bounce
    the snake ~15 cm back up (measured without the split). With the splash substepped, the
    CoM height follows the reference's (solved implicitly) everywhere within 6 mm: twice the
    free-fall lead g dt t / 2 = 3.3 mm of MuJoCo's first-order step at impact (t = 0.2 s)."""
    from custom_model.simulate import simulate as reference

    sc = scenarios.drop(duration=1.0)
    ref = reference(sc)
    mj = simulate(sc, MjcfOptions())
    assert np.abs(mj.com[:, 2] - ref.com[:, 2]).max() < 6e-3
    assert mj.com[-1, 2] == pytest.approx(ref.com[-1, 2], abs=1e-5)
