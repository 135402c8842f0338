"""Gymnasium environments of the soft snake (the optional extra: ``pip install softsnake[gym]``).

Importing this module registers

    SoftSnake-Swim-v0               the dm_control task ``soft_snake/swim``
    SoftSnake-SwimToTarget-v0       the dm_control task ``soft_snake/swim_to_target``
    SoftSnake-Crawl-v0              the dm_control task ``soft_snake/crawl`` (on the ground)
    SoftSnake-CrawlToTarget-v0      the dm_control task ``soft_snake/crawl_to_target``
    SoftSnake-SwimFlat-v0           the same tasks with one flat float64 ``Box`` observation
    SoftSnake-SwimToTargetFlat-v0   (the dm_control keys concatenated in their order)
    SoftSnake-CrawlFlat-v0
    SoftSnake-CrawlToTargetFlat-v0

so that ``gymnasium.make("SoftSnake-Swim-v0", render_mode="rgb_array")`` works. Each wraps the
dm_control environment of ``softsnake_mj.suite.load`` (same physics, actions, observations and
rewards; see ``softsnake_mj.suite.soft_snake``): actions a float32 ``Box`` [-1, 1] (the
commanded pressures, affinely; ``task_kwargs={"action_units": "bar"}`` for [0, max_pressure]
bar), observations a ``Dict`` of float64 ``Box`` es keyed as the dm_control observations, or
with ``flat=True`` one ``Box``: wrappers that need a ``Box`` (``NormalizeObservation``) take the
flat variant, or ``FlattenObservation`` first (``docs/suite.md``).

Episodes end by time limit: ``truncated`` becomes True at the last step. ``step()`` after the
end (or before the first ``reset()``) raises a RuntimeError before anything is stepped or
reset. A diverging physics (dm_control's ``PhysicsError``) raises :class:`PhysicsDivergence`
naming the simulated time (``on_divergence="raise"``, the default), or, with
``on_divergence="terminate"`` (for ``AsyncVectorEnv``, whose workers die on an exception), ends
the episode with ``terminated=True``, reward 0 and ``info["divergence"]`` the message; either
way ``reset()`` starts a clean episode. ``reset(seed=...)`` reseeds the task's random state;
the same seed gives the same episode, bit for bit. ``render()`` returns an RGB frame (H, W, 3)
uint8 from ``camera`` with the submerged skin points in red (none on dry land; ``RecordVideo``
needs moviepy, installed by the ``gym`` extra).
"""

from __future__ import annotations

from typing import Any

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as exc:  # pragma: no cover - depends on the environment
    raise ImportError(
        "softsnake_mj.gym needs Gymnasium, the optional extra: pip install 'softsnake[gym]'"
    ) from exc

from dm_control.rl.control import PhysicsError

from . import suite
from .render import DEFAULT_SIZE, FrameRenderer, check_size, physics_frame

ENV_IDS = {
    "SoftSnake-Swim-v0": "swim",
    "SoftSnake-SwimToTarget-v0": "swim_to_target",
    "SoftSnake-Crawl-v0": "crawl",
    "SoftSnake-CrawlToTarget-v0": "crawl_to_target",
}
FLAT_ENV_IDS = {
    "SoftSnake-SwimFlat-v0": "swim",
    "SoftSnake-SwimToTargetFlat-v0": "swim_to_target",
    "SoftSnake-CrawlFlat-v0": "crawl",
    "SoftSnake-CrawlToTargetFlat-v0": "crawl_to_target",
}
ON_DIVERGENCE = ("raise", "terminate")


class PhysicsDivergence(RuntimeError):
    """The physics diverged during ``step()``; call ``reset()`` for a new episode."""


def _box(spec) -> spaces.Box:
    shape = tuple(spec.shape)
    lo = getattr(spec, "minimum", -np.inf)
    hi = getattr(spec, "maximum", np.inf)
    return spaces.Box(
        low=np.broadcast_to(lo, shape).astype(np.float64),
        high=np.broadcast_to(hi, shape).astype(np.float64),
        shape=shape,
        dtype=np.float64,
    )


