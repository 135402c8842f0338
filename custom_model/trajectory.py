"""The common output of both backends (SPEC section 7) and the measures taken from it."""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .atomic_io import atomic_open, json_default

__all__ = [
    "ARRAY_FIELDS",
    "Swim",
    "Trajectory",
    "output_times",
    "speed_window",
    "swimming",
    "value_at",
    "window_first",
    "window_swim",
]

ARRAY_FIELDS = (
    "t",
    "com",
    "head",
    "tail",
    "backbone",
    "bend",
    "extension",
    "pressure",
    "skin",
    "skin_force",
    "submerged",
)
# Optional per-slice arrays of a slice water law ("volume", SPEC 4b); None for point laws.
SLICE_FIELDS = ("slice_centre", "slice_force", "slice_moment", "slice_area", "slice_length")
# Optional per-contact arrays of the ground (SPEC 4d; two contacts per slice); None without one.
GROUND_FIELDS = ("contact_point", "contact_normal", "contact_friction")
# Optional arrays saved and loaded when present: the slices, the contacts, the commands.
OPTIONAL_FIELDS = (*SLICE_FIELDS, *GROUND_FIELDS, "pressure_command")


@dataclass
class Trajectory:
    """A simulated run sampled at the output rate.

    Arrays (T samples, n modules, P = 310 skin points):
        t (T,) [s]; com, head, tail (T, 3) [m] (head: tip of module n, tail: base of module 1);
        backbone (T, 10n+1, 3) [m] at the skin-ring xi; bend (T, n) phi_j [rad];
        extension (T, n) mean actuator extension of each module [m]; pressure (T, 2n) [bar];
        skin (T, P, 3) [m]; skin_force (T, P, 3) water force on each point [N];
        submerged (T, P) bool.
    ``backend`` is "reference" or "mujoco"; ``metadata`` holds parameters, water, scenario and
    solver statistics (JSON-serialisable).

    Optional, for a slice water law ("volume", SPEC 4b; None otherwise), S slices:
        slice_centre (T, S, 3) hull centres, where each slice force acts [m]; slice_force
        (T, S, 3) [N]; slice_moment (T, S, 3) pure moments (roll damping) [N m]; slice_area
        (T, S) submerged area A(d) [m^2]; slice_length (T, S) ds [m]. Under such a law
        ``skin_force`` is zeros (no point forces) and ``submerged`` marks the skin points below
        the surface; ``water_force`` sums the slice forces.

    Optional, with a pressure lag (``SnakeParams.pressure_time_constant`` > 0, SPEC 4c; None
    otherwise): pressure_command (T, 2n) the commanded pressures [bar], while ``pressure``
    holds the actual (lagging) ones.

    Optional, with a ground (``Scenario.ground``, SPEC 4d; None otherwise), K = 2 contacts per
    contact slice (slice-major: the tube at +r, then -r): contact_point (T, K, 3) where the
    tube's lowest line meets the ground [m] (its normal and friction act there); contact_normal
    (T, K) the normal force N [N] (upward); contact_friction (T, K, 3) the friction [N].
    ``ground_force`` sums them.
    """

    t: np.ndarray
    com: np.ndarray
    head: np.ndarray
    tail: np.ndarray
    backbone: np.ndarray
    bend: np.ndarray
    extension: np.ndarray
    pressure: np.ndarray
    skin: np.ndarray
    skin_force: np.ndarray
    submerged: np.ndarray
    backend: str
    metadata: dict[str, Any] = field(default_factory=dict)
    slice_centre: np.ndarray | None = None
    slice_force: np.ndarray | None = None
    slice_moment: np.ndarray | None = None
    slice_area: np.ndarray | None = None
    slice_length: np.ndarray | None = None
    contact_point: np.ndarray | None = None
    contact_normal: np.ndarray | None = None
    contact_friction: np.ndarray | None = None
    pressure_command: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.backend not in ("reference", "mujoco"):
            raise ValueError(
                f"Trajectory.backend must be 'reference' or 'mujoco', got {self.backend!r}"
            )
        n_t = len(self.t)
        present = [s for s in OPTIONAL_FIELDS if getattr(self, s) is not None]
        for name in ARRAY_FIELDS + tuple(present):
            a = np.asarray(getattr(self, name))
            if a.shape[:1] != (n_t,):
                raise ValueError(f"Trajectory.{name} has {a.shape[:1]} samples, t has {n_t}")
            if name != "submerged" and not np.all(np.isfinite(a)):
                raise ValueError(f"Trajectory.{name} contains non-finite values")
            setattr(self, name, a)

    def __len__(self) -> int:
        return len(self.t)

    # -- derived measures ---------------------------------------------------------------------
    @property
    def water_force(self) -> np.ndarray:
        """Total water force on the body (T, 3) [N] (of the slices under a slice law)."""
        if self.slice_force is not None:
            return self.slice_force.sum(axis=1)
        return self.skin_force.sum(axis=1)

    @property
    def ground_force(self) -> np.ndarray:
        """Total ground force on the body (T, 3) [N]: the normal forces and the friction."""
        if self.contact_normal is None or self.contact_friction is None:
            return np.zeros((len(self.t), 3))
        out = self.contact_friction.sum(axis=1)
        out[:, 2] += self.contact_normal.sum(axis=1)
        return out

    @property
    def displaced_volume(self) -> np.ndarray:
        """Submerged hull volume sum A ds (T,) [m^3] (slice laws only)."""
        if self.slice_area is None or self.slice_length is None:
            raise ValueError("displaced_volume needs the slices of a slice water law ('volume')")
        return (self.slice_area * self.slice_length).sum(axis=1)

    @property
    def n_submerged(self) -> np.ndarray:
        return self.submerged.sum(axis=1)

    def sample_at(self, time: float) -> int:
        """Index of the sample nearest to ``time``."""
        return int(np.argmin(np.abs(self.t - time)))

    def swimming(self, period: float, n_periods: int = 2) -> Swim:
        """Speed and heading over the last ``n_periods`` full periods (see :func:`swimming`)."""
        return swimming(self.t, self.com, period, n_periods)

    def swimming_speed(self, period: float, n_periods: int = 2) -> float:
        """Mean horizontal CoM speed over the last ``n_periods`` full periods [m/s] (SPEC 6;
        the window's ends interpolated where they fall between samples: :func:`swimming`)."""
        return self.swimming(period, n_periods).speed

    def swimming_heading(self, period: float, n_periods: int = 2) -> float:
        """Direction of the CoM displacement over the last periods, from world +x [rad]."""
        return self.swimming(period, n_periods).heading

    def body_heading(self) -> np.ndarray:
        """Direction from tail to head in the horizontal plane, from world +x (T,) [rad]."""
        d = self.head - self.tail
        return np.arctan2(d[:, 1], d[:, 0])

    # -- persistence -----------------------------------------------------------------------------
    def save(self, path: str | os.PathLike) -> Path:
        """Write an .npz with the arrays and the metadata as JSON; atomic (no half-written file)."""
        path = Path(path)
        if path.suffix != ".npz":
            path = path.with_suffix(".npz")
        arrays = {name: getattr(self, name) for name in ARRAY_FIELDS}
        arrays |= {s: getattr(self, s) for s in OPTIONAL_FIELDS if getattr(self, s) is not None}
        meta = json.dumps(
            {"backend": self.backend, "metadata": self.metadata}, default=json_default
        )
        with atomic_open(path, "wb") as fh:
            np.savez_compressed(fh, __meta__=np.array(meta), **arrays)
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> Trajectory:
        with np.load(path, allow_pickle=False) as data:
            meta = json.loads(str(data["__meta__"]))
            arrays = {name: data[name] for name in ARRAY_FIELDS}
            arrays |= {s: data[s] for s in OPTIONAL_FIELDS if s in data.files}
        return cls(**arrays, backend=meta["backend"], metadata=meta["metadata"])


