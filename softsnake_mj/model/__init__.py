"""The MuJoCo model of the snake, by concern.

geometry     the link chain (ChainGeometry): bodies, masses, where the skin sits
coordinates  qpos/qvel <-> the reference's Q, Q'
controls     which actuators take a control (the pressures, first)
rest         the rest shape the chain must take (its discretisation error)
timestep     stability limit and the default step
defaults     the MJCF <default> classes
robot        the robot's MJCF sections; native: the native water's sites, geoms, actuators
scene        light, cameras and water plane around (including or wrapping) the robot
compile      build_mjcf, robot_mjcf, scene_mjcf, compile_model, models/ regeneration
"""

from .compile import (
    build_mjcf,
    compile_model,
    default_models,
    model_paths,
    prepare,
    robot_mjcf,
    scene_mjcf,
    strip_added_mass,
)
from .controls import full_controls, pressure_count
from .coordinates import qpos_from_reference, qvel_from_reference, reference_from_qpos
from .geometry import ChainGeometry, chain_geometry, mid_extension
from .rest import rest_shape_prediction, tendon_chords
from .robot import coupling_gains
from .scene import SceneStyle
from .timestep import derive_timestep, stability_limit

__all__ = [
    "ChainGeometry",
    "SceneStyle",
    "build_mjcf",
    "chain_geometry",
    "compile_model",
    "coupling_gains",
    "default_models",
    "derive_timestep",
    "full_controls",
    "mid_extension",
    "model_paths",
    "prepare",
    "pressure_count",
    "qpos_from_reference",
    "qvel_from_reference",
    "reference_from_qpos",
    "rest_shape_prediction",
    "robot_mjcf",
    "scene_mjcf",
    "stability_limit",
    "strip_added_mass",
    "tendon_chords",
]
