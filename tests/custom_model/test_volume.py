"""The "volume" water law (SPEC 4b) in the reference dynamics: what physics predicts of a hull.

Each run is short (a few simulated seconds): the law-level tests are in test_volume_law.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from custom_model import scenarios
from custom_model.dynamics import SnakeDynamics
from custom_model.hull import HullSlices
from custom_model.kinematics import SnakeKinematics
from custom_model.reference import ReferenceModel
from custom_model.simulate import integrate, simulate
from custom_model.trajectory import Trajectory
from custom_model.water.base import WetSamples
from custom_model.water.volume import VolumeLaw, hull_section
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


# -- hydrostatics ---------------------------------------------------------------------------------
def test_drop_settles_at_the_floating_depth_with_water_force_equal_to_weight():
    traj = simulate(scenarios.drop(water=WATER, duration=4.0))
    assert traj.slice_centre is not None and traj.slice_force is not None
    depth = WATER.surface_z - traj.slice_centre[-1, :, 2]
    expected = floating_depth()
    assert np.abs(depth - expected).max() < 1e-6
    total = traj.water_force[-1]
    assert total[2] == pytest.approx(PARAMS.weight, rel=1e-3)
    assert np.abs(total[:2]).max() < 1e-3 * PARAMS.weight
    # At rest the buoyancy is vertical through each hull centre: with gravity at the CoM, the
    # water moment about the CoM vanishes, and so does every slice's lateral force.
    arm = traj.slice_centre[-1] - traj.com[-1]
    moment = np.cross(arm, traj.slice_force[-1]).sum(0) + traj.slice_moment[-1].sum(0)
    assert np.abs(moment).max() < 1e-6 * PARAMS.weight * BODY_LENGTH
    assert np.abs(traj.slice_force[-1, :, :2]).max() < 1e-6 * PARAMS.weight
    # The displaced volume carries the weight: rho V g = n m g.
    assert traj.displaced_volume[-1] * WATER.density == pytest.approx(PARAMS.total_mass, rel=1e-3)


def test_floating_equilibrium_of_the_gait_studies_is_the_hydrostatic_one():
    """Under 1.5 bar on every actuator the body is longer: rho A(d) L_total = n m still holds."""
    q0 = np.asarray(scenarios.gait1(water=WATER, duration=1.0).q0)
    ext = PARAMS.pressure_gain * 1.5 / PARAMS.stiffness
    np.testing.assert_allclose(q0[6:], ext, rtol=1e-6)
    length = PARAMS.n_modules * (PARAMS.rest_length + ext)
    depth = WATER.surface_z - (q0[2] + WATER.hull_offset)
    assert depth == pytest.approx(floating_depth(length=length), abs=1e-9)


# -- small-motion frequencies (drag and damping off) ---------------------------------------------
def test_heave_frequency_is_sqrt_rho_g_w_over_mu():
    d = floating_depth(UNDAMPED)
    width = hull_section(np.array([d]), UNDAMPED.hull_radius).width[0]
    expected = math.sqrt(UNDAMPED.density * PARAMS.gravity * width / MU)
    sol = integrate(unactuated(UNDAMPED, 1.6, floating_q0(UNDAMPED, dz=5e-4)), output_rate=2000)
    omega = fitted_frequency(sol.t, sol.y[:, 2])
    assert omega == pytest.approx(expected, rel=0.03)
    assert expected == pytest.approx(24.25, abs=0.01)  # SPEC 4b's figure at the defaults


def test_roll_frequency_is_sqrt_rho_g_a_e_over_mu_r2_half():
    area = PARAMS.total_mass / (UNDAMPED.density * BODY_LENGTH)
    expected = math.sqrt(
        UNDAMPED.density
        * PARAMS.gravity
        * area
        * UNDAMPED.hull_offset
        / (MU * PARAMS.radius**2 / 2)
    )
    sol = integrate(unactuated(UNDAMPED, 1.6, floating_q0(UNDAMPED, roll=0.02)), output_rate=2000)
    omega = fitted_frequency(sol.t, sol.y[:, 5])
    assert omega == pytest.approx(expected, rel=0.03)
    assert expected == pytest.approx(22.41, abs=0.01)


# -- resistive drag: terminal speeds of a pulled floating body -----------------------------------
class PulledDynamics(SnakeDynamics):
    """The reference dynamics plus a constant horizontal pull ``pull`` [N] spread over the mass
    like a body force (a horizontal component of gravity acting on the mass only): its
    generalised force is sum_i m_i Jv_i^T pull / (n m), through the centre of mass."""

    pull = np.zeros(3)

    def acceleration(self, q_all, qd_all, pressures):
        e = self.evaluate(q_all, qd_all, pressures)
        body = self.pull / self.mass.sum()
        h = e.h + np.einsum("skc,s,c->k", e.mass.Jv, self.mass, body)
        return np.linalg.solve(e.M, h)


def pulled_com_velocity(pull: np.ndarray, duration: float) -> np.ndarray:
    """CoM velocity (3,) averaged over the last 0.5 s of a floating body pulled from rest."""
    scenario = unactuated(WATER, duration, floating_q0(WATER))
    model = ReferenceModel(scenario)
    model.dyn = PulledDynamics(PARAMS, WATER)
    model.dyn.pull = np.asarray(pull, float)
    y0 = np.concatenate([scenario.q0_array, scenario.qd0_array])
    t_eval = np.array([duration - 0.5, duration])
    sol = solve_ivp(
        model.rhs, (0.0, duration), y0, "BDF", t_eval, jac=model.jacobian, rtol=1e-6, atol=1e-9
    )
    assert sol.status == 0, sol.message
    n = PARAMS.n_dof
    com = []
    for y in sol.y.T:
        mass, _ = model.dyn.split(model.dyn.kin.evaluate(y[:n], y[n:]))
        com.append(model.dyn.centre_of_mass(mass))
    return (com[1] - com[0]) / 0.5


@pytest.mark.slow
@pytest.mark.parametrize("axis", ["along", "across"])
def test_terminal_speed_of_a_pulled_floating_body(axis: str):
    """SPEC 4b's closed forms: along the axis F = 1/2 rho C_t P L v^2, across it
    F = 1/2 rho C_n h L v^2 (P, h the wetted perimeter and draft at the floating depth)."""
    pull = 0.1  # N: terminal speeds ~0.58 (along) and ~0.14 m/s (across)
    sec = hull_section(np.array([floating_depth()]), WATER.hull_radius)
    if axis == "along":
        direction = np.array([1.0, 0.0, 0.0])
        gain = WATER.density * WATER.tangential_drag_coefficient * sec.perimeter[0]
        # From rest v = v_T tanh(t / tau), tau = n m v_T / F ~ 1.8 s: 8 s leave 3e-4 of v_T.
        duration = 8.0
    else:
        direction = np.array([0.0, 1.0, 0.0])
        gain = WATER.density * WATER.normal_drag_coefficient * sec.draft[0]
        duration = 3.0  # tau ~ 0.43 s
    expected = math.sqrt(2 * pull / (gain * BODY_LENGTH))
    velocity = pulled_com_velocity(pull * direction, duration)
    assert velocity @ direction == pytest.approx(expected, rel=0.01)
    assert abs(velocity @ np.cross(direction, [0.0, 0.0, 1.0])) < 0.01 * expected


# -- the generalised force and its Jacobian ------------------------------------------------------
def test_newton_matrix_terms_match_finite_differences():
    """d/dQ with the slice velocities held (the velocity-product term is left out by design)
    and d/dQ' of sum_s Jc^T F + Jw^T M, in a bent, rolled, pitched, moving, half-wet pose."""
    law = VolumeLaw(WATER, PARAMS.gravity)
    hull = HullSlices(PARAMS, law)
    kin = SnakeKinematics(PARAMS, hull.xi)
    rng = np.random.default_rng(0)
    q = np.zeros(PARAMS.n_dof)
    q[2:6] = [-0.004, 0.3, 0.05, 0.1]
    q[6:] = rng.uniform(-0.02, 0.03, PARAMS.n_actuators)
    qd = rng.normal(size=PARAMS.n_dof) * 0.2
    state = kin.evaluate(q, qd)
    base = hull.state(state, q)
    kq, cv = hull.stiffness_damping(state, base)
    assert base.forces.submerged.any()

    def at(qq: np.ndarray, vel: np.ndarray | None) -> np.ndarray:
        s = kin.evaluate(qq, qd if vel is None else vel)
        hs = hull.state(s, qq)
        if vel is None:  # positions from qq, velocities of the base state
            smp = hs.samples
            held = WetSamples(smp.x, base.samples.v, smp.tangent, base.samples.omega, smp.length)
            out = law.slice_forces(held)
        else:
            out = hs.forces
        f, m = out.force, out.moment
        return np.einsum("skc,sc->k", base.jc, f) + np.einsum("skc,sc->k", state.Jw, m)

    h = 1e-7
    fd_q, fd_v = np.zeros_like(kq), np.zeros_like(cv)
    for k in range(PARAMS.n_dof):
        e = np.zeros(PARAMS.n_dof)
        e[k] = h
        fd_q[:, k] = (at(q + e, None) - at(q - e, None)) / (2 * h)
        fd_v[:, k] = (at(q, qd + e) - at(q, qd - e)) / (2 * h)
    assert np.abs(kq - fd_q).max() < 1e-6 * np.abs(fd_q).max()
    assert np.abs(cv - fd_v).max() < 1e-6 * np.abs(fd_v).max()


