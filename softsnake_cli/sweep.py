"""``softsnake sweep`` and ``softsnake optimize``: gait search (``gaitsearch``) from the command
line."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from compare.backends import BACKEND_NAMES, MJ_GROUNDS, MJ_WATERS
from gaitsearch.config import TERRAINS
from gaitsearch.executors import CONNECT_TIMEOUT_S, EXECUTORS
from gaitsearch.grid import GRID_DEFAULTS, GRID_FIELDS

from .args import check_writable, fail, int_in, positive_float
from .simulate import add_law_argument

UNITS = {
    "delta": "rad",
    "omega": "rad/s",
    "amplitude": "bar",
    "offset": "bar",
    "actuator_phase": "rad",
}
VARY = {  # optimize's --vary by terrain: on the ground the actuator phase too (concertina-like)
    "water": "delta,omega,amplitude",
    "ground": "delta,omega,amplitude,actuator_phase",
}
DESCRIPTIONS = {
    "sweep": "Evaluate every gait of the grid; values are START:STOP:COUNT, a comma "
    "list or one value, numbers may use pi (e.g. 0:pi:17, pi/8,pi/3). Results go to "
    "OUT/results.csv and OUT/results.jsonl row by row; rerunning resumes; OUT/index.html "
    "plots every backend recorded in OUT. --terrain ground crawls every gait on dry land "
    "(from rest on the ground); --actuator-phase 0 is an extension wave, between 0 and pi "
    "the concertina-like mixes.",
    "optimize": "CMA-ES over the varied parameters within their bounds; the parameters "
    "not varied keep --delta/--omega/--amplitude/--offset/--actuator-phase (default: the "
    "paper's gait 1). The best gaits are re-simulated on the reference backend. --terrain "
    "ground searches for the fastest crawl (the actuator phase varied by default).",
}


def _flag(field: str) -> str:
    """The option of a gait field: ``--actuator-phase`` for actuator_phase."""
    return "--" + field.replace("_", "-")


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", choices=BACKEND_NAMES, default="mujoco")
    p.add_argument(
        "--terrain",
        choices=TERRAINS,
        default="water",
        help="water: swim from afloat (default); ground: crawl on dry land from rest",
    )
    add_law_argument(p)
    p.add_argument(
        "--water",
        choices=MJ_WATERS,
        default="native",
        help="MuJoCo water mode (default native: batched rollouts, no Python per step)",
    )
    p.add_argument(
        "--ground",
        choices=MJ_GROUNDS,
        default="law",
        help="MuJoCo ground path with --terrain ground (default law: the ground law at every "
        "step, batched as well; native: MuJoCo's contacts, one isotropic friction)",
    )
    p.add_argument(
        "--periods",
        type=positive_float,
        default=3.0,
        help="gait periods simulated per gait when --duration is not given (>= 2; default 3)",
    )
    p.add_argument("--duration", type=positive_float, help="simulated seconds for every gait")
    p.add_argument(
        "--executor",
        choices=EXECUTORS,
        default="local",
        help="local (rollout threads or processes), dask, or warp (MuJoCo Warp batches: "
        "--water native, the warp extra; CUDA when present)",
    )
    p.add_argument(
        "--scheduler",
        help="Dask scheduler address, e.g. tcp://host:8786 (default: a LocalCluster); "
        f"an error if it does not answer within {CONNECT_TIMEOUT_S:g} s",
    )
    p.add_argument(
        "--workers",
        type=int_in(1, 1024),
        default=2,
        help="local processes/threads or LocalCluster workers (1 to 1024; default 2)",
    )
    p.add_argument("--out", required=True, help="results folder (resumed if it has results)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def add_parser(sub, name: str, help_text: str) -> None:
    p = sub.add_parser(name, help=help_text, description=DESCRIPTIONS[name])
    if name == "sweep":
        for field in GRID_FIELDS:
            default = GRID_DEFAULTS[field]
            p.add_argument(
                _flag(field), dest=field, default=default, help=f"[{UNITS[field]}] ({default})"
            )
        p.add_argument(
            "--no-paper-gaits", action="store_true", help="do not add the paper's gaits 1 and 2"
        )
        p.set_defaults(func=run_sweep)
    else:
        p.add_argument(
            "--vary",
            help=f"parameters to optimise (default {VARY['water']}; with --terrain ground "
            f"{VARY['ground']})",
        )
        p.add_argument(
            "--bounds",
            action="append",
            metavar="NAME=LO:HI",
            help="override a bound (repeatable); defaults delta 0:pi, omega 0.25:2, "
            "amplitude 0:1.5, offset 0:3, actuator_phase 0:pi",
        )
        p.add_argument("--budget", type=int, required=True, help="gait evaluations")
        p.add_argument("--seed", type=int, default=1)
        p.add_argument("--recheck", type=int, default=3, help="best gaits re-run on the reference")
        for field in GRID_FIELDS:
            p.add_argument(
                _flag(field), dest=field, default=None, help=f"fixed {field} when not varied"
            )
        p.set_defaults(func=run_optimize)
    _common(p)


def _config(args: argparse.Namespace):
    from compare import backends
    from gaitsearch.config import SweepConfig
    from softsnake_mj.options import MjcfOptions

    if args.scheduler and args.executor != "dask":
        raise fail("--scheduler needs --executor dask")
    takes = backends.get(args.backend).takes_options
    ground = args.terrain == "ground"
    if ground and args.law not in ("points", "none"):
        raise fail(f"--law {args.law}: --terrain ground crawls on dry land")
    options = None
    if takes:
        options = MjcfOptions(ground=args.ground) if ground else MjcfOptions(water=args.water)
    return SweepConfig(
        args.backend, args.periods, args.duration, options, law=args.law, terrain=args.terrain
    )


def _phase(row) -> str:
    """`` actuator_phase=...`` where a gait is not the paper's bending wave, else nothing."""
    from gaitsearch.grid import BENDING

    same = abs(row.actuator_phase - BENDING) < 1e-12
    return "" if same else f" actuator_phase={row.actuator_phase:.4g}"


