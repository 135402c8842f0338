"""The ``soft_snake`` domain: the pneumatic snake swimming on water, or crawling on dry ground,
as dm_control tasks.

Tasks (``TASKS``; derivations and measured figures in ``docs/suite.md``):
    swim: swim along a direction d drawn per episode and observed by the policy. Reward: the
        CoM speed along d, averaged over the last SPEED_AVERAGING_TIME (an exponential moving
        average of the displacement per control step), in body lengths per second, through
        dm_control's linear ``rewards.tolerance`` from 0 at rest to 1 at ``target_speed``;
        times the pressure-rate factor below.
    swim_to_target: bring the head into a target disc (radius ``TARGET_RADIUS``) on the water,
        ``target_distance`` from the initial head in any direction. Reward: 1 within the disc,
        elsewhere the averaged speed of approach (the CoM-to-target distance's decrease) in
        body lengths per second through the same tolerance; times the pressure-rate factor.
    crawl, crawl_to_target: the same two tasks on dry land (``WaterParams(model="none")``) on
        a ground (SPEC 4d, ``GroundParams``; ``ground`` "law", the ground law inside every
        physics step, or "native", MuJoCo's contacts approximating it), started at rest on
        it, the target disc on the ground; the same rewards with the ground's target speed.

Why these rewards (measured, ``docs/suite.md``): an instantaneous speed, clipped at 0, pays
any wiggle (a uniformly random policy earns 60 % of such a ``swim``'s maximum); averaged,
oscillations cancel. The rate factor 1 - mean(|u_t - u_(t-1)|) / 2 (u the normalised
commands) costs a random policy a third and a 15 Hz bang-bang command everything: the jerky
actuation that swam 90 times gait 1 is not what the real actuators can do. The targets come from
gaits that swim well, per water (``TARGET_SPEEDS``): the steady speed of the fastest serpentine
wave of SPEC 5 (1.5 +- 1.5 bar, omega <= 1 / tau = 5 rad/s, the valves' corner frequency) on that
water with the default lag. The waters differ by a factor 30 (5.6 mm/s on "points" and "native",
168 mm/s on "volume", whose light skin friction C_t = 0.02 lets a body slide along its axis): one
target for all saturated the volume water's reward at 5 % of what its gaits reach, and a random
policy's rectified jitter of the averaged speed earned 13-19 % of the maximum there. On the
ground the same sweep, serpentine and extension waves (``Gait.actuator_phase`` pi and 0), sets
the crawl tasks' targets per ground: the ground law's fastest wave crawls 57.9 mm/s
(serpentine, omega = 5 rad/s, delta = pi/3; the best extension wave 11.8 mm/s).

Pressure dynamics: the tasks run with the actuator lag of SPEC 4c,
``pressure_time_constant`` = DEFAULT_PRESSURE_TIME_CONSTANT (0.2 s) unless told otherwise:
McKibben actuators fed through solenoid valves and a metre or more of thin tubing fill with
time constants of 0.05-0.3 s; a command can then no longer switch a pressure within one control
step (``docs/suite.md``). The paper's studies keep tau = 0.

Actions (:mod:`.actions`): 2n commands in [-1, 1] (``action_units="normalized"``, the
benchmarking tasks' range), pressure = (u + 1) / 2 max_pressure; ``action_units="bar"`` takes
the pressures [bar]. Out of range or non-finite: ``ValueError``, nothing is clipped silently.

Observations (float64): ``joint_positions``, ``joint_velocities`` of the chain (slides [m],
hinges [rad], the free joint excluded), ``pressures`` the actual (lagging) actuator pressures
[bar], ``direction`` (cos, sin) of the task direction (swim: d; swim_to_target: CoM to target)
from the body's heading (tail to head, horizontal), ``com_velocity`` [m/s] in the task frame
(x along the direction, y left, z up), ``mean_velocity`` the averaged speed the reward reads
[body lengths/s] and, for the *_to_target tasks, ``to_target`` [m] in the head frame. The crawl
tasks add ``normal_force``, the ground's normal force on each module [N] (n,): which modules
bear weight and so can push on the ground (friction is at most mu N), which the joints do not
show; the law's contacts are sampled for it once per control step (cheap beside the 37
physics steps; ``docs/suite.md``).

Initial state: the floating equilibrium (on the ground: the rest on it) at the mean pressure of
the paper's gaits (1.5 bar on every actuator, straight and at rest, :func:`start_scenario`),
turned about the vertical by a heading drawn uniformly from [-pi, pi]; swim's (crawl's) d is
that heading plus an offset uniform in [-heading_range, heading_range]; the commanded and
actual pressures start at the mean. Control step 1/30 s =
round((1/30) / dt) physics steps; episodes last round(time_limit / control step) steps.
"""

