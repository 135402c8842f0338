"""What the native water applied, per skin point: each lumped support actuator and drag needle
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
        # drag needle (its body's), with the share 1 / (points of that support or needle):
        # the per-actuator and per-needle forces are gathered onto the points.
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
        self.point_drag = np.zeros(n_pts, dtype=int)  # index into the drag needles
        self.point_drag_share = np.zeros(n_pts)
        for k, pts in layout.drag.items():
            gid = mujoco.mj_name2id(model, obj, f"drag{k}")
            if gid >= 0:
                self.point_drag[pts] = len(geoms)
                self.point_drag_share[pts] = 1.0 / pts.size
                geoms.append(gid)
                gains.append(model.opt.density * model.geom_fluid[gid, 1])
        self.drag_geom = np.array(geoms, dtype=int)
        self.drag_body = model.geom_bodyid[self.drag_geom]
        self.drag_root = model.body_rootid[self.drag_body]
        self.drag_gain = np.array(gains)  # rho C_blunt [kg/m^3]
        s = model.geom_size[self.drag_geom]  # the ellipsoids' semi-axes
        self.drag_faces = np.stack([s[:, 1] * s[:, 2], s[:, 2] * s[:, 0], s[:, 0] * s[:, 1]], 1)

    def forces(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        """Per-point native force (P, 3) [N] at the state (after ``mj_forward``).

        A support actuator's force is vertical (its gear is the surface frame's z), a
        needle's drag is MuJoCo's blunt drag -rho C_blunt A_proj(v) |v| v at its centre, v
        from the body's com-based velocity (cvel), A_proj the ellipsoid's area projected along
        v (MuJoCo's formula: pi sqrt(sum p_i^4 u_i^2 / sum p_i^2 u_i^2), u = v in the geom's
        frame, p the products of the other two semi-axes).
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
            frame = d.geom_xmat[self.drag_geom].reshape(-1, 3, 3)
            u = np.einsum("gji,gj->gi", frame, v)  # v in the geom's frame
            pu = (self.drag_faces * u) ** 2  # p_i^2 u_i^2
            p4u = np.einsum("gi,gi->g", self.drag_faces**2, pu)  # sum p_i^4 u_i^2
            p2u = pu.sum(axis=1)  # sum p_i^2 u_i^2: 0 only at rest, where the drag is 0
            ratio = np.divide(p4u, p2u, out=np.zeros_like(p4u), where=p2u > 0.0)
            area = math.pi * np.sqrt(ratio)
            speed = np.sqrt(np.einsum("ij,ij->i", v, v))
            force = -(self.drag_gain * area * speed)[:, None] * v
            out += force[self.point_drag] * self.point_drag_share[:, None]
        return out
