"""What the native water applied, per skin point: each lumped support actuator and drag sphere
shared equally by the points it stands for (their sum is MuJoCo's own force)."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from custom_model.conventions import cross

from ..model.geometry import ChainGeometry
from ..model.native import NativeLayout


class NativeReadout:
    """Per-skin-point native water forces of a compiled native model.

    Args:
        model: the compiled snake with the native water's ``support{k}_{row}`` actuators and
            ``drag{k}`` geoms (:mod:`softsnake_mj.model.native`).
        geometry: its chain (the lumping of the points onto them).
    """

    def __init__(self, model: mujoco.MjModel, geometry: ChainGeometry) -> None:
        layout = NativeLayout.of(geometry)
        n_pts = geometry.ring_body.size * geometry.sigma.size
        # Every keel point stands in one support (its body's actuator of its row) and one
        # drag sphere (its body's), with the share 1 / (points of that support or sphere):
        # the per-actuator and per-sphere forces are gathered onto the points.
        act = mujoco.mjtObj.mjOBJ_ACTUATOR
        ids = []
        self.point_support = np.zeros(n_pts, dtype=int)  # index into support_actuator
        self.point_share = np.zeros(n_pts)  # 0: no support (the rows above the keel)
        for k, groups in layout.support.items():
            for row, pts in groups:
                aid = mujoco.mj_name2id(model, act, f"support{k}_{row}")
                if aid >= 0:
                    self.point_support[pts] = len(ids)
                    self.point_share[pts] = 1.0 / pts.size
                    ids.append(aid)
        self.support_actuator = np.array(ids, dtype=int)
        geoms, gains = [], []
        obj = mujoco.mjtObj.mjOBJ_GEOM
        self.point_drag = np.zeros(n_pts, dtype=int)  # index into the drag spheres
        self.point_drag_share = np.zeros(n_pts)
        for k, pts in layout.drag.items():
            gid = mujoco.mj_name2id(model, obj, f"drag{k}")
            if gid >= 0:
                a = model.geom_size[gid, 0]
                self.point_drag[pts] = len(geoms)
                self.point_drag_share[pts] = 1.0 / pts.size
                geoms.append(gid)
                gains.append(model.opt.density * model.geom_fluid[gid, 1] * math.pi * a * a)
        self.drag_geom = np.array(geoms, dtype=int)
        self.drag_body = model.geom_bodyid[self.drag_geom]
        self.drag_root = model.body_rootid[self.drag_body]
        self.drag_gain = np.array(gains)

    def forces(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        """Per-point native force (P, 3) [N] at the state (after ``mj_forward``).

        A support actuator's force is vertical (its gear is the surface frame's z), a
        sphere's drag is MuJoCo's blunt drag -gain |v| v at its centre, v from the body's
        com-based velocity (cvel).
        """
        d = data
        out = np.zeros((self.point_support.size, 3))
        if self.support_actuator.size:
            lift = d.actuator_force[self.support_actuator]
            out[:, 2] = lift[self.point_support] * self.point_share
        if self.drag_geom.size:
            cvel = d.cvel[self.drag_body]
            rel = d.geom_xpos[self.drag_geom] - d.subtree_com[self.drag_root]
            v = cvel[:, 3:] + cross(cvel[:, :3], rel)
            force = -(self.drag_gain * np.sqrt(np.einsum("ij,ij->i", v, v)))[:, None] * v
            out += force[self.point_drag] * self.point_drag_share[:, None]
        return out
