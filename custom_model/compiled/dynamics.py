"""Compiled equation of motion: M(Q) Q'' = h(Q, Q', t) and its approximate Jacobian.

The numpy :class:`custom_model.dynamics.SnakeDynamics` is the specification and the test
oracle; these kernels compute the same terms (SPEC 3) in loops:

    M = sum m (Jv Jv^T + Jw R I R^T Jw^T)                    (discs on the mass nodes)
    h = -C Q' - G + [0; k_p P - K l - eta l'] + sum J^T S     (Kane's form of C Q')

and the Newton matrix of the implicit solver with the same stiff parts as
``SnakeDynamics.state_jacobian`` (elasticity, damping and the water's J^T dS/dx J, J^T dS/dv J;
dM/dQ, the Coriolis and gravity derivatives dropped).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit
from numba.core import types
from numba.experimental import structref

from . import water as wlaw
from .contacts import Contacts, ContactWork, contact_generalised, contact_state, contact_stiffness
from .gaits import Pressures, pressures
from .hull import HullWork
from .kinematics import OK, Geometry, Work, cross3, evaluate, pose_status
from .linalg import cholesky, cholesky_solve
from .water import Skin, Water

NONFINITE = 4  # status: non-finite acceleration (the state diverged)
SINGULAR = 5  # status: the mass matrix is not positive definite


class Body(NamedTuple):
    """Mass model and joint constants: mass (n_mass,) [kg] per node, inertia (3,) per unit mass
    in the slice axes [m^2], gravity g [m/s^2], stiffness K [N/m], damping eta [N s/m], k_p
    [N/bar]."""

    mass: np.ndarray
    inertia: np.ndarray
    gravity: float
    stiffness: float
    damping: float
    kp: float


class Model(NamedTuple):
    """Everything the compiled right-hand side reads (immutable) ...

    The kernels that take a whole model and its buffers (``rhs``, ``jacobian``, the BDF's
    ``start``/``advance``, ``sample_outputs``) receive the heap copies of :func:`pack`,
    which read field by field like the tuples.
    """

    geo: Geometry
    body: Body
    wat: Water
    gait: Pressures
    n_rings: int
    ground: Contacts  # the ground's contact slices (none without a ground)


class Buffers(NamedTuple):
    """... and everything it writes (preallocated once per model)."""

    ws: Work
    sk: Skin
    hw: HullWork  # the "volume" law's slices (none for the point laws)
    cw: ContactWork  # the ground's contacts (none without a ground)
    M: np.ndarray  # (N, N)
    h: np.ndarray  # (N,)
    p: np.ndarray  # (2n,) pressures
    kq: np.ndarray  # (N, N)
    cv: np.ndarray  # (N, N)
    info: np.ndarray  # (4,) status, time, value, index


@structref.register
class _ModelType(types.StructRef):
    pass


@structref.register
class _BuffersType(types.StructRef):
    pass


class ModelRef(structref.StructRefProxy):
    """A :class:`Model` on the heap (numba structref): kernels take it as one pointer."""


class BuffersRef(structref.StructRefProxy):
    """A :class:`Buffers` on the heap; its arrays are the tuple's own (shared memory)."""


structref.define_constructor(ModelRef, _ModelType, list(Model._fields))
structref.define_boxing(_ModelType, ModelRef)
structref.define_constructor(BuffersRef, _BuffersType, list(Buffers._fields))
structref.define_boxing(_BuffersType, BuffersRef)


@njit(cache=True)
def pack(m: Model, b: Buffers) -> tuple[ModelRef, BuffersRef]:
    """The heap copies of ``m`` and ``b`` that the kernels take.

    numba passes a structref as one pointer, where a tuple of ~60 arrays goes leaf by leaf
    through every call: a kernel taking the two tuples costs ~1.5 s to compile even when it
    does nothing (docs/reference-speed.md, "Compile time"). The arrays are shared, not
    copied: what the kernels write into the buffers is read back from ``b``.
    """
    return (
        ModelRef(m.geo, m.body, m.wat, m.gait, m.n_rings, m.ground),
        BuffersRef(b.ws, b.sk, b.hw, b.cw, b.M, b.h, b.p, b.kq, b.cv, b.info),
    )


