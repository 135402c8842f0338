"""The snake as a dm_control ``Physics``, stepped by the one stepper of every path.

The laws act inside MuJoCo's step (the compiled passive callback, ``softsnake_mj.law``): the
water's and, on a ground (SPEC 4d, ``build(..., ground=...)``), the ground's.
dm_control's legacy step keeps the state "step-1 current" (positions and velocities of mjData
in sync with qpos/qvel after every step); this class keeps that invariant and completes each
step with :meth:`softsnake_mj.stepper.Stepper.physics_step`:

    (state step-1 current)  mj_step2 (or its split, or the refined start's substeps) -> mj_step1

which, from a state after ``mj_forward``, is exactly ``SnakeModel.run_steps`` (mj_step1 ->
mj_step2 per step) shifted by a half step, so both produce the same numbers; the start of an
episode is refined as ``MjcfOptions.transient_substeps`` asks, the command held.
"""

from __future__ import annotations

from dataclasses import dataclass

from .gl import choose_gl

choose_gl()  # before dm_control picks its rendering backend (softsnake_mj.gl)

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from dm_control import mujoco as dm_mujoco  # noqa: E402
from dm_control.rl.control import PhysicsError  # noqa: E402

from custom_model.params import GroundParams, SnakeParams, WaterParams  # noqa: E402

from .law.readout import LawReadout  # noqa: E402
from .law.tables import U_STATUS  # noqa: E402
from .model import chain_geometry, prepare  # noqa: E402
from .model.controls import pressure_count  # noqa: E402
from .model.geometry import ChainGeometry  # noqa: E402
from .model.native_ground import contact_nodes  # noqa: E402
from .model.root import joint_addresses  # noqa: E402
from .options import MjcfOptions  # noqa: E402
from .stepper import Stepper  # noqa: E402
from .suite.scene import scene_xml  # noqa: E402
from .water.ground_readout import NativeGroundReadout, contact_forces  # noqa: E402
from .water.mode import acting_ground, acting_water  # noqa: E402


@dataclass(frozen=True)
class SnakeConfig:
    """What a ``SnakePhysics`` was built from (its skin kernel needs it); ``ground`` the
    ground the tubes touch (SPEC 4d) or None."""

    params: SnakeParams
    water: WaterParams
    options: MjcfOptions
    ground: GroundParams | None = None

    @property
    def water_mode(self) -> str:
        """The water that acts: "law", "native" or "none" (``acting_water``)."""
        return acting_water(self.water, self.options)

    @property
    def ground_mode(self) -> str:
        """The ground that acts: "law", "native" or "none" (``acting_ground``)."""
        return acting_ground(self.ground, self.options)


def native_contact_modules(geometry: ChainGeometry, n_modules: int) -> np.ndarray:
    """The module (K,) of each of :meth:`SnakePhysics.contacts`' native ground contacts, in
    the readout's order (``native_ground.contact_nodes``: capsule by capsule, tail to head,
    the +r tube then the -r one): floor(node / links per module), clipped to the modules (a
    contact on a node shared by two modules is the head-side module's). The rule
    :meth:`SnakePhysics.module_normal_forces` sums the native ground by."""
    node = contact_nodes(geometry)
    return np.clip(np.floor(node / geometry.N + 1e-9), 0, n_modules - 1).astype(int)


