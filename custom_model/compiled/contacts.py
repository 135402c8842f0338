"""Compiled ground contacts of the reference: the ground law (SPEC 4d) on the modal kinematics.

The numpy :class:`custom_model.ground.contacts.GroundContacts` is the specification and the
test oracle; these kernels form the same samples from the contact slices of a
:class:`~.kinematics.Work` (the entries after the mass nodes, the skin rings and the hull
slices), call the one compiled law of :mod:`custom_model.compiled.ground_law` and map its result
back:

- per slice two tubes, o = x +- r x_s, o' = v + omega x (+- r x_s), t = z_s, ds = weight L_j;
- h += sum_c Jp_c^T (N e_z + F)_c, Jp = Jv + Jw x (p - x);
- kq += sum_c Jp^T dF/dp_z (Jp e_z)^T + the ds term, cv += sum_c Jp^T dF/dv Jp.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .ground_law import GROUND_VERTICAL, GroundCoeffs, contact_derivatives, contact_law
from .kinematics import OK, Geometry, Work, cross3


class Contacts(NamedTuple):
    """The ground's slices of one robot: the law's coefficients, the index of the first contact
    slice in the kinematics' entries, per slice (S,) its weight (ds = weight L_j) and module j,
    and r [m] (the tubes' distance from the neutral axis). S = 0 without a ground."""

    law: GroundCoeffs
    first: int
    weight: np.ndarray
    module: np.ndarray
    radius: float


class ContactWork(NamedTuple):
    """Preallocated arrays of the K = 2 S contacts and one contact's scratch (N coordinates)."""

    o: np.ndarray  # (K, 3) tube axis points
    v_o: np.ndarray  # (K, 3) their velocities
    ds: np.ndarray  # (K,) slice lengths
    point: np.ndarray  # (K, 3) contact points
    normal: np.ndarray  # (K,) normal forces
    friction: np.ndarray  # (K, 3)
    e: np.ndarray  # (5, 3) the law's directions, point and velocity
    fr: np.ndarray  # (3,)
    dfdpz: np.ndarray  # (3,)
    dfdv: np.ndarray  # (3, 3)
    jp: np.ndarray  # (N, 3) the contact point's Jacobian
    u: np.ndarray  # (N, 3)


def make_contact_work(n_slices: int, n_dof: int) -> ContactWork:
    """Allocate a :class:`ContactWork` of ``n_slices`` slices for ``n_dof`` coordinates."""
    z = np.zeros
    K, N = 2 * n_slices, n_dof
    return ContactWork(
        z((K, 3)), z((K, 3)), z(K), z((K, 3)), z(K), z((K, 3)), z((5, 3)), z(3), z(3),
        z((3, 3)), z((N, 3)), z((N, 3)),
    )  # fmt: skip


@njit(cache=True)
def contact_state(g: Contacts, ws: Work, cw: ContactWork, info: np.ndarray) -> int:
    """Samples and the law's forces of every contact (after ``evaluate`` with velocities);
    GROUND_VERTICAL (info[2:4] = |t_h|, slice) if a slice stands vertically."""
    R, w = ws.R, ws.w
    for i in range(g.weight.shape[0]):
        s = g.first + i
        ds = g.weight[i] * ws.mod_f[0, g.module[i]]
        t = R[s, :, 2]
        for side in range(2):
            c = 2 * i + side
            sign = 1.0 if side == 0 else -1.0
            o0, o1, o2 = (
                sign * g.radius * R[s, 0, 0],
                sign * g.radius * R[s, 1, 0],
                sign * g.radius * R[s, 2, 0],
            )
            a0, a1, a2 = cross3(w[s, 0], w[s, 1], w[s, 2], o0, o1, o2)
            cw.o[c, 0], cw.o[c, 1], cw.o[c, 2] = ws.x[s, 0] + o0, ws.x[s, 1] + o1, ws.x[s, 2] + o2
            cw.v_o[c, 0], cw.v_o[c, 1], cw.v_o[c, 2] = (
                ws.v[s, 0] + a0,
                ws.v[s, 1] + a1,
                ws.v[s, 2] + a2,
            )
            cw.ds[c] = ds
            n = contact_law(g.law, cw.o[c], cw.v_o[c], t, w[s], ds, cw.e, cw.fr)
            if n < 0.0:
                info[2], info[3] = -1.0 - n, i
                return GROUND_VERTICAL
            cw.normal[c] = n
            for k in range(3):
                cw.point[c, k] = cw.e[3, k]
                cw.friction[c, k] = cw.fr[k]
    return OK


@njit(cache=True)
def _point_jacobian(ws: Work, s: int, p: np.ndarray, jp: np.ndarray, n: int) -> None:
    """jp[k] = Jv_k + Jw_k x (p - x_s), k < n."""
    d0, d1, d2 = p[0] - ws.x[s, 0], p[1] - ws.x[s, 1], p[2] - ws.x[s, 2]
    jv, jw = ws.Jv[s], ws.Jw[s]
    for k in range(n):
        a0, a1, a2 = cross3(jw[k, 0], jw[k, 1], jw[k, 2], d0, d1, d2)
        jp[k, 0], jp[k, 1], jp[k, 2] = jv[k, 0] + a0, jv[k, 1] + a1, jv[k, 2] + a2


@njit(cache=True)
def contact_generalised(
    g: Contacts, geo: Geometry, ws: Work, cw: ContactWork, h: np.ndarray
) -> None:
    """h += sum_c Jp_c^T (N e_z + F)_c (after :func:`contact_state`)."""
    for c in range(cw.normal.shape[0]):
        if cw.normal[c] <= 0.0:
            continue  # not pressing: no force
        s = g.first + c // 2
        n = geo.kmax[s]
        _point_jacobian(ws, s, cw.point[c], cw.jp, n)
        f0, f1, f2 = cw.friction[c, 0], cw.friction[c, 1], cw.friction[c, 2] + cw.normal[c]
        for k in range(n):
            h[k] += cw.jp[k, 0] * f0 + cw.jp[k, 1] * f1 + cw.jp[k, 2] * f2


@njit(cache=True)
def contact_stiffness(
    g: Contacts, geo: Geometry, ws: Work, cw: ContactWork, kq: np.ndarray, cv: np.ndarray
) -> None:
    """kq, cv += the pressing contacts' Newton-matrix terms
    (``GroundContacts.stiffness_damping``), after :func:`contact_state`."""
    jp, u = cw.jp, cw.u
    for c in range(cw.normal.shape[0]):
        if cw.normal[c] <= 0.0:
            continue
        i = c // 2
        s = g.first + i
        n = geo.kmax[s]
        contact_derivatives(g.law, cw.o[c], cw.v_o[c], ws.R[s, :, 2], ws.w[s], cw.ds[c], cw.e,
                            cw.dfdpz, cw.dfdv)  # fmt: skip
        _point_jacobian(ws, s, cw.point[c], jp, n)
        dz = cw.dfdpz
        for k in range(n):
            a = jp[k, 0] * dz[0] + jp[k, 1] * dz[1] + jp[k, 2] * dz[2]
            for l in range(n):
                kq[k, l] += a * jp[l, 2]
        for l in range(n):  # u_l = dF/dv Jp_l
            for r in range(3):
                u[l, r] = (
                    cw.dfdv[r, 0] * jp[l, 0] + cw.dfdv[r, 1] * jp[l, 1] + cw.dfdv[r, 2] * jp[l, 2]
                )
        for k in range(n):
            j0, j1, j2 = jp[k, 0], jp[k, 1], jp[k, 2]
            for l in range(n):
                cv[k, l] += j0 * u[l, 0] + j1 * u[l, 1] + j2 * u[l, 2]
        # ds = weight (L0 + (l1 + l2) / 2): d(gen_c)/dl_jk = gen_c weight / (2 ds), module j.
        f0, f1, f2 = cw.friction[c, 0], cw.friction[c, 1], cw.friction[c, 2] + cw.normal[c]
        half = 0.5 * g.weight[i] / cw.ds[c]
        col = 6 + 2 * g.module[i]
        for k in range(n):
            gen = (jp[k, 0] * f0 + jp[k, 1] * f1 + jp[k, 2] * f2) * half
            kq[k, col] += gen
            kq[k, col + 1] += gen