def test_the_level_float_is_an_equilibrium():
    """Straight, level, at the floating depth: buoyancy balances gravity in every coordinate."""
    dyn = SnakeDynamics(PARAMS, WATER)
    q = np.asarray(floating_q0(WATER))
    e = dyn.evaluate(q, np.zeros(PARAMS.n_dof), np.zeros(PARAMS.n_actuators))
    np.testing.assert_allclose(e.h, 0.0, atol=1e-9)


# -- the trajectory ----------------------------------------------------------------------------
def test_trajectory_reports_slices_and_round_trips(tmp_path):
    traj = simulate(unactuated(WATER, 0.2, floating_q0(WATER, dz=2e-3)))
    s = PARAMS.n_modules * WATER.slices_per_module
    t = len(traj)
    assert traj.slice_centre.shape == (t, s, 3) and traj.slice_force.shape == (t, s, 3)
    assert traj.slice_moment.shape == (t, s, 3)
    assert traj.slice_area.shape == (t, s) and traj.slice_length.shape == (t, s)
    np.testing.assert_allclose(traj.slice_length.sum(1), BODY_LENGTH, rtol=1e-12)
    np.testing.assert_array_equal(traj.skin_force, 0.0)  # the volume law has no point forces
    # "submerged" marks the skin points below the surface.
    np.testing.assert_array_equal(traj.submerged, traj.skin[:, :, 2] < WATER.surface_z)
    np.testing.assert_allclose(traj.water_force, traj.slice_force.sum(1))
    back = Trajectory.load(traj.save(tmp_path / "v.npz"))
    for name in ("slice_centre", "slice_force", "slice_moment", "slice_area", "slice_length"):
        np.testing.assert_array_equal(getattr(back, name), getattr(traj, name))
    points = simulate(scenarios.drop(duration=0.1))
    assert points.slice_force is None
    assert Trajectory.load(points.save(tmp_path / "p.npz")).slice_force is None
