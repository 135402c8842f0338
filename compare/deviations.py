"""Documented deviations: where a MuJoCo water mode cannot follow the reference by design.

A deviation names a water mode (``Report.mode``), a scenario and the metrics that the mode's
physics cannot meet there, with the measured cause. A report that fails *only* those metrics is
shown as DEVIATION (the report and the page say which metrics and why) instead of FAIL; any
other failing metric still fails it, and the metrics keep their tolerances and verdicts. Nothing
here moves a tolerance: it records what issue 12 allows for the native drop ("a measured,
documented deviation that the report shows as such") and issue 13 asks of the volume law's
native variant ("its deviations measured and written down").
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Deviation:
    """A MuJoCo water mode's known, measured departure from the reference on one scenario."""

    mode: str  # Report.mode, e.g. "native"
    scenario: str  # Scenario.name, e.g. "drop"
    metrics: tuple[str, ...]
    why: str
    doc: str  # where the measurement is written down


DEVIATIONS: tuple[Deviation, ...] = (
    Deviation(
        "native",
        "drop",
        ("head_max", "tail_max", "com_max", "water_fz_rms"),
        "MuJoCo's fluid model has no free surface: the lumped drag spheres act in the air too, "
        "so the falling snake reaches the water at ~1 m/s instead of 2.4 m/s and lands late "
        "(its float and its swimming are unaffected).",
        "docs/mujoco.md, 'Water models'",
    ),
    Deviation(
        "volume/native",
        "drop",
        ("head_rms", "head_max", "tail_rms", "tail_max", "com_rms", "com_max", "water_fz_rms"),
        "MuJoCo's fluid model has no free surface: the volume law's inertia-box drag acts in "
        "the air too and holds the fall near its ~0.3 m/s terminal speed, so the snake lands at "
        "~0.6 s instead of 0.27 s; the float afterwards agrees (depth to 1 um). The boxes' "
        "drag is larger than the points' drag spheres, so the late landing also moves the RMS "
        "of the paths over the 5 s.",
        "docs/volume.md, 'The native approximation'",
    ),
)


def deviation_of(mode: str, scenario: str, failed: list[str]) -> Deviation | None:
    """The deviation that covers every one of ``failed`` for ``mode`` on ``scenario``, if any
    (None also when nothing failed)."""
    if not failed:
        return None
    for d in DEVIATIONS:
        if d.mode == mode and d.scenario == scenario and set(failed) <= set(d.metrics):
            return d
    return None