@njit(cache=True)
def mass_matrix(body: Body, geo: Geometry, ws: Work, M: np.ndarray) -> None:
    """M (N, N) from the mass-node slices (the first ``body.mass.size`` slices).

    The translation rows of the Jacobians are known, Jv[c] = e_c and Jw[c] = 0 for c < 3, so
    the translation block is (sum m) I and its coupling rows are sums of m Jv[k, c]; only the
    rows from 3 on take the full products.
    """
    N = M.shape[0]
    M[:, :] = 0.0
    jwb = ws.tmp3  # angular Jacobian in slice axes: jwb[k, c] = sum_d Jw[k, d] R[d, c]
    for s in range(body.mass.shape[0]):
        m = body.mass[s]
        jv, jw, R = ws.Jv[s], ws.Jw[s], ws.R[s]
        kmax = geo.kmax[s]
        for k in range(3, kmax):
            for c in range(3):
                jwb[k, c] = jw[k, 0] * R[0, c] + jw[k, 1] * R[1, c] + jw[k, 2] * R[2, c]
        mi0, mi1, mi2 = m * body.inertia[0], m * body.inertia[1], m * body.inertia[2]
        for c in range(3):
            M[c, c] += m
        for k in range(3, kmax):
            v0, v1, v2 = m * jv[k, 0], m * jv[k, 1], m * jv[k, 2]
            M[k, 0] += v0
            M[k, 1] += v1
            M[k, 2] += v2
            i0, i1, i2 = mi0 * jwb[k, 0], mi1 * jwb[k, 1], mi2 * jwb[k, 2]
            for l in range(3, k + 1):
                M[k, l] += (
                    v0 * jv[l, 0] + v1 * jv[l, 1] + v2 * jv[l, 2]
                    + i0 * jwb[l, 0] + i1 * jwb[l, 1] + i2 * jwb[l, 2]
                )  # fmt: skip
    for k in range(N):
        for l in range(k):
            M[l, k] = M[k, l]


@njit(cache=True)
def inertial_forces(body: Body, geo: Geometry, ws: Work, h: np.ndarray) -> None:
    """h = -(C Q' + G): Kane's velocity-product terms and gravity, from the mass nodes."""
    h[:] = 0.0
    I0, I1, I2 = body.inertia[0], body.inertia[1], body.inertia[2]
    for s in range(body.mass.shape[0]):
        m = body.mass[s]
        jv, jw, R = ws.Jv[s], ws.Jw[s], ws.R[s]
        # Body-frame angular velocity and bias acceleration, R^T w and R^T al.
        w0 = R[0, 0] * ws.w[s, 0] + R[1, 0] * ws.w[s, 1] + R[2, 0] * ws.w[s, 2]
        w1 = R[0, 1] * ws.w[s, 0] + R[1, 1] * ws.w[s, 1] + R[2, 1] * ws.w[s, 2]
        w2 = R[0, 2] * ws.w[s, 0] + R[1, 2] * ws.w[s, 1] + R[2, 2] * ws.w[s, 2]
        a0 = R[0, 0] * ws.al[s, 0] + R[1, 0] * ws.al[s, 1] + R[2, 0] * ws.al[s, 2]
        a1 = R[0, 1] * ws.al[s, 0] + R[1, 1] * ws.al[s, 1] + R[2, 1] * ws.al[s, 2]
        a2 = R[0, 2] * ws.al[s, 0] + R[1, 2] * ws.al[s, 1] + R[2, 2] * ws.al[s, 2]
        c0, c1, c2 = cross3(w0, w1, w2, I0 * w0, I1 * w1, I2 * w2)
        r0, r1, r2 = m * (I0 * a0 + c0), m * (I1 * a1 + c1), m * (I2 * a2 + c2)
        t0, t1 = m * ws.a[s, 0], m * ws.a[s, 1]
        t2 = m * ws.a[s, 2] + m * body.gravity
        for k in range(geo.kmax[s]):
            b0 = jw[k, 0] * R[0, 0] + jw[k, 1] * R[1, 0] + jw[k, 2] * R[2, 0]
            b1 = jw[k, 0] * R[0, 1] + jw[k, 1] * R[1, 1] + jw[k, 2] * R[2, 1]
            b2 = jw[k, 0] * R[0, 2] + jw[k, 1] * R[1, 2] + jw[k, 2] * R[2, 2]
            h[k] -= jv[k, 0] * t0 + jv[k, 1] * t1 + jv[k, 2] * t2 + b0 * r0 + b1 * r1 + b2 * r2


