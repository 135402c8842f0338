"""The softsnake command line."""

import numpy as np
import pytest

from compare.cli import main
from custom_model import Trajectory


def test_simulate_writes_a_trajectory_and_a_summary(tmp_path, capsys):
    out = tmp_path / "drop.npz"
    assert (
        main(["simulate", "--scenario", "drop", "--duration", "0.5", "--out", str(out), "--quiet"])
        == 0
    )
    text = capsys.readouterr().out
    assert "real-time factor" in text and "water force z" in text
    tr = Trajectory.load(out)
    assert len(tr) == 16 and np.isclose(tr.t[-1], 0.5)


def test_bad_arguments_are_clear_errors(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["simulate", "--scenario", "swim"])
    assert "invalid choice: 'swim'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["simulate", "--scenario", "drop", "--duration", "-1"])
    assert "must be a positive number" in capsys.readouterr().err
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(SystemExit, match="cannot create output folder"):
        main(["simulate", "--scenario", "drop", "--out", str(blocker / "x.npz")])
