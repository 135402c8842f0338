"""Accuracy against speed: error against real-time factor for MuJoCo configurations.

:data:`CONFIGS` lists the configurations tried: the defaults for each water, 5 and 8 links per
module, the step halved, one default mechanism option at a time undone (spatial actuator
tendons, the tail root, no refined start) and the ``fast`` / ``accurate`` presets (the
mechanism the defaults replaced is ``benchmarks/mujoco_tradeoff.py``'s). Each runs the
paper's gait 1 and a fast gait (omega 2 rad/s) against one reference trajectory per gait; a
point's error is the speed error of the envelope (:func:`compare.envelope.speed_error`) and
the head path RMS, its speed MuJoCo's real-time factor (simulated / wall seconds of the
stepping, from the trajectory's solver metadata: timings are noisy on a shared machine). The
chart is ``compare.envelope_page.tradeoff_figure``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from custom_model.errors import SimulationError
from custom_model.scenarios import Scenario
from softsnake_mj.model import derive_timestep
from softsnake_mj.options import MjcfOptions

from .envelope import paper_case, speed_error, wave_case
from .report import compare_backends, run_reference


@dataclass(frozen=True)
class Config:
    """One MuJoCo configuration: a label and the ``MjcfOptions`` fields it sets (the rest are
    the defaults); ``half_step`` halves the step the options would derive."""

    label: str
    fields: tuple[tuple[str, object], ...] = ()
    preset: str | None = None  # "fast" or "accurate": MjcfOptions.fast() / .accurate()
    half_step: bool = False

    def options(self, scenario: Scenario) -> MjcfOptions:
        """The options for ``scenario`` (the half step needs its parameters)."""
        kw = dict(self.fields)
        opt = getattr(MjcfOptions, self.preset)(**kw) if self.preset else MjcfOptions(**kw)
        if self.half_step:
            dt = opt.timestep or derive_timestep(scenario.params, scenario.water, opt)
            opt = dataclasses.replace(opt, timestep=dt / 2)
        return opt


def _c(label: str, **fields: object) -> Config:
    return Config(label, tuple(fields.items()))


CONFIGS: tuple[Config, ...] = (
    _c("law default", water="law"),
    _c("native default", water="native"),
    _c("law 5 links", water="law", links_per_module=5),
    _c("law 8 links", water="law", links_per_module=8),
    _c("native 5 links", water="native", links_per_module=5),
    Config("law half step", (("water", "law"),), half_step=True),
    Config("native half step", (("water", "native"),), half_step=True),
    _c("law spatial", water="law", actuation="spatial", integrator="implicitfast"),
    _c("law tail root", water="law", root="tail"),
    _c("law start x1", water="law", transient_substeps=1),
    Config("fast preset", (("water", "law"),), preset="fast"),
    Config("accurate preset", (("water", "law"),), preset="accurate"),
)
QUICK_CONFIGS = ("law default", "native default")


def gaits() -> dict[str, Scenario]:
    """The two gaits of the chart: the paper's gait 1 and omega 2 rad/s (3 periods each)."""
    return {"gait1": paper_case("gait1"), "omega_2": wave_case(2.0)}


@dataclass(frozen=True)
class Point:
    """One configuration on one gait: its errors and its speed (None: the run diverged)."""

    config: str
    gait: str
    water: str
    speed_error: float | None
    head_rms: float | None
    com_rms: float | None
    realtime_factor: float | None
    timestep: float | None
    failure: str | None = None


def _point(config: Config, name: str, scenario: Scenario, reference) -> Point:
    opt = config.options(scenario)
    try:
        rep = compare_backends(scenario, opt, reference=reference)
    except SimulationError as exc:
        return Point(config.label, name, opt.water, None, None, None, None, opt.timestep, str(exc))
    solver = rep.mujoco.metadata.get("solver", {})
    values = {m.name: m for m in rep.metrics}
    speed = values.get("speed_ratio")
    err = None if speed is None else speed_error(scenario, speed.reference, speed.mujoco)
    rtf = solver.get("realtime_factor")
    return Point(
        config.label,
        name,
        opt.water,
        err,
        values["head_rms"].value,
        values["com_rms"].value,
        None if rtf is None or not math.isfinite(rtf) else float(rtf),
        solver.get("timestep"),
    )


def run_tradeoff(
    configs: Sequence[Config] = CONFIGS,
    *,
    gait_names: Sequence[str] | None = None,
    log: Callable[[str], None] | None = None,
) -> list[Point]:
    """Every configuration on every gait (one reference run per gait)."""
    out = []
    for name, scenario in gaits().items():
        if gait_names is not None and name not in gait_names:
            continue
        reference, _ = run_reference(scenario)
        for config in configs:
            p = _point(config, name, scenario, reference)
            out.append(p)
            if log:
                what = p.failure or (
                    f"speed err {p.speed_error:.3f}, head rms {p.head_rms:.4f} L, "
                    f"{p.realtime_factor:.1f}x real time"
                )
                log(f"tradeoff {name}/{config.label}: {what}")
    return out


def select_configs(labels: Sequence[str] | None = None) -> list[Config]:
    """The configurations called ``labels`` (all when None)."""
    if labels is None:
        return list(CONFIGS)
    known = {c.label: c for c in CONFIGS}
    bad = [x for x in labels if x not in known]
    if bad:
        raise ValueError(f"unknown tradeoff configuration(s) {bad}; known: {sorted(known)}")
    return [known[x] for x in labels]
