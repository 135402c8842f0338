"""Compiled hull slices of the reference: the "volume" law (SPEC 4b) on the modal kinematics.

The numpy :class:`custom_model.hull.HullSlices` is the specification and the test oracle; these
kernels form the same samples from the hull slices of a :class:`~.kinematics.Work` (the
entries after the mass nodes and the skin rings), call the one compiled law of
:mod:`custom_model.compiled.volume_law` and map its result back:

- c = x + e y_s, v_c = v + omega x (e y_s), t = z_s, ds = weight L_j (L_j = ``Work.mod_f[0]``);
- h += sum_s Jv^T F + Jw^T (e y_s x F + M)   (= Jc^T F + Jw^T M, Jc = Jv + Jw x e y_s);
- kq += sum_wet Jc^T (dF/dc Jc + dF/dt T) + Jw^T (dM/dc Jc + dM/dt T) + the ds term,
  cv += sum_wet Jc^T dF/dv Jc + Jw^T dM/domega Jw, with T_k = Jw_k x t (``HullSlices``).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .kinematics import OK, Geometry, Work, cross3
from .volume_law import VERTICAL, LawCoeffs, slice_derivatives, slice_law


class Hull(NamedTuple):
    """The hull slices of one robot: the law's coefficients, the hull offset e [m], the index
    of the first hull slice in the kinematics' entries, and per slice (S,) its weight (ds =
    weight L_j) and module j. S = 0 for the point laws."""

    law: LawCoeffs
    offset: float
    first: int
    weight: np.ndarray
    module: np.ndarray


class HullWork(NamedTuple):
    """Preallocated arrays of the slices (S of them) and one slice's scratch (N coordinates)."""

    c: np.ndarray  # (S, 3) hull centres
    v: np.ndarray  # (S, 3) their velocities
    t: np.ndarray  # (S, 3) tangents
    omega: np.ndarray  # (S, 3) angular velocities
    ds: np.ndarray  # (S,) lengths
    force: np.ndarray  # (S, 3) at c
    moment: np.ndarray  # (S, 3)
    area: np.ndarray  # (S,) submerged area
    sec: np.ndarray  # (10,) section
    e: np.ndarray  # (3, 3) frame
    de: np.ndarray  # (3, 3, 3) frame rates
    der: np.ndarray  # (6, 3, 3) the law's derivatives
    jc: np.ndarray  # (N, 3) hull-centre Jacobian
    tn: np.ndarray  # (N, 3) tangent turn Jw_k x t
    u: np.ndarray  # (N, 3)
    w: np.ndarray  # (N, 3)


def make_hull_work(n_slices: int, n_dof: int) -> HullWork:
    """Allocate a :class:`HullWork` of ``n_slices`` slices for ``n_dof`` coordinates."""
    z = np.zeros
    S, N = n_slices, n_dof
    return HullWork(
        z((S, 3)), z((S, 3)), z((S, 3)), z((S, 3)), z(S), z((S, 3)), z((S, 3)), z(S), z(10),
        z((3, 3)), z((3, 3, 3)), z((6, 3, 3)), z((N, 3)), z((N, 3)), z((N, 3)), z((N, 3)),
    )  # fmt: skip


@njit(cache=True)
def hull_state(hull: Hull, ws: Work, hw: HullWork, info: np.ndarray) -> int:
    """Samples and the law's force, moment and area of every slice (after ``evaluate`` with
    velocities); VERTICAL (info[2:4] = |t x z|, slice) if a slice stands vertically."""
    e = hull.offset
    R, w = ws.R, ws.w
    for i in range(hw.ds.shape[0]):
        s = hull.first + i
        o0, o1, o2 = e * R[s, 0, 1], e * R[s, 1, 1], e * R[s, 2, 1]
        a0, a1, a2 = cross3(w[s, 0], w[s, 1], w[s, 2], o0, o1, o2)
        hw.c[i, 0], hw.c[i, 1], hw.c[i, 2] = ws.x[s, 0] + o0, ws.x[s, 1] + o1, ws.x[s, 2] + o2
        hw.v[i, 0], hw.v[i, 1], hw.v[i, 2] = ws.v[s, 0] + a0, ws.v[s, 1] + a1, ws.v[s, 2] + a2
        for c in range(3):
            hw.t[i, c] = R[s, c, 2]
            hw.omega[i, c] = w[s, c]
        hw.ds[i] = hull.weight[i] * ws.mod_f[0, hull.module[i]]
        area = slice_law(hull.law, hw.c, hw.v, hw.t, hw.omega, hw.ds[i], hw.force, hw.moment, i)
        if area < 0.0:
            info[2], info[3] = -1.0 - area, i
            return VERTICAL
        hw.area[i] = area
    return OK


