"""Physical parameters of the snake and the water: the one source of truth (SPEC section 1).

Every other part of the project, the MuJoCo model included, is derived from these frozen
dataclasses. All quantities are SI; pressures are in bar.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any


def check_range(
    owner: str,
    name: str,
    value: Any,
    low: float | None = None,
    high: float | None = None,
    *,
    low_open: bool = False,
    high_open: bool = False,
    integer: bool = False,
) -> None:
    """Raise a ValueError naming ``owner.name`` and its allowed range if ``value`` is outside it."""
    lo = "-inf" if low is None else f"{low:g}"
    hi = "inf" if high is None else f"{high:g}"
    left = "(" if low_open or low is None else "["
    right = ")" if high_open or high is None else "]"
    allowed = f"{left}{lo}, {hi}{right}"
    kind = "an integer" if integer else "a finite number"
    if integer:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{owner}.{name} must be {kind} in {allowed}, got {value!r}")
    else:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{owner}.{name} must be {kind} in {allowed}, got {value!r}")
        if not math.isfinite(value):
            raise ValueError(f"{owner}.{name} must be {kind} in {allowed}, got {value!r}")
    bad_low = low is not None and (value <= low if low_open else value < low)
    bad_high = high is not None and (value >= high if high_open else value > high)
    if bad_low or bad_high:
        raise ValueError(f"{owner}.{name} must be in {allowed}, got {value!r}")


@dataclass(frozen=True)
class SnakeParams:
    """The robot: ``n_modules`` soft modules, each bent and extended by two McKibben actuators.

    Attributes (SI units, pressure in bar):
        n_modules: number of soft modules (tail = module 1, head = module n).
        rest_length: unactuated actuator length L0 [m].
        radius: distance r of actuators and skin from the neutral axis [m].
        module_mass: mass of one module [kg].
        stiffness: elastic stiffness K of one actuator [N/m].
        damping: viscous damping eta of one actuator [N s/m].
        max_pressure: largest allowed supply pressure [bar].
        free_extension: actuator extension at ``max_pressure`` with no load [m].
        gravity: gravitational acceleration g [m/s^2], acting along world -z.
        pressure_time_constant: tau [s] of the first-order lag of every actuator's pressure
            behind its command, dP/dt = (P_cmd - P) / tau (SPEC 4c); 0 (the paper's): the
            commanded pressures act at once.
    """

    n_modules: int = 3
    rest_length: float = 0.15
    radius: float = 0.0125
    module_mass: float = 0.1
    stiffness: float = 1900.0
    damping: float = 90.0
    max_pressure: float = 3.0
    free_extension: float = 0.065
    gravity: float = 9.81
    pressure_time_constant: float = 0.0

    def __post_init__(self) -> None:
        o = "SnakeParams"
        check_range(o, "n_modules", self.n_modules, 1, 50, integer=True)
        check_range(o, "rest_length", self.rest_length, 0.0, 10.0, low_open=True)
        check_range(o, "radius", self.radius, 0.0, self.rest_length, low_open=True)
        check_range(o, "module_mass", self.module_mass, 0.0, 1e3, low_open=True)
        check_range(o, "stiffness", self.stiffness, 0.0, 1e7, low_open=True)
        check_range(o, "damping", self.damping, 0.0, 1e6)
        check_range(o, "max_pressure", self.max_pressure, 0.0, 100.0, low_open=True)
        # An actuator may not more than double its length: the modal series is validated to there.
        check_range(o, "free_extension", self.free_extension, 0.0, self.rest_length)
        check_range(o, "gravity", self.gravity, 0.0, 100.0)
        check_range(o, "pressure_time_constant", self.pressure_time_constant, 0.0, 100.0)

    @property
    def pressure_gain(self) -> float:
        """k_p [N/bar]: force per bar, so that K l = k_p P at rest (SPEC 1, chosen: linear)."""
        return self.stiffness * self.free_extension / self.max_pressure

    @property
    def n_actuators(self) -> int:
        return 2 * self.n_modules

    @property
    def n_dof(self) -> int:
        """Generalised coordinates: 6 of the floating base plus two extensions per module."""
        return 6 + self.n_actuators

    @property
    def total_mass(self) -> float:
        return self.n_modules * self.module_mass

    @property
    def weight(self) -> float:
        """n m g [N]."""
        return self.total_mass * self.gravity


WATER_MODELS = ("points", "none", "volume")
# The fields only one law reads (SPEC 1 and 4b); the others (surface, density, the skin grid
# of the outputs) every law shares. A law's field set away from its default under another law
# would be ignored: WaterParams rejects it.
LAW_FIELDS: dict[str, tuple[str, ...]] = {
    "points": ("drag_coefficient", "point_area", "support_stiffness", "support_damping"),
    "volume": (
        "hull_radius",
        "hull_offset",
        "normal_drag_coefficient",
        "tangential_drag_coefficient",
        "heave_damping",
        "roll_damping",
        "slices_per_module",
    ),  # fmt: skip
    "none": (),
}


@dataclass(frozen=True)
class WaterParams:
    """The water and its law of force on the skin points (SPEC section 4).

    Attributes:
        surface_z: height of the free surface [m]; water is below.
        density: rho [kg/m^3].
        drag_coefficient: C_D [-] (chosen: 1.0; the paper gives no value).
        point_area: area A represented by one skin point [m^2] (the paper: 1 cm^2).
        xi_points_per_module: rings of skin points per module; 10 n + 1 rings in all.
        n_sigma: skin points around each ring.
        support_stiffness: k_w [N/m] per submerged point (chosen).
        support_damping: c_w [N s/m] per submerged point (chosen).
        model: "points" (the paper's), "none" (no water) or "volume" (SPEC 4b).
        hull_radius: R [m] of the circular hull of every cross-section ("volume" only; the
            fields below too; all chosen, SPEC 4b): 0.02 floats the snake about half submerged.

    The fields of one law (``LAW_FIELDS``: drag_coefficient, point_area, support_stiffness and
    support_damping of "points"; the hull's of "volume") must keep their defaults under another
    ``model``, which would not read them: a ValueError names both fields.
        hull_offset: e [m], the hull centre above the neutral axis (gives the roll stiffness).
        normal_drag_coefficient: C_n [-] of lateral and heave drag (a cylinder in cross-flow).
        tangential_drag_coefficient: C_t [-] of the drag along the body (skin friction).
        heave_damping: c_v [N s/m^3] per unit waterline width and length (wave radiation).
        roll_damping: c_r [N m s/m] per metre of hull, scaled by the submerged fraction.
        slices_per_module: slices of the backbone per module on which the law is evaluated.
    """

    surface_z: float = 0.0
    density: float = 1000.0
    drag_coefficient: float = 1.0
    point_area: float = 1e-4
    xi_points_per_module: int = 10
    n_sigma: int = 10
    support_stiffness: float = 100.0
    support_damping: float = 1.0
    model: str = "points"
    hull_radius: float = 0.02
    hull_offset: float = 0.004
    normal_drag_coefficient: float = 1.0
    tangential_drag_coefficient: float = 0.02
    heave_damping: float = 200.0
    roll_damping: float = 6e-4
    slices_per_module: int = 20

    def __post_init__(self) -> None:
        o = "WaterParams"
        check_range(o, "surface_z", self.surface_z, -1e3, 1e3)
        check_range(o, "density", self.density, 0.0, 1e5)
        check_range(o, "drag_coefficient", self.drag_coefficient, 0.0, 100.0)
        check_range(o, "point_area", self.point_area, 0.0, 1.0)
        check_range(o, "xi_points_per_module", self.xi_points_per_module, 1, 1000, integer=True)
        check_range(o, "n_sigma", self.n_sigma, 3, 1000, integer=True)
        check_range(o, "support_stiffness", self.support_stiffness, 0.0, 1e7)
        check_range(o, "support_damping", self.support_damping, 0.0, 1e6)
        check_range(o, "hull_radius", self.hull_radius, 0.0, 1.0, low_open=True)
        check_range(o, "hull_offset", self.hull_offset, 0.0, self.hull_radius)
        check_range(o, "normal_drag_coefficient", self.normal_drag_coefficient, 0.0, 100.0)
        check_range(o, "tangential_drag_coefficient", self.tangential_drag_coefficient, 0, 100)
        check_range(o, "heave_damping", self.heave_damping, 0.0, 1e7)
        check_range(o, "roll_damping", self.roll_damping, 0.0, 1e3)
        check_range(o, "slices_per_module", self.slices_per_module, 1, 1000, integer=True)
        if self.model not in WATER_MODELS:
            raise ValueError(f"WaterParams.model must be one of {WATER_MODELS}, got {self.model!r}")
        for law, names in LAW_FIELDS.items():
            if law == self.model:
                continue
            for name in names:
                value = getattr(self, name)
                if value != _WATER_DEFAULTS[name]:
                    raise ValueError(
                        f"WaterParams.{name}={value!r} is a field of the {law!r} law, which "
                        f"WaterParams.model={self.model!r} does not read (keep its default "
                        f"{_WATER_DEFAULTS[name]!r}, or set model={law!r})"
                    )

    def n_rings(self, n_modules: int) -> int:
        return self.xi_points_per_module * n_modules + 1

    def n_points(self, n_modules: int) -> int:
        """Number of skin points: (10 n + 1) rings of n_sigma points (310 for the paper)."""
        return self.n_rings(n_modules) * self.n_sigma


_WATER_DEFAULTS = {f.name: f.default for f in fields(WaterParams)}


@dataclass(frozen=True)
class GroundParams:
    """A flat rigid ground the body touches with its two actuator tubes (SPEC 4d).

    Attributes (SI units; all chosen, SPEC 4d):
        ground_z: height of the ground plane [m]; below the water's surface it is a shallow
            bottom (both laws act and add), with ``WaterParams(model="none")`` dry land.
        stiffness: k_g [N/m per metre of body], half on each tube: a resting straight body
            sinks lambda g / k_g (0.27 mm at the defaults, lambda the mass per length).
        damping: c_g [N s/m per metre of body], half on each tube (~48 % of the bounce's
            critical damping).
        damping_depth: delta_s [m]: the damping fades in over the first delta_s of
            penetration, delta / (delta + delta_s), so the force has no jump at contact.
        mu_forward, mu_backward, mu_lateral: sliding friction toward the head, toward the
            tail and sideways [-] (snake skin on cloth, Hu, Nirody, Scott and Shelley, PNAS
            2009).
        slip_speed: v_s [m/s] regularising Coulomb friction: continuous through zero slip.
        contact_radius: a [m], the tubes' radius (the McKibben actuators').
        slices_per_module: slices per module the contact is evaluated on (midpoints).
    """

    ground_z: float = -0.05
    stiffness: float = 2e4
    damping: float = 100.0
    damping_depth: float = 2e-4
    mu_forward: float = 0.11
    mu_backward: float = 0.14
    mu_lateral: float = 0.20
    slip_speed: float = 2e-3
    contact_radius: float = 0.006
    slices_per_module: int = 20

    def __post_init__(self) -> None:
        o = "GroundParams"
        check_range(o, "ground_z", self.ground_z, -1e3, 1e3)
        check_range(o, "stiffness", self.stiffness, 0.0, 1e9, low_open=True)
        check_range(o, "damping", self.damping, 0.0, 1e7)
        check_range(o, "damping_depth", self.damping_depth, 0.0, 1.0, low_open=True)
        for name in ("mu_forward", "mu_backward", "mu_lateral"):
            check_range(o, name, getattr(self, name), 0.0, 10.0)
        check_range(o, "slip_speed", self.slip_speed, 0.0, 10.0, low_open=True)
        check_range(o, "contact_radius", self.contact_radius, 0.0, 1.0, low_open=True)
        check_range(o, "slices_per_module", self.slices_per_module, 1, 1000, integer=True)

    def slice_xi(self, n_modules: int) -> tuple:
        """Global xi (n S,) of the contact slices' midpoints and their weights (n S,): ds =
        weight L_j (the volume law's midpoint rule, ``VolumeLaw.slice_xi``)."""
        import numpy as np

        s = self.slices_per_module
        local = (np.arange(s) + 0.5) / s
        xi = (np.arange(n_modules)[:, None] + local[None, :]).reshape(-1)
        return xi, np.full(xi.size, 1.0 / s)


def to_dict(obj: Any) -> dict[str, Any]:
    """Plain-dict view of a parameter dataclass (for JSON metadata)."""
    return {f.name: getattr(obj, f.name) for f in fields(obj)}
