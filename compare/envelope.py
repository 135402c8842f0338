"""The validation envelope: named scenarios well beyond the paper's three studies.

Each :class:`Case` is a name, a group (the dimension of the parameter space it probes) and a
builder of
the :class:`~custom_model.scenarios.Scenario` both backends run. The envelope spans module
counts 1-6, stiffness and damping x0.5 / x2, drag C_D and the support k_w, c_w x0.5 / x2,
omega 0.25-2 rad/s, delta 0-pi, stepped and faded-in starts (``Gait.ramp_time``), smooth random
pressure sequences and drops of other masses and heights. Durations are 3 gait periods (SPEC 6
measures the speed over the last two), 3 s for a drop (it floats by ~1.5 s) and 8 s for a random
sequence (its gait runs the reference's numpy path, ~10x slower than the compiled wave).

:func:`run_envelope` runs the cases on both backends, for each MuJoCo water mode at its default
``MjcfOptions``, and judges them against ``compare.tolerances.ENVELOPE_TARGETS``; :data:`QUICK`
names the subset the tests use. ``compare.envelope_page`` writes the report.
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
from custom_model.params import SnakeParams, WaterParams
from custom_model.scenarios import Scenario
from softsnake_mj.options import MjcfOptions

from .backends import MJ_WATERS
from .metrics import speed_metric_name
from .report import Report, compare_backends, run_reference
from .tolerances import ENVELOPE_SPEED_FLOOR, ENVELOPE_TARGETS, TOLERANCES, Tolerance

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
        mj_params, mj_water: factors ``((field, factor), ...)`` applied to MuJoCo's copy of
            the scenario only (``SnakeParams`` / ``WaterParams`` fields): a planted
            discrepancy, the way to show that the envelope's targets can fail. Empty for every
            case of :func:`cases`.
    """

    name: str
    group: str
    build: Callable[[], Scenario] = field(compare=False)
    note: str = ""
    mj_params: Factors = ()
    mj_water: Factors = ()

    def __post_init__(self) -> None:
        if self.group not in GROUPS:
            raise ValueError(f"Case.group must be one of {GROUPS}, got {self.group!r}")

    def scenario(self) -> Scenario:
        """The scenario the reference runs (named after the case)."""
        return dataclasses.replace(self.build(), name=self.name)

    def mj_scenario(self, scenario: Scenario | None = None) -> Scenario | None:
        """MuJoCo's scenario when a discrepancy is planted (``mj_params``/``mj_water``), else
        None (MuJoCo runs :meth:`scenario`)."""
        if not (self.mj_params or self.mj_water):
            return None
        sc = scenario or self.scenario()
        params = _scaled(sc.params, self.mj_params)
        water = _scaled(sc.water, self.mj_water)
        return dataclasses.replace(sc, params=params, water=water)

    def planted(self, *, params: Factors = (), water: Factors = ()) -> Case:
        """This case with a discrepancy planted in MuJoCo's scenario (e.g. ``water=
        (("drag_coefficient", 1.5),)``); the name gains a ``+planted`` suffix."""
        return dataclasses.replace(
            self, name=f"{self.name}+planted", mj_params=params, mj_water=water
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
    """The full envelope, in report order (34 cases)."""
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
    return out


# The subset the tests and ``softsnake validate --quick`` run: a fast wave (speed measured), a
# random sequence and a drop, ~20 s simulated in all.
QUICK = ("omega_2", "random_2", "drop_low")


def select(names: Sequence[str] | None = None, *, quick: bool = False) -> list[Case]:
    """The cases called ``names`` (all when None; :data:`QUICK` when ``quick``), in envelope
    order.

    Raises:
        ValueError: an unknown name (the message lists the known ones).
    """
    every = cases()
    wanted = QUICK if quick else names
    if wanted is None:
        return every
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


def target(water: str, error: str) -> Tolerance:
    """The target of ``error`` for the water mode: ``ENVELOPE_TARGETS`` (speed, head, CoM: the
    verdict), else the paper job's tolerance of that metric (shape and forces: shown, not
    judged)."""
    return ENVELOPE_TARGETS.get(water, {}).get(error) or TOLERANCES[error]


def speed_error(scenario: Scenario, v_reference: float, v_mujoco: float) -> float:
    """|v_mujoco - v_reference| / max(v_reference, floor) [-], the floor
    ``ENVELOPE_SPEED_FLOOR`` body lengths per gait period (why: ``compare.tolerances``)."""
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
    verdict = {
        e: bool(math.isfinite(v) and target(water, e).passes(v))
        for e, v in errors.items()
        if v is not None and e in ENVELOPE_TARGETS.get(water, {})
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


def summarise(rows: Sequence[Row]) -> dict:
    """Per error: the worst and median value over the rows that have it, how many meet the
    target, of how many; and the count of rows passing every target."""
    out: dict = {"cases": len(rows), "passed": sum(r.passed for r in rows)}
    water = rows[0].water if rows else ""
    for e in ERRORS:
        vals = [r.errors[e] for r in rows if r.errors.get(e) is not None]
        tol = target(water, e)
        out[e] = {
            "worst": float(np.max(vals)) if vals else None,
            "median": float(np.median(vals)) if vals else None,
            "within": sum(tol.passes(v) for v in vals),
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
        return {w: summarise(self.rows_of(w)) for w in self.waters}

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
    verdict = {e: False for e in ENVELOPE_TARGETS.get(water, {})}
    errors = dict.fromkeys(ERRORS)
    return Row(
        case.name, case.group, case.note, water, errors, {}, verdict, wall, math.nan, str(exc)
    )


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
        scenario = case.scenario()
        reference, wall_ref = run_reference(scenario)
        for w, opt in opts.items():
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
