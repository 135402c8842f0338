"""The validation envelope and the accuracy-speed chart as HTML/JSON (the paper report's style).

:func:`envelope_section` and :func:`tradeoff_section` return HTML sections that any page can
include (the paper job's page among them); :func:`write_report` writes ``envelope.json``,
``envelope.html`` and the charts as PNG files into a folder.
"""

from __future__ import annotations

import dataclasses
import datetime
import io
import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from custom_model.atomic_io import json_default, write_atomic

from .envelope import ERRORS, Envelope, target
from .html import esc, figure, page, table
from .tradeoff import Point

JUDGED = ("speed_error", "head_rms", "com_rms")
SHAPE = ("bend_rms", "extension_rms", "water_fz_rms", "water_fxy_rms")
LABELS = {
    "speed_error": "speed error [-]",
    "head_rms": "head RMS [L]",
    "com_rms": "CoM RMS [L]",
    "bend_rms": "bend RMS [rad]",
    "extension_rms": "extension RMS [m]",
    "water_fz_rms": "Fz RMS [W]",
    "water_fxy_rms": "Fxy RMS [W]",
}
WATER_COLOURS = {"law": "#d2691e", "native": "#2a9d8f"}
FLOOR = 1e-5  # where a zero error is drawn on the log axes


def errors_figure(env: Envelope) -> Figure:
    """Per case, the three judged errors (one panel each) and the shape / force errors over
    their paper tolerance (fourth panel), log scale, every water mode, targets dashed."""
    cases = list(dict.fromkeys(r.case for r in env.rows))
    x = np.arange(len(cases))
    fig = Figure(figsize=(11, 8.5))
    axes = fig.subplots(4, 1, sharex=True)
    width = 0.8 / max(1, len(env.waters))
    for k, water in enumerate(env.waters):
        rows = {r.case: r for r in env.rows_of(water)}
        colour = WATER_COLOURS.get(water, "#555")
        for ax, e in zip(axes[:3], JUDGED, strict=True):
            vals = [rows[c].errors.get(e) if c in rows else None for c in cases]
            xs = [xi + (k - 0.5) * width for xi, v in zip(x, vals, strict=True) if v is not None]
            ys = [max(v, FLOOR) for v in vals if v is not None]
            ax.bar(xs, ys, width, color=colour, label=water)
            ax.axhline(target(water, e).hi, color=colour, ls="--", lw=1)
        for j, e in enumerate(SHAPE):
            ratio = [
                max(rows[c].errors[e] / target(water, e).hi, FLOOR)
                if c in rows and rows[c].errors.get(e) is not None
                else np.nan
                for c in cases
            ]
            axes[3].plot(x + (k - 0.5) * width, ratio, "os^v"[j], color=colour, ms=4, ls="")
    for ax, e in zip(axes[:3], JUDGED, strict=True):
        ax.set_ylabel(LABELS[e])
    axes[3].axhline(1.0, color="k", ls="--", lw=1)
    axes[3].set_ylabel("shape, force / tol.")
    axes[3].legend(
        [*(axes[3].lines[j] for j in range(len(SHAPE)))],
        [LABELS[e] for e in SHAPE],
        fontsize=7,
        ncol=4,
        loc="upper left",
    )
    for ax in axes:
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both", axis="y")
    axes[0].legend(fontsize=8, loc="upper left")
    axes[0].set_title("validation envelope: errors per case (dashed: targets)")
    axes[3].set_xticks(x, cases, rotation=60, ha="right", fontsize=8)
    fig.tight_layout()
    return fig


def tradeoff_figure(points: Sequence[Point]) -> Figure:
    """Error against real-time factor, log axes, one labelled point per configuration and
    gait: speed error (left) and head path RMS (right)."""
    fig = Figure(figsize=(12, 5.2))
    axes = fig.subplots(1, 2)
    markers = {}
    for p in points:
        if p.realtime_factor is None:
            continue
        m = markers.setdefault(p.gait, "os^D"[len(markers) % 4])
        colour = WATER_COLOURS.get(p.water, "#555")
        for ax, v in zip(axes, (p.speed_error, p.head_rms), strict=True):
            if v is None:
                continue
            ax.plot(p.realtime_factor, max(v, FLOOR), m, color=colour, ms=6)
            ax.annotate(p.config, (p.realtime_factor, max(v, FLOOR)), fontsize=6, alpha=0.8)
    for ax, e in zip(axes, ("speed_error", "head_rms"), strict=True):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("MuJoCo real-time factor [x] (noisy: shared machine)")
        ax.set_ylabel(LABELS[e])
        ax.grid(alpha=0.3, which="both")
        for water, colour in WATER_COLOURS.items():
            ax.axhline(target(water, e).hi, color=colour, ls="--", lw=1)
    handles = [axes[0].plot([], [], m, color="#777", ls="")[0] for m in markers.values()] + [
        axes[0].plot([], [], "s", color=c, ls="")[0] for c in WATER_COLOURS.values()
    ]
    axes[0].legend(handles, [*markers, *WATER_COLOURS], fontsize=8)
    fig.suptitle("accuracy against speed (dashed: envelope targets per water mode)")
    fig.tight_layout()
    return fig


