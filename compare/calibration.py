"""Fit the "native" water coefficients to the reference on one gait, check them on another.

The native model's coefficients are first *derived* from the points law
(:func:`softsnake_mj.water.native_coefficients`); lumping the points of a body into one drag
sphere and two support spheres loses the moments of the distributed forces, so the derived
values need not be the best ones. The fit scales the drag and the support damping by factors
s = exp(x) that minimise the RMS distance of the horizontal paths of the centre of mass and
the head (normalised by the body length) from the reference's on the fit scenario (gait 1),
with ``scipy.optimize.minimize(method="Nelder-Mead")`` within bounds: derivative-free,
because the cost is not smooth in the coefficients (a swim's heading drift responds to them
in small jumps), so finite-difference gradients mislead. The check scenario (gait 2) never
enters the fit.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import minimize
from tqdm import tqdm

from custom_model.errors import SimulationError
from custom_model.progress import is_terminal
from custom_model.scenarios import Scenario
from custom_model.trajectory import Trajectory
from softsnake_mj.options import MjcfOptions
from softsnake_mj.water import NativeCoefficients, native_coefficients

from . import backends
from .metrics import all_metrics

FITTED = ("blunt_drag", "support_damping")
SCALE_BOUNDS = (0.2, 5.0)  # each coefficient may move by up to a factor 5 from its derivation
CHECKED = ("head_rms", "com_rms", "heading_rms", "speed_ratio", "swimming_heading")


def path_residuals(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> np.ndarray:
    """Horizontal CoM and head differences over all samples / body length (2 T * 2,)."""
    length = scenario.params.n_modules * scenario.params.rest_length
    d = np.concatenate([mj.com[:, :2] - ref.com[:, :2], mj.head[:, :2] - ref.head[:, :2]])
    return d.ravel() / length / math.sqrt(len(ref))


def scaled(base: NativeCoefficients, names: Sequence[str], scales: Sequence[float]):
    """``base`` with each named coefficient multiplied by its scale."""
    return dataclasses.replace(
        base, **{n: getattr(base, n) * float(s) for n, s in zip(names, scales, strict=True)}
    )


@dataclass
class Calibration:
    """Result of :func:`calibrate_native`.

    Attributes:
        fit_scenario, check_scenario: names (the check never enters the fit).
        names: fitted coefficient names; derived, fitted: their values; scales = fitted/derived.
        cost_derived, cost_fitted: RMS path residual on the fit scenario [body lengths].
        check_derived, check_fitted: CHECKED metrics on the check scenario, derived vs fitted
            coefficients ({name: value}); fit_derived/fit_fitted the same on the fit scenario.
        evaluations: MuJoCo runs used by the optimiser; wall_s its wall time; history the
            (scales, cost) of every evaluation.
    """

    fit_scenario: str
    check_scenario: str
    names: tuple[str, ...]
    derived: dict[str, float]
    fitted: dict[str, float]
    cost_derived: float
    cost_fitted: float
    fit_derived: dict[str, float] = field(default_factory=dict)
    fit_fitted: dict[str, float] = field(default_factory=dict)
    check_derived: dict[str, float] = field(default_factory=dict)
    check_fitted: dict[str, float] = field(default_factory=dict)
    evaluations: int = 0
    wall_s: float = 0.0
    history: list[dict[str, Any]] = field(default_factory=list)
    message: str = ""

    @property
    def scales(self) -> dict[str, float]:
        return {n: self.fitted[n] / self.derived[n] for n in self.names}

    @property
    def check_improved(self) -> bool:
        """Whether the fitted coefficients also bring the unseen check scenario closer (CoM)."""
        return self.check_fitted.get("com_rms", math.inf) <= self.check_derived.get(
            "com_rms", math.inf
        )

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["scales"] = self.scales
        d["check_improved"] = self.check_improved
        return d


def _checked(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> dict[str, float]:
    return {m.name: m.value for m in all_metrics(scenario, ref, mj) if m.name in CHECKED}


class _Fit:
    """The optimiser's cost on the fit scenario, with the history of every evaluation and the
    runs worth keeping (the derived coefficients' and the best so far)."""

    def __init__(self, fit, options, base, names, bar) -> None:
        self.scenario, self.ref = fit
        self.options, self.base, self.names, self.bar = options, base, names, bar
        self.history: list[dict[str, Any]] = []
        # The fit's runs of the derived (first) and the best coefficients, by evaluation number.
        self.kept: dict[str, tuple[int, Trajectory]] = {}

    def run(self, scenario: Scenario, scales: Sequence[float]) -> Trajectory:
        native = scaled(self.base, self.names, scales)
        return backends.run("mujoco", scenario, dataclasses.replace(self.options, native=native))

    def cost(self, x: np.ndarray) -> float:
        scales = np.exp(x)
        history = self.history
        try:
            traj = self.run(self.scenario, scales)
        except SimulationError:
            c = 1.0  # a diverged run is a bad fit (one body length), not the end of the search
        else:
            c = float(np.linalg.norm(path_residuals(self.scenario, self.ref, traj)))
            if not history and not np.any(x):
                self.kept["derived"] = (0, traj)
            if not history or c < min(h["cost"] for h in history):
                self.kept["best"] = (len(history), traj)
        history.append({"scales": scales.tolist(), "cost": c})
        self.bar.update(1)
        self.bar.set_postfix(cost=f"{c:.4f}")
        return c


def _minimize(fit: _Fit, k: int, max_evaluations: int):
    lo, hi = (math.log(b) for b in SCALE_BOUNDS)
    # First simplex: the derivation and a 30 % step in each coefficient.
    simplex = np.vstack([np.zeros(k), np.log(1.3) * np.eye(k)])
    return minimize(
        fit.cost,
        np.zeros(k),
        method="Nelder-Mead",
        bounds=[(lo, hi)] * k,
        options={
            "maxfev": max_evaluations,
            "initial_simplex": simplex,
            "xatol": 0.01,
            "fatol": 1e-5,
        },
    )


def calibrate_native(
    fit: tuple[Scenario, Trajectory],
    check: tuple[Scenario, Trajectory],
    options: MjcfOptions | None = None,
    names: Sequence[str] = FITTED,
    max_evaluations: int = 20,
    progress: bool = False,
) -> Calibration:
    """Fit the native coefficients ``names`` on ``fit`` and evaluate them on ``check``.

    Args:
        fit, check: (scenario, reference trajectory) pairs, e.g. gait 1 and gait 2.
        options: MuJoCo options (water forced to "native"; ``options.native`` is the start).
        names: NativeCoefficients fields to scale (each within ``SCALE_BOUNDS``).
        max_evaluations: MuJoCo runs the optimiser may spend (``maxfev``); two more runs
            evaluate the derived and fitted coefficients on the check scenario.
        progress: a tqdm bar over the evaluations (on a terminal only: a redrawn bar would
            fill a log file with carriage returns).
    """
    for n in names:
        if n not in {f.name for f in dataclasses.fields(NativeCoefficients)}:
            raise ValueError(f"calibrate_native: {n!r} is not a NativeCoefficients field")
    if max_evaluations < 1:
        raise ValueError(f"calibrate_native: max_evaluations must be >= 1, got {max_evaluations}")
    fit_s, fit_ref = fit
    check_s, check_ref = check
    options = dataclasses.replace(options or MjcfOptions(), water="native")
    base = options.native or native_coefficients(fit_s.water)
    bar = tqdm(
        total=max_evaluations,
        desc="calibrating native",
        disable=not (progress and is_terminal(sys.stderr)),
    )
    start = time.perf_counter()
    state = _Fit(fit, options, base, names, bar)
    result = _minimize(state, len(names), max_evaluations)
    bar.close()
    history = state.history
    i_best = min(range(len(history)), key=lambda i: history[i]["cost"])
    scales = history[i_best]["scales"]
    fitted = scaled(base, names, scales)
    unit = np.ones(len(names))
    # Runs are deterministic: a kept run is the one a rerun would give (rerun only if the
    # derived coefficients diverged, to raise their error).
    first, best = state.kept.get("derived"), state.kept.get("best")
    derived_fit = first[1] if first else state.run(fit_s, unit)
    fitted_fit = best[1] if best and best[0] == i_best else state.run(fit_s, scales)
    out = Calibration(
        fit_scenario=fit_s.name,
        check_scenario=check_s.name,
        names=tuple(names),
        derived={n: getattr(base, n) for n in names},
        fitted={n: getattr(fitted, n) for n in names},
        cost_derived=float(np.linalg.norm(path_residuals(fit_s, fit_ref, derived_fit))),
        cost_fitted=float(history[i_best]["cost"]),
        fit_derived=_checked(fit_s, fit_ref, derived_fit),
        fit_fitted=_checked(fit_s, fit_ref, fitted_fit),
        check_derived=_checked(check_s, check_ref, state.run(check_s, unit)),
        check_fitted=_checked(check_s, check_ref, state.run(check_s, scales)),
        evaluations=len(history),
        history=history,
        message=str(result.message),
    )
    out.wall_s = time.perf_counter() - start
    return out
