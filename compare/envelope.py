"""The validation envelope: named scenarios well beyond the paper's three studies.

Each :class:`Case` is a name, a group (the dimension of the parameter space it probes) and a
builder of
the :class:`~custom_model.scenarios.Scenario` both backends run. The envelope spans module
counts 1-6, stiffness and damping x0.5 / x2, drag C_D and the support k_w, c_w x0.5 / x2,
omega 0.25-2 rad/s, delta 0-pi, stepped and faded-in starts (``Gait.ramp_time``), smooth random
pressure sequences and drops of other masses and heights; the "ground" group crawls on dry land
(SPEC 4d): the ground law's friction coefficients (x2, isotropic), stiffness k_g (x0.5, x2),
slip speed v_s (x0.5), module counts 2 and 5, omega 2 rad/s and an extension wave. Durations
are 3 gait periods (SPEC 6 measures the speed over the last two), 3 s for a drop (it floats by
~1.5 s) and 8 s for a random sequence (its gait runs the reference's numpy path, ~10x slower than
the compiled wave).

:func:`run_envelope` runs the cases on both backends, for each MuJoCo water mode at its default
``MjcfOptions``, and judges them against ``compare.tolerances.ENVELOPE_TARGETS``; a ground case
runs each mode as its MuJoCo ground path (``MjcfOptions.ground``), judged against
``compare.tolerances.CRAWL_TARGETS``, and on "native" only where the law's friction is isotropic
(MuJoCo's one coefficient: the documented deviation of ``compare.deviations``). :data:`QUICK` and
:data:`GROUND_QUICK` name the subsets the tests use. ``compare.envelope_page`` writes the
report.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from custom_model import scenarios
from custom_model.errors import SimulationError
from custom_model.gaits import PAPER_GAITS, Gait
from custom_model.params import GroundParams, SnakeParams, WaterParams
from custom_model.scenarios import Scenario
from softsnake_mj.options import MjcfOptions

from .backends import MJ_WATERS
from .crawl import DRY, ISOTROPIC
from .metrics import crawl_speed_error, speed_metric_name
from .report import Report, compare_backends, run_reference
from .tolerances import (
    CRAWL_TARGETS,
    ENVELOPE_SPEED_FLOOR,
    ENVELOPE_TARGETS,
    TOLERANCES,
    Tolerance,
)

GROUPS = (
    "paper",
    "modules",
    "mechanics",
    "water",
    "omega",
    "delta",
    "start",
    "random",
    "drop",
    "ground",
)
BASE_OMEGA = 1.0  # rad/s: twice the paper's, so a 3-period case lasts 18.8 s, not 37.7 s
BASE_DELTA = math.pi / 4  # rad: between the paper's pi/8 and pi/3
WAVE_PERIODS = 3  # SPEC 6: speed over the last two periods, one period to settle
DROP_DURATION = 3.0  # s: the paper's drop floats in balance by ~1.5 s
RANDOM_DURATION = 8.0  # s: the numpy reference path (function gaits) costs ~1 s per 1 s


Factors = tuple[tuple[str, float], ...]


@dataclass(frozen=True)
class Case:
    """One scenario of the envelope.

    Attributes:
        name: unique label (the row of the report).
        group: the dimension it probes, one of :data:`GROUPS`.
        build: ``build() -> Scenario`` (the same for both backends).
        note: one line for the report (what differs from the base case).
        mj_params, mj_water, mj_ground: factors ``((field, factor), ...)`` applied to
            MuJoCo's copy of the scenario only (``SnakeParams`` / ``WaterParams`` /
            ``GroundParams`` fields): a planted discrepancy, the way to show that the
            envelope's targets can fail. Empty for every case of :func:`cases`.
        modes: the MuJoCo modes (of ``run_envelope``'s waters) the case runs on; empty: all
            (a ground case with anisotropic friction runs on "law" only).
    """

    name: str
    group: str
    build: Callable[[], Scenario] = field(compare=False)
    note: str = ""
    mj_params: Factors = ()
    mj_water: Factors = ()
    mj_ground: Factors = ()
    modes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.group not in GROUPS:
            raise ValueError(f"Case.group must be one of {GROUPS}, got {self.group!r}")
        bad = [m for m in self.modes if m not in MJ_WATERS]
        if bad:
            raise ValueError(f"Case.modes must be a subset of {MJ_WATERS}, got {self.modes}")

    def runs_on(self, mode: str) -> bool:
        """Whether the case runs on the MuJoCo mode ``mode``."""
        return not self.modes or mode in self.modes

    def scenario(self) -> Scenario:
        """The scenario the reference runs (named after the case)."""
        return dataclasses.replace(self.build(), name=self.name)

    def mj_scenario(self, scenario: Scenario | None = None) -> Scenario | None:
        """MuJoCo's scenario when a discrepancy is planted (``mj_params``/``mj_water``), else
        None (MuJoCo runs :meth:`scenario`)."""
        if not (self.mj_params or self.mj_water or self.mj_ground):
            return None
        sc = scenario or self.scenario()
        params = _scaled(sc.params, self.mj_params)
        water = _scaled(sc.water, self.mj_water)
        ground = _scaled(sc.ground, self.mj_ground) if sc.ground is not None else None
        return dataclasses.replace(sc, params=params, water=water, ground=ground)

    def planted(self, *, params: Factors = (), water: Factors = (), ground: Factors = ()) -> Case:
        """This case with a discrepancy planted in MuJoCo's scenario (e.g. ``water=
        (("drag_coefficient", 1.5),)``, ``ground=(("mu_lateral", 1.5),)``); the name gains a
        ``+planted`` suffix."""
        return dataclasses.replace(
            self,
            name=f"{self.name}+planted",
            mj_params=params,
            mj_water=water,
            mj_ground=ground,
        )


def _scaled(obj, factors: Factors):
    return (
        dataclasses.replace(obj, **{k: getattr(obj, k) * f for k, f in factors}) if factors else obj
    )


# -- builders (module-level, so a Case is cheap to copy and its builder has a name) -------------


def wave_case(
    omega: float = BASE_OMEGA,
    delta: float = BASE_DELTA,
    *,
    amplitude: float = 1.5,
    offset: float = 1.5,
    ramp_time: float = 0.0,
    params: SnakeParams | None = None,
    water: WaterParams | None = None,
    periods: float = WAVE_PERIODS,
) -> Scenario:
    """A serpentine wave from the floating equilibrium (``scenarios.gait_scenario``) for
    ``periods`` periods [rad/s, rad, bar, bar, s]."""
    gait = Gait(amplitude, offset, omega, delta, name="wave", ramp_time=ramp_time)
    return scenarios.gait_scenario("wave", gait, params, water, periods * gait.period)


def paper_case(name: str, ramp_time: float = 0.0) -> Scenario:
    """The paper's gait ``name`` for 3 periods, optionally faded in over ``ramp_time`` [s]."""
    gait = dataclasses.replace(PAPER_GAITS[name], ramp_time=ramp_time)
    return scenarios.gait_scenario(name, gait, duration=WAVE_PERIODS * gait.period)


