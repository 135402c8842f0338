"""Metrics that compare a MuJoCo trajectory with the reference one of the same scenario."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from custom_model.scenarios import Scenario
from custom_model.trajectory import Trajectory

from .tolerances import (
    CRAWL_SPEED_FLOOR,
    CRAWL_TARGETS,
    GROUND_TOLERANCES,
    TOLERANCES,
    Tolerance,
)

GROUPS = ("trajectory", "water", "ground", "speed")


@dataclass(frozen=True)
class Metric:
    """One compared quantity.

    Attributes:
        name: key in ``TOLERANCES`` (or, on the ground, ``GROUND_TOLERANCES`` and the
            crawl targets ``CRAWL_TARGETS``).
        group: "trajectory", "water", "ground" or "speed".
        description: what is measured, with its unit.
        value: the compared number (a difference, a ratio, ...) checked against the tolerance.
        reference, mujoco: the quantity on each backend where it exists on its own (None when
            the metric is a difference of signals, e.g. an RMS distance of two paths).
        tolerance: allowed range and why.
        passed: ``tolerance.lo <= value <= tolerance.hi``.
    """

    name: str
    group: str
    description: str
    value: float
    reference: float | None
    mujoco: float | None
    tolerance: Tolerance
    passed: bool

    def to_dict(self) -> dict:
        d = asdict(self)
        d["tolerance"] = {
            "lo": self.tolerance.lo,
            "hi": self.tolerance.hi,
            "why": self.tolerance.why,
        }
        return d


def metric(
    name: str,
    group: str,
    description: str,
    value: float,
    reference: float | None = None,
    mujoco: float | None = None,
    tolerance: Tolerance | None = None,
) -> Metric:
    """A metric with ``tolerance`` applied (default ``TOLERANCES[name]``)."""
    tol = tolerance or TOLERANCES[name]
    value = float(value)
    passed = math.isfinite(value) and tol.passes(value)
    ref = None if reference is None else float(reference)
    mj = None if mujoco is None else float(mujoco)
    return Metric(name, group, description, value, ref, mj, tol, passed)


def check_aligned(ref: Trajectory, mj: Trajectory, tol: float = 1e-6) -> None:
    """Both trajectories must be sampled at the same times (both backends use ``output_times``).

    Raises:
        ValueError: different sample counts or times further apart than ``tol`` [s].
    """
    if len(ref) != len(mj):
        raise ValueError(
            f"trajectories have {len(ref)} (reference) and {len(mj)} (mujoco) samples; "
            "simulate both with the same scenario and output rate"
        )
    gap = float(np.max(np.abs(ref.t - mj.t))) if len(ref) else 0.0
    if gap > tol:
        raise ValueError(f"trajectory sample times differ by up to {gap:.3g} s (> {tol:g} s)")


def _distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.linalg.norm(a - b, axis=-1)


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angles to (-pi, pi]."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def settled_window(scenario: Scenario, t: np.ndarray) -> np.ndarray:
    """Samples over which the snake is taken as floating in balance: the last gait period of a
    gait, the last second of anything else (at least the last sample)."""
    period = scenario.gait.period
    span = period if math.isfinite(period) and period <= t[-1] - t[0] else min(1.0, t[-1] - t[0])
    mask = t >= t[-1] - span - 1e-9
    return mask


def trajectory_metrics(
    scenario: Scenario,
    ref: Trajectory,
    mj: Trajectory,
    targets: dict[str, Tolerance] | None = None,
) -> list[Metric]:
    """Paths of head, tail and CoM, bend angles, extensions and heading; ``targets`` replace
    the tolerances of the metrics they name (a crawl's ``CRAWL_TARGETS``)."""
    targets = targets or {}
    length = scenario.params.n_modules * scenario.params.rest_length
    out = []
    for part in ("head", "tail", "com"):
        d = _distance(getattr(ref, part), getattr(mj, part)) / length
        label = {"head": "head", "tail": "tail", "com": "centre of mass"}[part]
        name = f"{part}_rms"
        out.append(
            metric(
                name,
                "trajectory",
                f"RMS {label} distance / body length [-]",
                _rms(d),
                tolerance=targets.get(name),
            )
        )
        out.append(
            metric(f"{part}_max", "trajectory", f"max {label} distance / body length [-]", d.max())
        )
    out.append(
        metric(
            "bend_rms",
            "trajectory",
            "RMS difference of module bend angles [rad] (backends: RMS bend)",
            _rms(ref.bend - mj.bend),
            _rms(ref.bend),
            _rms(mj.bend),
        )
    )
    out.append(
        metric(
            "extension_rms",
            "trajectory",
            "RMS difference of module extensions [m] (backends: RMS extension)",
            _rms(ref.extension - mj.extension),
            _rms(ref.extension),
            _rms(mj.extension),
        )
    )
    dh = np.degrees(_wrap(ref.body_heading() - mj.body_heading()))
    out.append(
        metric(
            "heading_rms",
            "trajectory",
            "RMS difference of body heading, tail to head [deg] (backends: final heading)",
            _rms(dh),
            math.degrees(ref.body_heading()[-1]),
            math.degrees(mj.body_heading()[-1]),
        )
    )
    return out


def water_metrics(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> list[Metric]:
    """Total water forces over time, balance against the weight, wet points, floating depth."""
    weight = scenario.params.weight
    fr, fm = ref.water_force, mj.water_force
    out = [
        metric(
            "water_fz_rms",
            "water",
            "RMS difference of total vertical water force / weight [-] (backends: mean / W)",
            _rms(fr[:, 2] - fm[:, 2]) / weight,
            fr[:, 2].mean() / weight,
            fm[:, 2].mean() / weight,
        ),
        metric(
            "water_fxy_rms",
            "water",
            "RMS difference of horizontal water force / weight [-] (backends: RMS / W)",
            _rms(_distance(fr[:, :2], fm[:, :2])) / weight,
            _rms(np.linalg.norm(fr[:, :2], axis=1)) / weight,
            _rms(np.linalg.norm(fm[:, :2], axis=1)) / weight,
        ),
    ]
    volume = scenario.water.model == "volume"
    if volume:
        out += _volume_metrics(scenario, ref, mj)
    else:
        nr, nm = ref.n_submerged, mj.n_submerged
        out.append(
            metric(
                "submerged_mean_diff",
                "water",
                "mean |difference| of submerged point counts [points] (backends: mean count)",
                np.mean(np.abs(nr - nm)),
                nr.mean(),
                nm.mean(),
            )
        )
    win = settled_window(scenario, ref.t)
    wet = ref.water_force[:, 2] > 0 if volume else ref.n_submerged > 0
    if not np.all(wet[win]):
        return out  # not floating yet (a drop cut short): no balance to check
    bal_r = fr[win, 2].mean() / weight - 1.0
    bal_m = fm[win, 2].mean() / weight - 1.0
    out.append(
        metric(
            "equilibrium_force",
            "water",
            "max |mean vertical water force / weight - 1| once floating [-] (backends: each)",
            max(abs(bal_r), abs(bal_m)),
            bal_r,
            bal_m,
        )
    )
    if not scenario.gait.is_wave:
        zr, zm = ref.tail[win, 2].mean(), mj.tail[win, 2].mean()
        out.append(
            metric(
                "equilibrium_depth_volume" if volume else "equilibrium_depth",
                "water",
                "|difference| of the floating base height [m] (backends: height)",
                abs(zr - zm),
                zr,
                zm,
            )
        )
    return out


# Why a metric is left out (``skipped_metrics``): the volume law has no skin point forces, so
# the submerged point count of the points law is replaced by the displaced hull volume, which the
# native variant cannot give (MuJoCo's support actuators and fluid boxes have no slices).
NO_SLICES = (
    "displaced_volume_rms: skipped, the MuJoCo trajectory has no hull slices (the native "
    "variant of the volume law: support actuators and fluid boxes, no slice areas)"
)


def _volume_metrics(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> list[Metric]:
    """The volume law's counterpart of the submerged point count: the displaced hull volume,
    as buoyancy rho g V / W; empty when either trajectory has no slices."""
    if ref.slice_area is None or mj.slice_area is None:
        return []
    scale = scenario.water.density * scenario.params.gravity / scenario.params.weight
    vr, vm = ref.displaced_volume * scale, mj.displaced_volume * scale
    return [
        metric(
            "displaced_volume_rms",
            "water",
            "RMS difference of displaced hull volume x rho g / weight [-] (backends: mean)",
            _rms(vr - vm),
            vr.mean(),
            vm.mean(),
        )
    ]


def skipped_metrics(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> dict[str, str]:
    """Metrics of the scenario's law that could not be computed, with the reason."""
    if scenario.water.model == "volume" and (ref.slice_area is None or mj.slice_area is None):
        return {"displaced_volume_rms": NO_SLICES}
    if scenario.ground is not None and _spans_window(scenario, ref):
        v = ref.swimming_speed(scenario.gait.period)
        floor = crawl_speed_floor(scenario)
        if v < floor:
            return {"swimming_heading": NO_DIRECTION.format(v=1e3 * v, floor=1e3 * floor)}
    return {}


# Why a crawl's direction is left out: the direction of a displacement smaller than the speed
# floor's (CRAWL_SPEED_FLOOR) is not resolved by paths that agree to the targets.
NO_DIRECTION = (
    "swimming_heading: skipped, the reference crawls {v:.3g} mm/s, slower than the speed floor "
    "{floor:.3g} mm/s (compare.tolerances.CRAWL_SPEED_FLOOR): a displacement that small has no "
    "direction the path targets resolve"
)


def _spans_window(scenario: Scenario, ref: Trajectory) -> bool:
    """Whether the run covers the speed window (two gait periods)."""
    period = scenario.gait.period
    return math.isfinite(period) and ref.t[-1] - ref.t[0] >= 2 * period - 1e-9


def crawl_speed_floor(scenario: Scenario) -> float:
    """The crawl speed error's floor [m/s]: ``CRAWL_SPEED_FLOOR`` body lengths per gait
    period (why: ``compare.tolerances``)."""
    length = scenario.params.n_modules * scenario.params.rest_length
    return CRAWL_SPEED_FLOOR * length / scenario.gait.period


def crawl_speed_error(scenario: Scenario, v_reference: float, v_mujoco: float) -> float:
    """|v_mujoco - v_reference| / max(v_reference, floor) [-] (:func:`crawl_speed_floor`)."""
    return abs(v_mujoco - v_reference) / max(v_reference, crawl_speed_floor(scenario))


def speed_metrics(
    scenario: Scenario,
    ref: Trajectory,
    mj: Trajectory,
    targets: dict[str, Tolerance] | None = None,
) -> list[Metric]:
    """Swimming (or crawling) speed (SPEC 6) and direction; empty unless the run spans two
    gait periods. On the ground the speed is judged as the error of :func:`crawl_speed_error`
    against ``targets["speed_error"]``, and the direction only above the speed floor."""
    if not _spans_window(scenario, ref):
        return []
    period = scenario.gait.period
    vr, vm = ref.swimming_speed(period), mj.swimming_speed(period)
    hr, hm = ref.swimming_heading(period), mj.swimming_heading(period)
    if scenario.ground is not None:
        out = [
            metric(
                "speed_error",
                "speed",
                "crawling speed, last two periods: |MuJoCo - reference| / max(reference, floor) "
                "[-] (backends: m/s)",
                crawl_speed_error(scenario, vr, vm),
                vr,
                vm,
                tolerance=(targets or CRAWL_TARGETS["law"])["speed_error"],
            )
        ]
        if vr < crawl_speed_floor(scenario):
            return out  # no direction to compare (skipped_metrics says why)
    else:
        ratio = vm / vr if vr > 0 else math.inf
        out = [
            metric(
                speed_metric_name(scenario),
                "speed",
                "swimming speed, last two periods: MuJoCo / reference [-] (backends: m/s)",
                ratio,
                vr,
                vm,
            )
        ]
    out.append(
        metric(
            "swimming_heading",
            "speed",
            "|difference| of swimming direction [deg] (backends: deg from +x)",
            abs(math.degrees(_wrap(hr - hm))),
            math.degrees(hr),
            math.degrees(hm),
        )
    )
    return out


def speed_metric_name(scenario: Scenario) -> str:
    """The speed's metric: "speed_ratio_volume" (10 %) under the volume law, "speed_error" on
    the ground (the crawl targets), else "speed_ratio"."""
    if scenario.ground is not None:
        return "speed_error"
    return "speed_ratio_volume" if scenario.water.model == "volume" else "speed_ratio"


def _ground_metric(name: str, description: str, value: float, ref=None, mj=None) -> Metric:
    return metric(name, "ground", description, value, ref, mj, GROUND_TOLERANCES[name])


def ground_metrics(scenario: Scenario, ref: Trajectory, mj: Trajectory) -> list[Metric]:
    """Total ground forces over time (normal, friction) and the support against the weight
    at rest or over the last period; empty when either trajectory has no contacts."""
    if ref.contact_normal is None or mj.contact_normal is None:
        return []
    weight = scenario.params.weight
    gr, gm = ref.ground_force, mj.ground_force
    out = [
        _ground_metric(
            "ground_fz_rms",
            "RMS difference of total normal ground force / weight [-] (backends: mean / W)",
            _rms(gr[:, 2] - gm[:, 2]) / weight,
            gr[:, 2].mean() / weight,
            gm[:, 2].mean() / weight,
        ),
        _ground_metric(
            "ground_fxy_rms",
            "RMS difference of total friction force / weight [-] (backends: RMS / W)",
            _rms(_distance(gr[:, :2], gm[:, :2])) / weight,
            _rms(np.linalg.norm(gr[:, :2], axis=1)) / weight,
            _rms(np.linalg.norm(gm[:, :2], axis=1)) / weight,
        ),
    ]
    win = settled_window(scenario, ref.t)
    if not np.all(ref.contact_normal[win].sum(axis=1) > 0):
        return out  # not on the ground yet (a drop cut short): no support to check
    sup_r = gr[win, 2].mean() / weight - 1.0
    sup_m = gm[win, 2].mean() / weight - 1.0
    out.append(
        _ground_metric(
            "ground_support",
            "max |mean normal ground force / weight - 1| at rest or over the last period [-] "
            "(backends: each)",
            max(abs(sup_r), abs(sup_m)),
            sup_r,
            sup_m,
        )
    )
    return out


def crawl_targets(mode: str | None) -> dict[str, Tolerance]:
    """The crawl targets of a MuJoCo ground path ("law", "native"; None: "law")."""
    key = mode or "law"
    if key not in CRAWL_TARGETS:
        raise ValueError(f"ground mode must be one of {tuple(CRAWL_TARGETS)}, got {mode!r}")
    return CRAWL_TARGETS[key]


def all_metrics(
    scenario: Scenario, ref: Trajectory, mj: Trajectory, ground: str | None = None
) -> list[Metric]:
    """Every metric of one scenario, trajectories first.

    Args:
        ground: the MuJoCo ground path that ran ("law" or "native", ``MjcfOptions.ground``;
            None: "law"), whose ``CRAWL_TARGETS`` judge a scenario with a ground; the water
            metrics are left out on dry land (``WaterParams(model="none")``: no water force).
    """
    check_aligned(ref, mj)
    if scenario.ground is None:
        return (
            trajectory_metrics(scenario, ref, mj)
            + water_metrics(scenario, ref, mj)
            + speed_metrics(scenario, ref, mj)
        )
    targets = crawl_targets(ground)
    water = water_metrics(scenario, ref, mj) if scenario.water.model != "none" else []
    return (
        trajectory_metrics(scenario, ref, mj, targets)
        + water
        + ground_metrics(scenario, ref, mj)
        + speed_metrics(scenario, ref, mj, targets)
    )


def ranking_metric(speeds: dict[str, dict[str, float]]) -> Metric:
    """Whether both backends rank gait 1 against gait 2 the same way.

    Args:
        speeds: {"gait1": {"reference": v, "mujoco": v}, "gait2": {...}} [m/s].
    """
    r = speeds["gait1"]["reference"] - speeds["gait2"]["reference"]
    m = speeds["gait1"]["mujoco"] - speeds["gait2"]["mujoco"]
    agree = float(np.sign(r) == np.sign(m) and r != 0)
    return metric(
        "ranking",
        "speed",
        "gait 1 vs gait 2 ranked alike (1 = yes) (backends: speed(gait1) - speed(gait2), m/s)",
        agree,
        r,
        m,
    )
