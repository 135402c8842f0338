"""The cross-validation report as one self-contained HTML page."""

from __future__ import annotations

import datetime
import math
import platform

from . import plots
from .crawl import STUDY_STEP_DIVISIONS
from .html import esc, figure, fmt, page, table
from .metrics import Metric
from .report import CrossValidation, Report
from .tolerances import CRAWL_SPEED_FLOOR, CRAWL_TARGETS, GROUND_TOLERANCES, TOLERANCES

CONVERGENCE_NOTE = """
<p class="note">Why some lines do not converge. <b>free</b> coupling: the links of a module are held
only by the two actuator tendons, which span the whole module, so a module of N links has N-1 shape
modes (zigzags that keep both tendon lengths) with no stiffness at all; water forces and round-off
excite them, the chain leaves the constant-curvature family the reference is built on, and with many
links the zigzag grows (module bends read from the chain of several radians) or the run diverges.
It is a different (softer) body, not an approximation that refining converges; it is run up to 8
links only. <b>equality</b> coupling keeps the joints of a module equal,
so the chain inscribes the reference's arc: the shape errors (bend, extension) fall with order 2,
the chord error of a polygon. The path errors level off where the chain stops dominating: the
physics step (MuJoCo's integrators are first order; the timestep rows show how much a 4 times
smaller step removes), the lumped support and drag of the native water (one drag needle per
link, two support actuators per two links), and the gait's pressure step at t = 0, which
throws the body sideways at joint rates of ~20 rad/s, where first-order momentum errors are
largest.</p>
"""


def _verdict(passed: bool | str) -> str:
    """A verdict badge: True/False, or a Report.verdict ("PASS", "DEVIATION", "FAIL")."""
    tag = passed if isinstance(passed, str) else ("PASS" if passed else "FAIL")
    return f'<span class="{_cls(None, None, tag)}">{tag}</span>'


def _cls(row, col, value) -> str | None:
    return {"PASS": "pass", "FAIL": "fail", "DEVIATION": "deviation"}.get(value)


def metric_rows(metrics: list[Metric]) -> list[list]:
    return [
        [
            m.name,
            m.description,
            "" if m.reference is None else m.reference,
            "" if m.mujoco is None else m.mujoco,
            m.value,
            m.tolerance.describe(),
            "PASS" if m.passed else "FAIL",
        ]
        for m in metrics
    ]


METRIC_HEADER = ["metric", "what", "reference", "mujoco", "value", "tolerance", "verdict"]


def summary_section(cv: CrossValidation) -> str:
    rows = []
    for r in cv.reports:
        n_fail = len(r.failed)
        rows.append(
            [
                r.label,
                r.options.links_per_module,
                r.options.coupling,
                len(r.metrics) - n_fail,
                n_fail,
                ", ".join(r.failed) or "-",
                r.verdict,
            ]
        )
    for water, m in cv.ranking.items():
        rows.append(
            [
                f"ranking/{water}",
                "",
                "",
                int(m.passed),
                int(not m.passed),
                "",
                "PASS" if m.passed else "FAIL",
            ]
        )
    head = ["comparison", "links", "coupling", "passed", "failed", "failing metrics", "verdict"]
    laws = esc(", ".join(dict.fromkeys(r.law for r in cv.reports)))
    where = f"Water law on both backends: {laws}. "
    if any(r.ground_mode is not None for r in cv.reports):
        where = (
            f"On the ground (SPEC 4d), water law {laws} (dry land): the ground law's defaults "
            "(<code>GroundParams()</code>), the <code>_iso</code> studies on isotropic "
            "friction (all three coefficients 0.14). MuJoCo's ground paths: "
            "<code>ground/law</code> (the ground law at every step) and "
            "<code>ground/native</code> (MuJoCo's soft contacts, one isotropic friction "
            "coefficient). "
        )
    return (
        f"<h2>Summary: {_verdict(cv.passed)}</h2>"
        f"<p>Generated {esc(datetime.datetime.now().isoformat(timespec='seconds'))} "
        f"on {esc(platform.node())} (Python {esc(platform.python_version())}). "
        + where
        + "Each comparison runs one scenario on the reference model and on the MuJoCo "
        "approximation; every metric has its tolerance and the reason for it (table at the "
        "end).</p>" + table(head, rows, left=1, classes=_cls)
    )


