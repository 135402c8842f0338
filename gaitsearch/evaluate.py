"""Evaluating gaits: one at a time on any backend (:func:`evaluate`), or several of one
duration in one batched ``mujoco.rollout`` call (:func:`evaluate_batch`, any MuJoCo water).

Both give the same rows: the batch steps exactly as ``softsnake_mj.simulate`` does and measures
the same samples.
"""

from __future__ import annotations

from collections.abc import Sequence

from compare import backends
from custom_model import SimulationError, SnakeParams
from custom_model.trajectory import window_first

from .config import N_PERIODS, SweepConfig
from .grid import GaitPoint, check_point
from .measures import measure
from .rows import SweepRow


def evaluate(point: GaitPoint, config: SweepConfig) -> SweepRow:
    """Simulate one gait and return its row (a failed simulation gives a "failed" row naming the
    error; a bad gait or duration is a ValueError)."""
    check_point(point, SnakeParams().max_pressure)
    if config.batched:
        return evaluate_batch([point], config, threads=1)[0]
    scenario = config.scenario(point)
    try:
        traj = backends.run(config.backend, scenario, config.mj_options)
    except SimulationError as exc:
        return SweepRow.of(point, config, None, str(exc))
    i0 = window_first(traj.t, point.period, N_PERIODS)
    body = scenario.params.n_modules * scenario.params.rest_length
    results = measure(traj.t[i0:], traj.com[i0:], traj.water_force[i0:], point.period, body)
    return SweepRow.of(point, config, results)


def evaluate_batch(
    points: Sequence[GaitPoint], config: SweepConfig, threads: int = 2, *, engine: str = "rollout"
) -> list[SweepRow]:
    """Rows of gaits of one duration in one batched call (``config.batched`` must hold); only
    the speed window's samples are re-derived.

    Args:
        engine: "rollout" (C ``mujoco.rollout`` on ``threads`` threads) or "warp" (one MuJoCo
            Warp batch, a world per gait, on CUDA when present, else warp's CPU device;
            needs the ``warp`` extra, see docs/warp.md).
    """
    if not points:
        return []
    if not config.batched:
        raise ValueError("evaluate_batch needs a batched config (the MuJoCo backend)")
    if engine == "warp":
        from softsnake_mj.warp import run_batch

        scenarios = [config.scenario(p) for p in points]
        runs = run_batch(scenarios, config.mj_options, output_rate=config.output_rate)
    elif engine == "rollout":
        from softsnake_mj.rollout import rollout

        if len({config.duration_for(p) for p in points}) != 1:
            raise ValueError("evaluate_batch needs gaits of one duration; group them first")
        scenarios = [config.scenario(p) for p in points]
        runs = rollout(
            scenarios, config.mj_options, threads=threads, output_rate=config.output_rate
        )
    else:
        raise ValueError(f"engine must be 'rollout' or 'warp', got {engine!r}")
    rows = []
    for point, run in zip(points, runs, strict=True):
        if run.error is not None:
            rows.append(SweepRow.of(point, config, None, str(run.error)))
            continue
        i0 = window_first(run.t, point.period, N_PERIODS)
        samples = run.samples(i0)
        params = run.scenario.params
        body = params.n_modules * params.rest_length
        force = samples["slice_force" if "slice_force" in samples else "skin_force"].sum(axis=1)
        results = measure(run.t[i0:], samples["com"], force, point.period, body)
        rows.append(SweepRow.of(point, config, results))
    return rows
