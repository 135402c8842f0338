"""The skin rings on the chain and the points law on them (SPEC 4).

Each ring follows the chain as a quadratic Bezier between two link nodes through the hinge
anchor, its frame is link k's turned by f times the hinge angle, a point's velocity blends the
two bodies' with weights (1 - f, f), and its force is shared by the two bodies with the same
weights, so force and velocity are power-conjugate (``docs/mujoco.md``, "Skin points"). The
law is ``custom_model.compiled.points_law``'s.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from custom_model.compiled.points_law import points_force

from .access import at as _at
from .access import ident as _id
from .tables import (
    O_BODY,
    O_HINGE_JNT,
    O_HINGE_QPOS,
    O_INV_MASS,
    O_POINTS,
    O_RCOS,
    O_RING_F,
    O_RING_K,
    O_RSIN,
    S_MAX_DAMPING,
    S_NB,
    S_NRING,
    S_NSIGMA,
)


@njit(cache=True, error_model="numpy")
def ring_frame(
    tab: np.ndarray, i: int, xpos: np.ndarray, xanchor: np.ndarray, xmat: np.ndarray,
    qpos: np.ndarray, cvel: np.ndarray, out: np.ndarray,
) -> None:  # fmt: skip
    """Ring i's centre, axes and blended velocity: out (15,) = c (3), x^ (3), y^ (3) and the
    bodies' [angular, linear] velocity blended with (1 - f, f) (6)."""
    k = _id(tab, O_RING_K, i)
    f = _at(tab, O_RING_F, i)
    b0, b1 = _id(tab, O_BODY, k), _id(tab, O_BODY, k + 1)
    a = _id(tab, O_HINGE_JNT, k)
    w0, wh, w1 = (1 - f) * (1 - f), 2 * f * (1 - f), f * f
    ang = f * qpos[_id(tab, O_HINGE_QPOS, k)]
    ca, sa = math.cos(ang), math.sin(ang)
    for j in range(3):
        out[j] = w0 * xpos[b0, j] + wh * xanchor[a, j] + w1 * xpos[b1, j]
        out[3 + j] = ca * xmat[b0, 3 * j] + sa * xmat[b0, 3 * j + 2]
        out[6 + j] = xmat[b0, 3 * j + 1]
    for j in range(6):
        out[9 + j] = (1 - f) * cvel[b0, j] + f * cvel[b1, j]


@njit(cache=True, error_model="numpy")
def _point(
    tab: np.ndarray, frame: np.ndarray, s: int, com: np.ndarray, x: np.ndarray, v: np.ndarray
) -> None:
    """Skin point s of the ring of ``frame``: position x (3,) and velocity v (3,)."""
    rc, rs = _at(tab, O_RCOS, s), _at(tab, O_RSIN, s)
    for j in range(3):
        x[j] = frame[j] + rc * frame[3 + j] + rs * frame[6 + j]
    a0, a1, a2 = x[0] - com[0], x[1] - com[1], x[2] - com[2]
    vb = frame[9:15]
    v[0] = vb[3] + (vb[1] * a2 - vb[2] * a1)
    v[1] = vb[4] + (vb[2] * a0 - vb[0] * a2)
    v[2] = vb[5] + (vb[0] * a1 - vb[1] * a0)


@njit(cache=True, error_model="numpy")
def skin_points(
    tab: np.ndarray, xpos: np.ndarray, xanchor: np.ndarray, xmat: np.ndarray, qpos: np.ndarray,
    cvel: np.ndarray, com: np.ndarray, centre: np.ndarray, pts: np.ndarray, vel: np.ndarray,
) -> None:  # fmt: skip
    """Every ring's centre (R, 3) and skin point positions and velocities (R, S, 3) [m, m/s]
    (the outputs; the step computes the wet ones the same way)."""
    frame = np.empty(15)
    for i in range(int(tab[S_NRING])):
        ring_frame(tab, i, xpos, xanchor, xmat, qpos, cvel, frame)
        centre[i] = frame[:3]
        for s in range(int(tab[S_NSIGMA])):
            _point(tab, frame, s, com, pts[i, s], vel[i, s])