@njit(cache=True)
def hull_generalised(hull: Hull, geo: Geometry, ws: Work, hw: HullWork, h: np.ndarray) -> None:
    """h += sum_s Jv^T F + Jw^T (e y_s x F + M) (after :func:`hull_state`)."""
    e = hull.offset
    for i in range(hw.ds.shape[0]):
        if hw.area[i] <= 0.0:
            continue  # dry: no force, no moment
        s = hull.first + i
        R, f, mo = ws.R[s], hw.force[i], hw.moment[i]
        m0, m1, m2 = cross3(e * R[0, 1], e * R[1, 1], e * R[2, 1], f[0], f[1], f[2])
        m0, m1, m2 = m0 + mo[0], m1 + mo[1], m2 + mo[2]
        jv, jw = ws.Jv[s], ws.Jw[s]
        for k in range(geo.kmax[s]):
            h[k] += jv[k, 0] * f[0] + jv[k, 1] * f[1] + jv[k, 2] * f[2]
            h[k] += jw[k, 0] * m0 + jw[k, 1] * m1 + jw[k, 2] * m2


@njit(cache=True)
def _apply(a: np.ndarray, x: np.ndarray, out: np.ndarray, row: int, acc: bool) -> None:
    """out[row] (+)= a (3, 3) x (3,)."""
    for c in range(3):
        val = a[c, 0] * x[0] + a[c, 1] * x[1] + a[c, 2] * x[2]
        out[row, c] = out[row, c] + val if acc else val


@njit(cache=True)
def _add_sandwich(
    p: np.ndarray, q: np.ndarray, u: np.ndarray, w: np.ndarray, out: np.ndarray, n: int
) -> None:
    """out[k, l] += p_k . u_l + q_k . w_l for k, l < n."""
    for k in range(n):
        p0, p1, p2, q0, q1, q2 = p[k, 0], p[k, 1], p[k, 2], q[k, 0], q[k, 1], q[k, 2]
        for l in range(n):
            out[k, l] += (
                p0 * u[l, 0] + p1 * u[l, 1] + p2 * u[l, 2]
                + q0 * w[l, 0] + q1 * w[l, 1] + q2 * w[l, 2]
            )  # fmt: skip


@njit(cache=True)
def hull_stiffness(
    hull: Hull, geo: Geometry, ws: Work, hw: HullWork, kq: np.ndarray, cv: np.ndarray
) -> None:
    """kq, cv += the wet slices' Newton-matrix terms (``HullSlices.stiffness_damping``), after
    :func:`hull_state`."""
    e = hull.offset
    der, jc, tn, u, w = hw.der, hw.jc, hw.tn, hw.u, hw.w
    for i in range(hw.ds.shape[0]):
        if hw.area[i] <= 0.0:
            continue
        s = hull.first + i
        R, t = ws.R[s], hw.t[i]
        slice_derivatives(
            hull.law, hw.c[i], hw.v[i], t, hw.omega[i], hw.ds[i], der, hw.sec, hw.e, hw.de
        )
        o0, o1, o2 = e * R[0, 1], e * R[1, 1], e * R[2, 1]
        jv, jw = ws.Jv[s], ws.Jw[s]
        n = geo.kmax[s]
        for k in range(n):
            a0, a1, a2 = cross3(jw[k, 0], jw[k, 1], jw[k, 2], o0, o1, o2)
            jc[k, 0], jc[k, 1], jc[k, 2] = jv[k, 0] + a0, jv[k, 1] + a1, jv[k, 2] + a2
            tn[k, 0], tn[k, 1], tn[k, 2] = cross3(jw[k, 0], jw[k, 1], jw[k, 2], t[0], t[1], t[2])
        for l in range(n):  # u_l = dF/dc Jc_l + dF/dt T_l, w_l = dM/dc Jc_l + dM/dt T_l
            _apply(der[0], jc[l], u, l, False)
            _apply(der[2], tn[l], u, l, True)
            _apply(der[3], jc[l], w, l, False)
            _apply(der[4], tn[l], w, l, True)
        _add_sandwich(jc, jw, u, w, kq, n)
        for l in range(n):  # u_l = dF/dv Jc_l, w_l = dM/domega Jw_l
            _apply(der[1], jc[l], u, l, False)
            _apply(der[5], jw[l], w, l, False)
        _add_sandwich(jc, jw, u, w, cv, n)
        # ds = weight (L0 + (l1 + l2) / 2): d(gen_s)/dl_jk = gen_s weight / (2 ds), module j.
        f, mo = hw.force[i], hw.moment[i]
        half = 0.5 * hull.weight[i] / hw.ds[i]
        col = 6 + 2 * hull.module[i]
        for k in range(n):
            g = jc[k, 0] * f[0] + jc[k, 1] * f[1] + jc[k, 2] * f[2]
            g += jw[k, 0] * mo[0] + jw[k, 1] * mo[1] + jw[k, 2] * mo[2]
            kq[k, col] += g * half
            kq[k, col + 1] += g * half
