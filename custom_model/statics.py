"""Static equilibria: the pose at rest under given pressures, afloat or on the ground (the start
of the gait and crawl studies)."""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from .dynamics import SnakeDynamics
from .errors import EquilibriumError
from .params import GroundParams, SnakeParams, WaterParams
from .skin import keel_rows, ring_sigma
from .water.volume import hull_section

__all__ = ["EquilibriumError", "floating_equilibrium", "rest_equilibrium"]


def _start_height(params: SnakeParams, water: WaterParams, ground: GroundParams | None) -> float:
    """A first guess of the base height [m]: where the acting law alone would carry the
    weight (the keel rows' springs, the hull's displaced volume), or the tubes just touching
    the ground, whichever is higher."""
    z = -float("inf")
    if water.model == "points":
        n_rings = water.n_rings(params.n_modules)
        n_low = keel_rows(water).size
        depth = params.weight / max(water.support_stiffness * n_rings * n_low, 1e-9)
        z = water.surface_z - params.radius * np.sin(ring_sigma(water)).min() - depth
    elif water.model == "volume":
        target = params.module_mass / (water.density * params.rest_length)
        d = np.linspace(-water.hull_radius, water.hull_radius, 2001)
        depth = d[np.searchsorted(hull_section(d, water.hull_radius).area, target)]
        z = water.surface_z - depth - water.hull_offset
    if ground is not None:
        z = max(z, ground.ground_z + ground.contact_radius)
    return z


def rest_equilibrium(
    params: SnakeParams,
    water: WaterParams,
    pressures: np.ndarray,
    ground: GroundParams | None = None,
    x: float = 0.0,
    y: float = 0.0,
    heading: float = 0.0,
    tol: float = 1e-10,
) -> np.ndarray:
    """Q at rest where gravity, elasticity, pressure, the water's support and the ground's
    normal forces balance (at rest the friction and every damping vanish).

    The horizontal position (x, y) and heading alpha are neutral (any value is an equilibrium)
    and are fixed to the given values; the height, pitch, roll and the 2n extensions are solved
    for by least squares on the static generalised forces, to a residual below ``tol`` [N].

    Raises:
        EquilibriumError: nothing carries the body (no water and no ground), or no pose meets
            ``tol``.
    """
    if water.model == "none" and ground is None:
        raise EquilibriumError(
            "no equilibrium at rest without water (WaterParams.model='none') or a ground"
        )
    dyn = SnakeDynamics(params, water, ground=ground)
    p = np.asarray(pressures, float)
    n = params.n_dof
    free = np.r_[2, 4, 5, 6:n]
    q = np.zeros(n)
    q[0], q[1], q[3] = x, y, heading
    q[6:] = params.pressure_gain * p / params.stiffness
    q[2] = _start_height(params, water, ground)
    zero_v = np.zeros(n)

    def residual(u: np.ndarray) -> np.ndarray:
        qq = q.copy()
        qq[free] = u
        return dyn.evaluate(qq, zero_v, p).h[free]

    sol = least_squares(residual, q[free], xtol=1e-15, ftol=1e-15, gtol=1e-15, method="lm")
    q[free] = sol.x
    res = np.abs(residual(sol.x)).max()
    if not np.isfinite(res) or res > tol:
        raise EquilibriumError(f"equilibrium at rest not found: residual {res:.3g} N > {tol:g} N")
    return q


def floating_equilibrium(
    params: SnakeParams,
    water: WaterParams,
    pressures: np.ndarray,
    x: float = 0.0,
    y: float = 0.0,
    heading: float = 0.0,
    tol: float = 1e-10,
) -> np.ndarray:
    """Q at rest where gravity, elasticity, pressure and water support balance.

    The horizontal position (x, y) and heading alpha are neutral (any value is an equilibrium)
    and are fixed to the given values; the height, pitch, roll and the 2n extensions are solved
    for by least squares on the static generalised forces, to a residual below ``tol`` [N].
    """
    if water.model == "none":
        raise EquilibriumError("no floating equilibrium without water (WaterParams.model='none')")
    return rest_equilibrium(params, water, pressures, None, x, y, heading, tol)