def _deviation_note(r: Report) -> str:
    """Why a DEVIATION report fails where it does (compare.deviations), or nothing."""
    d = r.deviation
    if d is None:
        return ""
    what = "ground" if d.mode.startswith("ground/") else "water"
    return (
        f'<p class="deviation">Documented deviation of the {esc(d.mode)} {what} on '
        f"{esc(d.scenario)}: {esc(', '.join(r.failed))} fail by design. {esc(d.why)} "
        f"({esc(d.doc)}).</p>"
    )


def report_section(r: Report, videos: dict[str, str]) -> str:
    s = r.scenario
    mode = f"water mode <code>{esc(r.options.water)}</code>"
    if r.ground_mode is not None:
        mode = f"ground path <code>{esc(r.ground_mode)}</code>"
        if r.law != "none":
            mode = f"water mode <code>{esc(r.options.water)}</code>, " + mode
    parts = [
        f'<h2 id="{esc(r.label)}">{esc(r.label)}: {_verdict(r.verdict)}</h2>',
        _deviation_note(r),
        f"<p>Scenario <code>{esc(s.name)}</code>, {s.duration:.2f} s, gait "
        f"<code>{esc(s.gait.name)}</code>; water law <code>{esc(r.law)}</code> on both "
        f"backends; MuJoCo {r.options.links_per_module} links per module, "
        f"{esc(r.options.coupling)} coupling, {mode}. "
        "Wall time: " + ", ".join(f"{k} {v:.1f} s" for k, v in r.wall.items()) + ".</p>",
        table(METRIC_HEADER, metric_rows(r.metrics), left=2, classes=_cls),
    ]
    parts += [f'<p class="note">{esc(why)}</p>' for why in r.skipped.values()]
    for key in (r.scenario.name, r.label):
        if key in videos:  # played in the videos section (once for all of the study's reports)
            parts.append(f'<p>Video: <a href="#video-{esc(key)}">{esc(videos[key])}</a></p>')
    parts.append(figure(plots.paths(r.reference, r.mujoco), "paths"))
    parts.append(figure(plots.signals(r.reference, r.mujoco), "bend, extension, pressure"))
    if r.law != "none" or r.ground_mode is None:  # dry land has no water force to plot
        weight = s.params.weight
        parts.append(figure(plots.water_force(r.reference, r.mujoco, weight), "water force"))
    if r.ground_mode is not None:
        weight = s.params.weight
        parts.append(figure(plots.ground_force(r.reference, r.mujoco, weight), "ground force"))
    return "\n".join(parts)


def map_section(cv: CrossValidation) -> str:
    drops = [
        r
        for r in cv.reports
        if not r.scenario.gait.is_wave and (r.law != "none" or r.ground_mode is None)
    ]
    if not drops:
        return ""
    parts = ["<h2>Submerged skin points at equilibrium (the paper's Fig. 3)</h2>"]
    for r in drops:
        parts.append(f"<p>{esc(r.label)}, last sample:</p>")
        parts.append(figure(plots.submerged_map(r.reference, r.mujoco), "submerged points"))
    return "\n".join(parts)


def contact_section(cv: CrossValidation) -> str:
    """The ground contacts from above at the last sample, per ground report of a drop or of
    the first wave (the load's distribution over the tubes)."""
    shown = [r for r in cv.reports if r.ground_mode is not None and not r.scenario.gait.is_wave]
    if not shown:
        return ""
    parts = ["<h2>Ground contacts at rest (last sample)</h2>"]
    for r in shown:
        parts.append(f"<p>{esc(r.label)}:</p>")
        parts.append(figure(plots.contact_map(r.reference, r.mujoco), "ground contacts"))
    return "\n".join(parts)


