"""The compiled ground law (SPEC 4d) on one tube contact: its forces and their derivatives.

The numpy :mod:`custom_model.ground.law` (``ground_forces``, ``ground_derivatives``) is the
specification and the test oracle; these kernels are the law's one compiled form, called by the
reference's right-hand side and Newton matrix (:mod:`custom_model.compiled.contacts`) and by
MuJoCo's step (:mod:`softsnake_mj.law.kernel`). See the numpy module for the formulas. Like every
kernel MuJoCo's callback calls, they compile with numpy's error model (a callback cannot raise).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..ground.law import VERTICAL_LIMIT

GROUND_VERTICAL = 7  # status: a contact slice stands vertically (|t_h| < VERTICAL_LIMIT)


class GroundCoeffs(NamedTuple):
    """The law's parameters (``GroundParams`` fields of the same meaning): ground_z [m],
    stiffness k_g [N/m per m], damping c_g [N s/m per m], damping_depth [m], mu_forward,
    mu_backward, mu_lateral [-], slip_speed [m/s], contact_radius a [m]."""

    ground_z: float
    stiffness: float
    damping: float
    damping_depth: float
    mu_forward: float
    mu_backward: float
    mu_lateral: float
    slip_speed: float
    contact_radius: float


def ground_coeffs(ground) -> GroundCoeffs:  # noqa: ANN001 (GroundParams)
    """The kernels' parameters of a ``GroundParams``, as floats."""
    return GroundCoeffs(*(float(getattr(ground, f)) for f in GroundCoeffs._fields))


@njit(cache=True, error_model="numpy")
def ground_from(a: np.ndarray, i: int) -> GroundCoeffs:
    """The :class:`GroundCoeffs` stored from a[i] on (in their fields' order)."""
    return GroundCoeffs(a[i], a[i + 1], a[i + 2], a[i + 3], a[i + 4], a[i + 5], a[i + 6],
                        a[i + 7], a[i + 8])  # fmt: skip


@njit(cache=True, error_model="numpy", inline="always")
def _geometry(g: GroundCoeffs, o: np.ndarray, v_o: np.ndarray, t: np.ndarray,
              omega: np.ndarray, e: np.ndarray) -> float:  # fmt: skip
    """e (5, 3) rows: n, t_h, b_h, p, v; returns |t_h| (below VERTICAL_LIMIT: not formed)."""
    level = math.hypot(t[0], t[1])
    if level < VERTICAL_LIMIT:
        return level
    tz = t[2]
    n0, n1, n2 = tz * t[0], tz * t[1], tz * t[2] - 1.0  # -(z - (z.t) t)
    nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    n0, n1, n2 = n0 / nn, n1 / nn, n2 / nn
    a = g.contact_radius
    e[0, 0], e[0, 1], e[0, 2] = n0, n1, n2
    e[1, 0], e[1, 1], e[1, 2] = t[0] / level, t[1] / level, 0.0
    e[2, 0], e[2, 1], e[2, 2] = -e[1, 1], e[1, 0], 0.0
    r0, r1, r2 = a * n0, a * n1, a * n2
    e[3, 0], e[3, 1], e[3, 2] = o[0] + r0, o[1] + r1, o[2] + r2
    e[4, 0] = v_o[0] + (omega[1] * r2 - omega[2] * r1)
    e[4, 1] = v_o[1] + (omega[2] * r0 - omega[0] * r2)
    e[4, 2] = v_o[2] + (omega[0] * r1 - omega[1] * r0)
    return level