def drop_case(height: float = scenarios.DROP_HEIGHT, params: SnakeParams | None = None) -> Scenario:
    """The paper's drop from ``height`` [m] for :data:`DROP_DURATION`."""
    return scenarios.drop(params, duration=DROP_DURATION, height=height)


@dataclass(frozen=True)
class SmoothRandomPressures:
    """A seeded smooth random pressure sequence ``f(t) -> 2n pressures`` [bar] within
    [0, max_pressure]: per actuator, the mean pressure plus a sum of ``n_terms`` sines of random
    frequency in [omega_min, omega_max] rad/s and random phase, their amplitudes summing to
    ``fraction`` of the half range, so the signal is C-infinity and never leaves the range.

    It starts at its t = 0 value, from the equilibrium of the mean pressure: a stepped start
    of a random size, as a policy's first action is.
    """

    n_modules: int
    seed: int
    max_pressure: float = 3.0
    fraction: float = 0.9
    n_terms: int = 4
    omega_min: float = 0.3
    omega_max: float = 2.0

    @functools.cached_property
    def _terms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        rng = np.random.default_rng(self.seed)
        shape = (2 * self.n_modules, self.n_terms)
        omega = rng.uniform(self.omega_min, self.omega_max, shape)
        phase = rng.uniform(0.0, 2 * math.pi, shape)
        weight = rng.uniform(0.5, 1.0, shape)
        weight /= weight.sum(axis=1, keepdims=True)
        return omega, phase, weight

    def __call__(self, t: float) -> np.ndarray:
        omega, phase, weight = self._terms
        half = 0.5 * self.max_pressure
        wave = np.sum(weight * np.sin(omega * t + phase), axis=1)
        return half + self.fraction * half * wave


