"""Speed of the off-screen videos: ``python benchmarks/render.py``.

Renders a 4 s MuJoCo gait-1 trajectory (simulated first, not timed) at 640x480 and prints
frames per second for:
- frames: posing the chain from the trajectory + MuJoCo's off-screen render + read-back +
  the red submerged points (``softsnake_mj.render.frames``), per camera, without and with
  shadows;
- video: ``render_video`` end to end (H.264 encoding by ffmpeg included), single and the
  side-by-side pair (frames per second of the pair video);
- live: a soft-snake ``swim`` environment stepped at 30 Hz with the gait-1 policy and
  rendered every step (simulation included).
The target is 20 frames per second at 640x480 for a single view.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

os.environ.setdefault("MUJOCO_GL", "egl")
# Drop this folder from the import path (its mujoco.py would shadow the package ``mujoco``)
# and put the repository root there.
_HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, os.path.dirname(_HERE))

from custom_model import scenarios  # noqa: E402
from softsnake_mj import simulate, suite  # noqa: E402
from softsnake_mj.render import frames, render_video  # noqa: E402

TARGET_FPS = 20.0


def _time_frames(source, n: int, **kwargs) -> tuple[float, float]:
    """Frames per wall second, and CPU milliseconds per frame (this process, all threads:
    Mesa's rasteriser threads included), which other load on the machine changes less."""
    count, it = frames(source, duration=n / 30.0, **kwargs)
    next(it)  # the first frame pays for shader compilation and texture upload
    start, cpu = time.perf_counter(), time.process_time()
    done = sum(1 for _ in it)
    wall = time.perf_counter() - start
    return done / wall, 1000 * (time.process_time() - cpu) / done


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=90, help="frames per measurement")
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    args = parser.parse_args(argv)
    size = (args.width, args.height)
    n = args.frames
    traj = simulate(scenarios.gait1(duration=max(4.0, n / 30.0 + 0.5)))
    print(
        f"render benchmark: {size[0]}x{size[1]}, {n} frames per row, MUJOCO_GL="
        f"{os.environ['MUJOCO_GL']}, {os.cpu_count()} CPU cores, load average "
        f"{os.getloadavg()[0]:.1f} (other processes share the cores: see CPU ms/frame)"
    )
    rows = []
    for camera in ("top", "side"):
        for shadows in (False, True):
            fps, cpu_ms = _time_frames(traj, n, camera=camera, size=size, shadows=shadows)
            label = f"frames  {camera:4s} shadows={'on ' if shadows else 'off'}"
            rows.append((label, fps, cpu_ms))
    with tempfile.TemporaryDirectory() as tmp:
        for label, source in (("single", traj), ("pair  ", (traj, traj))):
            start = time.perf_counter()
            render_video(
                source, os.path.join(tmp, "v.mp4"), size=size, duration=n / 30.0, progress=False
            )
            rows.append(
                (f"video   {label} (encode incl.)", n / (time.perf_counter() - start), None)
            )
        env = suite.load("soft_snake", "swim", task_kwargs={"random": 0})
        start = time.perf_counter()
        render_video(env, os.path.join(tmp, "e.mp4"), size=size, duration=n / 30.0, progress=False)
        rows.append(("live    swim env (sim + encode)", n / (time.perf_counter() - start), None))
    for label, fps, cpu_ms in rows:
        cpu = f"   {cpu_ms:5.1f} CPU ms/frame" if cpu_ms is not None else ""
        print(f"  {label:36s} {fps:7.1f} frames/s   {fps / TARGET_FPS:5.2f} x target{cpu}")
    best = rows[0][1]
    verdict = "met" if best >= TARGET_FPS else "NOT met"
    print(f"target {TARGET_FPS:g} frames/s (top camera, no shadows, frames only): {verdict}")


if __name__ == "__main__":
    main()