def output_times(duration: float, rate: float) -> np.ndarray:
    """Sample times 0, 1/rate, ... up to duration (inclusive where it falls on the grid) [s]:
    the output grid of both backends (``duration`` [s], ``rate`` [Hz])."""
    n = int(math.floor(duration * rate + 1e-9))
    return np.arange(n + 1) / rate


INTERPOLATION_POINTS = 4  # samples of the local (cubic) interpolation of the window's ends


def speed_window(t: np.ndarray, period: float, n_periods: int = 2) -> tuple[float, float]:
    """The last ``n_periods`` full gait periods of the samples t (T,) [s] (SPEC 6): (start,
    end) [s], end the last period boundary k T (k integer, periods counted from t = 0) that the
    samples reach to within one sample interval (a run of 3 periods ends at 3 T, where its
    30 Hz grid ends up to a sample short), start = end - n_periods T.

    Raises:
        ValueError: the period is not finite and positive, or the samples do not cover the
            window.
    """
    if not math.isfinite(period) or period <= 0:
        raise ValueError(f"swimming speed needs a finite positive gait period, got {period}")
    step = float(t[-1] - t[-2]) if len(t) > 1 else 0.0
    end = period * math.floor((t[-1] + step) / period + 1e-9)
    if end > t[-1] + step + 1e-9:  # (rounding) the boundary beyond a sample interval
        end -= period
    start = end - n_periods * period
    if start < t[0] - 1e-9 or len(t) < 2:
        raise ValueError(
            f"swimming speed over {n_periods} periods needs {n_periods * period:.2f} s of "
            f"trajectory ending on a period boundary, this one has {t[-1] - t[0]:.2f} s"
        )
    return start, end


