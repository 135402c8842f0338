"""The chain's skin points and the per-step path of a water law on them ("points" water).

Each ring follows the deformed chain as a quadratic Bezier between two nodes, and a point's
force is shared by the two bodies with the weights its velocity is blended with, so force and
velocity are power-conjugate (``docs/mujoco.md``, "Skin points"). The law itself is the
reference's object (``custom_model.water.make_water_law``): this module only samples the
points and applies the law's forces.
"""

from __future__ import annotations

import mujoco
import numpy as np

from custom_model.conventions import cross
from custom_model.params import WaterParams
from custom_model.water import make_water_law

from ..model.geometry import ChainGeometry
from .skin_compiled import skin_points


class SkinKernel:
    """Skin points of the chain, their velocities and the application of point forces.

    Args:
        model: the compiled snake (bodies ``link0`` .. ``link{nb-1}``, hinges ``hinge1`` ..).
        geometry: its chain.
        water: the water; its law (``WaterParams.model``) gives :meth:`step_forces` and
            :meth:`point_forces` their forces.
    """

    def __init__(self, model: mujoco.MjModel, geometry: ChainGeometry, water: WaterParams) -> None:
        geo = geometry
        self.water = water
        self.law = make_water_law(water)
        self.surface_z = water.surface_z
        self.nb = geo.nb
        self.radius = geo.radius
        name = mujoco.mjtObj
        self.body_ids = np.array(
            [mujoco.mj_name2id(model, name.mjOBJ_BODY, f"link{k}") for k in range(geo.nb)]
        )
        if np.any(self.body_ids < 0):
            raise ValueError("the snake's links must be bodies named link0 .. link{nb-1}")
        # The links' rows of mjData's body arrays: a slice where they are bodies 1 .. nb in
        # order (root "tail": no copy), else the ids (root "middle" numbers them otherwise).
        in_order = np.array_equal(self.body_ids, np.arange(1, geo.nb + 1))
        self.rows = slice(1, geo.nb + 1) if in_order else self.body_ids
        self.root_body = int(model.body_rootid[self.body_ids[0]])
        hinge = [mujoco.mj_name2id(model, name.mjOBJ_JOINT, f"hinge{k}") for k in range(1, geo.nb)]
        self.hinge_ids = np.array(hinge)
        self.hinge_qpos = model.jnt_qposadr[self.hinge_ids]
        k, f = geo.ring_body, geo.ring_frac
        self.k, self.k1, self.f = k, k + 1, f
        self.w0, self.wh, self.w1 = (1 - f) ** 2, 2 * f * (1 - f), f * f
        n_rings = k.size
        weights = np.zeros((n_rings, geo.nb))
        weights[np.arange(n_rings), k] += 1 - f
        weights[np.arange(n_rings), k + 1] += f
        self.weights = weights
        self.weights_t = np.ascontiguousarray(weights.T)
        self.cos_s = np.cos(geo.sigma)[None, :, None] * geo.radius
        self.sin_s = np.sin(geo.sigma)[None, :, None] * geo.radius
        self.n_sigma = geo.sigma.size
        # Damping rate per wet point on each body, c_w / m_b [1/s], for the substep criterion.
        c_w = getattr(self.law, "support_damping", 0.0)  # a law without support: 0
        self.damping_rate = c_w / model.body_mass[self.rows]
        # Hot-path copies: column weights, each ring's hinge angle address, offsets (1, S).
        self.w0c, self.whc, self.w1c = self.w0[:, None], self.wh[:, None], self.w1[:, None]
        self.hinge_qpos_ring = self.hinge_qpos[np.minimum(k, geo.nb - 2)]
        self.rcos = (np.cos(geo.sigma) * geo.radius)[None, :]
        self.rsin = (np.sin(geo.sigma) * geo.radius)[None, :]

    def ring_centres(self, data: mujoco.MjData) -> np.ndarray:
        """Neutral-axis points of the rings (R, 3) [m]: the backbone."""
        xpos = data.xpos[self.rows]
        anchor = data.xanchor[self.hinge_ids]
        return (
            self.w0[:, None] * xpos[self.k]
            + self.wh[:, None] * anchor[self.k]
            + self.w1[:, None] * xpos[self.k1]
        )

    def points(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Skin positions and velocities (R, n_sigma, 3) [m, m/s] (after mj_step1/mj_forward),
        compiled (:func:`softsnake_mj.water.skin_compiled.skin_points`)."""
        return self.rings(data)[1:]

    def rings(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ring centres (R, 3), skin positions and velocities (R, n_sigma, 3) [m, m/s] in one
        compiled pass (:func:`softsnake_mj.water.skin_compiled.skin_points`)."""
        rows = self.rows
        return skin_points(
            data.xpos[rows],
            data.xanchor[self.hinge_ids],
            data.xmat[rows],
            data.qpos[self.hinge_qpos_ring],
            data.cvel[rows],
            data.subtree_com[self.root_body],
            self.k,
            self.f,
            self.rcos[0],
            self.rsin[0],
        )

    def points_numpy(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`points` in numpy (its oracle)."""
        centre = self.ring_centres(data)
        frame = data.xmat[self.rows].reshape(-1, 3, 3)[self.k]
        ang = self.f * data.qpos[self.hinge_qpos][np.minimum(self.k, self.nb - 2)]
        xh = np.cos(ang)[:, None] * frame[:, :, 0] + np.sin(ang)[:, None] * frame[:, :, 2]
        pts = centre[:, None, :] + self.cos_s * xh[:, None, :] + self.sin_s * frame[:, None, :, 1]
        cvel = data.cvel[self.rows]
        w = self.weights @ cvel  # (R, 6): blended angular and linear (at the c-frame origin)
        vel = w[:, None, 3:] + cross(w[:, None, :3], pts - data.subtree_com[self.root_body])
        return pts, vel

    def body_wrench(self, data: mujoco.MjData, pts: np.ndarray, force: np.ndarray) -> np.ndarray:
        """Per-body force and torque about the body CoM (nb, 6) of point forces (R, S, 3)."""
        f_ring = force.sum(axis=1)
        m_ring = np.cross(pts, force).sum(axis=1)
        f_body = self.weights_t @ f_ring
        m_body = self.weights_t @ m_ring - np.cross(data.xipos[self.rows], f_body)
        return np.concatenate([f_body, m_body], axis=1)

    def step_forces(self, data: mujoco.MjData) -> float:
        """Evaluate the law on the current state and write it to ``data.xfrc_applied``.

        The hot path: heights of all points first (cheap, ring-level arrays), then positions,
        velocities and the law's forces of the submerged points only (~62 of 310 floating).

        Returns:
            The support's damping rate max_b(c_w n_b / m_b) [1/s] over the bodies b, n_b the
            wet points carried by b (blend weights summed): an explicit step dt damps a
            body's heave by the factor 1 - dt x rate, which reverses the velocity (a
            numerical bounce) once dt x rate > 1 (``finish_points_step`` substeps then).
        """
        rows, surface = self.rows, self.surface_z
        xpos = data.xpos[rows]
        anchor = data.xanchor[self.hinge_ids]
        out = data.xfrc_applied
        # Ring centres are convex combinations of nodes and anchors: a cheap exact test.
        if min(xpos[:, 2].min(), anchor[:, 2].min()) - self.radius >= surface:
            out[rows] = 0.0
            return 0.0
        k, k1 = self.k, self.k1
        centre = self.w0c * xpos[k] + self.whc * anchor[k] + self.w1c * xpos[k1]
        frame = data.xmat[rows][k]  # (R, 9) row-major: columns are the axes
        ang = self.f * data.qpos[self.hinge_qpos_ring]
        ca, sa = np.cos(ang), np.sin(ang)
        xh = ca[:, None] * frame[:, 0::3] + sa[:, None] * frame[:, 2::3]
        yh = frame[:, 1::3]
        z = centre[:, 2:3] + self.rcos * xh[:, 2:3] + self.rsin * yh[:, 2:3]
        ri, si = np.nonzero(z < surface)
        if ri.size == 0:
            out[rows] = 0.0
            return 0.0
        rc, rs = self.rcos[0, si, None], self.rsin[0, si, None]
        pts = centre[ri] + rc * xh[ri] + rs * yh[ri]
        blend = self.weights[ri]  # (S, nb)
        vel_c = blend @ data.cvel[rows]  # blended [angular, linear at the c-frame origin]
        vel = vel_c[:, 3:] + cross(vel_c[:, :3], pts - data.subtree_com[self.root_body])
        force = self.law.forces(pts, vel).force
        f_body = blend.T @ force
        out[rows, :3] = f_body
        out[rows, 3:] = blend.T @ cross(pts, force) - cross(data.xipos[rows], f_body)
        return float((blend.sum(axis=0) * self.damping_rate).max())

    def point_forces(
        self, data: mujoco.MjData
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities, the law's forces (P, 3) and submerged mask (P,) at the state."""
        return self.sample_points(data)[1:]

    def sample_points(
        self, data: mujoco.MjData, law: bool = True
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`ring_centres` (R, 3) and :meth:`point_forces`, from one pass over the rings
        (a simulation's per-sample readout); ``law`` False: zero forces (where another
        readout gives them, the native water's) and the points below the surface."""
        centres, pts, vel = self.rings(data)
        x, v = pts.reshape(-1, 3), vel.reshape(-1, 3)
        if not law:
            return centres, x, v, np.zeros_like(x), x[:, 2] < self.surface_z
        wet = self.law.forces(x, v)
        return centres, x, v, wet.force, wet.submerged
