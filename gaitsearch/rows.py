"""One gait's row of a results folder: :class:`SweepRow`, its key and its file order.

Columns (``COLUMNS``, the field order, also the order of ``results.csv`` and of every JSON row):
delta [rad], omega [rad/s], amplitude and offset [bar], actuator_phase [rad], duration and
period [s], then the :class:`~gaitsearch.measures.Measures` (speed [m/s], speed_bl [body
lengths/s], heading [deg], heading_drift [deg per period], water forces [N]), empty for a failed
run, and the error text. A row of a results folder written without the actuator_phase column
reads as the paper's bending wave (pi), and the key of a bending wave has no actuator phase in
it, so such folders still resume.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .config import SweepConfig
from .grid import BENDING, GaitPoint, num
from .measures import Measures


@dataclass(frozen=True)
class SweepRow:
    """A gait, how it ran and what it gave (None results when ``status`` is "failed")."""

    backend: str
    options: str
    label: str
    delta: float
    omega: float
    amplitude: float
    offset: float
    actuator_phase: float
    duration: float
    period: float
    status: str
    speed: float | None = None
    speed_bl: float | None = None
    heading: float | None = None
    heading_drift: float | None = None
    water_force_xy: float | None = None
    water_force_z: float | None = None
    error: str = ""

    @classmethod
    def of(
        cls,
        point: GaitPoint,
        config: SweepConfig,
        measures: Measures | None,
        error: str = "",
    ) -> SweepRow:
        """The row of ``point`` run with ``config``: "ok" with ``measures``, else "failed"."""
        results = {} if measures is None else dataclasses.asdict(measures)
        return cls(
            **identity(point, config),
            status="ok" if measures is not None else "failed",
            **results,
            error=error,
        )

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SweepRow:
        """A row from its JSON record (a KeyError if a column is missing; a record without
        ``actuator_phase`` is the paper's bending wave)."""
        values = OPTIONAL | {k: data[k] for k in COLUMNS if k in data}
        return cls(**{k: values[k] for k in COLUMNS})

    def to_dict(self) -> dict[str, Any]:
        """The JSON record, columns in file order."""
        return dataclasses.asdict(self)

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def point(self) -> GaitPoint:
        return GaitPoint(self.delta, self.omega, self.amplitude, self.offset, self.actuator_phase)

    @property
    def key(self) -> str:
        """Identity: backend, options, the gait parameters and the duration (the actuator
        phase only where it is not the paper's pi, so bending waves keep the keys of folders
        written without it)."""
        fields = [self.backend, self.options]
        fields += [num(getattr(self, k)) for k in ("delta", "omega", "amplitude", "offset")]
        fields.append(num(self.duration))
        if num(self.actuator_phase) != num(BENDING):
            fields.append(f"actuator_phase={num(self.actuator_phase)}")
        return "|".join(fields)

    def sort_key(self) -> tuple:
        """Stable file order: backend, options, omega, amplitude, offset, delta, actuator
        phase, duration."""
        values = (
            self.omega, self.amplitude, self.offset, self.delta, self.actuator_phase,
            self.duration,
        )  # fmt: skip
        return (self.backend, self.options, *(float(v) for v in values))


COLUMNS = tuple(f.name for f in dataclasses.fields(SweepRow))
# Columns a record may lack (a folder of sweeps that did not record them), with the value that
# such a record stands for.
OPTIONAL = {"actuator_phase": BENDING}
RESULT_COLUMNS = tuple(f.name for f in dataclasses.fields(Measures))


def identity(point: GaitPoint, config: SweepConfig) -> dict[str, Any]:
    """The columns that say which gait ran how (a ValueError if the duration is too short)."""
    return {
        "backend": config.backend,
        "options": config.options_text(),
        "label": point.label,
        "delta": point.delta,
        "omega": point.omega,
        "amplitude": point.amplitude,
        "offset": point.offset,
        "actuator_phase": point.actuator_phase,
        "duration": float(config.duration_for(point)),
        "period": point.period,
    }


def point_key(point: GaitPoint, config: SweepConfig) -> str:
    """The key of the row ``point`` will have under ``config``."""
    return SweepRow.of(point, config, None).key
