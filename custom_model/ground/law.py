"""The ground law (SPEC 4d) on contact samples: the numpy specification and test oracle.

The body touches a flat rigid plane z = ground_z with its two actuator tubes: in each slice the
tube axes are the slice frame's points o at x = +r and x = -r (the actuators of SPEC 2), each
tube a circle of radius a in the plane normal to the tangent t. This module is the law on such
samples, vectorised over K contacts (two per slice), with no kinematics in it: a backend gives
per contact the axis point o, its velocity v_o, the slice's unit tangent t (tail to head), its
angular velocity omega and the slice length ds, and gets back the contact point p, the normal
force N and the friction F, both acting at p.

    n = -(z - (z.t) t) / |z - (z.t) t|         the tube's lowest direction, normal to t
    p = o + a n,   delta = ground_z - p_z       penetration
    v = v_o + omega x (a n)                     the material point of the tube's section at p
    N = ds max(0, (k_g / 2) delta+ - (c_g / 2) s(delta) v_z),  s = delta+ / (delta+ + delta_s)
    u = v_h / sqrt(|v_h|^2 + v_s^2)             the regularised slip direction (v_h: v, level)
    mu_ax = (mu_f + mu_b) / 2 + (mu_f - mu_b) / 2 tanh((v_h . t_h) / v_s)
    F = -N [mu_lat (u . b_h) b_h + mu_ax (u . t_h) t_h]

with t_h the level unit tangent, b_h = z x t_h (Hu et al.'s anisotropic Coulomb friction: mu_f
head first, mu_b tail first, mu_lat sideways). Everything is continuous in depth and velocity:
the damping fades in over the first delta_s of penetration and the friction through zero slip,
so the stiff solver keeps long steps. |z - (z.t) t| = |t_h| < ``VERTICAL_LIMIT`` (a slice
standing vertically: no level tangent) is the Euler-singularity error.

:func:`ground_derivatives` gives the derivatives the implicit solver's Newton matrix needs:
dF/dp_z (the penetration, with N) and dF/dv, for the total force N e_z + F; the turn of the
directions with t is left out (not stiff: its scale is mu N, where the friction's slip rate is
mu N / v_s and the normal stiffness k_g ds / 2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import KinematicsError
from ..params import GroundParams

VERTICAL_LIMIT = 1e-9  # |t_h| below this: the slice stands vertically (no level tangent)


@dataclass
class GroundForces:
    """The law's result on K contacts (all (K, ...), SI units).

    Attributes:
        point: (K, 3) contact points p [m], where both forces act.
        normal: (K,) normal force N [N] (upward, along world z).
        friction: (K, 3) friction F [N] (level).
        depth: (K,) penetration delta [m] (negative: above the ground).
        velocity: (K, 3) the contact points' velocities v [m/s].
    """

    point: np.ndarray
    normal: np.ndarray
    friction: np.ndarray
    depth: np.ndarray
    velocity: np.ndarray

    @property
    def force(self) -> np.ndarray:
        """The total force N e_z + F (K, 3) [N]."""
        out = self.friction.copy()
        out[:, 2] += self.normal
        return out

    @property
    def touching(self) -> np.ndarray:
        """(K,) bool: the contact presses on the ground (N > 0)."""
        return self.normal > 0.0


@dataclass
class GroundDerivatives:
    """Derivatives of the total force N e_z + F on K contacts: ``dF_dpz`` (K, 3) by the
    contact point's height, ``dF_dv`` (K, 3, 3) by its velocity (entry [k, i, j] =
    dF_i / dv_j)."""

    dF_dpz: np.ndarray
    dF_dv: np.ndarray


def _arrays(*arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    out = tuple(np.asarray(a, float) for a in arrays)
    k = out[0].shape[0]
    if any(a.shape[0] != k for a in out):
        raise ValueError("o, v_o, t, omega and ds must describe the same K contacts")
    return out


def _frame(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n (K, 3), t_h (K, 3), b_h (K, 3) of unit tangents t (K, 3)."""
    level = np.hypot(t[:, 0], t[:, 1])
    if t.shape[0] and level.min() < VERTICAL_LIMIT:
        k = int(np.argmin(level))
        raise KinematicsError(
            f"Euler singularity: ground contact {k} stands vertically (|t_h| = "
            f"{level[k]:.3g} < {VERTICAL_LIMIT:g}), outside the crawling envelope of the ground law"
        )
    ez = np.array([0.0, 0.0, 1.0])
    n = -(ez - t[:, 2:3] * t)
    n /= np.linalg.norm(n, axis=1)[:, None]
    th = np.zeros_like(t)
    th[:, :2] = t[:, :2] / level[:, None]
    bh = np.stack((-th[:, 1], th[:, 0], np.zeros(t.shape[0])), axis=1)
    return n, th, bh


def _contact(o, v_o, t, omega, ground):  # noqa: ANN001, ANN202
    n, th, bh = _frame(t)
    a = ground.contact_radius
    p = o + a * n
    v = v_o + np.cross(omega, a * n)
    return n, th, bh, p, v, ground.ground_z - p[:, 2]


