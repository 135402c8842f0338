"""The invariants SPEC section 3 says must hold, and the water law's derivatives."""

import dataclasses
import math

import numpy as np
import pytest

from custom_model import (
    Gait,
    Scenario,
    SnakeParams,
    SolverOptions,
    WaterParams,
    integrate,
    scenarios,
)
from custom_model.dynamics import SnakeDynamics
from custom_model.kinematics import closed_form_arc, euler_rotation
from custom_model.water import PointsLaw

DRY = WaterParams(model="none")
TIGHT = SolverOptions(rtol=1e-10, atol=1e-12)


def random_state(rng, n=3):
    q = np.concatenate(
        [rng.normal(size=3) * 0.1, rng.uniform(-0.6, 0.6, 3), rng.uniform(-0.03, 0.06, 2 * n)]
    )
    return q, rng.normal(size=6 + 2 * n) * 0.3


@pytest.mark.parametrize("n", [1, 3, 4])
def test_mass_matrix_symmetric_positive_definite(n):
    rng = np.random.default_rng(n)
    dyn = SnakeDynamics(SnakeParams(n_modules=n), WaterParams())
    for _ in range(20):
        q, qd = random_state(rng, n)
        m = dyn.evaluate(q, qd, np.zeros(2 * n)).M
        assert np.abs(m - m.T).max() == 0.0  # A A^T is symmetric by construction, bit for bit
        assert np.linalg.eigvalsh(m).min() > 0
    # Total mass in the translational block, exactly: sum of the quadrature weights.
    np.testing.assert_allclose(m[:3, :3], n * 0.1 * np.eye(3), rtol=1e-13)


def test_kinetic_energy_equals_direct_quadrature():
    """1/2 Q'^T M Q' equals 1/2 sum m (|v|^2 + w^T I w) of the discs, an independent sum."""
    rng = np.random.default_rng(3)
    dyn = SnakeDynamics(SnakeParams(), WaterParams(), n_quad=8)
    q, qd = random_state(rng)
    e = dyn.evaluate(q, qd, np.zeros(6))
    mass = e.mass
    wb = np.einsum("sji,sj->si", mass.R, mass.w)  # body-frame angular velocity
    direct = 0.5 * np.sum(dyn.mass * (np.sum(mass.v**2, 1) + np.sum(dyn.disc_inertia * wb**2, 1)))
    assert 0.5 * qd @ e.M @ qd == pytest.approx(direct, rel=1e-13)


def test_mass_matrix_quadrature_converges_geometrically():
    """Gauss-Legendre on analytic integrands: the error falls by orders of magnitude per node."""
    rng = np.random.default_rng(5)
    q, qd = random_state(rng)
    exact = SnakeDynamics(SnakeParams(), DRY, n_quad=24).evaluate(q, qd, np.zeros(6)).M
    errs = [
        np.abs(
            SnakeDynamics(SnakeParams(), DRY, n_quad=k).evaluate(q, qd, np.zeros(6)).M - exact
        ).max()
        for k in (2, 3, 4, 6)
    ]
    assert errs[0] > 10 * errs[1] > 100 * errs[2]
    assert errs[3] < 1e-9 * np.abs(exact).max()  # the default, 6 nodes


def energy_series(sol, pressures):
    dyn = sol.model.dyn
    n = dyn.ndof
    return np.array([dyn.energy(y[:n], y[n:], pressures) for y in sol.y])


