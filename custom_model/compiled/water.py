"""The reference's water on its modal kinematics: the skin points of the rings, the "points"
law on them and the dispatch to the "volume" slice law on the hull slices.

The laws' formulas are not here: the points law is :mod:`.points_law`, the volume law
:mod:`.volume_law` (each law's one compiled form). A law is chosen by its code in
``custom_model.water.WATER_LAWS`` (``NONE``, ``POINTS``, ``VOLUME``), so that one compiled
right-hand side serves every law: the points law acts on the skin points of the rings, the
volume law (force and moment per hull slice) runs in :mod:`custom_model.compiled.hull` on the
hull slices of the same :class:`custom_model.compiled.kinematics.Work` (the entries after the
rings); :func:`generalised_force` and :func:`stiffness_terms` are the dispatch.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..water.registry import WATER_LAWS
from .hull import Hull, HullWork, hull_generalised, hull_state, hull_stiffness
from .kinematics import OK, Geometry, Work, cross3
from .points_law import points_force, points_gains

NONE = WATER_LAWS["none"].code
POINTS = WATER_LAWS["points"].code
VOLUME = WATER_LAWS["volume"].code


class Water(NamedTuple):
    """A water law's coefficients and the skin grid around each ring.

    law: ``NONE``, ``POINTS`` or ``VOLUME``; drag_gain 1/2 C_D rho A [kg/m]; support_stiffness
    k_w [N/m]; support_damping c_w [N s/m]; surface_z [m]; rcos, rsin: (n_sigma,) r cos sigma,
    r sin sigma [m]; first_ring: index of the first ring slice in the kinematics' slices;
    hull: the hull slices of the "volume" law (none for the point laws).
    """

    law: int
    drag_gain: float
    support_stiffness: float
    support_damping: float
    surface_z: float
    rcos: np.ndarray
    rsin: np.ndarray
    first_ring: int
    hull: Hull


class Skin(NamedTuple):
    """Preallocated skin-point arrays (P = n_rings * n_sigma points, ring-major)."""

    x: np.ndarray  # (P, 3)
    v: np.ndarray  # (P, 3)
    force: np.ndarray  # (P, 3)
    submerged: np.ndarray  # (P,) bool
    offsets: np.ndarray  # (P, 3) from the ring centre
    jp: np.ndarray  # (N, 3) one point's Jacobian
    u: np.ndarray  # (N, 3)


def make_skin(n_points: int, n_dof: int) -> Skin:
    """Allocate the skin arrays of ``n_points`` points for ``n_dof`` coordinates."""
    z = np.zeros
    return Skin(
        z((n_points, 3)), z((n_points, 3)), z((n_points, 3)), z(n_points, np.bool_),
        z((n_points, 3)), z((n_dof, 3)), z((n_dof, 3)),
    )  # fmt: skip


@njit(cache=True)
def skin_state(wat: Water, ws: Work, sk: Skin, n_rings: int, with_vel: bool) -> None:
    """Skin point positions, offsets and (with_vel) velocities from the ring slices."""
    ns = wat.rcos.shape[0]
    for r in range(n_rings):
        s = wat.first_ring + r
        for k in range(ns):
            i = r * ns + k
            for c in range(3):
                d = ws.R[s, c, 0] * wat.rcos[k] + ws.R[s, c, 1] * wat.rsin[k]
                sk.offsets[i, c] = d
                sk.x[i, c] = ws.x[s, c] + d
            if with_vel:
                w0, w1, w2 = cross3(
                    ws.w[s, 0], ws.w[s, 1], ws.w[s, 2],
                    sk.offsets[i, 0], sk.offsets[i, 1], sk.offsets[i, 2],
                )  # fmt: skip
                sk.v[i, 0] = ws.v[s, 0] + w0
                sk.v[i, 1] = ws.v[s, 1] + w1
                sk.v[i, 2] = ws.v[s, 2] + w2
            else:
                sk.v[i, :] = 0.0


@njit(cache=True)
def point_force(wat: Water, x: np.ndarray, v: np.ndarray, f: np.ndarray) -> bool:
    """The law's force f (3,) on one point at x, v; returns whether it is submerged."""
    f[0] = f[1] = f[2] = 0.0
    if wat.law != POINTS or not x[2] < wat.surface_z:
        return False
    f[0], f[1], f[2] = points_force(
        wat.drag_gain, wat.support_stiffness, wat.support_damping, wat.surface_z, x[2],
        v[0], v[1], v[2],
    )  # fmt: skip
    return True


@njit(cache=True)
def skin_forces(wat: Water, sk: Skin) -> None:
    """Force on and submersion of every skin point (after :func:`skin_state`); under the slice
    law the points carry no force and are submerged below the surface (``water_state``)."""
    for i in range(sk.x.shape[0]):
        sk.submerged[i] = point_force(wat, sk.x[i], sk.v[i], sk.force[i])
        if wat.law == VOLUME:
            sk.submerged[i] = sk.x[i, 2] < wat.surface_z


