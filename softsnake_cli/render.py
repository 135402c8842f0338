"""``softsnake render``: an MP4 of one of the paper's studies or of a crawl study
(``compare.crawl``), on one backend or both side by side (``softsnake_mj.render.render_video``),
or of saved trajectories."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from compare.backends import BACKEND_NAMES, MJ_WATERS

from .args import check_writable, fail, npz_file, positive_float
from .simulate import add_ground_argument

RENDER_BACKENDS = (*BACKEND_NAMES, "both")


def parse_size(text: str) -> tuple[int, int]:
    """argparse type: ``WxH`` in pixels, e.g. 640x480 (range checked by the renderer)."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WxH, e.g. 640x480, got {text!r}") from None
    return w, h


def add_parser(sub, name: str, help_text: str) -> None:
    from compare.crawl import CRAWL_STUDIES
    from custom_model.scenarios import SCENARIOS
    from softsnake_mj.suite.scene import CAMERAS

    p = sub.add_parser(
        name,
        help=help_text,
        description="Simulate a scenario (or load saved trajectories) and write an MP4: the "
        "snake on the water, submerged skin points in red, or on the carpet of the ground "
        "(crawl_* studies), its contacts as discs sized and coloured by their load; simulated "
        "time in the frame.",
    )
    p.add_argument(
        "--scenario", choices=sorted(SCENARIOS) + list(CRAWL_STUDIES), help="study to simulate"
    )
    p.add_argument(
        "--backend", choices=RENDER_BACKENDS, default="mujoco", help="'both': side by side"
    )
    p.add_argument("--out", required=True, help="the .mp4 file to write")
    p.add_argument("--camera", choices=CAMERAS, default="top", help="top/side track the snake")
    p.add_argument(
        "--duration", type=positive_float, help="simulated seconds (default: the scenario's)"
    )
    p.add_argument("--size", type=parse_size, default=(640, 480), help="WxH of one view [px]")
    p.add_argument("--fps", type=positive_float, default=30.0, help="frames per second")
    p.add_argument(
        "--water", choices=MJ_WATERS, default="law", help="how MuJoCo executes the water law"
    )
    add_ground_argument(p)
    p.add_argument(
        "--trajectory",
        type=npz_file,
        nargs="+",
        metavar="NPZ",
        help="render saved trajectories (one, or two side by side; .npz files written by "
        "softsnake simulate --out) instead of simulating",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


def load_trajectory(path: Path):
    """The trajectory saved at ``path``; a one-line ValueError when it is no softsnake one."""
    from custom_model import Trajectory

    try:
        return Trajectory.load(path)
    except (OSError, ValueError, KeyError, TypeError) as exc:
        what = "it lacks the trajectory arrays" if isinstance(exc, KeyError) else type(exc).__name__
        raise ValueError(
            f"--trajectory {str(path)!r} is not a trajectory written by softsnake ({what})"
        ) from None


def _sources(args: argparse.Namespace):
    from compare import backends
    from compare.paper import study
    from softsnake_mj.options import MjcfOptions

    if args.trajectory:
        if len(args.trajectory) > 2:
            raise fail("--trajectory takes one or two .npz files")
        trajs = [load_trajectory(p) for p in args.trajectory]
        return trajs[0] if len(trajs) == 1 else (trajs[0], trajs[1])
    if args.scenario is None:
        raise fail("render needs --scenario or --trajectory")
    scenario = study(args.scenario, duration=args.duration)
    progress = not args.quiet
    ground = scenario.ground is not None
    options = MjcfOptions(ground=args.ground) if ground else MjcfOptions(water=args.water)
    if args.backend == "both":
        ref = backends.run("reference", scenario, progress=progress)
        return ref, backends.run("mujoco", scenario, options, progress=progress)
    if not backends.get(args.backend).takes_options:
        options = None
    return backends.run(args.backend, scenario, options, progress=progress)


def run(args: argparse.Namespace) -> int:
    from softsnake_mj.render import check_fps, check_size, render_video

    out = Path(args.out)
    # Every argument problem is reported before minutes of simulation, not after.
    if out.suffix.lower() != ".mp4":
        raise ValueError(f"--out must be an .mp4 file, got {args.out!r}")
    check_size(args.size)
    check_fps(args.fps)
    check_writable(out.parent)
    source = _sources(args)
    start = time.perf_counter()
    duration = args.duration if args.trajectory else None
    path = render_video(
        source,
        out,
        camera=args.camera,
        size=args.size,
        fps=args.fps,
        duration=duration,
        progress=not args.quiet,
    )
    wall = time.perf_counter() - start
    print(
        f"video  {path}  ({args.camera} camera, {args.size[0]}x{args.size[1]}, "
        f"{args.fps:g} fps, rendered in {wall:.1f} s)"
    )
    return 0
