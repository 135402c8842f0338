"""Convergence of the MJCF approximation to the reference as the links per module increase."""

from __future__ import annotations

import dataclasses
import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from tqdm import tqdm

from custom_model.progress import is_terminal
from custom_model.scenarios import Scenario
from custom_model.trajectory import Trajectory
from softsnake_mj.options import MjcfOptions

from . import backends
from .metrics import all_metrics

DEFAULT_LINKS = (2, 4, 8, 16)
# The errors followed: paths, shape, and the swimming speed as |ratio - 1|.
TRACKED = ("head_rms", "com_rms", "bend_rms", "extension_rms", "water_fz_rms", "speed_error")


@dataclass
class ConvergenceRow:
    """One MuJoCo run of the study and its errors against the reference.

    Attributes:
        links: links per module; water, coupling: the MuJoCo water mode and coupling.
        error: None, or the message of a run that diverged (its errors are then nan).
        study: "links" (refinement in links per module at the derived timestep) or
            "timestep" (the derived timestep scaled, links fixed).
        head_rms ... speed_error: the TRACKED errors (metric units: m, rad, N; speed_error is
            |speed ratio - 1|), nan where not measured.
        timestep: the physics timestep the run used [s] (None for a diverged run).
        wall_s: wall time of the run [s].
    """

    links: int
    water: str
    coupling: str
    error: str | None = None
    study: str = "links"
    head_rms: float = math.nan
    com_rms: float = math.nan
    bend_rms: float = math.nan
    extension_rms: float = math.nan
    water_fz_rms: float = math.nan
    speed_error: float = math.nan
    timestep: float | None = None
    wall_s: float = math.nan

    def value(self, name: str) -> float:
        """One TRACKED error by name."""
        if name not in TRACKED:
            raise KeyError(f"{name!r} is not a tracked error; choose from {TRACKED}")
        return getattr(self, name)

    def to_dict(self) -> dict[str, Any]:
        """The report.json row (a diverged run has no timestep key)."""
        d = dataclasses.asdict(self)
        if self.error is not None:
            del d["timestep"]
        return d


