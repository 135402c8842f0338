"""The validation envelope: its case set, its summary, that it can fail, its CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from compare import envelope, envelope_page, tradeoff
from compare.metrics import crawl_speed_error
from compare.tolerances import CRAWL_TARGETS, ENVELOPE_TARGETS
from custom_model.params import GroundParams
from softsnake_cli.main import main
from softsnake_mj.options import MjcfOptions

DRAG_X15 = (("drag_coefficient", 1.5),)


@pytest.fixture(scope="module")
def built() -> dict:
    return {c.name: (c, c.scenario()) for c in envelope.cases()}


@pytest.fixture(scope="module")
def quick() -> envelope.Envelope:
    return envelope.run_envelope(envelope.select(quick=True, terrain="water"), ("law", "native"))


# The law path's derived step on the ground (softsnake_mj.model.timestep, the ground's
# regularised friction), given so that the ground tests skip the eigenvalues that derive it.
GROUND_OPTIONS = {"law": MjcfOptions(timestep=1 / 1110)}


@pytest.fixture(scope="module")
def ground_quick() -> envelope.Envelope:
    selected = envelope.select(quick=True, terrain="ground")
    return envelope.run_envelope(selected, ("law", "native"), options=GROUND_OPTIONS)


def test_case_set_covers_the_issue_dimensions(built):
    scen = [s for _, s in built.values()]
    waves = [s for s in scen if s.gait.is_wave]
    assert {s.params.n_modules for s in scen} >= {1, 2, 3, 4, 5, 6}
    omegas = [s.gait.omega for s in waves]
    assert min(omegas) <= 0.25 and max(omegas) >= 2.0
    deltas = [s.gait.delta for s in waves]
    assert min(deltas) == 0.0 and math.isclose(max(deltas), math.pi)
    assert any(s.gait.ramp_time > 0 for s in waves) and any(s.gait.ramp_time == 0 for s in waves)
    assert sum(s.gait.function is not None for s in scen) >= 2  # smooth random sequences
    drops = [s for s in scen if not s.gait.is_wave and s.gait.function is None]
    assert len({s.params.module_mass for s in drops}) >= 3
    assert len({round(s.q0[2], 6) for s in drops}) >= 3  # drop heights
    base = envelope.cases()[0].build().params  # defaults
    for field in ("stiffness", "damping"):
        assert {getattr(s.params, field) / getattr(base, field) for s in scen} >= {0.5, 1, 2}
    for field in ("drag_coefficient", "support_stiffness", "support_damping"):
        ref = getattr(envelope.WaterParams(), field)
        assert {getattr(s.water, field) / ref for s in scen} >= {0.5, 1, 2}
    assert len(built) == len(envelope.cases())  # names unique
    assert set(envelope.QUICK) <= set(built) and 3 <= len(envelope.QUICK) <= 4


def test_ground_cases_cover_friction_stiffness_slip_modules_omega_and_extension(built):
    """The crawls vary one ground or gait dimension at a time from the base crawl, each for
    three periods; the anisotropic ones run on the law path only (native's friction is
    symmetric along the tube), the isotropic one on both."""
    ground = [(c, s) for c, s in built.values() if c.group == "ground"]
    base = GroundParams()
    scen = [s for _, s in ground]
    assert all(s.water.model == "none" and s.ground is not None for s in scen)
    mu = {(s.ground.mu_forward, s.ground.mu_backward, s.ground.mu_lateral) for s in scen}
    assert {(0.11, 0.14, 0.20), (0.22, 0.28, 0.40), (0.14, 0.14, 0.14)} <= mu
    assert {s.ground.stiffness / base.stiffness for s in scen} >= {0.5, 1.0, 2.0}
    assert {s.ground.slip_speed / base.slip_speed for s in scen} >= {0.5, 1.0}
    assert {s.params.n_modules for s in scen} >= {2, 3, 5}
    assert {s.gait.omega for s in scen} >= {1.0, 2.0}
    assert {s.gait.actuator_phase for s in scen} == {0.0, math.pi}
    for c, s in ground:
        assert s.duration == pytest.approx(3 * s.gait.period)
        iso = s.ground.mu_forward == s.ground.mu_backward == s.ground.mu_lateral
        assert c.runs_on("native") == iso and c.runs_on("law")
    assert set(envelope.GROUND_QUICK) <= {c.name for c, _ in ground}


@pytest.mark.slow
def test_ground_quick_rows_are_judged_against_the_crawl_targets(ground_quick):
    """The fast crawl (omega 2 rad/s) runs on the law path only; its speed error is the crawl's
    (floor 0.005 L per period) and its verdict that of CRAWL_TARGETS."""
    assert [(r.case, r.water) for r in ground_quick.rows] == [("ground_omega_2", "law")]
    (row,) = ground_quick.rows
    s = envelope.select(["ground_omega_2"])[0].scenario()
    v = row.speeds
    assert row.errors["speed_error"] == crawl_speed_error(s, v["reference"], v["mujoco"])
    for e, ok in row.verdict.items():
        assert ok == (row.errors[e] <= CRAWL_TARGETS["law"][e].hi)
    assert set(row.verdict) == set(CRAWL_TARGETS["law"])
    assert row.errors["water_fz_rms"] is None  # dry land: no water force
    assert ground_quick.summary["law"]["cases"] == 1


@pytest.mark.slow
def test_a_planted_lateral_friction_fails_the_crawl(ground_quick):
    """MuJoCo's ground law with mu_lateral x1.5: a serpentine crawl's thrust is the lateral
    grip against the axial slip, so its speed moves by far more than the 5 % target."""
    case = envelope.select(["ground_omega_2"])[0].planted(ground=(("mu_lateral", 1.5),))
    row = envelope.run_envelope([case], ("law",), options=GROUND_OPTIONS).rows[0]
    honest = ground_quick.rows[0]
    assert not row.verdict["speed_error"] and not row.passed
    assert row.errors["speed_error"] > 2 * max(honest.errors["speed_error"], 0.05)


def test_durations_measure_speed_over_two_periods(built):
    for _, s in built.values():
        if s.gait.is_wave:
            assert s.duration >= 3 * s.gait.period - 1e-9


def test_random_pressures_stay_in_range_and_are_smooth(built):
    _, s = built["random_3"]
    t = np.linspace(0, s.duration, 2001)
    p = np.array([s.gait.function(x) for x in t])
    assert p.min() >= 0.0 and p.max() <= s.params.max_pressure
    assert np.abs(np.diff(p, axis=0)).max() < 0.05  # bar per 4 ms: no steps
    again = envelope.SmoothRandomPressures(3, 1, s.params.max_pressure)
    assert np.array_equal(again(1.234), s.gait.function(1.234))  # seeded


@pytest.mark.slow
def test_quick_rows_and_summary(quick, tmp_path):
    assert [(r.case, r.water) for r in quick.rows] == [
        (c, w) for c in envelope.QUICK for w in ("law", "native")
    ]
    for water, summary in quick.summary.items():
        rows = quick.rows_of(water)
        assert summary["cases"] == len(rows) and summary["passed"] == sum(r.passed for r in rows)
        for e in envelope.ERRORS:
            vals = [r.errors[e] for r in rows if r.errors[e] is not None]
            assert summary[e]["worst"] == pytest.approx(max(vals))
            assert summary[e]["median"] == pytest.approx(float(np.median(vals)))
        for r in rows:
            targets = ENVELOPE_TARGETS[water]
            for e, ok in r.verdict.items():
                assert ok == (r.errors[e] <= targets[e].hi)
    speeds = [r for r in quick.rows if r.case == "omega_2"]
    assert all(r.errors["speed_error"] is not None for r in speeds)
    assert all(r.errors["speed_error"] is None for r in quick.rows if r.case != "omega_2")
    paths = envelope_page.write_report(tmp_path, quick)
    data = json.loads(paths["json"].read_text())
    assert data["summary"]["law"]["cases"] == len(envelope.QUICK)
    assert "Validation envelope" in paths["html"].read_text()


@pytest.mark.slow
def test_a_planted_drag_fails_the_path_targets(quick):
    case = envelope.select(["omega_2"])[0].planted(water=DRAG_X15)
    row = envelope.run_envelope([case], ("law",)).rows[0]
    honest = next(r for r in quick.rows if (r.case, r.water) == ("omega_2", "law"))
    assert not row.verdict["head_rms"] and not row.verdict["com_rms"] and not row.passed
    assert row.errors["head_rms"] > 2 * honest.errors["head_rms"]


@pytest.mark.slow
def test_tradeoff_point_agrees_with_the_envelope_row(quick):
    (point,) = tradeoff.run_tradeoff(
        tradeoff.select_configs(["law default"]), gait_names=["omega_2"]
    )
    row = next(r for r in quick.rows if (r.case, r.water) == ("omega_2", "law"))
    assert point.speed_error == pytest.approx(row.errors["speed_error"], rel=1e-9)
    assert point.head_rms == pytest.approx(row.errors["head_rms"], rel=1e-9)
    assert point.realtime_factor > 0
    assert "Accuracy against speed" in envelope_page.tradeoff_section([point])


@pytest.mark.parametrize(
    "argv",
    [
        ["--water", "volume"],
        ["--quick", "--cases", "base"],
        ["--cases", "no_such_case"],
        ["--cases", ","],
    ],
)
def test_cli_rejects_bad_arguments(argv, tmp_path, capsys):
    try:
        status = main(["validate", "--out", str(tmp_path / "o"), *argv])
    except SystemExit as exc:  # argparse's own errors
        status = exc.code
    assert status == 2
    assert "error" in capsys.readouterr().err
    assert not (tmp_path / "o" / "envelope.json").exists()


def test_cli_rejects_a_file_as_out(tmp_path, capsys):
    target = tmp_path / "file.txt"
    target.write_text("")
    assert main(["validate", "--out", str(target), "--quick"]) == 2
    assert "not a folder" in capsys.readouterr().err