def random_case(n_modules: int, seed: int, duration: float = RANDOM_DURATION) -> Scenario:
    """A smooth random pressure sequence (:class:`SmoothRandomPressures`) on ``n_modules``
    modules, from the floating equilibrium of the mean pressure (all actuators at half the
    range; the sequence's value at t = 0 is stepped on)."""
    params = SnakeParams(n_modules=n_modules)
    signal = SmoothRandomPressures(n_modules, seed, params.max_pressure)
    gait = Gait.from_function(signal, name=f"random{seed}")
    mean = Gait.constant((0.5 * params.max_pressure,) * params.n_actuators)
    start = scenarios.gait_scenario("random", mean, params, duration=duration)
    return dataclasses.replace(start, gait=gait)


def ground_case(
    omega: float = BASE_OMEGA,
    delta: float = BASE_DELTA,
    *,
    actuator_phase: float = math.pi,
    ground: GroundParams | None = None,
    params: SnakeParams | None = None,
    periods: float = WAVE_PERIODS,
) -> Scenario:
    """A wave crawling on dry land from rest on the ground (``scenarios.crawl``) for
    ``periods`` periods [rad/s, rad, rad]; ``ground`` defaults to ``GroundParams()``."""
    gait = Gait(omega=omega, delta=delta, name="crawl", actuator_phase=actuator_phase)
    return scenarios.crawl(gait, params, ground, DRY, periods * gait.period)


def _scale_ground(factors: dict[str, float]) -> GroundParams:
    base = GroundParams()
    return dataclasses.replace(base, **{k: getattr(base, k) * f for k, f in factors.items()})


MU = ("mu_forward", "mu_backward", "mu_lateral")


def _p(**kw: float) -> SnakeParams:
    return SnakeParams(**kw)


def _scale_params(name: str, factor: float) -> SnakeParams:
    base = SnakeParams()
    return dataclasses.replace(base, **{name: getattr(base, name) * factor})


def _scale_water(name: str, factor: float) -> WaterParams:
    base = WaterParams()
    return dataclasses.replace(base, **{name: getattr(base, name) * factor})


P = functools.partial


def cases() -> list[Case]:
    """The full envelope, in report order (34 cases afloat, 10 on the ground)."""
    out = [
        Case("paper_gait1", "paper", P(paper_case, "gait1"), "the paper's gait 1 (omega 0.5)"),
        Case("paper_gait2", "paper", P(paper_case, "gait2"), "the paper's gait 2 (delta pi/3)"),
        Case("base", "modules", P(wave_case), "3 modules, omega 1, delta pi/4, stepped on"),
    ]
    for n in (1, 2, 4, 5, 6):
        build = P(wave_case, params=_p(n_modules=n))
        out.append(Case(f"modules_{n}", "modules", build, f"{n} module(s), else as base"))
    for name, label in (("stiffness", "K"), ("damping", "eta")):
        for f in (0.5, 2.0):
            build = P(wave_case, params=_scale_params(name, f))
            out.append(Case(f"{name}_x{f:g}", "mechanics", build, f"{label} x{f:g}"))
    for name, label in (
        ("drag_coefficient", "C_D"),
        ("support_stiffness", "k_w"),
        ("support_damping", "c_w"),
    ):
        for f in (0.5, 2.0):
            build = P(wave_case, water=_scale_water(name, f))
            short = {"drag_coefficient": "drag", "support_stiffness": "kw"}.get(name, "cw")
            out.append(Case(f"{short}_x{f:g}", "water", build, f"{label} x{f:g}"))
    out += [
        Case("omega_0.25", "omega", P(wave_case, 0.25), "omega 0.25 rad/s (75 s)"),
        Case("omega_2", "omega", P(wave_case, 2.0), "omega 2 rad/s (9.4 s)"),
        Case("delta_0", "delta", P(wave_case, delta=0.0), "delta 0: a standing bend, no swim"),
        Case("delta_pi2", "delta", P(wave_case, delta=math.pi / 2), "delta pi/2"),
        Case("delta_3pi4", "delta", P(wave_case, delta=3 * math.pi / 4), "delta 3pi/4"),
        Case("delta_pi", "delta", P(wave_case, delta=math.pi), "delta pi: alternate, no swim"),
        Case("amplitude_half", "start", P(wave_case, amplitude=0.75), "A 0.75 bar, stepped on"),
        Case("ramp_base", "start", P(wave_case, ramp_time=2.0), "base faded in over 2 s"),
        Case("ramp_gait1", "start", P(paper_case, "gait1", 4.0), "gait 1 faded in over 4 s"),
        Case("ramp_omega2", "start", P(wave_case, 2.0, ramp_time=1.5), "omega 2, 1.5 s fade"),
        Case("random_3", "random", P(random_case, 3, 1), "3 modules, seed 1, 8 s"),
        Case("random_2", "random", P(random_case, 2, 2), "2 modules, seed 2, 8 s"),
        Case("drop_light", "drop", P(drop_case, params=_p(module_mass=0.05)), "mass x0.5"),
        Case("drop_heavy", "drop", P(drop_case, params=_p(module_mass=0.2)), "mass x2"),
        Case("drop_low", "drop", P(drop_case, 0.1), "from 0.1 m"),
        Case("drop_high", "drop", P(drop_case, 0.6), "from 0.6 m"),
    ]
    return out + ground_cases()


