"""The crawling studies (``compare.crawl``): their scenarios, the crawl verdict's arithmetic
(speed floor, targets per MuJoCo ground path, ground forces), the native ground's documented
deviation, and the ground job through the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from compare import crawl
from compare.metrics import all_metrics, crawl_speed_error, crawl_speed_floor
from compare.paper import TERRAIN_STUDIES, Job, study
from compare.report import CrossValidation, Report
from compare.tolerances import CRAWL_SPEED_FLOOR, CRAWL_TARGETS, TOLERANCES
from custom_model.statics import rest_equilibrium
from softsnake_cli.main import main
from softsnake_mj.options import MjcfOptions

from .test_metrics import by_name, shifted, straight_swim

L = 0.45  # m, the rest body length n L0 of the 3-module snake
WEIGHT = 0.3 * 9.81  # N


def straight_crawl(speed: float, t_end: float, slices: int = 120, backend: str = "reference"):
    """A rigid straight snake gliding along +x at ``speed`` [m/s] on the ground, its weight
    shared evenly by ``slices`` contacts under it, no friction."""
    traj = straight_swim(speed, t_end, backend=backend)
    T = len(traj)
    xs = np.linspace(0.0, L, slices)
    traj.contact_point = np.zeros((T, slices, 3))
    traj.contact_point[..., 0] = xs[None, :] + speed * traj.t[:, None]
    traj.contact_normal = np.full((T, slices), WEIGHT / slices)
    traj.contact_friction = np.zeros((T, slices, 3))
    traj.skin_force = np.zeros_like(traj.skin_force)  # dry land: no water force
    traj.submerged = np.zeros_like(traj.submerged)
    return traj


def crawl_report(name: str, ref, mj, ground: str = "law") -> Report:
    scenario = crawl.crawl_study(name)
    options = MjcfOptions(ground=ground)
    metrics = all_metrics(scenario, ref, mj, ground)
    return Report(scenario, options, ref, mj, metrics)


# -- the studies ---------------------------------------------------------------------------------
@pytest.mark.slow
def test_crawl_studies_start_at_rest_on_dry_land_for_three_periods():
    """Every crawl starts at the static rest on the ground (the residual of the reference's
    static forces below rest_equilibrium's 1e-10 N), on dry land, and runs three periods: the
    speed window's two full periods follow one of settling (SPEC 6). The isotropic studies
    differ from the anisotropic ones in the friction only."""
    assert crawl.CRAWL_STUDIES == TERRAIN_STUDIES["ground"]
    for name in crawl.CRAWL_STUDIES:
        s = study(name)
        assert s.water.model == "none" and s.ground is not None and s.name == name
        gait = crawl.wave_of(name)
        if gait is None:
            continue
        assert s.duration == pytest.approx(3 * gait.period)
        mu = {s.ground.mu_forward, s.ground.mu_backward, s.ground.mu_lateral}
        assert mu == ({0.14} if crawl.isotropic(name) else {0.11, 0.14, 0.20})
        mean = gait.mean_pressures(3)
        rest = rest_equilibrium(s.params, s.water, mean, s.ground)
        assert np.allclose(s.q0, rest, atol=1e-12)
    fast, g1 = crawl.WAVES["fast"], crawl.WAVES["gait1"]
    assert fast.omega == 2.0 and fast.delta == g1.delta and fast.actuator_phase == math.pi
    ext = crawl.WAVES["extension"]
    assert ext.actuator_phase == 0.0 and ext.delta == pytest.approx(math.pi / 3)


def test_the_ground_drop_falls_from_three_centimetres_unactuated():
    """The drop is the straight unactuated body at rest on the ground raised by 3 cm: only
    the base height differs from that rest."""
    s = study("crawl_drop")
    zero = np.zeros(6)
    rest = rest_equilibrium(s.params, s.water, zero, s.ground)
    assert s.q0[2] - rest[2] == pytest.approx(crawl.DROP_HEIGHT, abs=1e-12)
    assert np.allclose(np.delete(s.q0, 2), np.delete(rest, 2), atol=1e-12)
    assert s.initial_pressures.max() == 0.0 and s.duration == crawl.DROP_DURATION


def test_crawl_studies_need_dry_land():
    with pytest.raises(ValueError, match="crawl on dry land"):
        study("crawl_gait2", law="volume")
    with pytest.raises(ValueError, match="unknown crawl study"):
        crawl.crawl_study("crawl_backstroke")
    with pytest.raises(ValueError, match=r"Job.scenarios must be a non-empty subset"):
        Job(terrain="ground", scenarios=("gait1",))
    with pytest.raises(ValueError, match="run on dry land"):
        Job(terrain="ground", law="volume")


# -- the verdict's arithmetic --------------------------------------------------------------------
def test_speed_error_is_relative_above_the_floor_and_absolute_below():
    """Above the floor (0.005 L per period: 0.179 mm/s at omega 0.5) the error is relative to
    the reference's speed; below it, to the floor."""
    s = crawl.crawl_study("crawl_gait1")
    floor = crawl_speed_floor(s)
    assert floor == pytest.approx(CRAWL_SPEED_FLOOR * L / s.gait.period, rel=1e-12)
    assert floor == pytest.approx(1.790e-4, rel=1e-3)
    assert crawl_speed_error(s, 1e-3, 1.04e-3) == pytest.approx(0.04, rel=1e-9)
    assert crawl_speed_error(s, 1e-5, 1e-5 + 0.04 * floor) == pytest.approx(0.04, rel=1e-9)


def test_crawl_targets_depend_on_the_ground_path():
    """A crawl 7 % faster on MuJoCo meets native's 10 % but not the law path's 5 %; a path
    0.04 L off meets native's 0.05 L, not the law's 0.03 L (afloat, head_rms allows 0.05 L);
    on dry land there are no water metrics and the ground's forces are compared instead."""
    s = crawl.crawl_study("crawl_gait2")
    t, v = s.duration, 3.6e-3
    ref = straight_crawl(v, t)
    fast = by_name(all_metrics(s, ref, straight_crawl(1.07 * v, t, backend="mujoco"), "law"))
    assert not fast["speed_error"].passed and fast["speed_error"].value == pytest.approx(0.07)
    native = by_name(all_metrics(s, ref, straight_crawl(1.07 * v, t, backend="mujoco"), "native"))
    assert native["speed_error"].passed
    assert native["speed_error"].tolerance == CRAWL_TARGETS["native"]["speed_error"]
    off = shifted(ref, [0.0, 0.04 * L, 0.0])
    law_off, native_off = (by_name(all_metrics(s, ref, off, g)) for g in ("law", "native"))
    assert not law_off["head_rms"].passed and not law_off["com_rms"].passed
    assert native_off["head_rms"].passed and native_off["com_rms"].passed
    assert law_off["head_rms"].tolerance.hi == 0.03 < TOLERANCES["head_rms"].hi
    assert not {"water_fz_rms", "submerged_mean_diff", "speed_ratio"} & set(fast)
    assert fast["ground_support"].value == pytest.approx(0.0, abs=1e-12)  # the weight, exactly
    heavy = straight_crawl(v, t, backend="mujoco")
    heavy.contact_normal = 1.01 * heavy.contact_normal
    m = by_name(all_metrics(s, ref, heavy, "law"))
    assert m["ground_support"].value == pytest.approx(0.01) and not m["ground_support"].passed
    assert m["ground_fz_rms"].value == pytest.approx(0.01) and m["ground_fz_rms"].passed


def test_a_crawl_below_the_floor_has_no_direction_to_judge():
    s = crawl.crawl_study("crawl_gait1_iso")
    ref = straight_crawl(0.5 * crawl_speed_floor(s), s.duration)
    mj = straight_crawl(0.5 * crawl_speed_floor(s), s.duration, backend="mujoco")
    report = crawl_report("crawl_gait1_iso", ref, mj)
    assert "swimming_heading" not in {m.name for m in report.metrics}
    assert "swimming_heading" in report.skipped and report.passed


def test_the_native_ground_deviates_on_anisotropic_friction_only():
    """A native crawl that misses its speed is a documented deviation where the law's friction
    is anisotropic (MuJoCo's friction is symmetric along the tube), a failure on isotropic
    friction, and a failure anywhere when it also misses the shape (not the friction's)."""
    t, v = crawl.crawl_study("crawl_gait2").duration, 3.6e-3
    ref, slow = straight_crawl(v, t), straight_crawl(0.5 * v, t, backend="mujoco")
    assert crawl_report("crawl_gait2", ref, slow, "native").verdict == "DEVIATION"
    assert crawl_report("crawl_gait2", ref, slow, "law").verdict == "FAIL"
    assert crawl_report("crawl_gait2_iso", ref, slow, "native").verdict == "FAIL"
    bent = straight_crawl(0.5 * v, t, backend="mujoco")
    bent.bend = bent.bend + 0.5
    assert crawl_report("crawl_gait2", ref, bent, "native").verdict == "FAIL"
    # The ranking of gait 1 against gait 2 is kept on the law path, not judged where the
    # native path deviates on one of them.
    g1 = crawl_report("crawl_gait1", straight_crawl(0.4e-3, 37.7), straight_crawl(0.4e-3, 37.7))
    cv = CrossValidation(
        [
            g1,
            crawl_report("crawl_gait2", ref, straight_crawl(v, t, backend="mujoco")),
            crawl_report("crawl_gait2", ref, slow, "native"),
            crawl_report("crawl_gait1", g1.reference, g1.mujoco, "native"),
        ]
    )
    assert list(cv.ranking) == ["ground/law"] and cv.ranking["ground/law"].passed
    assert cv.passed  # every report passes or deviates as documented
    speeds = cv.crawl_speeds()
    assert [r["wave"] for r in speeds] == ["gait1", "gait2"]
    assert speeds[1]["anisotropic"]["native"] == pytest.approx(0.5 * v)


def test_report_labels_say_the_ground_path():
    t = 1.0
    ref, mj = straight_crawl(0.0, t), straight_crawl(0.0, t, backend="mujoco")
    r = crawl_report("crawl_drop", ref, mj, "native")
    assert r.mode == "ground/native" and r.label == "crawl_drop/ground/native"
    assert r.to_dict()["ground"] == "native"


# -- a ground study on MuJoCo -------------------------------------------------------------------
# The law path's derived step (softsnake_mj.model.timestep: the ground's regularised friction,
# mu g / v_s, explicit), given so that the fast tests skip the eigenvalues that derive it (some
# seconds per model); on the command line as --timestep.
LAW_STEP = 1 / 1110
STEP_TEXT = f"{LAW_STEP:.12g}"


@pytest.mark.slow
def test_the_drop_lands_on_the_law_path_as_on_the_reference(tmp_path):
    """0.3 s of the 3 cm drop on the law path: a free fall of 0.078 s, then the impact on
    k_g = 2e4 N/m per metre (the force peaks near 13 W for ~20 ms) and the bounce, damped at
    ~48 % of critical. Both backends apply one compiled law to the same fall, so the paths
    agree to the Euler step's O(dt) (measured 1e-5 L) and the impact's force to its 10 % W;
    the page says the ground and plays no water."""
    from compare import page
    from compare.report import compare_backends

    s = study("crawl_drop", duration=0.3)
    report = compare_backends(s, MjcfOptions(ground="law", timestep=LAW_STEP))
    m = by_name(report.metrics)
    assert report.passed and report.label == "crawl_drop/ground/law"
    assert m["com_rms"].value < 1e-3
    for traj in (report.reference, report.mujoco):  # landed: at rest on the ground by 0.3 s
        assert traj.ground_force[-1, 2] == pytest.approx(WEIGHT, rel=0.05)
    html = page.render(CrossValidation([report]))
    assert "On the ground (SPEC 4d)" in html and "CRAWL_SPEED_FLOOR" in html
    assert "Submerged skin points" not in html and "Ground contacts at rest" in html


def test_study_options_keep_a_set_step_and_leave_swimming_alone():
    """``crawl.study_options`` subdivides only a derived step, and only on the ground."""
    kept = MjcfOptions(ground="native", timestep=LAW_STEP)
    assert crawl.study_options(study("crawl_gait1"), kept) is kept
    derived = MjcfOptions()
    assert crawl.study_options(study("gait1"), derived) is derived


@pytest.mark.slow
def test_the_native_fast_isotropic_crawl_passes_at_the_studies_step():
    """crawl_fast_iso, the native path's worst isotropic crawl, at the studies' step (a quarter
    of the derived 3.70 ms): within its 10 % of the reference's speed and 0.05 L of its paths
    (measured -7.4 %, 0.005 L). At the derived step it errs by 17 %, a step error: at 0.90 and
    0.45 ms the native speeds agree to 0.4 % (docs/ground.md, "The studies' step")."""
    from compare.report import compare_backends

    s = study("crawl_fast_iso")
    options = crawl.study_options(s, MjcfOptions(ground="native"))
    assert options.timestep == pytest.approx(1 / 1080, rel=1e-9)
    report = compare_backends(s, options)
    m = by_name(report.metrics)
    assert abs(m["speed_error"].value) < CRAWL_TARGETS["native"]["speed_error"].hi
    assert report.passed, report.failed


# -- the command line ----------------------------------------------------------------------------
@pytest.mark.slow
def test_compare_runs_a_ground_study_on_both_paths(tmp_path, capsys):
    """0.07 s of the 3 cm drop on both ground paths: both fall freely (the tubes reach the
    ground at 0.078 s), so the paths agree to MuJoCo's step (< 0.1 mm) and nothing touches the
    ground (the normal force is 0 on both). With no --timestep each path runs at the crawl
    studies' step, its derived step (law 1/1110 s, native 1/270 s) divided by
    ``STUDY_STEP_DIVISIONS`` (a --timestep is kept: the paper job's test below)."""
    out = tmp_path / "rep"
    argv = ["compare", "--terrain", "ground", "--scenario", "crawl_drop", "--duration", "0.07"]
    assert main([*argv, "--out", str(out), "--quiet", "--strict"]) == 0
    text = capsys.readouterr().out
    assert "crawl_drop/ground/law" in text and "crawl_drop/ground/native" in text
    data = json.loads((out / "report.json").read_text())
    assert list(data["reports"]) == ["crawl_drop/ground/law", "crawl_drop/ground/native"]
    derived = {"law": LAW_STEP, "native": 1 / 270}
    for path, r in zip(derived, data["reports"].values(), strict=True):
        step = derived[path] / crawl.STUDY_STEP_DIVISIONS[path]
        assert r["mujoco_solver"]["timestep"] == pytest.approx(step, rel=1e-9), path
    for r in data["reports"].values():
        assert r["passed"] and r["metrics"]["com_rms"]["value"] < 1e-4 / L
        assert r["metrics"]["ground_fz_rms"]["reference"] == 0.0
        assert "water_fz_rms" not in r["metrics"]
    html = (out / "index.html").read_text()
    assert "On the ground (SPEC 4d)" in html and "CRAWL_SPEED_FLOOR" in html


@pytest.mark.parametrize(
    "argv, message",
    [
        (["compare", "--scenario", "crawl_gait1"], "needs --terrain ground"),
        (["compare", "--terrain", "ground", "--scenario", "gait1"], "needs --terrain water"),
        (["paper", "--terrain", "ground", "--law", "volume"], "runs on dry land"),
    ],
)
def test_ground_usage_errors(argv, message, tmp_path, capsys):
    assert main([*argv, "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert message in capsys.readouterr().err


@pytest.mark.slow
def test_paper_ground_job_runs_every_crawl_study_at_a_tiny_duration(tmp_path, capsys, monkeypatch):
    """``softsnake paper --terrain ground`` at 0.1 s: every study on both ground paths, the
    refinement of the law path, the report and the trajectories (no speed at 0.1 s: the
    window needs two periods). The page's figures are built but not drawn: drawing 56 of them
    takes most of the test, and the drawn ground page is the tests' above."""
    from compare import page

    def built(fig, alt: str = "", dpi: int = 110) -> str:
        assert fig.axes and all(ax.has_data() for ax in fig.axes), alt
        return f'<img alt="{alt}">'

    monkeypatch.setattr(page, "figure", built)
    out = tmp_path / "g"
    argv = ["paper", "--terrain", "ground", "--duration", "0.1", "--no-videos", "--quiet"]
    argv += ["--timestep", STEP_TEXT]
    assert main([*argv, "--out", str(out)]) == 0
    data = json.loads((out / "report.json").read_text())
    labels = [f"{n}/ground/{g}" for n in crawl.CRAWL_STUDIES for g in ("law", "native")]
    assert list(data["reports"]) == labels
    assert [r["label"] for r in data["refinement"]["rows"]] == [
        "the job's step",
        "step x0.5",
        "step x0.25",
        "20 links",
        "20 links, step x0.25",
    ]
    assert any("convergence study and native calibration skipped" in n for n in data["notes"])
    assert (out / "trajectories" / "crawl_fast_iso-mujoco-ground-native.npz").exists()
    assert "Refinement: crawl_fast law path" in capsys.readouterr().out