@pytest.mark.slow
def test_energy_conserved_without_damping_and_water():
    """eta = 0, water off: T + V_gravity + V_elastic - k_p P l is constant (SPEC 3: << 1e-6)."""
    # A softer actuator (K = 100 N/m) keeps the undamped oscillations slow enough for a quick
    # test; the invariant holds for any K.
    params = SnakeParams(damping=0.0, stiffness=100.0, free_extension=0.01)
    p = np.array([0.5, 2.0, 1.0, 0.2, 2.5, 1.5])
    qd0 = np.zeros(12)
    qd0[3:6] = (0.4, -0.3, 0.8)
    qd0[6:] = (0.05, -0.04, 0.02, 0.06, -0.05, 0.01)
    # 1 s: ~15 periods of the actuators' oscillation (measured drift 2e-11 of the bound's 1e-7)
    s = Scenario("energy", params, DRY, Gait.constant(p), 1.0, qd0=tuple(qd0))
    # LSODA: its non-stiff Adams mode adds no numerical damping to the undamped oscillations.
    sol = integrate(s, SolverOptions(method="LSODA", rtol=1e-10, atol=1e-12), output_rate=100)
    e = energy_series(sol, p)
    kinetic = 0.5 * qd0 @ sol.model.dyn.evaluate(s.q0_array, qd0, p).M @ qd0
    swing = np.ptp(e)
    # Relative to the energy in motion (kinetic at start plus the elastic swing it exchanges).
    scale = kinetic + np.ptp([sol.model.dyn.energy(y[:12], 0 * y[12:], p) for y in sol.y])
    assert swing / scale < 1e-7


def test_momentum_conserved_and_com_fixed_without_gravity_and_water():
    """No external force: the CoM of the (quadrature) mass does not move under any pressures."""
    params = SnakeParams(gravity=0.0)
    wave = Gait(amplitude=1.5, offset=1.5, omega=3.0, delta=1.0)  # fast, strong actuation
    q0 = np.zeros(12)
    q0[3:6] = (0.3, 0.2, -0.4)
    s = Scenario("momentum", params, DRY, wave, 2.0, q0=tuple(q0))
    sol = integrate(s, TIGHT, output_rate=50)
    dyn = sol.model.dyn
    com, mom = [], []
    for y in sol.y:
        mass, _ = dyn.split(dyn.kin.evaluate(y[:12], y[12:]))
        com.append(dyn.centre_of_mass(mass))
        mom.append(dyn.linear_momentum(mass))
    travel = np.abs(np.array(com) - com[0]).max()
    body_motion = np.ptp(sol.y[:, 6:], axis=0).max()  # the actuators really move (cm)
    assert body_motion > 0.01
    # The CoM is a nonlinear function of Q, so the solver keeps it to its tolerance only: with
    # rtol 1e-10 on centimetre motions over ~1e3 steps, ~1e-9 m; a missing or wrong inertial
    # coupling term moves it by millimetres.
    assert travel < 1e-7
    assert np.abs(mom).max() < 1e-7


def test_rest_shape_is_constant_curvature_arcs():
    """Constant P, gravity and water off: l = k_p P / K; the tip as chained closed-form arcs."""
    params = SnakeParams(gravity=0.0)
    p = np.array([3.0, 0.0, 1.0, 2.0, 0.5, 1.5])
    s = Scenario("rest", params, DRY, Gait.constant(p), 3.0)
    sol = integrate(s, TIGHT, output_rate=10)
    q = sol.y[-1, :12]
    l = params.pressure_gain * p / params.stiffness
    np.testing.assert_allclose(q[6:], l, atol=1e-9)  # settled: time constant eta/K = 47 ms
    # Tip from the closed form, composed independently of the model's kinematics.
    rot = euler_rotation(*q[3:6])
    pos = q[:3].copy()
    for j in range(3):
        phi = (l[2 * j] - l[2 * j + 1]) / (2 * params.radius)
        length = params.rest_length + 0.5 * (l[2 * j] + l[2 * j + 1])
        pos = pos + rot @ closed_form_arc(np.array(phi), length, 1.0)
        c, sn = math.cos(phi), math.sin(phi)
        rot = rot @ np.array([[c, 0, -sn], [0, 1, 0], [sn, 0, c]])
    traj = sol.model.outputs(sol.t[-1:], sol.y[-1:])
    np.testing.assert_allclose(traj.head[0], pos, atol=1e-9)


def test_free_fall_before_contact():
    """z_com(t) = z0 - g t^2 / 2 until the lowest skin point reaches the surface."""
    s = dataclasses.replace(scenarios.drop(), duration=0.3)
    sol = integrate(s, output_rate=100)
    traj = sol.model.outputs(sol.t, sol.y)
    g, z0 = s.params.gravity, s.q0[2]
    t_contact = math.sqrt(2 * (z0 - s.params.radius) / g)  # 0.242 s
    before = traj.t < t_contact - 0.005
    np.testing.assert_allclose(traj.com[before, 2], z0 - 0.5 * g * traj.t[before] ** 2, atol=1e-6)
    assert not traj.submerged[before].any()
    assert traj.submerged[traj.t > t_contact].any()


