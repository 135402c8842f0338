"""``softsnake train``: learn a soft-snake task with random search, then check the transfer.

Runs :func:`training.train` (augmented random search over a small periodic policy, numpy only,
resumable from its folder's checkpoint) on a swim task (``--law``, ``--water``) or a crawl
task on dry ground (``--ground``), then replays the learned policy on MuJoCo and open-loop on
the reference model (:func:`training.transfer.run_transfer`: swimming, or crawling on the same
ground) and writes the report (learning curve, transfer figure, report.json, report.html) into
``--out``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .args import check_writable, int_in, positive_float

LAWS = ("points", "volume")  # WaterParams.model
WATERS = ("law", "native")  # MjcfOptions.water
GROUNDS = ("law", "native")  # MjcfOptions.ground
TASKS = ("swim", "swim_to_target", "crawl", "crawl_to_target")


def add_parser(sub, name: str, help_text: str) -> None:
    p = sub.add_parser(name, help=help_text, description=__doc__.splitlines()[0])
    p.add_argument("--task", choices=TASKS, default="swim", help="crawl*: on dry ground")
    p.add_argument("--law", choices=LAWS, default="points", help="the water law (swim*)")
    p.add_argument("--water", choices=WATERS, default="law", help="how MuJoCo executes it")
    p.add_argument(
        "--ground", choices=GROUNDS, default="law", help="how MuJoCo executes the ground (crawl*)"
    )
    p.add_argument("--out", required=True, help="run folder (checkpoint, figures, report)")
    p.add_argument("--iterations", type=int_in(1, 100000), default=20)
    p.add_argument("--directions", type=int_in(1, 1000), default=4, help="per iteration")
    p.add_argument("--top", type=int_in(1, 1000), default=2, help="best directions kept")
    p.add_argument("--sigma", type=positive_float, default=0.3, help="perturbation size")
    p.add_argument("--lr", type=positive_float, default=0.3, help="step size")
    p.add_argument("--time-limit", type=positive_float, default=10.0, help="episode [s]")
    p.add_argument("--seed", type=int_in(0, 2**31 - 1), default=0)
    p.add_argument("--fresh", action="store_true", help="ignore an existing checkpoint")
    p.add_argument("--no-transfer", action="store_true", help="skip the reference replay")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from training import TrainConfig, train
    from training.report import write_report
    from training.search import baselines
    from training.transfer import run_transfer

    from .args import fail

    if args.top > args.directions:
        raise fail(f"--top ({args.top}) must not exceed --directions ({args.directions})")
    crawls = args.task.startswith("crawl")
    if crawls and (args.law, args.water) != ("points", "law"):
        raise fail(f"--law and --water choose a water; --task {args.task} crawls on dry ground")
    if not crawls and args.ground != "law":
        raise fail(f"--ground chooses the crawl tasks' ground; --task {args.task} swims")
    out = Path(args.out)
    check_writable(out)
    config = TrainConfig(
        task=args.task,
        law=args.law,
        water=args.water,
        ground=args.ground,
        time_limit=args.time_limit,
        iterations=args.iterations,
        directions=args.directions,
        top=args.top,
        sigma=args.sigma,
        lr=args.lr,
        seed=args.seed,
    )
    result = train(config, out, progress=not args.quiet, resume=not args.fresh)
    print(
        f"learned: return {result.curve[-1]['return']:.3f} of the maximum after "
        f"{len(result.curve)} iterations ({result.evaluations} episodes)"
    )
    if args.no_transfer:
        return 0
    base = baselines(config)
    tr = run_transfer(result, progress=not args.quiet)
    s = write_report(out, result, tr, base)["transfer"]
    print(
        f"MuJoCo {1e3 * s['mujoco_speed']:.2f} mm/s, reference {1e3 * s['reference_speed']:.2f}"
        f" mm/s: transfer ratio {s['transfer_ratio']:.2f}; report {out / 'report.html'}"
    )
    return 0
