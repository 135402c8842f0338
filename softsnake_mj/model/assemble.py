"""The whole model's tree: the robot wrapped in its scene, for a given step."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import mujoco

from custom_model.params import GroundParams, SnakeParams, WaterParams

from ..options import MjcfOptions
from ..water.coefficients import NativeCoefficients, water_coefficients
from ..water.mode import acting_ground, acting_water
from .hull_native import HullNative, hull_native
from .robot import robot_tree
from .scene import SceneStyle, scene_tree
from .xmlfmt import to_text


def native_water(
    params: SnakeParams, water: WaterParams, options: MjcfOptions
) -> NativeCoefficients | HullNative | None:
    """What the native water puts on the chain: the points law's coefficients, the volume
    law's ``HullNative``, or None where the native water does not act."""
    if acting_water(water, options) != "native":
        return None
    if water.model == "volume":  # its own sites and drag bodies (model.hull_native)
        return hull_native(params, water, options)
    return water_coefficients(water, options)


def model_tree(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    timestep: float,
    *,
    ground: GroundParams | None = None,
    style: SceneStyle | None = None,
    marker_group: int | None = None,
) -> ET.Element:
    """Robot and scene as one tree at ``timestep`` [s]."""
    native = native_water(params, water, options)
    robot = robot_tree(
        params, water, options, timestep, native, ground=ground, marker_group=marker_group
    )
    return scene_tree(
        robot, water, acting_water(water, options), style, ground, acting_ground(ground, options)
    )


def probe_model(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    timestep: float,
    ground: GroundParams | None = None,
) -> mujoco.MjModel:
    """The compiled model at ``timestep`` (MuJoCo's own preparation only): what the step is
    derived from (masses, tendons and the support do not depend on the step)."""
    tree = model_tree(params, water, options, timestep, ground=ground)
    return mujoco.MjModel.from_xml_string(to_text(tree))
