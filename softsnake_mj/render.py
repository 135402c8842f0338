"""Off-screen videos of the snake: a ``Trajectory`` of either backend, a pair of them side by
side, or a live soft-snake environment driven by a policy.

Frames come from :class:`softsnake_mj.renderer.FrameRenderer` (MuJoCo's OpenGL renderer,
off-screen; the backend is :mod:`softsnake_mj.gl`'s) on the suite's scene
(``softsnake_mj.suite.scene``: tracking cameras, visible water surface), with the submerged
skin points in red as in the paper's figures and the simulated time and backend written into
the frame. A trajectory poses the chain through :mod:`softsnake_mj.pose` (the red points are
the trajectory's own skin points, not the posed chain's); a trajectory of the volume law shows
its hull instead (capsules of radius ``hull_radius`` at the slice centres, the submerged slices
tinted, the waterline drawn: :class:`softsnake_mj.renderer.HullOverlay`). A trajectory with a
ground (SPEC 4d) stands on the scene's carpet floor at the ground's height (dry land: no water
surface) with its loaded contacts drawn as discs sized and coloured by their normal force
(:class:`softsnake_mj.renderer.ContactMarkers`), the tracking cameras following it as afloat.
MP4 files are
written with mediapy through the ffmpeg binary of ``imageio-ffmpeg``, to a temporary file
renamed into place at the end, so an interrupted render leaves no broken video.
"""

from __future__ import annotations

import itertools
import math
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import mujoco
import numpy as np

from custom_model.gaits import paper_gait_by_name
from custom_model.params import GroundParams
from custom_model.progress import is_terminal
from custom_model.trajectory import Trajectory

from .options import MjcfOptions
from .pose import base_rotation, pose_actuation, trajectory_model, trajectory_qpos
from .renderer import (
    DEFAULT_SIZE,
    FPS_RANGE,
    SIZE_RANGE,
    ContactMarkers,
    Frame,
    FrameRenderer,
    HullOverlay,
    camera_id,
    check_fps,
    check_size,
)
from .suite.scene import CAMERAS, scene_xml

FFMPEG_ARGS = "-preset veryfast"  # ~2x faster than x264's default and a smaller file here
POSE_TIMESTEP = 0.01  # s, the (unused) step of the models that only pose trajectories

__all__ = [
    "CAMERAS",
    "DEFAULT_SIZE",
    "ContactMarkers",
    "FPS_RANGE",
    "SIZE_RANGE",
    "FrameRenderer",
    "HullOverlay",
    "base_rotation",
    "camera_id",
    "check_fps",
    "check_size",
    "contact_markers",
    "frames",
    "gait_policy",
    "hull_overlay",
    "physics_frame",
    "render_video",
    "trajectory_ground",
    "trajectory_model",
    "trajectory_qpos",
]


def trajectory_ground(traj: Trajectory) -> GroundParams | None:
    """The ground of the scenario ``traj`` ran (its metadata), None without one."""
    ground = (traj.metadata or {}).get("scenario", {}).get("ground")
    return None if ground is None else GroundParams(**ground)


def contact_markers(traj: Trajectory, i: int, weight: float) -> ContactMarkers | None:
    """The ground contacts of sample i (None without contacts), each disc scaled by its normal
    force over the even share of the weight [N] over the contacts."""
    if traj.contact_point is None or traj.contact_normal is None:
        return None
    k = traj.contact_normal.shape[1]
    return ContactMarkers(traj.contact_point[i], traj.contact_normal[i], weight / max(k, 1))


def _label(traj: Trajectory) -> str:
    meta = traj.metadata or {}
    law = meta.get("scenario", {}).get("water", {}).get("model", "points")
    if "ground" in meta.get("scenario", {}) and law == "none":  # dry land: say the ground
        if traj.backend == "reference":
            return "reference model (ground)"
        ground = meta.get("solver", {}).get("ground")
        return f"MuJoCo (ground {ground})" if ground else "MuJoCo (ground)"
    if traj.backend == "reference":
        return "reference model" if law == "points" else f"reference model ({law} law)"
    water = meta.get("solver", {}).get("water")
    mode = {"law": "every step"}.get(water, water)  # MjcfOptions.water "law": the law itself
    if law != "points":
        return f"MuJoCo ({law} law, {mode})" if mode else f"MuJoCo ({law} law)"
    return f"MuJoCo ({mode})" if mode else "MuJoCo"


def hull_overlay(traj: Trajectory, i: int, water) -> HullOverlay | None:
    """The hull of sample i of a volume-law trajectory (None under a point law).

    From the trajectory's slices when it has them; a trajectory without (MuJoCo's native
    variant of the law) gets the hull centres of a level body, e above its backbone points
    (chosen: its rings' frames are not stored), wet where the hull reaches below the surface.
    """
    if water.model != "volume":
        return None
    if traj.slice_centre is not None:
        centres, lengths = traj.slice_centre[i], traj.slice_length[i]
        wet = traj.slice_area[i] > 0
    else:
        centres = traj.backbone[i] + np.array([0.0, 0.0, water.hull_offset])
        step = np.linalg.norm(np.diff(traj.backbone[i], axis=0), axis=1)
        lengths = np.concatenate([step[:1], 0.5 * (step[:-1] + step[1:]), step[-1:]])
        wet = centres[:, 2] - water.hull_radius < water.surface_z
    return HullOverlay(centres, lengths, wet, water.hull_radius, water.surface_z)


