"""Matplotlib figures of the cross-validation report (each function returns a Figure)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from custom_model.trajectory import Trajectory

from .convergence import ConvergenceStudy

COLOURS = {"reference": "#1f4e99", "mujoco": "#d2691e"}


def _label(traj: Trajectory) -> str:
    solver = traj.metadata.get("solver", {})
    if "ground" in traj.metadata.get("scenario", {}) and solver.get("water") == "none":
        ground = solver.get("ground")  # dry land: the ground path is the MuJoCo mode
        return f"mujoco (ground {ground})" if traj.backend == "mujoco" and ground else traj.backend
    water = solver.get("water")
    return f"mujoco ({water})" if traj.backend == "mujoco" and water else traj.backend


def paths(ref: Trajectory, mj: Trajectory, title: str = "") -> Figure:
    """Head and centre-of-mass paths seen from above [mm], both backends."""
    fig = Figure(figsize=(7.5, 4.2))
    ax = fig.add_subplot()
    for traj in (ref, mj):
        c = COLOURS[traj.backend]
        ax.plot(
            1e3 * traj.com[:, 0], 1e3 * traj.com[:, 1], color=c, lw=2, label=f"CoM, {_label(traj)}"
        )
        ax.plot(
            1e3 * traj.head[:, 0],
            1e3 * traj.head[:, 1],
            color=c,
            lw=0.8,
            ls="--",
            label=f"head, {_label(traj)}",
        )
        ax.plot(*(1e3 * traj.com[0, :2]), "o", color=c, ms=4)
        ax.plot(*(1e3 * traj.com[-1, :2]), "s", color=c, ms=5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(title or "paths from above (o start, square end)")
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    return fig


def signals(ref: Trajectory, mj: Trajectory) -> Figure:
    """Bend angles, extensions and pressures against time, both backends."""
    fig = Figure(figsize=(7.5, 6.5))
    axes = fig.subplots(3, 1, sharex=True)
    n = ref.bend.shape[1]
    styles = ["-", "--", ":", "-."]
    for traj in (ref, mj):
        c = COLOURS[traj.backend]
        for j in range(n):
            ls = styles[j % len(styles)]
            axes[0].plot(
                traj.t, traj.bend[:, j], color=c, ls=ls, lw=1, label=f"{_label(traj)} m{j + 1}"
            )
            axes[1].plot(traj.t, 1e3 * traj.extension[:, j], color=c, ls=ls, lw=1)
    for k in range(ref.pressure.shape[1]):
        axes[2].plot(ref.t, ref.pressure[:, k], lw=1, label=f"P{k // 2 + 1}{k % 2 + 1}")
    axes[0].set_ylabel("bend phi [rad]")
    axes[1].set_ylabel("extension [mm]")
    axes[2].set_ylabel("pressure [bar]")
    axes[2].set_xlabel("t [s]")
    axes[0].legend(fontsize=6, ncol=2, loc="upper right")
    axes[2].legend(fontsize=6, ncol=ref.pressure.shape[1], loc="upper right")
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig


def _force_against_time(
    ref: Trajectory,
    mj: Trajectory,
    weight: float,
    force: str,
    names: tuple[str, str],
    ylabel: str,
    lower: Callable[[Trajectory], np.ndarray | None],
    lower_label: str,
) -> Figure:
    """Two panels against time: the vertical and horizontal totals of the Trajectory field
    ``force`` (``names``: their legend words) beside the weight, clipped to 4 W when a peak
    (a splash, an impact) exceeds it, and ``lower(traj)`` below."""
    fig = Figure(figsize=(7.5, 5.2))
    axes = fig.subplots(2, 1, sharex=True)
    for traj in (ref, mj):
        c = COLOURS[traj.backend]
        f = getattr(traj, force)
        axes[0].plot(traj.t, f[:, 2], color=c, lw=1.2, label=f"{names[0]}, {_label(traj)}")
        axes[0].plot(
            traj.t,
            np.hypot(f[:, 0], f[:, 1]),
            color=c,
            lw=0.8,
            ls=":",
            label=f"{names[1]}, {_label(traj)}",
        )
        values = lower(traj)
        if values is not None:
            axes[1].plot(traj.t, values, color=c, lw=1, label=_label(traj))
    axes[0].axhline(weight, color="k", lw=0.8, ls="--", label=f"weight {weight:.3f} N")
    top = max(getattr(ref, force)[:, 2].max(), getattr(mj, force)[:, 2].max())
    if top > 4 * weight:  # show the balance, not only the peak
        axes[0].set_ylim(-0.1 * weight, 4 * weight)
        axes[0].set_title(f"peak {names[0]} {top:.1f} N clipped", fontsize=8)
    axes[0].set_ylabel(ylabel)
    axes[1].set_ylabel(lower_label)
    axes[1].set_xlabel("t [s]")
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig


def water_force(ref: Trajectory, mj: Trajectory, weight: float) -> Figure:
    """Total vertical and horizontal water force and the submerged point count against time."""
    return _force_against_time(
        ref, mj, weight, "water_force", ("F_z", "|F_xy|"), "water force [N]",
        lambda traj: traj.n_submerged, "submerged points",
    )  # fmt: skip


def _loaded_percent(traj: Trajectory) -> np.ndarray | None:
    """The share of the contacts with a normal force > 0 [%] per sample (None: no contacts)."""
    if traj.contact_normal is None:
        return None
    return 100 * (traj.contact_normal > 0).sum(axis=1) / traj.contact_normal.shape[1]


def ground_force(ref: Trajectory, mj: Trajectory, weight: float) -> Figure:
    """Total normal ground force and |friction| against time, and the contacts carrying load
    (the contact slices or spheres with a normal force > 0)."""
    return _force_against_time(
        ref, mj, weight, "ground_force", ("N", "|friction|"), "ground force [N]",
        _loaded_percent, "contacts loaded [%]",
    )  # fmt: skip


def contact_map(ref: Trajectory, mj: Trajectory, index: int = -1) -> Figure:
    """The contacts seen from above at one sample, coloured by their normal force per unit of
    the weight's even share (1: the body resting straight), a panel per backend; coordinates
    relative to the centre of mass [mm]."""
    fig = Figure(figsize=(11, 3.0))
    axes = fig.subplots(1, 2)
    for ax, traj in zip(axes, (ref, mj), strict=True):
        if traj.contact_point is None or traj.contact_normal is None:
            ax.set_axis_off()
            continue
        pts = 1e3 * (traj.contact_point[index] - traj.com[index])
        n = traj.contact_normal[index]
        share = max(float(n.sum()), 1e-12) / n.size
        art = ax.scatter(pts[:, 0], pts[:, 1], c=n / share, s=8, cmap="viridis", vmin=0, vmax=2)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.set_title(
            f"{_label(traj)}: {int((n > 0).sum())}/{n.size} loaded, t = {traj.t[index]:.1f} s",
            fontsize=8,
        )
        fig.colorbar(art, ax=ax, label="N / even share")
    fig.tight_layout()
    return fig


def submerged_map(ref: Trajectory, mj: Trajectory, index: int = -1) -> Figure:
    """Skin points in the three orthogonal views at one sample, submerged ones red (the paper's
    Fig. 3), a row per backend; coordinates relative to the body's centre of mass [mm]."""
    fig = Figure(figsize=(11, 4.6))
    axes = fig.subplots(2, 3, gridspec_kw={"width_ratios": [3, 3, 1.3]})
    views = (("x", "y", 0, 1), ("x", "z", 0, 2), ("y", "z", 1, 2))
    for row, traj in enumerate((ref, mj)):
        pts = 1e3 * (traj.skin[index] - traj.com[index])
        wet = traj.submerged[index]
        surf = 1e3 * (0.0 - traj.com[index, 2])
        for col, (a, b, i, j) in enumerate(views):
            ax = axes[row, col]
            ax.scatter(pts[~wet, i], pts[~wet, j], s=4, c="0.6", label="dry")
            ax.scatter(pts[wet, i], pts[wet, j], s=6, c="red", label="submerged")
            if b == "z":
                ax.axhline(surf, color="tab:blue", lw=0.8, label="surface")
            if a == "y":  # the cross-section true to scale; the long views stretched
                ax.set_aspect("equal", adjustable="datalim")
            ax.set_xlabel(f"{a} [mm]")
            ax.set_ylabel(f"{b} [mm]")
            ax.set_title(
                f"{_label(traj)}: {int(wet.sum())} wet, t = {traj.t[index]:.1f} s", fontsize=8
            )
            ax.tick_params(labelsize=7)
    axes[0, 2].legend(fontsize=6, loc="upper right")
    fig.tight_layout()
    return fig


def convergence(study: ConvergenceStudy, names=("head_rms", "bend_rms", "speed_error")) -> Figure:
    """Tracked errors against links per module, log-log, a line per (water, coupling)."""
    fig = Figure(figsize=(10, 3.6))
    axes = fig.subplots(1, len(names))
    combos = list(dict.fromkeys((r.water, r.coupling) for r in study.rows))
    for ax, name in zip(axes, names, strict=True):
        for water, coupling in combos:
            n, e = study.series(water, coupling, name)
            if len(n):
                ls = "-" if coupling == "equality" else ":"
                mk = "o" if water == "law" else "s"
                ax.loglog(n, e, ls=ls, marker=mk, label=f"{water}/{coupling}")
        links = sorted({r.links for r in study.rows})
        if len(links) > 1:
            ref = np.array(links, float)
            n2, e2 = study.series("law", "equality", name)
            if len(n2):
                ax.loglog(
                    ref, e2[0] * (ref / ref[0]) ** -2, color="0.6", lw=0.8, ls="--", label="order 2"
                )
        ax.set_xticks(links, [str(n) for n in links])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("links per module")
        ax.set_title(name, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    return fig