LAW_ONLY = ("law",)  # the anisotropic ground cases: native cannot express their friction


def ground_cases() -> list[Case]:
    """The envelope's crawls (group "ground"): the base crawl (omega 1, delta pi/4, the
    ground law's defaults) and one dimension changed at a time."""
    g = "ground"
    iso = ISOTROPIC
    return [
        Case("ground_base", g, P(ground_case), "crawl, omega 1, delta pi/4", modes=LAW_ONLY),
        Case(
            "ground_iso",
            g,
            P(ground_case, ground=iso),
            "isotropic friction (mu 0.14)",
        ),
        Case(
            "ground_mu_x2",
            g,
            P(ground_case, ground=_scale_ground(dict.fromkeys(MU, 2.0))),
            "all three mu x2",
            modes=LAW_ONLY,
        ),
        Case(
            "ground_kg_x0.5",
            g,
            P(ground_case, ground=_scale_ground({"stiffness": 0.5})),
            "k_g x0.5",
            modes=LAW_ONLY,
        ),
        Case(
            "ground_kg_x2",
            g,
            P(ground_case, ground=_scale_ground({"stiffness": 2.0})),
            "k_g x2",
            modes=LAW_ONLY,
        ),
        Case(
            "ground_slip_x0.5",
            g,
            P(ground_case, ground=_scale_ground({"slip_speed": 0.5})),
            "v_s x0.5 (1 mm/s)",
            modes=LAW_ONLY,
        ),
        Case(
            "ground_modules_2",
            g,
            P(ground_case, params=_p(n_modules=2)),
            "2 modules",
            modes=LAW_ONLY,
        ),
        Case(
            "ground_modules_5",
            g,
            P(ground_case, params=_p(n_modules=5)),
            "5 modules",
            modes=LAW_ONLY,
        ),
        Case("ground_omega_2", g, P(ground_case, 2.0), "omega 2 rad/s (9.4 s)", modes=LAW_ONLY),
        Case(
            "ground_extension",
            g,
            P(ground_case, actuator_phase=0.0),
            "extension wave (actuator phase 0)",
            modes=LAW_ONLY,
        ),
    ]


# The subset the tests and ``softsnake validate --quick`` run: a fast wave (speed measured), a
# random sequence and a drop, ~20 s simulated in all; and on the ground (GROUND_QUICK) the fast
# crawl on the law path, 9.4 s.
QUICK = ("omega_2", "random_2", "drop_low")
GROUND_QUICK = ("ground_omega_2",)
TERRAINS = ("all", "water", "ground")  # select's terrain: every case, afloat, on the ground


def select(
    names: Sequence[str] | None = None, *, quick: bool = False, terrain: str = "all"
) -> list[Case]:
    """The cases called ``names`` (all when None; :data:`QUICK` and :data:`GROUND_QUICK`
    when ``quick``), in envelope order, of the ``terrain``: "all", "water" (every group but
    "ground") or "ground".

    Raises:
        ValueError: an unknown name (the message lists the known ones) or terrain.
    """
    if terrain not in TERRAINS:
        raise ValueError(f"terrain must be one of {TERRAINS}, got {terrain!r}")
    every = [
        c for c in cases() if terrain == "all" or (c.group == "ground") == (terrain == "ground")
    ]
    wanted = (*QUICK, *GROUND_QUICK) if quick else names
    if wanted is None:
        return every
    if quick:
        return [c for c in every if c.name in set(wanted)]
    known = {c.name: c for c in every}
    bad = [n for n in wanted if n not in known]
    if bad:
        raise ValueError(f"unknown envelope case(s) {bad}; known: {sorted(known)}")
    return [c for c in every if c.name in set(wanted)]


# -- running and judging ------------------------------------------------------------------------

