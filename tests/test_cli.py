"""The softsnake command line: ``simulate``, the shared argument errors, a quick ``--help``."""

import subprocess
import sys

import numpy as np
import pytest

from custom_model import Trajectory
from softsnake_cli.main import main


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


def test_simulate_out_folder_or_bad_suffix(tmp_path, capsys):
    """An existing folder gets <scenario>.npz inside; a name without .npz is refused before
    simulating; never a silent DIR.npz beside the folder."""
    folder = tmp_path / "runs"
    folder.mkdir()
    argv = ["simulate", "--scenario", "drop", "--duration", "0.1", "--quiet"]
    assert main([*argv, "--out", str(folder)]) == 0
    assert (folder / "drop.npz").is_file() and not (tmp_path / "runs.npz").exists()
    assert f"trajectory         {folder / 'drop.npz'}" in capsys.readouterr().out
    assert main([*argv, "--out", str(tmp_path / "result")]) == 2
    assert capsys.readouterr().err == (
        f"softsnake: error: --out must be an .npz file or an existing folder, got "
        f"'{tmp_path / 'result'}'\n"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["runs"]


def test_simulate_law_volume_on_both_backends(tmp_path, capsys):
    """--law runs the scenario under that water law (WaterParams.model) on the backend chosen;
    the volume law's summary reports the displaced hull, its trajectory has the slices."""
    from custom_model.params import WATER_MODELS
    from softsnake_cli.simulate import LAWS

    assert sorted(LAWS) == sorted(WATER_MODELS)
    for backend in ("reference", "mujoco"):
        out = tmp_path / f"{backend}.npz"
        argv = ["simulate", "--scenario", "drop", "--duration", "0.1", "--quiet"]
        assert main([*argv, "--law", "volume", "--backend", backend, "--out", str(out)]) == 0
        assert "cm^3 of hull displaced" in capsys.readouterr().out
        tr = Trajectory.load(out)
        assert tr.slice_area.shape == (len(tr), 60)
        assert tr.metadata["scenario"]["water"]["model"] == "volume"
    with pytest.raises(SystemExit) as exc:
        main(["simulate", "--scenario", "drop", "--law", "bubbles"])
    assert exc.value.code == 2 and "invalid choice: 'bubbles'" in capsys.readouterr().err


def test_simulate_a_crawl_study_on_the_ground(tmp_path, capsys):
    """A crawl study runs on dry land: the summary reports the ground's normal force against
    the weight (a body resting on it carries the weight to the reference's static tolerance)
    and no water force; the trajectory has the contacts (2 tubes x 60 slices)."""
    out = tmp_path / "crawl.npz"
    argv = ["simulate", "--scenario", "crawl_gait2", "--duration", "0.1", "--quiet"]
    assert main([*argv, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "ground force z" in text and "water force z" not in text
    assert "120 contacts loaded" in text
    tr = Trajectory.load(out)
    assert tr.contact_normal.shape == (len(tr), 120)
    assert tr.contact_normal[0].sum() == pytest.approx(0.3 * 9.81, rel=1e-9)  # at rest
    assert tr.metadata["scenario"]["water"]["model"] == "none"


def test_bad_arguments_are_clear_errors(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["simulate", "--scenario", "swim"])
    assert "invalid choice: 'swim'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["simulate", "--scenario", "drop", "--duration", "-1"])
    assert "must be a positive number" in capsys.readouterr().err
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["simulate", "--scenario", "drop", "--out", str(blocker / "x.npz")]) == 2
    assert "softsnake: error: cannot create output folder" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["frobnicate"])
    assert exc.value.code == 2 and "invalid choice: 'frobnicate'" in capsys.readouterr().err


def test_links_out_of_range_names_the_option(capsys):
    for command in ("compare", "paper"):
        argv = [command, "--links", "0", "--out", "x"]
        argv += ["--scenario", "drop"] if command == "compare" else []
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert "argument --links: must be an integer in [2, 32], got '0'" in err
        assert "links_per_module" not in err


def test_help_imports_neither_backend():
    """``softsnake --help`` builds only the list of subcommands: no MuJoCo, no SciPy solver."""
    code = (
        "import sys\nfrom softsnake_cli.main import main\n"
        "try:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
        "heavy = [m for m in ('mujoco', 'scipy.integrate', 'custom_model', 'matplotlib') "
        "if m in sys.modules]\nprint('HEAVY', heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "HEAVY []" in out.stdout, out.stdout
    for name in ("simulate", "compare", "paper", "render", "sweep", "optimize"):
        assert name in out.stdout
