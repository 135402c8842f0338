"""Water forces on the skin points (SPEC section 4), behind one interface.

A water model maps the world positions x (N, 3) and velocities v (N, 3) of the skin points to
the force on each point. The paper's "points" model: every point below the surface feels

    drag     S   = -1/2 C_D rho A |v| v        (magnitude 1/2 C_D rho A v^2, opposing v),
    support  F_z = max(0, -k_w (z - z_s) - c_w v_z)   (a spring-damper that never pulls);

points above the surface feel nothing. Models also give d F / d x and d F / d v, which the stiff
solver's Jacobian uses.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .params import WaterParams


@dataclass
class PointForces:
    """Forces on N points: ``force`` (N, 3) [N] and ``submerged`` (N,) bool."""

    force: np.ndarray
    submerged: np.ndarray


class WaterModel(Protocol):
    """The interface every water law implements."""

    def forces(self, x: np.ndarray, v: np.ndarray) -> PointForces: ...

    def derivatives(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """d F / d x and d F / d v, each (N, 3, 3): row i, column j is dF_i / dx_j."""
        ...


class NoWater:
    """No water at all (``WaterParams.model == "none"``): for free-flight and invariant tests."""

    def forces(self, x: np.ndarray, v: np.ndarray) -> PointForces:
        return PointForces(np.zeros_like(x), np.zeros(x.shape[0], bool))

    def derivatives(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        z = np.zeros((x.shape[0], 3, 3))
        return z, z.copy()


class PointsWater:
    """The paper's model: quadratic drag and a spring-damper support on submerged points."""

    def __init__(self, water: WaterParams) -> None:
        self.water = water
        self.drag_gain = 0.5 * water.drag_coefficient * water.density * water.point_area  # kg/m

    def forces(self, x: np.ndarray, v: np.ndarray) -> PointForces:
        w = self.water
        sub = x[:, 2] < w.surface_z
        speed = np.sqrt(np.einsum("ij,ij->i", v, v))
        force = (-self.drag_gain * speed)[:, None] * v
        support = -w.support_stiffness * (x[:, 2] - w.surface_z) - w.support_damping * v[:, 2]
        force[:, 2] += np.maximum(support, 0.0)
        force[~sub] = 0.0
        return PointForces(force, sub)

    def derivatives(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        w = self.water
        n = x.shape[0]
        sub = x[:, 2] < w.surface_z
        speed = np.sqrt(np.einsum("ij,ij->i", v, v))
        safe = np.where(speed > 0.0, speed, 1.0)
        dfdv = -self.drag_gain * (
            speed[:, None, None] * np.eye(3)[None]
            + v[:, :, None] * v[:, None, :] / safe[:, None, None]
        )
        dfdx = np.zeros((n, 3, 3))
        support = -w.support_stiffness * (x[:, 2] - w.surface_z) - w.support_damping * v[:, 2]
        active = sub & (support > 0.0)
        dfdx[active, 2, 2] = -w.support_stiffness
        dfdv[active, 2, 2] -= w.support_damping
        dfdv[~sub] = 0.0
        return dfdx, dfdv


def make_water_model(water: WaterParams) -> WaterModel:
    """The water law named by ``water.model``."""
    if water.model == "points":
        return PointsWater(water)
    if water.model == "none":
        return NoWater()
    raise NotImplementedError(
        f"WaterParams.model={water.model!r} is not implemented yet; use 'points' or 'none'"
    )
