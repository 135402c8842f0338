"""Water forces on the body (SPEC 4), behind one interface both backends call.

- :mod:`.base`: the interface (``WaterLaw`` for point laws, ``SliceWaterLaw`` for slice laws,
  ``PointForces``, ``WetSamples``, ``SliceForces``).
- :mod:`.points`: the paper's law, ``PointsLaw``; :mod:`.none`: ``NoWater``; :mod:`.volume`:
  the hull slices' law of SPEC 4b, ``VolumeLaw``.
- :mod:`.registry`: ``WATER_LAWS``, ``make_water_law``, ``check_supported``.

These numpy laws are the specification and the test oracle; their one compiled form each is
``custom_model.compiled.points_law`` and ``.volume_law``.
"""

from __future__ import annotations

from ..errors import UnsupportedWaterModel
from .base import SAMPLE_KINDS, PointForces, SliceForces, SliceWaterLaw, WaterLaw, WetSamples
from .none import NoWater
from .points import PointsLaw
from .registry import (
    WATER_LAWS,
    WaterLawInfo,
    check_supported,
    make_water_law,
    supported_models,
    unsupported_message,
)
from .volume import VolumeLaw

__all__ = [
    "SAMPLE_KINDS",
    "WATER_LAWS",
    "NoWater",
    "PointForces",
    "PointsLaw",
    "VolumeLaw",
    "SliceForces",
    "SliceWaterLaw",
    "UnsupportedWaterModel",
    "WaterLaw",
    "WaterLawInfo",
    "WetSamples",
    "check_supported",
    "make_water_law",
    "supported_models",
    "unsupported_message",
]
