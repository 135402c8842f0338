"""Random search: it is resumable bit for bit, refuses mixed runs, and improves a return."""

from __future__ import annotations

import numpy as np
import pytest

from training.search import CHECKPOINT, TrainConfig, TrainResult, train

TINY = TrainConfig(time_limit=0.3, iterations=2, directions=1, top=1, seed=3)


def test_config_is_validated():
    with pytest.raises(ValueError, match="TrainConfig.top"):
        TrainConfig(directions=2, top=3)
    with pytest.raises(ValueError, match="TrainConfig.task"):
        TrainConfig(task="run")
    with pytest.raises(ValueError, match="TrainConfig.sigma"):
        TrainConfig(sigma=0.0)
    with pytest.raises(ValueError, match="TrainConfig.ground"):
        TrainConfig(task="crawl", ground="mud")
    with pytest.raises(ValueError, match="crawls on dry ground"):
        TrainConfig(task="crawl", water="native")
    with pytest.raises(ValueError, match="swims"):
        TrainConfig(task="swim", ground="native")
    assert TrainConfig(task="crawl_to_target", ground="native").crawls


@pytest.mark.slow
def test_resume_gives_the_uninterrupted_result(tmp_path):
    whole = train(TINY, tmp_path / "a")
    first = train(TrainConfig(**{**TINY.__dict__, "iterations": 1}), tmp_path / "b")
    assert len(first.curve) == 1
    # The folder's checkpoint is of a 1-iteration config: continuing needs the same config,
    # so the 2-iteration run resumes from a copy of the checkpoint with its config updated.
    saved = TrainResult.from_json((tmp_path / "b" / CHECKPOINT).read_text())
    saved.config = TINY
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / CHECKPOINT).write_text(saved.to_json())
    resumed = train(TINY, tmp_path / "c")
    np.testing.assert_array_equal(resumed.theta, whole.theta)
    assert resumed.curve == whole.curve and resumed.evaluations == whole.evaluations == 6


@pytest.mark.slow
def test_another_config_in_the_folder_is_an_error(tmp_path):
    train(TINY, tmp_path)
    with pytest.raises(ValueError, match="another configuration"):
        train(TrainConfig(**{**TINY.__dict__, "seed": 4}), tmp_path)
    fresh = train(TrainConfig(**{**TINY.__dict__, "seed": 4}), tmp_path, resume=False)
    assert fresh.config.seed == 4


@pytest.mark.slow
def test_search_improves_the_return(tmp_path):
    """From the zero pattern (the mean pressure held: no swimming, return ~0) a few
    iterations find a pattern that swims: the learning curve rises."""
    cfg = TrainConfig(time_limit=3.0, iterations=4, directions=3, top=2, seed=1)
    result = train(cfg, tmp_path)
    returns = [row["return"] for row in result.curve]
    assert max(returns) > 0.05 and returns[-1] > 0.01