from __future__ import annotations

import collections
import dataclasses
import functools
import math
import warnings

import numpy as np
from dm_control.rl import control
from dm_control.suite import base

from custom_model import scenarios
from custom_model.gaits import GAIT1
from custom_model.params import GroundParams, SnakeParams, WaterParams, check_range
from custom_model.scenarios import Scenario, gait_scenario

from ..model import qpos_from_reference
from ..model.controls import pressure_count
from ..options import MjcfOptions
from ..physics import SnakePhysics
from .actions import PressureMap
from .scene import TARGET_RADIUS
from .swim_measures import (
    along,
    averaged_speed,
    direction_observation,
    heading,
    in_task_frame,
    rate_factors,
    speed_rewards,
)

DOMAIN_NAME = "soft_snake"
CONTROL_TIMESTEP = 1.0 / 30.0  # s, the paper's 30 Hz
DEFAULT_TIME_LIMIT = 30.0  # s, as the suite's swimmer
DEFAULT_PRESSURE_TIME_CONSTANT = 0.2  # s, valve + tubing lag of the actuators (docstring)
# The crawl tasks' "law" in TARGET_SPEEDS: SPEC 4d's ground law on dry land, beside the waters'.
GROUND_LAW = "ground"
# body lengths/s (n L0 = 0.45 m): the fastest wave's steady speed at the default lag and
# MjcfOptions(), rounded down (docs/suite.md, "Target speeds"). Swimming, per (law, water):
# the points law's omega = 2 rad/s, delta = pi/8 serpentine wave's 5.6 mm/s (native 5.8 mm/s:
# the same target, its approximation); the volume law's omega = 5 rad/s, delta = pi/2 wave's
# 168 mm/s (native 144 mm/s). Crawling on dry land, per (GROUND_LAW, ground), ground the
# MjcfOptions.ground executing the law: the ground law's omega = 5 rad/s, delta = pi/3
# serpentine wave's 57.9 mm/s; the native ground's omega = 5 rad/s, delta = pi/2 serpentine
# wave's 72.8 mm/s (docs/suite.md, "Crawling on the ground").
TARGET_SPEEDS = {
    ("points", "law"): 0.012,
    ("points", "native"): 0.012,
    ("volume", "law"): 0.37,
    ("volume", "native"): 0.32,
    (GROUND_LAW, "law"): 0.12,
    (GROUND_LAW, "native"): 0.16,
}
# (omega [rad/s], delta [rad]) of the serpentine wave each law's target is measured from (tests
# replay it); the crawl tasks' per ground as (omega, delta, actuator phase [rad]) (SPEC 5's
# Gait.actuator_phase: pi bends, 0 extends).
TARGET_GAITS = {"points": (2.0, math.pi / 8), "volume": (5.0, math.pi / 2)}
CRAWL_TARGET_GAITS = {"law": (5.0, math.pi / 3, math.pi), "native": (5.0, math.pi / 2, math.pi)}
DEFAULT_TARGET_SPEED = TARGET_SPEEDS[("points", "law")]  # body lengths/s
SPEED_AVERAGING_TIME = 1.0  # s, time constant of the averaged speed the rewards read
DEFAULT_HEADING_RANGE = math.pi / 6  # rad, swim's direction offset from the initial heading
DEFAULT_TARGET_DISTANCE = (0.1, 0.3)  # m from the initial head
DEFAULT_CRAWL_TARGET_DISTANCE = (0.5, 1.5)  # m from the initial head (crawl_to_target)
LAWS = ("points", "volume")  # WaterParams.model values the tasks swim in
WATERS = ("law", "native")  # MjcfOptions.water
GROUNDS = ("law", "native")  # MjcfOptions.ground: how the crawl tasks execute the ground law
DRY = WaterParams(model="none")  # the crawl tasks' water: none (dry land)
# Deprecated single words: water="points" or "volume" named the law executed at every step.
WATER_ALIASES = {"points": ("points", "law"), "volume": ("volume", "law")}


