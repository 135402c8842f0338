"""The "native" water's MuJoCo coefficients, derived from the water law in one place.

How MuJoCo's clamped actuators and ellipsoid fluid model reproduce the points law's support
and drag (and what they cannot) is derived in ``docs/mujoco.md`` ("Water models").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from custom_model.params import WaterParams
from custom_model.water import PointsLaw

DRAG_SPHERE_RADIUS = 1e-3  # m
# The drag geom is a vertical needle, not a sphere: an ellipsoid of semi-axes
# (a / sqrt(r), a sqrt(r), a / sqrt(r)) in the link's frame (y up) projects pi a^2 for any
# horizontal motion, the sphere's area, and pi a^2 / r for a vertical one. MuJoCo's fluid
# has no free surface; a vertical drag acts on a falling snake in the air, where the law
# has none (docs/mujoco.md, "Water models"). VERTICAL_DRAG_FRACTION is 1 / r: the smallest
# tried at which the drop stays stable under every integrator (the projected area changes
# from pi a^2 / r to pi a^2 as a vertical motion tilts by 1 / r, a steep velocity
# derivative for the implicit ones: at 1/30 and 1/100 implicitfast and discrete diverged).
VERTICAL_DRAG_FRACTION = 0.1


def drag_semi_axes(radius: float) -> np.ndarray:
    """Semi-axes (lateral, up, along) [m] of the drag needle of equivalent radius ``radius``
    [m]: horizontal projected area pi radius^2, vertical VERTICAL_DRAG_FRACTION times it."""
    root = math.sqrt(VERTICAL_DRAG_FRACTION)
    return np.array([radius * root, radius / root, radius * root])


@dataclass(frozen=True)
class NativeCoefficients:
    """MuJoCo parameters of the native water derived from the points law.

    Attributes:
        drag_sphere_radius: equivalent radius a of the fluid-drag needles [m]: their
            horizontal projected area is pi a^2 (``drag_semi_axes``).
        blunt_drag: ellipsoid-model C_blunt = C_D A / (2 pi a^2) [-].
        support_stiffness, support_damping: k_w [N/m] and c_w [N s/m] per point.
    """

    drag_sphere_radius: float
    blunt_drag: float
    support_stiffness: float
    support_damping: float

    def __post_init__(self) -> None:
        # (name, low, high, low open): zero drag and zero damping are meaningful (no drag, an
        # undamped float) and come from WaterParams that allow them; the rest must be positive.
        limits = (
            ("drag_sphere_radius", 0.0, 0.1, True),
            ("blunt_drag", 0.0, 1e9, False),
            ("support_stiffness", 0.0, 1e7, True),
            ("support_damping", 0.0, 1e6, False),
        )
        for name, lo, hi, lo_open in limits:
            value = getattr(self, name)
            ok = isinstance(value, (int, float)) and not isinstance(value, bool)
            ok = ok and math.isfinite(value) and (value > lo if lo_open else value >= lo)
            ok = ok and value <= hi
            if not ok:
                left = "(" if lo_open else "["
                raise ValueError(
                    f"NativeCoefficients.{name} must be a finite number in "
                    f"{left}{lo:g}, {hi:g}], got {value!r}"
                )


def native_coefficients(water: WaterParams) -> NativeCoefficients:
    """The native water's coefficients, read from the points law's object for ``water``.

    MuJoCo's blunt drag on an ellipsoid is rho C_blunt A_proj |v| v (no 1/2), A_proj = pi a^2
    for the needle moving with any horizontal component, so C_blunt = C_D A / (2 pi a^2) per
    point gives the law's 1/2 C_D rho A |v| v (a vertical fall: 1 / r of it); the support
    actuators keep the law's k_w, c_w (``docs/mujoco.md``, "Water models").
    """
    law = PointsLaw(water)  # the law the native water approximates, whatever water.model says
    a = DRAG_SPHERE_RADIUS
    return NativeCoefficients(
        drag_sphere_radius=a,
        blunt_drag=law.drag_coefficient * law.point_area / (2 * np.pi * a * a),
        support_stiffness=law.support_stiffness,
        support_damping=law.support_damping,
    )


def water_coefficients(water: WaterParams, options) -> NativeCoefficients:
    """The native water's coefficients under ``options`` (a ``MjcfOptions``): its ``native``
    field if given (the cross-validation's fitted values), else :func:`native_coefficients`."""
    return options.native if options.native is not None else native_coefficients(water)
