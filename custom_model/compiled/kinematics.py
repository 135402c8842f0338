"""Compiled slice kinematics: :mod:`custom_model.kinematics` in scalar loops for numba.

The numpy :class:`custom_model.kinematics.SnakeKinematics` is the readable specification and the
test oracle; this module computes the same quantities (positions, orientations, Jacobians,
velocities and the bias accelerations J' Q') with the same formulas, entry by entry, into
preallocated arrays of a :class:`Work` so that a right-hand side allocates nothing.

Entries are the S slices followed by the n module tips (local xi = 1), as in the numpy code.
Complex numbers x + i z are points and vectors of the base's x-z plane; ``world`` maps them into
the world with the base rotation R_b (Re Z along R_b's first column, Im Z along its third).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..kinematics import EULER_LIMIT, MAX_BEND

# Status codes shared with the integrator (0: fine). The Python side turns them into messages.
OK = 0
EULER = 1  # |cos beta| < EULER_LIMIT in a right-hand side
BEND = 2  # |phi_j| > MAX_BEND
LENGTH = 3  # a module of non-positive length


class Geometry(NamedTuple):
    """What the kinematics of one robot at fixed slices needs (built by ``model.build``).

    module, local: (S + n,) module index and local xi of every entry (slices, then tips);
    dtheta: (S, 2n) d Theta_s / d l (constant); ceven, codd: (3, m) the non-zero parts of
    the series coefficients of E, E', E'' at theta^(2k) and theta^(2k+1) (see
    :func:`split_coefficients`); kmax: (S,) number of coordinates a slice depends on (those of
    its own module and the modules below it, 8 + 2 m; the rest of its Jacobian rows are zero);
    rest_length L0 [m], radius r [m], inv2r = 1 / (2 r) [1/m]; n_bias: the leading slices
    whose bias accelerations the dynamics reads (the mass nodes); idle_start, idle_stop: the
    slices the dynamics never reads (the skin rings where no water law samples them; an empty
    range otherwise), left out of its evaluations (``every=False``).
    """

    n_modules: int
    n_slices: int
    module: np.ndarray
    local: np.ndarray
    dtheta: np.ndarray
    ceven: np.ndarray
    codd: np.ndarray
    kmax: np.ndarray
    rest_length: float
    radius: float
    inv2r: float
    n_bias: int
    idle_start: int
    idle_stop: int


class Work(NamedTuple):
    """Preallocated arrays of one model: slice states and the plane-chain temporaries."""

    x: np.ndarray  # (S, 3)
    R: np.ndarray  # (S, 3, 3)
    Jv: np.ndarray  # (S, N, 3)
    Jw: np.ndarray  # (S, N, 3)
    v: np.ndarray  # (S, 3)
    w: np.ndarray  # (S, 3)
    a: np.ndarray  # (S, 3)
    al: np.ndarray  # (S, 3)
    rb: np.ndarray  # (3, 3) base rotation
    axes: np.ndarray  # (3, 3) rows: the Euler rate axes
    mod_f: np.ndarray  # (4, n) length, phi, length rate, phi rate
    ent: np.ndarray  # (8, S + n) complex: pos, dp1, dp2, turn, ide, i E'', dp/dL, dp/dphi
    chain: np.ndarray  # (3, n + 1) complex: frame, origin, acc_base
    X: np.ndarray  # (2, S) complex: slice position and frame e^{i Theta}
    dX: np.ndarray  # (S, 2n) complex
    acc: np.ndarray  # (S + n,) complex
    frame_rate: np.ndarray  # (n,)
    tmp3: np.ndarray  # (N, 3) scratch
    tip_dp: np.ndarray  # (2, n) complex: frame_j dp/dl_jk at module j's tip
    series: np.ndarray  # (7, S + n) the modal series' sums (:func:`series`)


def make_work(n_modules: int, n_slices: int) -> Work:
    """Allocate a :class:`Work` for ``n_slices`` slices of an ``n_modules`` robot."""
    n, S = n_modules, n_slices
    N = 6 + 2 * n
    f = np.zeros
    return Work(
        f((S, 3)), f((S, 3, 3)), f((S, N, 3)), f((S, N, 3)), f((S, 3)), f((S, 3)), f((S, 3)),
        f((S, 3)), f((3, 3)), f((3, 3)), f((4, n)), f((8, S + n), np.complex128),
        f((3, n + 1), np.complex128), f((2, S), np.complex128), f((S, 2 * n), np.complex128),
        f(S + n, np.complex128), f(n), f((N, 3)), f((2, n), np.complex128), f((7, S + n)),
    )  # fmt: skip


@njit(cache=True)
def pose_status(q: np.ndarray, geo: Geometry, info: np.ndarray) -> int:
    """The checks of ``kinematics.check_pose``, as a status code; info[2:4] = value, module."""
    beta = q[4]
    if abs(math.cos(beta)) < EULER_LIMIT:
        info[2] = beta
        return EULER
    for j in range(geo.n_modules):
        l1, l2 = q[6 + 2 * j], q[7 + 2 * j]
        phi = (l1 - l2) / (2.0 * geo.radius)
        if abs(phi) > MAX_BEND:
            info[2], info[3] = phi, j
            return BEND
        if geo.rest_length + 0.5 * (l1 + l2) <= 0.0:
            info[2], info[3] = geo.rest_length + 0.5 * (l1 + l2), j
            return LENGTH
    return OK


def split_coefficients(coeffs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Real (3, m) coefficients of the even and odd powers of theta in E, E', E''.

    ``coeffs`` (terms, 3) are ``kinematics.series_coefficients``: i^k / (k + 1)! and their
    derivatives, so each is real or imaginary by the parity of its power. E and E'' are real in
    the even powers and imaginary in the odd ones, E' the other way round: keeping only the
    non-zero parts halves the work of :func:`series`, which sums the same terms.
    """
    terms = coeffs.shape[0]
    m = (terms + 1) // 2
    even, odd = np.zeros((3, m)), np.zeros((3, m))
    for c in range(3):
        a, b = (
            (coeffs[:, c].real, coeffs[:, c].imag)
            if c != 1
            else (coeffs[:, c].imag, coeffs[:, c].real)
        )
        if np.any(a[1::2] != 0.0) or np.any(b[0::2] != 0.0):
            raise ValueError("series coefficients without the parity structure of i^k")
        even[c, : a[0::2].size] = a[0::2]  # real part (imaginary for E')
        odd[c, : b[1::2].size] = b[1::2]  # imaginary part (real for E')
    return even, odd


