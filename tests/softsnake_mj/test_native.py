"""The "native" water: its coefficient hook (``MjcfOptions.native``) and its physics."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from custom_model import Gait, SnakeParams, WaterParams, scenarios
from softsnake_mj import MjcfOptions, NativeCoefficients, native_coefficients, simulate
from softsnake_mj.model import derive_timestep, stability_limit
from softsnake_mj.model.assemble import probe_model
from softsnake_mj.model.timestep import RELAXATION_STEPS, SAFETY_NATIVE
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water.coefficients import VERTICAL_DRAG_FRACTION

DEFAULT = native_coefficients(WaterParams())


def _fall(coef: NativeCoefficients | None, seconds: float = 0.2):
    """The drop's fall at one step size and with the drag implicit (implicitfast), the scheme
    whose O(dt) bound the fall tests use (test_physics.test_free_fall_before_contact)."""
    options = MjcfOptions(
        water="native", native=coef, integrator="implicitfast", transient_substeps=1
    )
    return simulate(scenarios.drop(duration=seconds), options)


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("drag_sphere_radius", 0.0),
        ("blunt_drag", -1.0),
        ("blunt_drag", float("inf")),
        ("support_stiffness", 0.0),
        ("support_damping", float("nan")),
        ("support_damping", True),
    ],
)
def test_invalid_coefficients_name_the_field(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=f"NativeCoefficients.{field}"):
        dataclasses.replace(DEFAULT, **{field: value})


def test_options_reject_other_types() -> None:
    with pytest.raises(ValueError, match="MjcfOptions.native"):
        MjcfOptions(water="native", native={"blunt_drag": 1.0})


def test_none_means_derived() -> None:
    """native=None and native=native_coefficients(water) give the same model."""
    a = _fall(None, 0.1)
    b = _fall(DEFAULT, 0.1)
    np.testing.assert_array_equal(a.com, b.com)


@pytest.mark.parametrize("scale", [1.0, 0.25, 4.0])
def test_drag_needle_is_the_laws_drag_horizontally_and_small_vertically(scale: float) -> None:
    """The drag needles of the floating straight body translating at v: MuJoCo's total fluid
    force is the law's -k |v| v (k = 62 C_D rho A / 2, times the blunt_drag's scale) in every
    horizontal direction and VERTICAL_DRAG_FRACTION of it for a vertical motion, to round-off
    (the needles project the sphere's area pi a^2 horizontally); the per-point report sums to
    it (MuJoCo's projected-area formula in the readout)."""
    sc = scenarios.gait_scenario("still", Gait(0.0, 0.0, 1.0, 0.0), duration=0.1)
    coef = dataclasses.replace(DEFAULT, blunt_drag=scale * DEFAULT.blunt_drag)
    snake = SnakeModel.build(sc, MjcfOptions(water="native", native=coef))
    w = sc.water
    k = scale * 62 * 0.5 * w.drag_coefficient * w.density * w.point_area
    d = snake.data
    for direction, gain in (((1, 0, 0), 1.0), ((0.6, -0.8, 0), 1.0), ((0, 0, 1), None)):
        gain = VERTICAL_DRAG_FRACTION if gain is None else gain
        v = 0.05 * np.asarray(direction, float)
        d.qvel[:] = 0.0
        d.qvel[:3] = v
        mujoco.mj_forward(snake.model, d)
        expected = -gain * k * np.linalg.norm(v) * v
        np.testing.assert_allclose(d.qfrc_fluid[:3], expected, rtol=1e-9, atol=1e-15)
        drag = snake.native_point_forces().sum(axis=0) - d.qfrc_actuator[:3]
        np.testing.assert_allclose(drag, d.qfrc_fluid[:3], rtol=1e-9, atol=1e-15)


def _limit(water: str, integrator: str) -> float:
    p, w = SnakeParams(), WaterParams()
    o = MjcfOptions(water=water, integrator=integrator)
    model = probe_model(p, w, o, 1e-3)
    return stability_limit(model, p, w, o)


@pytest.mark.slow
def test_native_timestep_derivation() -> None:
    """The native support's actuators are the points law's spring-damper on the same 62
    floating points: under Euler (the default) both are explicit, so the native heave mode has
    the points one's limit, and the default native step is min(SAFETY_NATIVE * limit, the
    relaxation cap eta / K / 10 = 4.7 ms) = 4.7 ms, rounded down to 1/240 s. implicitfast
    takes the actuators' damping into its velocity derivatives (a larger limit than the
    points', whose support stays an applied force); "discrete" their stiffness too: no limit
    at all for native, while the points support keeps its explicit limit."""
    p, w = SnakeParams(), WaterParams()
    points, native = _limit("law", "implicitfast"), _limit("native", "Euler")
    assert native == pytest.approx(points, rel=1e-6)
    assert _limit("native", "implicitfast") > 1.1 * points
    cap = p.damping / p.stiffness / RELAXATION_STEPS
    assert SAFETY_NATIVE * native > cap
    assert derive_timestep(p, w, MjcfOptions(water="native")) == pytest.approx(1 / 240, rel=1e-12)
    assert _limit("native", "discrete") == pytest.approx(0.05)  # the bisection's upper end
    assert _limit("law", "discrete") == pytest.approx(points, rel=1e-6)


def test_discrete_support_floats_at_a_large_step() -> None:
    """With integrator "discrete" the drop settles to the exact float at 1/30 s, 4.9 times
    Euler's limit (the support actuators are implicit): weight carried within 2 % by the 62
    floating points, the base at the reference's float height within 1 % of the depth."""
    sc = scenarios.drop()
    tr = simulate(sc, MjcfOptions(water="native", integrator="discrete", timestep=1 / 30))
    assert abs(tr.water_force[-1, 2] / sc.params.weight - 1) < 0.02
    assert tr.n_submerged[-1] == 62
    depth = sc.params.weight / (62 * sc.water.support_stiffness)
    z_float = sc.params.radius * abs(math.sin(math.radians(252))) - depth
    assert abs(tr.tail[-1, 2] - z_float) < 0.01 * depth


@pytest.mark.slow
def test_default_step_converges_on_gait1() -> None:
    """Gait 1 for 3 s (the start, whose pressure step drives the largest joint rates, and the
    first swimming) at the default native step h = 1/240 s, h/2 and h/4. MuJoCo's schemes are
    first order, so the differences must halve with the step (ratio 2, accepted in
    [1.6, 2.5]), and the first-order estimate of the error at h, e(h) = 4/3 |x_h - x_h/4|,
    must stay small against what is being simulated: the bend within 0.03 rad (the chain's
    own spatial error at the largest bend, phi^3 / (24 N^2) = 0.029 rad, see mjcf) and the
    CoM within 10 % of its travel in the window (the native model's own difference from the
    reference swimming speed is about 7 %). Measured: ratio 2.0, e(h) 0.026 rad, CoM 8 %."""
    sc = scenarios.gait1(duration=3.0)
    runs = [simulate(sc, MjcfOptions(water="native", timestep=1 / (240 * k))) for k in (1, 2, 4)]
    assert runs[0].metadata["solver"]["timestep"] == pytest.approx(1 / 240)
    h, h2, h4 = runs
    for field, bound in (("bend", 0.03), ("com", 0.1 * np.linalg.norm(h4.com[-1] - h4.com[0]))):
        x, x2, x4 = (getattr(r, field) for r in runs)
        ratio = np.abs(x - x2).max() / np.abs(x2 - x4).max()
        assert 1.6 < ratio < 2.5, (field, ratio)
        assert 4 / 3 * np.abs(x - x4).max() < bound, field


def test_support_gives_the_laws_resultant_on_a_tilted_float() -> None:
    """A straight, unactuated chain 1 mm below its float, pitched and rolled (0.003, 0.01
    rad), at rest: every keel point is wet and no other. A support stands for the n keel
    points of one row on two links, at their centroid with n k_w: while they are all wet its
    force is exactly the sum of theirs (the law is linear), so the resultant force and the roll
    moment equal the points law's (k_w times each depth, at the kernel's skin points) to
    round-off; the pitch moment misses what each pair's own spread along the body carries,
    sum_i (p_i - centroid) x F_i (the pair's pitch stiffness about its centroid, k_w n h^2:
    the pitch stiffness of the whole float 0.3 % low; docs/mujoco.md "Water models")."""
    from custom_model.water import PointsLaw
    from softsnake_mj.model import chain_geometry, pressure_count
    from softsnake_mj.model.native import NativeLayout
    from softsnake_mj.simulate import SnakeModel

    sc = scenarios.drop()
    p, w = sc.params, sc.water
    depth = p.weight / (62 * w.support_stiffness)  # the float's keel depth
    q0 = np.zeros(p.n_dof)
    q0[2] = p.radius * abs(math.sin(math.radians(252))) - depth - 1e-3
    q0[4], q0[5] = 0.003, 0.01
    scenario = dataclasses.replace(sc, q0=tuple(q0))
    native = SnakeModel.build(scenario, MjcfOptions(water="native"))
    points = SnakeModel.build(scenario, MjcfOptions())
    m, d = native.model, native.data
    mujoco.mj_forward(m, d)
    force, moment = np.zeros(3), np.zeros(3)
    for i in range(pressure_count(m), m.nu):
        lift = np.array([0.0, 0.0, d.actuator_force[i]])
        force += lift
        moment += np.cross(d.site_xpos[m.actuator(i).trnid[0]], lift)
    x = points.readout.rings(points.data)[1]
    assert (x[:, 2] < w.surface_z).sum() == 62  # the keel rows, and only they
    law = PointsLaw(w).forces(x, np.zeros_like(x)).force
    assert force[2] > 1.5 * p.weight  # sunk 1 mm (float: 0.47 mm): the support pushes back
    np.testing.assert_allclose(force, law.sum(axis=0), rtol=1e-10, atol=1e-12)
    spread = np.zeros(3)  # what the lumping leaves out: each group's own moment
    layout = NativeLayout.of(chain_geometry(p, w, MjcfOptions().links_per_module))
    for groups in layout.support.values():
        for _, pts in groups:
            spread += np.cross(x[pts] - x[pts].mean(axis=0), law[pts]).sum(axis=0)
    ref = np.cross(x, law).sum(axis=0)
    np.testing.assert_allclose(moment, ref - spread, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    assert abs(moment[0] - ref[0]) < 1e-9 * abs(ref[0])  # roll: exact (rows keep their side)
    assert 0 < np.abs(spread).max() < 1e-3 * np.abs(ref).max()  # pitch: measured 3e-4
