"""Compiled pressure gaits: the serpentine wave of SPEC 5 (with its fade-in) and constant gaits.

The numpy ``Gait.pressures`` (through ``custom_model.conventions.wave_pressures``) is the
specification. A ``Gait.from_function`` (a Python callable) cannot run inside compiled code: such
scenarios run on the numpy path (see :func:`custom_model.compiled.model.supported`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

WAVE = 0
CONSTANT = 1


class Pressures(NamedTuple):
    """A gait the compiled code can evaluate.

    kind: ``WAVE`` or ``CONSTANT``; offset, amplitude [bar]; omega [rad/s]; ramp_time [s]
    (0: none); phases: (2n,) (k-1) actuator_phase + (j-1) delta [rad]; values: (2n,) constant
    pressures [bar].
    """

    kind: int
    offset: float
    amplitude: float
    omega: float
    ramp_time: float
    phases: np.ndarray
    values: np.ndarray


@njit(cache=True)
def envelope(t: float, ramp_time: float) -> float:
    """The C1 fade-in 3 s^2 - 2 s^3, s = t / ramp_time clipped to [0, 1] (1 without a ramp)."""
    if ramp_time <= 0.0:
        return 1.0
    s = min(max(t / ramp_time, 0.0), 1.0)
    return s * s * (3.0 - 2.0 * s)


@njit(cache=True)
def pressures(gait: Pressures, t: float, out: np.ndarray) -> None:
    """The 2n pressures [bar] at time t [s] into ``out``."""
    if gait.kind == CONSTANT:
        out[:] = gait.values
        return
    e = envelope(t, gait.ramp_time) * gait.amplitude
    for i in range(out.shape[0]):
        out[i] = gait.offset + e * np.sin(gait.omega * t + gait.phases[i])
