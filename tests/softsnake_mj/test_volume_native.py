"""The native approximation of the volume law (MuJoCo's actuators and inertia-box fluid model).

Asserted only what its construction makes physics predict: the float (the linearised spring's
force is the buoyancy at the floating depth), the small-motion frequencies (its stiffnesses are
the waterplane's), the drag of a horizontally translating level body in any direction and
the terminal speeds (the inertia boxes' per-axis drag is the law's), the chain's mass matrix
(the boxes' mass is taken from their links). Its swimming differs from the law's (one drag
sample per link, frozen coefficients, a small heave drag): measured in docs/volume.md, not
asserted.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from custom_model import scenarios
from custom_model.water.volume import hull_section
from softsnake_mj.model import build_mjcf, compile_model, pressure_count
from softsnake_mj.options import MjcfOptions
from softsnake_mj.simulate import SnakeModel, simulate
from softsnake_mj.water.volume_native import volume_native_coefficients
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

from .test_volume import history

NATIVE = MjcfOptions(water="native")


def support_force_z(snake: SnakeModel) -> float:
    """Total vertical force of the support actuators [N] (after mj_forward): their generalised
    force on the free joint's z (the pressure actuators act on the chain's joints alone)."""
    return float(snake.data.qfrc_actuator[2])


def box_of(model: mujoco.MjModel, body: int) -> np.ndarray:
    """The inertia box MuJoCo's fluid model infers for a body (b_x, b_y, b_z) [m]."""
    i, m = model.body_inertia[body], model.body_mass[body]
    return np.sqrt(6.0 * np.array([i[1] + i[2] - i[0], i[0] + i[2] - i[1], i[0] + i[1] - i[2]]) / m)


def test_native_model_carries_the_derived_support_and_drag_boxes():
    coef = volume_native_coefficients(PARAMS, WATER)
    options = MjcfOptions(water="native", links_per_module=5, root="tail")  # bodies in order
    xml = build_mjcf(PARAMS, WATER, options)
    assert "hull0_l" in xml and "hull0_r" in xml and "support0_" not in xml
    model = compile_model(PARAMS, WATER, options)
    nb = 3 * 5 + 1
    names = [model.body(i).name for i in range(model.nbody)]
    assert names[1 : nb + 1] == [f"link{k}" for k in range(nb)]  # the links keep ids 1 .. nb
    obj = mujoco.mjtObj.mjOBJ_BODY
    length = PARAMS.rest_length / 5
    box = box_of(model, mujoco.mj_name2id(model, obj, "hullbox3"))
    np.testing.assert_allclose(box, coef.drag_box(length), rtol=1e-9)
    areas = np.array([box[1] * box[2], box[0] * box[2], box[0] * box[1]])
    sec = hull_section(np.array([coef.float_depth]), WATER.hull_radius)
    law_lateral = WATER.normal_drag_coefficient * sec.draft[0] * length  # C_n h l
    law_axial = WATER.tangential_drag_coefficient * sec.perimeter[0] * length  # C_t P l
    np.testing.assert_allclose(areas[[0, 2]], [law_lateral, law_axial], rtol=1e-9)
    assert box[2] == pytest.approx(length, rel=1e-9)  # b_z = l: the turning segment's torque
    # The heave area left to the box: a few per cent of the law's C_n w' l, growing with the
    # link (4.6 % at these 5 links, 1.9 % at 10; docs/volume.md).
    law_heave = WATER.normal_drag_coefficient * sec.heave_width[0] * length
    assert areas[1] == pytest.approx(law_axial * length**2 / law_lateral, rel=1e-9)
    assert areas[1] < 0.05 * law_heave
    # The links' own geoms switch the inertia-box model off for them, with zero coefficients.
    geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "hulldrag3")
    assert model.geom_fluid[geom, 0] == 1.0 and np.all(model.geom_fluid[geom, 1:] == 0.0)
    # The pair of springs (K / 2 each at +-y_s) and their forces' pendulum term (F at height
    # z_s) have the buoyancy's roll stiffness rho g A e, and their dampers (C / 2 each) the
    # law's heave damping c_v w and roll damping c_r A / (pi R^2), per length.
    area, width = sec.area[0], sec.width[0]
    rho_g_a = WATER.density * PARAMS.gravity * area
    roll = coef.stiffness * coef.lateral_offset**2 + rho_g_a * coef.contact_height
    assert roll == pytest.approx(rho_g_a * WATER.hull_offset, rel=1e-12)
    assert coef.damping == pytest.approx(WATER.heave_damping * width, rel=1e-12)
    roll_damping = WATER.roll_damping * area / (math.pi * WATER.hull_radius**2)
    assert coef.damping * coef.lateral_offset**2 == pytest.approx(roll_damping, rel=1e-12)
    # Each actuator's bias: its share of the buoyancy at the float, rho g A l / 2 per site.
    aid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, "hull0_l")
    depth = coef.float_depth + WATER.hull_offset - coef.contact_height  # the site's, at d0
    offset, stiffness = model.actuator_biasprm[aid, :2]
    group = 1.5 * length  # the tail group: links 0 and 1 (l / 2 and l)
    assert offset - stiffness * depth == pytest.approx(0.5 * rho_g_a * group, rel=1e-9)


