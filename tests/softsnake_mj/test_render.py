"""Off-screen videos: posing from trajectories, frame counts read back, content, errors."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import imageio_ffmpeg
import mujoco
import numpy as np
import pytest

import softsnake_mj
from custom_model import WaterParams, scenarios, simulate
from softsnake_mj import MjcfOptions, render, suite
from softsnake_mj.law.readout import LawReadout
from softsnake_mj.model import chain_geometry, prepare
from softsnake_mj.pose import pose_actuation
from softsnake_mj.suite.scene import TOP_OFFSET, scene_xml

SMALL = (160, 120)  # px: small frames keep the tests fast (the CPU renderer's cost ~ pixels)


@pytest.fixture(scope="module")
def reference():
    # 1.5 s of gait 1: the bends reach 2.3 rad (the gaits' largest is 2.6 rad at ~3 s).
    return simulate(scenarios.gait1(duration=1.5))


@pytest.fixture(scope="module")
def mujoco_traj():
    return softsnake_mj.simulate(scenarios.gait1(duration=1.5))


def read_back(path) -> list[np.ndarray]:
    """Decode an MP4 with imageio-ffmpeg (mediapy.read_video fails with its ffmpeg 9)."""
    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    w, h = meta["size"]
    return [np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in gen]


def snake_pixels(frame: np.ndarray) -> int:
    """Orange body pixels (the skin material: red well above blue, unlike the water)."""
    f = frame.astype(int)
    return int(np.sum((f[..., 0] > f[..., 2] + 60) & (f[..., 1] > 60)))


def red_pixels(frame: np.ndarray) -> int:
    f = frame.astype(int)
    return int(np.sum((f[..., 0] > 150) & (f[..., 1] < 80) & (f[..., 2] < 80)))


def _posed_skin(traj, links: int) -> tuple[np.ndarray, np.ndarray]:
    params, water, _ = render.trajectory_model(traj)
    options = MjcfOptions(links_per_module=links, timestep=0.01)
    m = prepare(mujoco.MjModel.from_xml_string(scene_xml(params, water, options)))
    d = mujoco.MjData(m)
    geo = chain_geometry(params, water, links)
    readout = LawReadout(m, params, water, geo, options.actuation)
    skin_err, backbone_err = [], []
    for i in range(len(traj)):
        d.qpos[:] = render.trajectory_qpos(traj, i, params, water, links, pose_actuation(traj))
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        centres, pts, _ = readout.rings(d)
        skin_err.append(np.linalg.norm(pts - traj.skin[i], axis=1).max())
        backbone_err.append(np.linalg.norm(centres - traj.backbone[i], axis=1).max())
    return np.array(skin_err), np.array(backbone_err)


def test_posing_a_reference_trajectory_matches_its_skin(reference):
    """The posed chain is the tangent polygon of the reference arcs (nodes on the arcs), the
    skin between nodes its Bezier interpolation: the error is the chain's discretisation,
    ~ L theta^3 with theta = phi / N, so it falls as N^-3 (measured 0.84 mm, 0.20 mm, 0.02 mm
    for N = 5, 8, 16 at the gaits' largest bend). Bound: 1 mm (8 % of the radius) at N = 5,
    and 16 links at least 10x closer than 5 (cubic: 30x)."""
    assert np.abs(reference.bend).max() > 2.0
    skin5, bb5 = _posed_skin(reference, 5)
    skin16, _ = _posed_skin(reference, 16)
    assert skin5.max() < 1e-3 and bb5.max() < 1e-3
    assert skin16.max() < skin5.max() / 10
    # Straight at t = 0 (the floating start): posing is exact there.
    assert skin5[0] < 1e-9


def test_posing_a_mujoco_trajectory_reproduces_its_skin(mujoco_traj):
    """Posed with its own links and coordinate map (equal joints per module), a MuJoCo
    trajectory differs from its chain only where the coupling lets a module's joints differ:
    by the uneven load over the modal coupling's stiffness k_c (every uneven mode of a module
    at k_c), largest in the stepped-on start's lunge (measured 0.26 mm at t = 1/30 s, where
    a neighbour coupling, whose smooth uneven mode is ~pi^2 / N^2 as stiff, left
    4.9 mm). Bounds: 0.5 mm (4 % of the radius) in the start; once its joint rates have
    decayed (0.3 s) what is left follows the gait's loads: below 0.05 mm, halved by 1 s,
    below 10 um at 1.5 s (measured 11, 2.7 and 1.3 um)."""
    skin, bb = _posed_skin(mujoco_traj, mujoco_traj.metadata["solver"]["links_per_module"])
    t = mujoco_traj.t
    assert skin[0] < 1e-9  # the straight start is exact
    assert skin.max() < 5e-4 and bb.max() < 5e-4
    after = skin[t >= 0.3 - 1e-9]
    assert after.max() < 5e-5
    assert skin[t >= 1.0][0] < after[0] / 2 and skin[-1] < 1e-5


def test_a_short_video_has_fps_times_duration_frames_that_show_the_snake(reference, tmp_path):
    path = render.render_video(
        reference, tmp_path / "ref.mp4", size=SMALL, fps=30, duration=1.0, progress=False
    )
    assert path == tmp_path / "ref.mp4" and path.stat().st_size > 0
    frames = read_back(path)
    assert len(frames) == 30  # fps x duration
    assert frames[0].shape == (SMALL[1], SMALL[0], 3)
    # Frames change over time: the body bends and the time overlay counts.
    assert np.abs(frames[0].astype(int) - frames[-1].astype(int)).mean() > 1.0
    # The snake is there: its orange body covers about length x diameter x (focal / depth)^2
    # pixels from the top camera (a bent tube keeps its projected area); the margin covers the
    # pixel edges of a 5 px wide body, the end caps and the video compression.
    focal = 0.5 * SMALL[1] / math.tan(math.radians(45) / 2)
    depth = TOP_OFFSET[2] - 0.0125  # the camera is above the CoM, the body top r higher
    expected = 0.45 * 0.025 * (focal / depth) ** 2
    for frame in (frames[0], frames[-1]):
        assert 0.5 * expected < snake_pixels(frame) < 2.0 * expected
    assert not list(tmp_path.glob(".*tmp*"))  # the temporary file was renamed away


def test_submerged_points_are_drawn_red_and_the_time_is_written(reference):
    n, it = render.frames(reference, size=(320, 240), duration=0.5)
    frames = list(it)
    assert n == len(frames) == 15
    sub = reference.submerged[0]
    assert 40 <= sub.sum() <= 80  # the floating start: the two lowest rows wet
    assert red_pixels(frames[0]) > sub.sum()  # a disc per point, on top of the body
    # The red discs sit where the chain projects the submerged points.
    view = render._TrajectoryView(reference, "top", (320, 240), False, None)
    try:
        view.pose(0)
        pix, _ = view.renderer.project(view.data, reference.skin[0][sub])
    finally:
        view.close()
    cols, rows = np.rint(pix).astype(int).T
    centres = frames[0][rows, cols].astype(int)
    assert np.all((centres[:, 0] > 150) & (centres[:, 1] < 80))
    # The time overlay (top left) differs between t = 0 and t = 0.47 s, and is white text.
    corner0, corner1 = frames[0][:20, :90], frames[-1][:20, :90]
    assert np.any(corner0 != corner1)
    assert np.sum(np.all(corner0 > 200, axis=-1)) > 20


def test_side_by_side_pair_and_side_camera(reference, mujoco_traj, tmp_path):
    path = render.render_video(
        (reference, mujoco_traj),
        tmp_path / "both.mp4",
        camera="side",
        size=SMALL,
        duration=0.5,
        progress=False,
    )
    frames = read_back(path)
    assert len(frames) == 15
    assert frames[0].shape == (SMALL[1], 2 * SMALL[0], 3)
    left, right = frames[-1][:, : SMALL[0]], frames[-1][:, SMALL[0] :]
    assert snake_pixels(left) > 50 and snake_pixels(right) > 50


def test_a_live_environment_with_a_policy(tmp_path):
    env = suite.load("soft_snake", "swim_to_target", task_kwargs={"random": 1, "time_limit": 2.0})
    calls = []

    def policy(time_step, env_):
        calls.append(env_.physics.time())
        return np.zeros(6)  # the mean pressure, 1.5 bar, in the normalised actions

    path = render.render_video(
        env, tmp_path / "live.mp4", size=SMALL, duration=0.5, policy=policy, progress=False
    )
    assert len(read_back(path)) == 15
    assert len(calls) == 14  # one control step per frame after the first (fps = 30 Hz)


def test_gym_env_frames_have_the_requested_size():
    pytest.importorskip("gymnasium")
    from softsnake_mj.gym import SoftSnakeEnv

    env = SoftSnakeEnv("swim", render_mode="rgb_array", task_kwargs={"time_limit": 0.2}, size=SMALL)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (SMALL[1], SMALL[0], 3) and frame.dtype == np.uint8
    assert snake_pixels(frame) > 100
    env.close()


def test_bad_camera_size_or_path_are_clear_errors(reference, tmp_path):
    with pytest.raises(ValueError, match=r"unknown camera 'front'; choose one of \('top'"):
        render.render_video(reference, tmp_path / "new" / "a.mp4", camera="front", progress=False)
    assert not (tmp_path / "new").exists()  # checked before the folder is made
    with pytest.raises(ValueError, match="must end in .mp4"):
        render.render_video(reference, tmp_path / "a.avi", progress=False)
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ValueError, match="cannot create the video's folder"):
        render.render_video(reference, blocker / "a.mp4", progress=False)
    with pytest.raises(ValueError, match="even integers"):
        render.render_video(reference, tmp_path / "a.mp4", size=(161, 120), progress=False)
    with pytest.raises(ValueError, match="fps must be"):
        render.render_video(reference, tmp_path / "a.mp4", fps=0, progress=False)
    with pytest.raises(ValueError, match="duration must be in"):
        render.render_video(reference, tmp_path / "a.mp4", duration=5.0, progress=False)
    with pytest.raises(ValueError, match="exactly two"):
        render.render_video((reference,), tmp_path / "a.mp4", progress=False)
    with pytest.raises(ValueError, match="source must be"):
        render.render_video("gait1", tmp_path / "a.mp4", progress=False)
    assert not list(tmp_path.glob("*.mp4"))


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_unwritable_folder_is_a_clear_error(reference, tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        with pytest.raises(ValueError, match="not writable"):
            render.render_video(reference, folder / "a.mp4", progress=False)
    finally:
        folder.chmod(0o700)


def test_an_interrupted_render_leaves_no_file(tmp_path):
    env = suite.load("soft_snake", "swim", task_kwargs={"random": 1, "time_limit": 2.0})

    def failing(time_step, env_):
        if env_.physics.time() > 0.2:
            raise KeyboardInterrupt
        return np.zeros(6)  # the mean pressure, 1.5 bar, in the normalised actions

    with pytest.raises(KeyboardInterrupt):
        render.render_video(
            env, tmp_path / "cut.mp4", size=SMALL, duration=1.0, policy=failing, progress=False
        )
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_import_is_light_and_egl_is_chosen_when_unset():
    """Importing softsnake_mj loads neither Gymnasium nor dm_control nor PyOpenGL; rendering
    then sets MUJOCO_GL=egl when it was unset and renders off-screen."""
    code = (
        "import os, sys\n"
        "import softsnake_mj\n"
        "heavy = [m for m in ('gymnasium', 'dm_control', 'OpenGL') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
        "from custom_model import scenarios, simulate\n"
        "tr = simulate(scenarios.drop(duration=0.1))\n"
        "from softsnake_mj.render import frames\n"
        "n, it = frames(tr, size=(64, 48))\n"
        "frame = next(it)\n"
        "assert frame.shape == (48, 64, 3) and frame.std() > 0\n"
        "assert os.environ['MUJOCO_GL'] == 'egl'\n"
    )
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr


def magenta_pixels(frame: np.ndarray) -> int:
    """The volume hull's submerged tint (renderer.HULL_WET_RGBA): red and blue well above green,
    which neither the water (blue-grey) nor the body (orange) has."""
    f = frame.astype(int)
    return int(np.sum((f[..., 0] > f[..., 1] + 60) & (f[..., 2] > f[..., 1] + 60)))


def green_pixels(frame: np.ndarray) -> int:
    """The dry hull's tint (renderer.HULL_DRY_RGBA): green well above red and blue."""
    f = frame.astype(int)
    return int(np.sum((f[..., 1] > f[..., 0] + 40) & (f[..., 1] > f[..., 2] + 20)))


