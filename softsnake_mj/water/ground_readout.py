"""What MuJoCo's native ground contacts applied, as the Trajectory's contact fields.

The native ground (``MjcfOptions.ground="native"``) puts on every link s capsules across its
two tubes (``softsnake_mj.model.native_ground``); a capsule's contact pair with the ground
plane makes up to two contacts, the lowest points of its end spheres on the tube axes. This
readout gives each of the K = 2 s nb contacts in the law's order (slice-major, a capsule's
contacts being a slice's: tail to head, the +r tube then the -r one) its force as
``mj_contactForce`` gives it (:func:`contact_forces`, every contact at once) in world axes
(the normal along +z, the friction in the plane) and its point: the lowest point of its
sphere, the law's p (penetration ground_z - p_z; MuJoCo applies the force half the
penetration above it). A tube not touching has zero force.

Each contact is counted once: MuJoCo's contact list holds every active contact once, and a
capsule's two contacts are told apart by the side of its centre they lie on.
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..model.geometry import ChainGeometry
from ..model.native_ground import capsule_count, capsule_names


class NativeGroundReadout:
    """Per-contact native ground forces of a compiled model.

    Args:
        model: the snake with the ``tube{k}_{i}`` capsules and the ``ground`` plane.
        geometry: its chain.

    Raises:
        ValueError: the model has no native ground capsules.
    """

    def __init__(self, model: mujoco.MjModel, geometry: ChainGeometry) -> None:
        s = capsule_count(model)
        if s == 0:
            raise ValueError("the model has no native ground capsules (MjcfOptions.ground)")
        geom = mujoco.mjtObj.mjOBJ_GEOM
        names = capsule_names(geometry.nb, s)
        self.capsules = np.array([mujoco.mj_name2id(model, geom, n) for n in names])
        self.slot = np.full(model.ngeom, -1)  # each geom's capsule index, -1 for no capsule
        self.slot[self.capsules] = np.arange(self.capsules.size)
        self.radius = model.geom_size[self.capsules, 0]
        self.half = model.geom_size[self.capsules, 1]
        # each capsule's axis in its link's frame, turned to point from the +r tube to the -r
        # one (the link's -x): what tells its two contacts apart
        local = np.zeros((self.capsules.size, 9))
        for i, g in enumerate(self.capsules):
            mujoco.mju_quat2Mat(local[i], model.geom_quat[g])
        self.sign = -np.sign(local[:, 2])  # the axis' x component: -1 when it points to -x

    def ends(self, data: mujoco.MjData) -> np.ndarray:
        """The capsules' end-sphere centres on the tube axes (2 s nb / 2, 2, 3) [m], capsule by
        capsule (``native_ground.capsule_names``): the +r end, the -r end."""
        centre = data.geom_xpos[self.capsules]
        axis = data.geom_xmat[self.capsules].reshape(-1, 3, 3)[:, :, 2]
        step = (self.sign * self.half)[:, None] * axis  # from the +r end to the -r end
        return np.stack((centre - step, centre + step), axis=1)

    def contacts(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """contact_point (K, 3), contact_normal (K,), contact_friction (K, 3) at the state
        (after ``mj_forward``)."""
        ends = self.ends(data)
        point = ends.copy()
        point[..., 2] -= self.radius[:, None]
        normal, friction = np.zeros(ends.shape[:2]), np.zeros(ends.shape)
        con = data.contact
        slot = self.slot[con.geom2]  # the pairs put the plane first, the capsule second
        keep = (slot >= 0) & (con.efc_address >= 0)
        i = slot[keep]
        world = np.einsum(
            "cij,ci->cj", con.frame[keep].reshape(-1, 3, 3), contact_forces(model, data, keep)
        )  # the force on geom2, the capsule, in world axes
        centre = 0.5 * (ends[i, 0] + ends[i, 1])
        along = np.einsum("cj,cj->c", con.pos[keep] - centre, ends[i, 1] - ends[i, 0])
        e = (along > 0.0).astype(int)  # which end sphere: the side of the centre it lies on
        normal[i, e] = world[:, 2]
        friction[i, e, :2] = world[:, :2]
        return {
            "contact_point": point.reshape(-1, 3),
            "contact_normal": normal.reshape(-1),
            "contact_friction": friction.reshape(-1, 3),
        }


def contact_forces(model: mujoco.MjModel, data: mujoco.MjData, keep: np.ndarray) -> np.ndarray:
    """The normal and two tangential forces (C, 3) in their contact frames of the contacts
    ``keep`` selects (ncon,) (each with constraint rows), as ``mj_contactForce`` gives them:
    the elliptic cone's rows as they are, the pyramidal cone's edges decoded (the normal the
    sum of the 2 (dim - 1) edges, tangent k (f_2k - f_2k+1) mu_k); a frictionless contact
    (dim 1) has its normal row only."""
    con = data.contact
    adr, dim = con.efc_address[keep], con.dim[keep]
    out = np.zeros((adr.size, 3))
    if model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC:
        for k in range(3):
            has = dim > k
            out[has, k] = data.efc_force[adr[has] + k]
        return out
    mu = con.friction[keep]
    for k in range(2):  # the tangents, then every edge into the normal
        has = dim > k + 1
        pair = data.efc_force[adr[has] + 2 * k], data.efc_force[adr[has] + 2 * k + 1]
        out[has, k + 1] = (pair[0] - pair[1]) * mu[has, k]
    for k in range(2 * (int(dim.max(initial=1)) - 1)):
        has = 2 * (dim - 1) > k
        out[has, 0] += data.efc_force[adr[has] + k]
    out[dim == 1, 0] = data.efc_force[adr[dim == 1]]  # a frictionless contact: its one row
    return out
