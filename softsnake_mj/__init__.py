"""softsnake MuJoCo backend: a generated MJCF approximation of the reference snake."""

from .mjcf import build_mjcf, qpos_from_reference, qvel_from_reference, reference_from_qpos
from .options import MjcfOptions
from .simulate import simulate

__all__ = [
    "MjcfOptions",
    "build_mjcf",
    "qpos_from_reference",
    "qvel_from_reference",
    "reference_from_qpos",
    "simulate",
]
