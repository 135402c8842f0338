"""The ground law (SPEC 4d) on the reference: what physics predicts of a body on the ground.

A straight body under held pressures rests at the penetration lambda g / k_g, level, its weight
carried by the normal forces; slid along its axis or sideways it stops after v0^2 / (2 mu g),
less what the regularised friction and the friction's lever a add; the forces have no jump at
touch-down or at zero slip, and a body at rest stays where it is; in shallow water the ground
carries the share of the weight the vertical balance of both laws gives. The predictions are
the helpers below (the MuJoCo law path's tests, tests/softsnake_mj/test_ground.py, check the
same ones); each test's docstring justifies its tolerance, docs/ground.md ("Checks") lists the
expected and the measured values.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from custom_model import Gait, Scenario, SnakeParams, WaterParams, scenarios, simulate
from custom_model.compiled.ground_law import contact_law, ground_coeffs
from custom_model.gaits import PAPER_GAITS
from custom_model.ground import ground_derivatives, ground_forces
from custom_model.params import GroundParams
from custom_model.statics import rest_equilibrium
from custom_model.trajectory import Trajectory
from custom_model.water.volume import hull_section

PARAMS = SnakeParams()
GROUND = GroundParams()
DRY = WaterParams(model="none")
HELD = Gait.constant((1.5,) * PARAMS.n_actuators, name="held")  # the paper's mean pressures
DROP = 3e-3  # m, the height a body is dropped from onto the ground to settle
V0 = 0.3  # m/s, the initial sliding speed (150 v_s)
# Sliding directions: the initial velocity's unit vector (the body lies along +x, head at +x)
# and the friction coefficient SPEC 4d says stops it.
SLIDES = {
    "head first": ((1.0, 0.0), "mu_forward"),
    "tail first": ((-1.0, 0.0), "mu_backward"),
    "sideways": ((0.0, 1.0), "mu_lateral"),
}
# Shallow water: the volume law's water with the ground 6 mm below its surface (afloat, the
# tubes would reach 8 mm deep).
SHALLOW_WATER = WaterParams(model="volume")
SHALLOW = dataclasses.replace(GROUND, ground_z=SHALLOW_WATER.surface_z - 0.006)


# -- the scenarios ------------------------------------------------------------------------------
def resting(
    duration: float, ground: GroundParams = GROUND, water: WaterParams = DRY, rise: float = 0.0
) -> Scenario:
    """The straight body under the held mean pressures at rest on the ground (the crawl's
    start, ``statics.rest_equilibrium``), raised by ``rise`` [m] (a drop onto it)."""
    s = scenarios.crawl(HELD, ground=ground, water=water, duration=duration, name="rest")
    q0 = np.array(s.q0)
    q0[2] += rise
    return dataclasses.replace(s, q0=tuple(q0))


def sliding(direction: str, duration: float) -> Scenario:
    """The resting body given the speed V0 in ``direction`` (a key of SLIDES), unactuated
    but for the held pressures: the initial velocity is the scenario's qd0."""
    s = resting(duration)
    qd0 = np.zeros(PARAMS.n_dof)
    qd0[:2] = V0 * np.array(SLIDES[direction][0])
    return dataclasses.replace(s, qd0=tuple(qd0), name="slide")


def bent_at_rest(duration: float) -> Scenario:
    """A bent body at rest on dry ground under held pressures: gait 1's at t = 0 (module 3
    bent ~0.9 rad), from ``statics.rest_equilibrium``."""
    pressures = PAPER_GAITS["gait1"].pressures(0.0, PARAMS.n_modules, PARAMS.max_pressure)
    q0 = rest_equilibrium(PARAMS, DRY, pressures, GROUND)
    gait = Gait.constant(tuple(pressures), name="held")
    return Scenario("rest", PARAMS, DRY, gait, duration, tuple(q0), ground=GROUND)


