"""Documented deviations: where a MuJoCo water mode cannot follow the reference by design.

A deviation names a water mode (``Report.mode``), a scenario and the metrics that the mode's
physics cannot meet there, with the measured cause. A report that fails *only* those metrics is
shown as DEVIATION (the report and the page say which metrics and why) instead of FAIL; any
other failing metric still fails it, and the metrics keep their tolerances and verdicts. Nothing
here moves a tolerance: it records, measured, where a native water departs from the law by
design (a native drop's splash, the native volume variant's gait 2), so that the report shows
it as such.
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
        ("water_fz_rms",),
        "MuJoCo's fluid model has no free surface. The drag needles keep a tenth of the law's "
        "drag for a vertical motion (the fraction at which every integrator stays stable), so "
        "the falling snake meets a little drag in the air, where the law has none, and little "
        "in the splash, where the law's drag of the wet points is ten times larger: it lands "
        "on time (paths within tolerance) but its water force differs over the splash.",
        "docs/mujoco.md, 'Water models'",
    ),
    Deviation(
        "volume/native",
        "drop",
        ("water_fz_rms",),
        "MuJoCo's fluid model has no free surface, so the native variant keeps only a few per "
        "cent of the law's quadratic heave drag (a drag box's third area; the law's heave area "
        "would act in the air too and hold the fall near 0.3 m/s): the snake falls and lands "
        "as the reference does (paths within tolerance), but after the splash it sinks deeper "
        "and bounces once before it floats at the reference's depth (to 1e-11 m), and the "
        "little drag it has acts in the air: the water force differs over the first second.",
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
