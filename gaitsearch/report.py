"""The sweep's ``index.html``: speed against delta at the paper's omega (gaits 1 and 2 marked),
delta x omega heat maps (of the bending waves, the paper's actuator phase) and the best gaits
found, for every backend and terrain recorded in the folder."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from compare import html
from compare.html import plt
from custom_model import GAIT1, GAIT2
from custom_model.atomic_io import write_atomic

from .rows import SweepRow
from .store import read_rows

PAPER = {
    "omega": GAIT1.omega,
    "amplitude": GAIT1.amplitude,
    "offset": GAIT1.offset,
    "actuator_phase": GAIT1.actuator_phase,
}
N_BEST = 10


def series_name(row: SweepRow) -> str:
    """Short label of a row's backend and options ("reference", "mujoco native", ...)."""
    if row.backend == "reference":
        return "reference on the ground" if "terrain=ground" in row.options else "reference"
    try:
        options = json.loads(row.options)
    except (json.JSONDecodeError, AttributeError):
        options = {}
    if options.get("terrain") == "ground":
        return f"mujoco ground {options.get('ground', '?')}"
    return f"mujoco {options.get('water', '?')}"


def group(rows: list[SweepRow]) -> dict[tuple[str, str], list[SweepRow]]:
    """Successful rows by (backend, options), in a stable order."""
    out: dict[tuple[str, str], list[SweepRow]] = {}
    for r in sorted(rows, key=lambda r: (r.backend, r.options)):
        if r.ok:
            out.setdefault((r.backend, r.options), []).append(r)
    return out


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def at_paper_wave(rows: list[SweepRow]) -> list[SweepRow]:
    """Rows at the paper's omega, amplitude and offset (one per delta: the longest run),
    sorted by delta."""
    best: dict[float, SweepRow] = {}
    for r in rows:
        if all(_close(getattr(r, k), v) for k, v in PAPER.items()):
            if r.delta not in best or r.duration > best[r.delta].duration:
                best[r.delta] = r
    return [best[d] for d in sorted(best)]


def gait1_row(rows: list[SweepRow]) -> SweepRow | None:
    """The paper's gait 1 among ``rows`` (the longest run of it), if recorded."""
    g1 = [r for r in at_paper_wave(rows) if _close(r.delta, GAIT1.delta)]
    return g1[0] if g1 else None


def speed_vs_delta_figure(rows: list[SweepRow]):
    """Speed [mm/s] against delta at the paper's wave, one line per backend; gaits 1 and 2
    marked. None if no backend has two deltas there."""
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    drawn = False
    for (_, _), rs in group(rows).items():
        pts = at_paper_wave(rs)
        if len(pts) < 2:
            continue
        d = np.array([r.delta for r in pts])
        v = np.array([r.speed for r in pts]) * 1e3
        (line,) = ax.plot(d, v, "o-", ms=3.5, label=series_name(pts[0]))
        for gait, marker in ((GAIT1, "*"), (GAIT2, "D")):
            hit = [r for r in pts if _close(r.delta, gait.delta)]
            if hit:
                ax.plot(
                    hit[0].delta, hit[0].speed * 1e3, marker, ms=12 if marker == "*" else 7,
                    color=line.get_color(), mec="k",
                )  # fmt: skip
        drawn = True
    if not drawn:
        plt.close(fig)
        return None
    for gait in (GAIT1, GAIT2):
        ax.axvline(gait.delta, color="0.6", lw=0.8, ls="--")
        ax.annotate(
            gait.name, (gait.delta, 1), xycoords=("data", "axes fraction"), xytext=(3, -12),
            textcoords="offset points", color="0.35", fontsize=9,
        )  # fmt: skip
    ax.set_xlabel("phase offset delta between modules [rad]")
    ax.set_ylabel("swimming speed [mm/s]")
    ax.set_title(
        f"speed against delta at omega = {PAPER['omega']:g} rad/s, "
        f"{PAPER['offset']:g} +- {PAPER['amplitude']:g} bar"
    )
    ticks = np.arange(0, 9) * math.pi / 8
    ax.set_xticks(ticks, ["0", "pi/8", "pi/4", "3pi/8", "pi/2", "5pi/8", "3pi/4", "7pi/8", "pi"])
    lo, hi = ax.get_xlim()
    ax.set_xlim(min(lo, -0.1), max(hi, math.pi + 0.1))
    ax.grid(alpha=0.3)
    ax.legend()
    return fig


