"""Search for the fastest wave (swimming, or crawling on the ground: ``SweepConfig.terrain``) with
CMA-ES (the ``cma`` package) within the physical bounds, then re-simulate the best gaits on the
reference backend.

The optimiser works on the unit cube: each varied parameter x = lo + u (hi - lo), u in [0, 1]
(``cma`` keeps u inside its box bounds). When both amplitude and offset vary, the amplitude's
coordinate is a fraction of its largest value allowed at that offset,
min(hi, offset, max_pressure - offset), so that every proposal keeps offset +- amplitude inside
[0, max_pressure]; no proposal is ever clipped. The fitness is minus the swimming speed; a
simulation that fails counts as speed 0. Every evaluation is a row of the results folder (see
``gaitsearch.sweep``): a rerun with the same seed proposes the same gaits, finds them recorded and
resumes where it stopped.
"""

from __future__ import annotations

import json
import math
import os
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from compare import html
from compare.html import plt
from custom_model import GAIT1, SnakeParams
from custom_model.atomic_io import write_atomic
from custom_model.progress import is_terminal

from .config import SweepConfig
from .grid import GRID_FIELDS, GaitPoint, check_point, eval_number
from .rows import SweepRow
from .sweep import run_sweep

PAPER_GAIT1 = GaitPoint(
    GAIT1.delta, GAIT1.omega, GAIT1.amplitude, GAIT1.offset, GAIT1.actuator_phase
)
SIGMA0 = 0.25  # initial CMA-ES step on the unit cube
AGREE = 0.5  # a gait "only the approximation likes": reference speed < AGREE x its own


def default_bounds(max_pressure: float = SnakeParams().max_pressure) -> dict[str, tuple]:
    """Physical bounds: delta over the forward-travelling waves [0, pi] rad; omega 0.25 to
    2 rad/s (half to four times the paper's 0.5; a pneumatic actuator's bandwidth is a few
    rad/s at most, **chosen**); pressures within [0, max_pressure] bar; the actuator phase
    over [0, pi] rad, from the extension wave (0) to the paper's bending (pi), the
    concertina-like mixes between (a phase 2 pi - phi is phi's mirror image: the same speed)."""
    return {
        "delta": (0.0, math.pi),
        "omega": (0.25, 2.0),
        "amplitude": (0.0, max_pressure / 2),
        "offset": (0.0, max_pressure),
        "actuator_phase": (0.0, math.pi),
    }