def start_qpos(physics: SnakePhysics, q: np.ndarray) -> np.ndarray:
    """qpos of the reference coordinates q on ``physics``' chain, in the layout its options
    give it (links per module, ``MjcfOptions.actuation`` and ``root``)."""
    o = physics.config.options
    return qpos_from_reference(q, physics.config.params, o.links_per_module, o.actuation, o.root)


@functools.lru_cache(maxsize=32)  # a pure function of frozen inputs; a statics solve each
def start_scenario(
    params: SnakeParams, water: WaterParams, ground: GroundParams | None = None
) -> Scenario:
    """The reference scenario whose q0 and P(0) every episode starts from (before its heading):
    straight and at rest under the gaits' mean pressure (1.5 bar), afloat
    (``scenarios.gait_scenario``, the paper's gait studies' start) or, with a ``ground``, on it
    (``scenarios.crawl``, ``statics.rest_equilibrium``). The suite's tasks and the reference
    replay of a learned policy (``training.transfer``) share it."""
    if ground is None:
        return gait_scenario("start", GAIT1, params, water, 1.0)
    return scenarios.crawl(GAIT1, params, ground, water, 1.0, name="start")


def target_speed_for(law: str, water: str, target_speed: float | None = None) -> float:
    """The task's target speed [body lengths/s]: ``target_speed`` if given, else the law's and
    water's (``TARGET_SPEEDS``: what the fastest wave swims there, so the reward saturates
    where good gaits do, not where one law's gaits happen to)."""
    if (law, water) not in TARGET_SPEEDS:
        raise ValueError(
            f"soft_snake (law, water) must be one of {list(TARGET_SPEEDS)}, got {(law, water)!r}"
        )
    return TARGET_SPEEDS[(law, water)] if target_speed is None else float(target_speed)


def speed_reward(speed: float, target_speed: float) -> float:
    """0 at rest (or backwards), linear to 1 at ``target_speed`` and above (same units)."""
    return float(speed_rewards(speed, target_speed))


def rate_factor(du: np.ndarray) -> float:
    """1 - mean(|du| / 2) in [0, 1]: du the change of the normalised commands in a step."""
    return float(rate_factors(du))


