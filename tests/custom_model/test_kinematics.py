"""Modal kinematics (SPEC 2) against closed forms, finite differences and an independent chain."""

import math

import numpy as np
import pytest

from custom_model import SnakeParams, WaterParams
from custom_model.kinematics import (
    KinematicsError,
    SnakeKinematics,
    closed_form_arc,
    euler_from_rotation,
    euler_rotation,
    modal_arc,
    ring_xi,
    skin_points,
)

from .chain_kinematics import SnakeKinematics as ChainKinematics

P = SnakeParams()


def random_state(rng, n=3, pitch=0.5):
    q = np.concatenate(
        [rng.normal(size=3) * 0.1, rng.uniform(-pitch, pitch, 3), rng.uniform(-0.03, 0.06, 2 * n)]
    )
    return q, rng.normal(size=6 + 2 * n) * 0.3


def test_modal_series_matches_closed_form_to_1e9_m_up_to_3_rad():
    """SPEC 2: error against the closed form below 1e-9 m over |phi| <= 3 rad."""
    phi = np.linspace(-3, 3, 601)
    phi = phi[phi != 0]
    xi = np.linspace(0, 1, 11)[:, None]
    length = P.rest_length + 0.065  # the longest module
    err = np.abs(modal_arc(phi, length, xi) - closed_form_arc(phi, length, xi)).max()
    assert err < 1e-12  # 24 terms: remainder L 3^24/25! ~ 4e-15 m, plus rounding


def test_modal_series_converges_with_order():
    """The truncation error falls like |theta|^K / (K+1)!, the first omitted term."""
    phi, length, xi = 3.0, 0.2, 1.0
    exact = closed_form_arc(np.array(phi), length, xi)
    for k in (8, 12, 16, 20):
        err = np.abs(modal_arc(phi, length, xi, terms=k) - exact).max()
        bound = length * phi**k / math.factorial(k + 1)
        assert err <= 1.01 * bound  # the alternating series' remainder bound
        assert err > 0.05 * bound  # and it is the real error, not a lucky cancellation


def test_straight_pose_and_phi_zero_is_regular():
    kin = SnakeKinematics(P, np.array([0.0, 0.5, 1.0, 3.0]))
    s = kin.evaluate(np.zeros(12))
    np.testing.assert_allclose(
        s.x, [[0, 0, 0], [0.075, 0, 0], [0.15, 0, 0], [0.45, 0, 0]], atol=1e-15
    )
    assert np.all(np.isfinite(s.Jv))  # d/dphi at phi = 0 exists: no 0/0 in the modal form


def test_bend_direction_and_euler_inverse():
    """A longer actuator 1 bends the module away from it: toward world -y (SPEC 2)."""
    q = np.zeros(12)
    q[6] = 0.02
    tip = SnakeKinematics(P, np.array([1.0])).evaluate(q).x[0]
    assert tip[1] < 0 and abs(tip[2]) < 1e-15
    a, b, g = 0.3, -0.4, 1.1
    assert euler_from_rotation(euler_rotation(a, b, g)) == pytest.approx((a, b, g))


@pytest.mark.parametrize("n", [1, 3, 5])
def test_jacobians_match_finite_differences(n):
    """Jv, Jw and the bias accelerations J'Q' against central differences (h = 1e-6)."""
    rng = np.random.default_rng(n)
    params = SnakeParams(n_modules=n)
    kin = SnakeKinematics(params, np.linspace(0, n, 4 * n + 1))
    q, qd = random_state(rng, n)
    s = kin.evaluate(q, qd)
    h = 1e-6
    for k in range(q.size):
        dq = np.zeros(q.size)
        dq[k] = h
        sp, sm = kin.evaluate(q + dq), kin.evaluate(q - dq)
        np.testing.assert_allclose((sp.x - sm.x) / (2 * h), s.Jv[:, k], atol=1e-7)
        d_r = (sp.R - sm.R) / (2 * h) @ s.R.transpose(0, 2, 1)  # = skew(d omega)
        w = np.stack([d_r[:, 2, 1], d_r[:, 0, 2], d_r[:, 1, 0]], -1)
        np.testing.assert_allclose(w, s.Jw[:, k], atol=1e-7)
    np.testing.assert_allclose(s.v, np.einsum("skc,k->sc", s.Jv, qd), atol=1e-13)
    sp, sm = kin.evaluate(q + h * qd, qd), kin.evaluate(q - h * qd, qd)
    np.testing.assert_allclose((sp.v - sm.v) / (2 * h), s.a, atol=1e-6 * max(1, abs(s.a).max()))
    np.testing.assert_allclose((sp.w - sm.w) / (2 * h), s.al, atol=1e-6 * max(1, abs(s.al).max()))


def test_planar_form_equals_the_homogeneous_transform_chain():
    """The complex planar evaluation equals the module-by-module product T_b prod T_j."""
    rng = np.random.default_rng(7)
    xi = np.linspace(0, 3, 13)
    for _ in range(3):
        q, qd = random_state(rng)
        a, b = SnakeKinematics(P, xi).evaluate(q, qd), ChainKinematics(P, xi).evaluate(q, qd)
        for f in ("x", "R", "Jv", "Jw", "v", "w", "a", "al"):
            np.testing.assert_allclose(getattr(a, f), getattr(b, f), atol=1e-12, err_msg=f)


def test_skin_grid_has_310_points_where_spec_places_them():
    w = WaterParams()
    pts = skin_points(np.zeros(12), P, w).reshape(31, 10, 3)
    assert pts.shape == (31, 10, 3)
    np.testing.assert_allclose(ring_xi(P, w), np.linspace(0, 3, 31))
    sigma = 2 * np.pi * np.arange(10) / 10
    r = P.radius
    # Straight along +x: ring i at x = 0.015 i; offset r cos sigma along +y (actuator 1),
    # r sin sigma up.
    np.testing.assert_allclose(
        pts[:, :, 0], np.repeat(0.015 * np.arange(31)[:, None], 10, 1), atol=1e-15
    )
    np.testing.assert_allclose(pts[:, :, 1], np.tile(r * np.cos(sigma), (31, 1)), atol=1e-15)
    np.testing.assert_allclose(pts[:, :, 2], np.tile(r * np.sin(sigma), (31, 1)), atol=1e-15)


def test_module_boundary_ring_is_the_lower_tip():
    q = np.zeros(12)
    q[6], q[8] = 0.03, -0.02
    kin = SnakeKinematics(P, np.array([1.0, 1.0 + 1e-9]))
    s = kin.evaluate(q)
    np.testing.assert_allclose(s.x[0], s.x[1], atol=1e-9)  # continuous across the boundary
    # d x / d l_21 vanishes at xi = 1 exactly (the point belongs to module 1).
    assert np.abs(s.Jv[0, 8]).max() == 0.0


def test_domain_errors():
    kin = SnakeKinematics(P, np.array([1.0]))
    q = np.zeros(12)
    q[4] = math.pi / 2
    with pytest.raises(KinematicsError, match="Euler singularity"):
        kin.evaluate(q)
    q = np.zeros(12)
    q[6] = 0.2  # phi = 8 rad
    with pytest.raises(KinematicsError, match="validity range"):
        kin.evaluate(q)
    with pytest.raises(ValueError, match="xi must lie"):
        SnakeKinematics(P, np.array([3.5]))
