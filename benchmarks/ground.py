"""Speed on the ground (SPEC 4d) against swimming, every backend, in one run:
``python benchmarks/ground.py [--duration S]``.

Gait 1 crawling on dry ground (``custom_model.scenarios.crawl``, two periods, 25.1 s by default)
beside gait 1 swimming (``scenarios.gait1``, the points law, as long), real-time factor
(simulated / wall time) of:
- "reference": ``custom_model.simulate`` on the compiled path (the ground law with its
  derivatives in the BDF's Newton matrix);
- "mujoco-law": ``softsnake_mj.simulate`` with ``MjcfOptions()``: the ground law (and the water
  law, swimming) inside MuJoCo's step as its compiled passive callback, at the derived step;
- "mujoco-native": ``MjcfOptions(ground="native")`` crawling (MuJoCo's own soft contacts),
  ``MjcfOptions(water="native")`` swimming;
- "task": the dm_control task ``soft_snake/crawl`` (swimming: ``swim``), control steps per
  second of random actions over one episode's first CONTROL_STEPS steps (not a real-time
  factor: see the unit column);
- "task-2dt": the same with the crawl at twice its derived step (the divisor of 1/30 s next
  to it, ``MjcfOptions(timestep=1/540)``: the stepper splits the steps where the sticking
  friction needs it; the paper's gaits crawl within 0.2 % of the derived step's speeds, the
  omega = 2 rad/s wave 7 % slower, ``docs/suite.md``, "Speed of the crawl task"), the swim at
  its derived step (twice it would be split at almost every step).
Each row gives both (the best of REPEATS runs), the ratio crawl / swim measured side by side in
this run, and the crawl's target. Targets (2-core machine): reference >= 100x, MuJoCo law path
>= 30x, native >= 60x, the crawl task >= 500 control steps/s. The machine may be shared: numbers
are wall-clock, noisy under other load (rerun on an idle machine before quoting them).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable

# Run as a script this folder comes first on the import path, where benchmarks/mujoco.py would
# shadow the mujoco package: drop it and put the repository root there instead.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

import numpy as np  # noqa: E402

from custom_model import scenarios  # noqa: E402
from custom_model.scenarios import Scenario  # noqa: E402
from custom_model.simulate import simulate as simulate_reference  # noqa: E402
from softsnake_mj import MjcfOptions  # noqa: E402
from softsnake_mj import simulate as simulate_mujoco  # noqa: E402

TERRAINS = ("crawl", "swim")
WARM_UP = 0.2  # s simulated once per variant and terrain before timing it
REPEATS = 3  # timed runs per variant and terrain: the best is shown
CONTROL_STEPS = 300  # task rows: control steps timed per run
VARIANTS = ("reference", "mujoco-law", "mujoco-native", "task", "task-2dt")
TARGETS = {
    "reference": 100.0, "mujoco-law": 30.0, "mujoco-native": 60.0, "task": 500.0,
    "task-2dt": 500.0,
}  # fmt: skip
UNITS = {"task": "steps/s", "task-2dt": "steps/s"}
STEP_FACTOR = 2  # "task-2dt": the crawl's physics step over its derived one


def scenario(terrain: str, duration: float) -> Scenario:
    """Gait 1 crawling on dry ground or swimming (points law), ``duration`` seconds."""
    gait = scenarios.PAPER_GAITS["gait1"]
    if terrain == "crawl":
        return scenarios.crawl(gait, duration=duration)
    return scenarios.gait1(duration=duration)


def _timed(run: Callable[[], object]) -> float:
    start = time.perf_counter()
    run()
    return time.perf_counter() - start


def _task_rate(terrain: str, steps: int, step_factor: int = 1) -> float:
    """Control steps per second of the crawl or swim task under random actions, at
    about ``step_factor`` times its derived physics step."""
    from softsnake_mj import suite

    env = suite.load("soft_snake", terrain, task_kwargs={"random": 0})
    if step_factor != 1:  # a divisor of the 1/30 s control step, as the derived step is
        per_control = round(1.0 / (30.0 * env.physics.timestep()))
        options = MjcfOptions(timestep=1.0 / (30.0 * (per_control // step_factor)))
        env = suite.load("soft_snake", terrain, task_kwargs={"random": 0, "mjcf_options": options})
    spec = env.action_spec()
    rng = np.random.default_rng(0)
    env.reset()
    actions = rng.uniform(spec.minimum, spec.maximum, (steps, *spec.shape))
    wall = _timed(lambda: [env.step(a) for a in actions])
    return steps / wall


def measure(variant: str, terrain: str, duration: float) -> float:
    """Real-time factor (control steps per second for "task") of one variant on one terrain."""
    if variant.startswith("task"):
        factor = STEP_FACTOR if variant == "task-2dt" and terrain == "crawl" else 1
        return _task_rate(terrain, CONTROL_STEPS if duration > WARM_UP else 5, factor)
    sc = scenario(terrain, duration)
    if variant == "reference":
        return sc.duration / _timed(lambda: simulate_reference(sc))
    if variant == "mujoco-law":
        return sc.duration / _timed(lambda: simulate_mujoco(sc, MjcfOptions()))
    native = MjcfOptions(ground="native") if terrain == "crawl" else MjcfOptions(water="native")
    return sc.duration / _timed(lambda: simulate_mujoco(sc, native))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, help="simulated seconds (default: 25.13)")
    parser.add_argument("--variants", nargs="*", default=list(VARIANTS), help=" ".join(VARIANTS))
    args = parser.parse_args(argv)
    span = args.duration or 2 * scenarios.PAPER_GAITS["gait1"].period
    print(
        f"gait 1, {span:.2f} s simulated, crawling on dry ground and swimming (points law); "
        "real-time factors (wall-clock, machine possibly shared)"
    )
    header = f"{'variant':14s} {'crawl':>10s} {'swim':>10s} {'crawl/swim':>11s} {'target':>16s}"
    print(header)
    print("-" * len(header))
    for name in args.variants:
        for terrain in TERRAINS:  # warm up: numba's compilation, the first models
            measure(name, terrain, WARM_UP)
        r = {t: max(measure(name, t, span) for _ in range(REPEATS)) for t in TERRAINS}
        target = TARGETS[name]
        unit = UNITS.get(name, "x")
        mark = "x" if unit == "x" else " "
        ok = "ok" if r["crawl"] >= target else "MISSED"
        print(
            f"{name:14s} {r['crawl']:9.1f}{mark} {r['swim']:9.1f}{mark} "
            f"{r['crawl'] / r['swim']:11.3f} {target:7.0f} {unit:7s} {ok}"
        )


if __name__ == "__main__":
    main()