@dataclass(frozen=True)
class SearchSpace:
    """The varied parameters with their bounds, and the fixed values of the others."""

    vary: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    fixed: GaitPoint = field(default_factory=lambda: GaitPoint(GAIT1.delta, GAIT1.omega))
    max_pressure: float = SnakeParams().max_pressure

    def __post_init__(self) -> None:
        if not self.vary:
            raise ValueError(f"vary: name at least one of {GRID_FIELDS}")
        for name in self.vary:
            if name not in GRID_FIELDS:
                raise ValueError(f"vary: unknown parameter {name!r}; choose from {GRID_FIELDS}")
        if len(set(self.vary)) != len(self.vary):
            raise ValueError(f"vary: a parameter is named twice in {self.vary}")
        check_point(self.fixed, self.max_pressure)
        limits = default_bounds(self.max_pressure)
        limits["amplitude"] = (0.0, self.max_pressure / 2)
        limits["delta"] = (-100.0, 100.0)
        limits["omega"] = (1e-3, 1e4)
        limits["actuator_phase"] = (-100.0, 100.0)
        for name in self.vary:
            lo, hi = self.bounds[name]
            a, b = limits[name]
            if not (math.isfinite(lo) and math.isfinite(hi) and a <= lo < hi <= b):
                raise ValueError(
                    f"bounds of {name} must satisfy {a:g} <= low < high <= {b:g}, "
                    f"got [{lo:g}, {hi:g}]"
                )
        if "amplitude" in self.vary and "offset" not in self.vary:
            hi = min(self.fixed.offset, self.max_pressure - self.fixed.offset)
            if self.bounds["amplitude"][0] > hi + 1e-12:
                raise ValueError(
                    f"bounds of amplitude: low {self.bounds['amplitude'][0]:g} bar exceeds the "
                    f"largest amplitude {hi:g} bar allowed at offset {self.fixed.offset:g} bar"
                )
        if "amplitude" in self.vary and "offset" in self.vary:
            a_lo = self.bounds["amplitude"][0]
            o_lo, o_hi = self.bounds["offset"]
            if o_lo < a_lo or o_hi > self.max_pressure - a_lo:
                raise ValueError(
                    f"bounds of offset must lie in [{a_lo:g}, {self.max_pressure - a_lo:g}] bar "
                    f"(amplitude low {a_lo:g} bar must fit in [0, {self.max_pressure:g}]), got "
                    f"[{o_lo:g}, {o_hi:g}]"
                )
        elif "offset" in self.vary:
            a = self.fixed.amplitude
            o_lo, o_hi = self.bounds["offset"]
            if o_lo < a - 1e-12 or o_hi > self.max_pressure - a + 1e-12:
                raise ValueError(
                    f"bounds of offset must lie in [{a:g}, {self.max_pressure - a:g}] bar at "
                    f"amplitude {a:g} bar, got [{o_lo:g}, {o_hi:g}]"
                )

    def amplitude_high(self, offset: float) -> float:
        hi = self.bounds["amplitude"][1] if "amplitude" in self.vary else self.fixed.amplitude
        return min(hi, offset, self.max_pressure - offset)

    def decode(self, u: np.ndarray) -> GaitPoint:
        """The gait at unit-cube coordinates ``u`` (one per varied parameter, in [0, 1])."""
        u = np.asarray(u, float)
        if u.shape != (len(self.vary),) or np.any(u < -1e-12) or np.any(u > 1 + 1e-12):
            raise ValueError(f"unit-cube point {u} outside [0, 1]^{len(self.vary)}")
        u = np.clip(u, 0.0, 1.0)  # only rounding below 1e-12 is removed here
        values = dict(zip(GRID_FIELDS, self.fixed, strict=True))
        for name, ui in zip(self.vary, u, strict=True):
            if name != "amplitude":
                lo, hi = self.bounds[name]
                values[name] = float(lo + ui * (hi - lo))
        if "amplitude" in self.vary:
            lo = self.bounds["amplitude"][0]
            hi = self.amplitude_high(values["offset"])
            ui = u[self.vary.index("amplitude")]
            values["amplitude"] = float(lo + ui * max(hi - lo, 0.0))
        point = GaitPoint(**values)
        check_point(point, self.max_pressure)
        return point

    def encode(self, point: GaitPoint) -> np.ndarray:
        """Unit-cube coordinates of ``point``, clipped into the box (the start of the search)."""
        values = dict(zip(GRID_FIELDS, point, strict=True))
        u = []
        for name in self.vary:
            lo, hi = self.bounds[name]
            if name == "amplitude":
                hi = self.amplitude_high(values["offset"])
            u.append((values[name] - lo) / (hi - lo) if hi > lo else 0.0)
        return np.clip(np.array(u), 0.0, 1.0)

    def contains(self, point: GaitPoint) -> bool:
        """Whether ``point`` keeps every bound and every pressure in [0, max_pressure]."""
        ok = all(
            lo - 1e-12 <= getattr(point, name) <= hi + 1e-12
            for name, (lo, hi) in self.bounds.items()
            if name in self.vary
        )
        lo_p, hi_p = point.offset - point.amplitude, point.offset + point.amplitude
        return ok and lo_p >= -1e-12 and hi_p <= self.max_pressure + 1e-12


def parse_bounds(texts: list[str] | None) -> dict[str, tuple[float, float]]:
    """``NAME=LO:HI`` items (numbers may use pi) over the defaults of :func:`default_bounds`."""
    bounds = default_bounds()
    for text in texts or []:
        name, sep, rng = text.partition("=")
        name = name.strip()
        if not sep or name not in GRID_FIELDS or rng.count(":") != 1:
            raise ValueError(f"bounds: write NAME=LO:HI with NAME in {GRID_FIELDS}, got {text!r}")
        lo, hi = (eval_number(x, f"bounds of {name}") for x in rng.split(":"))
        bounds[name] = (lo, hi)
    return bounds


@dataclass(frozen=True)
class Evaluation:
    """One gait the search evaluated: its row and the CMA-ES generation (0-based)."""

    row: SweepRow
    generation: int


@dataclass
class OptimizeResult:
    """All evaluations (in order), the best gaits and their speeds on both backends, and the
    baseline gait's speeds (the paper's gait 1 by default)."""

    evaluations: list[Evaluation]
    best: list[dict[str, Any]]  # JSON-ready: the gait, speed_<backend>, x_baseline_<backend>
    baseline: dict[str, float]  # speed of the baseline gait on each backend [m/s]
    generations: int
    summary: dict[str, Any] = field(default_factory=dict)


def _speed(row: SweepRow) -> float:
    return row.speed if row.ok else 0.0


