"""Run both backends on a scenario and collect the metrics: ``compare_backends`` -> ``Report``."""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from custom_model.atomic_io import json_default, write_atomic
from custom_model.scenarios import Scenario
from custom_model.trajectory import Trajectory
from softsnake_mj.options import MjcfOptions

from . import backends
from .crawl import RANKED as CRAWL_RANKED
from .deviations import Deviation, deviation_of
from .metrics import Metric, all_metrics, ranking_metric, skipped_metrics, speed_metric_name


@dataclass
class Report:
    """The cross-validation of one scenario on one MuJoCo configuration.

    Attributes:
        scenario: what the reference ran (and, unless ``mj_scenario`` differs, MuJoCo too).
        options: the MuJoCo discretisation and water model.
        reference, mujoco: the two trajectories, sampled at the same times.
        metrics: every metric with its tolerance and verdict.
        wall: seconds of wall time per backend {"reference": s, "mujoco": s}.
        mj_scenario: the scenario the MJCF was generated from when it differs from
            ``scenario`` (a planted discrepancy), else None.
    """

    scenario: Scenario
    options: MjcfOptions
    reference: Trajectory
    mujoco: Trajectory
    metrics: list[Metric]
    wall: dict[str, float] = field(default_factory=dict)
    mj_scenario: Scenario | None = None

    @property
    def law(self) -> str:
        """The water law both backends ran (``WaterParams.model``: "points", "volume", ...)."""
        return self.scenario.water.model

    @property
    def ground_mode(self) -> str | None:
        """How MuJoCo executed the scenario's ground ("law" or "native"), None without one."""
        if self.scenario.ground is None:
            return None
        return self.options.ground or "law"

    @property
    def mode(self) -> str:
        """The MuJoCo water mode with the law when it is not the paper's, e.g. ``points`` or
        ``volume/native`` (the points law keeps the labels of earlier reports); on the ground
        ``ground/law`` or ``ground/native`` (dry land), after the water's mode with ``+``
        where there is water too."""
        water = self.options.water
        mode = water if self.law == "points" else f"{self.law}/{water}"
        if self.ground_mode is None:
            return mode
        ground = f"ground/{self.ground_mode}"
        return ground if self.law == "none" else f"{mode}+{ground}"

    @property
    def label(self) -> str:
        """Short name: scenario, law (unless "points") and MuJoCo water mode, e.g.
        ``gait1/points``, ``gait1/volume/native`` or ``crawl_gait1/ground/law``."""
        return f"{self.scenario.name}/{self.mode}"

    @property
    def skipped(self) -> dict[str, str]:
        """Metrics of the law left out, with the reason (e.g. no slices from native MuJoCo)."""
        return skipped_metrics(self.scenario, self.reference, self.mujoco)

    @property
    def passed(self) -> bool:
        return all(m.passed for m in self.metrics)

    @property
    def deviation(self) -> Deviation | None:
        """The documented deviation that explains every failing metric, if one does
        (:mod:`compare.deviations`); the report still does not pass."""
        return deviation_of(self.mode, self.scenario.name, self.failed)

    @property
    def verdict(self) -> str:
        """The report's verdict: PASS, DEVIATION (fails only where a documented deviation
        says it must) or FAIL."""
        if self.passed:
            return "PASS"
        return "DEVIATION" if self.deviation is not None else "FAIL"

    @property
    def failed(self) -> list[str]:
        """Names of the metrics that fail."""
        return [m.name for m in self.metrics if not m.passed]

    def metric(self, name: str) -> Metric:
        for m in self.metrics:
            if m.name == name:
                return m
        raise KeyError(f"no metric {name!r} in the {self.label} report")

    def to_dict(self) -> dict[str, Any]:
        d = {
            "label": self.label,
            "scenario": self.scenario.describe(),
            "mujoco_options": dataclasses.asdict(self.options),
            "passed": self.passed,
            "verdict": self.verdict,
            "failed": self.failed,
            "metrics": {m.name: m.to_dict() for m in self.metrics},
            "wall_s": self.wall,
            "mujoco_solver": self.mujoco.metadata.get("solver", {}),
            "reference_solver": self.reference.metadata.get("solver", {}),
        }
        if self.mj_scenario is not None:
            d["mujoco_scenario"] = self.mj_scenario.describe()
        if self.law != "points":
            d["law"] = self.law
        if self.ground_mode is not None:
            d["ground"] = self.ground_mode
        if self.skipped:
            d["skipped"] = self.skipped
        return d


