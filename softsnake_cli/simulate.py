"""``softsnake simulate``: one scenario on one backend, a summary and optionally the trajectory."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from compare.backends import BACKEND_NAMES, MJ_GROUNDS

from .args import check_writable, fail, positive_float

LAWS = ("points", "volume", "none")  # custom_model.params.WATER_MODELS, the paper's first


def add_law_argument(p: argparse.ArgumentParser) -> None:
    """``--law``: the water law of the scenario on every backend (``WaterParams.model``)."""
    p.add_argument(
        "--law",
        choices=LAWS,
        default="points",
        help="water law (WaterParams.model): points (the paper's skin points), volume (the "
        "displaced hull, SPEC 4b) or none (default %(default)s)",
    )


OUT_HELP = (
    "write the trajectory to this .npz file, or to DIR/<scenario>.npz when it names an existing "
    "folder (any other name must end in .npz)"
)


def add_ground_argument(p: argparse.ArgumentParser) -> None:
    """``--ground``: how MuJoCo executes the ground of a crawl study (``MjcfOptions.ground``)."""
    p.add_argument(
        "--ground",
        choices=MJ_GROUNDS,
        default="law",
        help="MuJoCo's ground path for a crawl_* study: law (the ground law at every step, "
        "default) or native (MuJoCo's contacts)",
    )


def add_parser(sub, name: str, help_text: str) -> None:
    from compare.crawl import CRAWL_STUDIES
    from custom_model.scenarios import SCENARIOS

    sim = sub.add_parser(
        name,
        help=help_text,
        description="Run one scenario on one backend (crawl_*: on dry land, compare.crawl).",
    )
    sim.add_argument("--backend", choices=BACKEND_NAMES, default="reference")
    sim.add_argument("--scenario", choices=sorted(SCENARIOS) + list(CRAWL_STUDIES), required=True)
    add_ground_argument(sim)
    sim.add_argument(
        "--duration", type=positive_float, help="simulated seconds (default: the scenario's)"
    )
    add_law_argument(sim)
    sim.add_argument("--out", help=OUT_HELP)
    sim.add_argument("--quiet", action="store_true", help="no progress bar")
    sim.set_defaults(func=run)


def output_path(out: str, scenario: str) -> Path:
    """Where ``--out`` writes: an existing folder gets ``<scenario>.npz`` inside; any other path
    must end in .npz (never a silent ``DIR.npz`` beside the folder meant)."""
    path = Path(out)
    if path.is_dir():
        return path / f"{scenario}.npz"
    if path.suffix.lower() != ".npz":
        raise fail(f"--out must be an .npz file or an existing folder, got {out!r}")
    return path


def summary(traj, scenario, wall: float) -> list[str]:
    """Human-readable lines: swimming speed and heading, water force against weight, timing."""
    lines = [f"{traj.backend} backend, scenario '{scenario.name}', {traj.t[-1]:.2f} s simulated"]
    period = scenario.gait.period
    moving = "crawling" if scenario.ground is not None else "swimming"
    if math.isfinite(period) and traj.t[-1] >= 2 * period - 1e-9:
        speed = traj.swimming_speed(period)
        body = scenario.params.n_modules * scenario.params.rest_length
        heading = math.degrees(traj.swimming_heading(period))
        lines.append(
            f"  {moving} speed     {speed * 1000:.2f} mm/s over the last two periods "
            f"({speed / body:.4f} body lengths/s)"
        )
        lines.append(f"  {moving} heading   {heading:+.1f} deg from world +x")
    elif math.isfinite(period):
        lines.append(f"  {moving} speed     n/a (needs two gait periods, {2 * period:.1f} s)")
    body = math.degrees(traj.body_heading()[-1])
    lines.append(f"  body heading       {body:+.1f} deg (tail to head, last sample)")
    weight = scenario.params.weight
    if scenario.ground is not None:
        n = traj.ground_force[-1, 2]
        loaded = 0 if traj.contact_normal is None else int((traj.contact_normal[-1] > 0).sum())
        lines.append(
            f"  ground force z     {n:.4f} N against weight {weight:.4f} N "
            f"({100 * (n - weight) / weight:+.3f} %), {loaded} contacts loaded"
        )
    if scenario.water.model != "none" or scenario.ground is None:  # dry land: no water force
        fz = traj.water_force[-1, 2]
        wet = (
            f"{traj.displaced_volume[-1] * 1e6:.1f} cm^3 of hull displaced"
            if traj.slice_area is not None
            else f"{int(traj.n_submerged[-1])} points submerged"
        )
        lines.append(
            f"  water force z      {fz:.4f} N against weight {weight:.4f} N "
            f"({100 * (fz - weight) / weight:+.3f} %), {wet}"
        )
    lines.append(f"  centre of mass     {traj.com[-1].round(4).tolist()} m")
    lines.append(f"  wall time          {wall:.2f} s, real-time factor {traj.t[-1] / wall:.1f}x")
    return lines


def run(args: argparse.Namespace) -> int:
    from compare import backends
    from compare.paper import study

    scenario = study(args.scenario, args.law, args.duration)
    out = output_path(args.out, scenario.name) if args.out else None
    if out is not None:
        check_writable(out.parent)
    options = None
    if scenario.ground is not None and backends.get(args.backend).takes_options:
        from softsnake_mj.options import MjcfOptions

        options = MjcfOptions(ground=args.ground)
    traj, wall = backends.run_timed(args.backend, scenario, options, progress=not args.quiet)
    for line in summary(traj, scenario, wall):
        print(line)
    if out is not None:
        print(f"  trajectory         {traj.save(out)}")
    return 0
