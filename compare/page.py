"""The cross-validation report as one self-contained HTML page."""

from __future__ import annotations

import datetime
import math
import platform

from . import plots
from .html import esc, figure, fmt, page, table
from .metrics import Metric
from .report import CrossValidation, Report
from .tolerances import TOLERANCES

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
    return (
        f"<h2>Summary: {_verdict(cv.passed)}</h2>"
        f"<p>Generated {esc(datetime.datetime.now().isoformat(timespec='seconds'))} "
        f"on {esc(platform.node())} (Python {esc(platform.python_version())}). "
        f"Water law on both backends: {esc(', '.join(dict.fromkeys(r.law for r in cv.reports)))}. "
        "Each comparison runs one scenario on the reference model and on the MuJoCo "
        "approximation; every metric has its tolerance and the reason for it (table at the "
        "end).</p>" + table(head, rows, left=1, classes=_cls)
    )


def _deviation_note(r: Report) -> str:
    """Why a DEVIATION report fails where it does (compare.deviations), or nothing."""
    d = r.deviation
    if d is None:
        return ""
    return (
        f'<p class="deviation">Documented deviation of the {esc(d.mode)} water on '
        f"{esc(d.scenario)}: {esc(', '.join(r.failed))} fail by design. {esc(d.why)} "
        f"({esc(d.doc)}).</p>"
    )


def report_section(r: Report, videos: dict[str, str]) -> str:
    s = r.scenario
    parts = [
        f'<h2 id="{esc(r.label)}">{esc(r.label)}: {_verdict(r.verdict)}</h2>',
        _deviation_note(r),
        f"<p>Scenario <code>{esc(s.name)}</code>, {s.duration:.2f} s, gait "
        f"<code>{esc(s.gait.name)}</code>; water law <code>{esc(r.law)}</code> on both "
        f"backends; MuJoCo {r.options.links_per_module} links per module, "
        f"{esc(r.options.coupling)} coupling, water mode <code>{esc(r.options.water)}</code>. "
        "Wall time: " + ", ".join(f"{k} {v:.1f} s" for k, v in r.wall.items()) + ".</p>",
        table(METRIC_HEADER, metric_rows(r.metrics), left=2, classes=_cls),
    ]
    parts += [f'<p class="note">{esc(why)}</p>' for why in r.skipped.values()]
    for key in (r.scenario.name, r.label):
        if key in videos:  # played in the videos section (once for all of the study's reports)
            parts.append(f'<p>Video: <a href="#video-{esc(key)}">{esc(videos[key])}</a></p>')
    parts.append(figure(plots.paths(r.reference, r.mujoco), "paths"))
    parts.append(figure(plots.signals(r.reference, r.mujoco), "bend, extension, pressure"))
    parts.append(figure(plots.water_force(r.reference, r.mujoco, s.params.weight), "water force"))
    return "\n".join(parts)


def map_section(cv: CrossValidation) -> str:
    drops = [r for r in cv.reports if not r.scenario.gait.is_wave]
    if not drops:
        return ""
    parts = ["<h2>Submerged skin points at equilibrium (the paper's Fig. 3)</h2>"]
    for r in drops:
        parts.append(f"<p>{esc(r.label)}, last sample:</p>")
        parts.append(figure(plots.submerged_map(r.reference, r.mujoco), "submerged points"))
    return "\n".join(parts)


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


def tolerance_section() -> str:
    rows = [[name, t.describe(), t.why] for name, t in TOLERANCES.items()]
    return "<h2>Tolerances and why</h2>" + table(["metric", "allowed", "why"], rows, left=3)


def notes_section(cv: CrossValidation) -> str:
    """What the run left out and why (e.g. the native calibration under the volume law)."""
    if not cv.notes:
        return ""
    items = "".join(f"<li>{esc(n)}</li>" for n in cv.notes)
    return f"<h2>Notes</h2><ul>{items}</ul>"


def render(cv: CrossValidation, title: str = "softsnake cross-validation") -> str:
    """The whole report page."""
    sections = [summary_section(cv), notes_section(cv), videos_section(cv.videos)]
    sections += [report_section(r, cv.videos) for r in cv.reports]
    sections += [
        map_section(cv),
        convergence_section(cv),
        calibration_section(cv),
        tolerance_section(),
    ]
    return page(title, [s for s in sections if s])