def run_reference(scenario: Scenario, progress: bool = False) -> tuple[Trajectory, float]:
    """The reference trajectory of ``scenario`` and its wall time [s]."""
    return backends.run_timed("reference", scenario, progress=progress)


def run_mujoco(
    scenario: Scenario, options: MjcfOptions, progress: bool = False
) -> tuple[Trajectory, float]:
    """The MuJoCo trajectory of ``scenario`` and its wall time [s]."""
    return backends.run_timed("mujoco", scenario, options, progress=progress)


def compare_backends(
    scenario: Scenario,
    mj_options: MjcfOptions | None = None,
    *,
    reference: Trajectory | None = None,
    mj_scenario: Scenario | None = None,
    progress: bool = False,
) -> Report:
    """Simulate ``scenario`` on both backends and compare them.

    Args:
        scenario: the study (``custom_model.scenarios.drop()``, ``gait1()``, ``gait2()``, ...).
        mj_options: MuJoCo discretisation and water model (default ``MjcfOptions()``).
        reference: a reference trajectory of ``scenario`` already computed (skips that run).
        mj_scenario: generate the MJCF from this scenario instead (same duration, gait and
            initial state expected): the way to plant a discrepancy, e.g. a stiffness x 1.5.
        progress: tqdm bars while simulating.
    """
    options = mj_options or MjcfOptions()
    wall = {}
    if reference is None:
        reference, wall["reference"] = run_reference(scenario, progress)
    elif reference.backend != "reference":
        raise ValueError(f"reference trajectory has backend {reference.backend!r}")
    target = mj_scenario or scenario
    if target.duration != scenario.duration or target.output_rate != scenario.output_rate:
        raise ValueError("mj_scenario must keep the scenario's duration and output rate")
    mujoco, wall["mujoco"] = run_mujoco(target, options, progress)
    ground = (options.ground or "law") if scenario.ground is not None else None
    if ground is not None:  # how the ground acted, beside the solver's water mode
        mujoco.metadata.setdefault("solver", {}).setdefault("ground", ground)
    metrics = all_metrics(scenario, reference, mujoco, ground)
    return Report(
        scenario,
        options,
        reference,
        mujoco,
        metrics,
        wall,
        mj_scenario,
    )


