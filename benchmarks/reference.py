"""Speed of the reference model, both paths: `python benchmarks/reference.py [--rounds N]`.

Runs the same scenarios on the numpy path (``SolverOptions(path="numpy")``: the numpy model under
scipy's ``solve_ivp``) and on the compiled path (the numba kernels and compiled BDF of
``custom_model.compiled``), interleaved round by round so that a change in the machine's load
hits both alike, and prints the best wall time of each, their ratio and the real-time factors
(simulated seconds per wall second; the wall time includes the 30 Hz Trajectory outputs).
Scenarios: gait 1 for 3 periods, a fast wave (omega = 2 rad/s, delta = pi/8, 3 periods) and
gait 1 on a 5-module robot. Targets (2-core machine): gait 1 >= 300x real time and
>= 20x the numpy path, the fast wave >= 60x, 5 modules >= 150x.

It also reports the first-run compile time (a fresh process with an empty numba cache, in a
temporary ``NUMBA_CACHE_DIR``) and the start of a later process (the same cache, now filled):
import plus a first short solve.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

from custom_model import Gait, SnakeParams, SolverOptions, scenarios, simulate
from custom_model.reference import ReferenceModel
from custom_model.scenarios import Scenario, gait_scenario

ROOT = Path(__file__).resolve().parents[1]
START_SNIPPET = """
import sys, time
t0 = time.perf_counter()
from custom_model import SolverOptions, scenarios, simulate
t1 = time.perf_counter()
simulate(scenarios.drop(duration=0.2), SolverOptions(path=sys.argv[1]))
t2 = time.perf_counter()
print(t1 - t0, t2 - t1)
"""


def start_time(cache_dir: str, path: str = "compiled") -> tuple[float, float]:
    """Wall times [s] of a fresh process: importing custom_model, then a 0.2 s drop on ``path``
    (the compiled path's first solve imports numba and loads or compiles the kernels)."""
    env = {**os.environ, "NUMBA_CACHE_DIR": cache_dir}
    out = subprocess.run(
        [sys.executable, "-c", START_SNIPPET, path],
        cwd=ROOT,
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    imp, solve = out.stdout.strip().splitlines()[-1].split()
    return float(imp), float(solve)


def cases() -> list[tuple[str, Scenario]]:
    fast = Gait(amplitude=1.5, offset=1.5, omega=2.0, delta=math.pi / 8, name="fast")
    return [
        ("gait1, 3 periods", scenarios.gait1()),
        ("omega 2, delta pi/8", gait_scenario("fast", fast)),
        ("gait1, 5 modules", scenarios.gait1(SnakeParams(n_modules=5))),
    ]


def wall(s: Scenario, path: str) -> float:
    """Wall time [s] of simulate() (integration and Trajectory) on one path."""
    start = time.perf_counter()
    tr = simulate(s, SolverOptions(path=path))
    elapsed = time.perf_counter() - start
    assert tr.metadata["solver"]["path"] == path
    return elapsed


def per_call(s: Scenario) -> None:
    """Cost of one right-hand side and one Jacobian through each path's Python method."""
    from custom_model.compiled import CompiledModel

    y = np.concatenate([s.q0_array, np.random.default_rng(0).normal(size=s.params.n_dof) * 0.01])
    for label, model in (("numpy", ReferenceModel(s)), ("compiled", CompiledModel(s))):
        rhs = min(timeit.repeat(lambda m=model: m.rhs(1.0, y), number=200, repeat=5)) / 200
        jac = min(timeit.repeat(lambda m=model: m.jacobian(1.0, y), number=50, repeat=5)) / 50
        print(f"  {label:9s} right-hand side {rhs * 1e6:7.1f} us, Jacobian {jac * 1e6:7.1f} us")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=2, help="interleaved rounds (default 2)")
    ap.add_argument("--compiled-repeats", type=int, default=3, help="compiled runs per round")
    ap.add_argument("--skip-start", action="store_true", help="skip the compile/start timing")
    args = ap.parse_args(argv)
    load = os.getloadavg()
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cpus, python "
        f"{platform.python_version()}, numpy {np.__version__}; load average "
        f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"
    )
    if not args.skip_start:
        with tempfile.TemporaryDirectory() as cache:
            imp, first = start_time(cache)
            _, cached = start_time(cache)
            _, plain = start_time(cache, "numpy")
        print(f"fresh process: import custom_model {imp:.2f} s, then a 0.2 s drop takes")
        print(f"  compiled, empty numba cache (compiles the kernels): {first:6.1f} s")
        print(f"  compiled, cache filled (imports numba, loads them): {cached:6.2f} s")
        print(f"  numpy path, for comparison:                         {plain:6.2f} s")
    simulate(scenarios.drop(duration=0.2))  # load this process's compiled code first
    for label, s in cases():
        times = {"numpy": [], "compiled": []}
        for _ in range(args.rounds):
            times["numpy"].append(wall(s, "numpy"))
            for _ in range(args.compiled_repeats):
                times["compiled"].append(wall(s, "compiled"))
        tn, tc = min(times["numpy"]), min(times["compiled"])
        print(
            f"{label:20s} ({s.duration:5.1f} s simulated): numpy {tn:6.2f} s = "
            f"{s.duration / tn:5.1f}x real time, compiled {tc:6.3f} s = "
            f"{s.duration / tc:6.1f}x real time; compiled / numpy speed {tn / tc:5.1f}"
        )
    print("per call (Python method; inside the compiled integrator there is no call overhead):")
    per_call(scenarios.gait1(duration=1.0))


if __name__ == "__main__":
    main()
