"""How each gait of a sweep is simulated: :class:`SweepConfig` (backend, duration, options)."""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass

from compare import backends
from compare.backends import BACKEND_NAMES
from custom_model import scenarios
from custom_model.params import WATER_MODELS, GroundParams, WaterParams
from softsnake_mj.options import MjcfOptions

from .grid import GaitPoint, num

N_PERIODS = 2  # the speed window of SPEC section 6, in gait periods
TERRAINS = ("water", "ground")  # compare.paper.TERRAINS: afloat, or crawling on dry land


@dataclass(frozen=True)
class SweepConfig:
    """How each gait is simulated.

    Attributes:
        backend: a name of ``compare.backends.BACKENDS`` ("reference" or "mujoco").
        periods: simulated gait periods per gait when ``duration`` is None (>= 2: the speed
            window; SPEC's gait studies run 3).
        duration: simulated time [s] for every gait (None: ``periods`` periods of each).
        mj_options: the MuJoCo backend's options (default ``MjcfOptions(water="native")``,
            MuJoCo's own approximation of the law: the cheapest step).
        output_rate: samples per second [Hz] the measures are taken from (SPEC: 30).
        law: the water law of every gait on the backend (``WaterParams.model``: "points", the
            paper's, or "volume", SPEC 4b); part of a row's identity except under "points"
            (the paper's law, the rows' keys without it).
        terrain: "water" (every gait starts afloat, ``scenarios.gait_scenario``) or "ground"
            (it starts at rest on dry land and crawls, ``scenarios.crawl``; the law is then
            "none"); part of a row's identity on the ground.
        ground: the ground's parameters on the ground (None: ``GroundParams()``); part of a
            row's identity where they are not the defaults. Only with ``terrain="ground"``.

    On the ground the MuJoCo options default to ``MjcfOptions(ground="law")`` (the ground law
    at every step, batched as the water's), and options without a ground path get "law".
    """

    backend: str = "mujoco"
    periods: float = 3.0
    duration: float | None = None
    mj_options: MjcfOptions | None = None
    output_rate: float = 30.0
    law: str = "points"
    terrain: str = "water"
    ground: GroundParams | None = None

    def __post_init__(self) -> None:
        if self.terrain not in TERRAINS:
            raise ValueError(f"terrain must be one of {TERRAINS}, got {self.terrain!r}")
        if self.ground is not None and self.terrain != "ground":
            raise ValueError("ground (GroundParams) needs terrain='ground'")
        if self.terrain == "ground":
            if self.law not in ("points", "none"):
                raise ValueError(
                    f"law {self.law!r}: terrain='ground' crawls on dry land (law 'none')"
                )
            object.__setattr__(self, "law", "none")
        if self.law not in WATER_MODELS:
            raise ValueError(f"law must be one of {WATER_MODELS}, got {self.law!r}")
        if self.backend not in BACKEND_NAMES:
            raise ValueError(f"backend must be one of {BACKEND_NAMES}, got {self.backend!r}")
        if not (math.isfinite(self.periods) and N_PERIODS <= self.periods <= 1000):
            raise ValueError(f"periods must be in [{N_PERIODS}, 1000], got {self.periods!r}")
        if self.duration is not None and not (0 < self.duration <= 1e5):
            raise ValueError(f"duration must be in (0, 1e5] s, got {self.duration!r}")
        if not (0 < self.output_rate <= 1e4):
            raise ValueError(f"output_rate must be in (0, 1e4] Hz, got {self.output_rate!r}")
        takes_options = backends.get(self.backend).takes_options
        if takes_options and self.mj_options is None:
            default = MjcfOptions(ground="law") if self.crawling else MjcfOptions(water="native")
            object.__setattr__(self, "mj_options", default)
        if not takes_options:
            object.__setattr__(self, "mj_options", None)
        if self.crawling and self.mj_options is not None:
            if self.mj_options.water == "native":
                raise ValueError(
                    "mj_options: MjcfOptions(water='native') approximates a water law, but "
                    "terrain='ground' is dry land; choose the ground path with "
                    "MjcfOptions(ground='law' or 'native')"
                )
            if self.mj_options.ground is None:
                object.__setattr__(
                    self, "mj_options", dataclasses.replace(self.mj_options, ground="law")
                )

    @property
    def crawling(self) -> bool:
        """Whether the gaits crawl on the ground (``terrain="ground"``)."""
        return self.terrain == "ground"

    @property
    def ground_params(self) -> GroundParams | None:
        """The ground every gait crawls on (None afloat)."""
        return (self.ground or GroundParams()) if self.crawling else None

    @property
    def batched(self) -> bool:
        """True where the local executor runs batched ``mujoco.rollout`` calls: every MuJoCo
        water (the law runs inside MuJoCo's step)."""
        return self.mj_options is not None

    def min_duration(self, point: GaitPoint) -> float:
        """Shortest duration whose output samples span the two-period speed window [s]."""
        return math.ceil(N_PERIODS * point.period * self.output_rate - 1e-6) / self.output_rate

    def duration_for(self, point: GaitPoint) -> float:
        """Simulated time for ``point`` [s]; a ValueError if ``duration`` is too short."""
        need = self.min_duration(point)
        if self.duration is None:
            return max(self.periods * point.period, need)
        if self.duration < need - 1e-9:
            raise ValueError(
                f"duration must be >= {need:.4g} s (two periods of omega={point.omega:g} rad/s "
                f"on the {self.output_rate:g} Hz output grid), got {self.duration:g} s"
            )
        return self.duration

    def options_text(self) -> str:
        """The backend options and the law as stable text (part of every row and its key;
        the law only when it is not "points", the terrain and the ground only on the ground:
        the text of folders of the paper's water keeps its form)."""
        law: dict = {} if self.law == "points" else {"law": self.law}
        if self.crawling:
            law["terrain"] = "ground"
            if self.ground_params != GroundParams():
                law["ground_params"] = dataclasses.asdict(self.ground_params)
        if self.mj_options is None:
            prefix = "".join(f"{k}={v}," for k, v in law.items())
            return f"{prefix}output_rate={num(self.output_rate)}"
        opts = dataclasses.asdict(self.mj_options) | law
        opts["output_rate"] = self.output_rate
        return json.dumps(opts, sort_keys=True, separators=(",", ":"), default=repr)

    def scenario(self, point: GaitPoint) -> scenarios.Scenario:
        """The scenario of ``point``: afloat from the floating equilibrium, or on the ground
        from rest there."""
        water = WaterParams(model=self.law)
        name, duration = point.label or "sweep", self.duration_for(point)
        if self.crawling:
            sc = scenarios.crawl(point.gait(), None, self.ground_params, water, duration, name)
        else:
            sc = scenarios.gait_scenario(name, point.gait(), water=water, duration=duration)
        return dataclasses.replace(sc, output_rate=self.output_rate)
