"""``softsnake train``: registered, resumable from its folder, clear argument errors."""

from __future__ import annotations

import json

import pytest

from softsnake_cli.main import main

TINY = ["--iterations", "1", "--directions", "1", "--top", "1", "--time-limit", "0.3"]


def test_train_writes_a_checkpoint_and_resumes(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["train", "--out", str(out), *TINY, "--quiet", "--no-transfer"]) == 0
    first = json.loads((out / "checkpoint.json").read_text())
    assert len(first["curve"]) == 1 and first["evaluations"] == 3
    # Same arguments again: the finished run is resumed (nothing re-run).
    assert main(["train", "--out", str(out), *TINY, "--quiet", "--no-transfer"]) == 0
    assert json.loads((out / "checkpoint.json").read_text()) == first
    assert "learned: return" in capsys.readouterr().out
    # Another configuration in the same folder: a one-line error, exit 2.
    args = ["train", "--out", str(out), *TINY, "--seed", "5", "--quiet", "--no-transfer"]
    assert main(args) == 2
    assert "another configuration" in capsys.readouterr().err


@pytest.mark.slow
def test_train_crawl_learns_and_replays_on_the_reference_crawling(tmp_path, capsys):
    """``--task crawl``: the search runs on the crawl task (dry ground, the ground law), then
    the learnt policy's commands replay open-loop on the reference crawling on the same
    ground; the report names the crawl baselines (gait 2, the ground's target wave)."""
    out = tmp_path / "crawl"
    tiny = [*TINY[:-1], "0.2"]  # 6 control steps
    assert main(["train", "--task", "crawl", "--out", str(out), *tiny, "--quiet"]) == 0
    report = json.loads((out / "report.json").read_text())
    assert report["config"]["task"] == "crawl" and report["config"]["ground"] == "law"
    assert set(report["baselines"]) == {
        "random actions", "gait 1", "gait 2", "the ground's target wave"
    }  # fmt: skip
    tr = report["transfer"]
    assert tr["reference_speed"] > 0.0 and tr["mujoco_speed"] > 0.0
    assert "transfer ratio" in capsys.readouterr().out
    for name in ("report.html", "learning_curve.png", "transfer.png"):
        assert (out / name).stat().st_size > 100


def test_bad_arguments_exit_2(tmp_path, capsys):
    args = ["train", "--out", str(tmp_path), "--directions", "1", "--top", "2", "--quiet"]
    assert main(args) == 2
    assert "--top" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["train", "--out", str(tmp_path), "--iterations", "0"])
    assert exc.value.code == 2
    # A water for a crawl task, a ground for a swim task: ignored, so refused.
    assert main(["train", "--out", str(tmp_path), "--task", "crawl", "--law", "volume"]) == 2
    assert "crawls on dry ground" in capsys.readouterr().err
    assert main(["train", "--out", str(tmp_path), "--ground", "native"]) == 2
    assert "swims" in capsys.readouterr().err
