"""The skin points, and the laws' per-point, per-slice or per-contact forces, at an output
sample.

The readout calls the kernel's own samplers and laws (:mod:`.rings`, :mod:`.chain`,
:mod:`.slices`) on the model's tables, so every Trajectory field is what the step applied: the
skin points of every ring (the backbone, positions, velocities, submersion), the points law's
force per point, the volume law's slices, the ground's contacts. A model whose laws MuJoCo runs
natively, or that has none, carries no law tables; its readout builds the rings' tables from the
chain (:func:`.tables.build`, law "none") and resolves them against the model.
"""

from __future__ import annotations

import mujoco
import numpy as np

from custom_model.errors import KinematicsError
from custom_model.params import SnakeParams, WaterParams
from custom_model.water import WATER_LAWS

from ..model.geometry import ChainGeometry
from ..model.root import root_node
from ..options import DEFAULT_ROOT
from . import rings, slices
from .chain import SAMPLE_ROWS, module_lengths
from .tables import (
    S_GROUND,
    S_LAW,
    S_NCONTACT_SLICE,
    S_NMODULE,
    S_NRING,
    S_NSIGMA,
    S_NSLICE,
    S_RESOLVED,
    S_ROOT_BODY,
    build,
    consistent,
    find,
    resolve,
)  # fmt: skip

POINTS = WATER_LAWS["points"].code


class LawReadout:
    """Samples of one compiled snake.

    Args:
        model: the prepared model (its tables resolved, ``softsnake_mj.model.prepare``).
        params, water, geometry: what it was built from; actuation, root:
            ``MjcfOptions.actuation`` and ``.root``.

    Raises:
        ValueError: the model's tables do not match its bodies (not prepared).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        params: SnakeParams,
        water: WaterParams,
        geometry: ChainGeometry,
        actuation: str,
        root: str = DEFAULT_ROOT,
    ) -> None:
        tables = find(model)
        if tables is None:  # no law acts: the rings alone
            root_link = root_node(geometry.nb, root)
            tables = build(params, water, geometry, actuation, law="none", root_link=root_link)
            resolve(model, tables)
        if tables[S_RESOLVED] != 1.0 or not consistent(model, tables):
            raise ValueError(
                "the model's law tables do not match its bodies: compile it with "
                "softsnake_mj.compile_model or call softsnake_mj.model.prepare(model)"
            )
        self.tables = np.array(tables)  # a copy: the readout never writes the model
        self.law = int(self.tables[S_LAW])
        self.surface_z = water.surface_z
        self.root = int(self.tables[S_ROOT_BODY])
        self.n_rings, self.n_sigma = int(self.tables[S_NRING]), int(self.tables[S_NSIGMA])
        self.n_slices = int(self.tables[S_NSLICE])
        self.n_contact_slices = int(self.tables[S_NCONTACT_SLICE])
        self.has_ground = self.tables[S_GROUND] > 0.0

    def rings(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ring centres (R, 3) and skin positions and velocities (P, 3) [m, m/s] at the state
        (after ``mj_forward``, or ``mj_kinematics``, ``mj_comPos`` and ``mj_comVel``)."""
        centre = np.empty((self.n_rings, 3))
        pts = np.empty((self.n_rings, self.n_sigma, 3))
        vel = np.empty((self.n_rings, self.n_sigma, 3))
        rings.skin_points(
            self.tables, data.xpos, data.xanchor, data.xmat, data.qpos, data.cvel,
            data.subtree_com[self.root], centre, pts, vel,
        )  # fmt: skip
        return centre, pts.reshape(-1, 3), vel.reshape(-1, 3)

    def point_forces(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The points law's force (P, 3) [N] and submersion (P,) at the points x, v; zero
        force and the points below the surface under any other law."""
        if self.law != POINTS:
            return np.zeros_like(x), x[:, 2] < self.surface_z
        force = np.empty_like(x)
        wet = np.empty(x.shape[0], bool)
        rings.points_forces(self.tables, x, v, force, wet)
        return force, wet

    def _state(self, data: mujoco.MjData) -> tuple[np.ndarray, ...]:
        """The modules' lengths and the state arrays the slice samplers read."""
        lengths = np.empty(int(self.tables[S_NMODULE]))
        module_lengths(self.tables, data.qpos, lengths)
        return (lengths, data.qpos, data.qvel, data.xpos, data.xmat, data.xanchor, data.cvel,
                data.subtree_com[self.root])  # fmt: skip

    def hull(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The kernel's hull slices at the state: the results (``slices.N_SLICE_ROWS``, S, 3,
        rows ``slices.C``, ``V``, ``T``, ``OMEGA``, ``FORCE``, ``MOMENT``, ``SCAL``) and the
        chain samples (S, ``chain.SAMPLE_ROWS``, 3).

        Raises:
            custom_model.errors.KinematicsError: a slice stands vertically.
        """
        sl = np.empty((slices.N_SLICE_ROWS, self.n_slices, 3))
        smp = np.empty((self.n_slices, SAMPLE_ROWS, 3))
        info = np.zeros(2)
        st = slices.hull_slices(self.tables, *self._state(data), sl, smp, info)
        if st != slices.OK:
            raise KinematicsError(
                f"Euler singularity: slice {int(info[1])} of the hull stands vertically "
                f"(|t x z| = {info[0]:.3g} < 1e-09), outside the swimming envelope of the "
                "volume water law"
            )
        return sl, smp

    def slices(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The volume law's Trajectory slice fields at the state (``custom_model.trajectory``).

        Raises:
            custom_model.errors.KinematicsError: a slice stands vertically.
        """
        sl, _ = self.hull(data)
        return {
            "slice_centre": sl[slices.C].copy(),
            "slice_force": sl[slices.FORCE].copy(),
            "slice_moment": sl[slices.MOMENT].copy(),
            "slice_area": sl[slices.SCAL, :, 2].copy(),
            "slice_length": sl[slices.SCAL, :, 0].copy(),
        }

    def ground(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The kernel's tube contacts at the state: the results (``slices.N_CONTACT_ROWS``,
        K, 3, rows ``slices.CP``, ``CF``, ``CO``, ``CV``, ``CS``) and the slices' chain samples.

        Raises:
            custom_model.errors.KinematicsError: a contact slice stands vertically.
        """
        n_c = self.n_contact_slices
        ct = np.empty((slices.N_CONTACT_ROWS, 2 * n_c, 3))
        smp = np.empty((n_c, SAMPLE_ROWS, 3))
        info = np.zeros(2)
        st = slices.contacts(self.tables, *self._state(data), ct, smp, info)
        if st != slices.OK:
            raise KinematicsError(
                f"Euler singularity: ground contact slice {int(info[1])} stands vertically "
                f"(|t_h| = {info[0]:.3g} < 1e-09), outside the crawling envelope of the ground law"
            )
        return ct, smp

    def contacts(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The ground's Trajectory contact fields at the state (``custom_model.trajectory``).

        Raises:
            custom_model.errors.KinematicsError: a contact slice stands vertically.
        """
        ct, _ = self.ground(data)
        return {
            "contact_point": ct[slices.CP].copy(),
            "contact_normal": ct[slices.CS, :, 0].copy(),
            "contact_friction": ct[slices.CF].copy(),
        }
