"""The benchmarks' MuJoCo measuring functions still run on today's models (no timing asserted:
speed is measured by the benchmarks themselves, never in tests).

Two of them broke silently when the native models' control vector grew (the support
actuators after the pressures): each is run here on a short scenario, checking only that it
returns a positive, finite rate and that the rollouts it times stay finite.
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from custom_model import scenarios
from softsnake_mj import MjcfOptions
from softsnake_mj.simulate import SnakeModel

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"


def _load(name: str):
    """benchmarks/NAME.py as a module (the folder is not a package; mujoco.py would shadow
    the mujoco package as a plain import)."""
    path = BENCHMARKS / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"bench_{name}", path)
    module = importlib.util.module_from_spec(spec)
    saved = list(sys.path)
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path[:] = saved  # the scripts edit the import path for their own runs
    return module


@pytest.mark.parametrize("water", ["native", "law"])
def test_mujoco_benchmark_batches_run(water: str) -> None:
    bench = _load("mujoco")
    sc = scenarios.gait1(duration=bench.SECONDS)
    options = MjcfOptions(water=water)
    rate = bench.batch_native(sc, options, 1)  # the law as the callback: Python-free too
    assert math.isfinite(rate) and rate > 0.0


def test_mujoco_benchmarks_name_the_coarse_mechanism_once() -> None:
    """The coarse mechanism lives in benchmarks/mujoco.py (the package has no such preset);
    the tradeoff table reads it from there, and every row of either table is a valid
    ``MjcfOptions``."""
    bench, tradeoff = _load("mujoco"), _load("mujoco_tradeoff")
    coarse = MjcfOptions(**bench.COARSE_MECHANISM)
    assert (coarse.links_per_module, coarse.actuation, coarse.integrator) == (
        5, "spatial", "implicitfast",
    )  # fmt: skip
    assert (coarse.root, coarse.transient_substeps) == ("tail", 1)
    assert tradeoff.COARSE == bench.COARSE_MECHANISM
    assert bench.VARIANTS["coarse"] == coarse
    for _, fields in tradeoff.CONFIGS:
        MjcfOptions(**fields)
    assert [n for n, f in tradeoff.CONFIGS if f == bench.COARSE_MECHANISM] == [
        "coarse, law callback"
    ]


def test_warp_benchmark_c_rollout_runs() -> None:
    bench = _load("warp")
    snake = SnakeModel.build(scenarios.gait1(duration=0.5), MjcfOptions(water="native"))
    dt = snake.model.opt.timestep
    ctrl = bench.gait_controls(snake.scenario, np.arange(int(round(0.5 / dt))) * dt)
    wall = bench.time_c(snake, ctrl, 2, 1)
    assert math.isfinite(wall) and wall > 0.0
    assert bench.sample_cost(snake, repeats=2) > 0.0


@pytest.mark.slow
def test_instructions_benchmark_counts_the_native_step(tmp_path) -> None:
    """benchmarks/instructions.py's pieces on 2 steps of the points' native model: the dumped
    model and controls replay, the wall-clock calibration is positive, and (where valgrind
    is installed) callgrind counts instructions inside mj_step (zero if its toggle missed
    the function, e.g. a renamed symbol)."""
    import shutil

    bench = _load("instructions")
    model, state, dt = bench.dump("points", MjcfOptions(water="native"), 2, str(tmp_path))
    assert dt > 0.0
    wall = bench.wall_per_step(model, state)
    assert math.isfinite(wall) and wall > 0.0
    if shutil.which("valgrind") is None:
        pytest.skip("valgrind not installed: the count itself is not run")
    instructions = bench.count(model, state, str(tmp_path))
    assert instructions > 0


@pytest.mark.slow
def test_instructions_benchmark_child_steps_the_law_as_the_callback(tmp_path) -> None:
    """The law's row: the child that callgrind runs installs the law's passive callback before
    stepping the dumped model (its tables travel in the .mjb), and stops with an error when
    the law did not act; here it is run without valgrind on 20 steps of the floating start."""
    import subprocess

    bench = _load("instructions")
    assert "points law (callback)" in bench.ROWS
    model, state, _ = bench.dump("points", MjcfOptions(), 20, str(tmp_path))
    run = [sys.executable, "-c", bench.CHILD, model, state]
    subprocess.run([*run, "law"], check=True, cwd=bench._ROOT)
    wall = bench.wall_per_step(model, state)
    assert math.isfinite(wall) and wall > 0.0


def test_env_benchmark_steps_both_waters() -> None:
    """benchmarks/env.py's dm_control row under the law's water and under the native one."""
    bench = _load("env")
    assert bench.WATERS == ("law", "native")
    for water in bench.WATERS:
        rate = bench._dm_control(3, "points", water)
        assert math.isfinite(rate) and rate > 0.0


def test_ground_benchmark_measures_every_variant_crawling() -> None:
    """benchmarks/ground.py's rows on a 0.2 s crawl (the task: 5 control steps): each a
    positive, finite rate, and the crawl is the paper's gait 1 on the default ground."""
    bench = _load("ground")
    sc = bench.scenario("crawl", 0.2)
    assert sc.ground is not None and sc.gait.name == "gait1"
    for variant in bench.VARIANTS:
        rate = bench.measure(variant, "crawl", bench.WARM_UP)
        assert math.isfinite(rate) and rate > 0.0, variant
