"""Batched MuJoCo runs: several scenarios of one duration in one ``mujoco.rollout`` call.

``rollout(scenarios, options, threads=...)`` steps every scenario exactly as
:func:`softsnake_mj.simulate` does (the same compiled model, initial state, controls, timestep and
step count), but all of them in one call of MuJoCo's multi-threaded ``rollout``, with no Python
in the step loop. Each result keeps the full physics state after every step; its
:meth:`RolloutRun.samples` re-derives ``simulate``'s per-sample outputs (centre of mass, skin
points, water forces, ...) from the stored states at the output times, so the numbers are those
of ``simulate`` bit for bit. Scenarios with equal params and water share one compiled model
(``SnakeModel.sibling``): a batch of gaits or starts compiles once.

Every water runs inside MuJoCo's own step: the law as MuJoCo's compiled passive callback
(:mod:`softsnake_mj.law`), "native" as MuJoCo's built-ins. The start's refinement follows the
stepper's plan (:meth:`softsnake_mj.stepper.Stepper.plan`): a first rollout at the fine step,
continued by a second at the model's step. A batch cannot split a law step (no Python between
MuJoCo's halves of a step): there the kernel scales the points law's support damping to the
limit instead, which the derived step never reaches while the snake floats (a splash can: the
drop then differs from ``simulate`` over the splash; ``softsnake_mj.stepper``).
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np
from mujoco import rollout as mj_rollout

from custom_model.errors import SimulationError
from custom_model.scenarios import Scenario
from custom_model.trajectory import output_times

from .law.tables import U_STATUS
from .model.controls import full_controls, pressure_count
from .options import MjcfOptions
from .simulate import SnakeModel
from .stepper import MAX_SPEED

_SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS


@dataclass
class RolloutRun:
    """One scenario of a batch.

    Attributes:
        scenario: what ran.
        t: the output times of ``simulate`` [s] (``output_times(duration, rate)``).
        error: None, or the divergence (non-finite state or a generalised velocity beyond
            ``MAX_SPEED``) with the simulated time of the first bad step.
        states: the full physics state (``mjSTATE_FULLPHYSICS``) after every step
            (n_steps, n_state); ``states[k]`` follows step k + 1.
        controls: the pressures applied at every step (n_steps, 2 n) [bar].
    """

    scenario: Scenario
    t: np.ndarray
    error: SimulationError | None
    states: np.ndarray
    controls: np.ndarray
    snake: SnakeModel = field(repr=False)

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def output_steps(self) -> np.ndarray:
        """The step after which each output time is sampled (0: the initial state)."""
        return np.rint(self.t / self.snake.model.opt.timestep).astype(int)

    def samples(self, start: int = 0) -> dict[str, np.ndarray]:
        """``simulate``'s per-sample outputs at the output times ``t[start:]``, stacked: "com"
        (T, 3) [m], "backbone" (T, R, 3) [m], "skin", "skin_vel", "skin_force" (T, P, 3),
        "submerged" (T, P), "bend" [rad] and "extension" [m] (T, n).

        Raises:
            SimulationError: the run diverged (``error``).
        """
        if self.error is not None:
            raise self.error
        snake = self.snake
        out = []
        for step in self.output_steps[start:]:
            if step == 0:  # the initial state, as simulate samples it (ctrl still unset)
                snake.reset()
            else:
                mujoco.mj_setState(snake.model, snake.data, self.states[step - 1], _SPEC)
                # not in the state; forces need it (the pressures: model.controls)
                snake.data.ctrl[: self.controls.shape[1]] = self.controls[step - 1]
            out.append(snake.sample())
        return {k: np.array([s[k] for s in out]) for k in out[0]}


def _check(scenarios: Sequence[Scenario], threads: int) -> None:
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"rollout: threads must be an integer >= 1, got {threads!r}")
    if len({s.duration for s in scenarios}) > 1:
        raise ValueError("rollout: scenarios must share one duration; group them first")


def _build(scenarios: Sequence[Scenario], options: MjcfOptions) -> list[SnakeModel]:
    """One snake per scenario; scenarios with equal params and water share one compiled model
    (``SnakeModel.sibling``): the batch's runs only read it."""
    compiled: list[SnakeModel] = []
    out = []
    for sc in scenarios:
        key = (sc.params, sc.water, sc.ground)
        same = (
            s for s in compiled if (s.scenario.params, s.scenario.water, s.scenario.ground) == key
        )
        like = next(same, None)
        if like is None:
            like = SnakeModel.build(sc, options)
            compiled.append(like)
            out.append(like)
        else:
            out.append(like.sibling(sc))
    return out