@njit(cache=True, error_model="numpy", inline="always")
def contact_law(
    g: GroundCoeffs, o: np.ndarray, v_o: np.ndarray, t: np.ndarray, omega: np.ndarray,
    ds: float, e: np.ndarray, friction: np.ndarray,
) -> float:  # fmt: skip
    """The normal force N [N] of one tube contact (``ground_forces``), its friction into
    ``friction`` (3,) [N] and, in ``e`` (5, 3), n, t_h, b_h, the contact point p and its
    velocity v. Returns -|t_h| - 1 (< 0) for a vertical slice (nothing else set)."""
    level = _geometry(g, o, v_o, t, omega, e)
    if level < VERTICAL_LIMIT:
        return -level - 1.0
    depth = g.ground_z - e[3, 2]
    dp = max(depth, 0.0)
    fade = dp / (dp + g.damping_depth)
    normal = ds * max(0.0, 0.5 * g.stiffness * dp - 0.5 * g.damping * fade * e[4, 2])
    if normal == 0.0:
        friction[0] = friction[1] = friction[2] = 0.0
        return 0.0
    vx, vy = e[4, 0], e[4, 1]
    den = math.sqrt(vx * vx + vy * vy + g.slip_speed * g.slip_speed)
    ux, uy = vx / den, vy / den
    w = (vx * e[1, 0] + vy * e[1, 1]) / g.slip_speed
    mu_ax = 0.5 * (g.mu_forward + g.mu_backward) + 0.5 * (g.mu_forward - g.mu_backward) * math.tanh(
        w
    )
    ub = ux * e[2, 0] + uy * e[2, 1]
    ut = ux * e[1, 0] + uy * e[1, 1]
    cb, ct = g.mu_lateral * ub, mu_ax * ut
    for i in range(3):
        friction[i] = -normal * (cb * e[2, i] + ct * e[1, i])
    return normal


@njit(cache=True, error_model="numpy")
def contact_derivatives(g: GroundCoeffs, o: np.ndarray, v_o: np.ndarray, t: np.ndarray,
                        omega: np.ndarray, ds: float, e: np.ndarray, dfdpz: np.ndarray,
                        dfdv: np.ndarray) -> bool:  # fmt: skip
    """``ground_derivatives`` of one contact: dfdpz (3,) and dfdv (3, 3) of the total force
    N e_z + F; e (5, 3) scratch as :func:`contact_law`. False for a vertical slice."""
    level = _geometry(g, o, v_o, t, omega, e)
    if level < VERTICAL_LIMIT:
        return False
    dfdpz[:] = 0.0
    dfdv[:, :] = 0.0
    depth = g.ground_z - e[3, 2]
    dp = max(depth, 0.0)
    dsh = g.damping_depth
    fade = dp / (dp + dsh)
    vz = e[4, 2]
    arg = 0.5 * g.stiffness * dp - 0.5 * g.damping * fade * vz
    if not arg > 0.0:
        return True
    normal = ds * arg
    dn_ddepth = 0.0
    if depth > 0.0:
        dn_ddepth = ds * (
            0.5 * g.stiffness - 0.5 * g.damping * vz * dsh / ((dp + dsh) * (dp + dsh))
        )
    dn_dvz = -ds * 0.5 * g.damping * fade
    vx, vy = e[4, 0], e[4, 1]
    den = math.sqrt(vx * vx + vy * vy + g.slip_speed * g.slip_speed)
    ux, uy = vx / den, vy / den
    w = (vx * e[1, 0] + vy * e[1, 1]) / g.slip_speed
    th = math.tanh(w)
    mu_ax = 0.5 * (g.mu_forward + g.mu_backward) + 0.5 * (g.mu_forward - g.mu_backward) * th
    dmu = 0.5 * (g.mu_forward - g.mu_backward) * (1.0 - th * th) / g.slip_speed
    ub = ux * e[2, 0] + uy * e[2, 1]
    ut = ux * e[1, 0] + uy * e[1, 1]
    # du/dv_h = (I - u u^T) / D on the level components; its products with b_h and t_h:
    # (b_h^T du)_j = (b_hj - ub u_j) / D, (t_h^T du)_j = (t_hj - ut u_j) / D, j = x, y.
    bdu0, bdu1 = (e[2, 0] - ub * ux) / den, (e[2, 1] - ub * uy) / den
    tdu0, tdu1 = (e[1, 0] - ut * ux) / den, (e[1, 1] - ut * uy) / den
    for i in range(3):
        gi = g.mu_lateral * ub * e[2, i] + mu_ax * ut * e[1, i]
        lift = (1.0 if i == 2 else 0.0) - gi
        dfdpz[i] = -lift * dn_ddepth
        dfdv[i, 2] += lift * dn_dvz
        for j in range(2):
            bdu = bdu0 if j == 0 else bdu1
            tdu = tdu0 if j == 0 else tdu1
            dg = (g.mu_lateral * e[2, i] * bdu + mu_ax * e[1, i] * tdu
                  + ut * e[1, i] * dmu * e[1, j])  # fmt: skip
            dfdv[i, j] -= normal * dg
    return True
