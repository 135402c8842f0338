"""The errors every backend raises (no solver import: ``softsnake_mj`` uses them too)."""

from __future__ import annotations


class SimulationError(RuntimeError):
    """The integration failed or diverged; ``t`` is the simulated time where it happened [s]."""

    def __init__(self, message: str, t: float) -> None:
        super().__init__(f"simulation failed at t = {t:.6g} s: {message}")
        self.t = t


class KinematicsError(ValueError):
    """A pose outside the model's domain (Euler singularity, bend beyond the series' range)."""


class EquilibriumError(RuntimeError):
    """The static equilibrium could not be found."""


class UnsupportedWaterModel(ValueError, NotImplementedError):
    """A backend cannot run the water law ``WaterParams.model`` names.

    A ``ValueError`` (the parameter is invalid for this backend) that is also a
    ``NotImplementedError`` (the law is not implemented there).
    ``model`` and ``backend`` are the names involved; the message is the same on every backend
    (see :func:`custom_model.water.check_supported`).
    """

    def __init__(self, message: str, model: str, backend: str) -> None:
        super().__init__(message)
        self.model = model
        self.backend = backend
