"""The laws inside MuJoCo's step: one compiled passive-force callback for every path.

MuJoCo calls ``mjcb_passive`` at every evaluation of the passive forces (each ``mj_step``, each
RK4 stage, ``mj_forward``), in single runs, ``mujoco.rollout`` batches and the dm_control
physics alike, on any thread and without the GIL. :func:`install` sets it to :data:`passive`, a
numba ``cfunc``; a model that carries the laws' tables (:mod:`.tables`) gets their generalised
forces added to ``qfrc_passive``, any other model nothing. The laws' formulas are the one
compiled form each (``custom_model.compiled.points_law``, ``.volume_law``, ``.ground_law``);
the samplers are :mod:`.rings` (the points law's skin rings on the chain) and :mod:`.chain` with
:mod:`.slices` (the hull slices and the ground's tube contacts on the chain, at the reference's
slice positions).

Per-link wrenches become generalised forces in one pass over the tree (as ``mj_rne`` carries
``cfrc_ext``): each as a spatial force about the c-frame origin, summed from the leaves to the
root, then ``qfrc[j] += cdof_j . cfrc[body of j]``, the same J^T f as ``mj_applyFT`` per body
in O(nbody + nv); the slices' shares of the slides are added to the slides.

MuJoCo does not differentiate callback forces, so the support damping and the ground's friction
are explicit. The kernel leaves the bound on the explicit damping rate in ``userdata[U_RATE]``;
the stepper (:mod:`softsnake_mj.stepper`) splits a step whose dt x rate exceeds
``MAX_DAMPING_STEP``, and where nothing can split (a Python-free batch) the points law's damping
is scaled to that limit. A vertical slice (the Euler singularity) leaves its status in
``userdata`` and a NaN in ``qfrc_passive``, so no path can step on silently. The kernels compile
with numpy's error model: a callback cannot raise, so a division by zero gives inf or NaN, which
the stepper reports as a divergence with its time.
"""

from __future__ import annotations

import functools

import mujoco
import numpy as np
from numba import carray, cfunc, njit, types
from numba.core.ccallback import CFunc

from custom_model.compiled.ground_law import GROUND_VERTICAL
from custom_model.compiled.volume_law import VERTICAL
from custom_model.water import WATER_LAWS
from custom_model.water.volume import VERTICAL_LIMIT

from .access import (
    D_ANCHOR,
    D_CDOF,
    D_COM,
    D_CVEL,
    D_QFRC,
    D_QPOS,
    D_QVEL,
    D_USER,
    D_WORDS,
    D_XMAT,
    D_XPOS,
    M_DOFBODY,
    M_NBODY,
    M_NJNT,
    M_NNUM,
    M_NNUMDATA,
    M_NQ,
    M_NUMADR,
    M_NUMDATA,
    M_NUMSIZE,
    M_NUSER,
    M_NV,
    M_PARENT,
    M_STEP,
    M_WORDS,
    f64,
    i32,
    i64,
)  # fmt: skip
from .access import ident as _id
from .chain import SAMPLE_ROWS, module_lengths, slide_forces
from .rings import points_forces, points_wrenches, skin_points
from .slices import (
    N_CONTACT_ROWS,
    N_SLICE_ROWS,
    contact_wrenches,
    contacts,
    hull_slices,
    hull_wrenches,
)  # fmt: skip
from .tables import (
    HEADER,
    MAGIC,
    O_BODY,
    O_PARENT_LINK,
    S_GROUND,
    S_LAW,
    S_NB,
    S_NCONTACT_SLICE,
    S_NMODULE,
    S_NSLICE,
    S_RESOLVED,
    S_ROOT_BODY,
    U_INDEX,
    U_RATE,
    U_STATUS,
    U_VALUE,
)  # fmt: skip

POINTS = WATER_LAWS["points"].code
VOLUME = WATER_LAWS["volume"].code
OK = 0
UNRESOLVED = 20  # status: the tables' ids were never resolved (softsnake_mj.model.prepare)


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


@njit(cache=True, error_model="numpy")
def _chain_ok(tab: np.ndarray, parent: np.ndarray, nbody: int) -> bool:
    """The tables' body ids are this model's chain (``tables.consistent``, every call: a
    model whose bodies another composition renumbered must be prepared first)."""
    for k in range(int(tab[S_NB])):
        b = _id(tab, O_BODY, k)
        if b < 0 or b >= nbody:
            return False
        p = _id(tab, O_PARENT_LINK, k)
        if p >= 0 and parent[b] != _id(tab, O_BODY, p):
            return False
    return True


@njit(cache=True, error_model="numpy")
def _tables(m: np.ndarray) -> np.ndarray:
    """The model's law tables (a view of its numeric data), or an empty array."""
    nnum = m[M_NNUM]
    if nnum == 0:
        return np.empty(0)
    adr = carray(i32(m[M_NUMADR]), (nnum,))
    size = carray(i32(m[M_NUMSIZE]), (nnum,))
    data = carray(f64(m[M_NUMDATA]), (m[M_NNUMDATA],))
    for i in range(nnum):
        if size[i] > HEADER and data[adr[i]] == MAGIC:
            return data[adr[i] : adr[i] + size[i]]
    return np.empty(0)


