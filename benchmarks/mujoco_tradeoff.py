"""Accuracy against speed of MuJoCo configurations: ``python benchmarks/mujoco_tradeoff.py``.

For each configuration (links per module, step, integrator, actuator mechanism, water) it
runs the paper's gaits 1 and 2 (full length, stepped on as the paper does) and its drop on
MuJoCo and prints, against the reference (``custom_model.simulate``, run once per
scenario): the swimming speed ratio, the head and centre-of-mass RMS path distance per body
length, which of the cross-validation's verdicts (``compare.tolerances``) fail, and the
real-time factor of ``softsnake_mj.simulate`` (single-threaded, outputs at 30 Hz). The
defaults and ``MjcfOptions.accurate()`` / ``MjcfOptions.fast()`` are chosen from this table
(``docs/mujoco.md``, "Accuracy against speed"). Wall-clock numbers: the machine may be shared,
they say nothing about other loads. ``--gaits gait1`` and ``--only N,M`` shorten it. Run
with ``--only`` to print chosen rows only (their numbers are the row indices).
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib
import os
import sys
import time

_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

from compare.metrics import all_metrics  # noqa: E402
from custom_model import scenarios  # noqa: E402
from custom_model.errors import SimulationError  # noqa: E402
from custom_model.simulate import simulate as reference  # noqa: E402
from softsnake_mj import MjcfOptions, simulate  # noqa: E402

# benchmarks/mujoco.py, through the repository root (as a plain "mujoco" from this folder it
# would shadow the mujoco package, which the path edit above prevents).
mujoco_bench = importlib.import_module("benchmarks.mujoco")  # noqa: E402

# Every row names its whole mechanism: COARSE is the coarse one
# (benchmarks/mujoco.py's COARSE_MECHANISM: 5 links, spatial, implicitfast, tail root, x1 start).
COARSE = mujoco_bench.COARSE_MECHANISM
FIXED = dict(COARSE, actuation="fixed", integrator="Euler")
MID = dict(FIXED, root="middle")
CONFIGS: list[tuple[str, dict]] = [
    ("coarse, law callback", COARSE),
    ("coarse, middle +tr", dict(COARSE, root="middle", transient_substeps=8)),
    ("fixed implicitfast (derived)", dict(COARSE, actuation="fixed")),
    ("fixed Euler 1/240", dict(FIXED, timestep=1 / 240)),
    ("fixed Euler 1/240 +tr", dict(FIXED, timestep=1 / 240, transient_substeps=16)),
    ("fixed Euler 1/240 +tr middle (fast)", dict(MID, timestep=1 / 240, transient_substeps=16)),
    ("fixed Euler 1/480 +tr middle", dict(MID, timestep=1 / 480, transient_substeps=8)),
    ("8 links derived +tr middle", dict(MID, links_per_module=8, transient_substeps=16)),
    ("10 links 1/300 +tr middle", dict(MID, timestep=1 / 300, links_per_module=10)),
    ("10 links derived +tr middle (default)", {}),
    ("10 links 1/960 middle", dict(MID, timestep=1 / 960, links_per_module=10)),
    ("accurate()", dataclasses.asdict(MjcfOptions.accurate())),
    ("native coarse", dict(COARSE, water="native")),
    ("native 5 links", dict(water="native", links_per_module=5)),
    ("native (default)", dict(water="native")),
]


def row(name: str, options: MjcfOptions, refs: dict) -> str:
    cells, rtfs, dt, failed = [], [], None, []
    for sc, ref in refs.values():
        try:
            start = time.perf_counter()
            mj = simulate(sc, options)
            wall = time.perf_counter() - start
        except SimulationError as exc:
            cells.append(f"diverged t={exc.t:.2f}".ljust(26))
            continue
        dt = mj.metadata["solver"]["timestep"]
        rtfs.append(sc.duration / wall)
        metrics = all_metrics(sc, ref, mj)
        m = {x.name: x.value for x in metrics}
        failed += [f"{sc.name}:{x.name}" for x in metrics if not x.passed]
        speed = f"{m['speed_ratio']:6.3f}" if "speed_ratio" in m else "     -"
        cells.append(f"{speed} {m['head_rms']:7.4f} {m['com_rms']:7.4f}   ")
    step = f"1/{1 / dt:.0f}" if dt else "-"
    rtf = f"{min(rtfs):6.1f}" if rtfs else "     -"
    fails = " fails " + ",".join(failed) if failed else " all verdicts pass"
    return f"{name:38s} {step:>7s} {rtf}x  " + " ".join(cells) + fails


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--gaits", default="gait1,gait2,drop", help="comma-separated paper scenarios"
    )
    parser.add_argument("--only", default="", help="comma-separated row numbers (0-based)")
    args = parser.parse_args(argv)
    refs = {}
    for g in args.gaits.split(","):
        sc = scenarios.by_name(g)
        refs[g] = (sc, reference(sc))
    picks = [int(i) for i in args.only.split(",")] if args.only else range(len(CONFIGS))
    head = "   ".join(f"{g}: speed  head    com   " for g in refs)
    print(f"   {'configuration':38s} {'step':>7s} {'rtf':>7s}  {head}")
    print("(speed: MuJoCo / reference; head, com: RMS path distance / body length)")
    for i in picks:
        name, kw = CONFIGS[i]
        print(f"{i:2d} " + row(name, MjcfOptions(**kw), refs), flush=True)


if __name__ == "__main__":
    main()
