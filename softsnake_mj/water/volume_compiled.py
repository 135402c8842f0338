"""The per-step work of :class:`~softsnake_mj.water.volume.HullKernel`, compiled with numba.

``HullKernel.step_forces`` (numpy) is the specification and the test oracle
(tests/softsnake_mj/test_volume_compiled.py: equal to 1e-12); this module computes the same
thing in one compiled call per physics step, between ``mj_step1`` and ``mj_step2``:

1. the module lengths from the joints (the arc through the nodes, or L0 + the slides);
2. per slice, the samples of ``HullKernel.samples`` (the Bezier parameter f', the backbone
   point through the hinge anchor, the frame turned by f theta, the hull centre, the blended
   velocity and angular velocity, ds);
3. the law, from ``custom_model.compiled.volume.slice_law``: the one compiled form of SPEC 4b,
   which the reference's compiled path calls too;
4. the blended body wrenches about the body CoMs into ``xfrc_applied`` and the bound on the
   explicit damping rate that ``finish_points_step`` substeps on.

The kernel reads the MjData arrays as numpy views made once per MjData (the bindings make a new
view object at every attribute access, which costs more than the kernel's dispatch). numba is
imported, and the kernels compiled (or loaded from numba's on-disk cache), on the first
``compiled_step``, so importing the backend does not import numba. Without numba (or after
:func:`use_numpy`) ``compiled_step`` returns False and HullKernel keeps its numpy path.

numba checks a cached kernel against its own file only, and these call into
``custom_model.compiled``: :func:`_refresh_cache` drops their cached machine code when that
package's sources (``custom_model.compiled.cache.sources_digest``) or this file change.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from custom_model.errors import KinematicsError
from custom_model.water.base import WetSamples
from custom_model.water.volume import VERTICAL_LIMIT, VolumeForces

if TYPE_CHECKING:
    import mujoco

    from .volume import HullKernel, SliceMap

# Columns of the per-slice index table (S, 6) and value table (S, 2); the slice results are
# ``CompiledHull.slices`` (13, S, 3): c, v, t, omega, force, moment, (ds, f', area) and the
# sampling map's terms of ``HullKernel.SliceMap``: node, far, anchor, axis, side, dc_du.
K, SLIDE, HINGE, MODULE, ANCHOR, SLIDE_DOF = range(6)
FRAC, WEIGHT = range(2)
# Entries of the scalar table.
OFFSET, U0, W_SIDE, REST, QUAD, LIN, FIXED, LAW = range(8)  # LAW: the 8 LawCoeffs from here
STAMP = "volume_compiled.sha256"
HERE = Path(__file__).resolve().parent
slice_law = law_from = None  # custom_model.compiled.volume's kernels, bound by _build


def _kernel(
    ints, vals, scal, chain, bodies, links, slices, wrench, lengths, qpos, qvel, xpos, xmat,
    xanchor, cvel, subtree_com, xipos, xfrc,
):  # fmt: skip
    """One step's law (see the module docstring); returns (-1, rate [1/s]), or (s, |t x z|)
    when slice s stands vertically (nothing written to xfrc then). ``links`` (nb + 1,): the
    links' body ids, then the root body's (whose subtree CoM is the c-frame origin)."""
    n_mod, n_link = chain.shape[0], chain.shape[1] // 2
    fixed = scal[FIXED] > 0.0
    u0, w = scal[U0], scal[W_SIDE]
    for j in range(n_mod):
        acc = 0.0
        for i in range(n_link):
            slide = qpos[chain[j, i]]
            if fixed:
                acc += slide
                continue
            th = qpos[chain[j, n_link + i]]
            u = u0 + slide
            chord = math.sqrt(u * u + w * w + 2.0 * u * w * math.cos(th))
            y = math.pi * (th * (0.5 / math.pi)) if th != 0.0 else math.pi * 1.0e-20
            acc += chord / (math.sin(y) / y)
        lengths[j] = scal[REST] + acc if fixed else acc
    for s in range(ints.shape[0]):
        _sample(s, ints, vals, scal, links, slices, lengths, qpos, qvel, xpos, xmat, xanchor,
                cvel, subtree_com)  # fmt: skip
    return _wrenches(ints, vals, scal, bodies, links, slices, wrench, xipos, xfrc)


def _sample(
    s, ints, vals, scal, links, slices, lengths, qpos, qvel, xpos, xmat, xanchor, cvel,
    subtree_com,
):  # fmt: skip
    """Slice s of ``HullKernel.samples``: c, v (the sampling map's derivative), t, omega, ds,
    f' and the map's terms (``SliceMap``) into ``slices``."""
    nb = links.shape[0] - 1
    root = links[nb]
    e, u0, w = scal[OFFSET], scal[U0], scal[W_SIDE]
    c, v, t, om = slices[0], slices[1], slices[2], slices[3]
    node, far, anchor, axis, side, dcdu = (slices[7], slices[8], slices[9], slices[10],
                                           slices[11], slices[12])  # fmt: skip
    k = ints[s, K]
    f = vals[s, FRAC]
    u = u0 + qpos[ints[s, SLIDE]]
    root_d = math.sqrt(u * u + (w - u) * f * (u + w))
    den = u + root_d
    fb = f * (u + w) / den
    dfb = f * (den - (u + w) * (1.0 + u * (1.0 - f) / root_d)) / (den * den)
    slices[6, s, 1] = fb
    g = 1.0 - fb
    b0, b1, b2 = g * g, 2.0 * fb * g, fb * fb
    b0_id, b1_id = links[k], links[k + 1]
    m = xmat[b0_id]
    ang = f * qpos[ints[s, HINGE]]
    ca, sa = math.cos(ang), math.sin(ang)
    a = ints[s, ANCHOR]
    udot = qvel[ints[s, SLIDE_DOF]]
    for q in range(3):
        node[s, q] = xpos[b0_id, q]
        anchor[s, q] = xanchor[a, q]
        far[s, q] = b1 * xanchor[a, q] + b2 * xpos[b1_id, q]
        axis[s, q] = m[3 * q + 2]
        side[s, q] = e * m[3 * q + 1]
        c[s, q] = b0 * node[s, q] + far[s, q] + side[s, q]
        t[s, q] = ca * m[3 * q + 2] - sa * m[3 * q]
        om[s, q] = (1.0 - f) * cvel[b0_id, q] + f * cvel[b1_id, q]
        dcdu[s, q] = (2.0 * g * (anchor[s, q] - node[s, q])
                      + 2.0 * fb * (xpos[b1_id, q] - anchor[s, q])) * dfb  # fmt: skip
    # v = b0 v_k(node) + (b1 + b2) v_(k+1) + w_(k+1) x (far - (b1 + b2) o) + w_k x e y + dc/du u'
    b12 = b1 + b2
    o0, o1, o2 = subtree_com[root, 0], subtree_com[root, 1], subtree_com[root, 2]
    p0, p1, p2 = node[s, 0] - o0, node[s, 1] - o1, node[s, 2] - o2
    q0, q1, q2 = far[s, 0] - b12 * o0, far[s, 1] - b12 * o1, far[s, 2] - b12 * o2
    y0, y1, y2 = side[s, 0], side[s, 1], side[s, 2]
    a0, a1, a2 = cvel[b0_id, 0], cvel[b0_id, 1], cvel[b0_id, 2]
    c0, c1, c2 = cvel[b1_id, 0], cvel[b1_id, 1], cvel[b1_id, 2]
    v[s, 0] = (b0 * (cvel[b0_id, 3] + a1 * p2 - a2 * p1) + b12 * cvel[b1_id, 3]
               + c1 * q2 - c2 * q1 + a1 * y2 - a2 * y1 + dcdu[s, 0] * udot)  # fmt: skip
    v[s, 1] = (b0 * (cvel[b0_id, 4] + a2 * p0 - a0 * p2) + b12 * cvel[b1_id, 4]
               + c2 * q0 - c0 * q2 + a2 * y0 - a0 * y2 + dcdu[s, 1] * udot)  # fmt: skip
    v[s, 2] = (b0 * (cvel[b0_id, 5] + a0 * p1 - a1 * p0) + b12 * cvel[b1_id, 5]
               + c0 * q1 - c1 * q0 + a0 * y1 - a1 * y0 + dcdu[s, 2] * udot)  # fmt: skip
    slices[6, s, 0] = vals[s, WEIGHT] * lengths[ints[s, MODULE]]


def _wrenches(ints, vals, scal, bodies, links, slices, wrench, xipos, xfrc):  # noqa: ANN001
    """The law on every slice, the body wrenches through the transpose of the sampling map
    (``HullKernel.wrench``) and the damping-rate bound."""
    nb = bodies.shape[0]
    law = law_from(scal, LAW)
    c, v, t, om = slices[0], slices[1], slices[2], slices[3]
    force, moment = slices[4], slices[5]
    ds, fbs = slices[6, :, 0], slices[6, :, 1]
    node, far, anchor, axis, side, dcdu = (slices[7], slices[8], slices[9], slices[10],
                                           slices[11], slices[12])  # fmt: skip
    wrench[:, :] = 0.0  # (nb, 7): force, moment about the world origin, carried slices
    wet = False
    vmax2 = 0.0
    ds_max = 0.0
    for s in range(ints.shape[0]):
        area = slice_law(law, c, v, t, om, ds[s], force, moment, s)
        if area < 0.0:
            return s, -1.0 - area
        slices[6, s, 2] = area
        wet = wet or area > 0.0
        vmax2 = max(vmax2, v[s, 0] * v[s, 0] + v[s, 1] * v[s, 1] + v[s, 2] * v[s, 2])
        ds_max = max(ds_max, ds[s])
        f0, f1, f2 = force[s, 0], force[s, 1], force[s, 2]
        gs = dcdu[s, 0] * f0 + dcdu[s, 1] * f1 + dcdu[s, 2] * f2  # the slide's share
        g0, g1, g2 = gs * axis[s, 0], gs * axis[s, 1], gs * axis[s, 2]
        h0 = anchor[s, 1] * g2 - anchor[s, 2] * g1
        h1 = anchor[s, 2] * g0 - anchor[s, 0] * g2
        h2 = anchor[s, 0] * g1 - anchor[s, 1] * g0
        near = (1.0 - fbs[s]) * (1.0 - fbs[s])
        turn = vals[s, FRAC]
        k = ints[s, K]
        n0, n1, n2 = (
            near * node[s, 0] + side[s, 0],
            near * node[s, 1] + side[s, 1],
            (near * node[s, 2] + side[s, 2]),
        )
        wrench[k, 0] += near * f0 - g0
        wrench[k, 1] += near * f1 - g1
        wrench[k, 2] += near * f2 - g2
        wrench[k, 3] += n1 * f2 - n2 * f1 - h0 + (1.0 - turn) * moment[s, 0]
        wrench[k, 4] += n2 * f0 - n0 * f2 - h1 + (1.0 - turn) * moment[s, 1]
        wrench[k, 5] += n0 * f1 - n1 * f0 - h2 + (1.0 - turn) * moment[s, 2]
        wrench[k, 6] += near
        x0, x1, x2 = far[s, 0], far[s, 1], far[s, 2]
        wrench[k + 1, 0] += (1.0 - near) * f0 + g0
        wrench[k + 1, 1] += (1.0 - near) * f1 + g1
        wrench[k + 1, 2] += (1.0 - near) * f2 + g2
        wrench[k + 1, 3] += x1 * f2 - x2 * f1 + h0 + turn * moment[s, 0]
        wrench[k + 1, 4] += x2 * f0 - x0 * f2 + h1 + turn * moment[s, 1]
        wrench[k + 1, 5] += x0 * f1 - x1 * f0 + h2 + turn * moment[s, 2]
        wrench[k + 1, 6] += 1.0 - near
    rate = 0.0
    lin_gain = (2.0 * scal[QUAD] * math.sqrt(vmax2) + scal[LIN]) * ds_max
    for b in range(nb):
        f0, f1, f2 = wrench[b, 0], wrench[b, 1], wrench[b, 2]
        i = links[b]
        x0, x1, x2 = xipos[i, 0], xipos[i, 1], xipos[i, 2]
        xfrc[i, 0], xfrc[i, 1], xfrc[i, 2] = f0, f1, f2
        xfrc[i, 3] = wrench[b, 3] - (x1 * f2 - x2 * f1)
        xfrc[i, 4] = wrench[b, 4] - (x2 * f0 - x0 * f2)
        xfrc[i, 5] = wrench[b, 5] - (x0 * f1 - x1 * f0)
        carried = wrench[b, 6]
        rate = max(rate, lin_gain * carried * bodies[b, 0], ds_max * carried * bodies[b, 1])
    return -1, rate if wet else 0.0


_BUILT: list[bool] = []  # [True] once _build ran with numba, [False] without it


def _refresh_cache(folder: Path = HERE) -> None:
    """Drop this module's cached kernels if they were built from other sources (its own or
    custom_model.compiled's); failures to read or write leave the cache as it is."""
    from custom_model.compiled import cache

    h = hashlib.sha256(cache.sources_digest().encode())
    h.update(Path(__file__).read_bytes())
    digest = h.hexdigest()
    stamp = folder / "__pycache__" / STAMP
    try:
        if stamp.read_text().strip() == digest:
            return
    except OSError:
        pass
    try:
        stamp.parent.mkdir(exist_ok=True)
        for f in stamp.parent.glob("volume_compiled.*.nb[ic]"):
            f.unlink(missing_ok=True)
        stamp.write_text(digest + "\n")
    except OSError:
        return


def _build() -> bool:
    """Import numba and the compiled law, compile (or load) the kernels once; False without
    numba."""
    global slice_law, law_from, _wrenches, _sample, _kernel
    if not _BUILT:
        try:
            from numba import njit

            from custom_model.compiled import volume
        except ImportError:  # pragma: no cover - only where numba is not installed
            _BUILT.append(False)
            return False
        _refresh_cache()
        slice_law, law_from = volume.slice_law, volume.law_from
        _wrenches = njit(cache=True)(_wrenches)
        _sample = njit(cache=True)(_sample)
        _kernel = njit(cache=True)(_kernel)
        _BUILT.append(True)
    return _BUILT[0]


class CompiledHull:
    """The compiled per-step law of one :class:`HullKernel` (its tables, made once).

    Call it with an MjData as ``HullKernel.step_forces`` is called; it returns the same rate
    [1/s] and writes the same ``xfrc_applied`` rows, or raises the same KinematicsError.
    """

    def __init__(self, hk: HullKernel) -> None:
        from custom_model.compiled.volume import law_coeffs

        n_s = hk.k.size
        self.ints = np.zeros((n_s, 6), np.int64)
        self.ints[:, K] = hk.k
        self.ints[:, SLIDE] = hk.slide_qpos
        self.ints[:, HINGE] = hk.hinge_qpos
        self.ints[:, MODULE] = hk.module
        self.ints[:, ANCHOR] = hk.skin.hinge_ids[hk.k]
        self.ints[:, SLIDE_DOF] = hk.slide_dof
        self.vals = np.ascontiguousarray(np.stack((hk.frac, hk.weight), axis=1), float)
        self.scal = np.array(
            [hk.offset, float(hk.u0), hk.w_side, hk.params.rest_length, hk.quad_gain,
             hk.lin_gain, 1.0 if hk.actuation == "fixed" else 0.0,
             *law_coeffs(hk.water, hk.law.gravity)],
            float,
        )  # fmt: skip
        self.chain = np.ascontiguousarray(
            np.concatenate(
                (hk.slide_all.reshape(hk.n, -1), hk.hinge_all.reshape(hk.n, -1)), axis=1
            ),
            np.int64,
        )
        self.bodies = np.ascontiguousarray(
            np.stack((hk.inv_mass, hk.roll_rate_per_length), axis=1), float
        )
        ids = np.asarray(hk.body_ids, np.int64)
        self.links = np.ascontiguousarray(np.append(ids, hk.root_body), np.int64)
        self.slices = np.zeros((13, n_s, 3))
        self.wrench = np.zeros((hk.nb, 7))
        self.lengths = np.zeros(hk.n)
        self.surface_z = hk.surface_z
        self.nb = hk.nb
        self.xfrc_scratch = np.zeros((int(ids.max()) + 1, 6))  # forces(): wrenches go nowhere
        self._data = None
        self._args: tuple[np.ndarray, ...] = ()

    def _bind(self, data: mujoco.MjData) -> None:
        """The kernel's arguments for ``data``: the tables and views of its arrays, made once
        per MjData (held, so the views stay valid)."""
        self._data = data
        self._args = (
            self.ints, self.vals, self.scal, self.chain, self.bodies, self.links, self.slices,
            self.wrench, self.lengths, data.qpos, data.qvel, data.xpos, data.xmat, data.xanchor,
            data.cvel, data.subtree_com, data.xipos, data.xfrc_applied,
        )  # fmt: skip

    def __call__(self, data: mujoco.MjData) -> float:
        """``HullKernel.step_forces``: the wrenches into ``xfrc_applied``, the rate [1/s]."""
        if data is not self._data:
            self._bind(data)
        bad, rate = _kernel(*self._args)
        if bad >= 0:
            raise vertical_error(bad, rate)
        return rate

    def forces(self, data: mujoco.MjData) -> tuple[WetSamples, VolumeForces, SliceMap]:
        """``HullKernel.forces``: the samples, the law's result and the sampling map's terms
        at the state (``xfrc_applied`` is left alone)."""
        from .volume import SliceMap  # here: volume imports this module on its first step

        if data is not self._data:
            self._bind(data)
        bad, rate = _kernel(*self._args[:-1], self.xfrc_scratch)
        if bad >= 0:
            raise vertical_error(bad, rate)
        sl = self.slices
        c = sl[0].copy()
        area = sl[6, :, 2].copy()
        samples = WetSamples(c, sl[1].copy(), sl[2].copy(), sl[3].copy(), sl[6, :, 0].copy())
        out = VolumeForces(sl[4].copy(), sl[5].copy(), area > 0.0, area, self.surface_z - c[:, 2])
        fb = sl[6, :, 1]
        smap = SliceMap(
            (1.0 - fb) ** 2, sl[7].copy(), sl[8].copy(), sl[9].copy(), sl[10].copy(),
            sl[11].copy(), sl[12].copy(), self.vals[:, FRAC].copy(),
        )  # fmt: skip
        return samples, out, smap


def vertical_error(index: int, norm: float) -> KinematicsError:
    """The numpy law's error for slice ``index`` standing vertically (|t x z| = norm)."""
    return KinematicsError(
        f"Euler singularity: slice {index} of the hull stands vertically (|t x z| = "
        f"{norm:.3g} < {VERTICAL_LIMIT:g}), outside the swimming envelope of the volume "
        "water law"
    )


def use_numpy(hk: HullKernel) -> None:
    """Make ``hk.step_forces`` run its numpy path from now on (the oracle; tests, debugging)."""
    hk._compiled_step = False  # noqa: SLF001 (the attribute compiled_step caches)


def compiled_step(hk: HullKernel) -> Callable[[mujoco.MjData], float] | bool:
    """The compiled per-step law of ``hk``, or False where numba is missing (numpy path).

    Caches it on ``hk`` (``_compiled_step``), where ``HullKernel.step_forces`` looks first.
    """
    fast = getattr(hk, "_compiled_step", None)
    if fast is None:
        fast = CompiledHull(hk) if _build() else False
        hk._compiled_step = fast  # noqa: SLF001
    return fast