@pytest.mark.parametrize("direction", [(1, 0, 0), (0, 1, 0), (1, 1, 0), (3, -1, 0), (-2, 5, 0)])
def test_native_drag_is_the_laws_per_axis_drag_in_any_horizontal_direction(direction):
    """A straight, level body at the float translating at v (horizontal): MuJoCo's total fluid
    force is the law's quadratic drag, -1/2 rho L (C_t P |v_x| v_x, C_n h |v_y| v_y, 0), in
    every horizontal direction (the per-axis structure of the inertia-box model), to
    round-off. (Vertically the box keeps a few per cent of the law's heave drag, asserted
    above.)"""
    snake = SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER)), NATIVE)
    v = 0.05 * np.asarray(direction, float) / np.linalg.norm(direction)
    d = snake.data
    d.qvel[:] = 0.0
    d.qvel[:3] = v
    mujoco.mj_forward(snake.model, d)
    coef = volume_native_coefficients(PARAMS, WATER)
    areas = np.array([coef.drag_axial, coef.drag_lateral, 0.0]) * BODY_LENGTH
    expected = -0.5 * WATER.density * areas * np.abs(v) * v
    np.testing.assert_allclose(d.qfrc_fluid[:3], expected, rtol=1e-9, atol=1e-15)


def test_native_drag_boxes_keep_the_chains_mass_matrix():
    """The boxes' mass is taken from their links: at any pose, the chain's mass matrix and
    centre of mass are those of the chain without boxes (the points' native model, the same
    links), to round-off."""
    volume = SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER)), NATIVE).model
    points = SnakeModel.build(scenarios.drop(duration=0.1), NATIVE).model
    assert volume.nbody > points.nbody  # the boxes are there
    q = points.qpos0.copy()
    q[7:] += 0.1 * np.random.default_rng(1).standard_normal(points.nq - 7)
    out = []
    for model in (volume, points):
        data = mujoco.MjData(model)
        data.qpos[:] = q
        mujoco.mj_forward(model, data)
        mass = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, mass)
        out.append((mass, data.subtree_com[1].copy()))
    np.testing.assert_allclose(out[0][0], out[1][0], rtol=0, atol=1e-12 * np.abs(out[1][0]).max())
    np.testing.assert_allclose(out[0][1], out[1][1], rtol=0, atol=1e-12)


def test_native_drop_floats_at_the_depth_with_support_equal_to_weight():
    """By construction the springs carry rho g A(d0) l at d0: the depth to 1 % of the draft
    (measured 5e-13 m) and the support = weight to 0.1 % once at rest, both in MuJoCo's own
    support forces and in the Trajectory's water force (the readout's totals)."""
    scenario = scenarios.drop(water=WATER, duration=4.0)
    traj = simulate(scenario, NATIVE)
    d0 = floating_depth()
    depth = WATER.surface_z - (traj.tail[-1, 2] + WATER.hull_offset)
    assert depth == pytest.approx(d0, abs=0.01 * (WATER.hull_radius + d0))
    assert traj.water_force[-1, 2] == pytest.approx(PARAMS.weight, rel=1e-3)
    assert np.abs(traj.water_force[-1, :2]).max() < 1e-3 * PARAMS.weight
    assert traj.slice_force is None  # the law does not act: no slice fields
    snake = SnakeModel.build(scenario, NATIVE)
    n_steps = int(round(4.0 / snake.model.opt.timestep))
    snake.advance(np.zeros((n_steps, pressure_count(snake.model))), 0.0)
    mujoco.mj_forward(snake.model, snake.data)
    assert support_force_z(snake) == pytest.approx(PARAMS.weight, rel=1e-3)