class SoftSnakeTask(base.Task):
    """Shared by both tasks: initial state, actions, the averaged speed, the observations.

    Subclasses give :meth:`direction` (the world angle the task rewards motion along) and
    :meth:`progress` (the displacement that counts, per control step) [m]. With a ``ground``
    (the crawl tasks) the episode starts at rest on it and the observations add the ground's
    normal force per module.
    """

    def __init__(
        self,
        params: SnakeParams,
        water: WaterParams,
        target_speed: float,
        action_units: str = "normalized",
        random=None,
        ground: GroundParams | None = None,
    ) -> None:
        check_range(type(self).__name__, "target_speed", target_speed, 0.0, 10.0, low_open=True)
        super().__init__(random=random)
        self._params = params
        self.ground = ground
        self.target_speed = float(target_speed)
        self.actions = PressureMap(params.n_actuators, params.max_pressure, action_units)
        # The same start as the paper's gait studies (statics of the reference model).
        start = start_scenario(params, water, ground)
        self._q0 = start.q0_array
        self._p0 = start.initial_pressures
        self.body_length = params.n_modules * params.rest_length  # m, unactuated
        self.heading = 0.0  # rad, the initial body heading of the episode
        self.mean_speed = 0.0  # the averaged speed [body lengths/s]
        self._last_command = self.actions.normalized(self._p0)
        self._rate = 1.0
        self._last_com = np.zeros(3)
        self._last_time = 0.0

    @property
    def params(self) -> SnakeParams:
        """The robot's parameters."""
        return self._params

    def action_spec(self, physics: SnakePhysics):
        count = pressure_count(physics.model.ptr)  # the pressures (model.controls)
        names = [physics.model.id2name(i, "actuator") for i in range(count)]
        return self.actions.spec(names)

    def action_from_pressures(self, pressures: np.ndarray) -> np.ndarray:
        """The action commanding ``pressures`` [bar] (for gait policies)."""
        return self.actions.from_pressures(pressures)

    # -- episode -------------------------------------------------------------------------------
    def initialize_episode(self, physics: SnakePhysics) -> None:
        self.heading = float(self.random.uniform(-math.pi, math.pi))
        self.draw_task(physics)
        q = self._q0.copy()
        q[3] += self.heading
        physics.data.qpos[:] = start_qpos(physics, q)
        physics.data.qvel[:] = 0.0
        physics.set_control(self._p0)
        if physics.model.na:  # the pressure lag's states (MuJoCo resets them to 0)
            physics.data.act[:] = self._p0
        physics.forward()
        self.mean_speed = 0.0
        self._last_command = self.actions.normalized(self._p0)
        self._rate = 1.0
        self._last_com = physics.com_position()
        self._last_time = physics.data.time
        super().initialize_episode(physics)

    def draw_task(self, physics: SnakePhysics) -> None:
        """Draw the episode's task from ``self.random`` (after the heading)."""

    def before_step(self, action, physics: SnakePhysics) -> None:
        pressures = self.actions.to_pressures(action)
        command = self.actions.normalized(pressures)
        self._rate = rate_factor(command - self._last_command)
        self._last_command = command
        physics.set_control(pressures)

    def after_step(self, physics: SnakePhysics) -> None:
        com = physics.com_position()
        dt = physics.data.time - self._last_time
        self._last_time = physics.data.time
        if dt > 0:
            speed = self.progress(physics, self._last_com, com) / dt / self.body_length
            self.mean_speed = float(
                averaged_speed(self.mean_speed, speed, dt, SPEED_AVERAGING_TIME)
            )
        self._last_com = com
        super().after_step(physics)

    # -- what subclasses define ----------------------------------------------------------------
    def direction(self, physics: SnakePhysics) -> float:
        """World angle of the task direction [rad] from +x."""
        raise NotImplementedError

    def progress(self, physics: SnakePhysics, com0: np.ndarray, com1: np.ndarray) -> float:
        """The displacement that counts from CoM com0 to com1 [m]."""
        raise NotImplementedError

    # -- observations --------------------------------------------------------------------------
    def body_heading(self, physics: SnakePhysics) -> float:
        """World angle of the tail-to-head direction in the horizontal plane [rad]."""
        head, _ = physics.head_frame()
        return float(heading(head, physics.named.data.xpos["link0"]))  # by name: any root

    def get_observation(self, physics: SnakePhysics) -> collections.OrderedDict:
        angle = self.direction(physics)
        obs = collections.OrderedDict()
        obs["joint_positions"] = physics.joint_positions()
        obs["joint_velocities"] = physics.joint_velocities()
        obs["pressures"] = physics.data.act.copy() if physics.model.na else physics.pressures()
        obs["direction"] = direction_observation(angle, self.body_heading(physics))
        obs["com_velocity"] = in_task_frame(angle, physics.com_velocity())
        obs["mean_velocity"] = np.array([self.mean_speed])
        if self.ground is not None:
            obs["normal_force"] = physics.module_normal_forces()
        return obs

    def get_reward(self, physics: SnakePhysics) -> float:
        return speed_reward(self.mean_speed, self.target_speed) * self._rate


