"""The MuJoCo backend's run statistics (``Trajectory.metadata["solver"]``)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from custom_model.stats import RunStats


@dataclass(frozen=True, kw_only=True)
class MujocoStats(RunStats):
    """Statistics of one MuJoCo run.

    Attributes:
        timestep: the physics step [s].
        steps_per_s: physics steps per wall-clock second [1/s].
        links_per_module, water, coupling, integrator, actuation, root: the ``MjcfOptions``
            that ran (water: the acting water, :func:`softsnake_mj.water.acting_water`).
    """

    timestep: float
    steps_per_s: float
    links_per_module: int
    water: str
    coupling: str
    integrator: str
    actuation: str
    root: str

    def to_dict(self) -> dict[str, Any]:
        """The keys of ``metadata["solver"]`` in the order reports have always had."""
        return {
            "wall_s": self.wall_s,
            "realtime_factor": self.realtime_factor,
            "timestep": self.timestep,
            "n_steps": self.n_steps,
            "steps_per_s": self.steps_per_s,
            "links_per_module": self.links_per_module,
            "water": self.water,
            "coupling": self.coupling,
            "integrator": self.integrator,
            "actuation": self.actuation,
            "root": self.root,
            **self.extra,
        }
