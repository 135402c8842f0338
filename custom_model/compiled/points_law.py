"""The compiled "points" water law (SPEC 4) on one skin point: its force and its derivatives.

The numpy :class:`custom_model.water.points.PointsLaw` is the specification and the test oracle;
these kernels are the law's one compiled form, called by the reference's right-hand side and
Newton matrix (:mod:`custom_model.compiled.water`) and by MuJoCo's step
(:mod:`softsnake_mj.law.kernel`). For a point below the surface z_s at height z moving at v:

    F   = -g |v| v + max(0, s) e_z,     s = -k_w (z - z_s) - c_w v_z     (g = 1/2 C_D rho A)

and, the law being a sum of symmetric rank-one terms, its derivatives are

    dF/dv = a I + b v v^T + c e_z e_z^T,   dF/dx = k e_z e_z^T,
    a = -g |v|,  b = -g / |v| (0 at rest),  c = -c_w and k = -k_w while s > 0 (else 0).

Callers test the point's height against the surface first (points above it feel nothing). The
kernels compile with numpy's error model, as every kernel MuJoCo's callback calls (a callback
cannot raise): the one division, by |v|, is guarded.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from numba import njit


class PointsCoeffs(NamedTuple):
    """The law's coefficients: drag_gain g = 1/2 C_D rho A [kg/m], support_stiffness k_w
    [N/m], support_damping c_w [N s/m], surface_z z_s [m] (``PointsLaw``'s attributes)."""

    drag_gain: float
    support_stiffness: float
    support_damping: float
    surface_z: float


def points_coeffs(law) -> PointsCoeffs:  # noqa: ANN001 (a PointsLaw)
    """The kernels' coefficients of a numpy ``PointsLaw`` (its attributes, as floats)."""
    return PointsCoeffs(
        float(law.drag_gain),
        float(law.support_stiffness),
        float(law.support_damping),
        float(law.surface_z),
    )


@njit(cache=True, error_model="numpy")
def points_force(
    drag_gain: float, stiffness: float, damping: float, surface_z: float, z: float,
    v0: float, v1: float, v2: float,
) -> tuple[float, float, float]:  # fmt: skip
    """The force (f0, f1, f2) [N] on a submerged point at height z [m] moving at v [m/s];
    ``damping`` is the support's c_w [N s/m] as applied (MuJoCo's step may scale it)."""
    speed = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    g = -drag_gain * speed
    support = -stiffness * (z - surface_z) - damping * v2
    return g * v0, g * v1, g * v2 + max(support, 0.0)


@njit(cache=True, error_model="numpy")
def points_gains(
    drag_gain: float, stiffness: float, damping: float, surface_z: float, z: float,
    v0: float, v1: float, v2: float,
) -> tuple[float, float, float, float]:  # fmt: skip
    """The derivatives' gains (a, b, c, k) of a submerged point (module docstring):
    dF/dv = a I + b v v^T + c e_z e_z^T and dF/dx = k e_z e_z^T."""
    speed = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    a = -drag_gain * speed
    b = -drag_gain / speed if speed > 0.0 else 0.0
    active = -stiffness * (z - surface_z) - damping * v2 > 0.0
    return a, b, -damping if active else 0.0, -stiffness if active else 0.0