@njit(cache=True)
def skin_generalised(wat: Water, geo: Geometry, ws: Work, n_rings: int, h: np.ndarray) -> None:
    """h += sum_jk J_jk^T S_jk of a point law, reduced per ring to a force and a moment about
    its centre. Fused: each point's offset, height, velocity and force are formed on the fly
    (as :func:`skin_state` and :func:`point_force` do), dry points skipped after their height."""
    ns = wat.rcos.shape[0]
    for r in range(n_rings):
        s = wat.first_ring + r
        R, x, v, w = ws.R[s], ws.x[s], ws.v[s], ws.w[s]
        f0 = f1 = f2 = 0.0
        m0 = m1 = m2 = 0.0
        for k in range(ns):
            d2 = R[2, 0] * wat.rcos[k] + R[2, 1] * wat.rsin[k]
            if not x[2] + d2 < wat.surface_z:
                continue
            d0 = R[0, 0] * wat.rcos[k] + R[0, 1] * wat.rsin[k]
            d1 = R[1, 0] * wat.rcos[k] + R[1, 1] * wat.rsin[k]
            c0, c1, c2 = cross3(w[0], w[1], w[2], d0, d1, d2)
            a0, a1, a2 = points_force(
                wat.drag_gain, wat.support_stiffness, wat.support_damping, wat.surface_z,
                x[2] + d2, v[0] + c0, v[1] + c1, v[2] + c2,
            )  # fmt: skip
            f0 += a0
            f1 += a1
            f2 += a2
            c0, c1, c2 = cross3(d0, d1, d2, a0, a1, a2)
            m0 += c0
            m1 += c1
            m2 += c2
        jv, jw = ws.Jv[s], ws.Jw[s]
        for k in range(geo.kmax[s]):
            h[k] += jv[k, 0] * f0 + jv[k, 1] * f1 + jv[k, 2] * f2
            h[k] += jw[k, 0] * m0 + jw[k, 1] * m1 + jw[k, 2] * m2


@njit(cache=True, inline="always")  # into rhs and jacobian (see bdf's docstring)
def generalised_force(
    wat: Water, geo: Geometry, ws: Work, hw: HullWork, n_rings: int, h: np.ndarray,
    info: np.ndarray,
) -> int:  # fmt: skip
    """Add the water's generalised force to h (the law dispatch); returns a status code (the
    volume law's VERTICAL, info[2:4] = |t x z|, slice)."""
    if wat.law == POINTS:
        skin_generalised(wat, geo, ws, n_rings, h)
    elif wat.law == VOLUME:
        st = hull_state(wat.hull, ws, hw, info)
        if st != OK:
            return st
        hull_generalised(wat.hull, geo, ws, hw, h)
    return OK


@njit(cache=True)
def add_points_stiffness(
    wat: Water, jp: np.ndarray, x: np.ndarray, v: np.ndarray, kq: np.ndarray, cv: np.ndarray,
    N: int, u: np.ndarray,
) -> None:  # fmt: skip
    """kq += jp (dF/dx) jp^T and cv += jp (dF/dv) jp^T for one submerged point of the
    "points" law, lower triangles only: with the law's gains (``points_gains``: dF/dv =
    a I + b v v^T + c e_z e_z^T, dF/dx = k e_z e_z^T) each update is a sum of symmetric
    rank-one terms; ``stiffness_terms`` mirrors them to the upper triangles."""
    a, b, cz, kz = points_gains(
        wat.drag_gain, wat.support_stiffness, wat.support_damping, wat.surface_z, x[2],
        v[0], v[1], v[2],
    )  # fmt: skip
    for k in range(N):  # u = jp v
        u[k] = jp[k, 0] * v[0] + jp[k, 1] * v[1] + jp[k, 2] * v[2]
    for k in range(N):
        j0, j1, j2 = jp[k, 0], jp[k, 1], jp[k, 2]
        bu, zk = b * u[k], cz * j2
        for l in range(k + 1):
            cv[k, l] += (
                a * (j0 * jp[l, 0] + j1 * jp[l, 1] + j2 * jp[l, 2]) + bu * u[l] + zk * jp[l, 2]
            )
            kq[k, l] += kz * j2 * jp[l, 2]


@njit(cache=True, inline="always")  # into rhs and jacobian (see bdf's docstring)
def stiffness_terms(
    wat: Water, geo: Geometry, ws: Work, sk: Skin, hw: HullWork, n_rings: int, kq: np.ndarray,
    cv: np.ndarray, info: np.ndarray,
) -> int:  # fmt: skip
    """kq = sum J^T (dS/dx) J and cv = sum J^T (dS/dv) J over the submerged points (the
    points law) or the wet slices' terms (the volume law); returns a status code."""
    kq[:, :] = 0.0
    cv[:, :] = 0.0
    if wat.law != POINTS and wat.law != VOLUME:
        return OK
    if wat.law == VOLUME:
        st = hull_state(wat.hull, ws, hw, info)
        if st == OK:
            hull_stiffness(wat.hull, geo, ws, hw, kq, cv)
        return st
    skin_state(wat, ws, sk, n_rings, True)
    ns = wat.rcos.shape[0]
    for r in range(n_rings):
        s = wat.first_ring + r
        jv, jw = ws.Jv[s], ws.Jw[s]
        N = geo.kmax[s]
        for k in range(ns):
            i = r * ns + k
            if not sk.x[i, 2] < wat.surface_z:
                continue
            d0, d1, d2 = sk.offsets[i, 0], sk.offsets[i, 1], sk.offsets[i, 2]
            for q in range(N):
                c0, c1, c2 = cross3(jw[q, 0], jw[q, 1], jw[q, 2], d0, d1, d2)
                sk.jp[q, 0] = jv[q, 0] + c0
                sk.jp[q, 1] = jv[q, 1] + c1
                sk.jp[q, 2] = jv[q, 2] + c2
            add_points_stiffness(wat, sk.jp, sk.x[i], sk.v[i], kq, cv, N, sk.u[:, 0])
    for k in range(kq.shape[0]):  # mirror the lower triangles the symmetric updates filled
        for l in range(k):
            kq[l, k] = kq[k, l]
            cv[l, k] = cv[k, l]
    return OK
