"""The main job's videos (``compare.paper.VideoJob``): rendered in a child process while the
job goes on, they are the same frames as rendered in the job's own process; a child's failure
reaches the caller."""

from __future__ import annotations

import numpy as np
import pytest

import softsnake_mj
from compare.background import Background
from compare.paper import VideoJob
from custom_model import scenarios, simulate
from tests.softsnake_mj.test_render import read_back

FPS = 10.0  # frames per second: 0.3 s of gait 1 is 3 frames


@pytest.fixture(scope="module")
def pair():
    scenario = scenarios.gait1(duration=0.3)
    return simulate(scenario), softsnake_mj.simulate(scenario)


@pytest.mark.slow
def test_background_videos_are_the_foreground_frames(pair, tmp_path):
    logs = []
    written = {}
    for background in (False, True):
        helper = Background(background)
        job = VideoJob(tmp_path / str(background), FPS, logs.append, background=helper)
        job.add("gait1", *pair)
        job.add("gait1", *pair)  # a study's second report (its other water) adds nothing
        assert job.result() == {"gait1": "videos/gait1.mp4"}
        helper.join()
        written[background] = read_back(tmp_path / str(background) / "videos" / "gait1.mp4")
    assert len(logs) == 2 and "in the background" in logs[1]
    assert len(written[True]) == len(written[False]) == 3
    for a, b in zip(written[True], written[False], strict=True):
        # The same renderer and encoder on the same frames: the decoded videos are equal.
        assert np.array_equal(a, b)


@pytest.mark.slow
def test_a_failure_in_the_child_is_raised_by_result(pair, tmp_path):
    helper = Background(True)
    job = VideoJob(tmp_path, -1.0, lambda s: None, background=helper)  # fps out of range
    job.add("gait1", *pair)
    with pytest.raises(ValueError, match="fps must be a number"):
        job.result()
    helper.close()
    assert not (tmp_path / "videos" / "gait1.mp4").exists()