@dataclass
class ConvergenceStudy:
    """Errors against the reference for every (water, coupling, links_per_module).

    Attributes:
        scenario: name of the scenario (gait 1 in the paper job).
        rows: one :class:`ConvergenceRow` per run, in run order.
    """

    scenario: str
    rows: list[ConvergenceRow] = field(default_factory=list)

    @property
    def link_rows(self) -> list[ConvergenceRow]:
        """Rows of the refinement in links per module (at the derived timestep)."""
        return [r for r in self.rows if r.study == "links"]

    @property
    def timestep_rows(self) -> list[ConvergenceRow]:
        """Rows of the refinement in the physics timestep (fixed links per module)."""
        return [r for r in self.rows if r.study == "timestep"]

    def series(self, water: str, coupling: str, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Link counts and values of one tracked error (runs that diverged left out)."""
        rows = [
            r
            for r in self.link_rows
            if r.water == water and r.coupling == coupling and r.error is None
        ]
        rows.sort(key=lambda r: r.links)
        return np.array([r.links for r in rows]), np.array([r.value(name) for r in rows])

    def observed_order(self, water: str, coupling: str, name: str) -> float:
        """Least-squares slope p of log(error) = c - p log(links) (nan with < 2 runs)."""
        n, e = self.series(water, coupling, name)
        ok = e > 0
        if ok.sum() < 2:
            return math.nan
        return float(-np.polyfit(np.log(n[ok]), np.log(e[ok]), 1)[0])

    def combinations(self) -> list[tuple[str, str]]:
        """The (water, coupling) pairs of the link refinement, in run order."""
        return list(dict.fromkeys((r.water, r.coupling) for r in self.link_rows))

    def verdicts(self, name: str = "head_rms") -> dict[str, str]:
        """A sentence per (water, coupling) on whether ``name`` shrinks as links increase."""
        out = {}
        for water, coupling in self.combinations():
            key = f"{water}/{coupling}"
            bad = [
                r.links
                for r in self.link_rows
                if r.water == water and r.coupling == coupling and r.error
            ]
            n, e = self.series(water, coupling, name)
            if len(n) < 2:
                out[key] = f"too few runs completed (diverged at links {bad})"
                continue
            p = self.observed_order(water, coupling, name)
            ratio = e[-1] / e[0] if e[0] > 0 else math.nan
            monotone = bool(np.all(np.diff(e) <= 1e-12 + 0.05 * e[:-1]))
            if ratio < 0.7 and monotone:
                text = (
                    f"approaches the reference: {name} falls from {e[0]:.3g} at {n[0]} links "
                    f"to {e[-1]:.3g} at {n[-1]} (observed order {p:.2f})"
                )
            elif ratio < 0.7:
                text = (
                    f"approaches the reference, not monotonically: {name} {e[0]:.3g} at "
                    f"{n[0]} links, {e[-1]:.3g} at {n[-1]} (fitted order {p:.2f})"
                )
            else:
                text = (
                    f"does NOT approach the reference: {name} {e[0]:.3g} at {n[0]} links, "
                    f"{e[-1]:.3g} at {n[-1]} (an error floor that refining the chain "
                    "does not remove)"
                )
            if bad:
                text += f"; diverged at links {bad}"
            out[key] = text
        for water in dict.fromkeys(r.water for r in self.timestep_rows):
            rows = sorted(
                (r for r in self.timestep_rows if r.water == water and r.error is None),
                key=lambda r: -r.timestep,
            )
            if len(rows) >= 2:
                a, b = rows[0], rows[-1]
                out[f"{water}/timestep"] = (
                    f"at {a.links} links, {name} {a.value(name):.3g} at dt = "
                    f"{1e3 * a.timestep:.3g} ms, {b.value(name):.3g} at dt = "
                    f"{1e3 * b.timestep:.3g} ms: the part of the error that the physics step, "
                    "not the chain, causes"
                )
        return out

    def to_dict(self) -> dict[str, Any]:
        return {
            "scenario": self.scenario,
            "tracked": list(TRACKED),
            "rows": [r.to_dict() for r in self.rows],
            "observed_order": {
                f"{w}/{c}": {name: self.observed_order(w, c, name) for name in TRACKED}
                for w, c in self.combinations()
            },
            "verdicts": self.verdicts(),
        }


def tracked_errors(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> dict[str, float]:
    """The TRACKED errors of one MuJoCo run against the reference."""
    metrics = {m.name: m for m in all_metrics(scenario, ref, mj)}
    out = {name: metrics[name].value for name in TRACKED if name in metrics}
    out["speed_error"] = (
        abs(metrics["speed_ratio"].value - 1.0) if "speed_ratio" in metrics else math.nan
    )
    return out


@dataclass
class ConvergenceRun:
    """One MuJoCo run of the study before it is measured (:func:`convergence_runs`).

    Attributes:
        row: its row, errors not yet measured (nan), with its error message, timestep and
            wall time.
        trajectory: the run (None where it diverged).
    """

    row: ConvergenceRow
    trajectory: Trajectory | None


def convergence_study(
    scenario: Scenario, reference: Trajectory, *args: Any, **kwargs: Any
) -> ConvergenceStudy:
    """Run MuJoCo for every combination and measure its errors against ``reference``:
    :func:`measure_convergence` of :func:`convergence_runs` (``args`` and ``kwargs`` are its
    arguments after ``scenario``)."""
    runs = convergence_runs(scenario, *args, **kwargs)
    return measure_convergence(scenario, reference, runs)


def measure_convergence(
    scenario: Scenario, reference: Trajectory, runs: Sequence[ConvergenceRun]
) -> ConvergenceStudy:
    """The study of ``runs`` (of ``scenario``): each run's TRACKED errors against
    ``reference``; a diverged run keeps nan errors and its message."""
    study = ConvergenceStudy(scenario.name)
    for run in runs:
        row = run.row
        if run.trajectory is not None:
            row = dataclasses.replace(row, **tracked_errors(scenario, reference, run.trajectory))
        study.rows.append(row)
    return study


def convergence_runs(
    scenario: Scenario,
    links: Sequence[int] = DEFAULT_LINKS,
    waters: Sequence[str] = backends.MJ_WATERS,
    couplings: Sequence[str] = ("equality", "free"),
    base: MjcfOptions | None = None,
    *,
    timestep_factors: Sequence[float] = (),
    timestep_links: int = 8,
    free_max_links: int = 32,
    progress: bool = False,
) -> list[ConvergenceRun]:
    """Run MuJoCo on ``scenario`` for every combination of ``waters``, ``couplings`` and
    ``links`` (per module, each model at its derived timestep). The runs need no reference:
    the main job runs them in its second process while the reference compiles.

    ``timestep_factors`` (e.g. 1/3, 1/10) add runs at ``timestep_links`` links, equality
    coupling, with the derived timestep scaled by each factor: they separate the error of the
    time step from the chain's (the factor-1 row is the links row of that model where there is
    one, not run twice). "free" coupling runs only up to ``free_max_links`` links. A run that
    diverges is recorded with its error message rather than stopping the study.
    """
    from softsnake_mj.model import derive_timestep

    base = base or MjcfOptions()
    combos = [  # (water, coupling, links, timestep: None derived, factor of the derived step)
        (w, c, n, None, None)
        for w in waters
        for c in couplings
        for n in links
        if c != "free" or n <= free_max_links
    ]
    for water in waters:
        if timestep_factors:
            probe = dataclasses.replace(
                base, links_per_module=timestep_links, water=water, coupling="equality"
            )
            dt0 = derive_timestep(scenario.params, scenario.water, probe)
            combos += [
                (water, "equality", timestep_links, f * dt0, f)
                for f in (1.0,) + tuple(timestep_factors)
            ]
    shown = progress and is_terminal(sys.stderr)  # no redrawn bar in a log file
    bar = tqdm(combos, desc=f"convergence {scenario.name}", unit="run", disable=not shown)
    runs: list[ConvergenceRun] = []
    derived: dict[tuple[str, str, int], ConvergenceRun] = {}  # the links runs, by model
    for water, coupling, n, dt, factor in bar:
        bar.set_postfix_str(f"{water}/{coupling}/{n} links" + (f"/dt {dt:.2g}" if dt else ""))
        if factor == 1.0 and (water, coupling, n) in derived:  # that model at its own step
            same = derived[water, coupling, n]
            runs.append(
                ConvergenceRun(dataclasses.replace(same.row, study="timestep"), same.trajectory)
            )
            continue
        options = dataclasses.replace(
            base, links_per_module=n, water=water, coupling=coupling, timestep=dt
        )
        row = ConvergenceRow(n, water, coupling, study="links" if dt is None else "timestep")
        mj, row.error, row.wall_s = backends.run_mujoco_or_diverge(scenario, options)
        if mj is not None:
            row.timestep = mj.metadata.get("solver", {}).get("timestep")
        runs.append(ConvergenceRun(row, mj))
        if dt is None:
            derived[water, coupling, n] = runs[-1]
    return runs