def window_first(t: np.ndarray, period: float, n_periods: int = 2) -> int:
    """Index of the first sample the window's measures read (a few before its start: the
    interpolation's), so that a sweep re-derives only the samples from there."""
    start, _ = speed_window(t, period, n_periods)
    i = int(np.searchsorted(t, start - 1e-9))
    return max(0, i - INTERPOLATION_POINTS // 2)


def value_at(t: np.ndarray, values: np.ndarray, time: float) -> np.ndarray:
    """The samples ``values`` (T, ...) at ``time`` [s]: the cubic through the 4 samples nearest
    to it (Lagrange; exact on the grid, O(dt^4) between, and at most one interval beyond the
    last sample), the way the window's ends fall between samples."""
    j = int(np.searchsorted(t, time))
    lo = min(max(j - INTERPOLATION_POINTS // 2, 0), max(len(t) - INTERPOLATION_POINTS, 0))
    idx = np.arange(lo, min(lo + INTERPOLATION_POINTS, len(t)))
    hit = np.flatnonzero(np.abs(t[idx] - time) <= 1e-12 * max(1.0, abs(time)))
    if hit.size:
        return np.array(values[idx[hit[0]]], float)
    ts = t[idx]
    out = np.zeros(np.shape(values)[1:])
    for a, i in enumerate(idx):
        others = np.delete(ts, a)
        w = float(np.prod((time - others) / (ts[a] - others)))
        out = out + w * values[i]
    return out


@dataclass(frozen=True)
class Swim:
    """Swimming over a window: ``speed`` [m/s], the horizontal CoM distance from the window's
    start to its end over its duration (SPEC 6), and ``heading`` [rad], the direction of that
    displacement from world +x."""

    speed: float
    heading: float


def window_swim(t0: float, t1: float, com0: np.ndarray, com1: np.ndarray) -> Swim:
    """:class:`Swim` from the CoM com0 at t0 to com1 at t1 [s, m]: the one definition of
    swimming speed and heading."""
    d = np.asarray(com1)[:2] - np.asarray(com0)[:2]
    return Swim(float(np.hypot(*d) / (t1 - t0)), float(math.atan2(d[1], d[0])))


def swimming(t: np.ndarray, com: np.ndarray, period: float, n_periods: int = 2) -> Swim:
    """:class:`Swim` over the last ``n_periods`` full gait periods (:func:`speed_window`) of
    samples t (T,) [s], com (T, 3) [m], its ends interpolated (:func:`value_at`).

    Raises:
        ValueError: the period is not finite and positive, or the samples are shorter than
            the window.
    """
    start, end = speed_window(t, period, n_periods)
    return window_swim(start, end, value_at(t, com, start), value_at(t, com, end))