def test_drop_settles_with_water_force_equal_to_weight():
    """SPEC 6: at equilibrium the total vertical water force equals n m g to 0.1 %."""
    s = scenarios.drop()
    sol = integrate(s, output_rate=10)
    traj = sol.model.outputs(sol.t[-1:], sol.y[-1:])
    fz = traj.water_force[0, 2]
    assert fz == pytest.approx(s.params.weight, rel=1e-3)
    assert np.abs(traj.water_force[0, :2]).max() < 1e-6  # no horizontal force at rest


def test_floating_equilibrium_is_static():
    s = scenarios.gait1()
    dyn = SnakeDynamics(s.params, s.water)
    h = dyn.evaluate(s.q0_array, np.zeros(12), s.gait.mean_pressures(3)).h
    assert np.abs(h).max() < 1e-9  # N: no generalised force left at the computed start


def test_water_point_jacobians_match_finite_differences():
    rng = np.random.default_rng(11)
    dyn = SnakeDynamics(SnakeParams(), WaterParams())
    q, _ = random_state(rng)
    rings = dyn.split(dyn.kin.evaluate(q))[1]
    jp = dyn.point_jacobians(rings, dyn.water_state(rings).offsets)
    h = 1e-6
    for k in range(12):
        dq = np.zeros(12)
        dq[k] = h
        xp = dyn.water_state(dyn.split(dyn.kin.evaluate(q + dq))[1]).x
        xm = dyn.water_state(dyn.split(dyn.kin.evaluate(q - dq))[1]).x
        np.testing.assert_allclose((xp - xm) / (2 * h), jp[:, k], atol=1e-8)


def test_water_law_and_its_derivatives():
    w = WaterParams()
    law = PointsLaw(w)
    x = np.array([[0, 0, -0.001], [0, 0, 0.001], [0, 0, -0.002]])
    v = np.array([[0.1, -0.2, 0.05], [0.3, 0, 0], [0.0, 0.0, 0.5]])
    f = law.forces(x, v)
    c = 0.5 * w.drag_coefficient * w.density * w.point_area
    np.testing.assert_allclose(
        f.force[0], -c * np.linalg.norm(v[0]) * v[0] + [0, 0, 100 * 0.001 - 1 * 0.05]
    )
    np.testing.assert_allclose(f.force[1], 0)  # above the surface: nothing
    assert f.force[2, 2] == pytest.approx(-c * 0.25)  # support max(0, 0.2 - 0.5) = 0: never pulls
    rng = np.random.default_rng(2)
    x = rng.normal(size=(50, 3)) * 0.01
    v = rng.normal(size=(50, 3)) * 0.1
    dfdx, dfdv = law.derivatives(x, v)
    h = 1e-7
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        np.testing.assert_allclose(
            (law.forces(x + e, v).force - law.forces(x - e, v).force) / (2 * h),
            dfdx[:, :, j],
            atol=1e-5,
        )
        np.testing.assert_allclose(
            (law.forces(x, v + e).force - law.forces(x, v - e).force) / (2 * h),
            dfdv[:, :, j],
            atol=1e-5,
        )


def test_quadrature_doubling_leaves_gait1_unchanged():
    """n_quad 6 -> 12 changes a gait-1 trajectory by far less than the solver tolerance matters."""
    s = scenarios.gait1(duration=6.0)
    a = integrate(s, SolverOptions(n_quad=6, rtol=1e-8, atol=1e-10), output_rate=5)
    b = integrate(s, SolverOptions(n_quad=12, rtol=1e-8, atol=1e-10), output_rate=5)
    travel = np.abs(a.y[-1, :3] - a.y[0, :3]).max()
    assert travel > 1e-3
    assert np.abs(a.y[:, :12] - b.y[:, :12]).max() < 1e-6 * max(1.0, travel) + 1e-7