@njit(cache=True)
def series(geo: Geometry, mod_f: np.ndarray, out: np.ndarray) -> None:
    """The sums of the truncated series of E, E', E'' (``kinematics.modal_series``) at every
    entry's theta = xi phi, by Horner in theta^2, into ``out`` (7, S + n): rows 0-2 the even
    powers' (Re E, Im E', Re E''), rows 3-5 the odd powers' over theta (Im E, Re E', Im E''),
    row 6 theta^2.

    Each sum runs over the terms outside and the entries inside, so that the entries'
    independent Horner chains run side by side (the inner loop vectorises) instead of one
    after the other; each entry sums the same terms in the same order as a scalar Horner.
    """
    ceven, codd = geo.ceven, geo.codd
    u = out[6]
    for e in range(out.shape[1]):
        th = geo.local[e] * mod_f[1, geo.module[e]]
        u[e] = th * th
    out[:6, :] = 0.0
    for r in range(6):
        acc = out[r]
        coeffs = ceven[r] if r < 3 else codd[r - 3]
        for k in range(coeffs.shape[0] - 1, -1, -1):
            c = coeffs[k]
            for e in range(acc.shape[0]):
                acc[e] = acc[e] * u[e] + c


@njit(cache=True)
def plane_chain(q: np.ndarray, geo: Geometry, ws: Work, every: bool) -> None:
    """Module shape functions of every entry (``every=False``: but the idle slices) and the
    chain of module frames in the base plane."""
    n, S, inv2r = geo.n_modules, geo.n_slices, geo.inv2r
    mf, ent, chain = ws.mod_f, ws.ent, ws.chain
    for j in range(n):
        l1, l2 = q[6 + 2 * j], q[7 + 2 * j]
        mf[0, j] = geo.rest_length + 0.5 * (l1 + l2)
        mf[1, j] = (l1 - l2) * inv2r
    sr = ws.series
    series(geo, mf, sr)
    for e in range(S + n):
        if not every and geo.idle_start <= e < geo.idle_stop:
            continue
        m, xi = geo.module[e], geo.local[e]
        th = xi * mf[1, m]
        e0 = complex(sr[0, e], th * sr[3, e])
        e1 = complex(th * sr[4, e], sr[1, e])
        e2 = complex(sr[2, e], th * sr[5, e])
        ie, ide = 1j * e0, 1j * e1
        lx = mf[0, m] * xi
        dp_dl = xi * ie
        dp_dphi = lx * xi * ide
        ent[0, e] = lx * ie
        ent[1, e] = 0.5 * dp_dl + inv2r * dp_dphi
        ent[2, e] = 0.5 * dp_dl - inv2r * dp_dphi
        ent[3, e] = 1.0 + th * ie
        ent[4, e] = ide
        ent[5, e] = 1j * e2
        ent[6, e] = dp_dl
        ent[7, e] = dp_dphi
    chain[0, 0] = 1.0
    chain[1, 0] = 0.0
    for j in range(n):
        if j > 0:
            chain[0, j] = chain[0, j - 1] * ent[3, S + j - 1]
        chain[1, j + 1] = chain[1, j] + chain[0, j] * ent[0, S + j]
        # A module's tip moves by its rotated shape derivative (the same for every slice beyond).
        ws.tip_dp[0, j] = chain[0, j] * ent[1, S + j]
        ws.tip_dp[1, j] = chain[0, j] * ent[2, S + j]
    for s in range(S):
        if not every and geo.idle_start <= s < geo.idle_stop:
            continue
        m = geo.module[s]
        fs = chain[0, m]
        xs = chain[1, m] + fs * ent[0, s]
        ws.X[0, s] = xs
        ws.X[1, s] = fs * ent[3, s]
        # d X / d l_jk: modules below (j < m): their tip moves and everything beyond it turns
        # about it, i dphi_k (X - origin_{j+1}); own module: the rotated shape derivative.
        for j in range(m):
            d = xs - chain[1, j + 1]
            turn = complex(-d.imag * inv2r, d.real * inv2r)  # i d / (2 r)
            ws.dX[s, 2 * j] = ws.tip_dp[0, j] + turn
            ws.dX[s, 2 * j + 1] = ws.tip_dp[1, j] - turn
        ws.dX[s, 2 * m] = fs * ent[1, s]
        ws.dX[s, 2 * m + 1] = fs * ent[2, s]
        for c in range(2 * m + 2, 2 * n):
            ws.dX[s, c] = 0.0


