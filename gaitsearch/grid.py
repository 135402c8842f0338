"""The gait grid: serpentine waves (:class:`GaitPoint`), their checks and the grid syntax.

One gait is the wave ``P_jk(t) = offset + amplitude sin(omega t + (k-1) phi + (j-1) delta)``
of SPEC section 5 (delta [rad], omega [rad/s], amplitude and offset [bar], phi the
``actuator_phase`` [rad]: pi, the paper's, bends each module; 0 stretches it, an extension wave;
between them the module bends and stretches at once, the concertina-like waves of a crawl). A
grid is every combination of value lists written ``START:STOP:COUNT``, ``a,b,c`` or one value,
each number an arithmetic expression of literals and ``pi`` (:func:`parse_values`).
"""

from __future__ import annotations

import ast
import itertools
import math
import operator
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from custom_model import GAIT1, GAIT2, Gait, SnakeParams

GRID_FIELDS = ("delta", "omega", "amplitude", "offset", "actuator_phase")
KEY_DIGITS = 10  # significant digits of the float parameters in a row key
BENDING = math.pi  # the paper's actuator phase (Gait's default): rows keep their keys there
GRID_DEFAULTS = {
    "delta": "0:pi:17",
    "omega": "0.5",
    "amplitude": "1.5",
    "offset": "1.5",
    "actuator_phase": "pi",
}
GRID_RANGES = {  # the Gait field checks; pressures are checked against max_pressure separately
    "delta": (-100.0, 100.0),
    "omega": (0.0, 1e4),
    "amplitude": (0.0, 100.0),
    "offset": (0.0, 100.0),
    "actuator_phase": (-100.0, 100.0),
}


def num(x: float) -> str:
    """``x`` as the stable text of row keys (KEY_DIGITS significant digits)."""
    return f"{float(x):.{KEY_DIGITS}g}"


# -- grid syntax ---------------------------------------------------------------------------------
_OPS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
    ast.USub: operator.neg,
    ast.UAdd: operator.pos,
}


def eval_number(text: str, name: str = "value") -> float:
    """A number written as an arithmetic expression of literals and ``pi`` (``"pi/8"``,
    ``"2*pi/3"``, ``"0.25"``); anything else is a ValueError naming ``name``."""

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            if isinstance(node.value, bool):
                raise ValueError
            return float(node.value)
        if isinstance(node, ast.Name) and node.id == "pi":
            return math.pi
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.operand))
        raise ValueError

    try:
        value = ev(ast.parse(text.strip(), mode="eval"))
    except (SyntaxError, ValueError, TypeError, ZeroDivisionError, OverflowError):
        raise ValueError(
            f"{name}: cannot read {text!r} as a number (use numbers, pi, + - * / ** and "
            "parentheses, e.g. pi/8)"
        ) from None
    if not math.isfinite(value):
        raise ValueError(f"{name}: {text!r} is not finite")
    return value


def parse_values(text: str, name: str = "value") -> list[float]:
    """Grid values from ``START:STOP:COUNT`` (COUNT >= 2 evenly spaced values, both ends
    included, as ``numpy.linspace``), a comma list ``a,b,c`` or a single value; every number
    may be an expression with ``pi``. Duplicates are dropped, the order kept."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError(f"{name}: empty grid; give START:STOP:COUNT, a comma list or a value")
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise ValueError(f"{name}: a range is START:STOP:COUNT, got {text!r}")
        start, stop = eval_number(parts[0], name), eval_number(parts[1], name)
        try:
            count = int(parts[2])
        except ValueError:
            raise ValueError(f"{name}: COUNT in {text!r} must be an integer >= 2") from None
        if count < 2:
            raise ValueError(f"{name}: COUNT in {text!r} must be an integer >= 2, got {count}")
        values = np.linspace(start, stop, count).tolist()
    else:
        values = [eval_number(part, name) for part in text.split(",")]
    return list(dict.fromkeys(values))


# -- the gaits -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class GaitPoint:
    """One wave: delta [rad], omega [rad/s], amplitude and offset [bar], actuator_phase [rad]
    (pi: serpentine, each module bends; 0: an extension wave)."""

    delta: float
    omega: float
    amplitude: float = 1.5
    offset: float = 1.5
    actuator_phase: float = BENDING

    def gait(self) -> Gait:
        return Gait(
            self.amplitude,
            self.offset,
            self.omega,
            self.delta,
            name=self.label or "wave",
            actuator_phase=self.actuator_phase,
        )

    @property
    def period(self) -> float:
        return 2.0 * math.pi / self.omega

    @property
    def label(self) -> str:
        """ "gait1" or "gait2" for the paper's two gaits, else ""."""
        for gait in (GAIT1, GAIT2):
            ref = (gait.delta, gait.omega, gait.amplitude, gait.offset, gait.actuator_phase)
            pairs = zip(self, ref, strict=True)
            if all(math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) for a, b in pairs):
                return gait.name
        return ""

    def __iter__(self) -> Iterator[float]:
        return iter((self.delta, self.omega, self.amplitude, self.offset, self.actuator_phase))


PAPER_POINTS = tuple(
    GaitPoint(g.delta, g.omega, g.amplitude, g.offset, g.actuator_phase) for g in (GAIT1, GAIT2)
)


def check_point(point: GaitPoint, max_pressure: float) -> None:
    """ValueError naming the field and its range unless ``point`` is a valid wave."""
    for name, value in zip(GRID_FIELDS, point, strict=True):
        lo, hi = GRID_RANGES[name]
        low_ok = value > lo if name == "omega" else value >= lo
        if not (math.isfinite(value) and low_ok and value <= hi):
            bracket = "(" if name == "omega" else "["
            raise ValueError(f"{name} must be in {bracket}{lo:g}, {hi:g}], got {value:g}")
    lo, hi = point.offset - point.amplitude, point.offset + point.amplitude
    if lo < -1e-12 or hi > max_pressure + 1e-12:
        raise ValueError(
            f"offset +- amplitude must stay in [0, {max_pressure:g}] bar (max_pressure), got "
            f"[{lo:g}, {hi:g}] bar for offset={point.offset:g}, amplitude={point.amplitude:g}"
        )


def make_grid(
    delta: Sequence[float],
    omega: Sequence[float],
    amplitude: Sequence[float] = (1.5,),
    offset: Sequence[float] = (1.5,),
    max_pressure: float = SnakeParams().max_pressure,
    paper_gaits: bool = True,
    actuator_phase: Sequence[float] = (BENDING,),
) -> list[GaitPoint]:
    """Every combination of the values (and the paper's gaits 1 and 2 when ``paper_gaits``),
    each checked by :func:`check_point`; duplicates dropped."""
    values = itertools.product(delta, omega, amplitude, offset, actuator_phase)
    points = [GaitPoint(*p) for p in values]
    if paper_gaits:
        points += PAPER_POINTS
    if not points:
        raise ValueError("the grid is empty")
    for p in points:
        check_point(p, max_pressure)
    unique: dict[tuple[str, ...], GaitPoint] = {}
    for p in points:
        unique.setdefault(tuple(num(v) for v in p), p)
    return list(unique.values())
