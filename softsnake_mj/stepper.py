"""The one MuJoCo stepper: how every path advances a compiled snake.

``softsnake_mj.simulate``, ``softsnake_mj.rollout``, the dm_control physics and the MuJoCo Warp
batches all step through a :class:`Stepper`, so none of them can ignore an option:

- **the acting water**: "law" (the ``WaterParams.model`` law inside MuJoCo's step, the compiled
  passive callback of :mod:`softsnake_mj.law.kernel`), "native" (MuJoCo's built-ins) or "none";
- **the start's refinement** (``MjcfOptions.transient_substeps`` n over ``transient_time``):
  the first steps are taken as n substeps of dt / n each, where a stepped-on gait's violent
  joint rates build up the first-order step error (``docs/mujoco.md``, "Momentum");
- **the split**: a law step whose explicit damping would reverse a body's motion (dt x rate >
  ``MAX_DAMPING_STEP``, the rate the kernel leaves in ``userdata``: a splash or a deep roll) is
  taken as substeps with the law re-evaluated at each, as the reference, solved implicitly,
  never bounces numerically. Python-free runs (``mujoco.rollout``, Warp) cannot split: there the
  kernel scales the points law's support damping to the limit instead (the automatic choice;
  the derived step keeps a floating snake below it, so the two differ only in a splash).

:meth:`Stepper.plan` gives the batched paths the same refinement as phases of one step size.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from custom_model.errors import SimulationError

from .law.tables import MAX_DAMPING_STEP, U_INDEX, U_RATE, U_STATUS, U_VALUE
from .options import SPLITTABLE_INTEGRATORS, MjcfOptions

MAX_SPEED = 100.0  # m/s or rad/s: any generalised velocity beyond this is divergence
_BAD = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQPOS,
)


@dataclass(frozen=True)
class Phase:
    """A run of ``steps`` model steps taken as ``substeps`` equal substeps each."""

    steps: int
    substeps: int


class Stepper:
    """Steps one compiled snake model (module docstring).

    Args:
        model: the prepared model (``softsnake_mj.model.compile_model``).
        options: its options (the refinement).
        water: the acting water, "law", "native" or "none" (``softsnake_mj.water.acting_water``).
        ground: the acting ground, likewise (``softsnake_mj.water.mode.acting_ground``).
    """

    def __init__(
        self, model: mujoco.MjModel, options: MjcfOptions, water: str, ground: str = "none"
    ) -> None:
        self.model = model
        self.options = options
        self.water = water
        self.ground = ground
        self.law = water == "law" or ground == "law"  # a law runs in the passive callback
        if self.law:
            from .law import kernel  # numba and the callback, only where a law acts

            kernel.install()
            self._kernel = kernel
        self.split = self.law and options.integrator in SPLITTABLE_INTEGRATORS

    # -- the refinement ---------------------------------------------------------------------------
    @property
    def dt(self) -> float:
        return self.model.opt.timestep

    def transient_steps(self) -> int:
        """Steps of the start refined by ``transient_substeps`` (0 when none)."""
        o = self.options
        if o.transient_substeps <= 1:
            return 0
        return math.ceil(o.refine_time / self.dt - 1e-9)

    def substep_times(self, first: int, count: int) -> np.ndarray:
        """The substeps' own times [s] of steps first .. first + count - 1 of the refined start
        (n substeps per step of dt): (first + i / n) dt, i < count n."""
        n = self.options.transient_substeps
        return (first + np.arange(count * n) / n) * self.dt

    def plan(self, n_steps: int) -> list[Phase]:
        """The phases of steps 0 .. n_steps - 1: the refined start, then the rest."""
        fine = min(self.transient_steps(), n_steps)
        phases = [Phase(fine, self.options.transient_substeps)] if fine else []
        if n_steps > fine:
            phases.append(Phase(n_steps - fine, 1))
        return phases

    # -- stepping --------------------------------------------------------------------------------
    def run(self, data: mujoco.MjData, ctrl: np.ndarray, first: int, controls=None) -> None:  # noqa: ANN001
        """Steps first .. first + len(ctrl) - 1 with the pressures ``ctrl`` (one row per step,
        the first 2n controls); those of the refined start as n substeps with the pressures
        ``controls(times)`` at the substeps' own times (held from ``ctrl`` when None)."""
        m, dt = self.model, self.dt
        n_fine = max(0, min(self.transient_steps() - first, len(ctrl)))
        if n_fine:
            n = self.options.transient_substeps
            if controls is None:
                fine = np.repeat(ctrl[:n_fine], n, axis=0)
            else:
                fine = controls(self.substep_times(first, n_fine))
            m.opt.timestep = dt / n
            try:
                self.advance(data, fine, first * dt)
            finally:
                m.opt.timestep = dt
        if len(ctrl) > n_fine:
            self.advance(data, ctrl[n_fine:], (first + n_fine) * dt)

    def advance(self, data: mujoco.MjData, ctrl: np.ndarray, t0: float) -> None:
        """len(ctrl) steps at the model's current step from simulated time t0 [s]."""
        _m, d, dt = self.model, data, self.model.opt.timestep
        warn = d.warning[mujoco.mjtWarning.mjWARN_BADQACC]  # a live view: read once a step
        n = ctrl.shape[1]
        for i in range(len(ctrl)):
            d.ctrl[:n] = ctrl[i]
            self.step(d)
            if warn.number:
                self.check(d, t0 + (i + 1) * dt)
        self.check(d, t0 + len(ctrl) * dt)

    def step(self, data: mujoco.MjData) -> None:
        """One step at the model's current step: ``mj_step``, or under a law ``mj_step1`` and
        :meth:`finish`."""
        if self.split:
            mujoco.mj_step1(self.model, data)
            self.finish(data)
        else:
            mujoco.mj_step(self.model, data)

    def finish(self, data: mujoco.MjData) -> None:
        """Complete a law step after ``mj_step1``: ``mj_step2``, or where dt x rate >
        MAX_DAMPING_STEP, n substeps of dt / n with the law re-evaluated at each (its
        velocity stage redone at dt / n first, the damping then unscaled). The model's step
        is restored afterwards."""
        m, d = self.model, data
        dt = m.opt.timestep
        rate = float(d.userdata[U_RATE])
        if rate * dt <= MAX_DAMPING_STEP:
            mujoco.mj_step2(m, d)
            return
        n = math.ceil(rate * dt / MAX_DAMPING_STEP)
        m.opt.timestep = dt / n
        try:
            mujoco.mj_fwdVelocity(m, d)  # the law's forces at the substep
            mujoco.mj_step2(m, d)
            for _ in range(n - 1):
                mujoco.mj_step1(m, d)
                mujoco.mj_step2(m, d)
        finally:
            m.opt.timestep = dt

    def physics_step(self, data: mujoco.MjData) -> None:
        """One step of dm_control's legacy order, from a state after ``mj_step1`` to the next
        one: the refined start as n substeps of dt / n (the command held), the split, then
        ``mj_step1``."""
        m, d, dt = self.model, data, self.dt
        index = int(round(d.time / dt))
        n = self.options.transient_substeps if index < self.transient_steps() else 1
        if n == 1:
            self.finish(d) if self.split else mujoco.mj_step2(m, d)
            mujoco.mj_step1(m, d)
            return
        m.opt.timestep = dt / n
        try:
            mujoco.mj_fwdVelocity(m, d)  # the law's forces at the substep
            for i in range(n):
                self.finish(d) if self.split else mujoco.mj_step2(m, d)
                if i < n - 1:
                    mujoco.mj_step1(m, d)
        finally:
            m.opt.timestep = dt
        mujoco.mj_step1(m, d)

    # -- errors ----------------------------------------------------------------------------------
    def check(self, data: mujoco.MjData, t: float) -> None:
        """Raise SimulationError naming the simulated time t [s] if the state diverged or the
        law stopped (a vertical hull slice)."""
        d = data
        if self.law and d.userdata[U_STATUS] != 0:
            raise SimulationError(self.law_error(d), t)
        for w in _BAD:
            if d.warning[w].number:
                raise SimulationError(f"MuJoCo warning {w.name} (the state diverged)", t)
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise SimulationError("non-finite state (the state diverged)", t)
        if np.abs(d.qvel).max() > MAX_SPEED:
            raise SimulationError(f"a velocity exceeds {MAX_SPEED:g} (the state diverged)", t)

    def law_error(self, data: mujoco.MjData) -> str:
        """The message of the law's status in ``data.userdata``."""
        k = self._kernel
        status = int(data.userdata[U_STATUS])
        if status == k.VERTICAL:
            return (
                f"Euler singularity: slice {int(data.userdata[U_INDEX])} of the hull stands "
                f"vertically (|t x z| = {data.userdata[U_VALUE]:.3g} < {k.VERTICAL_LIMIT:g}), "
                "outside the swimming envelope of the volume water law"
            )
        if status == k.GROUND_VERTICAL:
            return (
                f"Euler singularity: ground contact slice {int(data.userdata[U_INDEX])} "
                f"stands vertically (|t_h| = {data.userdata[U_VALUE]:.3g} < 1e-09), outside "
                "the crawling envelope of the ground law"
            )
        if status == k.UNRESOLVED:
            return (
                "the model's law tables are unresolved: compile it with "
                "softsnake_mj.compile_model or call softsnake_mj.model.prepare(model)"
            )
        return f"the water law stopped with status {status}"

    def require_callback(self) -> None:
        """Raise if the law's callback is no longer MuJoCo's passive callback (another was
        installed since): the model would step with no water at all.

        Raises:
            RuntimeError: the callback was replaced.
        """
        if self.law and not self._kernel.installed():
            raise RuntimeError(
                "mujoco's passive callback was replaced: softsnake's water law would not run "
                "(mujoco.set_mjcb_passive(None) and step again)"
            )