@njit(cache=True)
def base_frame(q: np.ndarray, ws: Work) -> None:
    """R_b = Rz(alpha) Ry(beta) Rx(gamma) R0 and the Euler rate axes (``euler_rotation``)."""
    ca, sa = math.cos(q[3]), math.sin(q[3])
    cb, sb = math.cos(q[4]), math.sin(q[4])
    cg, sg = math.cos(q[5]), math.sin(q[5])
    rb = ws.rb
    # Rz Ry Rx, then R0 permutes the columns: R_b[:, 0] = (RzRyRx)[:, 1], [:, 1] = [:, 2],
    # [:, 2] = [:, 0].
    rb[0, 2], rb[0, 0], rb[0, 1] = ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg
    rb[1, 2], rb[1, 0], rb[1, 1] = sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg
    rb[2, 2], rb[2, 0], rb[2, 1] = -sb, cb * sg, cb * cg
    ax = ws.axes
    ax[0, 0], ax[0, 1], ax[0, 2] = 0.0, 0.0, 1.0
    ax[1, 0], ax[1, 1], ax[1, 2] = -sa, ca, 0.0
    ax[2, 0], ax[2, 1], ax[2, 2] = ca * cb, sa * cb, -sb


@njit(cache=True)
def world(z: complex, rb: np.ndarray, c: int) -> float:
    """Component c of the world vector of the plane vector z."""
    return z.real * rb[c, 0] + z.imag * rb[c, 2]


