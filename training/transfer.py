"""The transfer check: a learned policy's MuJoCo run replayed open-loop on the reference model.

The MuJoCo episode records the commanded pressures of every control step (held for the step,
as the suite applies them). The reference model then runs ``Gait.from_function`` of that
sequence (the same zero-order hold) with the same robot, pressure lag and initial pressures,
from the same start turned by the same heading (afloat, or at rest on the same ground for the
crawl tasks: the suite's ``start_scenario``), so the two backends see the same input and any
difference is the models' (their water or ground laws, the chain's discretisation). A policy
learnt on the native ground replays on the reference's ground law, the one it has. The report
shows both speeds (along the episode's direction and overall) and both CoM paths.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from custom_model.gaits import Gait
from custom_model.scenarios import Scenario
from custom_model.trajectory import Trajectory

from .policy import PeriodicPolicy
from .search import TrainResult, evaluate


@dataclass
class Transfer:
    """Both backends' runs of one command sequence.

    Attributes:
        t: MuJoCo's control times (T+1,) [s] (the CoM samples; the commands hold between).
        command: commanded pressures (T, 2n) [bar].
        mujoco_com: MuJoCo's CoM path (T+1, 3) [m].
        reference: the reference's trajectory (sampled at the same times).
        direction: the task's world direction [rad] (swim; None for swim_to_target).
        body_length: n L0 [m].
        mujoco_return: the MuJoCo episode's return fraction.
    """

    t: np.ndarray
    command: np.ndarray
    mujoco_com: np.ndarray
    reference: Trajectory
    direction: float | None
    body_length: float
    mujoco_return: float

    def _speed(self, com: np.ndarray) -> tuple[float, float]:
        """(speed along the direction, horizontal speed) over the second half [m/s]."""
        i0 = len(self.t) // 2
        d = com[-1, :2] - com[i0, :2]
        span = self.t[-1] - self.t[i0]
        along = math.nan
        if self.direction is not None:
            along = float(d @ np.array([math.cos(self.direction), math.sin(self.direction)]))
        return along / span, float(np.hypot(*d)) / span

    def summary(self) -> dict:
        """Both speeds on both backends [m/s and body lengths/s] and their ratio."""
        mj_along, mj_speed = self._speed(self.mujoco_com)
        ref_along, ref_speed = self._speed(self.reference.com)
        return {
            "mujoco_speed": mj_speed,
            "reference_speed": ref_speed,
            "mujoco_speed_along": mj_along,
            "reference_speed_along": ref_along,
            "mujoco_body_lengths_per_s": mj_speed / self.body_length,
            "reference_body_lengths_per_s": ref_speed / self.body_length,
            "transfer_ratio": ref_speed / mj_speed if mj_speed > 0 else math.nan,
            "mujoco_return": self.mujoco_return,
            "duration": float(self.t[-1]),
        }


def held(times: np.ndarray, commands: np.ndarray, step: float):
    """f(t): the command of the control step that contains t (zero-order hold) [bar]."""
    last = len(commands) - 1

    def pressures(t: float) -> np.ndarray:
        return commands[min(max(int(math.floor(t / step + 1e-9)), 0), last)]

    return pressures


def reference_scenario(env, record: dict, heading: float) -> Scenario:
    """The reference scenario replaying ``record``'s commands from the task's start (afloat,
    or on the task's ground)."""
    from softsnake_mj.suite.soft_snake import start_scenario

    task = env.task
    params = task.params
    water = env.physics.config.water
    start = start_scenario(params, water, task.ground)
    q0 = np.asarray(start.q0, float)
    q0[3] += heading  # the episode's heading (about the vertical through the tail)
    step = record["control_timestep"]
    duration = len(record["command"]) * step
    gait = Gait.from_function(held(record["t"], record["command"], step), name="learned")
    return Scenario(
        "learned_replay",
        params,
        water,
        gait,
        duration,
        tuple(q0),
        output_rate=1.0 / step,
        p0=tuple(start.initial_pressures),
        ground=task.ground,
    )


def run_transfer(result: TrainResult, *, progress: bool = False, options=None) -> Transfer:
    """Replay ``result.theta`` on MuJoCo (the evaluation seed) and open-loop on the reference."""
    from custom_model.simulate import simulate

    cfg = result.config
    env = cfg.make_env()
    policy = PeriodicPolicy(env.task.params.n_actuators)
    score, record = evaluate(env, policy, result.theta, cfg.seed)
    scenario = reference_scenario(env, record, env.task.heading)
    ref = simulate(scenario, options, progress=progress)
    t = np.concatenate([record["t"], [record["t"][-1] + record["control_timestep"]]])
    n = min(len(t), len(ref.t))
    if n != len(ref.t):
        raise RuntimeError(f"the reference gave {len(ref.t)} samples, MuJoCo {len(t)}")
    return Transfer(
        t=t[:n],
        command=record["command"],
        mujoco_com=record["com"][:n],
        reference=ref,
        direction=record["goal"],
        body_length=env.task.body_length,
        mujoco_return=score,
    )
