"""The cross-validation under the volume law: the law on both backends, its own water
metrics (displaced volume for submerged points), labels that say the law, the native
calibration skipped with a note, and the report page playing its videos inline."""

from __future__ import annotations

import json

import numpy as np
import pytest

from compare import page
from compare.metrics import all_metrics
from compare.paper import Job, run_job, study
from custom_model import scenarios
from custom_model.params import WaterParams

from .test_metrics import by_name, shifted, straight_swim


def with_slices(traj, area: float, n_slices: int = 60):
    """``traj`` with a level hull of ``n_slices`` slices, each of submerged area ``area``."""
    T = len(traj)
    traj.slice_centre = np.zeros((T, n_slices, 3))
    traj.slice_force = np.zeros((T, n_slices, 3))
    traj.slice_force[..., 2] = 0.3 * 9.81 / n_slices  # the weight, as the skin forces
    traj.slice_moment = np.zeros((T, n_slices, 3))
    traj.slice_area = np.full((T, n_slices), area)
    traj.slice_length = np.full((T, n_slices), 0.45 / n_slices)
    return traj


def test_volume_metrics_compare_displaced_volume_not_points() -> None:
    """Under "volume" the submerged point count gives way to the displaced hull volume as
    buoyancy, rho g V / W; a MuJoCo hull displacing 10 % more measures exactly 10 % of the
    reference's buoyancy; the speed ratio is held to speed_ratio_volume's 10 %; without slices
    on one side the volume metric is skipped with its reason."""
    s = scenarios.drop(water=WaterParams(model="volume"), duration=2.0)
    area = 6.667e-4  # m^2: the floating hull (docs/volume.md)
    ref = with_slices(straight_swim(0.0, 2.0), area)
    mj = with_slices(shifted(ref, [0, 0, 0]), 1.1 * area)
    m = by_name(all_metrics(s, ref, mj))
    assert "submerged_mean_diff" not in m and "equilibrium_depth" not in m
    buoyancy = 1000 * 9.81 * area * 0.45 / s.params.weight
    assert m["displaced_volume_rms"].reference == pytest.approx(buoyancy, rel=1e-12)
    assert m["displaced_volume_rms"].value == pytest.approx(0.1 * buoyancy, rel=1e-9)
    assert m["equilibrium_depth_volume"].value == 0.0 and m["equilibrium_force"].passed
    mj.slice_area = None
    assert "displaced_volume_rms" not in by_name(all_metrics(s, ref, mj))
    swim = scenarios.gait1(water=WaterParams(model="volume"))
    t = swim.duration
    ratio = by_name(all_metrics(swim, straight_swim(0.01, t), straight_swim(0.0105, t)))
    assert "speed_ratio" not in ratio
    assert (
        ratio["speed_ratio_volume"].value == pytest.approx(1.05)
        and ratio["speed_ratio_volume"].passed
    )
    slow = by_name(all_metrics(swim, straight_swim(0.01, t), straight_swim(0.0085, t)))
    assert not slow["speed_ratio_volume"].passed  # 15 % off: within points' 25 %, not 10 %


def test_study_passes_the_law_and_keeps_the_paper_scenarios() -> None:
    assert study("gait1") == scenarios.gait1()
    assert study("drop", "volume", 1.0).water == WaterParams(model="volume")
    assert study("drop", "volume", 1.0).duration == 1.0
    with pytest.raises(ValueError, match="unknown water law"):
        study("drop", "bubbles")
    with pytest.raises(ValueError, match="Job.law"):
        Job(law="bubbles")


@pytest.mark.slow
def test_volume_job_labels_the_law_and_skips_the_calibration(tmp_path) -> None:
    """A short paper job under "volume": every report runs the law on both backends, the
    labels and report.json say so, the native report states the metric it cannot compute,
    and the native calibration is skipped with a note (it fits the points law's spheres)."""
    job = Job(
        scenarios=("drop", "gait1", "gait2"),
        law="volume",
        duration=0.3,
        convergence_links=(),
        calibration_evaluations=4,
        videos=False,
        save_trajectories=False,
    )
    cv, _ = run_job(job, tmp_path, progress=False, log=lambda s: None)
    labels = [r.label for r in cv.reports]
    assert labels == [f"{s}/volume/{w}" for s in job.scenarios for w in ("law", "native")]
    assert cv.calibration is None and "native calibration skipped" in cv.notes[0]
    data = json.loads((tmp_path / "report.json").read_text())
    assert set(data["reports"]) == set(labels) and data["notes"] == cv.notes
    for r in cv.reports:
        names = {m.name for m in r.metrics}
        assert r.reference.slice_area is not None and "submerged_mean_diff" not in names
        assert data["reports"][r.label]["law"] == "volume"
        if r.options.water == "law":
            assert "displaced_volume_rms" in names and not r.skipped
        else:
            assert "displaced_volume_rms" in r.skipped
    html = (tmp_path / "index.html").read_text()
    assert "native calibration skipped" in html and "water law <code>volume</code>" in html


@pytest.mark.slow
def test_page_plays_every_video_inline_and_points_keeps_its_keys(tmp_path) -> None:
    """Every video is a <video> player with its path relative to the page; a points job keeps
    its labels and report keys (no law, skipped or notes keys)."""
    job = Job(
        scenarios=("drop",),
        waters=("law",),
        duration=0.2,
        convergence_links=(),
        calibration_evaluations=0,
        videos=False,
        save_trajectories=False,
    )
    cv, _ = run_job(job, tmp_path, progress=False, log=lambda s: None)
    assert [r.label for r in cv.reports] == ["drop/law"]
    assert not {"law", "skipped"} & cv.reports[0].to_dict().keys()
    assert "notes" not in cv.to_dict()
    cv.videos = {"drop": "videos/drop.mp4", "gait1": "videos/gait1.mp4"}
    html = page.render(cv)
    for rel in cv.videos.values():
        assert f'<video controls preload="metadata" width="100%" src="{rel}">' in html
    assert html.count("<video ") == 2  # each once, in the videos section
    assert '<a href="#video-drop">videos/drop.mp4</a>' in html  # the drop report points to it
