"""The training report: the learning curve, the learned gait against gait 1, the transfer.

Writes into the run's folder ``learning_curve.png``, ``transfer.png`` (the commanded pressures
and both backends' CoM paths side by side), ``report.json`` (the numbers) and ``report.html``
(both figures and the tables, with ``compare.html``'s helpers).
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from compare import html  # noqa: E402
from custom_model.atomic_io import json_default, write_atomic  # noqa: E402

from .search import TrainResult  # noqa: E402
from .transfer import Transfer  # noqa: E402


def curve_figure(result: TrainResult, baselines: dict[str, float]):
    """Return fraction per iteration, with horizontal lines for the ``baselines``."""
    fig, ax = plt.subplots(figsize=(6, 3.5))
    it = np.arange(1, len(result.curve) + 1)
    for key, style in (("return", "-o"), ("centre", "--"), ("best", ":")):
        ax.plot(it, [row[key] for row in result.curve], style, label=key, ms=3)
    for name, value in baselines.items():
        ax.axhline(value, color="grey", lw=0.8, ls="-.")
        ax.annotate(name, (1, value), fontsize=8, va="bottom")
    ax.set_xlabel("ARS iteration")
    ax.set_ylabel("return / maximum return")
    c = result.config
    medium = (
        f"the ground law, {c.ground} ground" if c.crawls else f"the {c.law} law, {c.water} water"
    )
    ax.set_title(f"{c.task}: {medium}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def transfer_figure(tr: Transfer):
    """Commanded pressures and the two CoM paths (MuJoCo, reference) side by side."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.plot(tr.t[:-1], tr.command, lw=0.8)
    a.set_xlabel("t [s]")
    a.set_ylabel("commanded pressure [bar]")
    a.set_title("the learned commands (replayed on both)")
    for com, label in ((tr.mujoco_com, "MuJoCo (trained on)"), (tr.reference.com, "reference")):
        b.plot(1e3 * com[:, 0], 1e3 * com[:, 1], label=label)
    b.plot(1e3 * tr.mujoco_com[0, 0], 1e3 * tr.mujoco_com[0, 1], "ko", ms=4, label="start")
    b.set_aspect("equal", adjustable="datalim")
    b.set_xlabel("x [mm]")
    b.set_ylabel("y [mm]")
    b.set_title("centre-of-mass paths")
    b.legend(fontsize=8)
    fig.tight_layout()
    return fig


def write_report(
    folder: str | Path, result: TrainResult, tr: Transfer, baselines: dict[str, float]
) -> dict:
    """Write the figures, report.json and report.html into ``folder``; returns the numbers."""
    folder = Path(folder)
    summary = {
        "config": result.config,
        "iterations": len(result.curve),
        "evaluations": result.evaluations,
        "final_return": result.curve[-1]["return"] if result.curve else None,
        "baselines": baselines,
        "transfer": tr.summary(),
        "theta": result.theta,
    }
    write_atomic(folder / "report.json", json.dumps(summary, default=json_default, indent=1))
    fig1, fig2 = curve_figure(result, baselines), transfer_figure(tr)
    fig1.savefig(folder / "learning_curve.png", dpi=110)
    fig2.savefig(folder / "transfer.png", dpi=110)
    s = tr.summary()
    rows = [
        ["horizontal speed [mm/s]", 1e3 * s["mujoco_speed"], 1e3 * s["reference_speed"]],
        ["along the task direction [mm/s]", 1e3 * s["mujoco_speed_along"]]
        + [1e3 * s["reference_speed_along"]],
        ["body lengths / s", s["mujoco_body_lengths_per_s"], s["reference_body_lengths_per_s"]],
    ]
    base_rows = [[k, v] for k, v in baselines.items()]
    base_rows.append(["learned policy", summary["final_return"]])
    sections = [
        "<h2>Learning curve</h2>",
        html.figure(fig1, "learning curve"),
        html.table(["policy", "return / maximum"], base_rows),
        "<h2>Transfer: the learned commands open-loop on the reference</h2>",
        html.figure(fig2, "transfer"),
        html.table(["measure (second half of the episode)", "MuJoCo", "reference"], rows),
        f"<p>transfer ratio (reference / MuJoCo speed): {html.fmt(s['transfer_ratio'])}</p>",
    ]
    text = html.page(f"softsnake train: {result.config.task}", sections)
    write_atomic(folder / "report.html", text)
    return json.loads(json.dumps(summary, default=json_default))
