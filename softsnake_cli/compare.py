"""``softsnake compare`` (cross-validate chosen studies) and ``softsnake paper`` (the main job)."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from compare.backends import MJ_GROUNDS, MJ_WATERS

from .args import check_writable, fail, int_in, int_list_in, positive_float, subset_of
from .simulate import add_law_argument

TERRAINS = ("water", "ground")  # compare.paper.TERRAINS (not imported: --help stays quick)

DESCRIPTIONS = {
    "compare": "Run the reference and the MuJoCo backend on the same scenario(s), check "
    "trajectories, water forces and swimming speed against each other and write "
    "DIR/report.json and DIR/index.html.",
    "paper": "Run drop, gait 1 and gait 2 on the reference model and on MuJoCo "
    "(the law and the native water), the convergence study, the native calibration and the "
    "videos; write the report and the trajectories under --out. --law volume runs them "
    "under the volume water law (SPEC 4b) instead (no native calibration). --terrain ground "
    "runs the crawling studies on dry land instead (compare.crawl: a drop onto the ground, "
    "gait 1, gait 2, a fast wave and an extension wave, each also on isotropic friction) on "
    "MuJoCo's ground law and native ground, with a refinement of the law path's step.",
}


def _add_common(p: argparse.ArgumentParser, name: str) -> None:
    from softsnake_mj.options import COUPLINGS, LINKS_RANGE, MjcfOptions

    p.add_argument("--out", required=True, help="output folder (report.json, index.html, ...)")
    p.add_argument(
        "--terrain",
        choices=TERRAINS,
        default="water",
        help="water: the swimming studies (default); ground: the crawling studies on dry land",
    )
    add_law_argument(p)
    p.add_argument(
        "--water",
        type=subset_of(MJ_WATERS),
        default=MJ_WATERS,
        help=f"MuJoCo water modes to compare, comma-separated (default: {','.join(MJ_WATERS)}; "
        "the swimming studies)",
    )
    p.add_argument(
        "--ground",
        type=subset_of(MJ_GROUNDS),
        default=MJ_GROUNDS,
        help="MuJoCo ground paths to compare, comma-separated (default: "
        f"{','.join(MJ_GROUNDS)}; with --terrain ground)",
    )
    p.add_argument(
        "--links",
        type=int_in(*LINKS_RANGE),
        default=MjcfOptions().links_per_module,
        help="links per module (%(default)s)",
    )
    p.add_argument("--coupling", choices=COUPLINGS, default="equality")
    p.add_argument(
        "--timestep",
        type=positive_float,
        help="MuJoCo's physics step [s] for every run (default: derived per model, "
        "softsnake_mj.model.derive_timestep)",
    )
    p.add_argument("--duration", type=positive_float, help="simulated seconds of every study")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.add_argument(
        "--convergence",
        type=int_list_in(*LINKS_RANGE),
        default=(2, 4, 8, 16) if name == "paper" else (),
        metavar="LINKS",
        help="convergence study on gait 1 at these links per module, e.g. 2,4,8,16 "
        "(compare: none by default; paper: 2,4,8,16, empty text for none)",
    )


def add_parser(sub, name: str, help_text: str) -> None:
    from compare.crawl import CRAWL_STUDIES
    from custom_model.scenarios import SCENARIOS

    p = sub.add_parser(name, help=help_text, description=DESCRIPTIONS[name])
    if name == "compare":
        p.add_argument(
            "--scenario",
            choices=sorted(SCENARIOS) + list(CRAWL_STUDIES) + ["all"],
            required=True,
            help="a study (crawl_*: with --terrain ground), or all of the terrain's",
        )
    _add_common(p, name)
    p.add_argument(
        "--calibrate",
        type=int_in(0, 10_000),
        default=16 if name == "paper" else 0,
        metavar="N",
        help="fit the native water on gait 1 with N MuJoCo runs, checked on gait 2 "
        "(default %(default)s; 0: no fit)",
    )
    if name == "compare":
        p.add_argument("--videos", action="store_true", help="also render side-by-side videos")
        p.add_argument(
            "--strict", action="store_true", help="exit with status 1 when any metric fails"
        )
        p.set_defaults(func=run_compare)
    else:
        p.add_argument("--no-videos", action="store_true", help="skip the videos")
        p.set_defaults(func=run_paper)


def _job(args: argparse.Namespace, studies, videos: bool):
    from compare.paper import Job
    from softsnake_mj.options import MjcfOptions

    if args.terrain == "ground" and args.law not in ("points", "none"):
        raise fail(
            f"--law {args.law}: --terrain ground runs on dry land (WaterParams(model='none'))"
        )
    return Job(
        scenarios=studies,
        terrain=args.terrain,
        law=args.law,
        waters=args.water,
        grounds=args.ground,
        options=MjcfOptions(
            links_per_module=args.links, coupling=args.coupling, timestep=args.timestep
        ),
        duration=args.duration,
        convergence_links=args.convergence,
        calibration_evaluations=args.calibrate,
        videos=videos,
    )


def _print_result(cv, written: dict, wall: float) -> None:
    verdict = "PASSED" if cv.passed else "FAILED"
    if cv.passed and cv.deviations:
        verdict += f" with {len(cv.deviations)} documented deviation(s)"
    print(f"\nCross-validation {verdict} ({wall:.0f} s):")
    for line in cv.verdict_lines():
        print(line)
    if cv.convergence is not None:
        print("Convergence (head RMS against links per module):")
        for k, v in cv.convergence.verdicts().items():
            print(f"  {k}: {v}")
    if cv.refinement is not None:
        print(f"Refinement: {cv.refinement.verdict()}")
    _print_crawl_speeds(cv)
    if cv.calibration is not None:
        c = cv.calibration
        scales = ", ".join(f"{n} x{s:.3f}" for n, s in c.scales.items())
        print(
            f"Native calibration on {c.fit_scenario}: {scales}; path cost {c.cost_derived:.4f} -> "
            f"{c.cost_fitted:.4f}; on {c.check_scenario} (unseen) com_rms "
            f"{c.check_derived.get('com_rms', float('nan')):.4f} -> "
            f"{c.check_fitted.get('com_rms', float('nan')):.4f}"
        )
    print("Written:")
    for key, path in written.items():
        print(f"  {key:<24} {path}")


def _print_crawl_speeds(cv) -> None:
    """The crawl speeds table (``compare.page.crawl_speed_rows``), when the job crawled."""
    from compare.page import crawl_speed_rows

    head, rows = crawl_speed_rows(cv)
    if not rows:
        return
    print("Crawl speeds (last two periods; nothing tuned):")
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows, strict=True)]
    for line in (head, *rows):
        print("  " + "  ".join(str(x).rjust(w) for x, w in zip(line, widths, strict=True)))


def _run(job, args: argparse.Namespace) -> int:
    from compare.paper import run_job

    out = Path(args.out)
    check_writable(out)
    start = time.perf_counter()
    cv, written = run_job(job, out, progress=not args.quiet)
    _print_result(cv, written, time.perf_counter() - start)
    # Disagreement between the backends is a finding, reported, not a crash: exit 0 unless
    # the caller asked for a gate.
    return 1 if getattr(args, "strict", False) and not cv.passed else 0


def run_compare(args: argparse.Namespace) -> int:
    from compare.crawl import is_crawl
    from compare.paper import TERRAIN_STUDIES

    if args.scenario == "all":
        studies = TERRAIN_STUDIES[args.terrain]
    elif is_crawl(args.scenario) != (args.terrain == "ground"):
        need = "--terrain ground" if is_crawl(args.scenario) else "--terrain water"
        raise fail(f"--scenario {args.scenario} needs {need}")
    else:
        studies = (args.scenario,)
    return _run(_job(args, studies, args.videos), args)


def run_paper(args: argparse.Namespace) -> int:
    from compare.paper import TERRAIN_STUDIES

    return _run(_job(args, TERRAIN_STUDIES[args.terrain], not args.no_videos), args)