def _mm(v: float | None) -> str:
    return "" if v is None else f"{1e3 * v:.4g}"


def crawl_speed_rows(cv: CrossValidation) -> tuple[list[str], list[list]]:
    """The crawl speeds table: per wave, reference and each MuJoCo ground path [mm/s] (and the
    reference in body lengths per second), anisotropic beside isotropic friction."""
    rows_in = cv.crawl_speeds()
    paths = list(dict.fromkeys(r.ground_mode for r in cv.reports if r.ground_mode is not None))
    head = ["wave"]
    for friction in ("anisotropic", "isotropic"):
        head += [f"{friction}: reference [mm/s]", f"{friction}: reference [L/s]"]
        head += [f"{friction}: {p} [mm/s]" for p in paths]
        head += [f"{friction}: heading ref [deg]"]
    rows = []
    for row in rows_in:
        out: list = [row["wave"]]
        for friction in ("anisotropic", "isotropic"):
            speeds = row.get(friction, {})
            ref = speeds.get("reference")
            out += [_mm(ref), "" if ref is None else f"{ref / row['body_length']:.4g}"]
            out += [_mm(speeds.get(p)) for p in paths]
            heading = row.get("heading", {}).get(friction, {}).get("reference")
            out.append("" if heading is None else f"{heading:.1f}")
        rows.append(out)
    return head, rows


def crawl_speed_section(cv: CrossValidation) -> str:
    head, rows = crawl_speed_rows(cv)
    if not rows:
        return ""
    return (
        "<h2>Crawl speeds</h2><p>Speed of the centre of mass over the last two gait periods "
        "(SPEC 6), on the law's anisotropic friction and on isotropic friction (all three "
        "coefficients 0.14), as each backend measured it: nothing tuned. The heading is the "
        "direction of the reference's displacement from +x, the body's axis at the start "
        "(tail to head): near 180 deg the crawl goes tail first.</p>" + table(head, rows, left=1)
    )


def refinement_section(cv: CrossValidation) -> str:
    st = cv.refinement
    if st is None:
        return ""
    rows = [
        [r.label, r.links, 1e3 * r.timestep, r.speed_error, r.head_rms, r.com_rms, r.wall_s]
        + [r.error or "ok"]
        for r in st.rows
    ]
    head = ["run", "links", "dt ms", "speed_error", "head_rms", "com_rms", "wall s", "run"]
    return (
        f"<h2>The law path refined ({esc(st.scenario)})</h2>"
        "<p>The ground law at every step, at the derived step, at smaller steps and with more "
        "links per module: which part of the crawl's error is the step's and which the "
        f"chain's. {esc(st.verdict())}. The studies above run each path at its derived step "
        f"divided by {esc(str(STUDY_STEP_DIVISIONS))} (<code>compare.crawl."
        "STUDY_STEP_DIVISIONS</code>), where their crawls have converged in the step.</p>"
        + table(head, rows, left=1)
    )


def convergence_section(cv: CrossValidation) -> str:
    st = cv.convergence
    if st is None:
        return ""
    names = ["head_rms", "com_rms", "bend_rms", "extension_rms", "water_fz_rms", "speed_error"]
    rows = [
        [r.water, r.coupling, r.links, 1e3 * (r.timestep or math.nan)]
        + [r.value(n) for n in names]
        + [r.wall_s, r.error or "ok"]
        for r in st.rows
    ]
    verdicts = "".join(f"<li><b>{esc(k)}</b>: {esc(v)}</li>" for k, v in st.verdicts().items())
    return (
        f"<h2>Convergence with links per module ({esc(st.scenario)})</h2>"
        + table(["water", "coupling", "links", "dt ms"] + names + ["wall s", "run"], rows, left=2)
        + figure(plots.convergence(st), "convergence")
        + f"<ul>{verdicts}</ul>"
        + CONVERGENCE_NOTE
    )


