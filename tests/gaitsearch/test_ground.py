"""Gait search on the ground: ``SweepConfig(terrain="ground")`` crawls every gait from rest on
dry land, the actuator phase is a gait parameter (row column, key, search dimension), and rows
of the paper's water and bending waves keep their keys."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from custom_model.params import GroundParams
from custom_model.statics import rest_equilibrium
from gaitsearch.config import SweepConfig
from gaitsearch.evaluate import evaluate_batch
from gaitsearch.grid import GaitPoint, make_grid
from gaitsearch.optimize import SearchSpace, default_bounds, optimize
from gaitsearch.rows import SweepRow, point_key
from softsnake_cli.main import main
from softsnake_mj.options import MjcfOptions

GAIT1 = GaitPoint(math.pi / 8, 0.5)
EXTENSION = GaitPoint(math.pi / 3, 4.0, actuator_phase=0.0)  # a 1.57 s period: short runs
# The law path's derived step on the ground (softsnake_mj.model.timestep: the regularised
# friction's rate mu g / v_s, explicit), given so the tests skip the eigenvalues deriving it.
LAW = MjcfOptions(ground="law", timestep=1 / 1110)


def test_ground_gaits_start_at_rest_on_dry_land():
    config = SweepConfig(backend="reference", periods=2, terrain="ground")
    sc = config.scenario(EXTENSION)
    assert sc.water.model == "none" and sc.ground == GroundParams()
    assert sc.gait.actuator_phase == 0.0 and sc.duration == config.duration_for(EXTENSION)
    rest = rest_equilibrium(sc.params, sc.water, sc.gait.mean_pressures(3), sc.ground)
    assert np.allclose(sc.q0, rest, atol=1e-12)
    assert config.options_text() == "law=none,terrain=ground,output_rate=30"
    mj = SweepConfig(backend="mujoco", periods=2, terrain="ground")
    assert mj.mj_options == MjcfOptions(ground="law")  # the law path by default
    assert json.loads(mj.options_text())["terrain"] == "ground"
    soft = SweepConfig(periods=2, terrain="ground", ground=GroundParams(stiffness=1e4))
    assert point_key(GAIT1, soft) != point_key(GAIT1, mj)  # other ground, other rows


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"terrain": "ground", "law": "volume"}, "crawls on dry land"),
        ({"ground": GroundParams()}, "needs terrain='ground'"),
        ({"terrain": "ground", "mj_options": MjcfOptions(water="native")}, "dry land"),
        ({"terrain": "sand"}, "terrain must be one of"),
    ],
)
def test_bad_ground_settings_are_clear_errors(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SweepConfig(periods=2, **kwargs)


def test_bending_waves_keep_their_keys_and_old_rows_still_load():
    """The actuator phase enters a row's key only where it is not the paper's pi, and a record
    without the column (a folder of sweeps that did not record it) is a bending wave with the
    same key."""
    water = SweepConfig(backend="mujoco", periods=2)
    row = SweepRow.of(GAIT1, water, None, "not run")
    fields = [row.backend, row.options, *(f"{v:.10g}" for v in (*list(GAIT1)[:4], row.duration))]
    assert row.key == "|".join(fields)
    old = {k: v for k, v in row.to_dict().items() if k != "actuator_phase"}
    assert SweepRow.from_dict(old) == row and SweepRow.from_dict(old).key == row.key
    ext = SweepRow.of(dataclasses.replace(GAIT1, actuator_phase=0.0), water, None, "not run")
    assert ext.key == row.key + "|actuator_phase=0" and ext.label == ""
    assert row.label == "gait1"
    grid = make_grid([math.pi / 3], [4.0], actuator_phase=[0.0, math.pi / 2], paper_gaits=False)
    assert [p.actuator_phase for p in grid] == [0.0, math.pi / 2]


@pytest.mark.slow
def test_a_batched_extension_crawl_goes_straight_head_first():
    """An extension wave stretches the modules without bending them, so the body stays on its
    axis: the crawl's heading is 0 or 180 deg to round-off. It ratchets on the skin's friction
    (mu_backward 0.14 > mu_forward 0.11 resists a slip tail first more than head first), so it
    goes head first, +x. The batched rollout steps as ``softsnake_mj.simulate``: the same
    speed."""
    import softsnake_mj

    config = SweepConfig(backend="mujoco", periods=2, terrain="ground", mj_options=LAW)
    (row,) = evaluate_batch([EXTENSION], config, threads=1)
    assert row.ok and row.speed > 1e-3  # mm/s: it crawls
    assert abs(row.heading) < 1e-6 and abs(row.heading_drift) < 1e-6
    assert row.water_force_z == 0.0  # dry land
    traj = softsnake_mj.simulate(config.scenario(EXTENSION), config.mj_options)
    assert row.speed == pytest.approx(traj.swimming_speed(EXTENSION.period), rel=1e-12)


@pytest.mark.slow
def test_cli_sweeps_the_actuator_phase_on_the_ground_and_resumes(tmp_path, capsys):
    args = ["sweep", "--terrain", "ground", "--backend", "reference", "--delta", "pi/3"]
    args += ["--omega", "4", "--actuator-phase", "0,pi", "--periods", "2", "--no-paper-gaits"]
    args += ["--workers", "1", "--out", str(tmp_path), "--quiet"]
    for done in (0, 2):
        assert main(args) == 0
        assert f"2 gaits on reference: {2 - done} run, {done} already done" in (
            capsys.readouterr().out
        )
    rows = [json.loads(line) for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert sorted(r["actuator_phase"] for r in rows) == [0.0, math.pi]
    assert all("terrain=ground" in r["options"] and r["status"] == "ok" for r in rows)
    assert "reference on the ground" in (tmp_path / "index.html").read_text()


def test_cli_ground_usage_errors(tmp_path, capsys):
    argv = ["sweep", "--terrain", "ground", "--law", "volume", "--out", str(tmp_path)]
    assert main(argv) == 2
    assert "crawls on dry land" in capsys.readouterr().err


def test_the_actuator_phase_is_a_searchable_dimension():
    """Its bounds run from the extension wave (0) to bending (pi); a search space varying it
    decodes points across that range, each a valid gait."""
    assert default_bounds()["actuator_phase"] == (0.0, math.pi)
    space = SearchSpace(("delta", "actuator_phase"), default_bounds(), GaitPoint(0.5, 4.0))
    lo, hi = space.decode(np.zeros(2)), space.decode(np.ones(2))
    assert (lo.actuator_phase, hi.actuator_phase) == (0.0, math.pi)
    assert space.encode(hi) == pytest.approx([1.0, 1.0])


@pytest.mark.slow
def test_optimize_searches_crawls_over_the_actuator_phase(tmp_path):
    """CMA-ES on the ground over delta and the actuator phase at omega 4 rad/s (reference
    backend, 6 gaits): every gait within bounds, the phase searched, the report written."""
    space = SearchSpace(("delta", "actuator_phase"), default_bounds(), GaitPoint(0.5, 4.0))
    config = SweepConfig(backend="reference", periods=2, terrain="ground")
    result = optimize(
        space, config, 6, tmp_path, recheck=1, workers=1, progress=False, baseline=EXTENSION
    )
    s = result.summary
    assert s["terrain"] == "ground" and s["all_within_bounds"] and s["evaluations"] == 6
    phases = {round(h["actuator_phase"], 6) for h in s["history"]}
    assert len(phases) > 1 and all(0.0 <= p <= math.pi for p in phases)
    assert result.best[0]["speed_reference"] > 0 and (tmp_path / "optimize.json").exists()
