"""The "volume" law (SPEC 4b) at every physics step on the chain: hull slices and their forces.

The reference's slice law (``custom_model.water.volume``, made by ``make_water_law``) is
evaluated on slices sampled from the deformed chain, at the law's own slice xi (midpoints,
``VolumeLaw.slice_xi``), as :class:`~softsnake_mj.water.skin.SkinKernel` samples its rings:

- a slice at node position g = xi N lies between nodes k = floor(g) and k + 1, at the arc
  fraction f = g - k; its backbone point is the skin kernel's quadratic Bezier
  (1 - f')^2 x_k + 2 f'(1 - f') a_k + f'^2 x_(k+1) through the hinge anchor a_k, with the
  parameter f' that puts it at the fraction f of the step (:meth:`HullKernel.bezier_fraction`:
  the Bezier is uniform in its parameter only when the anchor sits mid-step); its frame is
  link k's turned by f times the hinge angle about the hinge axis (the link's y, which is the
  slice's y: the hull side);
- hull centre c = backbone point + e y (e = ``hull_offset``), tangent t = the frame's z;
- the velocity of c is the time derivative of that sampling map, exact for the chain: the
  Bezier weights times the rigid velocities of the points they weigh (node k on body k, the
  anchor and node k+1 on body k+1), the turn of e y with link k, and the move of f' with the
  slide; the angular velocity is the frame's, (1 - f) omega_k + f omega_(k+1);
- the slice's force (at c) and moment act through the transpose of the same map (the force at
  the three points with the Bezier weights, the moment e y x F on body k, the slide's share as
  an equal and opposite pair along link k's z at the anchor, the moment with (1 - f, f)), so
  force and velocity are power-conjugate (the applied wrench does the work F . v_c + M . omega);
  blending the two bodies' rigid velocities at c instead misses the velocity of c by O(L theta'
  / N) where the links turn, and that error in the lateral drag's impulse turned the swimmers
  (docs/volume.md, "The sample velocity");
- ds = weight L_j, L_j the module's current length (the arc through its nodes, as
  ``reference_from_qpos`` measures it).

The wrenches go to ``xfrc_applied`` between ``mj_step1`` and ``mj_step2``; :meth:`step_forces`
returns a bound on the explicit damping rate so that ``finish_points_step`` substeps where it
would reverse a body's motion (only at a hard splash; see docs/volume.md, "MuJoCo").
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from custom_model.conventions import cross
from custom_model.params import SnakeParams, WaterParams
from custom_model.water import make_water_law
from custom_model.water.base import WetSamples
from custom_model.water.volume import VolumeForces

from ..model.geometry import ChainGeometry, hinge_sides
from ..options import DEFAULT_ACTUATION
from .skin import SkinKernel


@dataclasses.dataclass(frozen=True)
class SliceMap:
    """The terms of the sampling map at one state that its transpose (the wrenches) needs.

    Attributes:
        near: (S,) the Bezier weight (1 - f')^2 of node k (link k's share of the force).
        node: (S, 3) node k [m]; far: (S, 3) the weighted points of link k + 1,
            2 f'(1 - f') a_k + f'^2 x_(k+1) [m]; anchor: (S, 3) the hinge anchor a_k [m].
        axis: (S, 3) link k's z (the slide's direction at the anchor).
        side: (S, 3) e y, the hull centre's offset from the backbone [m] (turns with link k).
        dc_du: (S, 3) the move of c per unit slide through f' [-].
        turn: (S,) f, link k + 1's share of the slice's angular velocity and moment.
    """

    near: np.ndarray
    node: np.ndarray
    far: np.ndarray
    anchor: np.ndarray
    axis: np.ndarray
    side: np.ndarray
    dc_du: np.ndarray
    turn: np.ndarray


class HullKernel:
    """The volume law's slices on the chain (S = n ``slices_per_module``).

    Args:
        model: the compiled snake (bodies ``link0`` .. ``link{nb-1}``, joints ``slide1``,
            ``hinge1`` ..), with either root (``MjcfOptions.root``: bodies and joints are
            found by name, as :class:`SkinKernel` finds them).
        geometry: its chain; params: the robot (g for the buoyancy, L0); water: "volume".
        actuation: ``MjcfOptions.actuation``: how a module's length is read from the joints,
            as ``reference_from_qpos`` does ("spatial": the arc through the nodes; "fixed":
            L0 + the sum of the slides); the default is ``MjcfOptions``'.

    Besides the slices it carries a :class:`SkinKernel` of the skin points with no law on
    them (the backbone and skin outputs; under "volume" the skin points carry no force).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        geometry: ChainGeometry,
        params: SnakeParams,
        water: WaterParams,
        actuation: str = DEFAULT_ACTUATION,
    ) -> None:
        geo = geometry
        self.actuation = actuation
        self.law = make_water_law(water, gravity=params.gravity, samples=("hull",))
        self.water = water
        self.skin = SkinKernel(model, geo, dataclasses.replace(water, model="none"))
        # The links' rows of mjData's body arrays and the joints' qpos addresses by name, as
        # SkinKernel finds them: any root (MjcfOptions.root) numbers them its own way.
        self.body_ids, self.links = self.skin.body_ids, self.skin.rows
        self.root_body = self.skin.root_body
        jnt = mujoco.mjtObj.mjOBJ_JOINT
        slides = [mujoco.mj_name2id(model, jnt, f"slide{j}") for j in range(1, geo.nb)]
        self.nb, self.N, self.n = geo.nb, geo.N, geo.n
        self.surface_z = water.surface_z
        self.params = params
        self.xi, self.weight = self.law.slice_xi(geo.n)
        g = self.xi * geo.N
        k = np.minimum(np.floor(g + 1e-9).astype(int), geo.nb - 2)
        self.k, self.k1, self.frac = k, k + 1, g - k
        self.rows = np.arange(k.size)
        self.module = np.minimum(np.floor(self.xi).astype(int), geo.n - 1)
        self.slide_all = model.jnt_qposadr[np.array(slides)]  # joints 1 .. nb - 1
        self.hinge_all = self.skin.hinge_qpos
        self.slide_qpos = self.slide_all[k]  # slide k+1 sets node k's hinge side u
        self.hinge_qpos = self.hinge_all[k]  # hinge k+1 turns link k+1 against link k
        self.slide_dof = model.jnt_dofadr[np.array(slides)][k]  # its rate moves f'
        self.offset = water.hull_offset
        # Bounds of the damping rates for the substep criterion (docs/volume.md, "MuJoCo"):
        # the largest drag gain per unit speed and the linear heave gain, per slice length.
        r = water.hull_radius
        half = 0.5 * water.density
        self.quad_gain = half * max(
            water.normal_drag_coefficient * 2 * r, water.tangential_drag_coefficient * 2 * np.pi * r
        )
        self.lin_gain = water.heave_damping * 2 * r
        mass = model.body_mass[self.links]
        self.inv_mass = 1.0 / mass
        roll_inertia = model.body_inertia[self.links, 2]
        self.roll_rate_per_length = water.roll_damping / roll_inertia
        self.u0, self.w_side = hinge_sides(params, geo.N, 0.0)

    # -- geometry ---------------------------------------------------------------------------
    def module_lengths(self, qpos: np.ndarray) -> np.ndarray:
        """Current module lengths L_j (n,) [m], as ``reference_from_qpos`` reads them: the arc
        through each module's nodes (the sum of chord / sinc(theta / 2) over its steps), or
        L0 + the sum of its slides under the "fixed" actuation."""
        if self.actuation == "fixed":
            return self.params.rest_length + qpos[self.slide_all].reshape(self.n, self.N).sum(1)
        theta = qpos[self.hinge_all]
        u = self.u0 + qpos[self.slide_all]
        w = self.w_side
        chord = np.sqrt(u * u + w * w + 2 * u * w * np.cos(theta))
        return (chord / np.sinc(theta * (0.5 / np.pi))).reshape(self.n, self.N).sum(axis=1)

    def bezier_fraction(self, qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The Bezier parameter f' (S,) of each slice, the one that puts it at its fraction f
        of the node-to-node arc, and its derivative df'/du (S,) [1/m] by the hinge side u
        (the slide). A straight step's Bezier runs 2 u f' + (w - u) f'^2 from node k (u, w
        the anchor's distances to the nodes), uniform in f' only when u = w: f' solves
        2 u f' + (w - u) f'^2 = f (u + w), i.e. f' = f (u + w) / (u + D) with
        D = sqrt(u^2 + f (w^2 - u^2)), dD/du = u (1 - f) / D (bent steps add O(theta^2))."""
        u = self.u0 + qpos[self.slide_qpos]
        w = self.w_side
        f = self.frac
        root = np.sqrt(u * u + (w - u) * f * (u + w))
        den = u + root
        fb = f * (u + w) / den
        dfb = f * (den - (u + w) * (1.0 + u * (1.0 - f) / root)) / (den * den)
        return fb, dfb

    def samples(self, data: mujoco.MjData) -> tuple[WetSamples, SliceMap]:
        """The law's samples at the state (after mj_step1, mj_forward or mj_fwdVelocity):
        hull centres, their velocities (the time derivative of the sampling map), tangents,
        angular velocities and ds, and the map's terms the wrenches need."""
        links, k, k1 = self.links, self.k, self.k1
        qpos = data.qpos
        fb, dfb = self.bezier_fraction(qpos)
        g = 1.0 - fb
        b0, b1, b2 = (g * g)[:, None], (2.0 * fb * g)[:, None], (fb * fb)[:, None]
        xpos = data.xpos[links]
        node0, node1 = xpos[k], xpos[k1]
        anchor = data.xanchor[self.skin.hinge_ids][k]
        frame = data.xmat[links][k]  # (S, 9) row-major: columns are the link's axes
        ang = self.frac * qpos[self.hinge_qpos]  # turned uniformly in arc, as a circle's
        ca, sa = np.cos(ang)[:, None], np.sin(ang)[:, None]
        tangent = ca * frame[:, 2::3] - sa * frame[:, 0::3]  # link z turned by f theta about -y
        side = self.offset * frame[:, 1::3]  # e y: the hinge axis, the same in both links
        far = b1 * anchor + b2 * node1  # body k+1's points, weighted
        c = b0 * node0 + far + side
        dc_du = (2.0 * g[:, None] * (anchor - node0) + 2.0 * fb[:, None] * (node1 - anchor)) * (
            dfb[:, None]
        )
        cvel = data.cvel[links]  # [angular, linear at the c-frame origin o]
        w0, w1 = cvel[k, :3], cvel[k1, :3]
        o = data.subtree_com[self.root_body]
        v = (
            b0 * (cvel[k, 3:] + cross(w0, node0 - o))
            + (b1 + b2) * cvel[k1, 3:]
            + cross(w1, far - (b1 + b2) * o)
            + cross(w0, side)
            + dc_du * data.qvel[self.slide_dof][:, None]
        )
        f = self.frac[:, None]
        omega = (1.0 - f) * w0 + f * w1
        ds = self.weight * self.module_lengths(qpos)[self.module]
        smap = SliceMap(b0[:, 0], node0, far, anchor, frame[:, 2::3], side, dc_du, self.frac)
        return WetSamples(c, v, tangent, omega, ds), smap

    def forces(self, data: mujoco.MjData) -> tuple[WetSamples, VolumeForces, SliceMap]:
        """The samples, the law's per-slice result at the state and the sampling map."""
        fast = self.__dict__.get("_compiled_step")
        if fast:  # compiled, once step_forces has made it (volume_compiled)
            return fast.forces(data)
        s, smap = self.samples(data)
        return s, self.law.slice_forces(s), smap

    def weights(self, smap: SliceMap) -> np.ndarray:
        """(S, nb) share of each slice's force on its two bodies (b0 on link k, the rest on
        link k + 1), for the damping-rate bound."""
        out = np.zeros((self.k.size, self.nb))
        out[self.rows, self.k] = smap.near
        out[self.rows, self.k1] = 1.0 - smap.near
        return out

    def wrench(
        self, data: mujoco.MjData, s: WetSamples, out: VolumeForces, smap: SliceMap
    ) -> np.ndarray:
        """Per-body force and torque about the body CoM (nb, 6) of the slice forces (at the
        hull centres) and moments, through the transpose of the sampling map (``SliceMap``)."""
        force, moment = out.force, out.moment
        pull = np.einsum("ij,ij->i", smap.dc_du, force)[:, None] * smap.axis  # slide's share
        near = smap.near[:, None]
        at_anchor = cross(smap.anchor, pull)
        f = smap.turn[:, None]
        body_k = np.concatenate(
            (
                near * force - pull,
                cross(near * smap.node, force) + cross(smap.side, force) - at_anchor
                + (1.0 - f) * moment,
            ),
            axis=1,
        )  # fmt: skip
        body_k1 = np.concatenate(
            ((1.0 - near) * force + pull, cross(smap.far, force) + at_anchor + f * moment), axis=1
        )
        body = np.zeros((self.nb, 6))  # force and moment about the world origin
        np.add.at(body, self.k, body_k)
        np.add.at(body, self.k1, body_k1)
        body[:, 3:] -= cross(data.xipos[self.links], body[:, :3])
        return body

    # -- the per-step path ------------------------------------------------------------------
    def step_forces(self, data: mujoco.MjData) -> float:
        """Evaluate the law at the state and write its wrenches to ``data.xfrc_applied``.

        Returns:
            A bound [1/s] on the largest explicit damping rate of a body: the drag gain of a
            wet slice, dF/dv <= 2 k_max |v| + c_v 2R ds (k_max = 1/2 rho ds max(C_n 2R,
            C_t 2 pi R)) at the largest slice speed and length, times the slices a body
            carries (force-weighted) over its mass, and likewise the roll damping
            c_r ds / I_roll; ``finish_points_step`` substeps when dt times it exceeds its
            limit (the explicit damping would reverse a motion).

        The same work runs compiled (numba, :mod:`.volume_compiled`) where numba is
        installed; the numpy code below is its oracle and fallback.
        """
        fast = self.__dict__.get("_compiled_step")
        if fast is None:
            from .volume_compiled import compiled_step  # the numba kernel, or False

            fast = compiled_step(self)
        if fast:
            return fast(data)
        s, out, smap = self.forces(data)
        data.xfrc_applied[self.links] = self.wrench(data, s, out, smap)
        if not out.submerged.any():
            return 0.0
        # Bounds with the largest speed and slice length: cheaper than per-slice sums.
        vmax = float(np.sqrt(np.einsum("ij,ij->i", s.v, s.v).max()))
        ds_max = float(s.length.max())
        carried = self.weights(smap).sum(axis=0)  # slices per body, force-weighted
        lin = (2 * self.quad_gain * vmax + self.lin_gain) * ds_max * (carried * self.inv_mass)
        roll = ds_max * carried * self.roll_rate_per_length
        return float(max(lin.max(), roll.max()))

    # -- outputs ----------------------------------------------------------------------------
    def ring_centres(self, data: mujoco.MjData) -> np.ndarray:
        """The backbone at the skin rings (R, 3) [m] (``SkinKernel.ring_centres``)."""
        return self.skin.ring_centres(data)

    def points(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Skin positions and velocities (R, n_sigma, 3) (``SkinKernel.points``)."""
        return self.skin.points(data)

    def point_forces(
        self, data: mujoco.MjData
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Skin positions, velocities, zero forces and the points below the surface (the
        reference's skin outputs under a slice law)."""
        return self.sample_points(data)[1:]

    def sample_points(
        self, data: mujoco.MjData, law: bool = True
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`ring_centres` (R, 3) and :meth:`point_forces` from one pass over the rings
        (``law`` is :meth:`SkinKernel.sample_points`'; the skin carries no law here)."""
        centres, pts, vel = self.skin.rings(data)
        x, v = pts.reshape(-1, 3), vel.reshape(-1, 3)
        return centres, x, v, np.zeros_like(x), x[:, 2] < self.surface_z

    def slice_outputs(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The Trajectory's slice fields at the state (``custom_model.trajectory``)."""
        s, out, _ = self.forces(data)
        return {
            "slice_centre": s.x,
            "slice_force": out.force,
            "slice_moment": out.moment,
            "slice_area": out.area,
            "slice_length": s.length,
        }
