"""What one gait's run gives: :class:`Measures` over the speed window of SPEC section 6."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from custom_model.trajectory import speed_window, swimming, value_at


@dataclass(frozen=True)
class Measures:
    """The results of one gait over its speed window (the last two periods, SPEC 6).

    Attributes:
        speed: xy distance of the centre of mass over the window / its duration [m/s] (SPEC 6).
        speed_bl: the same in body lengths per second [1/s].
        heading: direction of the window's CoM displacement [deg from world +x, the snake's
            initial axis].
        heading_drift: turn of the swimming direction from the first to the second period of
            the window [deg per period] (the path's curvature; from the CoM, since the
            tail-to-head chord of a snake curled by the wave is no body axis).
        water_force_xy: mean |horizontal water force| [N].
        water_force_z: mean vertical water force [N] (the weight when floating).
    """

    speed: float
    speed_bl: float
    heading: float
    heading_drift: float
    water_force_xy: float
    water_force_z: float


def measure(
    t: np.ndarray, com: np.ndarray, force: np.ndarray, period: float, body_length: float
) -> Measures:
    """The :class:`Measures` of the last two periods of samples that end the run (from
    ``custom_model.trajectory.window_first`` on, or all of them).

    Args:
        t (W,) [s]; com (W, 3) [m]; force (W, 3) total water force [N];
        period: gait period [s]; body_length: n L0 [m].
    """
    swim = swimming(t, com, period, 2)  # the one definition of speed and heading (SPEC 6)
    start, end = speed_window(t, period, 2)
    c0, c1, c2 = (value_at(t, com, x) for x in (start, end - period, end))
    d1, d2 = c1[:2] - c0[:2], c2[:2] - c1[:2]
    turn = math.atan2(d1[0] * d2[1] - d1[1] * d2[0], d1 @ d2)  # signed angle d1 -> d2
    inside = (t >= start - 1e-9) & (t <= end + 1e-9)
    return Measures(
        speed=swim.speed,
        speed_bl=swim.speed / body_length,
        heading=math.degrees(swim.heading),
        heading_drift=math.degrees(turn),
        water_force_xy=float(np.mean(np.hypot(force[inside, 0], force[inside, 1]))),
        water_force_z=float(np.mean(force[inside, 2])),
    )
