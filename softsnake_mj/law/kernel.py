"""The water law inside MuJoCo's step: one compiled passive-force callback for every path.

MuJoCo calls ``mjcb_passive`` at every evaluation of the passive forces (each ``mj_step``, each
RK4 stage, ``mj_forward``), in single runs, ``mujoco.rollout`` batches and the dm_control
physics alike, on any thread and without the GIL. :func:`install` sets it to :data:`passive`, a
numba ``cfunc``; a model that carries the law's tables (:mod:`.tables`) gets the law's
generalised forces added to ``qfrc_passive``, any other model nothing. The law's formulas are
the one compiled form each (``custom_model.compiled.points_law``, ``.volume_law``); this module
samples the chain and maps the forces back:

- **skin rings** ("points"): each ring follows the chain as a quadratic Bezier between two link
  nodes through the hinge anchor, its frame is link k's turned by f times the hinge angle, a
  point's velocity blends the two bodies' with weights (1 - f, f), and its force is shared by
  the two bodies with the same weights (force and velocity power-conjugate,
  ``docs/mujoco.md``, "Skin points");
- **hull slices** ("volume"): the slice at arc fraction f of a step sits on that Bezier at the
  parameter f' that puts it at the fraction f of the arc, its velocity is the time derivative of
  that sampling map and its force and moment act through the map's transpose
  (``docs/volume.md``, "The sample velocity").

Per-body wrenches become generalised forces in one pass over the tree (as ``mj_rne`` carries
``cfrc_ext``): each as a spatial force about the c-frame origin, summed from the leaves to the
root, then ``qfrc[j] += cdof_j . cfrc[body of j]``, the same J^T f as ``mj_applyFT`` per body
in O(nbody + nv).

MuJoCo does not differentiate callback forces, so the support damping is explicit. The kernel
leaves the bound on the explicit damping rate in ``userdata[U_RATE]``; the stepper
(:mod:`softsnake_mj.stepper`) splits a step whose dt x rate exceeds ``MAX_DAMPING_STEP``, and
where nothing can split (a Python-free batch) the points law's damping is scaled to that limit.
A vertical hull slice (the Euler singularity) leaves its status in ``userdata`` and a NaN in
``qfrc_passive``, so no path can step on silently. The kernels compile with numpy's error model:
a callback cannot raise, so a division by zero gives inf or NaN, which the stepper reports as a
divergence with its time.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from numba import carray, cfunc, njit, types
from numba.core.extending import intrinsic

from custom_model.compiled.points_law import points_force
from custom_model.compiled.volume_law import VERTICAL, LawCoeffs, slice_law
from custom_model.water import WATER_LAWS  # noqa: E402, I001
from custom_model.water.volume import VERTICAL_LIMIT

from .layout import offsets
from .tables import (
    HEADER,
    MAGIC,
    O_BODY,
    O_HINGE_JNT,
    O_HINGE_QPOS,
    O_INV_MASS,
    O_POINTS,
    O_RCOS,
    O_RING_F,
    O_RING_K,
    O_ROLL_RATE,
    O_RSIN,
    O_SLICE_FRAC,
    O_SLICE_K,
    O_SLICE_MODULE,
    O_SLICE_WEIGHT,
    O_SLIDE_DOF,
    O_SLIDE_QPOS,
    O_VOLUME,
    S_LAW,
    S_MAX_DAMPING,
    S_NB,
    S_NLINK,
    S_NMODULE,
    S_NRING,
    S_NSIGMA,
    S_NSLICE,
    S_RESOLVED,
    S_ROOT_BODY,
    U_INDEX,
    U_RATE,
    U_STATUS,
    U_VALUE,
    V_FIXED,
    V_LAW,
    V_LIN,
    V_OFFSET,
    V_QUAD,
    V_REST,
    V_U0,
    V_W_SIDE,
)  # fmt: skip

POINTS = WATER_LAWS["points"].code
VOLUME = WATER_LAWS["volume"].code
OK = 0
UNRESOLVED = 20  # status: the tables' ids were never resolved (softsnake_mj.model.prepare)
NO_USERDATA = 21  # status: the model has fewer userdata than the kernel reports through
_OFF = offsets()
M_NQ, M_NV, M_NBODY, M_NJNT = _OFF["m_nq"], _OFF["m_nv"], _OFF["m_nbody"], _OFF["m_njnt"]
M_NNUM, M_NNUMDATA = _OFF["m_nnumeric"], _OFF["m_nnumericdata"]
M_NUSER, M_PARENT, M_DOFBODY = _OFF["m_nuserdata"], _OFF["m_body_parentid"], _OFF["m_dof_bodyid"]
M_NUMADR, M_NUMSIZE, M_NUMDATA = (
    _OFF["m_numeric_adr"],
    _OFF["m_numeric_size"],
    _OFF["m_numeric_data"],
)
M_STEP = _OFF["m_timestep"]
D_QPOS, D_QVEL, D_XPOS, D_XMAT = _OFF["d_qpos"], _OFF["d_qvel"], _OFF["d_xpos"], _OFF["d_xmat"]
D_ANCHOR, D_CVEL, D_CDOF, D_COM = (
    _OFF["d_xanchor"],
    _OFF["d_cvel"],
    _OFF["d_cdof"],
    _OFF["d_subtree_com"],
)
D_QFRC, D_USER = _OFF["d_qfrc_passive"], _OFF["d_userdata"]
M_WORDS = max(v for k, v in _OFF.items() if k.startswith("m_")) + 1  # the words read, at most
D_WORDS = max(v for k, v in _OFF.items() if k.startswith("d_")) + 1
# Slice results of the hull sampler, (13, S, 3): c, v, t, omega, force, moment, (ds, f', area),
# then the sampling map's terms: node, far, anchor, axis, side, dc_du.
C, V, T, OMEGA, FORCE, MOMENT, SCAL, NODE, FAR, ANCHOR, AXIS, SIDE, DCDU = range(13)
N_SLICE_ROWS = 13


# -- pointers ------------------------------------------------------------------------------------
@intrinsic
def _f64(typingctx, address):  # noqa: ANN001, ANN202 (numba intrinsic)
    """The int64 address as a float64 pointer."""
    sig = types.CPointer(types.float64)(types.int64)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


@intrinsic
def _i32(typingctx, address):  # noqa: ANN001, ANN202 (numba intrinsic)
    """The int64 address as an int32 pointer (MuJoCo's int arrays)."""
    sig = types.CPointer(types.int32)(types.int64)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


@intrinsic
def _i64(typingctx, address):  # noqa: ANN001, ANN202 (numba intrinsic)
    """A raw pointer as an int64 pointer (the structs read as words)."""
    sig = types.CPointer(types.int64)(types.voidptr)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.bitcast(args[0], context.get_value_type(signature.return_type))

    return sig, codegen


# -- table access ---------------------------------------------------------------------------------
@njit(cache=True, inline="always", error_model="numpy")
def _at(tab: np.ndarray, slot: int, j: int) -> float:
    """Entry j of the array whose offset is in header slot ``slot``."""
    return tab[int(tab[slot]) + j]


@njit(cache=True, inline="always", error_model="numpy")
def _id(tab: np.ndarray, slot: int, j: int) -> int:
    return int(tab[int(tab[slot]) + j])


# -- skin rings ("points") ------------------------------------------------------------------------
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


# -- hull slices ("volume") -----------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _volume_law(tab: np.ndarray) -> LawCoeffs:
    o = int(tab[O_VOLUME]) + V_LAW
    return LawCoeffs(tab[o], tab[o + 1], tab[o + 2], tab[o + 3], tab[o + 4], tab[o + 5],
                     tab[o + 6], tab[o + 7])  # fmt: skip


@njit(cache=True, error_model="numpy")
def module_lengths(tab: np.ndarray, qpos: np.ndarray, lengths: np.ndarray) -> None:
    """Current module lengths L_j (n,) [m], as ``reference_from_qpos`` reads them: the arc
    through each module's nodes (the sum of chord / sinc(theta / 2) over its steps), or
    L0 + the sum of its slides under the "fixed" actuation."""
    vo = int(tab[O_VOLUME])
    fixed = tab[vo + V_FIXED] > 0.0
    u0, w = tab[vo + V_U0], tab[vo + V_W_SIDE]
    n_link = int(tab[S_NLINK])
    for j in range(int(tab[S_NMODULE])):
        acc = 0.0
        for i in range(n_link):
            k = j * n_link + i
            slide = qpos[_id(tab, O_SLIDE_QPOS, k)]
            if fixed:
                acc += slide
                continue
            th = qpos[_id(tab, O_HINGE_QPOS, k)]
            u = u0 + slide
            chord = math.sqrt(u * u + w * w + 2.0 * u * w * math.cos(th))
            y = math.pi * (th * (0.5 / math.pi)) if th != 0.0 else math.pi * 1.0e-20
            acc += chord / (math.sin(y) / y)
        lengths[j] = tab[vo + V_REST] + acc if fixed else acc


@njit(cache=True, error_model="numpy")
def hull_sample(
    tab: np.ndarray, s: int, qpos: np.ndarray, qvel: np.ndarray, xpos: np.ndarray,
    xmat: np.ndarray, xanchor: np.ndarray, cvel: np.ndarray, com: np.ndarray,
    lengths: np.ndarray, sl: np.ndarray,
) -> None:  # fmt: skip
    """Slice s: c, v (the sampling map's derivative), t, omega, ds, f' and the map's terms
    into the rows of ``sl`` (13, S, 3) (module docstring)."""
    vo = int(tab[O_VOLUME])
    e, u0, w = tab[vo + V_OFFSET], tab[vo + V_U0], tab[vo + V_W_SIDE]
    k = _id(tab, O_SLICE_K, s)
    f = _at(tab, O_SLICE_FRAC, s)
    u = u0 + qpos[_id(tab, O_SLIDE_QPOS, k)]
    root_d = math.sqrt(u * u + (w - u) * f * (u + w))
    den = u + root_d
    fb = f * (u + w) / den
    dfb = f * (den - (u + w) * (1.0 + u * (1.0 - f) / root_d)) / (den * den)
    sl[SCAL, s, 1] = fb
    g = 1.0 - fb
    b0, b1, b2 = g * g, 2.0 * fb * g, fb * fb
    i0, i1 = _id(tab, O_BODY, k), _id(tab, O_BODY, k + 1)
    ang = f * qpos[_id(tab, O_HINGE_QPOS, k)]
    ca, sa = math.cos(ang), math.sin(ang)
    a = _id(tab, O_HINGE_JNT, k)
    udot = qvel[_id(tab, O_SLIDE_DOF, k)]
    for q in range(3):
        sl[NODE, s, q] = xpos[i0, q]
        sl[ANCHOR, s, q] = xanchor[a, q]
        sl[FAR, s, q] = b1 * xanchor[a, q] + b2 * xpos[i1, q]
        sl[AXIS, s, q] = xmat[i0, 3 * q + 2]
        sl[SIDE, s, q] = e * xmat[i0, 3 * q + 1]
        sl[C, s, q] = b0 * sl[NODE, s, q] + sl[FAR, s, q] + sl[SIDE, s, q]
        sl[T, s, q] = ca * xmat[i0, 3 * q + 2] - sa * xmat[i0, 3 * q]
        sl[OMEGA, s, q] = (1.0 - f) * cvel[i0, q] + f * cvel[i1, q]
        sl[DCDU, s, q] = (2.0 * g * (sl[ANCHOR, s, q] - sl[NODE, s, q])
                          + 2.0 * fb * (xpos[i1, q] - sl[ANCHOR, s, q])) * dfb  # fmt: skip
    # v = b0 v_k(node) + (b1 + b2) v_(k+1) + w_(k+1) x (far - (b1 + b2) o) + w_k x e y + dc/du u'
    b12 = b1 + b2
    o0, o1, o2 = com[0], com[1], com[2]
    p0, p1, p2 = sl[NODE, s, 0] - o0, sl[NODE, s, 1] - o1, sl[NODE, s, 2] - o2
    q0, q1, q2 = sl[FAR, s, 0] - b12 * o0, sl[FAR, s, 1] - b12 * o1, sl[FAR, s, 2] - b12 * o2
    y0, y1, y2 = sl[SIDE, s, 0], sl[SIDE, s, 1], sl[SIDE, s, 2]
    a0, a1, a2 = cvel[i0, 0], cvel[i0, 1], cvel[i0, 2]
    c0, c1, c2 = cvel[i1, 0], cvel[i1, 1], cvel[i1, 2]
    sl[V, s, 0] = (b0 * (cvel[i0, 3] + a1 * p2 - a2 * p1) + b12 * cvel[i1, 3]
                   + c1 * q2 - c2 * q1 + a1 * y2 - a2 * y1 + sl[DCDU, s, 0] * udot)  # fmt: skip
    sl[V, s, 1] = (b0 * (cvel[i0, 4] + a2 * p0 - a0 * p2) + b12 * cvel[i1, 4]
                   + c2 * q0 - c0 * q2 + a2 * y0 - a0 * y2 + sl[DCDU, s, 1] * udot)  # fmt: skip
    sl[V, s, 2] = (b0 * (cvel[i0, 5] + a0 * p1 - a1 * p0) + b12 * cvel[i1, 5]
                   + c0 * q1 - c1 * q0 + a0 * y1 - a1 * y0 + sl[DCDU, s, 2] * udot)  # fmt: skip
    sl[SCAL, s, 0] = _at(tab, O_SLICE_WEIGHT, s) * lengths[_id(tab, O_SLICE_MODULE, s)]


@njit(cache=True, error_model="numpy")
def hull_slices(
    tab: np.ndarray, qpos: np.ndarray, qvel: np.ndarray, xpos: np.ndarray, xmat: np.ndarray,
    xanchor: np.ndarray, cvel: np.ndarray, com: np.ndarray, sl: np.ndarray, info: np.ndarray,
) -> int:  # fmt: skip
    """Every slice's samples and the volume law's force, moment and area into ``sl``
    (13, S, 3); returns OK, or VERTICAL (info[0:2] = |t x z|, slice) for a vertical slice."""
    lengths = np.empty(int(tab[S_NMODULE]))
    module_lengths(tab, qpos, lengths)
    law = _volume_law(tab)
    for s in range(int(tab[S_NSLICE])):
        hull_sample(tab, s, qpos, qvel, xpos, xmat, xanchor, cvel, com, lengths, sl)
        area = slice_law(law, sl[C], sl[V], sl[T], sl[OMEGA], sl[SCAL, s, 0], sl[FORCE],
                         sl[MOMENT], s)  # fmt: skip
        if area < 0.0:
            info[0], info[1] = -1.0 - area, s
            return VERTICAL
        sl[SCAL, s, 2] = area
    return OK


@njit(cache=True, error_model="numpy")
def hull_wrenches(tab: np.ndarray, sl: np.ndarray, body: np.ndarray) -> float:
    """The slices' forces (at the hull centres) and moments through the transpose of the
    sampling map: body (nb, 6) = force and moment about the world origin per link. Returns a
    bound [1/s] on the largest explicit damping rate of a link: the drag gain of a wet slice,
    dF/dv <= 2 k_max |v| + c_v 2R ds (k_max = 1/2 rho ds max(C_n 2R, C_t 2 pi R)) at the
    largest slice speed and length, times the slices a link carries (force-weighted) over its
    mass, and likewise the roll damping c_r ds / I_roll."""
    nb = int(tab[S_NB])
    vo = int(tab[O_VOLUME])
    body[:, :] = 0.0
    carried = np.zeros(nb)
    wet = False
    vmax2 = 0.0
    ds_max = 0.0
    for s in range(int(tab[S_NSLICE])):
        area, ds, fbs = sl[SCAL, s, 2], sl[SCAL, s, 0], sl[SCAL, s, 1]
        wet = wet or area > 0.0
        v0, v1, v2 = sl[V, s, 0], sl[V, s, 1], sl[V, s, 2]
        vmax2 = max(vmax2, v0 * v0 + v1 * v1 + v2 * v2)
        ds_max = max(ds_max, ds)
        f0, f1, f2 = sl[FORCE, s, 0], sl[FORCE, s, 1], sl[FORCE, s, 2]
        gs = sl[DCDU, s, 0] * f0 + sl[DCDU, s, 1] * f1 + sl[DCDU, s, 2] * f2  # the slide's share
        g0, g1, g2 = gs * sl[AXIS, s, 0], gs * sl[AXIS, s, 1], gs * sl[AXIS, s, 2]
        an = sl[ANCHOR, s]
        h0 = an[1] * g2 - an[2] * g1
        h1 = an[2] * g0 - an[0] * g2
        h2 = an[0] * g1 - an[1] * g0
        near = (1.0 - fbs) * (1.0 - fbs)
        turn = _at(tab, O_SLICE_FRAC, s)
        k = _id(tab, O_SLICE_K, s)
        nd, sd, mo = sl[NODE, s], sl[SIDE, s], sl[MOMENT, s]
        n0, n1, n2 = near * nd[0] + sd[0], near * nd[1] + sd[1], near * nd[2] + sd[2]
        body[k, 0] += near * f0 - g0
        body[k, 1] += near * f1 - g1
        body[k, 2] += near * f2 - g2
        body[k, 3] += n1 * f2 - n2 * f1 - h0 + (1.0 - turn) * mo[0]
        body[k, 4] += n2 * f0 - n0 * f2 - h1 + (1.0 - turn) * mo[1]
        body[k, 5] += n0 * f1 - n1 * f0 - h2 + (1.0 - turn) * mo[2]
        carried[k] += near
        x0, x1, x2 = sl[FAR, s, 0], sl[FAR, s, 1], sl[FAR, s, 2]
        body[k + 1, 0] += (1.0 - near) * f0 + g0
        body[k + 1, 1] += (1.0 - near) * f1 + g1
        body[k + 1, 2] += (1.0 - near) * f2 + g2
        body[k + 1, 3] += x1 * f2 - x2 * f1 + h0 + turn * mo[0]
        body[k + 1, 4] += x2 * f0 - x0 * f2 + h1 + turn * mo[1]
        body[k + 1, 5] += x0 * f1 - x1 * f0 + h2 + turn * mo[2]
        carried[k + 1] += 1.0 - near
    if not wet:
        return 0.0
    rate = 0.0
    lin_gain = (2.0 * tab[vo + V_QUAD] * math.sqrt(vmax2) + tab[vo + V_LIN]) * ds_max
    for b in range(nb):
        rate = max(
            rate,
            lin_gain * carried[b] * _at(tab, O_INV_MASS, b),
            ds_max * carried[b] * _at(tab, O_ROLL_RATE, b),
        )
    return rate


# -- generalised forces ---------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def add_generalised(
    tab: np.ndarray, body: np.ndarray, com: np.ndarray, parent: np.ndarray,
    dof_body: np.ndarray, cdof: np.ndarray, qfrc: np.ndarray, nbody: int,
) -> None:  # fmt: skip
    """qfrc += J^T of the links' wrenches body (nb, 6: force, moment about the origin)."""
    cfrc = np.zeros((nbody, 6))
    for b in range(int(tab[S_NB])):
        i = _id(tab, O_BODY, b)
        fb0, fb1, fb2 = body[b, 0], body[b, 1], body[b, 2]
        cfrc[i, 0] = body[b, 3] - (com[1] * fb2 - com[2] * fb1)
        cfrc[i, 1] = body[b, 4] - (com[2] * fb0 - com[0] * fb2)
        cfrc[i, 2] = body[b, 5] - (com[0] * fb1 - com[1] * fb0)
        cfrc[i, 3], cfrc[i, 4], cfrc[i, 5] = fb0, fb1, fb2
    for b in range(nbody - 1, 0, -1):
        p = parent[b]
        if p > 0:
            for j in range(6):
                cfrc[p, j] += cfrc[b, j]
    for j in range(qfrc.shape[0]):
        c = cfrc[dof_body[j]]
        cd = cdof[j]
        qfrc[j] += (cd[0] * c[0] + cd[1] * c[1] + cd[2] * c[2] + cd[3] * c[3] + cd[4] * c[4]
                    + cd[5] * c[5])  # fmt: skip


