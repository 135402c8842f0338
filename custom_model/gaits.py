"""Pressure gaits: the actuator pressures P_jk(t) in bar (SPEC section 5)."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .conventions import wave_pressures
from .params import check_range

PressureFunction = Callable[[float], Sequence[float]]


@dataclass(frozen=True)
class Gait:
    """Actuator pressures as a function of time.

    The default is the paper's serpentine wave
    ``P_jk(t) = offset + amplitude * sin(omega t + (k-1) actuator_phase + (j-1) delta)``
    (j the module from the tail, k = 1, 2 the actuator), whose defaults are the paper's
    A = 1.5 bar, omega = 0.5 rad/s, actuator_phase = pi (the two actuators antagonistic: each
    module bends; 0 puts them in phase: each module stretches, an extension wave for
    rectilinear crawling, SPEC 5). With ``ramp_time`` T > 0 the wave fades in from the mean
    pressure with a C1 envelope over [0, T] (see
    :func:`custom_model.conventions.wave_pressures`). ``Gait.constant(p)`` holds fixed pressures and
    ``Gait.from_function(f)`` takes any ``f(t) -> 2n pressures``. Pressures are checked
    against [0, max_pressure] on every evaluation: nothing is clipped silently.

    Attributes:
        amplitude: wave amplitude [bar].
        offset: mean pressure [bar].
        omega: angular frequency [rad/s].
        delta: phase lag between consecutive modules [rad].
        name: label used in reports.
        function: optional ``f(t)`` returning the 2n pressures [bar]; overrides the wave.
        constant_pressures: optional fixed pressures [bar]; overrides the wave.
        ramp_time: fade-in time T of the wave [s] (0: the paper's step start).
        actuator_phase: phase between a module's two actuators [rad] (pi: bending, the
            paper's; 0: extension).
    """

    amplitude: float = 1.5
    offset: float = 1.5
    omega: float = 0.5
    delta: float = math.pi / 8
    name: str = "serpentine"
    function: PressureFunction | None = field(default=None, compare=False)
    constant_pressures: tuple[float, ...] | None = None
    ramp_time: float = 0.0
    actuator_phase: float = math.pi

    def __post_init__(self) -> None:
        check_range("Gait", "ramp_time", self.ramp_time, 0.0, 1e5)
        check_range("Gait", "actuator_phase", self.actuator_phase, -100.0, 100.0)
        check_range("Gait", "amplitude", self.amplitude, 0.0, 100.0)
        check_range("Gait", "offset", self.offset, 0.0, 100.0)
        check_range("Gait", "omega", self.omega, 0.0, 1e4)
        check_range("Gait", "delta", self.delta, -100.0, 100.0)
        if self.function is not None and not callable(self.function):
            raise ValueError(f"Gait.function must be callable, got {self.function!r}")
        if self.constant_pressures is not None:
            for i, p in enumerate(self.constant_pressures):
                check_range("Gait", f"constant_pressures[{i}]", p, 0.0, 100.0)
        if self.ramp_time > 0.0 and not self.is_wave:
            raise ValueError(
                "Gait.ramp_time fades in the wave only; it must be 0 for a "
                "constant or function gait"
            )

    @classmethod
    def constant(cls, pressures: Sequence[float], name: str = "constant") -> Gait:
        """Fixed pressures [bar], ordered P11, P12, P21, P22, ..."""
        return cls(
            amplitude=0.0,
            offset=0.0,
            omega=0.0,
            delta=0.0,
            name=name,
            constant_pressures=tuple(float(p) for p in pressures),
        )

    @classmethod
    def from_function(cls, function: PressureFunction, name: str = "custom") -> Gait:
        """Any pressure function of time ``f(t) -> 2n pressures [bar]``."""
        return cls(amplitude=0.0, offset=0.0, omega=0.0, delta=0.0, name=name, function=function)

    @property
    def is_wave(self) -> bool:
        return self.function is None and self.constant_pressures is None

    @property
    def period(self) -> float:
        """Period of the wave 2 pi / omega [s] (inf for a non-periodic gait)."""
        if not self.is_wave or self.omega == 0.0:
            return math.inf
        return 2.0 * math.pi / self.omega

    def mean_pressures(self, n_modules: int) -> np.ndarray:
        """Time-mean pressures [bar]: the wave's offset, or the fixed pressures."""
        if self.constant_pressures is not None:
            return self._checked(np.asarray(self.constant_pressures, float), n_modules, None)
        if self.is_wave:
            return np.full(2 * n_modules, self.offset)
        raise ValueError("Gait.mean_pressures is defined for wave and constant gaits only")

    def pressures(self, t: float, n_modules: int, max_pressure: float = 3.0) -> np.ndarray:
        """The 2n pressures [bar] at time t [s], checked against [0, max_pressure]."""
        if self.constant_pressures is not None:
            p = np.asarray(self.constant_pressures, float)
        elif self.function is not None:
            p = np.asarray(self.function(float(t)), float).reshape(-1)
        else:
            # The wave stays within offset +- amplitude: checking those two bounds is enough.
            lo, hi = self.offset - self.amplitude, self.offset + self.amplitude
            if lo < -1e-12 or hi > max_pressure + 1e-12:
                self.validate(n_modules, max_pressure, 0.0)
            return self.wave(t, n_modules)
        return self._checked(p, n_modules, max_pressure, t)

    def wave(self, times: np.ndarray | float, n_modules: int) -> np.ndarray:
        """The wave's pressures [bar] at ``times`` [s], vectorised (``(*times.shape, 2n)``;
        no range check: :meth:`sampled` checks)."""
        return wave_pressures(
            times, n_modules, self.amplitude, self.offset, self.omega, self.delta,
            self.ramp_time, self.actuator_phase,
        )  # fmt: skip

    def sampled(
        self, times: np.ndarray, n_modules: int, max_pressure: float, duration: float
    ) -> np.ndarray:
        """The 2n pressures [bar] at each of ``times`` [s] (len(times), 2n), checked against
        [0, max_pressure] as a run over [0, duration] [s] is: the one rule both backends sample
        a gait's commands by (a wave vectorised, fixed pressures tiled, a function called)."""
        times = np.asarray(times, float)
        if self.constant_pressures is not None:
            return np.tile(self.pressures(0.0, n_modules, max_pressure), (len(times), 1))
        if self.is_wave:
            self.validate(n_modules, max_pressure, duration)
            return self.wave(times, n_modules)
        return np.array([self.pressures(float(t), n_modules, max_pressure) for t in times])

    def pressure_bounds(self) -> tuple[float, float]:
        """Smallest and largest pressure the wave reaches [bar] (wave and constant gaits)."""
        if self.constant_pressures is not None:
            return min(self.constant_pressures), max(self.constant_pressures)
        return self.offset - self.amplitude, self.offset + self.amplitude

    def validate(self, n_modules: int, max_pressure: float, duration: float) -> None:
        """Check the gait for a robot of n modules over [0, duration] before a run starts."""
        if self.constant_pressures is not None and len(self.constant_pressures) != 2 * n_modules:
            raise ValueError(
                f"Gait.constant_pressures needs {2 * n_modules} values (2 per module), "
                f"got {len(self.constant_pressures)}"
            )
        if self.function is None:
            lo, hi = self.pressure_bounds()
            if lo < -1e-12 or hi > max_pressure + 1e-12:
                raise ValueError(
                    f"Gait '{self.name}' reaches pressures [{lo:g}, {hi:g}] bar; allowed "
                    f"[0, {max_pressure:g}] bar (need offset - amplitude >= 0 and "
                    "offset + amplitude <= max_pressure)"
                )
        else:
            for t in np.linspace(0.0, duration, 101):
                self.pressures(float(t), n_modules, max_pressure)

    def _checked(
        self, p: np.ndarray, n_modules: int, max_pressure: float | None, t: float = 0.0
    ) -> np.ndarray:
        if p.shape != (2 * n_modules,):
            raise ValueError(
                f"Gait '{self.name}' gives {p.size} pressures at t={t:g} s; "
                f"the robot has {2 * n_modules} actuators"
            )
        if not np.all(np.isfinite(p)):
            raise ValueError(f"Gait '{self.name}' gives a non-finite pressure at t={t:g} s: {p}")
        hi = np.inf if max_pressure is None else max_pressure + 1e-12
        if np.any(p < -1e-12) or np.any(p > hi):
            i = int(np.argmax((p < -1e-12) | (p > hi)))
            raise ValueError(
                f"Gait '{self.name}' pressure P{i // 2 + 1}{i % 2 + 1} = {p[i]:g} bar at "
                f"t={t:g} s is outside the allowed range [0, {max_pressure:g}] bar"
            )
        return p


def paper_gait(delta: float, name: str) -> Gait:
    """The paper's wave with A = 1.5 bar, omega = 0.5 rad/s and module phase lag delta."""
    return Gait(amplitude=1.5, offset=1.5, omega=0.5, delta=delta, name=name)


GAIT1 = paper_gait(math.pi / 8, "gait1")
GAIT2 = paper_gait(math.pi / 3, "gait2")
# The paper's gaits by name: the one lookup the scenarios, policies and searches use.
PAPER_GAITS: dict[str, Gait] = {g.name: g for g in (GAIT1, GAIT2)}


def paper_gait_by_name(name: str) -> Gait:
    """The paper's gait ``name`` ("gait1" or "gait2").

    Raises:
        ValueError: not one of the paper's gaits (the message lists them).
    """
    if name not in PAPER_GAITS:
        raise ValueError(f"unknown paper gait {name!r}; choose one of {sorted(PAPER_GAITS)}")
    return PAPER_GAITS[name]