def test_the_hull_overlay_puts_the_waterline_on_the_surface():
    """A level straight hull whose centres sit d below the surface: one capsule of radius R per
    slice, the submerged ones tinted, and two waterline capsules per slice at the surface,
    sqrt(R^2 - d^2) to either side of the axis (the circle of the law's section)."""
    from softsnake_mj.renderer import HULL_WET_RGBA, WATERLINE_RGBA, HullOverlay

    radius, d = 0.02, 0.005
    x = np.linspace(0.0, 0.45, 10)
    centres = np.stack([x, np.zeros_like(x), np.full_like(x, -d)], axis=1)
    hull = HullOverlay(centres, np.full(10, 0.045), np.ones(10, bool), radius, 0.0)
    caps = hull.capsules()
    body = [c for c in caps if c[2] == radius]
    line = [c for c in caps if c[3] == WATERLINE_RGBA]
    assert len(body) == 10 and len(line) == 20
    assert all(c[3] == HULL_WET_RGBA for c in body)
    ends = np.array([c[0] for c in line] + [c[1] for c in line])
    np.testing.assert_allclose(ends[:, 2], 0.0, atol=1e-15)
    np.testing.assert_allclose(np.abs(ends[:, 1]), math.sqrt(radius**2 - d**2), rtol=1e-12)
    high = HullOverlay(centres + [0, 0, 2 * radius], hull.lengths, np.zeros(10, bool), radius, 0)
    assert all(c[3] != WATERLINE_RGBA for c in high.capsules())  # a dry hull has no waterline