# -- the callback ---------------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _tables(m: np.ndarray) -> np.ndarray:
    """The model's law tables (a view of its numeric data), or an empty array."""
    nnum = m[M_NNUM]
    if nnum == 0:
        return np.empty(0)
    adr = carray(_i32(m[M_NUMADR]), (nnum,))
    size = carray(_i32(m[M_NUMSIZE]), (nnum,))
    data = carray(_f64(m[M_NUMDATA]), (m[M_NNUMDATA],))
    for i in range(nnum):
        if size[i] > HEADER and data[adr[i]] == MAGIC:
            return data[adr[i] : adr[i] + size[i]]
    return np.empty(0)


@njit(cache=True, error_model="numpy")
def evaluate(m: np.ndarray, d: np.ndarray, scale_damping: bool) -> None:
    """The law of the model's tables at the state of d (the structs as int64 words): adds its
    generalised forces to qfrc_passive and reports in userdata (``tables.U_*``)."""
    tab = _tables(m)
    if tab.size == 0:
        return
    nv, nbody = m[M_NV], m[M_NBODY]
    qfrc = carray(_f64(d[D_QFRC]), (nv,))
    if m[M_NUSER] < 4:
        qfrc[0] = np.nan
        return
    user = carray(_f64(d[D_USER]), (4,))
    user[U_RATE] = 0.0
    user[U_STATUS] = OK
    if tab[S_RESOLVED] != 1.0:
        user[U_STATUS] = UNRESOLVED
        qfrc[0] = np.nan
        return
    qpos = carray(_f64(d[D_QPOS]), (m[M_NQ],))
    xpos = carray(_f64(d[D_XPOS]), (nbody, 3))
    xmat = carray(_f64(d[D_XMAT]), (nbody, 9))
    cvel = carray(_f64(d[D_CVEL]), (nbody, 6))
    com_all = carray(_f64(d[D_COM]), (nbody, 3))
    com = com_all[int(tab[S_ROOT_BODY])]
    nb = int(tab[S_NB])
    xanchor = carray(_f64(d[D_ANCHOR]), (m[M_NJNT], 3))
    body = np.empty((nb, 6))
    law = int(tab[S_LAW])
    rate = 0.0
    if law == POINTS:
        step = m.view(np.float64)[M_STEP]
        rate = points_wrenches(tab, xpos, xanchor, xmat, qpos, cvel, com, step, scale_damping,
                               body)  # fmt: skip
    elif law == VOLUME:
        qvel = carray(_f64(d[D_QVEL]), (nv,))
        sl = np.empty((N_SLICE_ROWS, int(tab[S_NSLICE]), 3))
        info = np.zeros(2)
        st = hull_slices(tab, qpos, qvel, xpos, xmat, xanchor, cvel, com, sl, info)
        if st != OK:
            user[U_STATUS], user[U_VALUE], user[U_INDEX] = st, info[0], info[1]
            qfrc[0] = np.nan
            return
        rate = hull_wrenches(tab, sl, body)
    else:
        return
    user[U_RATE] = rate
    parent = carray(_i32(m[M_PARENT]), (nbody,))
    dof_body = carray(_i32(m[M_DOFBODY]), (nv,))
    cdof = carray(_f64(d[D_CDOF]), (nv, 6))
    add_generalised(tab, body, com, parent, dof_body, cdof, qfrc, nbody)


