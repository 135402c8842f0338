"""The scene around the robot: a light, two world cameras and the water plane.

As MuJoCo Menagerie's ``scene.xml`` includes its robot, the scene either includes the robot's
file (``<include file=...>``, the committed ``models/``) or wraps the robot's tree in place of
that include (:func:`build_mjcf`'s self-contained text); both compile to the same model.
Callers that want more (the suite's tracking cameras, target and look) add elements to the
returned tree; nothing here is patched afterwards.
"""

from __future__ import annotations

import copy
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from custom_model.params import GroundParams, WaterParams

from .native_ground import GROUND_GEOM, ground_contacts
from .xmlfmt import vec

LIGHT_NAME = "sun"


@dataclass(frozen=True)
class SceneStyle:
    """How the scene looks (nothing here changes the physics).

    Attributes:
        camera_prefix: prepended to the world cameras' names ("side", "top").
        water_material: attributes of the ``water`` material.
        surface_group: visual group of the water plane (3: hidden by default).
        offscreen: off-screen buffer (width, height) [px].
    """

    camera_prefix: str = ""
    water_material: dict[str, str] = field(default_factory=lambda: {"rgba": "0.2 0.45 0.8 0.35"})
    surface_group: str = "3"
    offscreen: tuple[int, int] = (1280, 720)


def water_surface(world: ET.Element, water: WaterParams, group: str) -> ET.Element:
    """The water plane at the surface, visual only: no water mode collides with it (the
    native support is made of actuators, ``softsnake_mj.model.native``)."""
    surface = ET.SubElement(world, "geom", name="water_surface", type="plane", size="5 5 0.1")
    surface.set("pos", vec(0, 0, water.surface_z))
    surface.set("material", "water")
    surface.set("group", group)
    surface.set("contype", "0")
    surface.set("conaffinity", "0")
    return surface


def ground_floor(world: ET.Element, asset: ET.Element, ground: GroundParams) -> None:
    """The ground plane at ``ground_z``, drawn as a carpet (a woven texture of random marks).
    It collides with nothing on its own: where MuJoCo's native contacts act, the explicit
    pairs of :func:`softsnake_mj.model.native_ground.ground_contacts` touch it with the tubes;
    where the ground law acts at every step it is visual only."""
    ET.SubElement(
        asset, "texture", name="carpet", type="2d", builtin="flat", width="512", height="512",
        rgb1="0.55 0.36 0.27", rgb2="0.47 0.3 0.22", mark="random", random="0.35",
        markrgb="0.36 0.22 0.16",
    )  # fmt: skip
    ET.SubElement(asset, "material", name="carpet", texture="carpet", texrepeat="12 12")
    floor = ET.SubElement(world, "geom", name=GROUND_GEOM, type="plane", size="5 5 0.1")
    floor.set("pos", vec(0, 0, ground.ground_z))
    floor.set("material", "carpet")
    floor.set("contype", "0")
    floor.set("conaffinity", "0")


def scene_tree(
    robot: ET.Element | str,
    water: WaterParams,
    mode: str,
    style: SceneStyle | None = None,
    ground: GroundParams | None = None,
    ground_mode: str = "none",
) -> ET.Element:
    """The scene around ``robot``: a file name to include, or the robot's tree to wrap.

    Args:
        robot: the robot's MJCF file (relative to the scene's folder) or its tree.
        water: the water (surface height).
        mode: the acting water (:func:`softsnake_mj.water.acting_water`).
        style: the look (default :class:`SceneStyle`).
        ground: the ground, drawn as a carpet at its height (None: none);
            ``ground_mode`` its acting mode (``acting_ground``: "native" adds MuJoCo's
            contacts of the robot's tubes with it, which needs the robot's tree).

    Raises:
        ValueError: the native ground with a robot given by its file name.
    """
    style = style or SceneStyle()
    if isinstance(robot, str):
        root = ET.Element("mujoco", model=f"{robot.removesuffix('.xml')} scene")
        ET.SubElement(root, "include", file=robot)
    else:
        root = ET.Element("mujoco", model=robot.get("model", "soft_snake"))
        root.extend(copy.deepcopy(list(robot)))
    visual = ET.SubElement(root, "visual")
    width, height = style.offscreen
    ET.SubElement(visual, "global", offwidth=str(width), offheight=str(height))
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "material", name="water", **style.water_material)
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name=LIGHT_NAME, pos="0 0 3", dir="0 0 -1", directional="true")
    if ground is None or water.model != "none":  # dry land shows the carpet alone
        water_surface(world, water, style.surface_group)
    if ground is not None:
        ground_floor(world, asset, ground)
        if ground_mode == "native":
            if isinstance(robot, str):
                raise ValueError(
                    "ground_mode='native' calibrates its contacts on the robot's tree; "
                    f"got the robot file name {robot!r}"
                )
            ground_contacts(root, robot, ground)
    prefix = style.camera_prefix
    ET.SubElement(
        world, "camera", name=f"{prefix}side", pos="0.22 -1.2 0.45", xyaxes="1 0 0 0 0.35 1"
    )
    ET.SubElement(world, "camera", name=f"{prefix}top", pos="0.22 0 1.3", xyaxes="1 0 0 0 1 0")
    return root
