"""The one table of water laws, and the one check that a backend can run a law.

``WATER_LAWS`` maps every ``WaterParams.model`` name to its law class (None: not implemented
yet), the samples it needs ("skin" points or "hull" slices, see :mod:`.base`) and its code, the
integer by which every compiled path (the reference's kernels, MuJoCo's step) dispatches to the
law's compiled form. Backends decide what they run with :func:`supported_models` and reject the
rest with :func:`check_supported`, so a model no backend can run fails with the same message
everywhere.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from ..errors import UnsupportedWaterModel
from ..params import WATER_MODELS, WaterParams
from .base import SAMPLE_KINDS, SliceWaterLaw, WaterLaw
from .none import NoWater
from .points import PointsLaw
from .volume import VolumeLaw


@dataclass(frozen=True)
class WaterLawInfo:
    """One row of :data:`WATER_LAWS`.

    Attributes:
        law: the law class, made as ``law(water)`` (point laws) or ``law(water, gravity)``
            (slice laws, see :func:`make_water_law`); None while the model is not implemented.
        samples: what the law is evaluated at: "skin" (points) or "hull" (slices).
        code: the law's number in the compiled dispatch (distinct per law).
        summary: one line for listings.
    """

    law: type | None
    samples: str
    code: int
    summary: str

    def __post_init__(self) -> None:
        if self.samples not in SAMPLE_KINDS:
            raise ValueError(
                f"WaterLawInfo.samples must be one of {SAMPLE_KINDS}, got {self.samples!r}"
            )


WATER_LAWS: dict[str, WaterLawInfo] = {
    "points": WaterLawInfo(PointsLaw, "skin", 1, "the paper's drag and support on skin points"),
    "none": WaterLawInfo(NoWater, "skin", 0, "no water (free flight)"),
    "volume": WaterLawInfo(VolumeLaw, "hull", 2, "buoyancy and drag per hull slice (SPEC 4b)"),
}
assert tuple(WATER_LAWS) == WATER_MODELS, "WATER_LAWS must list every WaterParams.model"
assert len({i.code for i in WATER_LAWS.values()}) == len(WATER_LAWS), "codes must be distinct"


def supported_models(samples: Iterable[str] = ("skin",)) -> tuple[str, ...]:
    """Implemented models whose samples are among ``samples`` (what a backend can feed)."""
    kinds = tuple(samples)
    return tuple(
        name for name, info in WATER_LAWS.items() if info.law is not None and info.samples in kinds
    )


def unsupported_message(model: str, supported: Iterable[str]) -> str:
    """The text of the error for ``model`` on a backend that runs ``supported``."""
    names = " or ".join(repr(m) for m in supported) or "no model"
    if model not in WATER_LAWS:
        return f"WaterParams.model must be one of {WATER_MODELS}, got {model!r}"
    if WATER_LAWS[model].law is None:
        return f"WaterParams.model={model!r} is not implemented yet; use {names}"
    return f"WaterParams.model={model!r} is not available on this backend; use {names}"


def check_supported(model: str, backend: str, supported: Iterable[str]) -> None:
    """Raise :class:`~custom_model.errors.UnsupportedWaterModel` (a ValueError) if ``model`` is
    not in ``supported``, the models ``backend`` runs.

    The message depends on the model and the supported list only, never on the backend's
    name, so every backend words the same refusal alike; the name is on the exception's
    ``backend`` attribute.
    """
    supported = tuple(supported)
    if model not in supported:
        raise UnsupportedWaterModel(unsupported_message(model, supported), model, backend)


def make_water_law(
    water: WaterParams,
    *,
    gravity: float | None = None,
    samples: Iterable[str] = ("skin",),
    backend: str = "reference",
) -> WaterLaw | SliceWaterLaw:
    """The law named by ``water.model``, if its samples are among ``samples``.

    Point laws are made as ``law(water)``; slice laws ("hull": "volume") as
    ``law(water, gravity)``, the buoyancy needing the robot's g [m/s^2]. By default only point
    laws are made (what a skin-point backend can feed); the reference asks for both.

    Raises:
        UnsupportedWaterModel: the model has no implemented law of those samples.
        ValueError: a slice law without ``gravity``.
    """
    check_supported(water.model, backend, supported_models(samples))
    info = WATER_LAWS[water.model]
    if info.samples == "hull":
        if gravity is None:
            raise ValueError(f"the {water.model!r} water law needs gravity (SnakeParams.gravity)")
        return info.law(water, gravity)
    return info.law(water)