def summary_rows(env: Envelope) -> list[list]:
    """The summary table: per water mode and error, worst, median, how many within target."""
    rows = []
    for water, s in env.summary.items():
        for e in ERRORS:
            d = s[e]
            judged = "target" if d["judged"] else "paper tol."
            rows.append(
                [water, e, d["worst"], d["median"], f"{d['within']}/{d['of']}", d["target"], judged]
            )
        rows.append([water, "cases passing", "", "", f"{s['passed']}/{s['cases']}", "", ""])
    return rows


def case_rows(env: Envelope) -> list[list]:
    """The per-case table: every error of every row, the real-time factor, the verdict."""
    return [
        [r.case, r.water, r.note]
        + ["-" if r.errors[e] is None else r.errors[e] for e in ERRORS]
        + [
            r.realtime_factor,
            "PASS" if r.passed else "FAIL" + (f" ({r.failure})" if r.failure else ""),
        ]
        for r in env.rows
    ]


def _cls(row, col, value) -> str | None:
    if isinstance(value, str) and value.startswith("PASS"):
        return "pass"
    if isinstance(value, str) and value.startswith("FAIL"):
        return "fail"
    return None


def envelope_section(env: Envelope) -> str:
    """The envelope as an HTML section: summary per water mode, the chart, a row per case."""
    s = env.summary
    head = ", ".join(f"{w}: {d['passed']}/{d['cases']} cases pass" for w, d in s.items())
    verdict = '<span class="pass">PASS</span>' if env.passed else '<span class="fail">FAIL</span>'
    opts = "; ".join(
        f"{w}: <code>{esc(dataclasses.asdict(o))}</code>" for w, o in env.options.items()
    )
    return "\n".join(
        [
            f"<h2>Validation envelope {verdict}</h2>",
            f"<p>{esc(head)}. A case passes when its speed error and head and CoM path RMS meet "
            "the targets of <code>compare.tolerances.ENVELOPE_TARGETS</code>; the "
            "shape and force errors are shown against the paper job's tolerances. The crawls "
            "of the group <code>ground</code> run each mode as its MuJoCo ground path "
            "(<code>MjcfOptions.ground</code>) against <code>CRAWL_TARGETS</code>, on "
            "native only on isotropic friction (its one coefficient).</p>",
            f'<p class="note">MuJoCo options (the defaults when it ran): {opts}</p>',
            table(
                ["water", "error", "worst", "median", "within", "target", "judged by"],
                summary_rows(env),
                left=2,
            ),
            figure(errors_figure(env), "envelope errors per case"),
            table(
                ["case", "water", "what", *ERRORS, "x real time", "verdict"],
                case_rows(env),
                left=3,
                classes=_cls,
            ),
        ]
    )


def tradeoff_section(points: Sequence[Point]) -> str:
    """The accuracy-speed chart and its table as an HTML section."""
    rows = [
        [
            p.config,
            p.gait,
            p.water,
            "-" if p.speed_error is None else p.speed_error,
            "-" if p.head_rms is None else p.head_rms,
            "-" if p.com_rms is None else p.com_rms,
            "-" if p.realtime_factor is None else p.realtime_factor,
            "-" if p.timestep is None else p.timestep,
            p.failure or "",
        ]
        for p in points
    ]
    return "\n".join(
        [
            "<h2>Accuracy against speed</h2>",
            '<p class="note">Real-time factors are of the stepping alone (solver metadata), '
            "measured on a shared machine: compare them within one run only.</p>",
            figure(tradeoff_figure(points), "error against real-time factor"),
            table(
                [
                    "configuration",
                    "gait",
                    "water",
                    "speed error",
                    "head RMS [L]",
                    "CoM RMS [L]",
                    "x real time",
                    "step [s]",
                    "failure",
                ],
                rows,
                left=3,
            ),
        ]
    )


def _png(fig: Figure, path: Path, dpi: int = 80) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    write_atomic(path, buf.getvalue())


def write_report(
    folder: str | Path, env: Envelope, points: Sequence[Point] | None = None
) -> dict[str, Path]:
    """Write envelope.json, envelope.html and the charts (envelope-errors.png, tradeoff.png)
    into ``folder``; returns the paths by kind."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    data = env.to_dict() | {
        "tradeoff": None if points is None else [dataclasses.asdict(p) for p in points],
        "written": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
    }
    out = {"json": folder / "envelope.json", "html": folder / "envelope.html"}
    write_atomic(out["json"], json.dumps(data, indent=1, default=json_default))
    sections = [envelope_section(env)]
    _png(errors_figure(env), folder / "envelope-errors.png")
    out["errors_png"] = folder / "envelope-errors.png"
    if points:
        sections.append(tradeoff_section(points))
        _png(tradeoff_figure(points), folder / "tradeoff.png")
        out["tradeoff_png"] = folder / "tradeoff.png"
    write_atomic(out["html"], page("softsnake validation envelope", sections))
    return out
