"""Throughput of gait sweeps: ``python benchmarks/sweep.py [--gaits N] [--omega W]``.

For each backend (reference; MuJoCo with the "native" and the "law" water, the points law) and
executor (serial in this process; "local": batched ``mujoco.rollout`` threads on MuJoCo, every
water, worker processes for the reference; "dask": a LocalCluster of worker processes, one
thread each), evaluates the same
N gaits (deltas spread over [0, pi], two periods each, nothing cached) and prints gaits per
minute, simulated seconds per wall second, and the speed-up over the serial run of the same
backend. Start-up (process spawn, cluster start) is included: it is what a user waits for.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

# Run as a script, this folder comes first on the import path, where benchmarks/mujoco.py would
# shadow the ``mujoco`` package: drop it and put the repository root there.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

from gaitsearch.config import SweepConfig  # noqa: E402
from gaitsearch.grid import make_grid  # noqa: E402
from gaitsearch.sweep import run_sweep  # noqa: E402
from softsnake_mj import MjcfOptions  # noqa: E402

CASES = (  # (label, backend, water, executor, workers)
    ("reference", "reference", None, "serial", 1),
    ("reference", "reference", None, "local", 2),
    ("reference", "reference", None, "dask", 2),
    ("mujoco native", "mujoco", "native", "serial", 1),
    ("mujoco native", "mujoco", "native", "local", 2),
    ("mujoco native", "mujoco", "native", "dask", 2),
    ("mujoco law", "mujoco", "law", "serial", 1),
    ("mujoco law", "mujoco", "law", "local", 2),
    ("mujoco law", "mujoco", "law", "dask", 2),
)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gaits", type=int, default=4, help="gaits per case (default 4)")
    parser.add_argument("--omega", type=float, default=1.0, help="rad/s (default 1)")
    parser.add_argument("--only", help="comma list of backends to run (reference,native,law)")
    args = parser.parse_args(argv)
    grid = make_grid(
        [math.pi * (i + 0.5) / args.gaits for i in range(args.gaits)], [args.omega],
        paper_gaits=False,
    )  # fmt: skip
    only = set(args.only.split(",")) if args.only else None
    print(f"{len(grid)} gaits, omega {args.omega:g} rad/s, 2 periods each; {os.cpu_count()} CPUs")
    head = ("backend", "executor", "workers", "gaits/min", "sim s/s", "x serial")
    print("{:15} {:8} {:>7} {:>10} {:>8} {:>9}".format(*head))
    serial: dict[str, float] = {}
    for label, backend, water, executor, workers in CASES:
        if only and label.split()[-1] not in only:
            continue
        options = MjcfOptions(water=water) if water else None
        config = SweepConfig(backend=backend, periods=2, mj_options=options)
        start = time.perf_counter()
        result = run_sweep(
            grid, config, None, "local" if executor == "serial" else executor, workers,
            progress=False,
        )  # fmt: skip
        wall = time.perf_counter() - start
        failed = sum(not r.ok for r in result.rows)
        rate = 60 * len(grid) / wall
        sim = sum(r.duration for r in result.rows) / wall
        if executor == "serial":
            serial[label] = rate
        ratio = rate / serial[label] if label in serial else float("nan")
        note = f"  ({failed} failed)" if failed else ""
        print(
            f"{label:15} {executor:8} {workers:7d} {rate:10.1f} {sim:8.2f} {ratio:9.2f}{note}",
            flush=True,
        )


if __name__ == "__main__":
    main()
