"""The skin points, and the law's per-point or per-slice forces, at an output sample.

The readout calls the kernel's own samplers and law (:mod:`.kernel`) on the model's tables,
so every Trajectory field is what the step applied: the skin points of every ring (the
backbone, positions, velocities, submersion), the points law's force per point, the volume
law's slices. A model whose water MuJoCo runs natively, or that has none, carries no law
tables; its readout builds the rings' tables from the chain (:func:`.tables.build`, law
"none") and resolves them against the model.
"""

from __future__ import annotations

import mujoco
import numpy as np

from custom_model.params import SnakeParams, WaterParams

from ..model.geometry import ChainGeometry
from . import kernel
from .tables import S_LAW, S_NRING, S_NSIGMA, S_NSLICE, S_ROOT_BODY, build, find, resolve


class LawReadout:
    """Samples of one compiled snake.

    Args:
        model: the prepared model (its tables resolved, ``softsnake_mj.model.prepare``).
        params, water, geometry: what it was built from; actuation: ``MjcfOptions.actuation``.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        params: SnakeParams,
        water: WaterParams,
        geometry: ChainGeometry,
        actuation: str,
    ) -> None:
        tables = find(model)
        if tables is None:  # no law acts: the rings alone
            tables = build(params, water, geometry, actuation, law="none")
            resolve(model, tables)
        self.tables = np.array(tables)  # a copy: the readout never writes the model
        self.law = int(self.tables[S_LAW])
        self.surface_z = water.surface_z
        self.root = int(self.tables[S_ROOT_BODY])
        self.n_rings, self.n_sigma = int(self.tables[S_NRING]), int(self.tables[S_NSIGMA])
        self.n_slices = int(self.tables[S_NSLICE])

    def rings(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ring centres (R, 3) and skin positions and velocities (P, 3) [m, m/s] at the state
        (after ``mj_forward``, or ``mj_kinematics``, ``mj_comPos`` and ``mj_comVel``)."""
        centre = np.empty((self.n_rings, 3))
        pts = np.empty((self.n_rings, self.n_sigma, 3))
        vel = np.empty((self.n_rings, self.n_sigma, 3))
        kernel.skin_points(
            self.tables, data.xpos, data.xanchor, data.xmat, data.qpos, data.cvel,
            data.subtree_com[self.root], centre, pts, vel,
        )  # fmt: skip
        return centre, pts.reshape(-1, 3), vel.reshape(-1, 3)

    def point_forces(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The points law's force (P, 3) [N] and submersion (P,) at the points x, v; zero
        force and the points below the surface under any other law."""
        if self.law != kernel.POINTS:
            return np.zeros_like(x), x[:, 2] < self.surface_z
        force = np.empty_like(x)
        wet = np.empty(x.shape[0], bool)
        kernel.points_forces(self.tables, x, v, force, wet)
        return force, wet

    def slices(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The volume law's Trajectory slice fields at the state (``custom_model.trajectory``).

        Raises:
            custom_model.errors.KinematicsError: a slice stands vertically.
        """
        from custom_model.errors import KinematicsError

        sl = np.empty((kernel.N_SLICE_ROWS, self.n_slices, 3))
        info = np.zeros(2)
        st = kernel.hull_slices(
            self.tables, data.qpos, data.qvel, data.xpos, data.xmat, data.xanchor, data.cvel,
            data.subtree_com[self.root], sl, info,
        )  # fmt: skip
        if st != kernel.OK:
            raise KinematicsError(
                f"Euler singularity: slice {int(info[1])} of the hull stands vertically "
                f"(|t x z| = {info[0]:.3g} < {kernel.VERTICAL_LIMIT:g}), outside the swimming "
                "envelope of the volume water law"
            )
        return {
            "slice_centre": sl[kernel.C].copy(),
            "slice_force": sl[kernel.FORCE].copy(),
            "slice_moment": sl[kernel.MOMENT].copy(),
            "slice_area": sl[kernel.SCAL, :, 2].copy(),
            "slice_length": sl[kernel.SCAL, :, 0].copy(),
        }
