"""The suite's scene: the generator's scene with tracking cameras, a textured water surface
(or, on dry land, the generator's carpet floor alone), a target marker and a CoM-velocity
sensor added.

Built from the same pieces as :func:`softsnake_mj.build_mjcf` (the robot tree, the scene around
it) with a :class:`~softsnake_mj.model.scene.SceneStyle` for the look, then extended with new
elements only; nothing of the physics changes: the added geoms neither collide nor carry mass
and sensors only read the state.

Cameras (``CAMERAS``):
    "top", "side": track the snake's centre of mass (MuJoCo ``mode="trackcom"`` on the world
    body, whose subtree CoM is the snake's: the target is massless) from TOP_OFFSET and
    SIDE_OFFSET [m], with a world-fixed orientation, so the snake stays in view while it
    swims or crawls; "fixed_top" and "fixed_side": the generator's world cameras, renamed. On
    dry land (a ground, ``WaterParams(model="none")``) the generator draws no water surface,
    so the cameras see the carpet floor (``softsnake_mj.model.scene.ground_floor``) and the
    scene carries no water grid texture.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from custom_model.kinematics import R0
from custom_model.params import GroundParams, SnakeParams, WaterParams

from ..model.assemble import model_tree
from ..model.compile import resolve
from ..model.geometry import chain_geometry
from ..model.scene import SceneStyle
from ..model.xmlfmt import to_text
from ..options import MjcfOptions

CAMERAS = ("top", "side", "fixed_top", "fixed_side")
TOP_OFFSET = (0.0, 0.0, 0.75)  # m from the CoM: 0.62 m x 0.83 m of water in view at 4:3
SIDE_OFFSET = (0.0, -0.75, 0.25)  # m from the CoM, looking at it slightly from above
TARGET_RADIUS = 0.03  # m, radius of the *_to_target marker disc (its reward's bound)
HIDDEN_GROUP = 4  # sites and tendons: not drawn by default (MuJoCo shows groups 0-2)
# No multisampling and an opaque water surface: on Mesa's CPU renderer 2x MSAA doubles the
# frame's CPU time and a translucent surface adds half (docs/suite.md, "Rendering").
OFFSCREEN_SAMPLES = 0
# Squares of 0.1 m: the grid shows the snake moving under a tracking camera.
WATER_MATERIAL = {"texture": "water_grid", "texrepeat": "50 50", "rgba": "1 1 1 1"}
# Dry land draws no water surface; its (unused) material then needs no texture.
DRY_WATER_MATERIAL = {"rgba": "0.2 0.45 0.8 1"}
MIN_OFFSCREEN = (1280, 720)
# dm_control's reward visualisation (``visualize_reward=True``) blends each of these materials
# between its "_default" and "_highlight" colours by reward^4: the body is "self", the head
# "effector" and the target disc "target" (dm_control.suite.base._set_reward_colors).
REWARD_MATERIALS = {
    "self": ("0.85 0.45 0.2 1", "0.3 0.8 0.3 1"),
    "effector": ("0.9 0.6 0.2 1", "0.4 0.9 0.4 1"),
    "target": ("0.2 0.9 0.3 0.9", "0.9 0.9 0.2 0.9"),
}


def _look_axes(offset: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World x and y axes of a camera at ``offset`` from its target looking at it (MuJoCo
    cameras look along their -z), with the image x axis along world +x."""
    back = offset / np.linalg.norm(offset)  # camera z axis
    x = np.array([1.0, 0.0, 0.0])
    x = x - back * (x @ back)
    x /= np.linalg.norm(x)
    return x, np.cross(back, x)


def _f(values: np.ndarray) -> str:
    return " ".join(f"{float(v):.12g}" for v in np.ravel(values))


def tracking_cameras(world: ET.Element, com0: np.ndarray) -> None:
    """Cameras "top" and "side" at their offsets from the CoM ``com0`` of qpos0 [m]."""
    for name, offset in (("top", TOP_OFFSET), ("side", SIDE_OFFSET)):
        offset = np.asarray(offset, float)
        x, y = _look_axes(offset)
        attrs = {"name": name, "mode": "trackcom", "pos": _f(com0 + offset)}
        ET.SubElement(world, "camera", attrs, xyaxes=_f(np.concatenate([x, y])), fovy="45")