# -- the predictions ----------------------------------------------------------------------------
def body_length(s: Scenario) -> float:
    """L [m] of the straight body at its held pressures (the extensions of q0)."""
    return s.params.n_modules * s.params.rest_length + float(
        np.sum(0.5 * (s.q0_array[6::2] + s.q0_array[7::2]))
    )


def resting_penetration(s: Scenario) -> float:
    """lambda g / k_g [m] (SPEC 4d), lambda = n m / L the mass per length."""
    lam = s.params.total_mass / body_length(s)
    return lam * s.params.gravity / s.ground.stiffness


def stopping_distance(direction: str, ground: GroundParams = GROUND) -> float:
    """v0^2 / (2 mu g) [m], SPEC 4d's Coulomb stopping distance."""
    mu = getattr(ground, SLIDES[direction][1])
    return V0**2 / (2.0 * mu * PARAMS.gravity)


def regularised_stopping_distance(direction: str, ground: GroundParams = GROUND) -> float:
    """The stopping distance [m] of a rigid body under the regularised law with the normal
    forces summing to the weight: a = mu(v) g v / sqrt(v^2 + v_s^2), so
    D = int_0^v0 sqrt(v^2 + v_s^2) / (mu(v) g) dv, with mu(v) = mu_lateral sideways and
    mu_ax(+-v) along the axis. It exceeds v0^2 / (2 mu g) by (v_s / v0)^2 (1/2 + ln(2 v0 / v_s))
    relatively (2.8e-4 at the defaults) where mu is constant; along the axis mu_ax drifts from
    mu_f (or mu_b) to their mean below ~v_s, which adds a term of the same order."""
    vs, mf, mb = ground.slip_speed, ground.mu_forward, ground.mu_backward
    (ux, _), _ = SLIDES[direction]

    def mu(v: float) -> float:
        if ux == 0.0:
            return ground.mu_lateral
        return 0.5 * (mf + mb) + 0.5 * (mf - mb) * math.tanh(ux * v / vs)

    def integrand(v: float) -> float:
        return math.sqrt(v * v + vs * vs) / (mu(v) * PARAMS.gravity)

    return quad(integrand, 0.0, V0, points=[vs, 10 * vs], limit=200, epsabs=1e-14)[0]


def lever_loss(direction: str, s: Scenario) -> float:
    """The shortening [m] of the stopping distance by the friction's lever (SPEC 4d): the
    friction F = mu W acts at the contact points, a below the body's axis, a moment F a that
    rolls (sideways) or pitches (along) the body against the tubes' normal stiffness,
    k = k_g L r^2 in roll (two tubes at +-r, k_g / 2 each) or k_g L^3 / 12 in pitch. The load
    steps on at the start and off at the stop (v_s / (mu g) ~ 1 ms, faster than the ~23 ms roll
    period), and each step leaves the damped normal springs F^2 a^2 / (2 k) to dissipate:
    kinetic energy the friction does not take, a distance (F a)^2 / (k F) = mu W a^2 / k
    shorter (5.4e-4 relative sideways, 1e-6 along at the defaults)."""
    g, length, r = s.ground, body_length(s), s.params.radius
    mu = getattr(g, SLIDES[direction][1])
    along = SLIDES[direction][0][1] == 0.0
    k = g.stiffness * (length**3 / 12.0 if along else length * r * r)
    return mu * s.params.weight * g.contact_radius**2 / k


def predicted_stopping_distance(direction: str, s: Scenario) -> float:
    """:func:`regularised_stopping_distance` less :func:`lever_loss` [m]."""
    return regularised_stopping_distance(direction, s.ground) - lever_loss(direction, s)