@njit(cache=True)
def slice_positions(q: np.ndarray, geo: Geometry, ws: Work, with_jac: bool, every: bool) -> None:
    """x, R (and with_jac: Jv, Jw) of every slice (``every=False``: but the idle ones; after
    :func:`plane_chain`, :func:`base_frame`).

    Jacobian rows from ``geo.kmax[s]`` on are zero and left unwritten: nothing reads them.
    """
    rb, ax = ws.rb, ws.axes
    for s in range(geo.n_slices):
        if not every and geo.idle_start <= s < geo.idle_stop:
            continue
        xs, eth = ws.X[0, s], ws.X[1, s]
        r0, r1, r2 = world(xs, rb, 0), world(xs, rb, 1), world(xs, rb, 2)
        ws.x[s, 0], ws.x[s, 1], ws.x[s, 2] = q[0] + r0, q[1] + r1, q[2] + r2
        for c in range(3):
            ws.R[s, c, 0] = world(eth, rb, c)
            ws.R[s, c, 1] = rb[c, 1]
            ws.R[s, c, 2] = world(1j * eth, rb, c)
        if not with_jac:
            continue
        jv, jw = ws.Jv[s], ws.Jw[s]
        jv[:6, :] = 0.0
        jw[:6, :] = 0.0
        for k in range(3):
            jv[k, k] = 1.0
            a0, a1, a2 = ax[k, 0], ax[k, 1], ax[k, 2]
            jv[3 + k, 0] = a1 * r2 - a2 * r1  # a_k x r
            jv[3 + k, 1] = a2 * r0 - a0 * r2
            jv[3 + k, 2] = a0 * r1 - a1 * r0
            jw[3 + k, 0], jw[3 + k, 1], jw[3 + k, 2] = a0, a1, a2
        for c in range(geo.kmax[s] - 6):
            z = ws.dX[s, c]
            dt = geo.dtheta[s, c]
            for d in range(3):
                jv[6 + c, d] = world(z, rb, d)
                jw[6 + c, d] = -dt * rb[d, 1]


@njit(cache=True)
def cross3(
    a0: float, a1: float, a2: float, b0: float, b1: float, b2: float
) -> tuple[float, float, float]:
    """a x b of two 3-vectors given by components."""
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True)
def base_rates(
    qd: np.ndarray, ws: Work
) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """World angular velocity of the base and its bias derivative (Q'' = 0)."""
    ax = ws.axes
    ad, bd, gd = qd[3], qd[4], qd[5]
    wb = (
        ad * ax[0, 0] + bd * ax[1, 0] + gd * ax[2, 0],
        ad * ax[0, 1] + bd * ax[1, 1] + gd * ax[2, 1],
        ad * ax[0, 2] + bd * ax[1, 2] + gd * ax[2, 2],
    )
    # alb = bd (ad ez x a4) + gd ((ad ez + bd a4) x a5), as in the numpy code.
    u0, u1, u2 = bd * ax[1, 0], bd * ax[1, 1], ad
    c0, c1, c2 = cross3(u0, u1, u2, ax[2, 0], ax[2, 1], ax[2, 2])
    alb = (bd * ad * -ax[1, 1] + gd * c0, bd * ad * ax[1, 0] + gd * c1, gd * c2)
    return wb, alb


@njit(cache=True)
def plane_accelerations(qd: np.ndarray, geo: Geometry, ws: Work) -> None:
    """Bias accelerations in the plane of the first ``geo.n_bias`` slices and the module tips,
    and their sums along the chain."""
    n, S, inv2r = geo.n_modules, geo.n_slices, geo.inv2r
    mf, ent, chain = ws.mod_f, ws.ent, ws.chain
    for j in range(n):
        ld1, ld2 = qd[6 + 2 * j], qd[7 + 2 * j]
        mf[2, j] = 0.5 * (ld1 + ld2)
        mf[3, j] = (ld1 - ld2) * inv2r
    ws.frame_rate[0] = 0.0
    for j in range(1, n):
        ws.frame_rate[j] = ws.frame_rate[j - 1] + mf[3, j - 1]
    for e in range(S + n):
        if geo.n_bias <= e < S:
            continue
        m, xi = geo.module[e], geo.local[e]
        lde, phide, fre = mf[2, m], mf[3, m], ws.frame_rate[m]
        lx = mf[0, m] * xi
        pdot = ent[6, e] * lde + ent[7, e] * phide
        pddot = xi * xi * phide * (2.0 * ent[4, e] * lde + lx * ent[5, e] * phide)
        ws.acc[e] = chain[0, m] * (-fre * fre * ent[0, e] + 2j * fre * pdot + pddot)
    chain[2, 0] = 0.0
    for j in range(1, n):
        chain[2, j] = chain[2, j - 1] + ws.acc[S + j - 1]