@pytest.mark.parametrize("mode", ["heave", "roll"])
def test_native_small_motion_frequencies(mode: str):
    """Within 10 % (the MuJoCo bound of docs/volume.md): the stiffnesses are the waterplane's (the
    support actuators are exact springs; the contacts before them were softer, measured
    -0.2 % heave, -1.1 % roll)."""
    d = floating_depth(UNDAMPED)
    sec = hull_section(np.array([d]), UNDAMPED.hull_radius)
    rho_g = UNDAMPED.density * PARAMS.gravity
    if mode == "heave":
        expected = math.sqrt(rho_g * sec.width[0] / MU)
        q0, col = floating_q0(UNDAMPED, dz=5e-4), 0
    else:
        expected = math.sqrt(
            rho_g * sec.area[0] * UNDAMPED.hull_offset / (MU * PARAMS.radius**2 / 2)
        )
        q0, col = floating_q0(UNDAMPED, roll=0.02), 1
    snake = SnakeModel.build(unactuated(UNDAMPED, 1.6, q0), NATIVE)

    def read(sn: SnakeModel) -> tuple[float, float]:
        x = sn.data.xmat[1].reshape(3, 3)[:, 0]
        return sn.data.subtree_com[1][2], math.atan2(x[2], x[1])

    t, values = history(snake, 1.6, read)
    assert fitted_frequency(t, values[:, col]) == pytest.approx(expected, rel=0.10)


@pytest.mark.parametrize("axis", ["along", "across"])
def test_native_terminal_speeds(axis: str):
    """Within 5 %: the boxes' drag of a translating level body is the law's (test above); the
    rest is the float's heel and trim under the pull (measured in docs/volume.md)."""
    pull = 0.1
    sec = hull_section(np.array([floating_depth()]), WATER.hull_radius)
    if axis == "along":
        direction, duration = np.array([1.0, 0.0, 0.0]), 8.0
        gain = WATER.density * WATER.tangential_drag_coefficient * sec.perimeter[0]
    else:
        direction, duration = np.array([0.0, 1.0, 0.0]), 3.0
        gain = WATER.density * WATER.normal_drag_coefficient * sec.draft[0]
    snake = SnakeModel.build(unactuated(WATER, duration, floating_q0(WATER)), NATIVE)
    snake.model.opt.gravity[:2] = pull * direction[:2] / PARAMS.total_mass
    t, com = history(snake, duration, lambda sn: sn.data.subtree_com[1].copy())
    late = t >= duration - 0.5 - 1e-9
    velocity = (com[-1] - com[late][0]) / (t[-1] - t[late][0])
    expected = math.sqrt(2 * pull / (gain * BODY_LENGTH))
    assert velocity @ direction == pytest.approx(expected, rel=0.05)


def test_native_readout_totals_are_mujocos_own():
    """The Trajectory's per-point native forces sum to MuJoCo's support and fluid totals,
    also with 12 links per module, where some bodies carry no skin point."""
    # (a given step: the state is only read, and deriving the step of 12 links is slow)
    options = MjcfOptions(water="native", links_per_module=12, timestep=1 / 300)
    snake = SnakeModel.build(unactuated(WATER, 0.1, floating_q0(WATER, dz=-2e-3)), options)
    d = snake.data
    d.qvel[:] = np.random.default_rng(0).normal(0.0, 0.05, snake.model.nv)
    mujoco.mj_forward(snake.model, d)
    assert support_force_z(snake) > 0.5 * PARAMS.weight  # the supports push
    total = snake.native_point_forces().sum(axis=0)
    expected = d.qfrc_actuator[0:3] + d.qfrc_fluid[0:3]  # the free joint's: world totals
    np.testing.assert_allclose(total, expected, rtol=1e-10, atol=1e-12)


def test_native_support_rejects_roll_damping_without_heave_damping():
    """The two vertical dampers give the heave and the roll damping together: roll damping
    alone cannot be built, and the error names the field (without either damping the two
    sites meet at the hull centre)."""
    with pytest.raises(ValueError, match="heave_damping"):
        volume_native_coefficients(PARAMS, dataclasses.replace(WATER, heave_damping=0.0))
    undamped = volume_native_coefficients(PARAMS, UNDAMPED)
    assert undamped.lateral_offset == 0.0
    assert undamped.contact_height == pytest.approx(UNDAMPED.hull_offset, rel=1e-12)
