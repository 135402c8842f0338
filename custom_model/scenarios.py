"""Scenarios: the paper's three studies (SPEC section 6) and the ``Scenario`` they are made of."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .conventions import bend_extension
from .gaits import PAPER_GAITS, Gait
from .params import GroundParams, SnakeParams, WaterParams, check_range, to_dict

DROP_HEIGHT = 0.30  # m, base height of the paper's drop study
GAIT_PERIODS = 3  # default duration of the gait studies, in gait periods


@dataclass(frozen=True)
class Scenario:
    """One simulation: robot, water, gait, duration and initial state.

    Attributes:
        name: label (the paper's studies are "drop", "gait1", "gait2").
        params, water, gait: the robot, the water and the pressures.
        duration: simulated time [s].
        q0, qd0: initial Q and Q' (6 + 2n values each; empty means zeros), in the coordinates
            of SPEC section 2: [x, y, z, alpha, beta, gamma, l11, l12, ...] [m, rad]. The
            swimming studies' q0 is the floating equilibrium of their own params and water:
            ``dataclasses.replace`` keeps it, so change those through the builders
            (``gait1(water=WaterParams(model="volume"))``: the volume law floats the snake
            13 mm lower than the points law's start).
        output_rate: samples per second of the returned trajectory [Hz] (the paper: 30).
        p0: initial actuator pressures P(0) [bar] (2n values), the state of the pressure lag
            when ``params.pressure_time_constant`` > 0 (SPEC 4c); empty: the gait's mean
            pressures (1.5 bar for gait1/gait2: the pressures q0 is the equilibrium of), or a
            function gait's pressures at t = 0. Unused when tau = 0.
        ground: the ground the body touches (SPEC 4d), or None (default: no ground, as in
            the paper's studies); with water it is the bottom of shallow water (both act).
    """

    name: str
    params: SnakeParams = field(default_factory=SnakeParams)
    water: WaterParams = field(default_factory=WaterParams)
    gait: Gait = field(default_factory=lambda: Gait.constant((0.0,) * 6, name="unactuated"))
    duration: float = 5.0
    q0: tuple[float, ...] = ()
    qd0: tuple[float, ...] = ()
    output_rate: float = 30.0
    p0: tuple[float, ...] = ()
    ground: GroundParams | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"Scenario.name must be a non-empty string, got {self.name!r}")
        check_range("Scenario", "duration", self.duration, 0.0, 1e5, low_open=True)
        check_range("Scenario", "output_rate", self.output_rate, 0.0, 1e5, low_open=True)
        n = self.params.n_dof
        for name in ("q0", "qd0"):
            value = tuple(float(v) for v in getattr(self, name)) or (0.0,) * n
            if len(value) != n:
                raise ValueError(
                    f"Scenario.{name} must have {n} values (6 base + 2 per module), "
                    f"got {len(value)}"
                )
            if not all(math.isfinite(v) for v in value):
                raise ValueError(f"Scenario.{name} must be finite, got {value}")
            object.__setattr__(self, name, value)
        _, extension = bend_extension(self.q0[6::2], self.q0[7::2], self.params.radius)
        length = self.params.rest_length + extension
        if np.any(length <= 0):
            raise ValueError(
                "Scenario.q0 gives a module of non-positive length (l_j1 + l_j2 > -2 L0 needed)"
            )
        if abs(math.cos(self.q0[4])) < 1e-3:
            raise ValueError(
                "Scenario.q0 pitch beta must stay away from +-pi/2 (Euler singularity)"
            )
        self.gait.validate(self.params.n_modules, self.params.max_pressure, self.duration)
        if self.p0:
            p0 = tuple(float(v) for v in self.p0)
            if len(p0) != self.params.n_actuators:
                raise ValueError(
                    f"Scenario.p0 must have {self.params.n_actuators} values (2 per module), "
                    f"got {len(p0)}"
                )
            for i, v in enumerate(p0):
                check_range("Scenario", f"p0[{i}]", v, 0.0, self.params.max_pressure)
            object.__setattr__(self, "p0", p0)
        if self.ground is not None:
            if not isinstance(self.ground, GroundParams):
                kind = type(self.ground).__name__
                raise ValueError(f"Scenario.ground must be None or a GroundParams, got {kind}")
            check_range(
                "GroundParams",
                "contact_radius",
                self.ground.contact_radius,
                0.0,
                self.params.radius,
                low_open=True,
            )  # fmt: skip  (two tubes at +-r side by side: a <= r)

    @property
    def initial_pressures(self) -> np.ndarray:
        """P(0) [bar] (2n,): ``p0``, else the gait's mean pressures (wave and constant gaits),
        else the function gait's pressures at t = 0."""
        n = self.params.n_modules
        if self.p0:
            return np.asarray(self.p0, float)
        if self.gait.function is None:
            return self.gait.mean_pressures(n)
        return self.gait.pressures(0.0, n, self.params.max_pressure)

    @property
    def q0_array(self) -> np.ndarray:
        return np.asarray(self.q0, float)

    @property
    def qd0_array(self) -> np.ndarray:
        return np.asarray(self.qd0, float)

    def describe(self) -> dict:
        """JSON-ready description (the metadata of a trajectory)."""
        gait = {k: v for k, v in to_dict(self.gait).items() if k != "function"}
        gait["custom_function"] = self.gait.function is not None
        return (
            {
                "name": self.name,
                "params": to_dict(self.params),
                "water": to_dict(self.water),
                "gait": gait,
                "duration": self.duration,
                "q0": list(self.q0),
                "qd0": list(self.qd0),
                "output_rate": self.output_rate,
            }
            | ({"p0": list(self.p0)} if self.p0 else {})
            | ({"ground": to_dict(self.ground)} if self.ground is not None else {})
        )


def drop(
    params: SnakeParams | None = None,
    water: WaterParams | None = None,
    duration: float = 5.0,
    height: float = DROP_HEIGHT,
) -> Scenario:
    """The paper's first study: straight, unactuated, at rest, base at z = height, dropped."""
    params = params or SnakeParams()
    water = water or WaterParams()
    q0 = np.zeros(params.n_dof)
    q0[2] = water.surface_z + height
    gait = Gait.constant((0.0,) * params.n_actuators, name="unactuated")
    return Scenario("drop", params, water, gait, duration, tuple(q0))


def gait_scenario(
    name: str,
    gait: Gait,
    params: SnakeParams | None = None,
    water: WaterParams | None = None,
    duration: float | None = None,
) -> Scenario:
    """A swimming study: start straight, at rest, at the floating equilibrium, then apply gait.

    The start is the static floating equilibrium under the gait's mean pressure (the offset A on
    every actuator), computed by :func:`custom_model.statics.floating_equilibrium` **(chosen)**:
    both actuators of a module then hold the same pressure, so the snake is straight, as SPEC
    section 6 asks, and already at the mean length the wave oscillates about.
    """
    from .statics import floating_equilibrium

    params = params or SnakeParams()
    water = water or WaterParams()
    if duration is None:
        duration = GAIT_PERIODS * gait.period
    mean = gait.mean_pressures(params.n_modules)
    common = np.repeat(0.5 * (mean[0::2] + mean[1::2]), 2)  # same pressure on both: straight
    q0 = floating_equilibrium(params, water, common)
    return Scenario(name, params, water, gait, duration, tuple(q0))


def gait1(
    params: SnakeParams | None = None,
    water: WaterParams | None = None,
    duration: float | None = None,
) -> Scenario:
    """The paper's gait 1 (delta = pi/8) for 3 periods (~37.7 s) by default."""
    return gait_scenario("gait1", PAPER_GAITS["gait1"], params, water, duration)


def gait2(
    params: SnakeParams | None = None,
    water: WaterParams | None = None,
    duration: float | None = None,
) -> Scenario:
    """The paper's gait 2 (delta = pi/3) for 3 periods (~37.7 s) by default."""
    return gait_scenario("gait2", PAPER_GAITS["gait2"], params, water, duration)


def crawl(
    gait: Gait | None = None,
    params: SnakeParams | None = None,
    ground: GroundParams | None = None,
    water: WaterParams | None = None,
    duration: float | None = None,
    name: str = "crawl",
) -> Scenario:
    """A crawling study (SPEC 4d): start straight, at rest on the ground under the gait's mean
    pressures (the static equilibrium of :func:`custom_model.statics.rest_equilibrium`, as the
    swimming studies start afloat), then apply ``gait`` (default the paper's gait 1) for 3
    periods. ``ground`` defaults to ``GroundParams()``, ``water`` to none (dry land); with
    water, the ground is the bottom of shallow water and both act."""
    from .statics import rest_equilibrium

    gait = gait or PAPER_GAITS["gait1"]
    params = params or SnakeParams()
    ground = ground or GroundParams()
    water = water or WaterParams(model="none")
    if duration is None:
        duration = GAIT_PERIODS * gait.period
    mean = gait.mean_pressures(params.n_modules)
    common = np.repeat(0.5 * (mean[0::2] + mean[1::2]), 2)  # same pressure on both: straight
    q0 = rest_equilibrium(params, water, common, ground)
    return Scenario(name, params, water, gait, duration, tuple(q0), ground=ground)


SCENARIOS = {"drop": drop, "gait1": gait1, "gait2": gait2}


def by_name(name: str, duration: float | None = None) -> Scenario:
    """One of the paper's scenarios by name, optionally with another duration [s]."""
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; choose one of {sorted(SCENARIOS)}")
    if duration is None:
        return SCENARIOS[name]()
    return SCENARIOS[name](duration=duration)
