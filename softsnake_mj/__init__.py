"""softsnake MuJoCo backend: a generated MJCF approximation of the reference snake.

model/     the MJCF generator by concern (geometry, coordinates, timestep, builders,
           scene, compile_model)
law/       the water law inside every MuJoCo step: the compiled passive callback, its tables
water/     which water acts ("law", "native", "none") and MuJoCo's native approximation
stepper    the one stepper of every path: the refined start, the split
simulate   simulate(scenario, options) -> Trajectory
physics    the dm_control Physics; suite/: the dm_control tasks; gym: Gymnasium envs
render     off-screen videos; gl: the one place MUJOCO_GL is chosen
"""

from .model import (
    build_mjcf,
    compile_model,
    qpos_from_reference,
    qvel_from_reference,
    reference_from_qpos,
)
from .options import MjcfOptions
from .simulate import simulate
from .water import NativeCoefficients, native_coefficients

__all__ = [
    "MjcfOptions",
    "NativeCoefficients",
    "build_mjcf",
    "compile_model",
    "native_coefficients",
    "qpos_from_reference",
    "qvel_from_reference",
    "reference_from_qpos",
    "simulate",
]

_LAZY = {"render_video": ("render", "render_video"), "suite": ("suite", None)}


def __getattr__(name: str):
    """``render_video`` and ``suite`` on first use: importing the package stays light (no
    OpenGL context, no dm_control, no Gymnasium)."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    module_name, attr = _LAZY[name]
    module = importlib.import_module(f".{module_name}", __name__)
    return getattr(module, attr) if attr else module
