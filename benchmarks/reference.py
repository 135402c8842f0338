"""Speed of the reference model: `python benchmarks/reference.py`.

Prints the real-time factor (simulated seconds per wall second) of gait 1 over one full gait
period and of the drop study, with the solver's work counts, and the cost of one right-hand side
and of one Jacobian. Issue 2's target: gait 1 at least 20x faster than real time on 2 cores.
"""

from __future__ import annotations

import platform
import time
import timeit

import numpy as np

from custom_model import scenarios
from custom_model.simulate import ReferenceModel, integrate


def best_of(fn, number: int, repeat: int = 5) -> float:
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def main() -> None:
    print(
        f"machine: {platform.machine()}, python {platform.python_version()}, numpy {np.__version__}"
    )
    gait = scenarios.gait1()
    period = gait.gait.period
    runs = [
        ("gait1, one period", scenarios.gait1(duration=period)),
        ("drop, 5 s", scenarios.drop()),
    ]
    for label, s in runs:
        start = time.perf_counter()
        sol = integrate(s)
        sim_wall = time.perf_counter() - start
        start = time.perf_counter()
        sol.model.outputs(sol.t, sol.y)
        out_wall = time.perf_counter() - start
        st = sol.stats
        print(
            f"{label:20s} {s.duration / sim_wall:6.1f}x real time (integration {sim_wall:.2f} s, "
            f"outputs {out_wall:.2f} s for {len(sol.t)} samples); nfev {st['nfev']}, "
            f"njev {st['njev']}, nlu {st['nlu']}"
        )
    model = ReferenceModel(gait)
    y = np.concatenate([gait.q0_array, np.random.default_rng(0).normal(size=12) * 0.01])
    rhs = best_of(lambda: model.rhs(1.0, y), 2000)
    jac = best_of(lambda: model.jacobian(1.0, y), 200)
    print(
        f"right-hand side      {rhs * 1e6:6.0f} us  ({1 / rhs:,.0f} evaluations/s), 310 skin points"
    )
    print(f"Jacobian             {jac * 1e6:6.0f} us")


if __name__ == "__main__":
    main()
