"""The snake as a dm_control ``Physics``: water forces at every physics substep.

"points" water needs Python in every MuJoCo step (the reference's law on the skin points, see
``softsnake_mj.water``). dm_control's legacy step keeps the state "step-1 current" (positions
and velocities of mjData in sync with qpos/qvel after every step); this class keeps that
invariant and puts the water between the two halves of each substep:

    (state step-1 current)  kernel.step_forces -> mj_step2 -> mj_step1   (x nstep)

(mj_step2 split into substeps where a splash needs it: ``water.step.finish_points_step``)

which, from a state after ``mj_forward``, is exactly ``SnakeModel.advance`` (mj_step1 ->
step_forces -> mj_step2 per step) shifted by a half step, so both produce the same numbers.
"native" and "none" water run dm_control's own step (plain ``mj_step``).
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

from .model import chain_geometry, prepare  # noqa: E402
from .model.controls import pressure_count  # noqa: E402
from .model.root import joint_addresses  # noqa: E402
from .options import MjcfOptions  # noqa: E402
from .suite.scene import scene_xml  # noqa: E402
from .water.mode import acting_water, check_integrator  # noqa: E402
from .water.skin import SkinKernel  # noqa: E402
from .water.step import finish_plugin_step, finish_points_step  # noqa: E402
from .water.volume import HullKernel  # noqa: E402


@dataclass(frozen=True)
class SnakeConfig:
    """What a ``SnakePhysics`` was built from (its skin kernel needs it)."""

    params: SnakeParams
    water: WaterParams
    options: MjcfOptions

    @property
    def water_mode(self) -> str:
        """The water that acts: "points", "native" or "none" (``acting_water``)."""
        return acting_water(self.water, self.options)


class SnakePhysics(dm_mujoco.Physics):
    """dm_control physics of the snake with the "points" water applied every substep.

    Build it with :meth:`build`; ``copy()`` keeps the configuration (pickling does not).
    """

    _config: SnakeConfig | None = None
    _n_pressures: int | None = None  # 2n, set by configure
    _kernel: SkinKernel | HullKernel | None = None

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
        check_integrator(config.water_mode, config.options)
        xml = scene_xml(config.params, config.water, config.options, target=target)
        physics = cls.from_xml_string(xml)
        physics.configure(config)
        return physics

    def configure(self, config: SnakeConfig) -> None:
        """Attach the configuration and build the skin kernel for the current model."""
        self._config = config
        model = self.model.ptr
        # As compile_model: no added mass, and divergence raises (PhysicsError), not a reset.
        prepare(model)
        self._n_pressures = pressure_count(model)  # ctrl[0 : 2n]; read at every control step
        geo = chain_geometry(config.params, config.water, config.options.links_per_module)
        if config.water.model == "volume":  # the slice law (softsnake_mj.water.volume)
            self._kernel = HullKernel(
                model, geo, config.params, config.water, config.options.actuation
            )
        else:
            self._kernel = SkinKernel(model, geo, config.water)

    @property
    def config(self) -> SnakeConfig:
        if self._config is None:
            raise RuntimeError("SnakePhysics is not configured; build it with SnakePhysics.build")
        return self._config

    @property
    def kernel(self) -> SkinKernel:
        """The skin-point kernel (positions, velocities, water forces of the 310 points)."""
        self.config  # noqa: B018  (raises if unconfigured)
        return self._kernel

    def copy(self, share_model: bool = False) -> SnakePhysics:
        new = super().copy(share_model=share_model)
        if self._config is not None:
            new.configure(self._config)
        return new

    def step(self, nstep: int = 1) -> None:
        """Advance ``nstep`` physics steps; "points" water evaluated before each one."""
        if self._config is None or self._config.water_mode != "points":
            super().step(nstep)
            return
        m, d = self.model.ptr, self.data.ptr
        kernel = self._kernel
        in_plugin = m.nplugin > 0  # the compiled law, evaluated by mj_step1 itself
        with self.check_invalid_state():
            for _ in range(nstep):
                if in_plugin:
                    finish_plugin_step(m, d)
                else:
                    finish_points_step(m, d, kernel, kernel.step_forces(d))
                mujoco.mj_step1(m, d)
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
        head = self.model.ptr.body(f"link{self.kernel.nb - 1}").id
        return self.data.xpos[head].copy(), self.data.xmat[head].reshape(3, 3).copy()

    def joint_positions(self) -> np.ndarray:
        """Slide and hinge values of the chain (2 n N,) [m, rad] (the free joint excluded), as
        (slide k, hinge k) for joints k = 1 .. n N whatever the root (``MjcfOptions.root``)."""
        return self.data.qpos[self._joint_qpos()].copy()

    def joint_velocities(self) -> np.ndarray:
        """Their rates (2 n N,) [m/s, rad/s], in the order of :meth:`joint_positions`."""
        return self.data.qvel[self._joint_qpos() - 1].copy()

    def _joint_qpos(self) -> np.ndarray:
        n_joints = self.kernel.nb - 1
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
        pts, _ = self.kernel.points(self.data.ptr)
        pts = pts.reshape(-1, 3)
        return pts, pts[:, 2] < self.config.water.surface_z