@njit(cache=True)
def slice_velocities(q: np.ndarray, qd: np.ndarray, geo: Geometry, ws: Work, every: bool) -> None:
    """v, w of every slice (``every=False``: but the idle ones) and a (= J'v Q'), al (= J'w Q')
    of the first ``geo.n_bias``, the only ones the dynamics reads (after
    :func:`slice_positions`).

    v = J_v Q' and w = J_w Q' are summed by their structure (the columns of J_v, J_w above):
    v = x_b' + w_b x r + R_b(X'), w = w_b - Theta' e_y, with X' = sum_c dX_c l_c' and
    Theta' = sum_c dTheta_c l_c'; no Jacobian is needed (the outputs use this too).
    """
    S, n2 = geo.n_slices, 2 * geo.n_modules
    plane_accelerations(qd, geo, ws)
    rb = ws.rb
    (w0, w1, w2), (b0, b1, b2) = base_rates(qd, ws)
    e0, e1, e2 = rb[0, 1], rb[1, 1], rb[2, 1]
    swe = cross3(w0, w1, w2, e0, e1, e2)
    for s in range(S):
        if not every and geo.idle_start <= s < geo.idle_stop:
            continue
        xd = 0j
        rate = 0.0
        for c in range(n2):
            xd += ws.dX[s, c] * qd[6 + c]
            rate += geo.dtheta[s, c] * qd[6 + c]
        r0, r1, r2 = ws.x[s, 0] - q[0], ws.x[s, 1] - q[1], ws.x[s, 2] - q[2]
        d0, d1, d2 = world(xd, rb, 0), world(xd, rb, 1), world(xd, rb, 2)
        t0, t1, t2 = cross3(w0, w1, w2, r0, r1, r2)
        ws.v[s, 0] = qd[0] + t0 + d0
        ws.v[s, 1] = qd[1] + t1 + d1
        ws.v[s, 2] = qd[2] + t2 + d2
        ws.w[s, 0] = w0 - rate * e0
        ws.w[s, 1] = w1 - rate * e1
        ws.w[s, 2] = w2 - rate * e2
        if s >= geo.n_bias:
            continue
        xdd = ws.chain[2, geo.module[s]] + ws.acc[s]
        c0, c1, c2 = cross3(b0, b1, b2, r0, r1, r2)
        u0, u1, u2 = cross3(w0, w1, w2, t0, t1, t2)
        k0, k1, k2 = cross3(w0, w1, w2, d0, d1, d2)
        ws.a[s, 0] = c0 + u0 + 2.0 * k0 + world(xdd, rb, 0)
        ws.a[s, 1] = c1 + u1 + 2.0 * k1 + world(xdd, rb, 1)
        ws.a[s, 2] = c2 + u2 + 2.0 * k2 + world(xdd, rb, 2)
        ws.al[s, 0] = b0 - rate * swe[0]
        ws.al[s, 1] = b1 - rate * swe[1]
        ws.al[s, 2] = b2 - rate * swe[2]


@njit(cache=True, inline="always")  # into its callers (see bdf's docstring)
def evaluate(
    q: np.ndarray, qd: np.ndarray, geo: Geometry, ws: Work, with_vel: bool, with_jac: bool,
    every: bool,
) -> None:  # fmt: skip
    """Fill ``ws`` with the world kinematics of every slice (the pose must be checked first):
    positions and orientations, with_jac: the Jacobians, with_vel: velocities and the mass
    nodes' bias accelerations; ``every=False`` (the dynamics' evaluations) leaves the idle
    slices out (``Geometry.idle_start``)."""
    plane_chain(q, geo, ws, every)
    base_frame(q, ws)
    slice_positions(q, geo, ws, with_jac, every)
    if with_vel:
        slice_velocities(q, qd, geo, ws, every)
