"""``softsnake validate``: the validation envelope (``compare.envelope``, afloat and on the
ground) on both backends at MuJoCo's default options, and the accuracy-speed chart
(``compare.tradeoff``), written as OUT/envelope.json, OUT/envelope.html and PNG charts."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from compare.backends import MJ_WATERS

from .args import check_writable, fail, subset_of


def add_parser(sub, name: str, help_text: str) -> None:
    p = sub.add_parser(
        name,
        help=help_text,
        description="Run the validation envelope (module counts 1-6, stiffness, damping, "
        "drag and support, omega 0.25-2 rad/s, delta 0-pi, ramped starts, random pressures, "
        "drops, and crawls on the ground: friction, ground stiffness, slip speed, module "
        "counts, omega, an extension wave) on the reference and on MuJoCo for each water mode "
        "(on the ground: each ground path), judge every case against "
        "compare.tolerances.ENVELOPE_TARGETS (CRAWL_TARGETS on the ground) and chart error "
        "against real-time factor.",
    )
    p.add_argument("--out", required=True, help="folder for envelope.json, envelope.html, PNGs")
    p.add_argument(
        "--quick",
        action="store_true",
        help="the quick subset: 3 cases afloat and 1 on the ground (~1-2 min)",
    )
    p.add_argument(
        "--terrain",
        choices=("all", "water", "ground"),
        default="all",
        help="the cases afloat, on the ground, or all (default)",
    )
    p.add_argument(
        "--water",
        type=subset_of(MJ_WATERS),
        default=MJ_WATERS,
        help=f"comma-separated MuJoCo water modes (default {','.join(MJ_WATERS)})",
    )
    p.add_argument("--cases", help="comma-separated case names (default: all, or --quick's)")
    p.add_argument(
        "--no-tradeoff", action="store_true", help="skip the accuracy-speed configurations"
    )
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument(
        "--strict", action="store_true", help="exit status 1 when a case misses its targets"
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from compare import envelope, envelope_page, tradeoff

    if args.quick and args.cases:
        raise fail("--quick and --cases exclude each other")
    names = [n.strip() for n in args.cases.split(",") if n.strip()] if args.cases else None
    if args.cases is not None and not names:
        raise fail("--cases names no case")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise fail(f"--out {str(out)!r} is a file, not a folder")
    # ValueError: unknown names, exit 2
    selected = envelope.select(names, quick=args.quick, terrain=args.terrain)
    check_writable(out)

    def log(line: str) -> None:
        if not args.quiet:
            print(line, file=sys.stderr, flush=True)

    start = time.perf_counter()
    log(f"validate: {len(selected)} cases on {', '.join(args.water)}")
    env = envelope.run_envelope(selected, args.water, log=log)
    points = None
    if not args.no_tradeoff and args.terrain != "ground":  # the tradeoff's gaits swim
        configs = tradeoff.select_configs(tradeoff.QUICK_CONFIGS if args.quick else None)
        configs = [c for c in configs if dict(c.fields).get("water", "law") in args.water]
        gaits = ("omega_2",) if args.quick else None
        points = tradeoff.run_tradeoff(configs, gait_names=gaits, log=log)
    paths = envelope_page.write_report(out, env, points)
    for water, s in env.summary.items():
        print(f"{water}: {s['passed']}/{s['cases']} cases within the envelope targets")
    print(f"wrote {paths['html']} ({time.perf_counter() - start:.0f} s)")
    return 1 if args.strict and not env.passed else 0
