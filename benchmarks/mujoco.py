"""Speed of the MuJoCo backend: ``python benchmarks/mujoco.py``.

On the paper's gait 1 from its floating start, all ratios measured in one run:
- "default": ``MjcfOptions()`` (10 links, fixed actuators, Euler, the root in the middle, the
  start refined, the "points" law inside MuJoCo's step as its compiled passive callback);
- "coarse": the coarse mechanism (:data:`COARSE_MECHANISM`: 5 links, spatial tendons,
  implicitfast, tail root, no refined start), the law as the callback;
- "fast": ``MjcfOptions.fast()`` (5 links at 1/240 s); "accurate": ``MjcfOptions.accurate()``;
- "native": MuJoCo's built-ins at the default options; "native-5" with 5 links,
  "native-coarse" with the coarse mechanism, "native-discrete" 5 links under "discrete" at
  1/60 s;
for each: single thread ``softsnake_mj.simulate`` end to end on the whole gait 1 (37.7 s, outputs
at 30 Hz) and the bare step loop over 4 s (steps per second, real-time factor = simulated /
wall time; the best of REPEATS runs each, as ``timeit`` reports); the same batch of 8
rollouts of 4 s that follows on one thread ("1 thread": MuJoCo's step alone, no Python per
step; every water runs inside MuJoCo's step, the law as the callback); and that batch on 2
threads of ``mujoco.rollout``. Aggregate real-time factor = rollouts * simulated time / wall
time. Targets on 2 cores: default path >= 50x; native >= 100x single-threaded and >= 150x
batched. The machine may be shared: the numbers are wall-clock and say nothing about other
loads. ``--variants default native`` and ``--links 5`` shorten it.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import time

# This file is named like the package it measures: drop its folder from the import path (run
# as a script it comes first and would shadow ``mujoco``) and put the repository root there.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from mujoco import rollout  # noqa: E402

from custom_model import scenarios  # noqa: E402
from softsnake_mj import MjcfOptions, simulate  # noqa: E402
from softsnake_mj.model.controls import full_controls  # noqa: E402
from softsnake_mj.simulate import SnakeModel  # noqa: E402

SECONDS = 4.0
BATCH = 8
REPEATS = 3  # single-thread timings: the best of this many runs
THREADS = 2
FAST_STEP = 1 / 60  # s: the "fast native" variant's step (integrator "discrete")
# The coarse mechanism, as MjcfOptions fields (the rest default): 5 links per module, spatial
# actuator tendons, implicitfast, the free joint at the tail, no refined start.
COARSE_MECHANISM: dict[str, object] = dict(
    links_per_module=5,
    actuation="spatial",
    integrator="implicitfast",
    root="tail",
    transient_substeps=1,
)


def single(sc, options: MjcfOptions) -> dict[str, float]:
    """Best of REPEATS runs of each (the least disturbed by other loads, as ``timeit``
    reports): ``simulate`` on the whole gait 1 and the bare step loop from a fresh model."""
    sim = [simulate(scenarios.gait1(), options).metadata["solver"] for _ in range(REPEATS)]
    stats = max(sim, key=lambda s: s["realtime_factor"])
    loops = []
    for _ in range(REPEATS):
        snake = SnakeModel.build(sc, options)
        dt = snake.model.opt.timestep
        ctrl = snake.controls(np.arange(int(round(SECONDS / dt))) * dt)
        start = time.perf_counter()
        snake.advance(ctrl, 0.0)
        loops.append(time.perf_counter() - start)
    loop = min(loops)
    return {
        "dt_ms": dt * 1e3,
        "sim_steps_s": stats["steps_per_s"],
        "sim_rtf": stats["realtime_factor"],
        "loop_steps_s": len(ctrl) / loop,
        "loop_rtf": SECONDS / loop,
    }


def batch_native(
    sc,
    options: MjcfOptions,
    threads: int = THREADS,
    *,
    batch: int = BATCH,
    seconds: float = SECONDS,
) -> float:
    """Aggregate real-time factor of ``batch`` rollouts of ``seconds`` each (gait phases
    spread over 2 s) in one ``mujoco.rollout`` call on ``threads`` threads: no Python in the
    step under any water (the law is MuJoCo's passive callback, installed by the build)."""
    snake = SnakeModel.build(sc, options)
    m = snake.model
    dt = m.opt.timestep
    n = int(round(seconds / dt))
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.empty(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, snake.data, state, spec)
    # Vary the gait phase across the batch so the rollouts differ (the pressures, padded
    # with the native support's control-free actuators: softsnake_mj.model.controls).
    phases = np.linspace(0.0, 2.0, batch)
    controls = np.stack([full_controls(m, snake.controls(np.arange(n) * dt + ph)) for ph in phases])
    datas = [mujoco.MjData(m) for _ in range(threads)]
    init = np.tile(state, (batch, 1))
    rollout.rollout(m, datas, init[:1], controls[:1, :10])  # warm up the pool
    start = time.perf_counter()
    states, _ = rollout.rollout(m, datas, init, controls)
    wall = time.perf_counter() - start
    if not np.all(np.isfinite(states)):
        raise RuntimeError(f"a rollout diverged (water {options.water!r})")
    return batch * seconds / wall


VARIANTS = {
    "default": MjcfOptions(),
    "coarse": MjcfOptions(**COARSE_MECHANISM),
    "fast": MjcfOptions.fast(),
    "accurate": MjcfOptions.accurate(),
    "native": MjcfOptions(water="native"),
    "native-5": MjcfOptions(water="native", links_per_module=5),
    "native-coarse": MjcfOptions(water="native", **COARSE_MECHANISM),
    "native-discrete": MjcfOptions(
        water="native", links_per_module=5, integrator="discrete", timestep=FAST_STEP
    ),
}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--links", type=int, nargs="*", default=None, help="override links")
    parser.add_argument("--variants", nargs="*", default=list(VARIANTS), help=" ".join(VARIANTS))
    args = parser.parse_args(argv)
    sc = scenarios.gait1(duration=SECONDS)
    print(f"gait 1, {SECONDS:g} s simulated; batch = {BATCH} rollouts on {THREADS} threads")
    header = (
        f"{'variant':15s} {'links':>5s} {'dt ms':>6s} {'simulate steps/s':>17s} {'RTF':>6s}"
        f" {'loop steps/s':>13s} {'RTF':>6s} {'1 thread':>9s} {'batch RTF':>10s}"
    )
    print(header)
    print("-" * len(header))
    for name in args.variants:
        for links in args.links or [VARIANTS[name].links_per_module]:
            options = dataclasses.replace(VARIANTS[name], links_per_module=links)
            r = single(sc, options)
            agg = batch_native(sc, options)
            one = f"{max(batch_native(sc, options, 1) for _ in range(REPEATS)):.1f}"
            print(
                f"{name:15s} {links:5d} {r['dt_ms']:6.2f} {r['sim_steps_s']:17.0f} "
                f"{r['sim_rtf']:6.1f} {r['loop_steps_s']:13.0f} {r['loop_rtf']:6.1f} "
                f"{one:>9s} {agg:10.1f}",
                flush=True,
            )
    print(
        "targets on 2 cores: default >= 50x; native >= 100x single (loop, 1 thread), "
        ">= 150x batched"
    )
    print("native-discrete = 5 links, integrator 'discrete' at 1/60 s (stable, inaccurate)")


if __name__ == "__main__":
    main()