def shallow_share(s: Scenario) -> float:
    """The share of the weight the ground carries under a straight, level body at rest in
    shallow water: per unit length rho g A(d) + k_g delta = lambda g, with the hull centre e
    above the axis (d its depth) and the tubes' lowest line a below it (delta its
    penetration), solved for the axis height; the share is k_g delta / (lambda g)."""
    w, g, p = s.water, s.ground, s.params
    lam = p.total_mass / body_length(s)

    def depth(z: float) -> float:  # the contacts' penetration at axis height z
        return max(g.ground_z - (z - g.contact_radius), 0.0)

    def balance(z: float) -> float:
        d = w.surface_z - (z + w.hull_offset)
        area = float(hull_section(np.array([d]), w.hull_radius).area[0])
        return w.density * p.gravity * area + g.stiffness * depth(z) - lam * p.gravity

    touch = g.ground_z + g.contact_radius
    z = brentq(balance, touch - 0.01, touch + 0.01, xtol=1e-16)
    return g.stiffness * depth(z) / (lam * p.gravity)


# -- what a trajectory shows --------------------------------------------------------------------
def penetration(traj: Trajectory, ground: GroundParams, i: int = -1) -> np.ndarray:
    """Every contact's penetration ground_z - p_z (K,) [m] at sample i."""
    return ground.ground_z - traj.contact_point[i, :, 2]


def tilt(points: np.ndarray) -> tuple[float, float]:
    """The largest roll and pitch [rad] of the contact slices (points (K, 3), slice-major,
    tube +r then -r): roll from the two tubes' contact heights across a slice (p = o + a n
    with n fixed by the tangent, so p_z(+r) - p_z(-r) = o_z(+r) - o_z(-r) = 2 r sin(roll)),
    pitch from the slices' mean contact heights along the body."""
    plus, minus = points[0::2], points[1::2]
    across = np.linalg.norm(plus[:, :2] - minus[:, :2], axis=1)
    roll = np.abs(np.arctan2(plus[:, 2] - minus[:, 2], across)).max()
    mid = 0.5 * (plus + minus)
    step = np.diff(mid, axis=0)
    pitch = np.abs(np.arctan2(step[:, 2], np.linalg.norm(step[:, :2], axis=1))).max()
    return float(roll), float(pitch)


def assert_rests(traj: Trajectory, s: Scenario, depth_tol: float, force_tol: float) -> None:
    """At the last sample: every contact penetrates lambda g / k_g within ``depth_tol`` [m],
    the tail's axis sits at ground_z + a - lambda g / k_g, level within 1e-9 rad, the normal
    forces sum to the weight within ``force_tol`` (relative) and the friction vanishes."""
    pen = resting_penetration(s)
    assert np.abs(penetration(traj, s.ground) - pen).max() < depth_tol
    assert traj.tail[-1, 2] == pytest.approx(
        s.ground.ground_z + s.ground.contact_radius - pen, abs=depth_tol
    )
    roll, pitch = tilt(traj.contact_point[-1])
    assert roll < 1e-9 and pitch < 1e-9
    total = traj.ground_force[-1]
    assert total[2] == pytest.approx(s.params.weight, rel=force_tol)
    assert np.abs(total[:2]).max() < force_tol * s.params.weight


# -- 1. resting on dry ground -------------------------------------------------------------------
def test_rest_equilibrium_sinks_lambda_g_over_k_g_level_carrying_the_weight():
    """The crawl's start (``statics.rest_equilibrium``): penetration lambda g / k_g = 0.269 mm
    on every contact within 1e-9 m, level within 1e-9 rad, normal forces = weight within 1e-6.
    The statics meets a residual of 1e-10 N (N m): over the vertical stiffness k_g L = 1.1e4
    N/m that is 1e-14 m, over the roll and pitch stiffnesses k_g L r^2 = 1.7 N m/rad and
    k_g L^3 / 12 = 270 N m/rad at most 6e-11 rad, and 3e-11 of the weight; the bounds leave a
    margin of ten and more. By symmetry the exact roll and pitch are 0."""
    s = resting(1.0)
    assert abs(s.q0[4]) < 1e-9 and abs(s.q0[5]) < 1e-9
    traj = simulate(dataclasses.replace(s, duration=1.0 / 30.0))
    assert_rests(traj, s, depth_tol=1e-9, force_tol=1e-6)