def _slip(v: np.ndarray, th: np.ndarray, bh: np.ndarray, ground: GroundParams):  # noqa: ANN202
    """u, its level components along b_h and t_h, the axial coefficient, w = v_h.t_h / v_s."""
    vh = v.copy()
    vh[:, 2] = 0.0
    den = np.sqrt(np.einsum("ij,ij->i", vh, vh) + ground.slip_speed**2)
    u = vh / den[:, None]
    w = np.einsum("ij,ij->i", vh, th) / ground.slip_speed
    mf, mb = ground.mu_forward, ground.mu_backward
    mu_ax = 0.5 * (mf + mb) + 0.5 * (mf - mb) * np.tanh(w)
    return u, den, w, mu_ax


def ground_forces(
    o: np.ndarray,
    v_o: np.ndarray,
    t: np.ndarray,
    omega: np.ndarray,
    ds: np.ndarray,
    ground: GroundParams,
) -> GroundForces:
    """The SPEC 4d law on K contacts (module docstring).

    Args:
        o: (K, 3) tube axis points [m]; v_o: (K, 3) their velocities [m/s].
        t: (K, 3) unit tangents of their slices (tail to head); omega: (K, 3) the slices'
            angular velocities [rad/s]; ds: (K,) slice lengths [m] (each tube of a slice
            carries half of k_g and c_g per metre).
        ground: the ground's parameters.

    Raises:
        KinematicsError: a slice stands vertically.
    """
    o, v_o, t, omega, ds = _arrays(o, v_o, t, omega, ds)
    n, th, bh, p, v, depth = _contact(o, v_o, t, omega, ground)
    dp = np.maximum(depth, 0.0)
    fade = dp / (dp + ground.damping_depth)
    normal = ds * np.maximum(
        0.0, 0.5 * ground.stiffness * dp - 0.5 * ground.damping * fade * v[:, 2]
    )
    u, _, _, mu_ax = _slip(v, th, bh, ground)
    ub, ut = np.einsum("ij,ij->i", u, bh), np.einsum("ij,ij->i", u, th)
    friction = -normal[:, None] * (
        (ground.mu_lateral * ub)[:, None] * bh + (mu_ax * ut)[:, None] * th
    )
    return GroundForces(p, normal, friction, depth, v)


def ground_derivatives(
    o: np.ndarray,
    v_o: np.ndarray,
    t: np.ndarray,
    omega: np.ndarray,
    ds: np.ndarray,
    ground: GroundParams,
) -> GroundDerivatives:
    """dF/dp_z and dF/dv of the total force N e_z + F (same arguments as
    :func:`ground_forces`): with G the friction's direction term (F = -N G),

        dF/dv = (e_z - G) dN/dv^T - N dG/dv,   dF/dp_z = -(e_z - G) dN/d delta,

    dN/dv = -ds (c_g / 2) s e_z and dN/d delta = ds (k_g / 2 - (c_g / 2) v_z ds/d delta) while
    the contact presses (N > 0; 0 otherwise), and dG/dv through u (du/dv_h = (I - u u^T) / D on
    the level components, D = sqrt(|v_h|^2 + v_s^2)) and mu_ax (d tanh(w)/dv = (1 - tanh^2 w)
    t_h / v_s).
    """
    o, v_o, t, omega, ds = _arrays(o, v_o, t, omega, ds)
    k = o.shape[0]
    n, th, bh, p, v, depth = _contact(o, v_o, t, omega, ground)
    dp = np.maximum(depth, 0.0)
    dsh = ground.damping_depth
    fade = dp / (dp + dsh)
    arg = 0.5 * ground.stiffness * dp - 0.5 * ground.damping * fade * v[:, 2]
    active = arg > 0.0
    normal = ds * np.where(active, arg, 0.0)
    dfade = np.where(depth > 0.0, dsh / (dp + dsh) ** 2, 0.0)
    dn_ddepth = np.where(
        active & (depth > 0.0),
        ds * (0.5 * ground.stiffness - 0.5 * ground.damping * v[:, 2] * dfade),
        0.0,
    )
    dn_dvz = np.where(active, -ds * 0.5 * ground.damping * fade, 0.0)
    u, den, w, mu_ax = _slip(v, th, bh, ground)
    ub, ut = np.einsum("ij,ij->i", u, bh), np.einsum("ij,ij->i", u, th)
    g = (ground.mu_lateral * ub)[:, None] * bh + (mu_ax * ut)[:, None] * th
    level = np.diag([1.0, 1.0, 0.0])
    du = (level[None] - u[:, :, None] * u[:, None, :]) / den[:, None, None]  # (K, 3, 3)
    du[:, :, 2] = 0.0  # u depends on the level components only
    dmu = 0.5 * (ground.mu_forward - ground.mu_backward) * (1.0 - np.tanh(w) ** 2)
    dmu_dv = (dmu / ground.slip_speed)[:, None] * th  # (K, 3)
    dg = (
        ground.mu_lateral * bh[:, :, None] * np.einsum("ki,kij->kj", bh, du)[:, None, :]
        + mu_ax[:, None, None] * th[:, :, None] * np.einsum("ki,kij->kj", th, du)[:, None, :]
        + (ut[:, None] * th)[:, :, None] * dmu_dv[:, None, :]
    )
    ez = np.array([0.0, 0.0, 1.0])
    lift = ez[None, :] - g  # (K, 3): d(N e_z + F)/dN
    dn_dv = np.zeros((k, 3))
    dn_dv[:, 2] = dn_dvz
    df_dv = lift[:, :, None] * dn_dv[:, None, :] - normal[:, None, None] * dg
    df_dpz = -lift * dn_ddepth[:, None]
    return GroundDerivatives(df_dpz, df_dv)
