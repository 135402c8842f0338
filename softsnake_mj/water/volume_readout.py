"""What the native volume water applied, as per-skin-point forces (the Trajectory's map).

Each support group's actuator force (vertical; ``model.native.support_groups``) is
shared equally by the skin points its bodies carry (nearest node body,
``ChainGeometry.skin_layout``; a group that carries none, with more than 10 links per module,
hands it to the nearest body that does). MuJoCo's fluid force has no per-body
readout: its total (the free joint's translational ``qfrc_fluid``, world frame: the sum of
every fluid force on the chain) is shared equally by all skin points. The totals are MuJoCo's
own; the map of the drag is not (docs/volume.md, "MuJoCo").
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..model.geometry import ChainGeometry
from ..model.hull_native import SITE_TAGS
from ..model.native import support_groups


class HullNativeReadout:
    """Per-skin-point forces of a compiled native volume model.

    Args:
        model: the snake with the ``hull{k}_{l,r}`` support actuators.
        geometry: its chain (which body carries which skin point).
    """

    def __init__(self, model: mujoco.MjModel, geometry: ChainGeometry) -> None:
        skin_body, _ = geometry.skin_layout()
        n_pts = skin_body.size
        act = mujoco.mjtObj.mjOBJ_ACTUATOR
        self.share = np.zeros((model.nu, n_pts))
        carriers = np.unique(skin_body)  # with N > 10 some bodies carry no skin point
        for members in support_groups(geometry.nb):  # carried by its first body
            k = int(members[0])
            # the points of the group's bodies, or of the body nearest to it that has some
            pts = np.flatnonzero(np.isin(skin_body, members))
            if not pts.size:
                nearest = carriers[np.argmin(np.abs(carriers - k))]
                pts = np.flatnonzero(skin_body == nearest)
            for tag in SITE_TAGS:
                aid = mujoco.mj_name2id(model, act, f"hull{k}_{tag}")
                if aid >= 0:
                    self.share[aid, pts] = 1.0 / pts.size
        self.n_pts = n_pts

    def forces(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        """Per-point force (P, 3) [N] at the state (after ``mj_forward``): the support
        actuators' vertical forces and the fluid total spread evenly."""
        d = data
        out = np.zeros((self.n_pts, 3))
        out[:, 2] = self.share.T @ d.actuator_force
        out += d.qfrc_fluid[0:3] / self.n_pts
        return out