class SoftSnakeEnv(gymnasium.Env):
    """A soft-snake dm_control task as a Gymnasium environment.

    Args:
        task_name: "swim", "swim_to_target", "crawl" or "crawl_to_target".
        render_mode: None or "rgb_array".
        task_kwargs: the task's arguments (``softsnake_mj.suite.load``), e.g. ``time_limit``
            [s], ``law`` "points"|"volume" and ``water`` "law"|"native" (swim tasks),
            ``ground`` "law"|"native" (crawl tasks), ``links_per_module``.
        camera: the camera of ``render()`` (``softsnake_mj.suite.scene.CAMERAS``).
        size: (width, height) of ``render()`` frames [px].
        flat: one flat ``Box`` observation instead of the ``Dict``.
        on_divergence: "raise" (:class:`PhysicsDivergence`) or "terminate" (module docstring).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(
        self,
        task_name: str = "swim",
        render_mode: str | None = None,
        task_kwargs: dict | None = None,
        camera: str = "top",
        size: tuple[int, int] = DEFAULT_SIZE,
        flat: bool = False,
        on_divergence: str = "raise",
    ) -> None:
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(
                f"render_mode must be None or one of {self.metadata['render_modes']}, "
                f"got {render_mode!r}"
            )
        if on_divergence not in ON_DIVERGENCE:
            raise ValueError(f"on_divergence must be one of {ON_DIVERGENCE}, got {on_divergence!r}")
        self.render_mode = render_mode
        self.on_divergence = on_divergence
        self.flat = bool(flat)
        self.dm_env = suite.load(suite.DOMAIN_NAME, task_name, task_kwargs)
        self.camera = camera
        self.size = check_size(size)
        self.metadata = {**self.metadata, "render_fps": 1.0 / self.dm_env.control_timestep()}
        spec = self.dm_env.action_spec()
        self.action_space = spaces.Box(
            low=spec.minimum.astype(np.float32),
            high=spec.maximum.astype(np.float32),
            dtype=np.float32,
        )
        obs_spec = self.dm_env.observation_spec()
        self._keys = list(obs_spec)
        if self.flat:
            size_ = sum(int(np.prod(s.shape)) for s in obs_spec.values())
            self.observation_space = spaces.Box(-np.inf, np.inf, (size_,), np.float64)
        else:
            self.observation_space = spaces.Dict({k: _box(s) for k, s in obs_spec.items()})
        self._renderer: FrameRenderer | None = None
        self._needs_reset = True
        self._last_obs = None

    @property
    def physics(self):
        """The ``softsnake_mj.physics.SnakePhysics`` being stepped."""
        return self.dm_env.physics

    def _observation(self, observation):
        if self.flat:
            return np.concatenate([np.ravel(observation[k]) for k in self._keys]).astype(np.float64)
        return {k: np.asarray(v, np.float64).copy() for k, v in observation.items()}

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        super().reset(seed=seed)
        if seed is not None:
            self.dm_env.task.random.seed(seed)
        time_step = self.dm_env.reset()
        self._needs_reset = False
        self._last_obs = self._observation(time_step.observation)
        return self._last_obs, {"time": self.physics.time()}

    def step(self, action) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        if self._needs_reset:
            # Checked before dm_control sees the action: its step() would start a new,
            # unseeded episode after the last one.
            raise RuntimeError("step() after the episode ended (or before reset()): call reset()")
        try:
            time_step = self.dm_env.step(np.asarray(action, np.float64))
        except PhysicsError as exc:
            self._needs_reset = True
            message = f"the physics diverged at t = {self.physics.time():.4f} s: {exc}"
            if self.on_divergence == "raise":
                raise PhysicsDivergence(message + "; call reset()") from exc
            gymnasium.logger.warn(message)
            info = {"time": self.physics.time(), "divergence": message}
            return self._last_obs, 0.0, True, False, info
        truncated = bool(time_step.last())
        self._needs_reset = truncated
        self._last_obs = self._observation(time_step.observation)
        info = {"time": self.physics.time()}
        return self._last_obs, float(time_step.reward), False, truncated, info

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gymnasium.logger.warn("render() called with render_mode=None; nothing is drawn")
            return None
        if self._renderer is None:
            self._renderer = FrameRenderer(self.physics.model.ptr, self.size, self.camera)
        return physics_frame(self._renderer, self.physics)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self.dm_env.close()


# The swim ids also batch on MuJoCo Warp (the ``warp`` extra, water "native"):
# gymnasium.make_vec(id, num_envs=N, vectorization_mode="vector_entry_point"), docs/warp.md.
VECTOR_ENTRY_POINTS = {"swim": "softsnake_mj.warp.vector_env:make_swim_vector_env"}


def register() -> None:
    """Register ``ENV_IDS`` and ``FLAT_ENV_IDS`` with Gymnasium (done on import; repeated
    calls are no-ops)."""
    for ids, flat in ((ENV_IDS, False), (FLAT_ENV_IDS, True)):
        for env_id, task in ids.items():
            if env_id not in gymnasium.registry:
                gymnasium.register(
                    id=env_id,
                    entry_point="softsnake_mj.gym:SoftSnakeEnv",
                    vector_entry_point=VECTOR_ENTRY_POINTS.get(task),
                    kwargs={"task_name": task, "flat": flat},
                )


register()