# The errors of a row: (name, the compare.metrics metric it is read from). "speed_error" is
# derived from the speed metric's two speeds (:func:`speed_error`).
ERRORS = (
    "speed_error",
    "head_rms",
    "com_rms",
    "bend_rms",
    "extension_rms",
    "water_fz_rms",
    "water_fxy_rms",
)


def targets(water: str, ground: bool = False) -> dict[str, Tolerance]:
    """The judged targets of the mode: ``ENVELOPE_TARGETS`` afloat, ``CRAWL_TARGETS`` on the
    ground."""
    return (CRAWL_TARGETS if ground else ENVELOPE_TARGETS).get(water, {})


def target(water: str, error: str, ground: bool = False) -> Tolerance:
    """The target of ``error`` for the water mode (on the ground: the ground path):
    ``ENVELOPE_TARGETS`` (``CRAWL_TARGETS``: speed, head, CoM: the verdict), else the paper
    job's tolerance of that metric (shape and forces: shown, not judged)."""
    return targets(water, ground).get(error) or TOLERANCES[error]


def speed_error(scenario: Scenario, v_reference: float, v_mujoco: float) -> float:
    """|v_mujoco - v_reference| / max(v_reference, floor) [-], the floor
    ``ENVELOPE_SPEED_FLOOR`` body lengths per gait period (on the ground the crawl's floor,
    ``CRAWL_SPEED_FLOOR``: ``compare.metrics.crawl_speed_error``; why: ``compare.tolerances``)."""
    if scenario.ground is not None:
        return crawl_speed_error(scenario, v_reference, v_mujoco)
    length = scenario.params.n_modules * scenario.params.rest_length
    floor = ENVELOPE_SPEED_FLOOR * length / scenario.gait.period
    return abs(v_mujoco - v_reference) / max(v_reference, floor)


@dataclass(frozen=True)
class Row:
    """One case on one MuJoCo water mode.

    Attributes:
        case, group, note: the :class:`Case`.
        water: the MuJoCo water mode (``MjcfOptions.water``).
        errors: {error: value} for :data:`ERRORS`; None where it does not apply (no speed for
            a drop or a random sequence) or the run failed.
        speeds: {"reference": m/s, "mujoco": m/s} (empty without a speed).
        verdict: {error: passed} for the envelope targets that apply.
        wall: wall seconds {"reference": s, "mujoco": s} (the reference's is shared by the
            water modes: computed once).
        realtime_factor: MuJoCo's simulated / wall seconds of the stepping (solver metadata).
        failure: why the MuJoCo run failed (a divergence), else None.
    """

    case: str
    group: str
    note: str
    water: str
    errors: dict[str, float | None]
    speeds: dict[str, float]
    verdict: dict[str, bool]
    wall: dict[str, float]
    realtime_factor: float
    failure: str | None = None

    @property
    def passed(self) -> bool:
        return self.failure is None and all(self.verdict.values())

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"passed": self.passed}


def judge(case: Case, water: str, report: Report) -> Row:
    """The row of a finished cross-validation ``report`` of ``case``."""
    values = {m.name: m.value for m in report.metrics}
    errors: dict[str, float | None] = {e: values.get(e) for e in ERRORS}
    speeds = {}
    speed = next((m for m in report.metrics if m.name == speed_metric_name(report.scenario)), None)
    if speed is not None:
        speeds = {"reference": speed.reference, "mujoco": speed.mujoco}
        errors["speed_error"] = speed_error(report.scenario, speed.reference, speed.mujoco)
    ground = report.scenario.ground is not None
    verdict = {
        e: bool(math.isfinite(v) and target(water, e, ground).passes(v))
        for e, v in errors.items()
        if v is not None and e in targets(water, ground)
    }
    # The stepping's own factor (solver metadata), as compare.tradeoff reports it; else the
    # whole run's (model build and sampling included).
    rtf = report.mujoco.metadata.get("solver", {}).get("realtime_factor")
    if rtf is None:
        wall = report.wall.get("mujoco")
        rtf = report.scenario.duration / wall if wall else math.nan
    return Row(
        case.name, case.group, case.note, water, errors, speeds, verdict, report.wall, float(rtf)
    )


