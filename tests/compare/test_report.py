"""The harness can fail: planted discrepancies fail the metrics that physics says they must."""

from __future__ import annotations

import dataclasses
import json

import pytest

from compare import page
from compare.paper import Job, run_job
from compare.report import CrossValidation, compare_backends, run_reference
from custom_model import scenarios
from custom_model.gaits import GAIT1
from softsnake_mj import MjcfOptions

SHAPE = ("bend_rms", "extension_rms")


@pytest.fixture(scope="module")
def fast_gait():
    """Gait 1 at omega = 2 rad/s for two periods (6.3 s): the same wave, four times faster,
    so that a test swims two full strokes in seconds of wall time."""
    gait = dataclasses.replace(GAIT1, omega=2.0, name="gait1-fast")
    scenario = scenarios.gait_scenario("gait1-fast", gait, duration=2 * gait.period)
    reference, _ = run_reference(scenario)
    return scenario, reference


def verdicts(report):
    return {m.name: m.passed for m in report.metrics}


def test_unplanted_comparison_passes(fast_gait) -> None:
    scenario, ref = fast_gait
    report = compare_backends(scenario, MjcfOptions(water="law"), reference=ref)
    assert report.passed, report.failed


def test_planted_stiffness_fails_the_shape_metrics(fast_gait) -> None:
    """Tendon stiffness x 1.5 with the same actuator gain k_p (free extension / 1.5): the rest
    bend and extension shrink by 1/1.5, i.e. by ~0.9 rad of the +-2.6 rad swing, far beyond
    the 0.15 rad and 3 mm tolerances."""
    scenario, ref = fast_gait
    p = scenario.params
    stiff = dataclasses.replace(
        p, stiffness=1.5 * p.stiffness, free_extension=p.free_extension / 1.5
    )
    assert stiff.pressure_gain == pytest.approx(p.pressure_gain)
    planted = dataclasses.replace(scenario, params=stiff)
    report = compare_backends(scenario, MjcfOptions(), reference=ref, mj_scenario=planted)
    v = verdicts(report)
    assert not any(v[m] for m in SHAPE), report.failed
    assert report.metric("bend_rms").value > 0.4  # ~ (1 - 1/1.5) x the RMS bend of 1.8 rad


def test_planted_drag_fails_the_paths_not_the_shape(fast_gait) -> None:
    """Water drag x 1.5 changes how far and where the snake swims, not how it bends (the
    bend follows the pressures through the stiff actuators): paths fail, shape passes."""
    scenario, ref = fast_gait
    water = dataclasses.replace(
        scenario.water, drag_coefficient=1.5 * scenario.water.drag_coefficient
    )
    planted = dataclasses.replace(scenario, water=water)
    report = compare_backends(scenario, MjcfOptions(), reference=ref, mj_scenario=planted)
    v = verdicts(report)
    assert not v["head_rms"], report.failed
    assert all(v[m] for m in SHAPE), report.failed


def test_mj_scenario_must_keep_duration(fast_gait) -> None:
    scenario, ref = fast_gait
    other = dataclasses.replace(scenario, duration=1.0)
    with pytest.raises(ValueError, match="duration"):
        compare_backends(scenario, reference=ref, mj_scenario=other)


@pytest.mark.slow
def test_job_writes_report_with_every_metric(tmp_path) -> None:
    job = Job(
        scenarios=("drop",),
        waters=("law",),
        duration=2.0,  # floating for the last second: the balance metrics apply
        convergence_links=(),
        calibration_evaluations=0,
        videos=False,
    )
    cv, written = run_job(job, tmp_path, progress=False, log=lambda s: None)
    data = json.loads((tmp_path / "report.json").read_text())
    report = data["reports"]["drop/law"]
    names = {m.name for m in cv.reports[0].metrics}
    assert set(report["metrics"]) == names
    assert {"head_rms", "water_fz_rms", "equilibrium_depth", "submerged_mean_diff"} <= names
    for m in report["metrics"].values():
        assert {"value", "reference", "mujoco", "tolerance", "passed"} <= m.keys()
        assert m["tolerance"]["why"]
    html = (tmp_path / "index.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and "data:image/png;base64," in html
    assert "Submerged skin points" in html and "<script" not in html
    assert (tmp_path / "trajectories" / "drop-reference.npz").exists()
    assert data["passed"] == cv.passed


def test_interrupted_job_leaves_no_half_written_report(tmp_path, monkeypatch) -> None:
    (tmp_path / "report.json").write_text('{"old": true}')

    def interrupted(cv: CrossValidation, title: str = "") -> str:
        raise KeyboardInterrupt

    monkeypatch.setattr(page, "render", interrupted)
    job = Job(
        scenarios=("drop",),
        waters=("law",),
        duration=0.5,
        convergence_links=(),
        calibration_evaluations=0,
        videos=False,
        save_trajectories=False,
    )
    with pytest.raises(KeyboardInterrupt):
        run_job(job, tmp_path, progress=False, log=lambda s: None)
    assert json.loads((tmp_path / "report.json").read_text()) == {"old": True}
    assert not (tmp_path / "index.html").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_job_rejects_bad_names() -> None:
    with pytest.raises(ValueError, match="Job.scenarios"):
        Job(scenarios=("swim",))
    with pytest.raises(ValueError, match="Job.waters"):
        Job(waters=("volume",))


@pytest.mark.slow
def test_the_job_measures_the_convergence_alike_on_one_core_and_two(tmp_path, monkeypatch) -> None:
    """With two cores the job's convergence runs go to its second process before the studies
    (``compare.background.Background``), on one core they run in the job's own process after them:
    the study is the same, wall times aside."""
    from compare import paper

    job = Job(
        scenarios=("gait1",),
        waters=("law",),
        duration=0.5,
        convergence_links=(2,),
        convergence_couplings=("equality",),
        timestep_factors=(0.5,),
        timestep_links=2,
        calibration_evaluations=0,
        videos=False,
        save_trajectories=False,
    )
    studies, logs = {}, {1: [], 2: []}
    for cores in (1, 2):
        monkeypatch.setattr(paper, "usable_cores", lambda cores=cores: cores)
        cv, _ = run_job(job, tmp_path / str(cores), progress=False, log=logs[cores].append)
        rows = [{**r.to_dict(), "wall_s": 0} for r in cv.convergence.rows]
        studies[cores] = json.dumps(rows)
    assert studies[1] == studies[2] and len(json.loads(studies[1])) == 3
    where = [[line for line in logs[n] if line.startswith("[convergence]")] for n in (1, 2)]
    assert "background" not in where[0][0] and "(run in the background)" in where[1][0]
