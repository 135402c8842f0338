"""Augmented random search (ARS V1-t, Mania, Guy and Recht 2018) over a :class:`PeriodicPolicy`.

Each iteration draws ``directions`` Gaussian perturbations delta of the parameters, evaluates
theta +- sigma delta on one episode each (antithetic pairs share the task seed, so the pair's
difference measures the perturbation, not the episode), keeps the ``top`` pairs by
max(r+, r-) and steps

    theta <- theta + lr / (top x std(r of the kept)) sum (r+ - r-) delta.

Returns are episode returns over the maximum (the number of control steps: the reward is at
most 1 a step), so 1 is the task's best. The state after every iteration (theta, the random
generator, the learning curve) is written atomically to ``checkpoint.json`` in the run's folder:
a run interrupted at any point resumes from its last finished iteration and gives the same
result as an uninterrupted one.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from custom_model.atomic_io import json_default, write_atomic
from custom_model.params import check_range

from .policy import PeriodicPolicy, wave_theta

CHECKPOINT = "checkpoint.json"
SWIM_TASKS = ("swim", "swim_to_target")  # on water: the law and the water choose it
CRAWL_TASKS = ("crawl", "crawl_to_target")  # on dry ground: the ground chooses it
TASKS = SWIM_TASKS + CRAWL_TASKS


@dataclass(frozen=True)
class TrainConfig:
    """What is learned and how.

    Attributes:
        task: "swim", "swim_to_target" (on water), "crawl" or "crawl_to_target" (on dry
            ground).
        law: the water law of the swim tasks (``WaterParams.model``: "points", "volume").
        water: how MuJoCo executes it (``MjcfOptions.water``: "law", "native").
        ground: how MuJoCo executes the crawl tasks' ground law (``MjcfOptions.ground``:
            "law", "native").
        time_limit: episode length [s].
        iterations: ARS iterations.
        directions: perturbations per iteration (2 episodes each).
        top: the best perturbations kept for the step.
        sigma: perturbation size (parameters are O(1): commands in [-1, 1]).
        lr: step size.
        seed: the search's random generator and the tasks' seeds.
    """

    task: str = "swim"
    law: str = "points"
    water: str = "law"
    ground: str = "law"
    time_limit: float = 10.0
    iterations: int = 20
    directions: int = 4
    top: int = 2
    sigma: float = 0.3
    lr: float = 0.3
    seed: int = 0

    def __post_init__(self) -> None:
        o = "TrainConfig"
        if self.task not in TASKS:
            raise ValueError(f"TrainConfig.task must be one of {TASKS}, got {self.task!r}")
        if self.law not in ("points", "volume"):
            raise ValueError(f"TrainConfig.law must be 'points' or 'volume', got {self.law!r}")
        if self.water not in ("law", "native"):
            raise ValueError(f"TrainConfig.water must be 'law' or 'native', got {self.water!r}")
        if self.ground not in ("law", "native"):
            raise ValueError(f"TrainConfig.ground must be 'law' or 'native', got {self.ground!r}")
        # A field the task would ignore is an error (the defaults aside).
        if self.crawls and (self.law, self.water) != ("points", "law"):
            raise ValueError(
                f"TrainConfig.task={self.task!r} crawls on dry ground: TrainConfig.law and "
                f"TrainConfig.water choose a water (got {self.law!r}, {self.water!r}); "
                "TrainConfig.ground chooses the ground"
            )
        if not self.crawls and self.ground != "law":
            raise ValueError(
                f"TrainConfig.task={self.task!r} swims: TrainConfig.ground={self.ground!r} "
                "chooses the crawl tasks' ground"
            )
        check_range(o, "time_limit", self.time_limit, 0.0, 1e4, low_open=True)
        check_range(o, "iterations", self.iterations, 1, 100000, integer=True)
        check_range(o, "directions", self.directions, 1, 1000, integer=True)
        check_range(o, "top", self.top, 1, self.directions, integer=True)
        check_range(o, "sigma", self.sigma, 0.0, 10.0, low_open=True)
        check_range(o, "lr", self.lr, 0.0, 100.0, low_open=True)
        check_range(o, "seed", self.seed, 0, 2**31 - 1, integer=True)

    @property
    def crawls(self) -> bool:
        """Whether the task is a crawl task (on dry ground)."""
        return self.task in CRAWL_TASKS

    def make_env(self):
        """The dm_control environment of the task (its random state reseeded per episode)."""
        from softsnake_mj import suite

        kwargs = {"time_limit": self.time_limit, "random": self.seed}
        if self.crawls:
            kwargs["ground"] = self.ground
        else:
            kwargs |= {"law": self.law, "water": self.water}
        return suite.load("soft_snake", self.task, task_kwargs=kwargs)


@dataclass
class TrainResult:
    """The learned parameters and the learning curve.

    Attributes:
        config: what was run.
        theta: the parameters after the last iteration.
        curve: per iteration, "return" the new theta's return fraction on the fixed
            evaluation seed (``config.seed``), "centre" the mean of the perturbed pairs (theta's
            return on the iteration's seeds, to O(sigma^2)) and "best" the best perturbation's.
        evaluations: episodes run in all.
    """

    config: TrainConfig
    theta: np.ndarray
    curve: list[dict] = field(default_factory=list)
    evaluations: int = 0
    rng_state: dict | None = None

    def to_json(self) -> str:
        d = asdict(self)
        d["theta"] = self.theta.tolist()
        return json.dumps(d, default=json_default, indent=1)

    @classmethod
    def from_json(cls, text: str) -> TrainResult:
        d = json.loads(text)
        return cls(
            TrainConfig(**d["config"]),
            np.asarray(d["theta"], float),
            d["curve"],
            d["evaluations"],
            d["rng_state"],
        )


def evaluate(env, policy: PeriodicPolicy, theta: np.ndarray, seed: int) -> tuple[float, dict]:
    """Run one episode of ``env`` with task seed ``seed``; returns (return / maximum return,
    the record: times, commanded pressures [bar], CoM path [m])."""
    return run_episode(env, lambda t, obs: policy.action(theta, t, obs), seed)


def run_episode(env, act: Callable, seed: int) -> tuple[float, dict]:
    """One episode of ``env`` (task seed ``seed``) with actions ``act(t, observation)``;
    returns (return / maximum return, the record of :func:`evaluate`)."""
    env.task.random.seed(seed)
    ts = env.reset()
    dt = env.control_timestep()
    times, commands, com = [], [], [env.physics.com_position()]
    total, n = 0.0, 0
    while not ts.last():
        t = env.physics.time()
        u = act(t, ts.observation)
        ts = env.step(u)
        times.append(t)
        commands.append(env.task.actions.to_pressures(u))
        com.append(env.physics.com_position())
        total += ts.reward
        n += 1
    record = {
        "t": np.asarray(times),
        "command": np.asarray(commands),
        "com": np.asarray(com),
        "control_timestep": dt,
        "goal": getattr(env.task, "goal", None),
    }
    return total / n, record


def _checkpoint(folder: Path, result: TrainResult) -> None:
    write_atomic(folder / CHECKPOINT, result.to_json())


def _iteration(env, policy, theta, cfg: TrainConfig, rng: np.random.Generator):
    """One ARS step: (new theta, the curve row, episodes run)."""
    deltas = rng.standard_normal((cfg.directions, policy.size))
    seeds = rng.integers(0, 2**31 - 1, cfg.directions)
    plus = np.empty(cfg.directions)
    minus = np.empty(cfg.directions)
    for i, (delta, seed) in enumerate(zip(deltas, seeds, strict=True)):
        plus[i], _ = evaluate(env, policy, theta + cfg.sigma * delta, int(seed))
        minus[i], _ = evaluate(env, policy, theta - cfg.sigma * delta, int(seed))
    order = np.argsort(-np.maximum(plus, minus))[: cfg.top]
    kept = np.concatenate([plus[order], minus[order]])
    std = float(kept.std()) or 1.0
    step = (plus[order] - minus[order]) @ deltas[order]
    new = theta + cfg.lr / (cfg.top * std) * step
    # The learning curve: the new theta on the fixed evaluation seed (the config's).
    score, _ = evaluate(env, policy, new, cfg.seed)
    row = {
        "return": float(score),
        "centre": float(np.mean((plus + minus) / 2)),  # ~ the return of theta (to O(sigma^2))
        "best": float(np.max(np.maximum(plus, minus))),
    }
    return new, row, 2 * cfg.directions + 1


def train(
    config: TrainConfig, folder: str | Path, *, progress: bool = False, resume: bool = True
) -> TrainResult:
    """Learn ``config.task`` with ARS; checkpoints in ``folder`` (created if needed).

    With ``resume`` and a checkpoint of the same config in ``folder``, continue from it; a
    checkpoint of another config is an error (never silently mixed runs).
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    env = config.make_env()
    policy = PeriodicPolicy(env.task.params.n_actuators)
    path = folder / CHECKPOINT
    rng = np.random.default_rng(config.seed)
    result = TrainResult(config, np.zeros(policy.size))
    if resume and path.exists():
        old = TrainResult.from_json(path.read_text())
        if old.config != config:
            raise ValueError(
                f"{path} holds a run of another configuration ({old.config}); use another "
                "folder or resume=False"
            )
        result = old
        rng.bit_generator.state = old.rng_state
    bar = _Bar(config.iterations, f"train {config.task}", progress)
    try:
        while len(result.curve) < config.iterations:
            theta, row, n = _iteration(env, policy, result.theta, config, rng)
            result.theta = theta
            result.curve.append(row)
            result.evaluations += n
            result.rng_state = rng.bit_generator.state
            _checkpoint(folder, result)
            bar.update(len(result.curve), row["return"])
    finally:
        bar.close()
        env.close()
    return result


class _Bar:
    """A tqdm bar over iterations on a terminal; plain lines every ~10 % otherwise."""

    def __init__(self, total: int, label: str, enabled: bool) -> None:
        from custom_model.progress import is_terminal

        self.total, self.label, self.bar, self.logged = total, label, None, 0
        self.enabled = enabled
        if enabled and is_terminal(sys.stderr):
            from tqdm.auto import tqdm

            self.bar = tqdm(total=total, desc=label, unit="it", leave=False)

    def update(self, done: int, score: float) -> None:
        if self.bar is not None:
            self.bar.n = done
            self.bar.set_postfix(return_frac=f"{score:.3f}")
            return
        if self.enabled:
            tenth = math.floor(10 * done / self.total)
            if tenth > self.logged:
                self.logged = tenth
                print(f"{self.label}: {done}/{self.total} it, return {score:.3f}", file=sys.stderr)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def baseline_waves(config: TrainConfig) -> dict[str, tuple[float, float, float]]:
    """The waves :func:`baselines` runs, name -> (omega [rad/s], delta [rad], actuator phase
    [rad]): the paper's gait 1 and, swimming, its wave at omega = 2 rad/s (the points law's
    target-speed gait); crawling, the paper's gait 2 and the ground's target wave
    (``softsnake_mj.suite.soft_snake.CRAWL_TARGET_GAITS``)."""
    waves = {"gait 1": (0.5, math.pi / 8, math.pi)}
    if not config.crawls:
        return waves | {"gait 1 wave at omega 2": (2.0, math.pi / 8, math.pi)}
    from softsnake_mj.suite.soft_snake import CRAWL_TARGET_GAITS

    return waves | {
        "gait 2": (0.5, math.pi / 3, math.pi),
        "the ground's target wave": CRAWL_TARGET_GAITS[config.ground],
    }


def baselines(config: TrainConfig) -> dict[str, float]:
    """Return fractions on the evaluation seed of uniformly random actions (seeded) and of the
    waves of :func:`baseline_waves`."""
    env = config.make_env()
    policy = PeriodicPolicy(env.task.params.n_actuators)
    rng = np.random.default_rng(config.seed)
    random_actions = run_episode(env, lambda t, o: rng.uniform(-1, 1, policy.n), config.seed)
    out = {"random actions": random_actions[0]}
    for name, (omega, delta, phase) in baseline_waves(config).items():
        theta = wave_theta(policy, omega, delta, phase)
        out[name] = evaluate(env, policy, theta, config.seed)[0]
    env.close()
    return out
