"""Conventions both backends share (SPEC sections 2 and 5), written once.

- A module's two actuator extensions l_j1, l_j2 give its bend phi_j = (l_j1 - l_j2) / (2 r) and
  its mean extension (l_j1 + l_j2) / 2 (:func:`bend_extension`, inverse
  :func:`actuator_lengths`).
- The base's Euler angles Z-Y-X (alpha, beta, gamma) have the angular velocity
  omega = E(alpha, beta) (alpha', beta', gamma') in world axes (:func:`euler_rate_matrix`).
- The wave of SPEC 5, P_jk(t) = offset + amplitude sin(omega t + (k-1) phi_a +
  (j-1) delta), phi_a the phase between a module's two actuators (pi: the serpentine wave
  bends; 0: an extension wave), optionally faded in over ``ramp_time`` (:func:`wave_pressures`).

No solver or scipy import: ``softsnake_mj`` and the compiled reference use these too.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike


def bend_extension(l1: ArrayLike, l2: ArrayLike, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Bend phi = (l1 - l2) / (2 r) [rad] and mean extension (l1 + l2) / 2 [m] of modules whose
    actuator extensions are l1, l2 [m] (any matching shapes); ``radius`` is r [m]."""
    l1, l2 = np.asarray(l1, float), np.asarray(l2, float)
    return (l1 - l2) / (2.0 * radius), 0.5 * (l1 + l2)


def actuator_lengths(
    phi: ArrayLike, extension: ArrayLike, radius: float
) -> tuple[np.ndarray, np.ndarray]:
    """Actuator extensions l1 = e + r phi, l2 = e - r phi [m]: the inverse of
    :func:`bend_extension` for bend phi [rad], mean extension e [m] and radius r [m]."""
    phi, extension = np.asarray(phi, float), np.asarray(extension, float)
    return extension + radius * phi, extension - radius * phi


def euler_rate_matrix(alpha: float, beta: float) -> np.ndarray:
    """E (3, 3) with omega = E @ (alpha', beta', gamma') [rad/s] in world axes.

    R_b = Rz(alpha) Ry(beta) Rx(gamma) R0 (SPEC 2): the columns of E are the rotation axes of
    the three rates in world, z, Rz(alpha) y and Rz(alpha) Ry(beta) x. E is singular at
    cos(beta) = 0, the Euler singularity.
    """
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    return np.array([[0.0, 0.0, 1.0], [-sa, ca, 0.0], [ca * cb, sa * cb, -sb]]).T


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis, row-wise with broadcasting (cheaper than ``np.cross``
    on the small arrays of a step)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def wave_phases(n_modules: int, delta: float, actuator_phase: float = math.pi) -> np.ndarray:
    """Phases (k-1) phi_a + (j-1) delta of P11, P12, P21, ... (2n,) [rad] (phi_a the
    ``actuator_phase``, pi by default: the paper's antagonistic pair)."""
    j = np.repeat(np.arange(n_modules), 2)
    k = np.tile(np.arange(2), n_modules)
    return k * actuator_phase + j * delta


def ramp_envelope(times: ArrayLike, ramp_time: float) -> np.ndarray:
    """The fade-in e(t) in [0, 1]: 3 s^2 - 2 s^3 with s = t / ramp_time for t < ramp_time, else
    1 (and 1 everywhere when ``ramp_time`` is 0).

    C1: e(0) = e'(0) = 0 and e(T) = 1, e'(T) = 0, so neither the pressure nor its rate jumps
    (the stiff solver would otherwise have to resolve a step at t = 0 or t = T).
    """
    t = np.asarray(times, float)
    if ramp_time <= 0.0:
        return np.ones_like(t)
    s = np.clip(t / ramp_time, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


def wave_pressures(
    times: ArrayLike,
    n_modules: int,
    amplitude: float,
    offset: float,
    omega: float,
    delta: float,
    ramp_time: float = 0.0,
    actuator_phase: float = math.pi,
) -> np.ndarray:
    """The wave of SPEC 5 [bar] at ``times`` [s]: shape ``(*times.shape, 2n)``.

    P_jk(t) = offset + e(t) amplitude sin(omega t + (k-1) phi_a + (j-1) delta), j the module
    from the tail, k = 1, 2 the actuator, phi_a = ``actuator_phase`` (pi: the serpentine
    wave; 0: both actuators in phase, an extension wave), e the C1 fade-in of
    :func:`ramp_envelope` over ``ramp_time`` [s] (0: none, the paper's step start). Amplitude
    and offset in bar, omega in rad/s, delta and phi_a in rad. No range check here (``Gait``
    checks its bounds).
    """
    t = np.asarray(times, float)
    phase = omega * t[..., None] + wave_phases(n_modules, delta, actuator_phase)
    wave = amplitude * np.sin(phase)
    if ramp_time > 0.0:
        wave = ramp_envelope(t, ramp_time)[..., None] * wave
    return offset + wave
