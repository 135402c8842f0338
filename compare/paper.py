"""The main job: the paper's three studies on both backends, cross-validated, in one report;
on the ground (``Job(terrain="ground")``) the crawling studies of ``compare.crawl`` instead."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from custom_model import scenarios
from custom_model.params import WATER_MODELS, WaterParams
from custom_model.scenarios import Scenario
from custom_model.trajectory import Trajectory
from softsnake_mj.options import MjcfOptions

from . import page
from .backends import MJ_GROUNDS, MJ_WATERS
from .background import Background, usable_cores
from .calibration import calibrate_native
from .convergence import DEFAULT_LINKS, convergence_runs, measure_convergence
from .crawl import (
    CRAWL_STUDIES,
    REFINE_STUDY,
    crawl_study,
    is_crawl,
    measure_refinement,
    refinement_runs,
    study_options,
)
from .report import CrossValidation, compare_backends, run_reference

STUDIES = ("drop", "gait1", "gait2")
TERRAINS = ("water", "ground")  # Job.terrain: the swimming studies, or the crawling ones
TERRAIN_STUDIES = {"water": STUDIES, "ground": CRAWL_STUDIES}
# Frames per second of the job's videos (Job.video_fps: None). The gaits are slow: a wave of
# the paper has a 12.6 s period (126 frames a period at 10 fps), gait 1 swims 0.7 mm a frame
# and a 3.6 mm/s crawl moves 0.36 mm; a drop lands within a few tenths of a second. The frames
# are the job's largest cost (a CPU renderer: ~40 ms a side-by-side frame beside the runs).
GAIT_VIDEO_FPS = 10.0
DROP_VIDEO_FPS = 30.0
# Why the swimming job's convergence study and native calibration do not run on the ground.
GROUND_SWIM_ONLY = (
    "convergence study and native calibration skipped: both are the swimming job's (gait 1 "
    "and gait 2 afloat, the native water's coefficients); the ground job refines the law "
    "path's step and chain on {study} instead"
)
# Why the native calibration does not run under another law than the paper's.
NO_CALIBRATION = (
    "native calibration skipped: it fits the coefficients of the points law's native "
    "approximation (drag sphere and support spheres); the {law} law's native variant derives "
    "all of its coefficients from the law (softsnake_mj.water.volume_native) and has no fit"
)


def study(name: str, law: str = "points", duration: float | None = None) -> Scenario:
    """The paper's study ``name`` under the water law ``law`` (``WaterParams.model``).

    Under "points" it is ``scenarios.by_name`` (the paper's water, unchanged); any other law
    gets ``WaterParams(model=law)`` with the default hull and drag fields (SPEC 4b), and the
    gaits then start from that law's floating equilibrium. A crawl study
    (``compare.crawl.CRAWL_STUDIES``) runs on dry land: ``law`` must then be "points" (the
    default, ignored) or "none".
    """
    if is_crawl(name):
        if law not in ("points", "none"):
            raise ValueError(
                f"{name} is a crawl on dry land (WaterParams(model='none')); the water law "
                f"{law!r} is for the swimming studies"
            )
        return crawl_study(name, duration)
    if law not in WATER_MODELS:
        raise ValueError(f"unknown water law {law!r}; choose one of {WATER_MODELS}")
    if law == "points":
        return scenarios.by_name(name, duration)
    if name not in scenarios.SCENARIOS:
        return scenarios.by_name(name, duration)  # raises the one unknown-scenario error
    extra = {} if duration is None else {"duration": duration}
    return scenarios.SCENARIOS[name](water=WaterParams(model=law), **extra)


@dataclass
class Job:
    """What a cross-validation run does (defaults: the full paper job).

    Attributes:
        scenarios: names of the studies to run (None: the terrain's, ``TERRAIN_STUDIES``:
            "drop", "gait1", "gait2" afloat, ``compare.crawl.CRAWL_STUDIES`` on the ground).
        terrain: "water" (the paper's swimming studies) or "ground" (the crawling studies of
            ``compare.crawl``, on dry land).
        law: the water law of every study on both backends (``WaterParams.model``: "points",
            the paper's, "volume", SPEC 4b, or "none"); on the ground dry land ("points", the
            default, or "none").
        waters: MuJoCo water models to compare against the reference (afloat).
        grounds: MuJoCo ground paths to compare against the reference (on the ground,
            ``MjcfOptions.ground``: "law", "native").
        options: MuJoCo options besides the water model.
        duration: simulated seconds of every study (None: each study's own).
        convergence_links: link counts of the convergence study on gait 1 (empty: none).
        convergence_couplings: couplings of that study.
        free_max_links: largest link count run with "free" coupling: its zigzag modes make
            the runs diverge or crawl (the 16-link "points" run substeps most of its splashes
            and takes ~2 min) without ever approaching the reference.
        timestep_factors: the derived timestep scaled by these factors at
            ``timestep_links`` links, to separate the error of the step from the chain's.
        calibration_evaluations: MuJoCo runs of the native fit (0: no fit; needs gait 1 and
            gait 2 and the native water).
        videos: render a side-by-side video of each study (needs ``softsnake_mj.render``).
        save_trajectories: write every trajectory under ``trajectories/``.
        refinement: on the ground, refine the law path's step and chain on
            ``compare.crawl.REFINE_STUDY`` (when it runs; ``compare.crawl.refinement_runs``).
        video_fps: frames per second of the videos (None: :func:`study_video_fps`, 30 for
            the drops and 10 for the gaits, whose waves have a 12.6 s period).
    """

    scenarios: Sequence[str] | None = None
    terrain: str = "water"
    law: str = "points"
    waters: Sequence[str] = MJ_WATERS
    grounds: Sequence[str] = MJ_GROUNDS
    options: MjcfOptions = field(default_factory=MjcfOptions)
    duration: float | None = None
    convergence_links: Sequence[int] = DEFAULT_LINKS
    convergence_couplings: Sequence[str] = ("equality", "free")
    free_max_links: int = 8
    timestep_factors: Sequence[float] = (0.25,)
    timestep_links: int = 4
    calibration_evaluations: int = 16
    videos: bool = True
    save_trajectories: bool = True
    refinement: bool = True
    video_fps: float | None = None

    def __post_init__(self) -> None:
        if self.terrain not in TERRAINS:
            raise ValueError(f"Job.terrain must be one of {TERRAINS}, got {self.terrain!r}")
        allowed = TERRAIN_STUDIES[self.terrain]
        if self.scenarios is None:
            self.scenarios = allowed
        bad = [s for s in self.scenarios if s not in allowed]
        if bad or not self.scenarios:
            raise ValueError(
                f"Job.scenarios must be a non-empty subset of {sorted(allowed)} on the "
                f"{self.terrain} (Job.terrain), got {list(self.scenarios)}"
            )
        if self.law not in WATER_MODELS:
            raise ValueError(f"Job.law must be one of {WATER_MODELS}, got {self.law!r}")
        if self.terrain == "ground" and self.law not in ("points", "none"):
            raise ValueError(
                f"Job.law={self.law!r}: the ground studies run on dry land "
                "(WaterParams(model='none')); leave Job.law at its default or 'none'"
            )
        bad = [w for w in self.waters if w not in MJ_WATERS]
        if bad or not self.waters:
            raise ValueError(
                f"Job.waters must be a non-empty subset of {MJ_WATERS}, got {self.waters}"
            )
        bad = [g for g in self.grounds if g not in MJ_GROUNDS]
        if bad or not self.grounds:
            raise ValueError(
                f"Job.grounds must be a non-empty subset of {MJ_GROUNDS}, got {self.grounds}"
            )
        if self.calibration_evaluations < 0:
            raise ValueError(
                f"Job.calibration_evaluations must be >= 0, got {self.calibration_evaluations}"
            )


def run_job(
    job: Job,
    out: str | Path,
    progress: bool = True,
    log: Callable[[str], None] = print,
) -> tuple[CrossValidation, dict[str, Path]]:
    """Run ``job``, write ``out/report.json`` and ``out/index.html`` (and trajectories and
    videos), and return the cross-validation and the written paths.

    Nothing of the report is written until everything has run: an interrupted job leaves the
    previous report (or none), never a half-written one. Trajectories are written as they
    finish, each atomically. With two cores or more a second process (:class:`Background`)
    does the work that needs no reference while the main one runs the studies: it warms the
    kernels, runs the MuJoCo models of the convergence study (afloat) or of the refinement (on
    the ground) and renders each study's video.
    """
    helper = Background(usable_cores() > 1 and (job.videos or bool(_reference_free(job))))
    try:
        helper.warm()
        videos = None
        if job.videos:
            videos = VideoJob(out, job.video_fps, log, background=helper, progress=progress)
        result = _run_job(job, Path(out), progress, log, videos, helper)
        helper.join()
        return result
    finally:
        helper.close()


def _run_job(
    job: Job,
    out: Path,
    progress: bool,
    log: Callable[[str], None],
    videos: VideoJob | None,
    helper: Background,
) -> tuple[CrossValidation, dict[str, Path]]:
    cv = CrossValidation()
    refs: dict[str, tuple[Scenario, Trajectory]] = {}
    written: dict[str, Path] = {}
    ground = job.terrain == "ground"
    runs = _reference_free(job)  # the runs that need no reference, in the helper meanwhile
    convergence = refinement = None
    if "refinement" in runs:
        refinement = helper.submit(
            refinement_runs, study(REFINE_STUDY, job.law, job.duration), job.options
        )
    if "convergence" in runs:
        convergence = helper.submit(
            convergence_runs,
            study("gait1", job.law, job.duration),
            job.convergence_links,
            job.waters,
            job.convergence_couplings,
            job.options,
            timestep_factors=job.timestep_factors,
            free_max_links=job.free_max_links,
            timestep_links=job.timestep_links,
            progress=progress and not helper.active,
        )
    for name in job.scenarios:
        scenario = study(name, job.law, job.duration)
        what = "dry land, on the ground" if ground else f"{job.law} water"
        log(f"[{name}] reference model ({what}) ...")
        ref, wall = run_reference(scenario, progress)
        refs[name] = (scenario, ref)
        if job.save_trajectories:
            written[f"{name}-reference"] = ref.save(out / "trajectories" / f"{name}-reference.npz")
        for mode in job.grounds if ground else job.waters:
            log(f"[{name}] MuJoCo, {mode} {'ground' if ground else 'water'} ...")
            helper.wait_warm()
            field_name = "ground" if ground else "water"
            options = dataclasses.replace(job.options, **{field_name: mode})
            options = study_options(scenario, options)  # afloat: unchanged
            report = compare_backends(scenario, options, reference=ref, progress=progress)
            report.wall["reference"] = wall
            cv.reports.append(report)
            if videos is not None:
                videos.add(name, report.reference, report.mujoco)
            if job.save_trajectories:
                stem = f"{name}-mujoco-{'ground-' if ground else ''}{mode}"
                written[stem] = report.mujoco.save(out / "trajectories" / f"{stem}.npz")
            tag = "PASS" if report.passed else "FAIL: " + ", ".join(report.failed)
            if ground and report.verdict == "DEVIATION":
                tag = "DEVIATION (documented): " + ", ".join(report.failed)
            log(f"[{name}] {report.mode}: {tag}")
    if ground:
        _ground_extras(job, cv, refs, refinement, log)
    calibrate = job.calibration_evaluations and {"gait1", "gait2"} <= refs.keys()
    if calibrate and "native" in job.waters and job.law != "points":
        cv.notes.append(NO_CALIBRATION.format(law=job.law))
        log(f"[calibration] {cv.notes[-1]}")
    elif calibrate and "native" in job.waters:
        log("[calibration] native water fitted on gait 1, checked on gait 2 ...")
        cv.calibration = calibrate_native(
            refs["gait1"],
            refs["gait2"],
            job.options,
            max_evaluations=job.calibration_evaluations,
            progress=progress,
        )
    if convergence is not None:  # measured after the calibration: its runs had that long
        where = " (run in the background)" if helper.active else ""
        log(f"[convergence] gait 1 against links per module{where} ...")
        scenario, ref = refs["gait1"]
        cv.convergence = measure_convergence(scenario, ref, convergence())
    if videos is not None:
        cv.videos = videos.names()
    log("[report] writing ...")
    html = page.render(cv)  # drawn while the child renders the last videos
    if videos is not None:
        videos.result()
        written.update({f"video {k}": out / v for k, v in cv.videos.items()})
    written.update(cv.write(out, html))
    return cv, written


def _ground_extras(
    job: Job,
    cv: CrossValidation,
    refs: dict[str, tuple[Scenario, Trajectory]],
    refinement: Callable[[], list] | None,
    log: Callable[[str], None],
) -> None:
    """The ground job's refinement of the law path (``refinement``: the result of its runs,
    :func:`compare.crawl.refinement_runs`) and the note on what it leaves out."""
    if job.convergence_links or job.calibration_evaluations:
        cv.notes.append(GROUND_SWIM_ONLY.format(study=REFINE_STUDY))
        log(f"[note] {cv.notes[-1]}")
    if refinement is not None:
        log(f"[refinement] law path on {REFINE_STUDY}: smaller steps, more links ...")
        scenario, ref = refs[REFINE_STUDY]
        cv.refinement = measure_refinement(scenario, ref, refinement())
        log(f"[refinement] {cv.refinement.verdict()}")


def _reference_free(job: Job) -> tuple[str, ...]:
    """The job's studies whose MuJoCo runs need no reference ("convergence", on gait 1
    afloat; "refinement", on the ground's REFINE_STUDY): they run first in the job's second
    process, measured once the references are there."""
    out = ()
    if job.terrain == "water" and job.convergence_links and "gait1" in job.scenarios:
        out += ("convergence",)
    ground = job.terrain == "ground" and "law" in job.grounds
    if ground and job.refinement and REFINE_STUDY in job.scenarios:
        out += ("refinement",)
    return out


class VideoJob:
    """One side-by-side video (reference | MuJoCo) per study, of its first water model (or
    ground path), at ``fps`` frames per second (None: :func:`study_video_fps`), written under
    ``out/videos/``.

    With an active ``background`` process (a :class:`Background`, which its owner stops) each
    study's video renders there from the moment :meth:`add` hands it over, while the caller
    runs the next studies; :meth:`result` waits for all of them. Rendering is the main job's
    largest single cost (about half of ``softsnake paper`` on a CPU renderer). Progress bars
    are shown for foreground rendering only (two processes would interleave them); a failure
    in the child is raised by :meth:`result`.
    """

    def __init__(
        self,
        out: Path,
        fps: float | None,
        log: Callable[[str], None],
        *,
        background: Background,
        progress: bool = True,
    ) -> None:
        self._out, self._fps, self._log, self._progress = Path(out), fps, log, progress
        self._queued: list[tuple[str, Trajectory, Trajectory, float]] = []
        self._pending: list[Callable[[], dict[str, str]]] = []
        self._helper = background

    def add(self, name: str, reference: Trajectory, mujoco: Trajectory) -> None:
        """Queue the video of study ``name`` (a study's later reports add nothing)."""
        if any(q[0] == name for q in self._queued):
            return
        fps = self._fps or study_video_fps(name)
        self._queued.append((name, reference, mujoco, fps))
        where = "in the background" if self._helper.active else "at the end"
        seconds = math.ceil(reference.t[-1])
        self._log(f"[video] videos/{name}.mp4 ({seconds} s at {fps:g} fps), {where}")
        if self._helper.active:
            args = ([self._queued[-1]], self._out, False)
            self._pending.append(self._helper.submit(render_pairs, *args))

    def names(self) -> dict[str, str]:
        """The file names (relative to ``out``) by study of the videos queued so far."""
        return {name: video_file(name) for name, *_ in self._queued}

    def result(self) -> dict[str, str]:
        """The videos' file names (relative to ``out``) by study (:meth:`names`), once all
        are written."""
        if not self._helper.active:
            return render_pairs(self._queued, self._out, self._progress)
        videos = {}
        for pending in self._pending:
            videos.update(pending())
        return videos


def study_video_fps(name: str) -> float:
    """The video frame rate of study ``name`` when the job sets none: DROP_VIDEO_FPS for a
    drop ("drop", "crawl_drop"), GAIT_VIDEO_FPS for a gait."""
    return DROP_VIDEO_FPS if name.endswith("drop") else GAIT_VIDEO_FPS


def video_file(name: str) -> str:
    """The video of study ``name``, relative to the job's folder."""
    return f"videos/{name}.mp4"


def render_pairs(
    sources: Sequence[tuple[str, Trajectory, Trajectory, float]],
    out: Path,
    progress: bool,
) -> dict[str, str]:
    """Render each ``(name, reference, mujoco, fps)`` side by side to
    ``out/videos/<name>.mp4``; returns the file names relative to ``out`` by name."""
    from softsnake_mj.render import render_video

    videos = {}
    for name, ref, mj, fps in sources:
        rel = video_file(name)
        render_video((ref, mj), Path(out) / rel, fps=fps, progress=progress)
        videos[name] = rel
    return videos
