"""``softsnake render``: videos of a study, both backends side by side, clear errors."""

import imageio_ffmpeg
import numpy as np
import pytest

from softsnake_cli.main import main


def _frames(path) -> tuple[int, tuple[int, int]]:
    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    return sum(1 for _ in gen), tuple(meta["size"])


@pytest.mark.slow
def test_render_both_backends_side_by_side(tmp_path, capsys):
    out = tmp_path / "videos" / "gait1.mp4"
    argv = ["render", "--scenario", "gait1", "--backend", "both", "--duration", "0.5"]
    argv += ["--out", str(out), "--size", "160x120", "--camera", "side", "--quiet"]
    assert main(argv) == 0
    assert "video" in capsys.readouterr().out
    assert _frames(out) == (15, (320, 120))  # 30 fps x 0.5 s, two 160 px views


def test_render_a_saved_trajectory(tmp_path):
    npz = tmp_path / "drop.npz"
    main(["simulate", "--scenario", "drop", "--duration", "0.4", "--out", str(npz), "--quiet"])
    out = tmp_path / "drop.mp4"
    argv = ["render", "--trajectory", str(npz), "--out", str(out), "--size", "64x48"]
    assert main([*argv, "--fps", "10", "--quiet"]) == 0
    assert _frames(out) == (4, (64, 48))


def test_bad_camera_size_or_path_are_clear_errors(tmp_path, capsys):
    base = ["render", "--scenario", "drop", "--duration", "0.1", "--quiet"]
    with pytest.raises(SystemExit):
        main([*base, "--camera", "front", "--out", str(tmp_path / "a.mp4")])
    assert "invalid choice: 'front'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main([*base, "--size", "big", "--out", str(tmp_path / "a.mp4")])
    assert "size must be WxH" in capsys.readouterr().err
    assert main([*base, "--size", "161x120", "--out", str(tmp_path / "a.mp4")]) == 2
    assert "even integers" in capsys.readouterr().err
    assert main([*base, "--out", str(tmp_path / "a.avi")]) == 2
    assert "must be an .mp4 file" in capsys.readouterr().err
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main([*base, "--out", str(blocker / "a.mp4")]) == 2
    assert "cannot create output folder" in capsys.readouterr().err
    assert main(["render", "--out", str(tmp_path / "a.mp4")]) == 2
    assert "render needs --scenario or --trajectory" in capsys.readouterr().err
    assert not list(tmp_path.glob("*.mp4"))


def test_missing_or_foreign_trajectory_files_are_one_line_errors(tmp_path, capsys):
    """No traceback and no numpy "pickled data" message: the option, the file and what is
    wrong, exit status 2."""
    out = ["--out", str(tmp_path / "a.mp4"), "--quiet"]
    text = tmp_path / "notes.npz"
    text.write_text("not a zip archive")
    for path, message in ((tmp_path / "none.npz", "no such file"), (text, "not an .npz file")):
        with pytest.raises(SystemExit) as exc:
            main(["render", "--trajectory", str(path), *out])
        assert exc.value.code == 2
        err = capsys.readouterr().err
        assert f"argument --trajectory: {message}: '{path}'" in err
        assert "pickle" not in err and "Traceback" not in err
    foreign = tmp_path / "other.npz"
    np.savez(foreign, x=np.zeros(3))  # an .npz, but not a trajectory
    assert main(["render", "--trajectory", str(foreign), *out]) == 2
    err = capsys.readouterr().err
    assert err.strip() == (
        f"softsnake: error: --trajectory '{foreign}' is not a trajectory written by softsnake "
        "(it lacks the trajectory arrays)"
    )
    assert not list(tmp_path.glob("*.mp4"))