class Swim(SoftSnakeTask):
    """Swim along the episode's direction d (observed) as fast as ``target_speed`` [BL/s]."""

    def __init__(
        self, params, water, heading_range, target_speed, action_units, random=None, ground=None
    ):
        check_range(type(self).__name__, "heading_range", heading_range, 0.0, math.pi)
        super().__init__(params, water, target_speed, action_units, random=random, ground=ground)
        self.heading_range = float(heading_range)
        self.goal = 0.0  # rad, the world direction d

    def draw_task(self, physics: SnakePhysics) -> None:
        r = self.heading_range
        self.goal = self.heading + float(self.random.uniform(-r, r))

    def direction(self, physics: SnakePhysics) -> float:
        return self.goal

    def progress(self, physics, com0, com1) -> float:
        return float(along(self.goal, com1 - com0))


class SwimToTarget(SoftSnakeTask):
    """Bring the head into the target disc (radius ``TARGET_RADIUS``) on the water."""

    def __init__(
        self, params, water, target_distance, target_speed, action_units, random=None, ground=None
    ):
        lo, hi = (float(v) for v in target_distance)
        name = type(self).__name__
        check_range(name, "target_distance[0]", lo, TARGET_RADIUS, 10.0)
        check_range(name, "target_distance[1]", hi, lo, 10.0)
        super().__init__(params, water, target_speed, action_units, random=random, ground=ground)
        self.target_distance = (lo, hi)
        self._target = np.zeros(2)

    def draw_task(self, physics: SnakePhysics) -> None:
        # The head of the turned start, from the tail (at the origin) along the heading.
        q = self._q0.copy()
        q[3] += self.heading
        physics.data.qpos[:] = start_qpos(physics, q)
        physics.forward()
        head, _ = physics.head_frame()
        dist = self.random.uniform(*self.target_distance)
        angle = self.random.uniform(-math.pi, math.pi)
        self._target = head[:2] + dist * np.array([math.cos(angle), math.sin(angle)])
        physics.named.data.mocap_pos["target", "x"] = self._target[0]
        physics.named.data.mocap_pos["target", "y"] = self._target[1]

    @staticmethod
    def target(physics: SnakePhysics) -> np.ndarray:
        """Centre of the target disc (3,) [m], on the water surface (dry: on the ground)."""
        return physics.named.data.mocap_pos["target"].copy()

    def to_target(self, physics: SnakePhysics) -> np.ndarray:
        """Head-to-target vector in the head frame (3,) [m]."""
        head, rot = physics.head_frame()
        return rot.T @ (self.target(physics) - head)

    def target_distance_now(self, physics: SnakePhysics) -> float:
        """Horizontal head-to-target distance [m] (the target lies on the water or ground)."""
        head, _ = physics.head_frame()
        return float(np.hypot(*(self.target(physics)[:2] - head[:2])))

    def direction(self, physics: SnakePhysics) -> float:
        d = self.target(physics)[:2] - physics.com_position()[:2]
        return math.atan2(d[1], d[0])

    def progress(self, physics, com0, com1) -> float:
        goal = self.target(physics)[:2]
        return float(np.hypot(*(goal - com0[:2])) - np.hypot(*(goal - com1[:2])))

    def get_observation(self, physics: SnakePhysics) -> collections.OrderedDict:
        obs = super().get_observation(physics)
        obs["to_target"] = self.to_target(physics)
        return obs

    def get_reward(self, physics: SnakePhysics) -> float:
        if self.target_distance_now(physics) <= TARGET_RADIUS:
            return self._rate
        return super().get_reward(physics)


class Crawl(Swim):
    """Crawl on the ground along the episode's direction d (observed) as fast as
    ``target_speed`` [BL/s]: :class:`Swim` on dry land (``DRY``), started at rest on
    ``ground``."""

    def __init__(self, params, ground, heading_range, target_speed, action_units, random=None):
        super().__init__(
            params, DRY, heading_range, target_speed, action_units, random=random, ground=ground
        )


