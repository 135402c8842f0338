"""The convergence study measures what the chain's geometry predicts."""

from __future__ import annotations

import dataclasses

import pytest

from compare.convergence import convergence_study
from compare.report import run_reference
from custom_model import scenarios
from custom_model.gaits import GAIT1
from softsnake_mj.options import MjcfOptions


@pytest.fixture(scope="module")
def short_gait():
    gait = dataclasses.replace(GAIT1, omega=2.0, name="gait1-fast")
    scenario = scenarios.gait_scenario("gait1-fast", gait, duration=1.5)
    return scenario, run_reference(scenario)[0]


def test_bend_error_falls_with_order_two(short_gait) -> None:
    """With equality coupling and spatial actuator tendons the N links of a module inscribe
    its arc; the bend read from the chain differs from the arc's by the polygon's chord error,
    O((phi / N)^2): doubling N must divide the bend error by ~4 (order 2; 1.5..2.7 allows the
    dynamic part of the error). (Fixed actuators, the default, have no chord error: their
    bend is the reference's l = L + r phi exactly, test_fixed.py.)"""
    scenario, ref = short_gait
    spatial = MjcfOptions(actuation="spatial", integrator="implicitfast")
    study = convergence_study(
        scenario, ref, links=(4, 8), waters=("law",), couplings=("equality",), base=spatial
    )
    order = study.observed_order("law", "equality", "bend_rms")
    assert 1.5 < order < 2.7, study.rows
    assert "approaches the reference" in study.verdicts("bend_rms")["law/equality"]


def test_timestep_rows_and_diverged_runs_are_recorded(short_gait, monkeypatch) -> None:
    """The timestep study's factor-1 row is the links row of the same model at its derived
    step, taken over rather than run again: two MuJoCo runs for three rows."""
    from compare import backends

    runs = []
    real = backends.run
    monkeypatch.setattr(backends, "run", lambda *a, **k: runs.append(a) or real(*a, **k))
    scenario, ref = short_gait
    study = convergence_study(
        scenario,
        ref,
        links=(2,),
        waters=("law",),
        couplings=("equality",),
        timestep_factors=(0.5,),
        timestep_links=2,
    )
    steps = sorted(r.timestep for r in study.timestep_rows)
    assert len(steps) == 2 and steps[0] == pytest.approx(0.5 * steps[1])
    assert [r.links for r in study.link_rows] == [2]
    data = study.to_dict()
    assert "law/timestep" in data["verdicts"] and len(data["rows"]) == 3
    assert len(runs) == 2
    same = max(study.timestep_rows, key=lambda r: r.timestep)
    assert dataclasses.replace(same, study="links") == study.link_rows[0]


def test_rows_keep_the_report_json_keys() -> None:
    """report.json's convergence rows: the keys of before the typed rows, in order; a diverged
    run has no timestep (it never ran one) and nan errors."""
    import math

    from compare.convergence import TRACKED, ConvergenceRow

    ok = ConvergenceRow(4, "law", "equality", head_rms=0.01, timestep=1e-3, wall_s=2.0)
    assert list(ok.to_dict()) == ["links", "water", "coupling", "error", "study", *TRACKED,
                                  "timestep", "wall_s"]  # fmt: skip
    assert ok.to_dict()["head_rms"] == 0.01 and ok.value("head_rms") == 0.01
    bad = ConvergenceRow(16, "law", "free", error="diverged", study="links", wall_s=1.0)
    assert "timestep" not in bad.to_dict() and math.isnan(bad.to_dict()["speed_error"])
    with pytest.raises(KeyError, match="not a tracked error"):
        ok.value("wall_s")


@pytest.mark.slow
def test_runs_in_the_second_process_measure_as_in_the_first(short_gait) -> None:
    """The main job runs the study's MuJoCo models in its second process
    (``compare.background.Background``, spawned) and measures them in the first: every row equals
    the one-process study's, wall times aside (MuJoCo is deterministic, and the trajectories
    cross the pipe as they are)."""
    import json

    from compare.background import Background
    from compare.convergence import convergence_runs, measure_convergence

    scenario, ref = short_gait
    grid = ((2,), ("law",), ("equality",))
    steps = {"timestep_factors": (0.5,), "timestep_links": 2}
    here = convergence_study(scenario, ref, *grid, **steps)
    helper = Background(True)
    try:
        runs = helper.submit(convergence_runs, scenario, *grid, **steps)()
        helper.join()
    finally:
        helper.close()
    there = measure_convergence(scenario, ref, runs)

    def rows(study):
        return json.dumps([{**r.to_dict(), "wall_s": 0} for r in study.rows])

    assert len(there.rows) == 3 and rows(there) == rows(here)
