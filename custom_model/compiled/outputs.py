"""Compiled Trajectory outputs (SPEC 7) at the sample states: ``ReferenceModel.outputs``.

The numpy ``ReferenceModel.outputs`` is the specification; this kernel fills the same arrays
(centre of mass, backbone at the skin rings, skin points, their water forces and submersion,
and under the "volume" law the slice fields of ``custom_model.trajectory.SLICE_FIELDS``) for
all samples in one compiled loop. The reported pressures come from the numpy formula
(``conventions.wave_pressures``), bit for bit those of the numpy path.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from . import water as wlaw
from .contacts import contact_state
from .dynamics import Buffers, Model
from .hull import hull_state
from .kinematics import OK, evaluate, pose_status


@njit(cache=True)
def sample_outputs(
    model: Model, buf: Buffers, t: np.ndarray, y: np.ndarray, com: np.ndarray,
    backbone: np.ndarray, skin: np.ndarray, skin_force: np.ndarray, submerged: np.ndarray,
    slice_centre: np.ndarray, slice_force: np.ndarray, slice_moment: np.ndarray,
    slice_area: np.ndarray, slice_length: np.ndarray, contact_point: np.ndarray,
    contact_normal: np.ndarray, contact_friction: np.ndarray,
) -> int:  # fmt: skip
    """Fill the output arrays (T samples) from the states y (T, 2N); returns the index of the
    first sample outside the model's domain, or -1 (buf.info then holds the reason). The
    slice arrays have S = 0 slices except under the volume law, the contact arrays K = 0
    contacts except with a ground."""
    N = buf.h.shape[0]
    ws, sk, wat, nr = buf.ws, buf.sk, model.wat, model.n_rings
    mass = model.body.mass
    total = mass.sum()
    for i in range(t.shape[0]):
        q, qd = y[i, :N], y[i, N:]
        st = pose_status(q, model.geo, buf.info)
        if st != OK:
            buf.info[0] = st
            return i
        evaluate(q, qd, model.geo, ws, True, False, True)
        for c in range(3):
            acc = 0.0
            for s in range(mass.shape[0]):
                acc += mass[s] * ws.x[s, c]
            com[i, c] = acc / total
        backbone[i] = ws.x[wat.first_ring : wat.first_ring + nr]
        wlaw.skin_state(wat, ws, sk, nr, True)
        wlaw.skin_forces(wat, sk)
        skin[i] = sk.x
        skin_force[i] = sk.force
        submerged[i] = sk.submerged
        if wat.law == wlaw.VOLUME:
            st = hull_state(wat.hull, ws, buf.hw, buf.info)
            if st != OK:
                buf.info[0] = st
                return i
            hw = buf.hw
            slice_centre[i] = hw.c
            slice_force[i] = hw.force
            slice_moment[i] = hw.moment
            slice_area[i] = hw.area
            slice_length[i] = hw.ds
        if model.ground.weight.shape[0] > 0:
            st = contact_state(model.ground, ws, buf.cw, buf.info)
            if st != OK:
                buf.info[0] = st
                return i
            contact_point[i] = buf.cw.point
            contact_normal[i] = buf.cw.normal
            contact_friction[i] = buf.cw.friction
    return -1