class CrawlToTarget(SwimToTarget):
    """Bring the head into the target disc (radius ``TARGET_RADIUS``) on the ground:
    :class:`SwimToTarget` on dry land (``DRY``), started at rest on ``ground``."""

    def __init__(self, params, ground, target_distance, target_speed, action_units, random=None):
        super().__init__(
            params, DRY, target_distance, target_speed, action_units, random=random, ground=ground
        )


def _environment(
    physics: SnakePhysics, task: SoftSnakeTask, time_limit: float, environment_kwargs
) -> control.Environment:
    check_range("soft_snake", "time_limit", time_limit, 0.0, 1e5, low_open=True)
    kwargs = dict(environment_kwargs or {})
    if "time_limit" in kwargs:
        raise ValueError("pass time_limit to the task function, not in environment_kwargs")
    if "control_timestep" in kwargs:
        n_sub = control.compute_n_steps(kwargs["control_timestep"], physics.timestep())
    else:
        n_sub = kwargs.setdefault(
            "n_sub_steps", max(1, round(CONTROL_TIMESTEP / physics.timestep()))
        )
    step = n_sub * physics.timestep()
    # dm_control ends an episode after ceil(time_limit / control step) steps, one too many
    # when the step is a hair under 1/30 s (the MJCF stores 12 digits): ask for a limit half
    # a step short of round(time_limit / control step) steps, which it then ends at.
    n_steps = max(1, round(time_limit / step))
    return control.Environment(physics, task, time_limit=(n_steps - 0.5) * step, **kwargs)


def law_and_water(law: str, water: str) -> tuple[str, str]:
    """The task's (law, water); the deprecated single words ``water="points"`` or
    ``"volume"`` (the law executed at every step) are accepted with a DeprecationWarning.

    Raises:
        ValueError: an unknown law or water, or an old word beside a law that contradicts it.
    """
    if water in WATER_ALIASES:
        old_law, water_now = WATER_ALIASES[water]
        if law not in ("points", old_law):
            raise ValueError(
                f"soft_snake water={water!r} names the law {old_law!r}, but law={law!r}"
            )
        warnings.warn(
            f"soft_snake water={water!r} is now law={old_law!r}, water={water_now!r}",
            DeprecationWarning,
            stacklevel=3,
        )
        law, water = old_law, water_now
    if law not in LAWS:
        raise ValueError(f"soft_snake law must be one of {LAWS}, got {law!r}")
    if water not in WATERS:
        raise ValueError(f"soft_snake water must be one of {WATERS}, got {water!r}")
    return law, water


def _lagged(params: SnakeParams | None, pressure_time_constant: float) -> SnakeParams:
    """``params`` (default ``SnakeParams()``) with the task's pressure lag [s]."""
    params = params or SnakeParams()
    check_range("soft_snake", "pressure_time_constant", pressure_time_constant, 0.0, 100.0)
    return dataclasses.replace(params, pressure_time_constant=float(pressure_time_constant))


def configure(
    law: str,
    water: str,
    links_per_module: int | None,
    params: SnakeParams | None,
    water_params: WaterParams | None,
    pressure_time_constant: float,
    target: bool,
    mjcf_options: MjcfOptions | None = None,
) -> tuple[SnakeParams, WaterParams, SnakePhysics]:
    """The robot (with the task's pressure lag), the water and the compiled physics.

    ``law`` is ``WaterParams.model`` ("points", "volume"), ``water`` ``MjcfOptions.water``
    ("law": the law itself at every physics step; "native": MuJoCo's approximation of it).
    ``mjcf_options`` (e.g. ``MjcfOptions.fast()``) gives every other field of the model; its
    ``links_per_module`` is replaced by the one given (None: the options', else
    ``MjcfOptions()``'s).

    Raises:
        ValueError: ``water_params`` of another law than ``law``, or ``mjcf_options`` of
            another water than ``water`` (both fields named).
    """
    params = _lagged(params, pressure_time_constant)
    if water_params is None:
        water_params = WaterParams(model=law)
    elif water_params.model != law:
        raise ValueError(
            f"soft_snake law={law!r} but water_params has WaterParams.model={water_params.model!r}"
        )
    if mjcf_options is not None and mjcf_options.water != water:
        raise ValueError(
            f"soft_snake water={water!r} but mjcf_options has MjcfOptions.water="
            f"{mjcf_options.water!r}"
        )
    base = mjcf_options or MjcfOptions(water=water)
    if links_per_module is not None:
        base = dataclasses.replace(base, links_per_module=links_per_module)
    physics = SnakePhysics.build(params, water_params, base, target=target)
    return params, water_params, physics


