"""MuJoCo's off-screen OpenGL renderer of one model from one camera, with the submerged skin
points stamped on as red discs (or, under the volume law, the hull and its waterline drawn as
extra scene geoms), the ground contacts stamped on as discs sized and coloured by their normal
force (:class:`ContactMarkers`) and text written into the frame with ``mjr_overlay``.

The OpenGL backend is :mod:`softsnake_mj.gl`'s (``MUJOCO_GL``, "egl" when unset).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from .gl import gl_context_class

DEFAULT_SIZE = (640, 480)
SIZE_RANGE = (16, 4096)  # px, per side (even: H.264 with 4:2:0 chroma needs even sizes)
FPS_RANGE = (1.0, 240.0)
POINT_RADIUS = 0.003  # m, the red submerged-point markers
POINT_RGB = np.array([235, 20, 20], np.uint8)
POINT_RIM = np.array([90, 0, 0], np.uint8)

# The volume law's hull (translucent, so the chain shows through): slices above the water in
# green, slices with a submerged area in magenta (neither is in the scene: water is blue-grey,
# the body orange), and the waterline, where the hull meets the surface, in yellow.
HULL_DRY_RGBA = (0.2, 0.8, 0.3, 0.45)
HULL_WET_RGBA = (0.8, 0.15, 0.85, 0.55)
WATERLINE_RGBA = (1.0, 0.9, 0.1, 1.0)
WATERLINE_RADIUS = 0.0015  # m
HULL_GEOMS = 400  # room in the scene for the hull's geoms (3 per slice, 60 slices by default)

# The ground contacts (SPEC 4d): a disc per loaded contact, its radius CONTACT_RADIUS times
# sqrt(N / share) within CONTACT_SCALE (share: the contact's part of the weight when the body
# rests straight, so the disc's area follows the load), its colour through CONTACT_RAMP from
# yellow (no load) over cyan (the share) to violet (twice the share and more): none of them is
# in the scene (the carpet is brown, the body orange, the submerged points red).
CONTACT_RADIUS = 0.003  # m, half the tubes' radius
CONTACT_SCALE = (0.5, 2.0)
CONTACT_RAMP = np.array([[255, 230, 40], [40, 220, 220], [90, 40, 255]], float)
CONTACT_RIM = np.array([10, 20, 60], np.uint8)

Frame = np.ndarray  # (H, W, 3) uint8


@dataclass(frozen=True)
class HullOverlay:
    """The volume law's hull at one sample, drawn as capsules (SPEC 4b; docs/volume.md).

    Attributes:
        centres: (S, 3) hull centres of the slices [m], tail to head.
        lengths: (S,) slice lengths ds [m].
        wet: (S,) whether a slice has a submerged area.
        radius: hull radius R [m]; surface_z: the water surface [m].
    """

    centres: np.ndarray
    lengths: np.ndarray
    wet: np.ndarray
    radius: float
    surface_z: float

    def capsules(self) -> list[tuple[np.ndarray, np.ndarray, float, tuple]]:
        """(start, end, radius, rgba) of every capsule: one per slice along its tangent
        (centred differences of the centres), and where a slice crosses the surface
        (|d| < R) two thin ones at the waterline's ends, at c + d z +- sqrt(R^2 - d^2) b with
        b the horizontal normal (the section is the circle in the vertical plane, as the law's)."""
        c = np.asarray(self.centres, float)
        if len(c) < 2:
            return []
        t = np.gradient(c, axis=0)
        t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-12)
        half = 0.5 * np.asarray(self.lengths, float)[:, None] * t
        out = [
            (a, b, self.radius, HULL_WET_RGBA if w else HULL_DRY_RGBA)
            for a, b, w in zip(c - half, c + half, self.wet, strict=True)
        ]
        lateral = np.cross(t, [0.0, 0.0, 1.0])
        lateral /= np.maximum(np.linalg.norm(lateral, axis=1, keepdims=True), 1e-12)
        d = self.surface_z - c[:, 2]
        crossing = np.abs(d) < self.radius
        level = c + d[:, None] * np.array([0.0, 0.0, 1.0])
        reach = np.sqrt(np.clip(self.radius**2 - d**2, 0.0, None))[:, None] * lateral
        for sign in (1.0, -1.0):
            mid = level + sign * reach
            out += [
                (m - h, m + h, WATERLINE_RADIUS, WATERLINE_RGBA)
                for m, h in zip(mid[crossing], half[crossing], strict=True)
            ]
        return out