def test_a_dropped_body_settles_at_lambda_g_over_k_g():
    """Dropped from 3 mm it bounces on the damped normal springs (omega = sqrt(k_g / lambda)
    = 191 rad/s, the faded damping c_g s(delta) decays it at ~52 /s) and after 1 s rests as
    the statics: 3 mm e^-52 is nothing, what is left is the integrator's error, which its atol
    bounds to 1e-9 m on the height and 1e-9 rad on the angles. The force bound 1e-6 of the
    weight is a residual bounce of 2.7e-10 m (k_g L delta = 1e-6 W), 0.08 s of decay."""
    s = resting(1.0, rise=DROP)
    traj = simulate(s)
    assert penetration(traj, s.ground, 0).max() < 0.0  # it starts in the air
    assert_rests(traj, s, depth_tol=1e-9, force_tol=1e-6)


# -- 2. sliding to a stop -----------------------------------------------------------------------
@pytest.mark.parametrize("direction", list(SLIDES))
def test_a_slid_body_stops_after_v0_squared_over_2_mu_g(direction: str):
    """From V0 = 0.3 m/s (150 v_s) the body stops after v0^2 / (2 mu g) (41.7, 32.8 and 22.9
    mm) within 1 % (SPEC 4d). The deviation SPEC 4d names is small and predicted: the
    regularised friction adds 2.7e-4 (head first), 2.8e-4 (tail first) and 2.8e-4 (sideways)
    of the distance, the friction's lever takes 1e-6 (along: pitch) and 5.4e-4 (sideways:
    roll) off it (``predicted_stopping_distance``); the simulated distance meets that
    prediction within 1e-4 of the distance, a fifth of the lever's share (its estimate counts
    both load steps fully damped at 38 % of critical roll damping). After 0.6 s (twice the
    longest stopping time v0 / (mu g) = 0.28 s, then the creep's e-folding time v_s / (mu g)
    < 2 ms) the body is at rest."""
    s = sliding(direction, 0.6)
    traj = simulate(s)
    unit = np.array([*SLIDES[direction][0], 0.0])
    moved = traj.com[-1] - traj.com[0]
    distance = float(moved @ unit)
    ideal = stopping_distance(direction)
    assert distance == pytest.approx(ideal, rel=0.01)
    assert abs(distance - predicted_stopping_distance(direction, s)) < 1e-4 * ideal
    assert abs(moved[0] * unit[1] - moved[1] * unit[0]) < 1e-6 * ideal  # straight on
    speed = np.linalg.norm(traj.com[-1] - traj.com[-2]) * s.output_rate
    assert speed < 1e-6 * V0


# -- 3. continuity in depth and velocity, and rest ----------------------------------------------
def _scan(depth: np.ndarray, v: np.ndarray, law: str) -> tuple[np.ndarray, ...]:
    """The penetration the law sees (K,) (``depth`` to round-off), the normal force (K,) and
    the total force N e_z + F (K, 3) of one level tube contact (tangent +x, ds = 0.01 m, no
    rotation) at the depths ``depth`` (K,) and contact velocities ``v`` (K, 3), by the numpy
    oracle or the compiled law."""
    k = depth.size
    t = np.tile([1.0, 0.0, 0.0], (k, 1))
    o = np.zeros((k, 3))
    o[:, 2] = GROUND.ground_z - depth + GROUND.contact_radius
    omega, ds = np.zeros((k, 3)), np.full(k, 0.01)
    if law == "oracle":
        f = ground_forces(o, v, t, omega, ds, GROUND)
        return f.depth, f.normal, f.force
    c, e = ground_coeffs(GROUND), np.empty((5, 3))
    seen, normal, force = np.empty(k), np.empty(k), np.empty((k, 3))
    for i in range(k):
        normal[i] = contact_law(c, o[i], v[i], t[i], omega[i], ds[i], e, force[i])
        seen[i] = GROUND.ground_z - e[3, 2]
        force[i, 2] += normal[i]
    return seen, normal, force


MU_MAX = max(GROUND.mu_forward, GROUND.mu_backward, GROUND.mu_lateral)