class _TrajectoryView:
    """Renders the samples of one trajectory."""

    def __init__(self, traj, camera, size, shadows, links_per_module) -> None:
        self.traj = traj
        self.params, self.water, self.links = trajectory_model(traj, links_per_module)
        self.ground = trajectory_ground(traj)
        w, h = size
        # Posed, never stepped: a fixed timestep skips the generator's stability analysis.
        options = MjcfOptions(links_per_module=self.links, timestep=POSE_TIMESTEP)
        self.layout = (pose_actuation(traj), options.root)
        xml = scene_xml(self.params, self.water, options, ground=self.ground, offscreen=(w, h))
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        self.renderer = FrameRenderer(self.model, size, camera, shadows)
        self.label = _label(traj)

    def pose(self, i: int) -> None:
        m, d = self.model, self.data
        d.qpos[:] = trajectory_qpos(self.traj, i, self.params, self.water, self.links, *self.layout)
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)  # the tracking cameras follow the subtree CoM
        mujoco.mj_camlight(m, d)

    def frame(self, i: int) -> Frame:
        self.pose(i)
        t = self.traj
        hull = hull_overlay(t, i, self.water)
        pts = None if hull is not None else t.skin[i][t.submerged[i]]
        contacts = contact_markers(t, i, self.params.weight) if self.ground else None
        return self.renderer.render(
            self.data, pts, f"t = {t.t[i]:.2f} s", self.label, hull, contacts
        )

    def close(self) -> None:
        self.renderer.close()


def _frame_count(fps: float, duration: float) -> int:
    return max(1, int(math.floor(fps * duration + 1e-6)))


def _trajectory_frames(trajs, camera, size, fps, duration, shadows, links_per_module):
    span = min(float(t.t[-1] - t.t[0]) for t in trajs)
    if duration is None:
        duration = span
    elif not 0 < duration <= span + 1e-9:
        raise ValueError(
            f"duration must be in (0, {span:.4g}] s for this trajectory, got {duration}"
        )
    n = _frame_count(fps, duration)
    views = []
    try:
        for t in trajs:
            views.append(_TrajectoryView(t, camera, size, shadows, links_per_module))
    except Exception:
        for v in views:
            v.close()
        raise

    def frames() -> Iterator[Frame]:
        try:
            for k in range(n):
                parts = []
                for v in views:
                    # The sample nearest to the frame time (samples repeat if fps > the rate).
                    parts.append(v.frame(v.traj.sample_at(v.traj.t[0] + k / fps)))
                yield parts[0] if len(parts) == 1 else np.concatenate(parts, axis=1)
        finally:
            for v in views:
                v.close()

    return n, frames()


# -- live environments -------------------------------------------------------------------------


def gait_policy(name: str = "gait1") -> Callable:
    """A policy applying one of the paper's gaits at the environment's time."""
    gait = paper_gait_by_name(name)

    def policy(time_step, env) -> np.ndarray:
        params = env.task.params
        p = gait.pressures(env.physics.time(), params.n_modules, params.max_pressure)
        return env.task.action_from_pressures(p)  # the task's action units

    return policy


def physics_frame(renderer: FrameRenderer, physics, label: str | None = None) -> Frame:
    """A frame of a ``SnakePhysics`` in its current state, submerged points in red."""
    pts, sub = physics.skin()
    return renderer.render(physics.data.ptr, pts[sub], f"t = {physics.time():.2f} s", label)


def _dm_environment(env):
    """The dm_control environment of ``env`` (itself, or a softsnake Gymnasium env's)."""
    inner = getattr(getattr(env, "unwrapped", env), "dm_env", env)
    if not hasattr(inner, "physics") or not hasattr(inner.physics, "skin"):
        raise ValueError(
            "render_video source must be a Trajectory, a pair of them, or a soft-snake "
            f"environment (softsnake_mj.suite.load / softsnake_mj.gym), got {type(env).__name__}"
        )
    return inner


def _environment_frames(env, camera, size, fps, duration, shadows, policy):
    env = _dm_environment(env)
    if duration is None:
        duration = 10.0
    if not (isinstance(duration, (int, float)) and 0 < duration <= 1e4):
        raise ValueError(f"duration must be in (0, 1e4] s, got {duration!r}")
    policy = policy or gait_policy("gait1")
    n = _frame_count(fps, duration)
    renderer = FrameRenderer(env.physics.model.ptr, size, camera, shadows)
    label = f"MuJoCo ({env.physics.config.water_mode} water)"

    def frames() -> Iterator[Frame]:
        try:
            time_step = env.reset()
            start = env.physics.time()
            for k in range(n):
                while env.physics.time() - start < k / fps - 1e-9 and not time_step.last():
                    time_step = env.step(policy(time_step, env))
                yield physics_frame(renderer, env.physics, label)
        finally:
            renderer.close()

    return n, frames()


