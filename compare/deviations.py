"""Documented deviations: where a MuJoCo water or ground mode cannot follow the reference by
design.

A deviation names a water mode (``Report.mode``), a scenario and the metrics that the mode's
physics cannot meet there, with the measured cause. A report that fails *only* those metrics is
shown as DEVIATION (the report and the page say which metrics and why) instead of FAIL; any
other failing metric still fails it, and the metrics keep their tolerances and verdicts. Nothing
here moves a tolerance: it records, measured, where a native water departs from the law by
design (a native drop's splash, the native volume variant's gait 2, the native ground's
landing, its symmetric friction on the anisotropic crawls and its fixed contact shares on the
isotropic extension wave), so that the report shows it as such.
"""

from __future__ import annotations

from dataclasses import dataclass

from .crawl import CRAWL_STUDIES, ISO_SUFFIX, PREFIX, isotropic, wave_of


@dataclass(frozen=True)
class Deviation:
    """A MuJoCo water mode's known, measured departure from the reference on one scenario."""

    mode: str  # Report.mode, e.g. "native", "ground/native"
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
    Deviation(
        "ground/native",
        "crawl_drop",
        ("ground_fz_rms",),
        "MuJoCo's soft contact damper cannot fade in with depth: the native contacts take the "
        "law's damping at the resting depth (0.57 of c_g), where the law's grows towards c_g "
        "over the impact's millimetres. The native body lands on time and rests at the law's "
        "depth (paths within tolerance, the rest to 1e-9 m), but it rebounds once (about 5.6 W "
        "in one 30 Hz sample, then airborne in the next) where the law's landing is damped "
        "out, so the normal force differs over the landing.",
        "docs/native-ground.md, 'What MuJoCo cannot express'",
    ),
)


# The metrics that the friction law moves: every path, the speed and direction, the friction's
# total. The shape (bend, extension) follows the pressures and the normal force the weight, so a
# native crawl that fails those is no deviation of the friction: it fails.
FRICTION_METRICS = (
    "head_rms",
    "head_max",
    "tail_rms",
    "tail_max",
    "com_rms",
    "com_max",
    "heading_rms",
    "speed_error",
    "swimming_heading",
    "ground_fxy_rms",
)
ANISOTROPIC_FRICTION = (
    "MuJoCo's contact friction is symmetric in each tangent direction: the native contacts "
    "take one coefficient along the tube, the mean of the law's mu_forward and mu_backward "
    "(softsnake_mj.model.native_ground.native_friction), so a slip towards the head meets the "
    "friction of a slip towards the tail. The law's snake skin grips a slip tail first "
    "(mu_backward 0.14) harder than one head first (mu_forward 0.11), and a crawl's thrust is "
    "made of such asymmetries: an extension wave ratchets on it alone, a serpentine wave's "
    "axial slip is biased by it. The native path cannot crawl as the law does on these "
    "studies by design; it is judged on the isotropic studies, where its friction is the law's."
)


def _crawl_deviations() -> tuple[Deviation, ...]:
    """The native ground on every anisotropic crawl (``compare.crawl``)."""
    return tuple(
        Deviation(
            "ground/native",
            name,
            FRICTION_METRICS,
            ANISOTROPIC_FRICTION,
            "docs/ground.md, 'Crawl studies'",
        )
        for name in CRAWL_STUDIES
        if wave_of(name) is not None and not isotropic(name)
    )


# The isotropic extension wave crawls by the load's travelling shift alone.
EXTENSION_LOAD = (
    "The law's contacts carry k_g per metre of their slice's current length (ds = L_j / 20), "
    "so a module that extends, and is longer, carries more of the weight, and one that "
    "contracts carries less. On isotropic friction the extension wave crawls only by this "
    "travelling shift of load. MuJoCo's contact parameters are model constants: each native "
    "contact keeps its link's share at half the free extension, whatever the module's length. "
    "Measured: the reference with every contact's share held equal crawls 5e-5 mm/s instead "
    "of 0.101 mm/s; the native at a tenth of its friction rows' added mass crawls 1e-4 mm/s, at "
    "1/1110 s and 1/4440 s alike."
)
DEVIATIONS += _crawl_deviations() + (
    Deviation(
        "ground/native",
        f"{PREFIX}extension{ISO_SUFFIX}",
        ("speed_error",),
        EXTENSION_LOAD,
        "docs/native-ground.md, 'The extension wave: the load shift'",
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