def calibration_section(cv: CrossValidation) -> str:
    c = cv.calibration
    if c is None:
        return ""
    rows = [[n, c.derived[n], c.fitted[n], c.scales[n]] for n in c.names]
    checks = sorted(set(c.check_derived) | set(c.fit_derived))
    rows2 = [
        [
            n,
            c.fit_derived.get(n, ""),
            c.fit_fitted.get(n, ""),
            c.check_derived.get(n, ""),
            c.check_fitted.get(n, ""),
        ]
        for n in checks
    ]
    return (
        "<h2>Native water: coefficients fitted to the reference</h2>"
        f"<p>Fitted on <code>{esc(c.fit_scenario)}</code> (path cost {fmt(c.cost_derived)} -> "
        f"{fmt(c.cost_fitted)} body lengths RMS, {c.evaluations} MuJoCo runs, {c.wall_s:.0f} s; "
        f"optimiser: {esc(c.message)}); checked on <code>{esc(c.check_scenario)}</code>, which the "
        "fit never saw: the fitted coefficients "
        f"{'improve' if c.check_improved else 'do NOT improve'} its centre-of-mass path.</p>"
        + table(["coefficient", "derived", "fitted", "scale"], rows)
        + table(
            [
                "metric",
                f"{c.fit_scenario} derived",
                f"{c.fit_scenario} fitted",
                f"{c.check_scenario} derived",
                f"{c.check_scenario} fitted",
            ],
            rows2,
        )
    )


def video_tag(path: str) -> str:
    """An inline player of a video beside the page (``path`` relative to it), with a link for
    browsers that cannot play it."""
    p = esc(path)
    return (
        f'<p><video controls preload="metadata" width="100%" src="{p}">'
        f'<a href="{p}">{p}</a></video></p>'
    )


def videos_section(videos: dict[str, str]) -> str:
    if not videos:
        return ""
    items = "".join(
        f'<h3 id="video-{esc(k)}">{esc(k)}</h3>{video_tag(p)}' for k, p in videos.items()
    )
    return f"<h2>Videos</h2>{items}"


def tolerance_section(cv: CrossValidation | None = None) -> str:
    """Every tolerance with its reason; with ground reports in ``cv`` also the ground's and
    the crawl targets per MuJoCo ground path."""
    rows = [[name, t.describe(), t.why] for name, t in TOLERANCES.items()]
    html = "<h2>Tolerances and why</h2>" + table(["metric", "allowed", "why"], rows, left=3)
    if cv is None or not any(r.ground_mode is not None for r in cv.reports):
        return html
    rows = [[name, t.describe(), t.why] for name, t in GROUND_TOLERANCES.items()]
    for path, targets in CRAWL_TARGETS.items():
        rows += [[f"{name} (ground/{path})", t.describe(), t.why] for name, t in targets.items()]
    return (
        html
        + "<h3>On the ground</h3>"
        + table(["metric", "allowed", "why"], rows, left=3)
        + f'<p class="note">Crawl speed floor: {CRAWL_SPEED_FLOOR:g} body lengths per gait '
        "period (compare.tolerances.CRAWL_SPEED_FLOOR).</p>"
    )


def notes_section(cv: CrossValidation) -> str:
    """What the run left out and why (e.g. the native calibration under the volume law)."""
    if not cv.notes:
        return ""
    items = "".join(f"<li>{esc(n)}</li>" for n in cv.notes)
    return f"<h2>Notes</h2><ul>{items}</ul>"


def render(cv: CrossValidation, title: str = "softsnake cross-validation") -> str:
    """The whole report page."""
    sections = [summary_section(cv), notes_section(cv), crawl_speed_section(cv)]
    sections += [videos_section(cv.videos)]
    sections += [report_section(r, cv.videos) for r in cv.reports]
    sections += [
        map_section(cv),
        contact_section(cv),
        convergence_section(cv),
        calibration_section(cv),
        refinement_section(cv),
        tolerance_section(cv),
    ]
    return page(title, [s for s in sections if s])
