"""Integrate the reference model with a stiff solver and sample it into a ``Trajectory``."""

from __future__ import annotations

from .reference import Solution, integrate_numpy
from .scenarios import Scenario
from .solver import SolverOptions
from .trajectory import Trajectory


def integrate(
    scenario: Scenario,
    options: SolverOptions | None = None,
    *,
    progress: bool = False,
    output_rate: float | None = None,
) -> Solution:
    """Integrate a scenario and return the states at the output times (see :func:`simulate`).

    Raises:
        ValueError: ``SolverOptions.path="compiled"`` and a scenario the kernels cannot run
            (the message names the option and the scenario's field).
    """
    opt = options or SolverOptions()
    if opt.path != "numpy":
        # Imported here: numba loads only when the compiled path runs.
        from .compiled import integrate_compiled, supported

        why = supported(scenario, opt)
        if why is None:
            return integrate_compiled(scenario, opt, progress=progress, output_rate=output_rate)
        if opt.path == "compiled":
            raise ValueError(f"SolverOptions.path='compiled' cannot run this scenario: {why}")
    return integrate_numpy(scenario, opt, progress=progress, output_rate=output_rate)


def simulate(
    scenario: Scenario,
    options: SolverOptions | None = None,
    *,
    progress: bool = False,
    output_rate: float | None = None,
) -> Trajectory:
    """Run a scenario on the reference model and return its trajectory.

    Args:
        scenario: what to simulate.
        options: solver options (BDF, rtol 1e-6, atol 1e-9 by default).
        progress: show a progress bar over simulated time.
        output_rate: samples per second, overriding ``scenario.output_rate`` [Hz].

    Raises:
        SimulationError: the solver failed or the state left the model's domain; the message
            names the simulated time.
    """
    sol = integrate(scenario, options, progress=progress, output_rate=output_rate)
    traj = sol.model.outputs(sol.t, sol.y)
    traj.metadata["solver"] = sol.stats.to_dict()
    return traj