@pytest.mark.slow
def test_a_volume_trajectory_shows_its_hull_not_red_points(tmp_path):
    """Under the volume law the frames show the hull, tinted where submerged (the floating gait,
    both backends side by side, read back from the MP4) and dry in the air (the drop's start,
    0.3 m above the water), and no red skin points."""
    volume = WaterParams(model="volume")
    gait = scenarios.gait1(water=volume, duration=0.3)
    pair = (simulate(gait), softsnake_mj.simulate(gait))
    path = render.render_video(
        pair, tmp_path / "hull.mp4", size=SMALL, duration=0.2, progress=False
    )
    frames = read_back(path)
    assert len(frames) == 6
    for frame in (frames[0], frames[-1]):
        for half in (frame[:, : SMALL[0]], frame[:, SMALL[0] :]):
            assert magenta_pixels(half) > 300 and red_pixels(half) == 0
    drop = simulate(scenarios.drop(water=volume, duration=0.1))
    _, it = render.frames(drop, size=SMALL, duration=0.04)
    first = next(it)
    it.close()
    assert green_pixels(first) > 300 and magenta_pixels(first) == 0


# -- the ground ----------------------------------------------------------------------------------
def carpet_pixels(frame: np.ndarray) -> int:
    """The carpet floor's browns (red over green over blue, all dim; not the orange body)."""
    f = frame.astype(int)
    r, g, b = f[..., 0], f[..., 1], f[..., 2]
    return int(np.sum((r > g + 15) & (g > b + 5) & (r < 190) & (r > 50)))


