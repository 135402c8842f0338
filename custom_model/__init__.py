"""softsnake reference model: the paper's modal-Lagrangian soft snake (numpy/scipy only)."""

from . import scenarios
from .gaits import GAIT1, GAIT2, Gait
from .params import SnakeParams, WaterParams
from .scenarios import Scenario
from .simulate import SimulationError, SolverOptions, integrate, simulate
from .trajectory import Trajectory

__all__ = [
    "GAIT1",
    "GAIT2",
    "Gait",
    "Scenario",
    "SimulationError",
    "SnakeParams",
    "SolverOptions",
    "Trajectory",
    "WaterParams",
    "integrate",
    "scenarios",
    "simulate",
]
