"""What MuJoCo's native ground contacts applied, as the Trajectory's contact fields.

The native ground (``MjcfOptions.ground="native"``) puts, on every link, two spheres of the
tubes' radius a on each tube (at +- r along the link's x, a quarter of the link's length from its
node on either side: ``softsnake_mj.model.native_ground``); MuJoCo's soft contacts of those
spheres with the ground plane carry the normal force and the friction. This readout gives each
sphere's contact force (``mj_contactForce``, in world axes: the normal along +z, the friction in
the plane) at its contact point, K = 4 nb contacts (spheres not touching: zero force, the
sphere's lowest point).
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..model.geometry import ChainGeometry
from ..model.native_ground import sphere_names


class NativeGroundReadout:
    """Per-sphere native ground contact forces of a compiled model.

    Args:
        model: the snake with the ``tube{k}_{side}{end}`` spheres and the ``ground`` plane.
        geometry: its chain.
    """

    def __init__(self, model: mujoco.MjModel, geometry: ChainGeometry) -> None:
        geom = mujoco.mjtObj.mjOBJ_GEOM
        names = sphere_names(geometry.nb)
        self.spheres = np.array([mujoco.mj_name2id(model, geom, n) for n in names])
        if np.any(self.spheres < 0):
            raise ValueError("the model has no native ground spheres (MjcfOptions.ground)")
        self.index = {int(g): i for i, g in enumerate(self.spheres)}
        self.radius = model.geom_size[self.spheres, 0]

    def contacts(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """contact_point (K, 3), contact_normal (K,), contact_friction (K, 3) at the state
        (after ``mj_forward``)."""
        k = self.spheres.size
        point = data.geom_xpos[self.spheres].copy()
        point[:, 2] -= self.radius
        normal, friction = np.zeros(k), np.zeros((k, 3))
        local = np.zeros(6)
        for c in range(data.ncon):
            con = data.contact[c]
            i = self.index.get(int(con.geom1), self.index.get(int(con.geom2)))
            if i is None:
                continue
            mujoco.mj_contactForce(model, data, c, local)
            frame = con.frame.reshape(3, 3)  # rows: the normal (geom1 to geom2), two tangents
            world = frame.T @ local[:3]  # the force on geom2
            if int(con.geom1) == int(self.spheres[i]):
                world = -world
            normal[i] += world[2]
            friction[i, :2] += world[:2]
            point[i] = con.pos
        return {"contact_point": point, "contact_normal": normal, "contact_friction": friction}