@dataclass(frozen=True)
class ContactMarkers:
    """The ground contacts of one sample (``Trajectory.contact_point``, ``contact_normal``).

    Attributes:
        points: (K, 3) contact points [m] (where each tube's lowest line meets the ground).
        normal: (K,) normal forces [N] (0: the contact carries nothing, not drawn).
        share: the normal force of one contact when the weight is shared evenly, W / K [N].
    """

    points: np.ndarray
    normal: np.ndarray
    share: float

    def loaded(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Points (M, 3) of the loaded contacts, their disc radii (M,) [m] and colours (M, 3)
        (uint8)."""
        n = np.asarray(self.normal, float)
        on = n > 0
        load = n[on] / max(self.share, 1e-12)
        lo, hi = CONTACT_SCALE
        radius = CONTACT_RADIUS * np.clip(np.sqrt(load), lo, hi)
        stops = np.arange(len(CONTACT_RAMP), dtype=float)  # the ramp at 0, 1, 2 shares
        x = np.clip(load, 0.0, stops[-1])
        colour = np.stack([np.interp(x, stops, CONTACT_RAMP[:, c]) for c in range(3)], axis=1)
        colour = np.rint(colour).astype(np.uint8)
        return np.asarray(self.points, float)[on], radius, colour


def add_capsules(scene: mujoco.MjvScene, capsules) -> None:
    """Append (start, end, radius, rgba) capsules to ``scene`` (as many as it has room for)."""
    for start, end, radius, rgba in capsules:
        if scene.ngeom >= scene.maxgeom:
            return
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(
            geom,
            mujoco.mjtGeom.mjGEOM_CAPSULE,
            np.zeros(3),
            np.zeros(3),
            np.eye(3).ravel(),
            np.asarray(rgba, np.float32),
        )
        mujoco.mjv_connector(
            geom, mujoco.mjtGeom.mjGEOM_CAPSULE, radius, np.asarray(start), np.asarray(end)
        )
        scene.ngeom += 1


def check_size(size: Sequence[int]) -> tuple[int, int]:
    """(width, height) [px] as ints, or ValueError naming the allowed range."""
    lo, hi = SIZE_RANGE
    try:
        w, h = (int(v) for v in size)
        ok = all(float(a) == b for a, b in zip(size, (w, h), strict=True))
    except (TypeError, ValueError):
        ok = False
    if not ok or not (lo <= w <= hi and lo <= h <= hi) or w % 2 or h % 2:
        raise ValueError(
            f"size must be (width, height), even integers in [{lo}, {hi}] px, got {size!r}"
        )
    return w, h


def check_fps(fps: float) -> float:
    lo, hi = FPS_RANGE
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not lo <= fps <= hi:
        raise ValueError(f"fps must be a number in [{lo:g}, {hi:g}], got {fps!r}")
    return float(fps)


def camera_id(model: mujoco.MjModel, camera: str) -> int:
    """The id of a named camera, or ValueError listing the cameras."""
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i) for i in range(model.ncam)]
    if camera not in names:
        raise ValueError(f"unknown camera {camera!r}; choose one of {tuple(names)}")
    return names.index(camera)


def _font_scale(height: int) -> mujoco.mjtFontScale:
    """Overlay font for the frame height: 150 % from 400 px, 100 % from 200 px, else 50 %."""
    scale = mujoco.mjtFontScale
    return (
        scale.mjFONTSCALE_150
        if height >= 400
        else (scale.mjFONTSCALE_100 if height >= 200 else scale.mjFONTSCALE_50)
    )


class FrameRenderer:
    """An off-screen renderer of one model from one camera.

    Args:
        model: a decorated snake (``softsnake_mj.suite.scene``).
        size: (width, height) [px].
        camera: one of ``CAMERAS`` (or any camera of the model).
        shadows: MuJoCo's shadows (about twice the cost on a CPU renderer).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        size: Sequence[int] = DEFAULT_SIZE,
        camera: str = "top",
        shadows: bool = False,
    ) -> None:
        self.width, self.height = check_size(size)
        self.model = model
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._cam.fixedcamid = camera_id(model, camera)
        glob = model.vis.global_
        if self.width > glob.offwidth or self.height > glob.offheight:
            raise ValueError(
                f"size {self.width}x{self.height} exceeds the model's off-screen buffer "
                f"{glob.offwidth}x{glob.offheight}"
            )
        self._gl = gl_context_class()(self.width, self.height)
        self._gl.make_current()
        self._con = mujoco.MjrContext(model, _font_scale(self.height))
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._scene = mujoco.MjvScene(model, maxgeom=model.ngeom + 100 + HULL_GEOMS)
        self._scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(shadows)
        self._scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        self._opt = mujoco.MjvOption()
        self._pert = mujoco.MjvPerturb()
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._rgb = np.empty((self.height, self.width, 3), np.uint8)

    def render(
        self,
        data: mujoco.MjData,
        points: np.ndarray | None = None,
        left: str | None = None,
        right: str | None = None,
        hull: HullOverlay | None = None,
        contacts: ContactMarkers | None = None,
    ) -> Frame:
        """One frame (H, W, 3) of ``data`` (kinematics and camera poses must be current).

        Args:
            points: world positions (K, 3) [m] drawn as red discs (the submerged points).
            left, right: text written at the top left and top right.
            hull: the volume law's hull and waterline, drawn into the scene (instead of points).
            contacts: the ground contacts, drawn on top as discs sized and coloured by load.
        """
        self._gl.make_current()
        scene = self._scene
        mujoco.mjv_updateScene(
            self.model, data, self._opt, self._pert, self._cam, mujoco.mjtCatBit.mjCAT_ALL, scene
        )
        if hull is not None:
            add_capsules(scene, hull.capsules())
        mujoco.mjr_render(self._rect, scene, self._con)
        font = mujoco.mjtFont.mjFONT_NORMAL
        if left:
            mujoco.mjr_overlay(
                font, mujoco.mjtGridPos.mjGRID_TOPLEFT, self._rect, left, "", self._con
            )
        if right:
            # Beside the time where there is room, under it (bottom left) on narrow frames.
            pos = mujoco.mjtGridPos
            grid = pos.mjGRID_TOPRIGHT if self.width >= 320 else pos.mjGRID_BOTTOMLEFT
            mujoco.mjr_overlay(font, grid, self._rect, right, "", self._con)
        mujoco.mjr_readPixels(self._rgb, None, self._rect, self._con)
        frame = np.flipud(self._rgb).copy()  # OpenGL's rows run bottom-up
        if points is not None and len(points):
            self._stamp(frame, data, np.asarray(points, float))
        if contacts is not None:
            self._stamp_contacts(frame, data, contacts)
        return frame

    def project(self, data: mujoco.MjData, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (K, 2) (column, row from the top left) and depths (K,) [m] of
        world points seen by the camera (pinhole of the camera's vertical field of view)."""
        cam = self._cam.fixedcamid
        rot = data.cam_xmat[cam].reshape(3, 3)
        local = (points - data.cam_xpos[cam]) @ rot  # camera frame: x right, y up, looks at -z
        depth = -local[:, 2]
        focal = 0.5 * self.height / math.tan(math.radians(self.model.cam_fovy[cam]) / 2)
        safe = np.where(depth > 1e-6, depth, np.inf)
        col = 0.5 * self.width + focal * local[:, 0] / safe
        row = 0.5 * self.height - focal * local[:, 1] / safe
        return np.stack([col, row], axis=1), depth

    def _stamp(self, frame: Frame, data: mujoco.MjData, points: np.ndarray) -> None:
        """Draw the points as red discs (dark rim) on top of the frame: visible through the
        body, like the skin-point figures of the paper, with the size of a POINT_RADIUS ball."""
        pix, depth = self.project(data, points)
        front = depth > 1e-6
        if not np.any(front):
            return
        pix, depth = pix[front], depth[front]
        focal = (
            0.5
            * self.height
            / math.tan(math.radians(self.model.cam_fovy[self._cam.fixedcamid]) / 2)
        )
        radius = max(0.75, focal * POINT_RADIUS / float(np.median(depth)))
        rings = ((radius + 1.0, POINT_RIM),) if radius >= 2.0 else ()  # no rim on tiny frames
        for r, colour in (*rings, (radius, POINT_RGB)):
            k = int(math.ceil(r))
            du, dv = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
            disc = du * du + dv * dv <= r * r
            cols = np.rint(pix[:, 0])[:, None].astype(int) + du[disc][None, :]
            rows = np.rint(pix[:, 1])[:, None].astype(int) + dv[disc][None, :]
            inside = (cols >= 0) & (cols < self.width) & (rows >= 0) & (rows < self.height)
            frame[rows[inside], cols[inside]] = colour

    def _focal(self) -> float:
        """The camera's focal length [px]."""
        fovy = self.model.cam_fovy[self._cam.fixedcamid]
        return 0.5 * self.height / math.tan(math.radians(fovy) / 2)

    def _stamp_contacts(self, frame: Frame, data: mujoco.MjData, contacts: ContactMarkers) -> None:
        """Draw the loaded contacts as discs (dark rim) on top of the frame, each of its own
        radius and colour (:meth:`ContactMarkers.loaded`), seen through the body as the
        submerged points are; discs of one radius (to half a pixel) are stamped at once."""
        points, radius, colour = contacts.loaded()
        if not len(points):
            return
        pix, depth = self.project(data, points)
        front = depth > 1e-6
        pix, depth, radius, colour = pix[front], depth[front], radius[front], colour[front]
        r_px = np.maximum(0.75, np.round(2.0 * self._focal() * radius / depth) / 2.0)
        centre = np.rint(pix).astype(int)
        for r in np.unique(r_px):
            group = r_px == r
            rings = ((r + 1.0, None),) if r >= 2.0 else ()
            for rr, fill in (*rings, (r, colour[group])):
                k = int(math.ceil(rr))
                du, dv = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
                disc = du * du + dv * dv <= rr * rr
                cols = centre[group, 0][:, None] + du[disc][None, :]
                rows = centre[group, 1][:, None] + dv[disc][None, :]
                col = np.broadcast_to(
                    CONTACT_RIM if fill is None else fill[:, None, :], (*cols.shape, 3)
                )
                inside = (cols >= 0) & (cols < self.width) & (rows >= 0) & (rows < self.height)
                frame[rows[inside], cols[inside]] = col[inside]

    def close(self) -> None:
        if self._gl is not None:
            self._gl.make_current()
            self._con.free()
            self._gl.free()
            self._gl = None

    def __enter__(self) -> FrameRenderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
