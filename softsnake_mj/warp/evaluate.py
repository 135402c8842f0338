"""Run a batch of ``Scenario`` objects of the "native" snake on MuJoCo Warp.

:func:`evaluate_batch` is the drop-in batched counterpart of ``softsnake_mj.simulate`` with
``MjcfOptions(water="native")``: the same initial states (``qpos_from_reference``), the same
per-step pressures, the same step count and the same output samples, derived on the host by
the C sampler of ``softsnake_mj.simulate`` (``SnakeModel.sample``) from the float32 states the
device returns, so the Trajectory fields (com, head, tail, backbone, bend, extension, pressure,
skin, skin_force, submerged) mean exactly what they mean there. :func:`run_batch` stops before
the host sampling and returns :class:`WarpRun` objects (the shape of ``softsnake_mj.rollout``'s
``RolloutRun``: ``error``, ``t``, ``samples(start)``), so a sweep samples only its speed window.

Scenarios with equal ``SnakeParams`` and ``WaterParams`` (hence one MJCF) share one device
model, one world each; other parameters run as separate batches one after the other (MuJoCo
Warp can vary some model arrays per world, but a parameter change moves geometry, masses,
tendons and support gains together, so a batch is one compiled model).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np

from custom_model.errors import SimulationError
from custom_model.scenarios import Scenario
from custom_model.stats import realtime_factor
from custom_model.trajectory import Trajectory, output_times

from .. import MjcfOptions, qpos_from_reference, qvel_from_reference
from ..model.controls import pressure_count
from ..simulate import SnakeModel
from ..stats import MujocoStats
from ..water.mode import acting_water
from .batch import WarpBatch

ON_ERROR = ("raise", "return")
WARP_STATS = ("engine", "device", "precision", "nworld", "world")  # metadata["solver"] extras


def gait_controls(scenario: Scenario, times: np.ndarray) -> np.ndarray:
    """Pressures [bar] (len(times), 2n) of the scenario's gait at ``times`` [s], range-checked
    as ``softsnake_mj.simulate`` checks them (``Gait.sampled``, the one rule)."""
    s = scenario
    return s.gait.sampled(times, s.params.n_modules, s.params.max_pressure, s.duration)


@dataclass
class WarpRun:
    """One scenario of a Warp batch.

    Attributes:
        scenario: what ran.
        t: output times [s] (``output_times(duration, rate)``, as ``simulate``).
        error: None, or the divergence (non-finite state or a generalised velocity beyond
            ``MAX_SPEED``) with the simulated time of the first bad step.
        steps: the step count at each output time (0: the initial state).
        qpos, qvel: the state at each output time (T, nq), (T, nv), float32 as on the device.
        controls: the pressures of every step (n_steps + 1, 2n) [bar], row i used by step i.
        stats: ``metadata["solver"]`` without the per-run fields: the batch's stepping wall
            time [s], the options, and engine, device, precision, nworld, world.
    """

    scenario: Scenario
    t: np.ndarray
    error: SimulationError | None
    steps: np.ndarray
    qpos: np.ndarray
    qvel: np.ndarray
    controls: np.ndarray
    stats: dict
    snake: SnakeModel = field(repr=False)

    @property
    def ok(self) -> bool:
        return self.error is None

    def samples(self, start: int = 0) -> dict[str, np.ndarray]:
        """``simulate``'s per-sample outputs at ``t[start:]``, stacked: "com" (T, 3) [m],
        "backbone" (T, R, 3) [m], "skin", "skin_vel", "skin_force" (T, P, 3), "submerged"
        (T, P), "bend" [rad] and "extension" [m] (T, n). About 0.3 ms per sample on the host.

        Raises:
            SimulationError: the run diverged (``error``).
        """
        if self.error is not None:
            raise self.error
        m, d = self.snake.model, self.snake.data
        out = []
        for k in range(start, len(self.t)):
            mujoco.mj_resetData(m, d)
            d.qpos[:], d.qvel[:] = self.qpos[k], self.qvel[k]
            d.time = self.steps[k] * m.opt.timestep
            if self.steps[k] > 0:  # the pressures of the step that led here (not in the state)
                d.ctrl[: self.controls.shape[1]] = self.controls[self.steps[k] - 1]
            out.append(self.snake.sample())
        return {key: np.array([s[key] for s in out]) for key in out[0]}

    def trajectory(self) -> Trajectory:
        """The whole run as ``softsnake_mj.simulate`` returns it (``backend="mujoco"``)."""
        s = self.samples()
        wall, n_steps = self.stats["wall_s"], int(self.steps[-1])
        solver = MujocoStats(
            wall_s=wall,  # the whole batch's stepping time, shared by its worlds
            realtime_factor=realtime_factor(self.scenario.duration, wall),
            n_steps=n_steps,
            timestep=self.stats["timestep"],
            steps_per_s=n_steps / wall if wall > 0 else math.inf,
            links_per_module=self.stats["links_per_module"],
            water=self.stats["water"],
            coupling=self.stats["coupling"],
            integrator=self.stats["integrator"],
            actuation=self.stats["actuation"],
            root=self.stats["root"],
            extra={k: self.stats[k] for k in WARP_STATS},
        ).to_dict()
        return Trajectory(
            t=self.t,
            com=s["com"],
            head=s["backbone"][:, -1].copy(),
            tail=s["backbone"][:, 0].copy(),
            backbone=s["backbone"],
            bend=s["bend"],
            extension=s["extension"],
            pressure=self.controls[self.steps],
            skin=s["skin"],
            skin_force=s["skin_force"],
            submerged=s["submerged"],
            backend="mujoco",
            metadata={"scenario": self.scenario.describe(), "solver": solver},
        )


def run_batch(
    scenarios: Sequence[Scenario],
    options: MjcfOptions | None = None,
    *,
    device: str | None = None,
    output_rate: float | None = None,
) -> list[WarpRun]:
    """Step every scenario on MuJoCo Warp, one world each (any mix of gaits, durations and
    initial states), and return the runs with their states at the output times, unsampled.

    Args:
        scenarios: what to run.
        options: the MuJoCo options; the acting water must be "native" or "none" (the law
            runs as MuJoCo's passive callback, which MuJoCo Warp does not call). Default
            ``MjcfOptions(water="native")``.
        device: warp device ("cpu", "cuda:0"); None: CUDA when present, else CPU.
        output_rate: samples per second overriding each ``scenario.output_rate`` [Hz].

    The start's refinement (``MjcfOptions.transient_substeps``) runs on the device as in
    ``simulate``: the first ``transient_time`` at dt / n.
    """
    options = options or MjcfOptions(water="native")
    for sc in scenarios:
        if acting_water(sc.water, options) == "law":
            raise ValueError(
                f"MjcfOptions.water={options.water!r} cannot run on MuJoCo Warp with "
                f"WaterParams.model={sc.water.model!r} (the law runs as MuJoCo's passive "
                "callback, which Warp does not call); use water='native'"
            )
    groups: dict[tuple[str, str], list[int]] = {}
    for i, sc in enumerate(scenarios):  # the MJCF is a function of (params, water, options)
        groups.setdefault((repr(sc.params), repr(sc.water)), []).append(i)
    runs: list[WarpRun | None] = [None] * len(scenarios)
    for members in groups.values():
        batch = [scenarios[i] for i in members]
        for i, run in zip(members, _run_group(batch, options, device, output_rate), strict=True):
            runs[i] = run
    return runs  # type: ignore[return-value]


def evaluate_batch(
    scenarios: Sequence[Scenario],
    options: MjcfOptions | None = None,
    *,
    device: str | None = None,
    output_rate: float | None = None,
    on_error: str = "raise",
) -> list[Trajectory | SimulationError]:
    """Simulate every scenario on MuJoCo Warp (:func:`run_batch`) and return its Trajectory.

    Args:
        scenarios, options, device, output_rate: as :func:`run_batch`.
        on_error: "raise" (the first diverged world's SimulationError, naming its time [s],
            world and scenario) or "return" (the SimulationError in that world's place).

    Returns:
        One ``Trajectory`` (``backend="mujoco"``, ``metadata["solver"]["engine"] ==
        "mujoco_warp"``) or ``SimulationError`` per scenario, in order.
    """
    if on_error not in ON_ERROR:
        raise ValueError(f"on_error must be one of {ON_ERROR}, got {on_error!r}")
    runs = run_batch(scenarios, options, device=device, output_rate=output_rate)
    if on_error == "raise":
        for run in runs:
            if run.error is not None:
                raise run.error
    return [run.error if run.error is not None else run.trajectory() for run in runs]


def _run_group(
    batch: list[Scenario], options: MjcfOptions, device: str | None, output_rate: float | None
) -> list[WarpRun]:
    """One device model for scenarios of one MJCF: step all worlds to the longest duration
    (a world that ends early holds its last pressures), keep each world's output states."""
    snake = SnakeModel.build(batch[0], options)
    m, n_links = snake.model, options.links_per_module
    dt = m.opt.timestep
    t_outs = [output_times(sc.duration, output_rate or sc.output_rate) for sc in batch]
    steps = [np.rint(t / dt).astype(int) for t in t_outs]
    controls = [
        gait_controls(sc, np.arange(s[-1] + 1) * dt) for sc, s in zip(batch, steps, strict=True)
    ]
    n_steps = max(int(s[-1]) for s in steps)
    ctrl = np.empty((n_steps + 1, len(batch), pressure_count(m)))
    for b, c in enumerate(controls):
        ctrl[:, b] = c[np.minimum(np.arange(n_steps + 1), len(c) - 1)]
    layout = (n_links, options.actuation, options.root)  # the chain's layout (SnakeModel.reset)
    qpos = np.array([qpos_from_reference(sc.q0_array, sc.params, *layout) for sc in batch])
    qvel = np.array(
        [qvel_from_reference(sc.q0_array, sc.qd0_array, sc.params, *layout) for sc in batch]
    )
    engine = WarpBatch(m, snake.data, len(batch), device=device)
    engine.set_state(qpos, qvel)
    start = _RefinedStart(snake, batch, engine, n_steps)
    # The states at every output step of any world, float32 as the device holds them (the
    # initial state too: the device starts from its float32 rounding), (marks, nworld, n).
    marks = np.unique(np.concatenate([[0], *steps]))
    q_at = np.empty((len(marks), len(batch), m.nq), np.float32)
    v_at = np.empty((len(marks), len(batch), m.nv), np.float32)
    q_at[0], v_at[0] = qpos, qvel
    tic = time.perf_counter()
    for k in range(1, len(marks)):
        start.advance(marks[k - 1], marks[k], ctrl)
        q_at[k], v_at[k] = engine.qpos, engine.qvel
    wall = time.perf_counter() - tic
    engine.check_capacity()
    first_bad = start.coarse_steps(engine.first_bad_step)
    stats = {
        "engine": "mujoco_warp",
        "device": engine.device,
        "precision": "float32",
        "nworld": len(batch),
        "wall_s": wall,  # the whole batch's stepping time (not per world)
        "timestep": dt,
        "links_per_module": n_links,
        "water": snake.water,
        "coupling": options.coupling,
        "integrator": options.integrator,
        "actuation": options.actuation,
        "root": options.root,
    }
    runs = []
    for b, sc in enumerate(batch):
        error = None
        if 0 <= first_bad[b] <= steps[b][-1]:
            msg = f"the state diverged (MuJoCo Warp world {b}, scenario {sc.name!r})"
            error = SimulationError(msg, float(first_bad[b]) * dt)  # dt / n in the start
        rows = _rows(np.searchsorted(marks, steps[b]))
        qp, qv = q_at[rows, b], v_at[rows, b]
        stat = dict(stats, world=b)
        runs.append(WarpRun(sc, t_outs[b], error, steps[b], qp, qv, controls[b], stat, snake))
    return runs


class _RefinedStart:
    """The start's refinement on the device, as ``SnakeModel.run_steps`` does it: the first
    ``transient_steps`` steps as ``transient_substeps`` substeps of dt / n each, with the
    pressures at the substeps' own times; then the model's step."""

    def __init__(self, snake: SnakeModel, batch: list[Scenario], engine, n_steps: int) -> None:
        self.engine = engine
        self.dt = snake.model.opt.timestep
        self.n = snake.options.transient_substeps
        self.n_fine = min(snake.stepper.transient_steps(), n_steps)
        times = snake.stepper.substep_times(0, self.n_fine)
        self.fine = np.stack(
            [gait_controls(sc, np.minimum(times, sc.duration)) for sc in batch], axis=1
        )

    def advance(self, a: int, b: int, ctrl: np.ndarray) -> None:
        """Steps a .. b - 1 (in the model's steps); ``ctrl`` the pressures at each step."""
        if a < self.n_fine:
            end = min(b, self.n_fine)
            self.engine.set_timestep(self.dt / self.n)
            self.engine.advance(self.fine[a * self.n : end * self.n])
            self.engine.set_timestep(self.dt)
            a = end
        if b > a:
            self.engine.advance(ctrl[a:b])

    def coarse_steps(self, launched: np.ndarray) -> np.ndarray:
        """Per world, the launched step count (substeps in the start) as a count of the
        model's steps, fractional in the start (-1 stays -1)."""
        fine = self.n_fine * self.n
        out = np.where(launched <= fine, launched / self.n, launched - fine + self.n_fine)
        return np.where(launched < 0, -1, out)


def _rows(index: np.ndarray) -> slice | np.ndarray:
    """A slice where the rows are consecutive (worlds of the batch's longest duration: their
    states are then views of the batch's arrays, not copies), else the index itself."""
    if np.array_equal(index, np.arange(index[0], index[0] + len(index))):
        return slice(int(index[0]), int(index[0]) + len(index))
    return index