@njit(cache=True, inline="always")  # into rhs, its only caller: one compilation less
def terms(model: Model, buf: Buffers, t: float, q: np.ndarray, qd: np.ndarray) -> int:
    """Fill buf.M and buf.h (M Q'' = h) at one state; returns a status code."""
    st = pose_status(q, model.geo, buf.info)
    if st != OK:
        return st
    ws = buf.ws
    evaluate(q, qd, model.geo, ws, True, True, False)
    mass_matrix(model.body, model.geo, ws, buf.M)
    h = buf.h
    inertial_forces(model.body, model.geo, ws, h)
    pressures(model.gait, t, buf.p)
    b = model.body
    for c in range(buf.p.shape[0]):
        h[6 + c] += b.kp * buf.p[c] - b.stiffness * q[6 + c] - b.damping * qd[6 + c]
    st = wlaw.generalised_force(model.wat, model.geo, ws, buf.hw, model.n_rings, h, buf.info)
    if st != OK or model.ground.weight.shape[0] == 0:
        return st
    st = contact_state(model.ground, ws, buf.cw, buf.info)
    if st == OK:
        contact_generalised(model.ground, model.geo, ws, buf.cw, h)
    return st


@njit(cache=True)
def rhs(model: Model, buf: Buffers, t: float, y: np.ndarray, out: np.ndarray) -> int:
    """out = y' = [Q', Q''] of the first-order system; returns a status code."""
    N = buf.h.shape[0]
    q, qd = y[:N], y[N:]
    st = terms(model, buf, t, q, qd)
    if st != OK:
        return st
    if not cholesky(buf.M):
        return SINGULAR
    cholesky_solve(buf.M, buf.h)
    for k in range(N):
        out[k] = qd[k]
        out[N + k] = buf.h[k]
        if not np.isfinite(buf.h[k]):
            return NONFINITE
    return OK


@njit(cache=True)
def jacobian(model: Model, buf: Buffers, t: float, y: np.ndarray, out: np.ndarray) -> int:
    """out = approximate d y' / d y (2N, 2N) (``SnakeDynamics.state_jacobian``); status code."""
    N = buf.h.shape[0]
    q, qd = y[:N], y[N:]
    st = pose_status(q, model.geo, buf.info)
    if st != OK:
        return st
    ws = buf.ws
    evaluate(q, qd, model.geo, ws, True, True, False)
    mass_matrix(model.body, model.geo, ws, buf.M)
    kq, cv = buf.kq, buf.cv
    st = wlaw.stiffness_terms(
        model.wat, model.geo, ws, buf.sk, buf.hw, model.n_rings, kq, cv, buf.info
    )
    if st != OK:
        return st
    if model.ground.weight.shape[0] > 0:
        st = contact_state(model.ground, ws, buf.cw, buf.info)
        if st != OK:
            return st
        contact_stiffness(model.ground, model.geo, ws, buf.cw, kq, cv)
    for k in range(6, N):
        kq[k, k] -= model.body.stiffness
        cv[k, k] -= model.body.damping
    if not cholesky(buf.M):
        return SINGULAR
    cholesky_solve(buf.M, kq)  # M^-1 K_q
    cholesky_solve(buf.M, cv)  # M^-1 C_v
    out[:, :] = 0.0
    for k in range(N):
        out[k, N + k] = 1.0
        for l in range(N):
            out[N + k, l] = kq[k, l]
            out[N + k, N + l] = cv[k, l]
    return OK