@njit(cache=True, error_model="numpy")
def evaluate(m: np.ndarray, d: np.ndarray, scale_damping: bool) -> None:
    """The laws of the model's tables at the state of d (the structs as int64 words): adds
    their generalised forces to qfrc_passive and reports in userdata (``tables.U_*``)."""
    tab = _tables(m)
    if tab.size == 0:
        return
    nv, nbody = m[M_NV], m[M_NBODY]
    qfrc = carray(f64(d[D_QFRC]), (nv,))
    if m[M_NUSER] < 4:
        qfrc[0] = np.nan
        return
    user = carray(f64(d[D_USER]), (4,))
    user[U_RATE] = 0.0
    user[U_STATUS] = OK
    parent = carray(i32(m[M_PARENT]), (nbody,))
    if tab[S_RESOLVED] != 1.0 or not _chain_ok(tab, parent, nbody):
        user[U_STATUS] = UNRESOLVED
        qfrc[0] = np.nan
        return
    law, ground = int(tab[S_LAW]), tab[S_GROUND] > 0.0
    if law != POINTS and law != VOLUME and not ground:
        return
    qpos = carray(f64(d[D_QPOS]), (m[M_NQ],))
    qvel = carray(f64(d[D_QVEL]), (nv,))
    xpos = carray(f64(d[D_XPOS]), (nbody, 3))
    xmat = carray(f64(d[D_XMAT]), (nbody, 9))
    cvel = carray(f64(d[D_CVEL]), (nbody, 6))
    com = carray(f64(d[D_COM]), (nbody, 3))[int(tab[S_ROOT_BODY])]
    xanchor = carray(f64(d[D_ANCHOR]), (m[M_NJNT], 3))
    nb = int(tab[S_NB])
    body = np.zeros((nb, 6))
    rate = 0.0
    if law == POINTS:
        step = m.view(np.float64)[M_STEP]
        rate = points_wrenches(tab, xpos, xanchor, xmat, qpos, cvel, com, step, scale_damping,
                               body)  # fmt: skip
    sliced = law == VOLUME or ground
    slide = np.zeros(nb - 1)
    if sliced:
        lengths = np.empty(int(tab[S_NMODULE]))
        module_lengths(tab, qpos, lengths)
        info = np.zeros(2)
        if law == VOLUME:
            n_s = int(tab[S_NSLICE])
            sl = np.empty((N_SLICE_ROWS, n_s, 3))
            smp = np.empty((n_s, SAMPLE_ROWS, 3))
            st = hull_slices(tab, lengths, qpos, qvel, xpos, xmat, xanchor, cvel, com, sl, smp,
                             info)  # fmt: skip
            if st != OK:
                user[U_STATUS], user[U_VALUE], user[U_INDEX] = st, info[0], info[1]
                qfrc[0] = np.nan
                return
            rate = max(rate, hull_wrenches(tab, sl, smp, body, slide))
        if ground:
            n_c = int(tab[S_NCONTACT_SLICE])
            ct = np.empty((N_CONTACT_ROWS, 2 * n_c, 3))
            smp = np.empty((n_c, SAMPLE_ROWS, 3))
            st = contacts(tab, lengths, qpos, qvel, xpos, xmat, xanchor, cvel, com, ct, smp,
                          info)  # fmt: skip
            if st != OK:
                user[U_STATUS], user[U_VALUE], user[U_INDEX] = st, info[0], info[1]
                qfrc[0] = np.nan
                return
            rate = max(rate, contact_wrenches(tab, ct, smp, body, slide))
    user[U_RATE] = rate
    dof_body = carray(i32(m[M_DOFBODY]), (nv,))
    cdof = carray(f64(d[D_CDOF]), (nv, 6))
    add_generalised(tab, body, com, parent, dof_body, cdof, qfrc, nbody)
    if sliced:
        slide_forces(tab, slide, qfrc)


def _passive(m_ptr, d_ptr):  # noqa: ANN001, ANN201 (a C callback)
    """MuJoCo's ``mjcb_passive``: the laws of a model with tables (:func:`evaluate`), the
    points law's damping scaled where a step cannot be split (the stepper splits before it
    matters)."""
    m = carray(i64(m_ptr), (M_WORDS,))
    d = carray(i64(d_ptr), (D_WORDS,))
    evaluate(m, d, True)


@functools.cache
def callback() -> CFunc:
    """The compiled :func:`_passive` (:data:`passive`), compiled or loaded from numba's disk
    cache on first use: a ``cfunc`` compiles where it is made (~20 s the first time), and
    importing this module (every process that collects or imports a path) should not."""
    return cfunc(types.void(types.voidptr, types.voidptr), cache=True, error_model="numpy")(
        _passive
    )


def __getattr__(name: str) -> object:
    """``passive``: the callback, made on first access (:func:`callback`)."""
    if name == "passive":
        return callback()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def install() -> None:
    """Make :data:`passive` MuJoCo's passive-force callback (idempotent).

    Raises:
        RuntimeError: another passive callback is installed (MuJoCo has one for the process).
    """
    current = mujoco.get_mjcb_passive()
    if current is callback().ctypes:
        return
    if current is not None:
        raise RuntimeError(
            "another mjcb_passive callback is installed; softsnake's laws run as MuJoCo's "
            "passive callback (mujoco.set_mjcb_passive(None) to remove the other)"
        )
    mujoco.set_mjcb_passive(callback().ctypes)


def installed() -> bool:
    """Whether :data:`passive` is MuJoCo's passive callback."""
    return mujoco.get_mjcb_passive() is callback().ctypes


__all__ = [
    "GROUND_VERTICAL", "OK", "POINTS", "UNRESOLVED", "VERTICAL", "VERTICAL_LIMIT", "VOLUME",
    "callback", "evaluate", "install", "installed", "points_forces", "skin_points",
]  # fmt: skip