@cfunc(types.void(types.voidptr, types.voidptr), cache=True, error_model="numpy")
def passive(m_ptr, d_ptr):  # noqa: ANN001, ANN201 (a C callback)
    """MuJoCo's ``mjcb_passive``: the law of a model with tables (:func:`evaluate`), the points
    law's damping scaled where a step cannot be split (the stepper splits before it matters)."""
    m = carray(_i64(m_ptr), (M_WORDS,))
    d = carray(_i64(d_ptr), (D_WORDS,))
    evaluate(m, d, True)


def install() -> None:
    """Make :data:`passive` MuJoCo's passive-force callback (idempotent).

    Raises:
        RuntimeError: another passive callback is installed (MuJoCo has one for the process).
    """
    current = mujoco.get_mjcb_passive()
    if current is passive.ctypes:
        return
    if current is not None:
        raise RuntimeError(
            "another mjcb_passive callback is installed; softsnake's water law runs as "
            "MuJoCo's passive callback (mujoco.set_mjcb_passive(None) to remove the other)"
        )
    mujoco.set_mjcb_passive(passive.ctypes)


def installed() -> bool:
    """Whether :data:`passive` is MuJoCo's passive callback."""
    return mujoco.get_mjcb_passive() is passive.ctypes


__all__ = [
    "VERTICAL_LIMIT", "evaluate", "hull_slices", "install", "installed", "passive",
    "points_forces", "skin_points",
]  # fmt: skip