class SnakePhysics(dm_mujoco.Physics):
    """dm_control physics of the snake, stepped by its :class:`~softsnake_mj.stepper.Stepper`.

    Build it with :meth:`build`; ``copy()`` keeps the configuration (pickling does not).
    """

    _config: SnakeConfig | None = None
    _n_pressures: int | None = None  # 2n, set by configure
    _readout: LawReadout | None = None
    _stepper: Stepper | None = None
    _nb: int = 0
    _native_ground: NativeGroundReadout | None = None
    _contact_module: np.ndarray | None = None  # (K,) the module of each ground law contact
    _probe: mujoco.MjData | None = None  # scratch data for the native contacts' forces
    _module_of_geom: np.ndarray | None = None  # (ngeom,) module of a native capsule, else -1

    @classmethod
    def build(
        cls,
        params: SnakeParams | None = None,
        water: WaterParams | None = None,
        options: MjcfOptions | None = None,
        *,
        ground: GroundParams | None = None,
        target: bool = False,
    ) -> SnakePhysics:
        """Compile the decorated snake (``softsnake_mj.suite.scene``) and its skin kernel;
        ``ground`` the ground the tubes touch (SPEC 4d; None: none), executed as
        ``options.ground`` says (``acting_ground``).

        Raises:
            ValueError: options that contradict the water or the ground (both fields named).
        """
        config = SnakeConfig(
            params or SnakeParams(), water or WaterParams(), options or MjcfOptions(), ground
        )
        config.water_mode  # noqa: B018  (raises for options that contradict the water)
        config.ground_mode  # noqa: B018  (raises for MjcfOptions.ground without a ground)
        xml = scene_xml(
            config.params, config.water, config.options, ground=config.ground, target=target
        )
        physics = cls.from_xml_string(xml)
        physics.configure(config)
        return physics

    def configure(self, config: SnakeConfig) -> None:
        """Attach the configuration, its stepper and the skin readout for the current model."""
        self._config = config
        model = self.model.ptr
        # As compile_model: the law's tables resolved, no added mass, and divergence raises
        # (PhysicsError), not a reset.
        prepare(model)
        self._n_pressures = pressure_count(model)  # ctrl[0 : 2n]; read at every control step
        o = config.options
        geo = chain_geometry(config.params, config.water, o.links_per_module)
        self._nb = geo.nb
        self._readout = LawReadout(model, config.params, config.water, geo, o.actuation, o.root)
        self._stepper = Stepper(model, o, config.water_mode, config.ground_mode)
        self._native_ground = None
        self._probe = None
        self._contact_module = None
        n = config.params.n_modules
        if config.ground_mode == "law":  # 2 tubes x S slices per module, module by module
            self._contact_module = np.repeat(np.arange(n), 2 * config.ground.slices_per_module)
        elif config.ground_mode == "native":
            self._native_ground = NativeGroundReadout(model, geo)
            self._module_of_geom = np.full(model.ngeom, -1)
            # both contacts of a capsule lie at its node: one module per capsule
            modules = native_contact_modules(geo, n)[::2]
            self._module_of_geom[self._native_ground.capsules] = modules

    @property
    def config(self) -> SnakeConfig:
        if self._config is None:
            raise RuntimeError("SnakePhysics is not configured; build it with SnakePhysics.build")
        return self._config

    @property
    def readout(self) -> LawReadout:
        """The skin points (positions, velocities, the law's forces on them) at a state."""
        self.config  # noqa: B018  (raises if unconfigured)
        return self._readout

    @property
    def stepper(self) -> Stepper:
        """How every physics step is taken (the refined start, the split)."""
        self.config  # noqa: B018  (raises if unconfigured)
        return self._stepper

    @property
    def native_ground(self) -> NativeGroundReadout | None:
        """What MuJoCo's native ground contacts applied (``ground="native"``; else None)."""
        self.config  # noqa: B018  (raises if unconfigured)
        return self._native_ground

    def copy(self, share_model: bool = False) -> SnakePhysics:
        new = super().copy(share_model=share_model)
        if self._config is not None:
            new.configure(self._config)
        return new

    def step(self, nstep: int = 1) -> None:
        """Advance ``nstep`` physics steps (:meth:`Stepper.physics_step`)."""
        if self._stepper is None:
            super().step(nstep)
            return
        stepper, d = self._stepper, self.data.ptr
        stepper.require_callback()
        if self.model.ptr.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4:
            with self.check_invalid_state():  # no halves to split (native water only)
                super().step(nstep)
            return
        with self.check_invalid_state():
            for _ in range(nstep):
                stepper.physics_step(d)
            if stepper.law and d.userdata[U_STATUS] != 0:  # the law stopped
                raise PhysicsError(stepper.law_error(d))
            if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
                raise PhysicsError(f"non-finite state at t = {d.time:.4f} s (the state diverged)")

    # -- derived quantities ------------------------------------------------------------------
    def com_position(self) -> np.ndarray:
        """Centre of mass of the snake (3,) [m]."""
        return self.data.subtree_com[1].copy()

    def com_velocity(self) -> np.ndarray:
        """World velocity of the centre of mass (3,) [m/s] (the ``com_velocity`` sensor)."""
        return self.named.data.sensordata["com_velocity"].copy()

    def head_frame(self) -> tuple[np.ndarray, np.ndarray]:
        """Head position (tip of the last module) [m] and its orientation (3, 3) (columns: the
        slice axes x toward actuator 1, y the bending axis, z the neutral axis forward)."""
        # the last link, whose frame is the tip frame (by name: root "middle" renumbers bodies)
        self.config  # noqa: B018  (raises if unconfigured)
        head = self.model.ptr.body(f"link{self._nb - 1}").id
        return self.data.xpos[head].copy(), self.data.xmat[head].reshape(3, 3).copy()

    def joint_positions(self) -> np.ndarray:
        """Slide and hinge values of the chain (2 n N,) [m, rad] (the free joint excluded), as
        (slide k, hinge k) for joints k = 1 .. n N whatever the root (``MjcfOptions.root``)."""
        return self.data.qpos[self._joint_qpos()].copy()

    def joint_velocities(self) -> np.ndarray:
        """Their rates (2 n N,) [m/s, rad/s], in the order of :meth:`joint_positions`."""
        return self.data.qvel[self._joint_qpos() - 1].copy()

    def _joint_qpos(self) -> np.ndarray:
        self.config  # noqa: B018  (raises if unconfigured)
        n_joints = self._nb - 1
        slide, hinge = joint_addresses(n_joints, self.config.options.root)
        return np.stack([slide, hinge], axis=1).reshape(-1)

    def pressures(self) -> np.ndarray:
        """The actuator pressures being applied (2n,) [bar]."""
        return self.data.ctrl[: self._pressure_count()].copy()

    def set_control(self, control: np.ndarray) -> None:
        """Command the pressures (2n,) [bar]: the first controls (``model.controls``; the native
        support's actuators after them take none)."""
        control = np.asarray(control, float)
        n = self._pressure_count()
        if control.shape != (n,):
            raise ValueError(f"control must have shape ({n},) (the pressures), got {control.shape}")
        self.data.ctrl[:n] = control

    def _pressure_count(self) -> int:
        """2n, the pressure actuators (cached by :meth:`configure`, else counted)."""
        n = self._n_pressures
        return pressure_count(self.model.ptr) if n is None else n

    def skin(self) -> tuple[np.ndarray, np.ndarray]:
        """Skin points (P, 3) [m] and their submerged mask (P,) at the current state (none
        submerged without water, ``WaterParams(model="none")``)."""
        _, pts, _ = self.readout.rings(self.data.ptr)
        water = self.config.water
        if water.model == "none":
            return pts, np.zeros(len(pts), bool)
        return pts, pts[:, 2] < water.surface_z

    # -- the ground ---------------------------------------------------------------------------
    def contacts(self) -> dict[str, np.ndarray]:
        """The ground's contacts at the current state, as the Trajectory's fields:
        ``contact_point`` (K, 3) [m], ``contact_normal`` (K,) [N] and ``contact_friction``
        (K, 3) [N]. Under the ground law, what the law applies at this state (its readout: K =
        2 tubes x ``slices_per_module`` x n, module by module); under the native ground,
        MuJoCo's contact forces of the tubes (K = 4 per link), solved on a scratch copy
        of the state so that the episode's own data, its solver warm start included, stays
        untouched.

        Raises:
            ValueError: the physics has no ground.
            custom_model.errors.KinematicsError: a contact slice stands vertically.
        """
        mode = self.config.ground_mode
        if mode == "none":
            raise ValueError("no ground acts on this physics (SnakePhysics.build(ground=None))")
        if mode == "law":
            return self.readout.contacts(self.data.ptr)
        return self._native_ground.contacts(self.model.ptr, self._solved())

    def _solved(self) -> mujoco.MjData:
        """A scratch copy of the state after ``mj_forward``: the native contacts' forces at
        this state, the episode's data untouched."""
        m = self.model.ptr
        if self._probe is None:
            self._probe = mujoco.MjData(m)
        mujoco.mj_copyData(self._probe, m, self.data.ptr)
        mujoco.mj_forward(m, self._probe)
        return self._probe

    def module_normal_forces(self) -> np.ndarray:
        """The ground's normal force on each module (n,) [N], from tail to head: the sum of
        :meth:`contacts`' normal forces over the module's contacts. Resting straight under the
        ground law, each module carries its weight m g; the native contacts lump the tube at
        a few points per link, so there only the total is the body's weight.

        Raises:
            ValueError: the physics has no ground.
        """
        n = self.config.params.n_modules
        if self.config.ground_mode == "native":
            return self._native_module_normals()
        normal = self.contacts()["contact_normal"]
        return np.bincount(self._contact_module, weights=normal, minlength=n)

    def _native_module_normals(self) -> np.ndarray:
        """:meth:`module_normal_forces` of the native ground from the solver's constraint
        forces (each contact's normal as ``mj_contactForce`` gives it:
        ``ground_readout.contact_forces``), without the per-contact fields of :meth:`contacts`.
        A contact belongs to its capsule's module (:func:`native_contact_modules`)."""
        m, d = self.model.ptr, self._solved()
        n = self.config.params.n_modules
        if d.ncon == 0:
            return np.zeros(n)
        con = d.contact
        module = self._module_of_geom[con.geom].max(axis=1)  # the capsule's module
        ok = (module >= 0) & (con.efc_address >= 0)
        normal = contact_forces(m, d, ok)[:, 0]
        return np.bincount(module[ok], weights=normal, minlength=n)
