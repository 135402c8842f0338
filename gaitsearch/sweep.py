"""Gait sweeps: :func:`run_sweep` evaluates a grid of waves on either backend, afloat or on the
ground, resumable and parallel.

Each gait (``gaitsearch.grid.GaitPoint``) starts at the floating equilibrium
(``scenarios.gait_scenario``), or on the ground at rest (``SweepConfig(terrain="ground")``,
``scenarios.crawl``), and gives one :class:`~gaitsearch.rows.SweepRow`: the swimming
speed of SPEC section 6, the heading, the heading drift and the mean water force over the last
two full periods (``gaitsearch.measures``). Rows go to a results folder
(``gaitsearch.store``) one by one as gaits finish; a rerun skips the gaits already recorded
(key: gait parameters, backend, duration and backend options). ``gaitsearch.executors`` says
where the gaits run.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass

from custom_model import SnakeParams
from custom_model.progress import is_terminal

from .config import SweepConfig
from .executors import EXECUTORS, run_dask, run_local, run_warp
from .grid import GaitPoint, check_point
from .rows import SweepRow, point_key
from .store import ResultStore


@dataclass
class SweepResult:
    """Rows of the requested gaits (grid order), and how many were run or found done."""

    rows: list[SweepRow]
    n_run: int
    n_skipped: int


def _check(executor: str, workers: int, scheduler: str | None) -> None:
    if executor not in EXECUTORS:
        raise ValueError(f"executor must be one of {EXECUTORS}, got {executor!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 1024:
        raise ValueError(f"workers must be an integer in [1, 1024], got {workers!r}")
    if scheduler and executor != "dask":
        raise ValueError("a scheduler address needs executor 'dask'")


def run_sweep(
    points: Sequence[GaitPoint],
    config: SweepConfig,
    out: str | os.PathLike | None = None,
    executor: str = "local",
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool = True,
) -> SweepResult:
    """Evaluate every gait of ``points`` not yet recorded in ``out`` and record it there.

    Args:
        points: the gaits (see :func:`gaitsearch.grid.make_grid`).
        config: backend, duration and options.
        out: results folder (None: nothing written, nothing resumed).
        executor: "local", "dask" or "warp" (MuJoCo Warp batches, native water only).
        workers: local processes / rollout threads, or LocalCluster workers.
        scheduler: a Dask scheduler address (dask only; None starts a LocalCluster).
        progress: tqdm bar over the gaits, with the estimated time left (on a terminal
            only: a redrawn bar would fill a log file with carriage returns).

    Returns:
        The rows of ``points`` (in the order given) with the run and skipped counts.
    """
    _check(executor, workers, scheduler)
    max_p = SnakeParams().max_pressure
    keys = []
    for p in points:
        check_point(p, max_p)
        keys.append(point_key(p, config))  # also checks the duration of every gait
    store = ResultStore(out) if out is not None else None
    found: dict[str, SweepRow] = {}
    todo: dict[str, GaitPoint] = {}
    for p, k in zip(points, keys, strict=True):
        if store is not None and k in store:
            found[k] = store.rows[k]
        else:
            todo.setdefault(k, p)
    n_skipped = len({k for k in keys if k in found})
    if executor == "dask":
        stream = run_dask(list(todo.values()), config, workers, scheduler)
    elif executor == "warp":
        stream = run_warp(list(todo.values()), config)
    else:
        stream = run_local(list(todo.values()), config, workers)
    bar = None
    if progress and todo and is_terminal(sys.stderr):
        from tqdm.auto import tqdm

        bar = tqdm(total=len(todo), unit="gait", desc=f"sweep {config.backend}")
    try:
        for row in stream:
            found[row.key] = row
            if store is not None:
                store.append(row)
            if bar is not None:
                bar.update(1)
    finally:
        stream.close()  # stops the workers of an interrupted sweep
        if bar is not None:
            bar.close()
        if store is not None:
            store.finish()
    return SweepResult([found[k] for k in keys], len(todo), n_skipped)
