"""Run a reference ``Scenario`` on the MuJoCo chain and return the common ``Trajectory``."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace

import mujoco
import numpy as np

from custom_model.conventions import actuator_lengths, bend_extension
from custom_model.errors import KinematicsError, SimulationError
from custom_model.progress import SimulationProgress
from custom_model.scenarios import Scenario
from custom_model.stats import realtime_factor
from custom_model.trajectory import GROUND_FIELDS, SLICE_FIELDS, Trajectory, output_times

from .law.readout import LawReadout
from .model import chain_geometry, compile_model, qpos_from_reference, qvel_from_reference
from .model.coordinates import module_shape
from .options import MjcfOptions
from .stats import MujocoStats
from .stepper import MAX_SPEED, Stepper
from .water.ground_readout import NativeGroundReadout
from .water.mode import acting_ground, acting_water
from .water.readout import NativeReadout
from .water.volume_readout import HullNativeReadout

__all__ = ["MAX_SPEED", "SnakeModel", "simulate"]


@dataclass
class SnakeModel:
    """A compiled snake for one scenario: model, data, its stepper and its readout."""

    scenario: Scenario
    options: MjcfOptions
    model: mujoco.MjModel
    data: mujoco.MjData
    stepper: Stepper
    readout: LawReadout  # the skin points and the laws' forces at a sample
    water: str  # "law", "native" or "none" (what actually acts: acting_water)
    native: NativeReadout | HullNativeReadout | None = None  # what the native water applied
    ground: str = "none"  # "law", "native" or "none" (acting_ground)
    native_ground: NativeGroundReadout | None = None  # what MuJoCo's contacts applied

    @classmethod
    def build(cls, scenario: Scenario, options: MjcfOptions | None = None) -> SnakeModel:
        """Compile the scenario's snake (:func:`softsnake_mj.model.compile_model`) at q0.

        Raises:
            ValueError: a water law MuJoCo cannot run, or options that contradict the water.
        """
        options = options or MjcfOptions()
        s = scenario
        water = acting_water(s.water, options)
        ground = acting_ground(s.ground, options)
        model = compile_model(s.params, s.water, options, ground=s.ground)
        data = mujoco.MjData(model)
        geo = chain_geometry(s.params, s.water, options.links_per_module)
        readout = LawReadout(model, s.params, s.water, geo, options.actuation, options.root)
        native = None
        if water == "native":
            volume = s.water.model == "volume"
            native = HullNativeReadout(model, geo) if volume else NativeReadout(model, geo)
        stepper = Stepper(model, options, water, ground)
        native_ground = NativeGroundReadout(model, geo) if ground == "native" else None
        self = cls(
            scenario, options, model, data, stepper, readout, water, native, ground, native_ground
        )
        self.reset()
        return self

    def sibling(self, scenario: Scenario) -> SnakeModel:
        """A snake for ``scenario`` that shares this one's compiled model, stepper and readout
        (with its own mjData at the scenario's q0): for batches of scenarios that differ only
        in their start and gait. Compiling costs about as much as a few seconds of stepping.

        Raises:
            ValueError: the scenario's params or water differ (they define the model).
        """
        s = self.scenario
        if (scenario.params, scenario.water, scenario.ground) != (s.params, s.water, s.ground):
            raise ValueError(
                "sibling: the scenario's params, water and ground must be this snake's"
            )
        other = replace(self, scenario=scenario, data=mujoco.MjData(self.model))
        other.reset()
        return other

    def reset(self) -> None:
        """Back to the scenario's q0, q0' (positions and velocities mapped to the chain) and,
        with a pressure lag, the actuator states to P(0) (MuJoCo resets them to 0)."""
        s, o = self.scenario, self.options
        layout = (o.links_per_module, o.actuation, o.root)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = qpos_from_reference(s.q0_array, s.params, *layout)
        self.data.qvel[:] = qvel_from_reference(s.q0_array, s.qd0_array, s.params, *layout)
        if self.model.na:
            self.data.act[:] = s.initial_pressures
        mujoco.mj_forward(self.model, self.data)

    def controls(self, times: np.ndarray) -> np.ndarray:
        """Pressures [bar] (len(times), 2n) of the gait, range-checked as the reference does."""
        s = self.scenario
        return s.gait.sampled(times, s.params.n_modules, s.params.max_pressure, s.duration)

    def check(self, t: float) -> None:
        """Raise SimulationError naming the simulated time t [s] if the state diverged."""
        self.stepper.check(self.data, t)

    def sample(self) -> dict[str, np.ndarray]:
        """Every per-sample output at the current state (recomputes derived quantities).

        After ``mj_step`` the state has advanced past mjData's derived arrays: the skin and
        slice outputs need only the link poses, the subtree centre of mass and the links'
        velocities, so the laws' readout recomputes just those (mj_kinematics, mj_comPos,
        mj_comVel, not all of ``mj_fwdPosition`` + ``mj_fwdVelocity``); the native readout
        reads the support actuators' forces and needs the whole ``mj_forward``.
        """
        m, d, s = self.model, self.data, self.scenario
        if self.water == "native" or self.ground == "native":
            mujoco.mj_forward(m, d)
        else:
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            mujoco.mj_comVel(m, d)
        centres, x, v = self.readout.rings(d)
        if self.native is not None:
            force, sub = self.native.forces(m, d), x[:, 2] < s.water.surface_z
        elif self.water == "none":
            force, sub = np.zeros_like(x), np.zeros(len(x), bool)
        else:
            force, sub = self.readout.point_forces(x, v)
        o = self.options
        phi, length = module_shape(d.qpos, s.params, o.links_per_module, o.actuation, o.root)
        bend, extension = bend_extension(
            *actuator_lengths(phi, length - s.params.rest_length, s.params.radius),
            s.params.radius,
        )  # the arithmetic of reference_from_qpos's q[6::2], q[7::2], to the last bit
        slices = {}
        if s.water.model == "volume" and self.water == "law":
            slices = self.readout.slices(d)  # the law that acted, per slice
        if self.ground == "law":
            slices |= self.readout.contacts(d)  # the ground law that acted, per contact
        elif self.native_ground is not None:
            slices |= self.native_ground.contacts(m, d)
        return {
            **slices,
            "com": d.subtree_com[1].copy(),
            "backbone": centres,
            "skin": x,
            "skin_vel": v,
            "skin_force": force,
            "submerged": sub,
            "bend": bend,
            "extension": extension,
            "pressure": d.act.copy(),  # the lagging pressures (empty without a lag)
        }

    def native_point_forces(self) -> np.ndarray:
        """Per-skin-point native water force (P, 3) [N] (:class:`NativeReadout`)."""
        if self.native is None:
            raise ValueError(f"no native water acts on this model (water {self.water!r})")
        return self.native.forces(self.model, self.data)

    def advance(self, ctrl: np.ndarray, t0: float) -> None:
        """len(ctrl) physics steps at the model's step from simulated time t0 [s] with the
        pressures ``ctrl`` (no refined start: :meth:`run_steps` has it)."""
        self.stepper.advance(self.data, ctrl, t0)

    def run_steps(self, ctrl: np.ndarray, first: int) -> None:
        """Steps first .. first + len(ctrl) - 1 with their pressures ``ctrl`` (the refined
        start's with the pressures at the substeps' own times: ``Stepper.run``)."""
        self.stepper.run(self.data, ctrl, first, self.controls)


def _stats(snake: SnakeModel, duration: float, wall: float, n_steps: int) -> MujocoStats:
    o = snake.options
    return MujocoStats(
        wall_s=wall,
        realtime_factor=realtime_factor(duration, wall),
        n_steps=n_steps,
        timestep=snake.model.opt.timestep,
        steps_per_s=n_steps / wall if wall > 0 else math.inf,
        links_per_module=o.links_per_module,
        water=snake.water,
        coupling=o.coupling,
        integrator=o.integrator,
        actuation=o.actuation,
        root=o.root,
    )


def simulate(
    scenario: Scenario,
    options: MjcfOptions | None = None,
    *,
    progress: bool = False,
    output_rate: float | None = None,
) -> Trajectory:
    """Run a scenario on the MuJoCo backend.

    Args:
        scenario: what to simulate (the reference's ``Scenario``; q0 is mapped to the chain by
            :func:`softsnake_mj.qpos_from_reference`).
        options: discretisation and water model (default ``MjcfOptions()``).
        progress: show a progress bar over simulated time.
        output_rate: samples per second, overriding ``scenario.output_rate`` [Hz]; samples are
            taken at the step nearest to each of ``output_times(duration, rate)``.

    Returns:
        A ``Trajectory`` with ``backend="mujoco"``; ``metadata["solver"]`` holds
        :class:`softsnake_mj.stats.MujocoStats` as a dict.

    Raises:
        ValueError: a water law or integrator this backend cannot run (:meth:`SnakeModel.build`).
        SimulationError: the run diverged (non-finite or runaway state, MuJoCo bad-qacc
            warning); the message names the simulated time.
    """
    options = options or MjcfOptions()
    snake = SnakeModel.build(scenario, options)
    snake.stepper.require_callback()
    dt = snake.model.opt.timestep
    t_out = output_times(scenario.duration, output_rate or scenario.output_rate)
    step_of = np.rint(t_out / dt).astype(int)
    n_steps = int(step_of[-1])
    ctrl = snake.controls(np.arange(n_steps + 1) * dt)
    samples = []
    bar = SimulationProgress(scenario.duration, f"mujoco {scenario.name}", progress)
    start = time.perf_counter()
    done = 0
    try:
        for i, target in enumerate(step_of):
            if target > done:
                snake.run_steps(ctrl[done:target], done)
                bar.update(t_out[i])
                done = target
            try:
                samples.append(snake.sample())
            except KinematicsError as exc:  # the pose left the laws' domain (a vertical slice)
                raise SimulationError(str(exc), float(t_out[i])) from exc
    finally:
        bar.close()
    wall = time.perf_counter() - start
    stack = {k: np.array([smp[k] for smp in samples]) for k in samples[0]}
    slices = {k: stack[k] for k in (*SLICE_FIELDS, *GROUND_FIELDS) if k in stack}
    lag = snake.model.na > 0
    return Trajectory(
        t=t_out,
        com=stack["com"],
        head=stack["backbone"][:, -1].copy(),
        tail=stack["backbone"][:, 0].copy(),
        backbone=stack["backbone"],
        bend=stack["bend"],
        extension=stack["extension"],
        pressure=stack["pressure"] if lag else ctrl[step_of],
        pressure_command=ctrl[step_of] if lag else None,
        skin=stack["skin"],
        skin_force=stack["skin_force"],
        submerged=stack["submerged"],
        backend="mujoco",
        **slices,
        metadata={
            "scenario": scenario.describe(),
            "solver": _stats(snake, scenario.duration, wall, n_steps).to_dict(),
        },
    )