def _print_sweep(result, n_points: int, backend: str, wall: float) -> None:
    ok = [r for r in result.rows if r.ok]
    print(
        f"{n_points} gaits on {backend}: {result.n_run} run, {result.n_skipped} "
        f"already done, {len(result.rows) - len(ok)} failed, {wall:.1f} s wall"
    )
    if result.n_run and wall > 0:
        print(f"  throughput         {60 * result.n_run / wall:.1f} gaits/min")
    if not ok:
        return
    best = max(ok, key=lambda r: r.speed)
    print(
        f"  fastest            {best.speed * 1e3:.3f} mm/s at delta={best.delta:.4f} "
        f"omega={best.omega:.4g} amplitude={best.amplitude:.4g} offset={best.offset:.4g}"
        + _phase(best)
    )
    g1 = [r for r in ok if r.label == "gait1"]
    if g1 and g1[0].speed > 0:
        print(
            f"  gait 1             {g1[0].speed * 1e3:.3f} mm/s "
            f"(fastest is {best.speed / g1[0].speed:.2f}x)"
        )


def run_sweep(args: argparse.Namespace) -> int:
    from custom_model import SnakeParams
    from gaitsearch.grid import make_grid, parse_values
    from gaitsearch.report import write_report
    from gaitsearch.sweep import run_sweep as sweep

    values = {name: parse_values(getattr(args, name), name) for name in GRID_FIELDS}
    points = make_grid(
        **values, max_pressure=SnakeParams().max_pressure, paper_gaits=not args.no_paper_gaits
    )
    config = _config(args)
    out = Path(args.out)
    check_writable(out)
    start = time.perf_counter()
    result = sweep(points, config, out, args.executor, args.workers, args.scheduler, not args.quiet)
    wall = time.perf_counter() - start
    report = write_report(out)
    _print_sweep(result, len(points), config.backend, wall)
    print(f"  results            {out / 'results.csv'}")
    print(f"  report             {report}")
    return 0


def _print_optimize(result, backend: str, wall: float) -> None:
    from gaitsearch.grid import GaitPoint

    s = result.summary
    print(
        f"{s['evaluations']} evaluations on {backend} in {s['generations']} generations, "
        f"{s['failed']} failed, all within bounds: {s['all_within_bounds']}, {wall:.1f} s wall"
    )
    print(
        "  gait 1             "
        + ", ".join(f"{k} {v * 1e3:.3f} mm/s" for k, v in result.baseline.items())
    )
    for i, b in enumerate(result.best, 1):
        speeds = []
        for key, v in b.items():
            if key.startswith("speed_"):
                name = key[len("speed_") :]
                ratio = b.get(f"x_baseline_{name}") or 0.0
                speeds.append(f"{name} {v * 1e3:.3f} mm/s ({ratio:.2f}x gait 1)")
        flag = " APPROXIMATION ONLY" if b.get("approximation_only") else ""
        point = GaitPoint(*(b[k] for k in GRID_FIELDS))
        print(
            f"  best {i}             delta={b['delta']:.4f} omega={b['omega']:.4g} "
            f"amplitude={b['amplitude']:.4g} offset={b['offset']:.4g}{_phase(point)}: "
            + ", ".join(speeds)
            + flag
        )


def run_optimize(args: argparse.Namespace) -> int:
    from gaitsearch.grid import GaitPoint, eval_number
    from gaitsearch.optimize import PAPER_GAIT1, SearchSpace, optimize, parse_bounds

    vary_text = args.vary if args.vary is not None else VARY[args.terrain]
    vary = tuple(v.strip() for v in vary_text.split(",") if v.strip())
    fixed = {}
    for name, default in zip(GRID_FIELDS, PAPER_GAIT1, strict=True):
        text = getattr(args, name)
        fixed[name] = default if text is None else eval_number(text, name)
    space = SearchSpace(vary, parse_bounds(args.bounds), GaitPoint(**fixed))
    config = _config(args)
    out = Path(args.out)
    check_writable(out)
    start = time.perf_counter()
    result = optimize(
        space,
        config,
        args.budget,
        out,
        seed=args.seed,
        recheck=args.recheck,
        executor=args.executor,
        workers=args.workers,
        scheduler=args.scheduler,
        progress=not args.quiet,
    )
    _print_optimize(result, config.backend, time.perf_counter() - start)
    print(f"  report             {out / 'index.html'}")
    return 0
