"""``SwimVectorEnv``: the ``swim`` task as a Gymnasium ``VectorEnv`` of MuJoCo Warp worlds.

Every sub-environment is one world of a single :class:`~softsnake_mj.warp.batch.WarpBatch`
(the "native" water: MuJoCo's built-ins, the only water that runs inside Warp's step), stepped
together on the device: 30 Hz control steps of round((1/30) / dt) physics steps, the commanded
pressures held over the step. The task is the dm_control ``soft_snake/swim`` task with
``water="native"`` (``softsnake_mj.suite.soft_snake``), reproduced world by world:

* initial states: drawn by that task's own ``initialize_episode`` (a host dm_control
  environment, one per vector env) from a per-world ``RandomState``; ``reset(seed=s)`` seeds
  world i with s + i (a list seeds each world), as ``SyncVectorEnv`` seeds its copies, so world
  i is the single ``SoftSnake-Swim-v0`` env reset with seed s + i; the reset observation is that
  environment's.
* actions: the task's ``PressureMap`` ([-1, 1] -> [0, max_pressure] bar affinely, or bar);
  out of range or non-finite is a ValueError naming the world.
* pressure lag: MuJoCo Warp runs the actuators' ``filterexact`` dynamics; each world's ``act``
  (the actual pressures) is set to the initial pressures at reset, as the task sets data.act.
* rewards and observations: :mod:`softsnake_mj.suite.swim_measures` on the device states after
  each control step (positions and velocities brought up to date by ``mujoco_warp.step1``, as
  dm_control's step leaves them), float32 states read as float64.
* episodes: round(time_limit / control step) steps, then ``truncated``; a world whose state
  becomes non-finite or faster than ``max_speed`` ends with ``terminated=True``, reward 0, its
  last finite observation and ``info["diverged"]``; the other worlds are not touched.
* autoreset: ``AutoresetMode.NEXT_STEP`` (Gymnasium's default): the step after a world's end
  resets it (its action ignored, reward 0, the reset observation); ``AutoresetMode.DISABLED``:
  stepping an ended world is a RuntimeError, reset it with ``reset(options={"reset_mask": m})``.

Precision: Warp is float32, so a world follows the single (float64 C) env within float32
error (measured in docs/warp.md).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ..model.controls import pressure_count
from ..model.root import joint_addresses
from ..options import MjcfOptions
from ..suite import soft_snake
from ..suite import swim_measures as measures
from .batch import MAX_SPEED, WarpBatch
from .engine import mjw, wp

OBS_KEYS = (
    "joint_positions",
    "joint_velocities",
    "pressures",
    "direction",
    "com_velocity",
    "mean_velocity",
)
AUTORESET_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.DISABLED)


class SwimVectorEnv(VectorEnv):
    """``num_envs`` episodes of the ``swim`` task on one MuJoCo Warp batch (module docstring).

    Args:
        num_envs: number of sub-environments (worlds), >= 1.
        time_limit: episode length [s] (round(time_limit / control step) steps).
        links_per_module, target_speed [body lengths/s], heading_range [rad],
        pressure_time_constant [s], action_units, params, water_params, mjcf_options: as the
            task function ``softsnake_mj.suite.soft_snake.swim`` (water is "native"). The
            start of an episode is refined as the physics refines it
            (``MjcfOptions.transient_substeps``, ``softsnake_mj.stepper``): a control step
            whose first physics steps fall in the refined start of any world takes them as
            substeps in every world (worlds reset out of step with the others, after a
            divergence, refine their neighbours' steps with theirs).
        random: default seed of the first ``reset()`` without a seed (world i: random + i);
            None draws fresh entropy.
        flat: one flat float64 ``Box`` observation (the keys concatenated) instead of a Dict.
        device: warp device ("cpu", "cuda:0"); None: CUDA when present, else CPU.
        max_speed: a |generalised velocity| beyond this ends a world as diverged [m/s, rad/s].
        autoreset_mode: ``AutoresetMode.NEXT_STEP`` or ``AutoresetMode.DISABLED``.
    """

    def __init__(
        self,
        num_envs: int,
        *,
        time_limit: float = soft_snake.DEFAULT_TIME_LIMIT,
        links_per_module: int = MjcfOptions().links_per_module,
        target_speed: float = soft_snake.DEFAULT_TARGET_SPEED,
        heading_range: float = soft_snake.DEFAULT_HEADING_RANGE,
        pressure_time_constant: float = soft_snake.DEFAULT_PRESSURE_TIME_CONSTANT,
        action_units: str = "normalized",
        params=None,
        water_params=None,
        mjcf_options: MjcfOptions | None = None,
        random: int | None = None,
        flat: bool = False,
        device: str | None = None,
        max_speed: float = MAX_SPEED,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
    ) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        mode = AutoresetMode(autoreset_mode)
        if mode not in AUTORESET_MODES:
            raise ValueError(f"autoreset_mode must be one of {AUTORESET_MODES}, got {mode}")
        # The host copy of the task: its physics gives the model, its task the initial states.
        self.dm_env = soft_snake.swim(
            time_limit=time_limit,
            water="native",
            links_per_module=links_per_module,
            target_speed=target_speed,
            heading_range=heading_range,
            pressure_time_constant=pressure_time_constant,
            action_units=action_units,
            params=params,
            water_params=water_params,
            mjcf_options=mjcf_options,
        )
        self.num_envs = num_envs
        self.flat = bool(flat)
        self.default_seed = random
        self.metadata = {"autoreset_mode": mode, "render_modes": []}
        self.render_mode = None
        self._setup_task(time_limit)
        physics = self.dm_env.physics
        self.batch = WarpBatch(
            physics.model.ptr, physics.data.ptr, num_envs, device=device, max_speed=max_speed
        )
        self._setup_spaces()
        self._rng = [np.random.RandomState() for _ in range(num_envs)]
        self._step1_graph = None
        self._needs_reset = np.ones(num_envs, bool)
        self._started = False

    # -- configuration -------------------------------------------------------------------------
    def _setup_task(self, time_limit: float) -> None:
        env, physics = self.dm_env, self.dm_env.physics
        task: soft_snake.Swim = env.task
        self.task = task
        self.control_timestep = float(env.control_timestep())  # s
        self.n_sub_steps = int(round(self.control_timestep / physics.timestep()))
        self.episode_steps = max(1, round(time_limit / self.control_timestep))
        self.stepper = physics.stepper  # the refined start of every episode
        model = physics.model.ptr
        nb = physics.config.params.n_modules * physics.config.options.links_per_module + 1
        slide, hinge = joint_addresses(nb - 1, physics.config.options.root)
        self._qidx = np.stack([slide, hinge], axis=1).reshape(-1)
        self._vidx = self._qidx - 1  # as SnakePhysics.joint_velocities (free joint first)
        self._head = model.body(f"link{nb - 1}").id
        self._tail = model.body("link0").id  # by name: root "middle" renumbers the links
        self._vel_adr = int(model.sensor("com_velocity").adr[0])
        self.nu = pressure_count(model)  # the pressures (model.controls)

    def _setup_spaces(self) -> None:
        lo, hi = self.task.actions.bounds
        self.single_action_space = spaces.Box(lo, hi, (self.nu,), np.float32)
        obs = self.task.get_observation(self.dm_env.physics)
        shapes = {k: np.shape(obs[k]) for k in OBS_KEYS}
        if self.flat:
            size = sum(int(np.prod(s)) for s in shapes.values())
            self.single_observation_space = spaces.Box(-np.inf, np.inf, (size,), np.float64)
        else:
            self.single_observation_space = spaces.Dict(
                {k: spaces.Box(-np.inf, np.inf, s, np.float64) for k, s in shapes.items()}
            )
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)

    # -- reset ---------------------------------------------------------------------------------
    def reset(
        self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Reset every world (or those of ``options["reset_mask"]``); seeds: module docstring."""
        n = self.num_envs
        mask = np.ones(n, bool)
        if options and options.get("reset_mask") is not None:
            mask = np.asarray(options["reset_mask"], bool).reshape(n)
        if not self._started and not mask.all():
            raise RuntimeError("the first reset() must reset every world (no reset_mask)")
        if seed is None and not self._started and self.default_seed is not None:
            seed = self.default_seed
        if seed is not None:
            seeds = [seed + i for i in range(n)] if np.isscalar(seed) else list(seed)
            if len(seeds) != n:
                raise ValueError(f"reset(seed=...) needs {n} seeds, got {len(seeds)}")
            for i in np.flatnonzero(mask):
                self._rng[i] = np.random.RandomState(seeds[i])
        worlds = np.flatnonzero(mask)
        obs, state = self._initial_states(worlds)
        if not self._started:
            self._init_episode_arrays()
            self.batch.set_state(state["qpos"], state["qvel"])
            self.batch.data.act.assign(state["act"].astype(np.float32))
            self._started = True
        else:
            self._write_worlds(worlds, state)
        self._start_episodes(worlds, obs, state)
        return self._batched(self._last_obs), {"time": np.zeros(n), "_time": np.ones(n, bool)}

    def _initial_states(self, worlds: np.ndarray) -> tuple[dict, dict]:
        """The task's initial state of each listed world, drawn from its own RandomState by the
        host dm_control environment (exactly the single env's reset)."""
        env, physics, task = self.dm_env, self.dm_env.physics, self.task
        keys = ("qpos", "qvel", "act", "goal", "com")
        state = {k: [] for k in keys}
        obs = {k: [] for k in OBS_KEYS}
        for i in worlds:
            task.random.set_state(self._rng[i].get_state())
            time_step = env.reset()
            self._rng[i].set_state(task.random.get_state())
            for k in OBS_KEYS:
                obs[k].append(np.asarray(time_step.observation[k], float))
            state["qpos"].append(physics.data.qpos.copy())
            state["qvel"].append(physics.data.qvel.copy())
            state["act"].append(physics.data.act.copy())
            state["goal"].append(task.goal)
            state["com"].append(physics.com_position())
        return {k: np.array(v) for k, v in obs.items()}, {k: np.array(v) for k, v in state.items()}

    def _init_episode_arrays(self) -> None:
        n, nu = self.num_envs, self.nu
        self.goal = np.zeros(n)  # rad, each world's task direction d
        self.mean_speed = np.zeros(n)  # body lengths/s, the averaged speed the reward reads
        self.com = np.zeros((n, 3))  # m, each world's CoM after its last step
        self.episode_step = np.zeros(n, np.int64)
        self._last_command = np.zeros((n, nu))
        self._reset_step = np.zeros(n, np.int64)  # batch step count at each world's reset
        self._last_obs = {k: np.zeros((n, *s.shape)) for k, s in self._dict_space().spaces.items()}

    def _dict_space(self) -> spaces.Dict:
        if not self.flat:
            return self.single_observation_space
        obs = self.task.get_observation(self.dm_env.physics)
        return spaces.Dict({k: spaces.Box(-np.inf, np.inf, np.shape(obs[k])) for k in OBS_KEYS})

    def _start_episodes(self, worlds: np.ndarray, obs: dict, state: dict) -> None:
        for k in OBS_KEYS:
            self._last_obs[k][worlds] = obs[k]
        self.goal[worlds] = state["goal"]
        self.com[worlds] = state["com"]
        self.mean_speed[worlds] = 0.0
        self.episode_step[worlds] = 0
        if len(worlds):  # the commands start at the initial (actual) pressures
            self._last_command[worlds] = self.task.actions.normalized(state["act"])
        self._reset_step[worlds] = self.batch.steps
        self._needs_reset[worlds] = False

    def _write_worlds(self, worlds: np.ndarray, state: dict) -> None:
        """Put the listed worlds' initial states on the device; the other rows are rewritten
        with their own values (a host round trip: Warp arrays are assigned whole)."""
        d = self.batch.data
        for name, rows in (("qpos", state["qpos"]), ("qvel", state["qvel"]), ("act", state["act"])):
            arr = getattr(d, name)
            host = arr.numpy()
            host[worlds] = rows
            arr.assign(host)
        for name in ("qacc_warmstart", "time", "ctrl"):  # as WarpBatch.set_state clears them
            arr = getattr(d, name)
            host = arr.numpy()
            host[worlds] = 0.0
            arr.assign(host)

    # -- step ----------------------------------------------------------------------------------
    def step(self, actions) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One control step of every world: (obs, rewards, terminations, truncations, info)."""
        if not self._started:
            raise RuntimeError("step() before reset(): call reset()")
        pending = self._needs_reset.copy()
        if pending.any() and self.metadata["autoreset_mode"] == AutoresetMode.DISABLED:
            raise RuntimeError(
                f"step() on ended worlds {np.flatnonzero(pending)[:10].tolist()} "
                "(autoreset disabled): reset them with reset(options={'reset_mask': ...})"
            )
        pressures = self._pressures(actions, skip=pending)
        command = self.task.actions.normalized(pressures)
        rate = measures.rate_factors(command - self._last_command)
        self._last_command = command
        self._advance(pressures.astype(np.float32), pending)
        state = self._device_state()
        rewards, diverged = self._measure(state, rate)
        self.episode_step += 1
        diverged &= ~pending
        truncated = (self.episode_step >= self.episode_steps) & ~diverged & ~pending
        rewards[diverged | pending] = 0.0
        live = ~(diverged | pending)
        for k in OBS_KEYS:
            self._last_obs[k][live] = state["obs"][k][live]
        self._needs_reset = diverged | truncated
        if pending.any():  # NEXT_STEP autoreset: these worlds start afresh now
            worlds = np.flatnonzero(pending)
            obs, init = self._initial_states(worlds)
            self._write_worlds(worlds, init)
            self._start_episodes(worlds, obs, init)
        n = self.num_envs
        info = {
            "time": self.episode_step * self.control_timestep,
            "diverged": diverged,
            "_time": np.ones(n, bool),
            "_diverged": np.ones(n, bool),
        }
        terminated = diverged.copy()
        return self._batched(self._last_obs), rewards, terminated, truncated, info

    def _advance(self, pressures: np.ndarray, pending: np.ndarray) -> None:
        """One control step of n_sub physics steps, the commands held: the steps that fall in
        the refined start of any live world (its first ``transient_steps``) as
        ``transient_substeps`` substeps of dt / n, as ``Stepper.physics_step`` takes them."""
        n_sub = self.n_sub_steps
        live = ~pending
        first = int(self.episode_step[live].min()) * n_sub if live.any() else n_sub * 10**6
        fine = int(np.clip(self.stepper.transient_steps() - first, 0, n_sub))
        if fine:
            n, dt = self.stepper.options.transient_substeps, self.batch.timestep
            self.batch.set_timestep(dt / n)
            try:
                self.batch.advance(np.broadcast_to(pressures, (fine * n, *pressures.shape)))
            finally:
                self.batch.set_timestep(dt)
        if n_sub > fine:
            self.batch.advance(np.broadcast_to(pressures, (n_sub - fine, *pressures.shape)))

    def _pressures(self, actions, skip: np.ndarray) -> np.ndarray:
        """Commanded pressures (num_envs, nu) [bar] of the actions, checked as the task's
        ``PressureMap`` checks one (worlds in ``skip`` hold their last command)."""
        a = np.array(actions, float)
        if a.shape != (self.num_envs, self.nu):
            raise ValueError(f"actions must have shape ({self.num_envs}, {self.nu}), got {a.shape}")
        pm = self.task.actions
        lo, hi = pm.bounds
        a[skip] = (self._last_command[skip] + 1.0) / 2.0 * (hi - lo) + lo
        bad = ~np.all(np.isfinite(a) & (a >= lo) & (a <= hi), axis=1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            unit = "" if pm.units == "normalized" else " bar"
            raise ValueError(f"action of world {i} must be in [{lo:g}, {hi:g}]{unit}, got {a[i]}")
        if pm.units == "bar":
            return a
        return 0.5 * (a + 1.0) * pm.max_pressure  # PressureMap.to_pressures

    def _device_state(self) -> dict:
        """Positions and velocities brought up to date on the device (``step1``: kinematics,
        CoM, sensors), read back as float64."""
        b = self.batch
        with wp.ScopedDevice(b.device):
            if wp.get_device().is_cuda:
                if self._step1_graph is None:
                    with wp.ScopedCapture() as capture:
                        mjw.step1(b.model, b.data)
                    self._step1_graph = capture.graph
                wp.capture_launch(self._step1_graph)
            else:
                mjw.step1(b.model, b.data)
        d = b.data
        xpos = d.xpos.numpy()
        return {
            "qpos": d.qpos.numpy().astype(float),
            "qvel": d.qvel.numpy().astype(float),
            "act": d.act.numpy().astype(float),
            "com": d.subtree_com.numpy()[:, 1].astype(float),
            "head": xpos[:, self._head].astype(float),
            "tail": xpos[:, self._tail].astype(float),
            "com_velocity": d.sensordata.numpy()[:, self._vel_adr : self._vel_adr + 3].astype(
                float
            ),
        }

    def _measure(self, s: dict, rate: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rewards and the divergence mask of the step; ``s["obs"]`` gets the observations.
        The arithmetic of ``SoftSnakeTask.after_step``/``get_observation``/``get_reward``."""
        dt = self.n_sub_steps * self.batch.timestep
        finite = np.isfinite(s["qpos"]).all(1) & np.isfinite(s["qvel"]).all(1)
        with np.errstate(invalid="ignore"):
            fast = (np.abs(s["qvel"]) > self.batch.max_speed).any(1)
        diverged = ~finite | fast | (self.batch.first_bad_step > self._reset_step)
        speed = measures.along(self.goal, s["com"] - self.com) / dt / self.task.body_length
        self.mean_speed = measures.averaged_speed(
            self.mean_speed, speed, dt, soft_snake.SPEED_AVERAGING_TIME
        )
        self.com = s["com"]
        rewards = measures.speed_rewards(self.mean_speed, self.task.target_speed) * rate
        body = measures.heading(s["head"], s["tail"])
        s["obs"] = {
            "joint_positions": s["qpos"][:, self._qidx],
            "joint_velocities": s["qvel"][:, self._vidx],
            "pressures": s["act"],
            "direction": measures.direction_observation(self.goal, body),
            "com_velocity": measures.in_task_frame(self.goal, s["com_velocity"]),
            "mean_velocity": self.mean_speed[:, None].copy(),
        }
        return np.nan_to_num(rewards, nan=0.0), diverged

    def _batched(self, obs: dict) -> Any:
        if self.flat:
            return np.concatenate(
                [obs[k].reshape(self.num_envs, -1) for k in OBS_KEYS], axis=1
            ).astype(np.float64)
        return {k: obs[k].copy() for k in OBS_KEYS}

    def close_extras(self, **kwargs: Any) -> None:
        self.batch = None
        self.dm_env.close()


def make_swim_vector_env(
    num_envs: int,
    task_name: str = "swim",
    task_kwargs: dict | None = None,
    flat: bool = False,
    render_mode: str | None = None,
    **kwargs: Any,
) -> SwimVectorEnv:
    """The ``vector_entry_point`` of ``SoftSnake-Swim-v0``/``SoftSnake-SwimFlat-v0``:
    ``gymnasium.make_vec(id, num_envs=N, vectorization_mode="vector_entry_point",
    task_kwargs={...}, device=..., autoreset_mode=...)``. ``task_kwargs`` take the single env's
    keys; ``water`` must be "native" (Warp runs no Python or plugin water)."""
    if task_name != "swim":
        raise ValueError(f"the Warp vector env runs the 'swim' task only, got {task_name!r}")
    if render_mode is not None:
        raise ValueError("the Warp vector env does not render (render_mode must be None)")
    tk = dict(task_kwargs or {})
    water = tk.pop("water", "native")
    if water != "native":
        raise ValueError(
            f"the Warp vector env runs water='native' only (got {water!r}): MuJoCo Warp runs "
            "no passive callbacks, and the law runs as one"
        )
    return SwimVectorEnv(num_envs, flat=flat, **tk, **kwargs)