def configure_ground(
    ground: str,
    links_per_module: int | None,
    params: SnakeParams | None,
    ground_params: GroundParams | None,
    pressure_time_constant: float,
    target: bool,
    mjcf_options: MjcfOptions | None = None,
) -> tuple[SnakeParams, GroundParams, SnakePhysics]:
    """The robot (with the task's pressure lag), the ground and the compiled physics of a
    crawl task: dry land (``DRY``) with ``ground_params`` (default ``GroundParams()``).

    ``ground`` is ``MjcfOptions.ground`` ("law": the ground law of SPEC 4d at every physics
    step; "native": MuJoCo's soft contacts of the tubes approximating it);
    ``mjcf_options`` gives every other field (its ``ground`` None or ``ground``), its
    ``links_per_module`` replaced by the one given.

    Raises:
        ValueError: an unknown ground, ``mjcf_options`` of another ground, or of the native
            water (there is no water to approximate; both fields named).
    """
    if ground not in GROUNDS:
        raise ValueError(f"soft_snake ground must be one of {GROUNDS}, got {ground!r}")
    params = _lagged(params, pressure_time_constant)
    ground_params = ground_params or GroundParams()
    if not isinstance(ground_params, GroundParams):
        kind = type(ground_params).__name__
        raise ValueError(f"soft_snake ground_params must be a GroundParams, got {kind}")
    if mjcf_options is not None and mjcf_options.ground not in (None, ground):
        raise ValueError(
            f"soft_snake ground={ground!r} but mjcf_options has MjcfOptions.ground="
            f"{mjcf_options.ground!r}"
        )
    base = dataclasses.replace(mjcf_options or MjcfOptions(), ground=ground)
    if links_per_module is not None:
        base = dataclasses.replace(base, links_per_module=links_per_module)
    physics = SnakePhysics.build(params, DRY, base, ground=ground_params, target=target)
    return params, ground_params, physics