def optimize(
    space: SearchSpace,
    config: SweepConfig,
    budget: int,
    out: str | os.PathLike,
    seed: int = 1,
    recheck: int = 3,
    executor: str = "local",
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool = True,
    baseline: GaitPoint | None = None,
) -> OptimizeResult:
    """Run CMA-ES for ``budget`` gait evaluations on ``config``'s backend, then re-simulate the
    ``recheck`` fastest distinct gaits and the baseline gait (default: the paper's gait 1) on
    the reference backend; speeds are also given relative to the baseline on each backend.

    Each generation is evaluated in parallel by :func:`gaitsearch.sweep.run_sweep` (rows recorded in
    ``out``); a last generation cut short by the budget is evaluated but not told to CMA-ES.
    Writes ``out/optimize.json`` and ``out/index.html``.
    """
    import cma

    if isinstance(budget, bool) or not isinstance(budget, int) or not 1 <= budget <= 100000:
        raise ValueError(f"budget must be an integer in [1, 100000], got {budget!r}")
    if isinstance(recheck, bool) or not isinstance(recheck, int) or not 0 <= recheck <= 100:
        raise ValueError(f"recheck must be an integer in [0, 100], got {recheck!r}")
    start = space.encode(space.fixed)
    opts = {"bounds": [0.0, 1.0], "seed": seed, "verbose": -9, "maxfevals": budget}
    if len(space.vary) == 1:
        # cma needs two or more dimensions: add a dummy coordinate that decode ignores
        start = np.append(start, 0.5)
    es = cma.CMAEvolutionStrategy(start.tolist(), SIGMA0, opts)
    evaluations: list[Evaluation] = []
    bar = None
    if progress and is_terminal(sys.stderr):
        from tqdm.auto import tqdm

        bar = tqdm(total=budget, unit="gait", desc=f"optimize {config.backend}")
    generations = 0
    try:
        while len(evaluations) < budget:
            xs = es.ask()
            n = min(len(xs), budget - len(evaluations))
            points = [space.decode(np.asarray(x)[: len(space.vary)]) for x in xs[:n]]
            rows = run_sweep(points, config, out, executor, workers, scheduler, progress=False)
            evaluations += [Evaluation(row, generations) for row in rows.rows]
            if bar is not None:
                bar.update(n)
            generations += 1
            if n < len(xs):
                break
            es.tell(xs, [-_speed(r) for r in rows.rows])
            if es.stop() and "maxfevals" not in es.stop():
                break  # converged (tolfun, tolx, ...) before the budget ran out
    finally:
        if bar is not None:
            bar.close()
    baseline = baseline or PAPER_GAIT1
    check_point(baseline, space.max_pressure)
    result = _recheck(config, evaluations, out, recheck, baseline, (executor, workers, scheduler))
    result.generations = generations
    result.summary = summarise(space, config, budget, seed, result)
    for b in result.best:
        b["within_bounds"] = space.contains(GaitPoint(*(b[k] for k in GRID_FIELDS)))
    write_atomic(
        Path(out) / "optimize.json", json.dumps(result.summary, indent=1, allow_nan=False) + "\n"
    )
    write_atomic(Path(out) / "index.html", build_report(result))
    return result


def _recheck(
    config: SweepConfig,
    evaluations: list[Evaluation],
    out: str | os.PathLike,
    recheck: int,
    baseline: GaitPoint,
    run: tuple[str, int, str | None],
) -> OptimizeResult:
    ranked, seen = [], set()
    for r in sorted((e.row for e in evaluations), key=lambda r: -_speed(r)):
        key = tuple(r.point)
        if key not in seen and r.ok:
            seen.add(key)
            ranked.append(r)
    best = ranked[:recheck]
    best_points = [r.point for r in best]
    base = run_sweep([baseline], config, out, *run, progress=False).rows[0]
    ref_config = replace(config, backend="reference", mj_options=None)
    ref_rows: list[SweepRow] = []
    g1 = {config.backend: _speed(base)}
    if config.backend != "reference":
        ref = run_sweep([*best_points, baseline], ref_config, out, *run, progress=False).rows
        ref_rows = ref[:-1]
        g1["reference"] = _speed(ref[-1])
    table = []
    for i, r in enumerate(best):
        entry: dict[str, Any] = dict(zip(GRID_FIELDS, r.point, strict=True))
        entry[f"speed_{config.backend}"] = _speed(r)
        if ref_rows:
            entry["speed_reference"] = _speed(ref_rows[i])
            entry["approximation_only"] = bool(_speed(ref_rows[i]) < AGREE * _speed(r))
        for backend, v in g1.items():
            s = entry[f"speed_{backend}"]
            entry[f"x_baseline_{backend}"] = s / v if v > 0 else None
        table.append(entry)
    result = OptimizeResult(evaluations, table, g1, 0)
    result.summary["baseline"] = {k: getattr(baseline, k) for k in GRID_FIELDS}
    result.summary["baseline"]["label"] = baseline.label
    return result


