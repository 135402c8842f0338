"""Aggregate simulated seconds per wall second of the native snake: MuJoCo Warp vs C rollout.

For each batch size n, n copies of one gait scenario (default: the paper's gait 1) are stepped
for ``--duration`` simulated seconds:

* warp: ``softsnake_mj.warp.WarpBatch`` on the chosen device (CUDA when present, else CPU),
  in blocks of one 30 Hz output interval (8 steps of 1/240 s), reading every world's state back
  after each block as ``evaluate_batch`` does; kernel compilation and graph capture happen in an
  untimed warm-up block.
* C: ``mujoco.rollout`` over n copies of the same compiled model with the same controls, on
  ``--threads`` threads (the project's ``softsnake_mj.rollout`` path, without its sampling),
  up to ``--c-max`` worlds (its cost grows linearly with n, and it stores every step's state).

* the RL vector env: ``softsnake_mj.warp.SwimVectorEnv(n)`` (the ``swim`` task, native water,
  30 Hz control steps with observations and rewards read back every step) against the C single
  env ``SoftSnake-Swim-v0`` (water "native"), in env steps per wall second, random actions;
  ``--env-steps`` control steps per size (0 skips it).

Reported: wall seconds and the aggregate real-time factor n * duration / wall for both. The host
sampling of Trajectories (``evaluate_batch``) is not timed here; its per-sample cost is printed
once. CPU-device runs are capped at 64 worlds by default (warp's CPU device runs the worlds one
after the other in each kernel); on a GPU the default sizes go to 8192. Timings on a shared
machine are noisy: run it alone. Usage::

    python benchmarks/warp.py                       # device auto, default sizes
    python benchmarks/warp.py --sizes 1,64,1024,8192 --duration 10 --json out.json
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

# This file is named like the package it measures: drop its folder from the import path (run
# as a script it comes first and would shadow ``warp``, and benchmarks/mujoco.py ``mujoco``)
# and put the repository root there.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from mujoco import rollout as mj_rollout  # noqa: E402

import softsnake_mj  # noqa: E402
from custom_model import scenarios  # noqa: E402
from softsnake_mj.model.controls import full_controls  # noqa: E402
from softsnake_mj.simulate import SnakeModel  # noqa: E402
from softsnake_mj.warp import WarpBatch, default_device, gait_controls  # noqa: E402

CPU_SIZES = (1, 4, 16, 64)
GPU_SIZES = (1, 8, 64, 512, 1024, 2048, 4096, 8192)
BLOCK = 8  # steps per 30 Hz sample at dt = 1/240 s


def time_warp(snake: SnakeModel, ctrl: np.ndarray, n: int, device: str) -> float:
    """Wall seconds of n worlds stepping len(ctrl) steps (after an untimed warm-up block)."""
    engine = WarpBatch(snake.model, snake.data, n, device=device)
    qpos = np.tile(snake.data.qpos, (n, 1))
    qvel = np.tile(snake.data.qvel, (n, 1))
    blocks = np.repeat(ctrl[:, None], n, axis=1)
    engine.set_state(qpos, qvel)
    engine.advance(blocks[:BLOCK])  # compile / capture
    _ = engine.qpos
    engine.set_state(qpos, qvel)
    start = time.perf_counter()
    for k in range(0, len(ctrl), BLOCK):
        engine.advance(blocks[k : k + BLOCK])
        _ = engine.qpos, engine.qvel
    wall = time.perf_counter() - start
    if np.any(engine.first_bad_step >= 0):
        raise RuntimeError("a warp world diverged in the benchmark")
    return wall


def time_c(snake: SnakeModel, ctrl: np.ndarray, n: int, threads: int) -> float:
    """Wall seconds of n copies in one mujoco.rollout call on ``threads`` threads."""
    m, d = snake.model, snake.data
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    init = np.empty((n, mujoco.mj_stateSize(m, spec)))
    snake.reset()
    for b in range(n):
        mujoco.mj_getState(m, d, init[b], spec)
    datas = [mujoco.MjData(m) for _ in range(max(1, min(threads, n)))]
    controls = np.repeat(full_controls(m, ctrl)[None], n, axis=0)  # pressures + the support's
    start = time.perf_counter()
    with mj_rollout.Rollout(nthread=len(datas)) as r:
        r.rollout([m] * n, datas, init, controls)
    return time.perf_counter() - start


def env_steps_per_s(n: int | None, device: str, steps: int) -> float:
    """Env steps per wall second: the Warp vector env with n worlds, or (n None) the C single
    Gymnasium env, both the default swim task on native water, uniformly random actions."""
    import gymnasium

    import softsnake_mj.gym  # noqa: F401  (registers the ids)
    from softsnake_mj.warp import SwimVectorEnv

    rng = np.random.default_rng(0)
    if n is None:
        env = gymnasium.make("SoftSnake-Swim-v0", task_kwargs={"water": "native"})
        shape = (6,)
    else:
        env = SwimVectorEnv(n, device=device)
        shape = (n, 6)
    env.reset(seed=0)
    env.step(rng.uniform(-1, 1, shape).astype(np.float32))  # warm-up (compile / capture)
    start = time.perf_counter()
    for _ in range(steps):
        env.step(rng.uniform(-1, 1, shape).astype(np.float32))
    wall = time.perf_counter() - start
    env.close()
    return (n or 1) * steps / wall


def sample_cost(snake: SnakeModel, repeats: int = 50) -> float:
    """Host seconds per Trajectory sample (mj_forward + skin, as evaluate_batch samples),
    after one untimed sample (the first compiles the skin kernel)."""
    snake.sample()
    start = time.perf_counter()
    for _ in range(repeats):
        snake.sample()
    return (time.perf_counter() - start) / repeats


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", default=None, help="warp device (default: cuda if present)")
    ap.add_argument("--sizes", default=None, help="comma list of batch sizes")
    ap.add_argument("--duration", type=float, default=None, help="simulated s per world")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="C rollout threads")
    ap.add_argument("--scenario", default="gait1", choices=("gait1", "gait2"))
    ap.add_argument("--c-max", type=int, default=64, help="largest batch also run in C")
    ap.add_argument("--env-steps", type=int, default=30, help="vector-env steps per size")
    ap.add_argument("--json", default=None, help="write the results here")
    args = ap.parse_args(argv)
    device = default_device(args.device)
    gpu = device.startswith("cuda")
    sizes = (
        [int(s) for s in args.sizes.split(",")] if args.sizes else (GPU_SIZES if gpu else CPU_SIZES)
    )
    duration = args.duration or (10.0 if gpu else 1.0)
    sc = scenarios.by_name(args.scenario, duration=duration)
    snake = SnakeModel.build(sc, softsnake_mj.MjcfOptions(water="native"))
    dt = snake.model.opt.timestep
    n_steps = int(round(duration / dt))
    ctrl = gait_controls(sc, np.arange(n_steps) * dt)
    sim = n_steps * dt
    print(f"device {device}; {args.scenario}, {sim:g} s simulated per world ({n_steps} steps)")
    print(f"host sampling: {1e3 * sample_cost(snake):.2f} ms per Trajectory sample")
    print(f"{'worlds':>7} {'warp wall s':>12} {'warp x RT':>10} {'C wall s':>10} {'C x RT':>9}")
    rows = []
    for n in sizes:
        w = time_warp(snake, ctrl, n, device)
        c = time_c(snake, ctrl, n, args.threads) if n <= args.c_max else None
        row = {"worlds": n, "warp_wall_s": w, "warp_rtf": n * sim / w}
        if c is not None:
            row.update(c_wall_s=c, c_rtf=n * sim / c)
        rows.append(row)
        c_txt = f"{c:10.3f} {n * sim / c:9.1f}" if c is not None else f"{'-':>10} {'-':>9}"
        print(f"{n:7d} {w:12.3f} {n * sim / w:10.1f} {c_txt}", flush=True)
    env_rows = []
    if args.env_steps > 0:
        c_env = env_steps_per_s(None, device, args.env_steps)
        print(f"swim env steps/s: C single env {c_env:.0f}")
        print(f"{'worlds':>7} {'vector env steps/s':>19}")
        for n in sizes:
            v = env_steps_per_s(n, device, args.env_steps)
            env_rows.append({"worlds": n, "env_steps_per_s": v})
            print(f"{n:7d} {v:19.0f}", flush=True)
        env_rows.append({"worlds": "C single env", "env_steps_per_s": c_env})
    result = {
        "env_rows": env_rows,
        "device": device,
        "scenario": args.scenario,
        "simulated_s": sim,
        "timestep": dt,
        "threads": args.threads,
        "rows": rows,
    }
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(result, fh, indent=2)
    return result


if __name__ == "__main__":
    main()