@dataclass
class CrossValidation:
    """Reports of several scenarios and MuJoCo water models, plus what spans them.

    Attributes:
        reports: one per (scenario, water model), in run order.
        ranking: per water model, whether gait 1 vs gait 2 is ranked alike (when both ran).
        convergence: the study of ``compare.convergence`` (or None).
        calibration: the native-coefficient fit of ``compare.calibration`` (or None).
        videos: file names of rendered videos, relative to the report folder.
        notes: what the run left out and why (e.g. the native calibration under "volume").
        refinement: the crawl's step and chain refinement of ``compare.crawl_refinement``
            (or None).
    """

    reports: list[Report] = field(default_factory=list)
    convergence: Any = None
    calibration: Any = None
    videos: dict[str, str] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    refinement: Any = None

    @property
    def ranking(self) -> dict[str, Metric]:
        """Per water mode (``Report.mode``), whether gait 1 vs gait 2 is ranked alike (on the
        ground: crawl_gait1 vs crawl_gait2, unless either is a documented deviation of the
        mode, which then cannot rank them)."""
        out = {}
        for mode in dict.fromkeys(r.mode for r in self.reports):
            for pair in (("gait1", "gait2"), CRAWL_RANKED):
                speeds = {}
                for r in self.reports:
                    if r.mode != mode or r.scenario.name not in pair:
                        continue
                    if r.verdict == "DEVIATION":
                        break
                    try:
                        m = r.metric(speed_metric_name(r.scenario))
                    except KeyError:
                        continue
                    speeds[r.scenario.name] = {"reference": m.reference, "mujoco": m.mujoco}
                else:
                    if len(speeds) == 2:
                        out[mode] = ranking_metric(
                            {"gait1": speeds[pair[0]], "gait2": speeds[pair[1]]}
                        )
        return out

    def crawl_speeds(self) -> list[dict[str, Any]]:
        """Per crawl wave (``compare.crawl``), its speeds [m/s] on the reference and on each
        MuJoCo ground path, for the law's anisotropic friction and the isotropic one side by
        side (empty without crawl reports that measured a speed)."""
        from .crawl import ISO_SUFFIX, PREFIX, WAVES

        rows = []
        for wave in WAVES:
            row: dict[str, Any] = {"wave": wave}
            for friction, name in (
                ("anisotropic", f"{PREFIX}{wave}"),
                ("isotropic", f"{PREFIX}{wave}{ISO_SUFFIX}"),
            ):
                for r in self.reports:
                    if r.scenario.name != name or r.ground_mode is None:
                        continue
                    try:
                        m = r.metric("speed_error")
                    except KeyError:
                        continue
                    row.setdefault(friction, {"reference": m.reference})[r.ground_mode] = m.mujoco
                    row.setdefault("heading", {}).setdefault(friction, {})
                    heading = row["heading"][friction]
                    period = r.scenario.gait.period
                    heading["reference"] = math.degrees(r.reference.swimming_heading(period))
                    heading[r.ground_mode] = math.degrees(r.mujoco.swimming_heading(period))
                    row["body_length"] = r.scenario.params.n_modules * r.scenario.params.rest_length
            if "anisotropic" in row or "isotropic" in row:
                rows.append(row)
        return rows

    @property
    def passed(self) -> bool:
        """Every report passes or deviates only as documented, and every ranking passes."""
        reports = all(r.verdict != "FAIL" for r in self.reports)
        return reports and all(m.passed for m in self.ranking.values())

    @property
    def deviations(self) -> dict[str, Deviation]:
        """The reports shown as DEVIATION, by label."""
        return {r.label: r.deviation for r in self.reports if r.verdict == "DEVIATION"}

    def to_dict(self) -> dict[str, Any]:
        d = {
            "passed": self.passed,
            "deviations": {k: dataclasses.asdict(d) for k, d in self.deviations.items()},
            "reports": {r.label: r.to_dict() for r in self.reports},
            "ranking": {w: m.to_dict() for w, m in self.ranking.items()},
            "convergence": None if self.convergence is None else self.convergence.to_dict(),
            "calibration": None if self.calibration is None else self.calibration.to_dict(),
            "videos": self.videos,
        }
        if self.notes:
            d["notes"] = self.notes
        if self.refinement is not None:
            d["refinement"] = self.refinement.to_dict()
        if self.crawl_speeds():
            d["crawl_speeds"] = self.crawl_speeds()
        return d

    def verdict_lines(self) -> list[str]:
        """One line per report and ranking: PASS/FAIL and the failing metrics."""
        lines = []
        for r in self.reports:
            extra = "" if r.passed else "  failing: " + ", ".join(r.failed)
            if r.deviation is not None:
                extra += f" (documented deviation: {r.deviation.why} {r.deviation.doc})"
            lines.append(f"  {r.verdict:<9}  {r.label:<16}{extra}")
        for water, m in self.ranking.items():
            tag = "PASS" if m.passed else "FAIL"
            alike = f"gait 1 vs gait 2 ranked alike: {m.passed}"
            lines.append(f"  {tag:<9}  ranking/{water:<8} {alike}")
        for r in self.reports:
            lines += [f"  skip  {r.label}: {why}" for why in r.skipped.values()]
        lines += [f"  note  {n}" for n in self.notes]
        return lines

    def write(self, folder: str | Path, html: str | None = None) -> dict[str, Path]:
        """Write ``report.json`` (and ``index.html`` when given), each atomically.

        The HTML is rendered by the caller first, so that an interrupted run writes neither
        (the JSON is only written once the page exists in memory).
        """
        folder = Path(folder)
        text = json.dumps(self.to_dict(), indent=1, default=json_default, allow_nan=True)
        paths = {"json": write_atomic(folder / "report.json", text + "\n")}
        if html is not None:
            paths["html"] = write_atomic(folder / "index.html", html)
        return paths
