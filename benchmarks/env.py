"""Environment steps per second of the default task: ``python benchmarks/env.py``.

Measures ``soft_snake/swim`` (the suite's defaults: the "points" law, executed by the "law"
water, ``MjcfOptions()``'s links per module, tau = 0.2 s) with uniformly random actions in
[-1, 1]:
- the dm_control environment, single thread (control steps of 1/30 s per second of wall time),
  with the law's water (the law as MuJoCo's compiled passive callback) beside the "native"
  water (MuJoCo's built-ins approximating the law);
- the Gymnasium env (``SoftSnake-Swim-v0``), single thread, with ``--water``;
- a 2-env ``SyncVectorEnv`` and a 2-env ``AsyncVectorEnv`` (steps of each env, summed).
``--law volume`` measures the volume law instead. Target: >= 500 control steps/s
single-threaded (dm_control env, the ``--water`` row). The machine may be shared with
other work: the numbers are wall-clock; rerun on an idle machine before quoting them.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

# Run as a script this folder comes first on the import path, where benchmarks/mujoco.py would
# shadow the mujoco package: drop it and put the repository root there instead.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

import numpy as np  # noqa: E402

TARGET = 500.0  # control steps per second, single thread
WATERS = ("law", "native")  # MjcfOptions.water: how MuJoCo executes the law


def _dm_control(steps: int, law: str, water: str) -> float:
    from softsnake_mj import suite

    kwargs = {"random": 0, "law": law, "water": water}
    env = suite.load("soft_snake", "swim", task_kwargs=kwargs)
    rng = np.random.default_rng(0)
    env.reset()
    start, n = time.perf_counter(), 0
    while n < steps:
        ts = env.step(rng.uniform(-1.0, 1.0, 6))
        n += 1
        if ts.last():
            env.reset()
    return n / (time.perf_counter() - start)


def _gym(steps: int, law: str, water: str, vector: str | None) -> float:
    import gymnasium

    import softsnake_mj.gym  # noqa: F401  (registers the ids)

    kwargs = {"task_kwargs": {"law": law, "water": water}}
    if vector is None:
        env = gymnasium.make("SoftSnake-Swim-v0", **kwargs)
        n_envs = 1
    else:
        cls = (
            gymnasium.vector.SyncVectorEnv if vector == "sync" else gymnasium.vector.AsyncVectorEnv
        )
        env = cls([lambda: gymnasium.make("SoftSnake-Swim-v0", **kwargs)] * 2)
        n_envs = 2
    env.reset(seed=0)
    env.action_space.seed(0)
    start, n = time.perf_counter(), 0
    while n < steps:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        n += 1
        if vector is None and (terminated or truncated):
            env.reset()
    rate = n_envs * n / (time.perf_counter() - start)
    env.close()
    return rate


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=600, help="control steps per measurement")
    parser.add_argument("--law", default="points", choices=("points", "volume"))
    parser.add_argument(
        "--water", default="law", choices=WATERS, help="the water of the Gymnasium rows"
    )
    args = parser.parse_args(argv)
    dm = {w: _dm_control(args.steps, args.law, w) for w in WATERS}
    rows = [
        *((f"dm_control env, water {w!r}", rate) for w, rate in dm.items()),
        ("gymnasium env, 1 thread", _gym(args.steps, args.law, args.water, None)),
        ("SyncVectorEnv x 2 (1 process)", _gym(args.steps, args.law, args.water, "sync")),
        ("AsyncVectorEnv x 2 (2 processes)", _gym(args.steps, args.law, args.water, "async")),
    ]
    print(
        f"soft_snake/swim, law {args.law!r}, {args.steps} steps each (os.cpu_count() = "
        f"{os.cpu_count()}); the Gymnasium rows with water {args.water!r}:"
    )
    for label, rate in rows:
        print(f"  {label:34s} {rate:8.1f} control steps/s  ({rate / 30:6.1f}x real time)")
    print(f"  native / law (dm_control env): {dm['native'] / dm['law']:.2f}")
    verdict = "met" if dm[args.water] >= TARGET else "NOT met"
    print(f"target >= {TARGET:g} control steps/s single-threaded (dm_control env): {verdict}")


if __name__ == "__main__":
    main()