def _divergence(states: np.ndarray, snake: SnakeModel, init: np.ndarray) -> SimulationError | None:
    """The first step whose state is non-finite or moves faster than MAX_SPEED, as an error
    (the law's own message where it stopped the step: its status at that step's start, the
    initial state ``init`` for the first step)."""
    model = snake.model
    qvel0 = mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_TIME) + mujoco.mj_stateSize(
        model, mujoco.mjtState.mjSTATE_QPOS
    )
    bad = ~np.all(np.isfinite(states), axis=1)
    bad |= np.abs(states[:, qvel0 : qvel0 + model.nv]).max(axis=1) > MAX_SPEED
    if not bad.any():
        return None
    first = int(np.argmax(bad))
    t_bad = (first + 1) * model.opt.timestep
    if snake.stepper.law:  # redo the law at the last good state: why it stopped
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, states[first - 1] if first else init, _SPEC)
        mujoco.mj_forward(model, data)
        if data.userdata[U_STATUS] != 0:
            return SimulationError(snake.stepper.law_error(data), t_bad)
    return SimulationError("the state diverged (rollout)", t_bad)


def _batched(
    snakes: list[SnakeModel],
    datas: list[mujoco.MjData],
    init: np.ndarray,
    ctrl: np.ndarray,
    n_steps: int,
) -> np.ndarray:
    """States after every step (B, n_steps, n_state) under the pressures ``ctrl`` (B, n_steps,
    2 n), in the stepper's phases (``Stepper.plan``): a refined phase's steps as n substeps of
    dt / n (pressures at the substeps' own times, every n-th state kept), then the rest."""
    models = [s.model for s in snakes]
    stepper = snakes[0].stepper
    dt = models[0].opt.timestep
    states = np.empty((len(snakes), n_steps, init.shape[1]))
    done, start = 0, init
    for phase in stepper.plan(n_steps):
        n, k = phase.substeps, phase.steps
        if n == 1:
            phase_ctrl = full_controls(models[0], ctrl[:, done : done + k])
            out, _ = mj_rollout.rollout(models, datas, start, phase_ctrl)
            states[:, done : done + k] = out
        else:
            times = stepper.substep_times(done, k)
            phase_ctrl = np.stack([full_controls(s.model, s.controls(times)) for s in snakes])
            fine_models = [copy.copy(m) for m in models]
            for m in fine_models:
                m.opt.timestep = dt / n
            out, _ = mj_rollout.rollout(fine_models, datas, start, phase_ctrl)
            states[:, done : done + k] = out[:, n - 1 :: n]
        done += k
        start = states[:, done - 1]
    return states


def rollout(
    scenarios: Sequence[Scenario],
    options: MjcfOptions | None = None,
    *,
    threads: int = 2,
    output_rate: float | None = None,
) -> list[RolloutRun]:
    """Run ``scenarios`` (one duration) in one batched ``mujoco.rollout`` call.

    Args:
        scenarios: the runs; they must share the duration (and then the step count).
        options: MuJoCo options of every run (default ``MjcfOptions()``).
        threads: rollout threads (at most one per scenario is used).
        output_rate: samples per second [Hz] (default: each scenario's ``output_rate``).

    Returns:
        One :class:`RolloutRun` per scenario, in order; a diverged run carries its error
        instead of raising, so one bad gait does not lose the others.
    """
    options = options or MjcfOptions()
    if not scenarios:
        return []
    _check(scenarios, threads)
    snakes = _build(scenarios, options)
    snakes[0].stepper.require_callback()
    times = [output_times(s.duration, output_rate or s.output_rate) for s in scenarios]
    m0 = snakes[0].model
    dt = m0.opt.timestep
    if any(s.model.opt.timestep != dt for s in snakes):
        raise ValueError("rollout: the scenarios' models must share one physics timestep")
    n_steps = max(int(np.rint(t[-1] / dt)) for t in times)
    init = np.empty((len(snakes), mujoco.mj_stateSize(m0, _SPEC)))
    ctrl = np.empty((len(snakes), n_steps, pressure_count(m0)))  # the pressures [bar]
    for b, snake in enumerate(snakes):
        mujoco.mj_getState(snake.model, snake.data, init[b], _SPEC)
        ctrl[b] = snake.controls(np.arange(n_steps + 1) * dt)[:n_steps]
    datas = [mujoco.MjData(m0) for _ in range(max(1, min(threads, len(snakes))))]
    states = _batched(snakes, datas, init, ctrl, n_steps)
    runs = zip(scenarios, times, snakes, states, ctrl, init, strict=True)
    return [
        RolloutRun(sc, t, _divergence(x, snake, x0), x, u, snake) for sc, t, snake, x, u, x0 in runs
    ]
