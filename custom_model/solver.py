"""The reference integrator's options (no solver imported here)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .dynamics import DEFAULT_QUADRATURE
from .kinematics import DEFAULT_SERIES_TERMS

METHODS = ("BDF", "Radau", "LSODA")
# SolverOptions.path: "auto" the compiled kernels where they run the scenario, else the numpy
# oracle; "compiled" the kernels only; "numpy" the oracle only.
PATHS = ("auto", "compiled", "numpy")
COMPILED_METHOD = "BDF"  # the one method the compiled integrator implements


@dataclass(frozen=True)
class SolverOptions:
    """Options of the reference integrator.

    Attributes:
        method: "BDF" (default; the counterpart of MATLAB's ode15s), "Radau" or "LSODA".
        rtol, atol: solver tolerances (SPEC: 1e-6, 1e-9).
        n_quad: Gauss-Legendre nodes per module for the mass integrals.
        series_terms: terms of the modal series.
        analytic_jacobian: give the solver the approximate analytic Jacobian (else finite
            differences by scipy).
        max_step: largest solver step [s].
        path: "auto" (default: the numba kernels and compiled BDF of ``custom_model.compiled``
            wherever they can run the scenario, docs/reference-speed.md, else the numpy path),
            "compiled" (the kernels only: BDF with the analytic Jacobian; a scenario they
            cannot run, ``Gait.from_function`` or a pressure lag, is an error) or "numpy"
            (the numpy model under scipy's ``solve_ivp``: the readable specification and test
            oracle). ``metadata["solver"]["path"]`` says which ran.

    Raises:
        ValueError: a field out of range, or ``path="compiled"`` with a method or Jacobian the
            compiled integrator does not have (the message names both fields).
    """

    method: str = "BDF"
    rtol: float = 1e-6
    atol: float = 1e-9
    n_quad: int = DEFAULT_QUADRATURE
    series_terms: int = DEFAULT_SERIES_TERMS
    analytic_jacobian: bool = True
    max_step: float = math.inf
    path: str = "auto"

    def __post_init__(self) -> None:
        if self.path not in PATHS:
            raise ValueError(f"SolverOptions.path must be one of {PATHS}, got {self.path!r}")
        if self.method not in METHODS:
            raise ValueError(f"SolverOptions.method must be one of {METHODS}, got {self.method!r}")
        for name in ("rtol", "atol"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and 0 < v < 1):
                raise ValueError(f"SolverOptions.{name} must be in (0, 1), got {v!r}")
        if not (isinstance(self.series_terms, int) and 4 <= self.series_terms <= 30):
            raise ValueError(
                "SolverOptions.series_terms must be an integer in [4, 30], "
                f"got {self.series_terms!r}"
            )
        if not (isinstance(self.n_quad, int) and 1 <= self.n_quad <= 64):
            raise ValueError(
                f"SolverOptions.n_quad must be an integer in [1, 64], got {self.n_quad!r}"
            )
        if not self.max_step > 0:
            raise ValueError(f"SolverOptions.max_step must be > 0, got {self.max_step!r}")
        if self.path == "compiled" and self.method != COMPILED_METHOD:
            raise ValueError(
                f"SolverOptions.path='compiled' integrates with {COMPILED_METHOD} only, got "
                f"SolverOptions.method={self.method!r} (use path='numpy' or 'auto')"
            )
        if self.path == "compiled" and not self.analytic_jacobian:
            raise ValueError(
                "SolverOptions.path='compiled' has the analytic Jacobian only, got "
                "SolverOptions.analytic_jacobian=False (use path='numpy' or 'auto')"
            )
