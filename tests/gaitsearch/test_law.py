"""The water law in sweeps: ``SweepConfig(law=...)`` runs every gait under that law, rows of
the volume law have their own keys, and rows of the points law keep the keys of results
folders without a law setting (so those folders still resume)."""

from __future__ import annotations

import dataclasses
import json
import math

import pytest

from gaitsearch.config import SweepConfig
from gaitsearch.evaluate import evaluate, evaluate_batch
from gaitsearch.grid import GaitPoint
from gaitsearch.rows import point_key
from softsnake_mj.options import MjcfOptions

GAIT1 = GaitPoint(math.pi / 8, 0.5, 1.5, 1.5)  # the paper's gait 1


def test_points_rows_keep_their_old_keys():
    """The options text of the points law is the text of before: the options' JSON (MuJoCo)
    or ``output_rate=30`` (reference), without a law."""
    mj = SweepConfig(backend="mujoco", periods=2)
    old = json.dumps(
        dataclasses.asdict(MjcfOptions(water="native")) | {"output_rate": 30.0},
        sort_keys=True,
        separators=(",", ":"),
        default=repr,
    )
    assert mj.options_text() == old
    assert SweepConfig(backend="reference").options_text() == "output_rate=30"
    assert mj.scenario(GAIT1).water.model == "points"


def test_volume_rows_have_their_own_keys_and_scenarios():
    for backend in ("mujoco", "reference"):
        points = SweepConfig(backend=backend, periods=2)
        volume = dataclasses.replace(points, law="volume")
        assert point_key(GAIT1, points) != point_key(GAIT1, volume)
        assert "volume" in volume.options_text()
        sc = volume.scenario(GAIT1)
        assert sc.water.model == "volume" and sc.duration == points.duration_for(GAIT1)
    with pytest.raises(ValueError, match="law must be one of"):
        SweepConfig(law="bubbles")


@pytest.mark.slow
def test_volume_gait1_swims_faster_than_under_points_batched():
    """Gait 1 on MuJoCo's native water, batched: the volume law's anisotropic drag makes
    thrust that the points law's isotropic drag barely makes (docs/volume.md: 5.9 against
    1.8 mm/s), so the volume row is over twice as fast; it floats (vertical force = weight
    to 1 %: the native support is a linear spring about the law's float)."""
    points = SweepConfig(backend="mujoco", periods=2)
    volume = dataclasses.replace(points, law="volume")
    p_row = evaluate_batch([GAIT1], points, threads=1)[0]
    v_row = evaluate(GAIT1, volume)
    assert p_row.ok and v_row.ok and v_row.options != p_row.options
    assert v_row.speed > 2 * p_row.speed > 0
    assert v_row.water_force_z == pytest.approx(0.3 * 9.81, rel=1e-2)


def test_cli_law_is_part_of_the_rows_it_resumes(tmp_path, capsys):
    """``softsnake sweep --law volume`` writes rows of its own: a points sweep in the same
    folder runs its gaits anew, and each law's rerun finds all of its rows done."""
    from softsnake_cli.main import main

    args = ["sweep", "--delta", "0:pi/2:2", "--omega", "4", "--periods", "2", "--no-paper-gaits"]
    args += ["--out", str(tmp_path), "--quiet"]
    for law, done in (("volume", 0), ("points", 0), ("volume", 2), ("points", 2)):
        assert main([*args, "--law", law]) == 0
        assert f"2 gaits on mujoco: {2 - done} run, {done} already done" in capsys.readouterr().out
    rows = [json.loads(line) for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert sum('"law":"volume"' in r["options"] for r in rows) == 2 and len(rows) == 4