@njit(cache=True, error_model="numpy")
def points_forces(
    tab: np.ndarray, x: np.ndarray, v: np.ndarray, force: np.ndarray, wet: np.ndarray
) -> None:
    """The points law's force (P, 3) [N] and submersion (P,) at the points x, v (P, 3)."""
    pc = int(tab[O_POINTS])
    g, k, c, zs = tab[pc], tab[pc + 1], tab[pc + 2], tab[pc + 3]
    for i in range(x.shape[0]):
        wet[i] = x[i, 2] < zs
        if wet[i]:
            force[i, 0], force[i, 1], force[i, 2] = points_force(
                g, k, c, zs, x[i, 2], v[i, 0], v[i, 1], v[i, 2]
            )
        else:
            force[i, 0] = force[i, 1] = force[i, 2] = 0.0


@njit(cache=True, error_model="numpy")
def points_wrenches(
    tab: np.ndarray, xpos: np.ndarray, xanchor: np.ndarray, xmat: np.ndarray,
    qpos: np.ndarray, cvel: np.ndarray, com: np.ndarray, timestep: float, scale_damping: bool,
    body: np.ndarray,
) -> float:  # fmt: skip
    """The points law on the wet skin points, shared by their two bodies: body (nb, 6) =
    force and moment about the world origin per link. Returns the support's damping rate
    max_b c_w n_b / m_b [1/s] (n_b the blend weights of the wet points link b carries); with
    ``scale_damping`` and dt x rate > MAX_DAMPING_STEP the damping is scaled to that limit."""
    nb, nr, ns = int(tab[S_NB]), int(tab[S_NRING]), int(tab[S_NSIGMA])
    pc = int(tab[O_POINTS])
    g, k_w, c_w, zs = tab[pc], tab[pc + 1], tab[pc + 2], tab[pc + 3]
    carried = np.zeros(nb)
    frame = np.empty(15)
    for i in range(nr):  # which points are wet (heights only)
        ring_frame(tab, i, xpos, xanchor, xmat, qpos, cvel, frame)
        k, f = _id(tab, O_RING_K, i), _at(tab, O_RING_F, i)
        for s in range(ns):
            z = frame[2] + _at(tab, O_RCOS, s) * frame[5] + _at(tab, O_RSIN, s) * frame[8]
            if z < zs:
                carried[k] += 1 - f
                carried[k + 1] += f
    rate = 0.0
    for b in range(nb):
        rate = max(rate, carried[b] * c_w * _at(tab, O_INV_MASS, b))
    body[:, :] = 0.0
    if carried.max() == 0.0:  # nothing wet
        return 0.0
    limit = tab[S_MAX_DAMPING]
    cw = c_w
    if scale_damping and rate * timestep > limit:
        cw = c_w * (limit / (rate * timestep))
    x = np.empty(3)
    v = np.empty(3)
    for i in range(nr):
        ring_frame(tab, i, xpos, xanchor, xmat, qpos, cvel, frame)
        k, f = _id(tab, O_RING_K, i), _at(tab, O_RING_F, i)
        for s in range(ns):
            z = frame[2] + _at(tab, O_RCOS, s) * frame[5] + _at(tab, O_RSIN, s) * frame[8]
            if not z < zs:
                continue
            _point(tab, frame, s, com, x, v)
            f0, f1, f2 = points_force(g, k_w, cw, zs, x[2], v[0], v[1], v[2])
            m0 = x[1] * f2 - x[2] * f1
            m1 = x[2] * f0 - x[0] * f2
            m2 = x[0] * f1 - x[1] * f0
            body[k, 0] += (1 - f) * f0
            body[k, 1] += (1 - f) * f1
            body[k, 2] += (1 - f) * f2
            body[k, 3] += (1 - f) * m0
            body[k, 4] += (1 - f) * m1
            body[k, 5] += (1 - f) * m2
            body[k + 1, 0] += f * f0
            body[k + 1, 1] += f * f1
            body[k + 1, 2] += f * f2
            body[k + 1, 3] += f * m0
            body[k + 1, 4] += f * m1
            body[k + 1, 5] += f * m2
    return rate