def heatmap_figure(rows: list[SweepRow]):
    """Speed [mm/s] over delta x omega at the paper's amplitude and offset, or None when the
    rows do not hold two deltas and two omegas there."""
    sel = [
        r for r in rows if _close(r.amplitude, PAPER["amplitude"])
        and _close(r.offset, PAPER["offset"])
        and _close(r.actuator_phase, PAPER["actuator_phase"])
    ]  # fmt: skip
    # The grid's cells: deltas run at two omegas or more (a finer delta sweep at one omega, or
    # the paper's gait 2 added to a coarse grid, would leave empty stripes), and the omegas
    # that have two of those deltas.
    per_delta: dict[float, set[float]] = {}
    for r in sel:
        per_delta.setdefault(r.delta, set()).add(r.omega)
    deltas = sorted(d for d, ws in per_delta.items() if len(ws) >= 2)
    omegas = sorted(
        {w for d in deltas for w in per_delta[d]}
        - {w for w in {r.omega for r in sel} if sum(w in per_delta[d] for d in deltas) < 2}
    )
    sel = [r for r in sel if r.delta in deltas and r.omega in omegas]
    if len(deltas) < 2 or len(omegas) < 2:
        return None
    speed = np.full((len(omegas), len(deltas)), np.nan)
    for r in sorted(sel, key=lambda r: r.duration):  # the longest run of a gait wins
        speed[omegas.index(r.omega), deltas.index(r.delta)] = r.speed * 1e3
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    mesh = ax.pcolormesh(deltas, omegas, np.ma.masked_invalid(speed), shading="nearest")
    fig.colorbar(mesh, ax=ax, label="swimming speed [mm/s]")
    for gait, marker in ((GAIT1, "*"), (GAIT2, "D")):
        ax.plot(gait.delta, gait.omega, marker, color="w", mec="k", ms=11, label=gait.name)
    i, j = np.unravel_index(np.nanargmax(speed), speed.shape)
    ax.plot(deltas[j], omegas[i], "o", mfc="none", mec="r", ms=13, mew=2, label="fastest")
    ax.set_xlabel("delta [rad]")
    ax.set_ylabel("omega [rad/s]")
    ax.set_title(f"{series_name(sel[0])}: speed over delta x omega")
    ax.legend(loc="upper right", fontsize=8)
    return fig


BEST_HEADER = (
    "backend",
    "delta [rad]",
    "omega [rad/s]",
    "amplitude [bar]",
    "offset [bar]",
    "actuator phase [rad]",
    "speed [mm/s]",
    "x gait 1",
    "heading [deg]",
    "drift [deg/period]",
    "|F_xy| [N]",
)


def best_rows(rows: list[SweepRow], n: int = N_BEST) -> list[list[Any]]:
    """Table rows of the ``n`` fastest gaits of every backend, with the speed relative to the
    paper's gait 1 on the same backend and options (blank if gait 1 was not run)."""
    out = []
    for _, rs in group(rows).items():
        g1 = gait1_row(rs)
        for r in sorted(rs, key=lambda r: -r.speed)[:n]:
            ratio = r.speed / g1.speed if g1 and g1.speed > 0 else ""
            name = series_name(r) + (f" ({r.label})" if r.label else "")
            out.append(
                [name, r.delta, r.omega, r.amplitude, r.offset, r.actuator_phase,
                 r.speed * 1e3, ratio, r.heading, r.heading_drift, r.water_force_xy]
            )  # fmt: skip
    return out


def build_report(rows: list[SweepRow], title: str = "softsnake gait sweep") -> str:
    """The whole page for the rows of a results folder."""
    ok = [r for r in rows if r.ok]
    failed = [r for r in rows if not r.ok]
    counts = {}
    for r in rows:
        counts[series_name(r)] = counts.get(series_name(r), 0) + 1
    sections = [
        "<p>Swimming (or, on the ground, crawling) speed: xy distance of the centre of mass "
        "over the last two full gait periods divided by their duration (SPEC section 6). "
        "Heading: direction of that displacement from world +x (the snake's initial axis); "
        "drift: turn of the swimming direction per period; |F_xy|: mean horizontal water "
        "force over the same window (0 on dry land). "
        f"{len(rows)} gaits recorded: "
        + ", ".join(f"{html.esc(k)} {v}" for k, v in sorted(counts.items()))
        + f"; {len(failed)} failed.</p>"
    ]
    fig = speed_vs_delta_figure(ok)
    sections.append("<h2>Speed against phase offset</h2>")
    sections.append(
        html.figure(fig, "speed against delta")
        if fig
        else '<p class="note">No backend has two deltas at the paper\'s omega, amplitude and '
        "offset.</p>"
    )
    sections.append("<h2>delta x omega</h2>")
    maps = [heatmap_figure(rs) for rs in group(ok).values()]
    maps = [m for m in maps if m is not None]
    if maps:
        sections += [html.figure(m, "heat map") for m in maps]
    else:
        sections.append('<p class="note">No backend has two deltas and two omegas.</p>')
    sections.append("<h2>Fastest gaits</h2>")
    sections.append(html.table(BEST_HEADER, best_rows(ok)))
    if failed:
        sections.append("<h2>Failed gaits</h2>")
        sections.append(
            html.table(
                ("backend", "delta", "omega", "amplitude", "offset", "actuator phase", "error"),
                [
                    [
                        series_name(r),
                        r.delta,
                        r.omega,
                        r.amplitude,
                        r.offset,
                        r.actuator_phase,
                        r.error,
                    ]
                    for r in failed
                ],
                left=1,
            )  # fmt: skip
        )
    return html.page(title, sections)


def write_report(folder: str | os.PathLike, title: str = "softsnake gait sweep") -> Path:
    """Write ``folder/index.html`` from ``folder/results.jsonl``."""
    return write_atomic(Path(folder) / "index.html", build_report(read_rows(folder), title))
