"""The crawling studies (SPEC 4d): the ground counterpart of the paper's three swimming studies.

On dry land (``WaterParams(model="none")``, the ground ``GroundParams()`` at its defaults), each
study starts at rest on the ground (``custom_model.scenarios.crawl``) and runs for
:data:`CRAWL_PERIODS` gait periods, so that the speed window of SPEC 6 (the last two full
periods, ``custom_model.trajectory.speed_window``) follows one period of settling:

- ``crawl_drop``: the straight unactuated body, lifted :data:`DROP_HEIGHT` above its rest on
  the ground and dropped (it lands in ~0.08 s and rests within ~0.1 s; 2 s run).
- ``crawl_gait1``, ``crawl_gait2``: the paper's two serpentine waves (omega 0.5 rad/s, delta
  pi/8 and pi/3), 37.7 s each.
- ``crawl_fast``: gait 1's wave four times faster, omega 2 rad/s at gait 1's delta pi/8
  **(chosen: only the frequency differs from gait 1, so the pair shows what frequency does to
  a crawl)**, 9.4 s.
- ``crawl_extension``: the extension wave ``Gait(actuator_phase=0.0, delta=pi/3)``, both
  actuators of a module in phase (each module stretches and shortens, no bend), with gait 2's
  delta **(chosen: only the actuator phase differs from gait 2, so the pair shows bending
  against stretching at one wave)**, 37.7 s.
- ``crawl_<wave>_iso`` for each wave: the same with isotropic friction, :data:`ISOTROPIC`
  (mu_forward = mu_backward = mu_lateral = 0.14): what the anisotropy of the snake-skin
  friction contributes to the crawl (nothing tuned: the speeds are what the law gives).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from custom_model import scenarios
from custom_model.gaits import PAPER_GAITS, Gait
from custom_model.params import GroundParams, SnakeParams, WaterParams
from custom_model.scenarios import Scenario

if TYPE_CHECKING:
    from custom_model.trajectory import Trajectory
    from softsnake_mj.options import MjcfOptions

DROP_HEIGHT = 0.03  # m above the rest on the ground: "a few cm", ~0.08 s of fall
DROP_DURATION = 2.0  # s: landed and at rest for the last second (the settled window)
CRAWL_PERIODS = 3  # one period to settle, two for the speed window (SPEC 6)
FAST_OMEGA = 2.0  # rad/s, four times the paper's
ISOTROPIC_MU = 0.14  # the law's mu_backward, between its mu_forward 0.11 and mu_lateral 0.20
ISOTROPIC = GroundParams(mu_forward=ISOTROPIC_MU, mu_backward=ISOTROPIC_MU, mu_lateral=ISOTROPIC_MU)
DRY = WaterParams(model="none")

# The waves crawled, by the study's short name.
WAVES: dict[str, Gait] = {
    "gait1": PAPER_GAITS["gait1"],
    "gait2": PAPER_GAITS["gait2"],
    "fast": dataclasses.replace(PAPER_GAITS["gait1"], omega=FAST_OMEGA, name="fast"),
    "extension": Gait(actuator_phase=0.0, delta=math.pi / 3, name="extension"),
}
PREFIX = "crawl_"
ISO_SUFFIX = "_iso"
CRAWL_STUDIES = (
    f"{PREFIX}drop",
    *(f"{PREFIX}{w}" for w in WAVES),
    *(f"{PREFIX}{w}{ISO_SUFFIX}" for w in WAVES),
)
# The pair whose ranking both MuJoCo paths must keep (as gait 1 against gait 2 afloat).
RANKED = (f"{PREFIX}gait1", f"{PREFIX}gait2")


def is_crawl(name: str) -> bool:
    """Whether ``name`` is one of :data:`CRAWL_STUDIES`."""
    return name in CRAWL_STUDIES


def isotropic(name: str) -> bool:
    """Whether the crawl study ``name`` runs on :data:`ISOTROPIC` friction."""
    return name.endswith(ISO_SUFFIX)


def wave_of(name: str) -> Gait | None:
    """The wave of the crawl study ``name`` (None for the drop)."""
    short = name.removeprefix(PREFIX).removesuffix(ISO_SUFFIX)
    return WAVES.get(short)


def ground_drop(
    params: SnakeParams | None = None,
    ground: GroundParams | None = None,
    duration: float = DROP_DURATION,
    height: float = DROP_HEIGHT,
    name: str = f"{PREFIX}drop",
) -> Scenario:
    """The straight unactuated body at rest on the ground (``scenarios.crawl`` under zero
    pressures), lifted by ``height`` [m] and dropped onto the ground for ``duration`` [s]."""
    params = params or SnakeParams()
    zero = Gait.constant((0.0,) * params.n_actuators, name="unactuated")
    rest = scenarios.crawl(zero, params, ground, DRY, duration, name=name)
    q0 = list(rest.q0)
    q0[2] += height
    return dataclasses.replace(rest, q0=tuple(q0))


def crawl_study(name: str, duration: float | None = None) -> Scenario:
    """The crawl study ``name`` (one of :data:`CRAWL_STUDIES`), optionally for ``duration`` [s]
    instead of its own (3 gait periods, 2 s for the drop).

    Raises:
        ValueError: an unknown name (the message lists the studies).
    """
    if not is_crawl(name):
        raise ValueError(f"unknown crawl study {name!r}; choose one of {list(CRAWL_STUDIES)}")
    ground = ISOTROPIC if isotropic(name) else GroundParams()
    gait = wave_of(name)
    if gait is None:
        return ground_drop(ground=ground, duration=duration or DROP_DURATION, name=name)
    duration = duration or CRAWL_PERIODS * gait.period
    return scenarios.crawl(gait, ground=ground, water=DRY, duration=duration, name=name)


# -- the crawl studies' MuJoCo step -------------------------------------------------------------
# Each MuJoCo path's derived step divided by these in the crawl studies: the smallest such
# subdivision at which a further halving moves the serpentine crawls' speeds by at most 1.4 %
# on that path (docs/ground.md, "The studies' step"). At the derived step, sized for
# stability, each path carries a first-order step error in a slow crawl's net motion (law:
# crawl_fast -7.5 %; native: crawl_fast_iso -17 %), which the studies would charge to the
# models; the refinement keeps the law path's at the derived step in the report.
STUDY_STEP_DIVISIONS = {"law": 2, "native": 4}


def study_options(scenario: Scenario, options: MjcfOptions) -> MjcfOptions:
    """``options`` for the crawl study ``scenario``: where they derive the step, that of their
    ground path (``options.ground``, the law by default) divided by
    :data:`STUDY_STEP_DIVISIONS` (still a divisor of 1/30 s); a step they set is kept."""
    if options.timestep is not None or scenario.ground is None:
        return options
    from softsnake_mj.model import derive_timestep

    dt = derive_timestep(scenario.params, scenario.water, options, scenario.ground)
    steps = round(1.0 / (30.0 * dt)) * STUDY_STEP_DIVISIONS[options.ground or "law"]
    return dataclasses.replace(options, timestep=1.0 / (30.0 * steps))


# -- the step and chain refinement of a crawl ----------------------------------------------------
REFINE_STUDY = f"{PREFIX}fast"  # the fastest wave: the largest slip rates per step
REFINE_FACTORS = (0.5, 0.25)  # the derived step scaled by these
REFINE_LINKS = (20,)  # links per module at the derived step


@dataclass
class RefinementRow:
    """One MuJoCo run of the refinement: its links per module, step [s] and errors (speed
    error as the crawl's verdict takes it, head and CoM RMS [L]); ``error`` for a run that
    diverged."""

    label: str
    links: int
    timestep: float
    speed_error: float = math.nan
    head_rms: float = math.nan
    com_rms: float = math.nan
    wall_s: float = math.nan
    error: str | None = None


@dataclass
class Refinement:
    """The law path's errors on one crawl as its step and its chain are refined."""

    scenario: str
    rows: list[RefinementRow] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"scenario": self.scenario, "rows": [dataclasses.asdict(r) for r in self.rows]}

    def verdict(self) -> str:
        """One sentence: how the speed error moves with the step and with the chain."""
        if not self.rows:
            return "no runs"
        ok = [r for r in self.rows if r.error is None]
        steps = sorted((r for r in ok if r.links == self.rows[0].links), key=lambda r: -r.timestep)
        text = ", ".join(f"{r.speed_error:.3g} at dt = {1e3 * r.timestep:.3g} ms" for r in steps)
        text += f" ({self.rows[0].links} links)"
        chain = [r for r in ok if r.links != self.rows[0].links]
        more = "; ".join(
            f"{r.speed_error:.3g} at {r.links} links (dt = {1e3 * r.timestep:.3g} ms)"
            for r in chain
        )
        return f"{self.scenario} law path speed error {text}" + (f"; {more}" if more else "")