@pytest.mark.parametrize("law", ["oracle", "compiled"])
@pytest.mark.parametrize("v_z", [-0.05, 0.0, 0.05])
def test_no_jump_at_touch_down(law: str, v_z: float):
    """Through delta = 0 (4001 depths over +-2 delta_s, sliding at 0.1 m/s, approaching,
    still and lifting): N = 0 above the ground and N <= ds (k_g / 2 + c_g |v_z| / (2 delta_s))
    delta below, the bound of the faded damping (s(delta) <= delta / delta_s), so N -> 0 at
    touch-down; between neighbouring depths the total force changes by at most (1 + mu_max)
    times that slope times the step (|F| <= mu_max N). An unfaded damping would jump by
    ds c_g |v_z| / 2 = 0.025 N at delta = 0+, 900 times the allowed change of a step."""
    scan = np.linspace(-2, 2, 4001) * GROUND.damping_depth
    v = np.tile([0.1, 0.0, v_z], (scan.size, 1))
    depth, normal, force = _scan(scan, v, law)
    np.testing.assert_allclose(depth, scan, rtol=0, atol=1e-15)
    damping = 0.5 * GROUND.damping * abs(v_z) / GROUND.damping_depth
    slope = 0.01 * (0.5 * GROUND.stiffness + damping)
    above = depth <= 0.0
    assert np.all(normal[above] == 0.0) and np.all(force[above] == 0.0)
    assert np.all(normal <= slope * np.maximum(depth, 0.0) * (1 + 1e-12))
    step = np.linalg.norm(np.diff(force, axis=0), axis=1).max()
    assert step <= (1 + MU_MAX) * slope * (scan[1] - scan[0]) * (1 + 1e-6)
    assert normal.max() > 0.0


@pytest.mark.parametrize("law", ["oracle", "compiled"])
@pytest.mark.parametrize("heading", [0.0, 0.5 * math.pi, 0.25 * math.pi])
def test_no_jump_at_zero_slip(law: str, heading: float):
    """Through zero slip (4001 velocities over +-5 v_s along the axis, across it and at 45
    degrees, pressed 1 mm): F(0) = 0, and the friction changes by at most
    N (mu_max + |mu_f - mu_b| / 2) / v_s times the step, the bound on its derivative
    (|du/dv| <= 1 / v_s, |d mu_ax / dv| <= |mu_f - mu_b| / (2 v_s)); Coulomb's jump,
    (mu_f + mu_b) N along and 2 mu_lateral N across, would be 460 and 740 times the allowed
    change of a step."""
    s = np.linspace(-5, 5, 4001) * GROUND.slip_speed
    v = np.zeros((s.size, 3))
    v[:, 0], v[:, 1] = s * math.cos(heading), s * math.sin(heading)
    _, normal, force = _scan(np.full(s.size, 1e-3), v, law)
    np.testing.assert_allclose(normal, normal[0], rtol=0, atol=0)  # v_z = 0: N is k_g delta
    friction = force[:, :2]
    assert np.all(friction[s == 0.0] == 0.0)
    gain = normal[0] * (MU_MAX + 0.5 * abs(GROUND.mu_forward - GROUND.mu_backward))
    step = np.linalg.norm(np.diff(friction, axis=0), axis=1).max()
    assert step <= gain / GROUND.slip_speed * (s[1] - s[0]) * (1 + 1e-9)
    # it does turn: full sliding friction either side
    assert np.linalg.norm(friction[0]) > 0.9 * GROUND.mu_forward * normal[0]


