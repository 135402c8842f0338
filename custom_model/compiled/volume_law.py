"""The compiled "volume" water law (SPEC 4b) on one slice: force, moment and their derivatives.

The numpy :mod:`custom_model.water.volume` (``hull_section``, ``volume_forces``,
``volume_derivatives``) is the specification and the test oracle; these kernels compute the same
formulas for one slice in scalars, so that both backends' compiled paths call one law: the
reference's slices (:mod:`custom_model.compiled.hull`) and MuJoCo's step
(:mod:`softsnake_mj.law.kernel`). See the numpy module for the formulas and
docs/volume.md for the derivation of the derivatives.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..water.volume import EDGE_FLOOR, VERTICAL_LIMIT

VERTICAL = 6  # status: a hull slice stands vertically (|t x z| < VERTICAL_LIMIT)


class LawCoeffs(NamedTuple):
    """The law's parameters: hull radius R [m], surface z_s [m], density rho [kg/m^3], gravity
    g [m/s^2], drag coefficients C_n, C_t [-], heave damping c_v [N s/m^3], roll damping c_r
    [N m s/m] (``WaterParams`` fields of the same meaning)."""

    radius: float
    surface_z: float
    density: float
    gravity: float
    cn: float
    ct: float
    heave: float
    roll: float


def law_coeffs(water, gravity: float) -> LawCoeffs:  # noqa: ANN001 (WaterParams)
    """The kernels' parameters of a ``WaterParams(model="volume")`` and g [m/s^2]."""
    return LawCoeffs(
        float(water.hull_radius),
        float(water.surface_z),
        float(water.density),
        float(gravity),
        float(water.normal_drag_coefficient),
        float(water.tangential_drag_coefficient),
        float(water.heave_damping),
        float(water.roll_damping),
    )


@njit(cache=True, error_model="numpy")
def law_from(a: np.ndarray, i: int) -> LawCoeffs:
    """The :class:`LawCoeffs` stored from a[i] on (as ``law_coeffs`` orders them): a caller
    that passes one float array instead of the tuple unboxes it faster (MuJoCo's per-step
    call)."""
    return LawCoeffs(a[i], a[i + 1], a[i + 2], a[i + 3], a[i + 4], a[i + 5], a[i + 6], a[i + 7])


@njit(cache=True, error_model="numpy")
def section(d: float, r: float, out: np.ndarray) -> None:
    """``hull_section`` at one depth d [m]: out (10,) = A, w, P, h, w', dA, dw, dP, dh, dw'."""
    dc = min(max(d, -r), r)
    root = math.sqrt(max(r * r - dc * dc, 0.0))
    inside = abs(d) < r
    full = math.pi * r * r
    if d <= -r:
        area = 0.0
    elif d >= r:
        area = full
    else:
        area = full - r * r * math.acos(dc / r) + dc * root
    width = 2.0 * root
    floored = max(root, EDGE_FLOOR * r)
    d_width = -2.0 * dc / floored if inside else 0.0
    out[0] = area
    out[1] = width
    out[2] = 2.0 * r * math.acos(-dc / r)
    out[3] = r + dc
    out[4] = 2.0 * r if d >= 0.0 else width
    out[5] = width
    out[6] = d_width
    out[7] = 2.0 * r / floored if inside else 0.0
    out[8] = 1.0 if inside else 0.0
    out[9] = 0.0 if d >= 0.0 else d_width


@njit(cache=True, error_model="numpy")
def frame(t: np.ndarray, e: np.ndarray) -> float:
    """e (3, 3) rows: t, b = t x z / |t x z|, u = b x t; returns |t x z| (0: not formed)."""
    norm = math.hypot(t[0], t[1])
    if norm < VERTICAL_LIMIT:
        return norm
    b0, b1 = t[1] / norm, -t[0] / norm
    e[0, 0], e[0, 1], e[0, 2] = t[0], t[1], t[2]
    e[1, 0], e[1, 1], e[1, 2] = b0, b1, 0.0
    e[2, 0], e[2, 1], e[2, 2] = b1 * t[2], -b0 * t[2], b0 * t[1] - b1 * t[0]
    return norm


@njit(cache=True, error_model="numpy")
def slice_law(
    law: LawCoeffs, c: np.ndarray, v: np.ndarray, t: np.ndarray, omega: np.ndarray, ds: float,
    f: np.ndarray, m: np.ndarray, i: int,
) -> float:  # fmt: skip
    """Force f[i] (3,) [N] at the hull centre and moment m[i] (3,) [N m] of slice i
    (``volume_forces``) from row i of c, v, t, omega (each (S, 3)); rows, not views, so that a
    call makes no array (this runs per slice and step).

    Returns:
        The submerged area A [m^2], or -|t x z| - 1 (< 0) for a vertical slice (f, m unset).
    """
    t0, t1, t2 = t[i, 0], t[i, 1], t[i, 2]
    norm = math.hypot(t0, t1)
    if norm < VERTICAL_LIMIT:
        return -norm - 1.0
    r = law.radius
    d = law.surface_z - c[i, 2]
    if d <= -r:  # dry: every gain is zero
        for k in range(3):
            f[i, k] = 0.0
            m[i, k] = 0.0
        return 0.0
    dc = min(d, r)
    root = math.sqrt(max(r * r - dc * dc, 0.0))
    wet_angle = math.acos(-dc / r)  # half the wetted arc; acos(dc / r) = pi - it
    area = math.pi * r * r if d >= r else r * r * wet_angle + dc * root
    width = 2.0 * root
    b0, b1 = t1 / norm, -t0 / norm
    u0, u1, u2 = b1 * t2, -b0 * t2, b0 * t1 - b1 * t0
    half = 0.5 * law.density * ds
    k0 = half * law.ct * 2.0 * r * wet_angle
    k1 = half * law.cn * (r + dc)
    k2 = half * law.cn * (2.0 * r if d >= 0.0 else width)
    kc = law.heave * width * ds
    v0, v1, v2 = v[i, 0], v[i, 1], v[i, 2]
    s0 = v0 * t0 + v1 * t1 + v2 * t2
    s1 = v0 * b0 + v1 * b1
    s2 = v0 * u0 + v1 * u1 + v2 * u2
    g0 = k0 * abs(s0) * s0
    g1 = k1 * abs(s1) * s1
    g2 = k2 * abs(s2) * s2 + kc * s2
    f[i, 0] = -(g0 * t0 + g1 * b0 + g2 * u0)
    f[i, 1] = -(g0 * t1 + g1 * b1 + g2 * u1)
    f[i, 2] = -(g0 * t2 + g2 * u2) + law.density * law.gravity * area * ds
    so = omega[i, 0] * t0 + omega[i, 1] * t1 + omega[i, 2] * t2
    gm = -law.roll * ds * (area / (math.pi * r * r)) * so
    m[i, 0], m[i, 1], m[i, 2] = gm * t0, gm * t1, gm * t2
    return area


