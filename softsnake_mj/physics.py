"""The snake as a dm_control ``Physics``, stepped by the one stepper of every path.

The law acts inside MuJoCo's step (the compiled passive callback, ``softsnake_mj.law``).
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

from custom_model.params import SnakeParams, WaterParams  # noqa: E402

from .law.readout import LawReadout  # noqa: E402
from .law.tables import U_STATUS  # noqa: E402
from .model import chain_geometry, prepare  # noqa: E402
from .model.controls import pressure_count  # noqa: E402
from .model.root import joint_addresses  # noqa: E402
from .options import MjcfOptions  # noqa: E402
from .stepper import Stepper  # noqa: E402
from .suite.scene import scene_xml  # noqa: E402
from .water.mode import acting_water  # noqa: E402


@dataclass(frozen=True)
class SnakeConfig:
    """What a ``SnakePhysics`` was built from (its skin kernel needs it)."""

    params: SnakeParams
    water: WaterParams
    options: MjcfOptions

    @property
    def water_mode(self) -> str:
        """The water that acts: "law", "native" or "none" (``acting_water``)."""
        return acting_water(self.water, self.options)


class SnakePhysics(dm_mujoco.Physics):
    """dm_control physics of the snake, stepped by its :class:`~softsnake_mj.stepper.Stepper`.

    Build it with :meth:`build`; ``copy()`` keeps the configuration (pickling does not).
    """

    _config: SnakeConfig | None = None
    _n_pressures: int | None = None  # 2n, set by configure
    _readout: LawReadout | None = None
    _stepper: Stepper | None = None
    _nb: int = 0

    @classmethod
    def build(
        cls,
        params: SnakeParams | None = None,
        water: WaterParams | None = None,
        options: MjcfOptions | None = None,
        *,
        target: bool = False,
    ) -> SnakePhysics:
        """Compile the decorated snake (``softsnake_mj.suite.scene``) and its skin kernel."""
        config = SnakeConfig(
            params or SnakeParams(), water or WaterParams(), options or MjcfOptions()
        )
        config.water_mode  # noqa: B018  (raises for options that contradict the water)
        xml = scene_xml(config.params, config.water, config.options, target=target)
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
        self._stepper = Stepper(model, o, config.water_mode)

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
        """Skin points (P, 3) [m] and their submerged mask (P,) at the current state."""
        _, pts, _ = self.readout.rings(self.data.ptr)
        return pts, pts[:, 2] < self.config.water.surface_z
