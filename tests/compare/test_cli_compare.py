"""``softsnake compare`` and ``softsnake paper`` on the command line."""

from __future__ import annotations

import json

import pytest

from compare.tolerances import TOLERANCES, Tolerance
from softsnake_cli.main import main


@pytest.mark.slow
def test_compare_writes_report(tmp_path, capsys) -> None:
    out = tmp_path / "rep"
    code = main(
        [
            "compare",
            "--scenario",
            "drop",
            "--water",
            "native",
            "--duration",
            "0.5",
            "--out",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0
    text = capsys.readouterr().out
    assert "drop/native" in text and str(out / "report.json") in text
    data = json.loads((out / "report.json").read_text())
    assert list(data["reports"]) == ["drop/native"]
    assert (out / "index.html").stat().st_size > 10_000  # figures embedded


@pytest.mark.slow
def test_strict_exit_status(tmp_path, monkeypatch) -> None:
    # 0.2 s of the 0.3 m drop: both backends are still in free fall, so everything agrees.
    out = tmp_path / "rep"
    args = ["compare", "--scenario", "drop", "--water", "law", "--duration", "0.2"]
    args += ["--out", str(out), "--quiet", "--strict"]
    assert main(args) == 0
    assert json.loads((out / "report.json").read_text())["passed"]
    # The same run against an impossible tolerance must fail the gate.
    monkeypatch.setitem(TOLERANCES, "head_rms", Tolerance(-1.0, -1.0, "cannot pass"))
    assert main(args) == 1
    assert (
        "head_rms" in json.loads((out / "report.json").read_text())["reports"]["drop/law"]["failed"]
    )


def test_bad_scenario_name_is_a_usage_error(capsys) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["compare", "--scenario", "swim", "--out", "x"])
    assert exc.value.code == 2
    assert "invalid choice: 'swim'" in capsys.readouterr().err


def test_bad_water_list_is_a_usage_error(capsys) -> None:
    with pytest.raises(SystemExit):
        main(["compare", "--scenario", "drop", "--water", "points,volume", "--out", "x"])
    assert "subset of law, native, got 'points,volume'" in capsys.readouterr().err


def test_unwritable_output_folder(tmp_path, capsys) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["paper", "--out", str(blocker / "out"), "--quiet"]) == 2
    assert "softsnake: error: cannot create output folder" in capsys.readouterr().err


def test_bad_convergence_links(tmp_path, capsys) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["paper", "--out", str(tmp_path), "--convergence", "1,4", "--quiet"])
    assert exc.value.code == 2
    assert "argument --convergence: link counts must be in [2, 32], got [1]" in (
        capsys.readouterr().err
    )