def swim(
    time_limit: float = DEFAULT_TIME_LIMIT,
    random=None,
    law: str = "points",
    water: str = "law",
    links_per_module: int | None = None,
    target_speed: float | None = None,
    heading_range: float = DEFAULT_HEADING_RANGE,
    pressure_time_constant: float = DEFAULT_PRESSURE_TIME_CONSTANT,
    action_units: str = "normalized",
    params: SnakeParams | None = None,
    water_params: WaterParams | None = None,
    environment_kwargs: dict | None = None,
    mjcf_options: MjcfOptions | None = None,
) -> control.Environment:
    """The ``swim`` task (module docstring); ``random`` seeds the heading and direction;
    ``law`` ("points", "volume") and ``water`` ("law", "native") as :func:`configure`;
    ``target_speed`` [body lengths/s] (None: the law's and water's, ``TARGET_SPEEDS``);
    ``pressure_time_constant`` [s] replaces ``params``' own; ``links_per_module`` (default
    ``MjcfOptions()``'s) and ``mjcf_options`` choose the model."""
    law, water = law_and_water(law, water)
    params, water_params, physics = configure(
        law, water, links_per_module, params, water_params, pressure_time_constant,
        target=False, mjcf_options=mjcf_options,
    )  # fmt: skip
    speed = target_speed_for(law, water, target_speed)
    task = Swim(params, water_params, heading_range, speed, action_units, random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


def swim_to_target(
    time_limit: float = DEFAULT_TIME_LIMIT,
    random=None,
    law: str = "points",
    water: str = "law",
    links_per_module: int | None = None,
    target_distance: tuple[float, float] = DEFAULT_TARGET_DISTANCE,
    target_speed: float | None = None,
    pressure_time_constant: float = DEFAULT_PRESSURE_TIME_CONSTANT,
    action_units: str = "normalized",
    params: SnakeParams | None = None,
    water_params: WaterParams | None = None,
    environment_kwargs: dict | None = None,
    mjcf_options: MjcfOptions | None = None,
) -> control.Environment:
    """The ``swim_to_target`` task; ``random`` seeds the heading and the target;
    ``target_speed`` as for :func:`swim` (the approach speed's)."""
    law, water = law_and_water(law, water)
    params, water_params, physics = configure(
        law, water, links_per_module, params, water_params, pressure_time_constant,
        target=True, mjcf_options=mjcf_options,
    )  # fmt: skip
    speed = target_speed_for(law, water, target_speed)
    task = SwimToTarget(params, water_params, target_distance, speed, action_units, random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


def crawl(
    time_limit: float = DEFAULT_TIME_LIMIT,
    random=None,
    ground: str = "law",
    links_per_module: int | None = None,
    target_speed: float | None = None,
    heading_range: float = DEFAULT_HEADING_RANGE,
    pressure_time_constant: float = DEFAULT_PRESSURE_TIME_CONSTANT,
    action_units: str = "normalized",
    params: SnakeParams | None = None,
    ground_params: GroundParams | None = None,
    environment_kwargs: dict | None = None,
    mjcf_options: MjcfOptions | None = None,
) -> control.Environment:
    """The ``crawl`` task (module docstring): :func:`swim`'s task on dry land, started at rest
    on the ground; ``ground`` ("law", "native") and ``ground_params`` as
    :func:`configure_ground`; ``target_speed`` [body lengths/s] (None: the ground's,
    ``TARGET_SPEEDS[(GROUND_LAW, ground)]``); the rest as :func:`swim`."""
    params, ground_params, physics = configure_ground(
        ground, links_per_module, params, ground_params, pressure_time_constant,
        target=False, mjcf_options=mjcf_options,
    )  # fmt: skip
    speed = target_speed_for(GROUND_LAW, ground, target_speed)
    task = Crawl(params, ground_params, heading_range, speed, action_units, random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


def crawl_to_target(
    time_limit: float = DEFAULT_TIME_LIMIT,
    random=None,
    ground: str = "law",
    links_per_module: int | None = None,
    target_distance: tuple[float, float] = DEFAULT_CRAWL_TARGET_DISTANCE,
    target_speed: float | None = None,
    pressure_time_constant: float = DEFAULT_PRESSURE_TIME_CONSTANT,
    action_units: str = "normalized",
    params: SnakeParams | None = None,
    ground_params: GroundParams | None = None,
    environment_kwargs: dict | None = None,
    mjcf_options: MjcfOptions | None = None,
) -> control.Environment:
    """The ``crawl_to_target`` task: :func:`swim_to_target`'s task on dry land, the target
    disc on the ground ``target_distance`` [m] (default DEFAULT_CRAWL_TARGET_DISTANCE) from
    the initial head; the rest as :func:`crawl`."""
    params, ground_params, physics = configure_ground(
        ground, links_per_module, params, ground_params, pressure_time_constant,
        target=True, mjcf_options=mjcf_options,
    )  # fmt: skip
    speed = target_speed_for(GROUND_LAW, ground, target_speed)
    task = CrawlToTarget(params, ground_params, target_distance, speed, action_units, random)
    return _environment(physics, task, time_limit, environment_kwargs)


TASKS = {
    "swim": swim,
    "swim_to_target": swim_to_target,
    "crawl": crawl,
    "crawl_to_target": crawl_to_target,
}
