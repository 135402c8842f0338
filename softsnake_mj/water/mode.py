"""Which water and which ground act on the MuJoCo chain: the one decision every builder and
stepper reads."""

from __future__ import annotations

from typing import TYPE_CHECKING

from custom_model.params import GroundParams, WaterParams
from custom_model.water import check_supported, supported_models

if TYPE_CHECKING:
    from ..options import MjcfOptions

# WaterParams.model values the MuJoCo backend runs: the laws sampled on skin points and the
# slice law "volume" (its native approximation: docs/volume.md).
SUPPORTED_LAWS = supported_models(("skin", "hull"))
BACKEND = "mujoco"
ACTING = ("law", "native", "none")


def acting_water(water: WaterParams, options: MjcfOptions) -> str:
    """ "law", "native" or "none": how ``water``'s law acts under ``options``.

    "none" where ``water.model`` is "none" (no water in the model); otherwise
    ``options.water``, MuJoCo's way of executing the law. Every MuJoCo path (the builders, the
    stepper, ``simulate``, the dm_control physics) asks this function.

    Raises:
        custom_model.errors.UnsupportedWaterModel (a ValueError): ``water.model`` is not one
            of SUPPORTED_LAWS, with the reference's message (``check_supported``).
        ValueError: options that contradict the water (both fields named): the "native"
            water of no law, or native coefficients of the points law for another law.
    """
    check_supported(water.model, BACKEND, SUPPORTED_LAWS)
    if options.native is not None and water.model != "points":
        raise ValueError(
            "MjcfOptions.native holds the points law's native coefficients, but "
            f"WaterParams.model={water.model!r}"
        )
    if water.model == "none":
        if options.water == "native":
            raise ValueError(
                "MjcfOptions.water='native' approximates a law, but WaterParams.model='none' "
                "has none (use MjcfOptions(water='law') for no water)"
            )
        return "none"
    return options.water


def acting_ground(ground: GroundParams | None, options: MjcfOptions) -> str:
    """ "law", "native" or "none": how the scenario's ground acts under ``options``.

    Raises:
        ValueError: ``MjcfOptions.ground`` set without a ground (``Scenario.ground`` None).
    """
    if ground is None:
        if options.ground is not None:
            raise ValueError(
                f"MjcfOptions.ground={options.ground!r} has no effect: Scenario.ground is None "
                "(no ground)"
            )
        return "none"
    return options.ground or "law"