def summarise(rows: Sequence[Row], water: str | None = None) -> dict:
    """Per error: the worst and median value over the rows that have it, how many meet the
    target, of how many; and the count of rows passing every target (``water``: the rows'
    mode, of the first row when None; a mode may have no rows, its cases all ground cases it
    does not run)."""
    out: dict = {"cases": len(rows), "passed": sum(r.passed for r in rows)}
    if water is None:
        water = rows[0].water if rows else "law"
    for e in ERRORS:
        have = [r for r in rows if r.errors.get(e) is not None]
        vals = [r.errors[e] for r in have]
        tol = target(water, e)  # afloat and on the ground the judged targets are alike
        out[e] = {
            "worst": float(np.max(vals)) if vals else None,
            "median": float(np.median(vals)) if vals else None,
            "within": sum(target(water, e, r.group == "ground").passes(r.errors[e]) for r in have),
            "of": len(vals),
            "target": tol.hi,
            "judged": e in ENVELOPE_TARGETS.get(water, {}),
        }
    return out


@dataclass
class Envelope:
    """Rows of every case on every water mode, with the options they ran at."""

    rows: list[Row]
    options: dict[str, MjcfOptions]

    @property
    def waters(self) -> tuple[str, ...]:
        return tuple(self.options)

    def rows_of(self, water: str) -> list[Row]:
        return [r for r in self.rows if r.water == water]

    @property
    def summary(self) -> dict[str, dict]:
        return {w: summarise(self.rows_of(w), w) for w in self.waters}

    @property
    def passed(self) -> bool:
        return bool(self.rows) and all(r.passed for r in self.rows)

    def to_dict(self) -> dict:
        targets = {w: {e: dataclasses.asdict(target(w, e)) for e in ERRORS} for w in self.waters}
        return {
            "passed": self.passed,
            "options": {w: dataclasses.asdict(o) for w, o in self.options.items()},
            "targets": targets,
            "speed_floor_body_lengths_per_period": ENVELOPE_SPEED_FLOOR,
            "summary": self.summary,
            "rows": [r.to_dict() for r in self.rows],
        }


def failed_row(case: Case, water: str, exc: SimulationError, wall: dict[str, float]) -> Row:
    """The row of a MuJoCo run that diverged: every target failed."""
    verdict = {e: False for e in targets(water, case.group == "ground")}
    errors = dict.fromkeys(ERRORS)
    return Row(
        case.name, case.group, case.note, water, errors, {}, verdict, wall, math.nan, str(exc)
    )


def ground_options(options: MjcfOptions, mode: str) -> MjcfOptions:
    """``options`` of the water mode ``mode`` for a dry-land crawl: the same mode as the
    MuJoCo ground path (``MjcfOptions.ground``), no water to execute."""
    return dataclasses.replace(options, water="law", native=None, ground=mode)


def run_envelope(
    selected: Sequence[Case],
    waters: Sequence[str] = MJ_WATERS,
    *,
    options: dict[str, MjcfOptions] | None = None,
    log: Callable[[str], None] | None = None,
) -> Envelope:
    """Run every case on the reference once and on MuJoCo per water mode, and judge them.

    Args:
        selected: the cases (:func:`cases`, :func:`select`).
        waters: MuJoCo waters ("law", "native").
        options: MuJoCo options per water mode (default: ``MjcfOptions(water=w)``, the
            defaults of the day: the envelope is measured, never tuned).
        log: called with one progress line per run (e.g. ``print``).
    """
    opts = {w: (options or {}).get(w) or MjcfOptions(water=w) for w in waters}
    rows = []
    for i, case in enumerate(selected, 1):
        if not any(case.runs_on(w) for w in opts):
            continue
        scenario = case.scenario()
        reference, wall_ref = run_reference(scenario)
        for w, base in opts.items():
            if not case.runs_on(w):
                continue
            opt = ground_options(base, w) if scenario.ground is not None else base
            try:
                rep = compare_backends(
                    scenario, opt, reference=reference, mj_scenario=case.mj_scenario(scenario)
                )
                rep.wall["reference"] = wall_ref
                row = judge(case, w, rep)
            except SimulationError as exc:
                row = failed_row(case, w, exc, {"reference": wall_ref})
            rows.append(row)
            if log:
                verdict = "PASS" if row.passed else "FAIL"
                err = row.errors
                speed = "-" if err["speed_error"] is None else f"{err['speed_error']:.3f}"
                path = "-" if err["head_rms"] is None else f"{err['head_rms']:.4f}"
                log(
                    f"[{i}/{len(selected)}] {case.name}/{w}: {verdict} speed err {speed}, "
                    f"head rms {path} L, {row.realtime_factor:.1f}x real time"
                    + (f" ({row.failure})" if row.failure else "")
                )
    return Envelope(rows, opts)