def replace_links(options: MjcfOptions, links: int) -> MjcfOptions:
    """``options`` at ``links`` links per module and the step derived for them."""
    return dataclasses.replace(options, links_per_module=links, timestep=None)


def refinement_runs(
    scenario: Scenario,
    base: MjcfOptions | None = None,
    factors: tuple[float, ...] = REFINE_FACTORS,
    links: tuple[int, ...] = REFINE_LINKS,
) -> list[tuple[RefinementRow, Trajectory | None]]:
    """The law path on ``scenario`` at the derived step (or the base's, where it sets one), at
    that step scaled by ``factors`` (at the base's links per module), at ``links`` links per
    module (their derived step, or the base's) and at both the most links and the smallest
    step: which part of its error the step causes, which the chain, and whether both refined
    together approach the reference. Each row (errors not yet measured) with its run (None
    where it diverged, the row then holding the error); the runs need no reference: the
    ground job runs them in its second process."""
    from softsnake_mj.model import derive_timestep
    from softsnake_mj.options import MjcfOptions

    from . import backends

    base = dataclasses.replace(base or MjcfOptions(), ground="law")
    p, w, g = scenario.params, scenario.water, scenario.ground

    def step_of(n: int) -> float:
        return base.timestep or derive_timestep(p, w, replace_links(base, n), g)

    # (label, links, the options' timestep: None where the default derives it)
    first = "derived step" if base.timestep is None else "the job's step"
    plan = [(first, base.links_per_module, base.timestep)]
    dt0 = step_of(base.links_per_module)
    plan += [(f"step x{f:g}", base.links_per_module, f * dt0) for f in factors]
    plan += [(f"{n} links", n, base.timestep) for n in links]
    if factors and links:
        f, n = min(factors), max(links)
        plan.append((f"{n} links, step x{f:g}", n, f * step_of(n)))
    runs = []
    for label, n, dt in plan:
        options = dataclasses.replace(base, links_per_module=n, timestep=dt)
        row = RefinementRow(label, n, dt or step_of(n))
        mj, row.error, row.wall_s = backends.run_mujoco_or_diverge(scenario, options)
        runs.append((row, mj))
    return runs


def measure_refinement(
    scenario: Scenario,
    reference: Trajectory,
    runs: list[tuple[RefinementRow, Trajectory | None]],
) -> Refinement:
    """The refinement of ``runs`` (:func:`refinement_runs`): each run's speed error, head and
    CoM RMS against ``reference`` as the crawl's verdict takes them."""
    from .metrics import all_metrics

    study = Refinement(scenario.name)
    for row, mj in runs:
        row = dataclasses.replace(row)
        if mj is not None:
            values = {m.name: m.value for m in all_metrics(scenario, reference, mj, "law")}
            row.speed_error = values.get("speed_error", math.nan)
            row.head_rms, row.com_rms = values["head_rms"], values["com_rms"]
        study.rows.append(row)
    return study