def test_the_derivatives_are_the_forces_slopes():
    """``ground_derivatives`` (the Newton matrix's terms) against central differences of
    ``ground_forces`` at pressed, sliding and sticking contacts on tilted slices: 1e-6 of the
    largest entry, the differences' truncation (h^2 f''' / 6, h = 1e-7 m and 1e-8 m/s against
    the law's scales delta_s and v_s) and round-off (1e-16 N / h)."""
    rng = np.random.default_rng(4)
    k = 8
    t = rng.normal(size=(k, 3))
    t[:, 2] *= 0.3
    t /= np.linalg.norm(t, axis=1)[:, None]
    o = rng.normal(scale=0.1, size=(k, 3))
    depth = rng.uniform(0.2, 3.0, k) * GROUND.damping_depth
    o[:, 2] = GROUND.ground_z - depth + GROUND.contact_radius * np.hypot(t[:, 0], t[:, 1])
    v = rng.normal(scale=0.05, size=(k, 3))
    v[: k // 2] *= 0.02  # sticking: |v_h| ~ v_s / 2
    omega, ds = np.zeros((k, 3)), np.full(k, 0.01)
    der = ground_derivatives(o, v, t, omega, ds, GROUND)

    def force(o_: np.ndarray, v_: np.ndarray) -> np.ndarray:
        return ground_forces(o_, v_, t, omega, ds, GROUND).force

    h = 1e-7
    up, down = o.copy(), o.copy()
    up[:, 2] += h
    down[:, 2] -= h
    dpz = (force(up, v) - force(down, v)) / (2 * h)
    dv = np.empty((k, 3, 3))
    for j in range(3):
        hv = 1e-8
        vu, vd = v.copy(), v.copy()
        vu[:, j] += hv
        vd[:, j] -= hv
        dv[:, :, j] = (force(o, vu) - force(o, vd)) / (2 * hv)
    np.testing.assert_allclose(der.dF_dpz, dpz, atol=1e-6 * np.abs(dpz).max())
    np.testing.assert_allclose(der.dF_dv, dv, atol=1e-6 * np.abs(dv).max())


def test_a_body_at_rest_stays_put():
    """A bent body at rest on dry ground under held pressures (gait 1's at t = 0) moves less
    than 0.1 mm in 10 s: at rest the friction and every damping vanish, so the statics'
    equilibrium stays one; regularised friction would creep at F v_s / (mu N) under any
    unbalanced horizontal force F (a 1e-6 N imbalance over the whole body: 7 um in 10 s)."""
    s = bent_at_rest(10.0)
    assert abs(s.q0[6] - s.q0[7]) < 1e-12 < abs(s.q0[10] - s.q0[11])  # module 3 bent
    traj = simulate(s)
    moved = np.linalg.norm(traj.backbone - traj.backbone[0], axis=-1).max()
    assert moved < 1e-4


# -- 4. shallow water ---------------------------------------------------------------------------
def test_in_shallow_water_the_ground_carries_the_statics_share():
    """Ground 6 mm below the surface, volume water: afloat the tubes would reach 8 mm deep,
    so the ground carries part of the weight, ``shallow_share`` (0.1407 at the defaults) from
    the vertical balance of both laws on the straight level body. The crawl's start
    (``statics.rest_equilibrium``, residual 1e-10 N: 3e-11 of the weight) meets it within
    1e-9; dropped from 3 mm the body settles back to it within 4e-6 after 2 s (the heave
    decays at ~(c_g s(delta) + c_v w) / (2 lambda) = 22 /s; what is left is the solver's atol
    of 1e-9 m on the height, k_g 1e-9 m / (lambda g) = 4e-6 of the weight). Water and ground
    together carry the weight within the same bounds."""
    expected = shallow_share(resting(1.0, SHALLOW, SHALLOW_WATER))
    assert 0.05 < expected < 0.3  # the ground carries a part, not all
    for rise, duration, tol in ((0.0, 1.0 / 30.0, 1e-9), (DROP, 2.0, 4e-6)):
        s = resting(duration, SHALLOW, SHALLOW_WATER, rise=rise)
        traj = simulate(s)
        weight = s.params.weight
        assert traj.ground_force[-1, 2] / weight == pytest.approx(expected, abs=tol)
        total = traj.ground_force[-1, 2] + traj.water_force[-1, 2]
        assert total / weight == pytest.approx(1.0, abs=tol)
