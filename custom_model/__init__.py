"""softsnake reference model: the paper's modal-Lagrangian soft snake (numpy, scipy, numba)."""

from . import scenarios
from .errors import SimulationError
from .gaits import GAIT1, GAIT2, Gait
from .params import GroundParams, SnakeParams, WaterParams
from .scenarios import Scenario
from .simulate import integrate, simulate
from .solver import SolverOptions
from .trajectory import Trajectory

__all__ = [
    "GAIT1",
    "GAIT2",
    "Gait",
    "GroundParams",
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