def summarise(
    space: SearchSpace, config: SweepConfig, budget: int, seed: int, result: OptimizeResult
) -> dict[str, Any]:
    """JSON-ready record of the search: settings, best gaits, gait 1, the evaluation history."""
    return {
        "backend": config.backend,
        "options": config.options_text(),
        "terrain": config.terrain,
        "vary": list(space.vary),
        "bounds": {k: list(space.bounds[k]) for k in space.vary},
        "fixed": {k: getattr(space.fixed, k) for k in GRID_FIELDS if k not in space.vary},
        "budget": budget,
        "seed": seed,
        "evaluations": len(result.evaluations),
        "generations": result.generations,
        "failed": sum(not e.row.ok for e in result.evaluations),
        "all_within_bounds": all(space.contains(e.row.point) for e in result.evaluations),
        "baseline": result.summary.get("baseline"),
        "baseline_speed": result.baseline,
        "best": result.best,
        "history": [
            {
                **dict(zip(GRID_FIELDS, e.row.point, strict=True)),
                "generation": e.generation,
                "status": e.row.status,
                "speed": e.row.speed,
            }
            for e in result.evaluations
        ],  # fmt: skip
    }


def history_figure(result: OptimizeResult):
    """Speed of every evaluation and the best so far [mm/s], with the baseline as lines."""
    speeds = np.array([_speed(e.row) for e in result.evaluations]) * 1e3
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    ax.plot(np.arange(1, len(speeds) + 1), speeds, ".", color="0.5", label="evaluation")
    ax.plot(np.arange(1, len(speeds) + 1), np.maximum.accumulate(speeds), "-", label="best so far")
    name = result.summary["baseline"]["label"] or "baseline"
    for backend, v in result.baseline.items():
        ax.axhline(v * 1e3, ls="--", lw=0.9, color="C3" if backend == "reference" else "C2",
                   label=f"{name} ({backend})")  # fmt: skip
    ax.set_xlabel("evaluation")
    what = "crawling" if result.summary.get("terrain") == "ground" else "swimming"
    ax.set_ylabel(f"{what} speed [mm/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def build_report(result: OptimizeResult) -> str:
    s = result.summary
    backend = s["backend"]
    name = s["baseline"]["label"] or "baseline"
    header = [*GRID_FIELDS, f"{backend} [mm/s]", f"x {name} ({backend})"]
    # The recheck's columns (a search on the reference has nothing to recheck it on).
    has_ref = backend != "reference" and any("speed_reference" in b for b in result.best)
    if has_ref:
        header += ["reference [mm/s]", f"x {name} (reference)", "approximation only"]
    rows = []
    for b in result.best:
        row = [b[k] for k in GRID_FIELDS]
        row += [b[f"speed_{backend}"] * 1e3, b.get(f"x_baseline_{backend}") or ""]
        if has_ref:
            row += [b["speed_reference"] * 1e3, b.get("x_baseline_reference") or ""]
            row.append("yes" if b["approximation_only"] else "no")
        rows.append(row)
    bounds = ", ".join(f"{k} in [{lo:.4g}, {hi:.4g}]" for k, (lo, hi) in s["bounds"].items())
    sections = [
        f"<p>CMA-ES on the {html.esc(backend)} backend, {s['evaluations']} evaluations in "
        f"{s['generations']} generations (budget {s['budget']}, seed {s['seed']}), "
        f"{s['failed']} failed; {html.esc(bounds)}; fixed "
        + html.esc(", ".join(f"{k} = {v:.4g}" for k, v in s["fixed"].items()) or "nothing")
        + f". Every evaluated gait within the bounds: {s['all_within_bounds']}. A gait is "
        f"flagged 'approximation only' when the reference swims it at under {AGREE:g} x the "
        f"{html.esc(backend)} speed.</p>",
        "<h2>Search history</h2>",
        html.figure(history_figure(result), "search history"),
        "<h2>Best gaits on both backends</h2>",
        html.table(header, rows, left=0),
        f"<p>Baseline {html.esc(name)} ("
        + html.esc(", ".join(f"{k} = {s['baseline'][k]:.4g}" for k in GRID_FIELDS))
        + "): "
        + ", ".join(f"{k} {v * 1e3:.3f} mm/s" for k, v in result.baseline.items())
        + ".</p>",
    ]
    return html.page("softsnake gait optimisation", sections)
