"""Speed of the "volume" water law (SPEC 4b) against the "points" law, every backend, in one
run: ``python benchmarks/volume.py [--duration S]``.

On the paper's gait 1 from its floating start (the whole 37.7 s by default), real-time factor
(simulated / wall time) of:
- "reference": ``custom_model.simulate`` on the compiled path (numba kernels, the default) and,
  for the volume law, on the numpy path too ("reference-numpy");
- "mujoco-law": ``softsnake_mj.simulate`` with ``MjcfOptions()``, the law at every step (either
  law as MuJoCo's compiled passive callback, ``softsnake_mj.law``);
- "mujoco-native": ``MjcfOptions(water="native")``, MuJoCo's built-ins approximating the law;
- "native-loop": the native model's bare step loop (``SnakeModel.advance``, Python per step,
  no outputs) over 4 s;
- "native-1-thread", "native-2-threads": 8 native rollouts of 4 s in one ``mujoco.rollout``
  call (MuJoCo's step alone, no Python per step; ``benchmarks/mujoco.py``'s ``batch_native``)
  on 1 and 2 threads (aggregate: runs x simulated time / wall);
- "native-batch": the same 8 runs through ``softsnake_mj.rollout`` on 2 threads (model build
  and state readback included: the API a sweep calls).
Each row gives both laws (the best of REPEATS runs) and the ratio volume / points, measured
side by side in this run.
Targets: reference >= 100x (compiled), MuJoCo with the law at every step >= 20x,
the native variant >= 100x (shown on each of its rows: end to end, loop, 1 and 2 threads).
The machine may be shared: numbers are wall-clock, noisy under
other load (rerun on an idle machine before quoting them).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import time

# Run as a script this folder comes first on the import path, where benchmarks/mujoco.py would
# shadow the mujoco package: drop it and put the repository root there instead.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

import numpy as np  # noqa: E402

from custom_model import scenarios  # noqa: E402
from custom_model.params import WaterParams  # noqa: E402
from custom_model.simulate import simulate as simulate_reference  # noqa: E402
from custom_model.solver import SolverOptions  # noqa: E402
from softsnake_mj import MjcfOptions  # noqa: E402
from softsnake_mj import simulate as simulate_mujoco  # noqa: E402
from softsnake_mj.rollout import rollout  # noqa: E402
from softsnake_mj.simulate import SnakeModel  # noqa: E402

# benchmarks/mujoco.py's rollout timing, imported through the repository root (as a plain
# "mujoco" from this folder it would shadow the mujoco package, which the path edit above
# prevents); called with this benchmark's batch size and duration.
mujoco_bench = importlib.import_module("benchmarks.mujoco")  # noqa: E402


LAWS = ("points", "volume")
BATCH, THREADS, BATCH_SECONDS = 8, 2, 4.0
WARM_UP = 0.2  # s simulated once per variant and law before timing it
REPEATS = 3  # timed runs per variant and law: the best is shown
NATIVE_ROWS = ("mujoco-native", "native-loop", "native-1-thread", "native-2-threads")
TARGETS = {"reference": 100.0, "mujoco-law": 20.0} | dict.fromkeys(NATIVE_ROWS, 100.0)


def _timed(run) -> float:
    start = time.perf_counter()
    run()
    return time.perf_counter() - start


def rtf(variant: str, law: str, duration: float | None) -> float | None:
    """Real-time factor of ``variant`` under ``law`` (None: not measured for that law)."""
    water = WaterParams(model=law)
    sc = scenarios.gait1(water=water, duration=duration)
    if variant == "reference":
        return sc.duration / _timed(lambda: simulate_reference(sc))
    if variant == "reference-numpy":
        if law == "points":
            return None  # the points law's numpy path: benchmarks/reference.py
        return sc.duration / _timed(lambda: simulate_reference(sc, SolverOptions(path="numpy")))
    if variant == "mujoco-law":
        return sc.duration / _timed(lambda: simulate_mujoco(sc, MjcfOptions()))
    if variant == "mujoco-native":
        return sc.duration / _timed(lambda: simulate_mujoco(sc, MjcfOptions(water="native")))
    native = MjcfOptions(water="native")
    short = scenarios.gait1(water=water, duration=BATCH_SECONDS)
    if variant == "native-loop":
        snake = SnakeModel.build(short, native)
        dt = snake.model.opt.timestep
        ctrl = snake.controls(np.arange(int(round(BATCH_SECONDS / dt))) * dt)
        return BATCH_SECONDS / _timed(lambda: snake.advance(ctrl, 0.0))
    if variant in ("native-1-thread", "native-2-threads"):
        threads = 1 if "1" in variant else THREADS
        return mujoco_bench.batch_native(
            short, native, threads=threads, batch=BATCH, seconds=BATCH_SECONDS
        )
    batch = [short] * BATCH
    rollout(batch[:1], native, threads=1)  # warm up (model compilation, thread pool)
    wall = _timed(lambda: rollout(batch, native, threads=THREADS))
    return BATCH * BATCH_SECONDS / wall


VARIANTS = ("reference", "reference-numpy", "mujoco-law", *NATIVE_ROWS, "native-batch")


def _best(variant: str, law: str, duration: float | None) -> float | None:
    """The best of REPEATS runs (the least disturbed by other loads, as ``timeit`` reports)."""
    runs = [rtf(variant, law, duration) for _ in range(REPEATS)]
    return None if None in runs else max(runs)


def _cell(v: float | None) -> str:
    return f"{v:9.1f}x" if v is not None else f"{'-':>10s}"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, help="simulated seconds (default: 37.7)")
    parser.add_argument("--variants", nargs="*", default=list(VARIANTS), help=" ".join(VARIANTS))
    args = parser.parse_args(argv)
    span = args.duration or scenarios.gait1().duration
    print(
        f"gait 1, {span:.1f} s simulated; native-batch: {BATCH} x {BATCH_SECONDS:g} s on "
        f"{THREADS} threads; real-time factors (wall-clock, machine possibly shared)"
    )
    header = (
        f"{'variant':16s} {'points':>10s} {'volume':>10s} {'volume/points':>14s} {'target':>8s}"
    )
    print(header)
    print("-" * len(header))
    for name in args.variants:
        for law in LAWS:  # warm up: numba's compilation, MuJoCo's first model, thread pools
            rtf(name, law, WARM_UP)
        r = {law: _best(name, law, args.duration) for law in LAWS}
        ratio = r["volume"] / r["points"] if None not in r.values() else None
        target = TARGETS.get(name)
        flag = (
            ""
            if target is None
            else f"{target:6.0f}x" + (" ok" if r["volume"] >= target else " MISSED")
        )
        ratio_text = f"{ratio:14.2f}" if ratio is not None else f"{'-':>14s}"
        print(
            f"{name:16s} {_cell(r['points'])} {_cell(r['volume'])} {ratio_text} {flag}", flush=True
        )


if __name__ == "__main__":
    main()