@njit(cache=True, error_model="numpy")
def _direction_rates(e: np.ndarray, norm: float, de: np.ndarray) -> None:
    """de (3, 3, 3): d e_a / d t for a = t (I), b ((I - b b^T) dn/dt / |t x z|) and
    u (skew(b) - skew(t) db/dt), as ``volume_derivatives`` forms them."""
    b, t = e[1], e[0]
    for i in range(3):
        for j in range(3):
            de[0, i, j] = 1.0 if i == j else 0.0
    for i in range(3):
        p0 = (1.0 if i == 0 else 0.0) - b[i] * b[0]
        p1 = (1.0 if i == 1 else 0.0) - b[i] * b[1]
        de[1, i, 0] = -p1 / norm  # dn/dt = [[0, 1, 0], [-1, 0, 0], [0, 0, 0]]
        de[1, i, 1] = p0 / norm
        de[1, i, 2] = 0.0
    for j in range(3):  # skew(t) @ db_dt, column j
        d0, d1, d2 = de[1, 0, j], de[1, 1, j], de[1, 2, j]
        de[2, 0, j] = -(t[1] * d2 - t[2] * d1)
        de[2, 1, j] = -(t[2] * d0 - t[0] * d2)
        de[2, 2, j] = -(t[0] * d1 - t[1] * d0)
    de[2, 0, 1] -= b[2]  # + skew(b)
    de[2, 0, 2] += b[1]
    de[2, 1, 0] += b[2]
    de[2, 1, 2] -= b[0]
    de[2, 2, 0] -= b[1]
    de[2, 2, 1] += b[0]


@njit(cache=True, error_model="numpy")
def slice_derivatives(
    law: LawCoeffs, c: np.ndarray, v: np.ndarray, t: np.ndarray, omega: np.ndarray, ds: float,
    out: np.ndarray, sec: np.ndarray, e: np.ndarray, de: np.ndarray,
) -> bool:  # fmt: skip
    """``volume_derivatives`` of one slice: out (6, 3, 3) = dF/dc, dF/dv, dF/dt, dM/dc, dM/dt,
    dM/domega (entry [i, j] = d_i / d y_j); sec (10,), e (3, 3), de (3, 3, 3) scratch.
    Returns False for a vertical slice (out unset)."""
    norm = frame(t, e)
    if norm < VERTICAL_LIMIT:
        return False
    _direction_rates(e, norm, de)
    section(law.surface_z - c[2], law.radius, sec)
    half = 0.5 * law.density * ds
    kk = (half * law.ct * sec[2], half * law.cn * sec[3], half * law.cn * sec[4])
    dk = (half * law.ct * sec[7], half * law.cn * sec[8], half * law.cn * sec[9])
    kc, dkc = law.heave * sec[1] * ds, law.heave * sec[6] * ds
    out[:, :, :] = 0.0
    for a in range(3):
        s = v[0] * e[a, 0] + v[1] * e[a, 1] + v[2] * e[a, 2]
        g, dg, gd = kk[a] * abs(s) * s, 2.0 * kk[a] * abs(s), dk[a] * abs(s) * s
        if a == 2:
            g, dg, gd = g + kc * s, dg + kc, gd + dkc * s
        for i in range(3):
            out[0, i, 2] += gd * e[a, i]  # dF/dc_z = -dF/dd (d = z_s - c_z)
            for j in range(3):
                out[1, i, j] -= dg * e[a, i] * e[a, j]
                acc = 0.0  # dF/de = -(g' e v^T + g I), times de/dt
                for k in range(3):
                    acc += (dg * e[a, i] * v[k] + (g if i == k else 0.0)) * de[a, k, j]
                out[2, i, j] -= acc
    out[0, 2, 2] -= law.density * law.gravity * sec[5] * ds
    # Roll damping M = -c_r ds a (omega.t) t, a = A / (pi R^2).
    gain = law.roll * ds / (math.pi * law.radius * law.radius)
    so = omega[0] * t[0] + omega[1] * t[1] + omega[2] * t[2]
    ga = gain * sec[0]
    for i in range(3):
        out[3, i, 2] = gain * sec[5] * so * t[i]
        for j in range(3):
            out[4, i, j] = -ga * ((so if i == j else 0.0) + t[i] * omega[j])
            out[5, i, j] = -ga * t[i] * t[j]
    return True
