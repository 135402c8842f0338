"""The one table of simulation backends (as scipy's ``solve_ivp`` ``METHODS``).

``BACKENDS`` maps a backend's name to a :class:`Backend`: how it runs a ``Scenario`` and which
MuJoCo water modes (``MjcfOptions.water``) it can be asked for (the ground paths,
``MjcfOptions.ground``, are :data:`MJ_GROUNDS`). The command line, the paper job,
``compare.report`` and ``gaitsearch`` all dispatch through :func:`run`, and every choice list of
backends or compared water modes is read from here, so a new backend is one row of this table.

Which *law* of water acts is ``WaterParams.model`` of the scenario (the same on every backend,
checked by ``custom_model``); the MuJoCo water (``MjcfOptions.water``) only says how MuJoCo
executes it ("law": the law itself at every physics step; "native": MuJoCo's built-ins
approximating it).

Importing this module imports neither backend: each runner imports its simulator on first use,
so that ``softsnake --help`` stays quick.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from custom_model.scenarios import Scenario
    from custom_model.trajectory import Trajectory
    from softsnake_mj.options import MjcfOptions

# The MuJoCo waters the cross-validation compares with the reference (MjcfOptions.water).
MJ_WATERS = ("law", "native")
# The MuJoCo ground paths it compares on the ground (MjcfOptions.ground, SPEC 4d): the ground
# law at every step, or MuJoCo's own soft contacts.
MJ_GROUNDS = ("law", "native")


@dataclass(frozen=True)
class Backend:
    """One simulator.

    Attributes:
        name: the key of ``BACKENDS`` and the ``Trajectory.backend`` it returns.
        description: one line for the command line's help.
        waters: the MuJoCo water modes it takes (``MjcfOptions.water``); empty for a backend
            that takes no MuJoCo options.
        runner: ``runner(scenario, options, progress) -> Trajectory``; ``options`` is
            ``MjcfOptions`` or None (the backend's defaults).
    """

    name: str
    description: str
    waters: tuple[str, ...]
    runner: Callable[[Scenario, MjcfOptions | None, bool], Trajectory]

    @property
    def takes_options(self) -> bool:
        """Whether the backend runs with ``MjcfOptions``."""
        return bool(self.waters)


def _run_reference(scenario: Scenario, options: MjcfOptions | None, progress: bool) -> Trajectory:
    if options is not None:
        raise ValueError("the reference backend takes no MjcfOptions")
    from custom_model import simulate

    return simulate(scenario, progress=progress)


def _run_mujoco(scenario: Scenario, options: MjcfOptions | None, progress: bool) -> Trajectory:
    from softsnake_mj.simulate import simulate

    return simulate(scenario, options, progress=progress)


BACKENDS: dict[str, Backend] = {
    "reference": Backend(
        "reference", "the modal-Lagrangian reference model (custom_model)", (), _run_reference
    ),
    "mujoco": Backend(
        "mujoco", "the MJCF chain approximation on MuJoCo (softsnake_mj)", MJ_WATERS, _run_mujoco
    ),
}
BACKEND_NAMES = tuple(BACKENDS)


def get(name: str) -> Backend:
    """The backend called ``name``; a ValueError listing the choices otherwise."""
    try:
        return BACKENDS[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown backend {name!r}; choose one of {BACKEND_NAMES}") from None


def run(
    name: str,
    scenario: Scenario,
    options: MjcfOptions | None = None,
    *,
    progress: bool = False,
) -> Trajectory:
    """Simulate ``scenario`` on the backend ``name`` (``options``: MuJoCo's, None: defaults)."""
    return get(name).runner(scenario, options, progress)


def run_timed(
    name: str,
    scenario: Scenario,
    options: MjcfOptions | None = None,
    *,
    progress: bool = False,
) -> tuple[Trajectory, float]:
    """:func:`run` and its wall time [s]."""
    backend = get(name)
    start = time.perf_counter()
    traj = backend.runner(scenario, options, progress)
    return traj, time.perf_counter() - start


def run_mujoco_or_diverge(
    scenario: Scenario, options: MjcfOptions | None = None
) -> tuple[Trajectory | None, str | None, float]:
    """One MuJoCo run of a study that records a divergence instead of stopping: the
    trajectory (None where it diverged), the ``SimulationError``'s message (None where it
    did not) and the wall time [s]."""
    from custom_model.errors import SimulationError

    start = time.perf_counter()
    try:
        traj, error = run("mujoco", scenario, options), None
    except SimulationError as exc:
        traj, error = None, str(exc)
    return traj, error, time.perf_counter() - start