def target_marker(world: ET.Element, z: float) -> None:
    """The swim_to_target and crawl_to_target disc at height ``z`` [m] (the water surface or
    the ground): a mocap body (after the snake, so the links keep the body ids the generator
    gave them) that tasks move per episode through ``data.mocap_pos``."""
    mark = ET.SubElement(world, "body", name="target", mocap="true", pos=_f([0, 0, z]))
    ET.SubElement(
        mark,
        "geom",
        name="target",
        type="cylinder",
        size=f"{TARGET_RADIUS} 0.001",
        contype="0",
        conaffinity="0",
        group="0",
        mass="0",
        material="target",
    )


def _extras(
    root: ET.Element, com0: np.ndarray, target_z: float, target: bool, water_grid: bool
) -> None:
    """What the suite adds to the scene: texture (``water_grid``: where water is drawn), reward
    materials, cameras, target, render quality, sensor."""
    asset = ET.SubElement(root, "asset")
    for name, (default, highlight) in REWARD_MATERIALS.items():
        ET.SubElement(asset, "material", name=name, rgba=default)
        ET.SubElement(asset, "material", name=f"{name}_default", rgba=default)
        ET.SubElement(asset, "material", name=f"{name}_highlight", rgba=highlight)
    # The body's capsules wear "self" (the suite's scene only; the generator's keep "skin").
    for geom in root.iter("geom"):
        if geom.get("material") == "skin":
            geom.set("material", "self")
    if water_grid:
        ET.SubElement(
            asset,
            "texture",
            name="water_grid",
            type="2d",
            builtin="checker",
            rgb1="0.16 0.38 0.62",
            rgb2="0.22 0.46 0.72",
            width="256",
            height="256",
            mark="edge",
            markrgb="0.5 0.7 0.9",
        )
    world = ET.SubElement(root, "worldbody")
    tracking_cameras(world, com0)
    if target:
        target_marker(world, target_z)
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "quality", offsamples=str(OFFSCREEN_SAMPLES))
    ET.SubElement(visual, "headlight", ambient="0.35 0.35 0.35", diffuse="0.5 0.5 0.5")
    sensor = ET.SubElement(root, "sensor")
    ET.SubElement(sensor, "subtreelinvel", name="com_velocity", body="link0")


def scene_xml(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions | None = None,
    *,
    ground: GroundParams | None = None,
    target: bool = False,
    offscreen: tuple[int, int] = MIN_OFFSCREEN,
) -> str:
    """The suite's MJCF of the snake of ``build_mjcf(params, water, options, ground=ground)``.

    Args:
        ground: the ground (SPEC 4d) or None; with ``WaterParams(model="none")`` dry land,
            drawn as the generator's carpet with no water surface.
        target: add the ``target`` marker (a disc at the origin on the water, or on the
            ground where there is no water).
        offscreen: the smallest off-screen buffer (width, height) [px] to allow.
    """
    options = options or MjcfOptions()
    dt = resolve(params, water, options, ground)
    size = tuple(max(a, b) for a, b in zip(offscreen, MIN_OFFSCREEN, strict=True))
    dry = ground is not None and water.model == "none"  # the generator draws no water
    style = SceneStyle("fixed_", DRY_WATER_MATERIAL if dry else WATER_MATERIAL, "0", size)
    root = model_tree(
        params, water, options, dt, ground=ground, style=style, marker_group=HIDDEN_GROUP
    )
    geo = chain_geometry(params, water, options.links_per_module)
    com0 = R0 @ np.array([0.0, 0.0, geo.straight_com()])  # the tail sits at the origin
    target_z = ground.ground_z if dry else water.surface_z
    _extras(root, com0, target_z, target, water_grid=not dry)
    return to_text(root)