def contact_pixels(frame: np.ndarray) -> int:
    """The contact discs at the even share of the weight (cyan: green and blue high, red low)."""
    f = frame.astype(int)
    return int(np.sum((f[..., 0] < 120) & (f[..., 1] > 150) & (f[..., 2] > 150)))


@pytest.fixture(scope="module")
def crawl():
    """0.3 s of gait 2 crawling on dry land from rest, on the reference."""
    from compare.crawl import crawl_study

    return simulate(crawl_study("crawl_gait2", duration=0.3))


def test_the_contact_markers_grow_with_the_load_and_turn_from_yellow_to_violet():
    """A disc's area follows the load (radius CONTACT_RADIUS sqrt(N / share), within half and
    twice that radius), its colour runs through the ramp from no load over the share to twice
    it; an unloaded contact is not drawn."""
    from softsnake_mj.renderer import CONTACT_RADIUS, CONTACT_RAMP, ContactMarkers

    share = 0.1
    normal = np.array([0.0, 0.001 * share, share, 4 * share, 2 * share])
    marks = ContactMarkers(np.arange(15.0).reshape(5, 3), normal, share)
    points, radius, colour = marks.loaded()
    assert len(points) == 4 and points[0] == pytest.approx([3.0, 4.0, 5.0])
    assert radius / CONTACT_RADIUS == pytest.approx([0.5, 1.0, 2.0, math.sqrt(2.0)])
    assert colour[1].tolist() == CONTACT_RAMP[1].tolist()
    assert colour[2].tolist() == colour[3].tolist() == CONTACT_RAMP[2].tolist()
    assert np.abs(colour[0] - CONTACT_RAMP[0]).max() <= 1  # 0.001 of the share


def test_a_crawl_frame_shows_the_carpet_floor_and_the_contacts(crawl):
    """Dry land: the top camera sees the carpet at the ground (no water surface) and the 120
    contact discs (two tubes x 60 slices) of a body resting evenly on it; the reference's
    label says the ground. A swimming frame has no carpet."""
    size = (320, 240)
    n, it = render.frames(crawl, "top", size, fps=5, duration=0.2)
    frame = list(it)[-1]
    assert carpet_pixels(frame) > 0.5 * size[0] * size[1]
    f = frame.astype(int)  # the orange body, brighter than the carpet: ~210 x 7 px at 320x240
    assert np.sum((f[..., 0] > 200) & (f[..., 1] > 90) & (f[..., 2] < 120)) > 700
    assert contact_pixels(frame) > crawl.contact_normal.shape[1]  # a disc of > 1 px each
    from custom_model.params import GroundParams

    assert render.trajectory_ground(crawl) == GroundParams()
    assert render._label(crawl) == "reference model (ground)"
    swim = simulate(scenarios.gait1(duration=0.1))
    _, water = render.frames(swim, "top", size, fps=10, duration=0.1)
    assert carpet_pixels(list(water)[-1]) < 0.01 * size[0] * size[1]