# -- videos ------------------------------------------------------------------------------------


def frames(
    source,
    camera: str = "top",
    size: Sequence[int] = DEFAULT_SIZE,
    fps: float = 30,
    *,
    duration: float | None = None,
    policy: Callable | None = None,
    shadows: bool = False,
    links_per_module: int | None = None,
) -> tuple[int, Iterator[Frame]]:
    """The frames of a video of ``source`` without encoding: (count, iterator of (H, W, 3)).

    Arguments as :func:`render_video`. A pair's frames are its two views side by side.
    """
    size, fps = check_size(size), check_fps(fps)
    if camera not in CAMERAS:
        raise ValueError(f"unknown camera {camera!r}; choose one of {CAMERAS}")
    if isinstance(source, Trajectory):
        return _trajectory_frames([source], camera, size, fps, duration, shadows, links_per_module)
    if isinstance(source, (tuple, list)):
        if len(source) != 2 or not all(isinstance(t, Trajectory) for t in source):
            raise ValueError("a side-by-side video needs exactly two Trajectory objects")
        return _trajectory_frames(
            list(source), camera, size, fps, duration, shadows, links_per_module
        )
    return _environment_frames(source, camera, size, fps, duration, shadows, policy)


def _prepare_output(path: str | os.PathLike) -> Path:
    path = Path(path)
    if path.suffix.lower() != ".mp4":
        raise ValueError(f"video path must end in .mp4, got {str(path)!r}")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"cannot create the video's folder {path.parent}: {exc}") from exc
    if not os.access(path.parent, os.W_OK | os.X_OK):
        raise ValueError(f"cannot write the video: folder {path.parent} is not writable")
    if path.is_dir():
        raise ValueError(f"video path {path} is a folder")
    return path


def render_video(
    source,
    path: str | os.PathLike,
    camera: str = "top",
    size: Sequence[int] = DEFAULT_SIZE,
    fps: float = 30,
    *,
    duration: float | None = None,
    policy: Callable | None = None,
    progress: bool = True,
    shadows: bool = False,
    links_per_module: int | None = None,
) -> Path:
    """Render ``source`` to an MP4 (H.264) at ``path`` and return the path.

    Args:
        source: a ``Trajectory`` of either backend; a pair (tuple or list) of them, shown side
            by side (each panel ``size``, the video twice as wide) over their common time; or a
            soft-snake environment (``softsnake_mj.suite.load(...)`` or a ``softsnake_mj.gym``
            env), reset and stepped with ``policy``.
        path: the .mp4 file (its folder is created); written atomically.
        camera: one of ``softsnake_mj.suite.scene.CAMERAS`` ("top", "side": tracking the CoM).
        size: (width, height) of one panel [px], even integers.
        fps: frames per second; frame k shows the state at t0 + k / fps (a trajectory's
            nearest sample), and the video has floor(fps x duration) frames (at least one).
        duration: seconds to show (default: the whole trajectory; 10 s of an environment;
            frames after an environment's episode ends repeat its last state).
        policy: for an environment, ``policy(time_step, env) -> pressures``; default the paper's
            gait 1 at the environment's time (:func:`gait_policy`).
        progress: a progress bar over the frames (on a terminal only).
        shadows: MuJoCo's shadows (about half the frame rate on a CPU renderer).
        links_per_module: chain used to pose a trajectory (default: a MuJoCo trajectory's own,
            else ``MjcfOptions``' default).

    Raises:
        ValueError: bad camera, size, fps, duration, source or path (not .mp4, not writable).
    """
    check_size(size)
    fps = check_fps(fps)
    if camera not in CAMERAS:
        raise ValueError(f"unknown camera {camera!r}; choose one of {CAMERAS}")
    path = _prepare_output(path)  # after the cheap checks: a bad camera creates no folder
    n, frame_iter = frames(
        source,
        camera,
        size,
        fps,
        duration=duration,
        policy=policy,
        shadows=shadows,
        links_per_module=links_per_module,
    )
    _encode(frame_iter, n, path, fps, progress)
    return path


def _encode(frame_iter: Iterator[Frame], n: int, path: Path, fps: float, progress: bool) -> None:
    """Write the n frames to ``path`` (H.264 through mediapy), atomically: a temporary file
    beside it renamed into place at the end, removed on any error. The progress bar is shown
    on a terminal only (no carriage returns in log files)."""
    import imageio_ffmpeg
    import mediapy

    mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.mp4")
    bar = None
    if progress and is_terminal(sys.stderr):
        from tqdm.auto import tqdm

        bar = tqdm(total=n, unit="frame", leave=False, desc=f"render {path.name}")
    try:
        first = next(frame_iter)
        writer = mediapy.VideoWriter(tmp, shape=first.shape[:2], fps=fps, ffmpeg_args=FFMPEG_ARGS)
        with writer:
            for frame in itertools.chain([first], frame_iter):
                writer.add_image(frame)
                if bar is not None:
                    bar.update(1)
        os.replace(tmp, path)
    finally:
        frame_iter.close()
        if bar is not None:
            bar.close()
        if tmp.exists():
            tmp.unlink()
