"""The rest shape the equality-coupled chain must take under constant pressures.

A constant pressure is balanced with zero tendon tension, so each tendon settles at exactly
L0 + k_p P / K; the chain's site-to-site chords are shorter than the reference's arcs, which
makes the chain over-bend by about phi^3 / (24 N^2) (derivation and figures in
``docs/mujoco.md``, "Rest shape").
"""

from __future__ import annotations

import math

import numpy as np

from custom_model.params import SnakeParams

from .coordinates import reference_from_qpos
from .geometry import hinge_sides


def tendon_chords(params: SnakeParams, N: int, theta: float, slide: float) -> tuple[float, float]:
    """Site-to-site lengths [m] of actuators 1 and 2 across one joint (hinge angle theta
    [rad], slide [m]): sqrt(((u + w) cos(theta/2) +- 2 r sin(theta/2))^2 + (u - w)^2
    sin^2(theta/2))."""
    u, w = hinge_sides(params, N, slide)
    r = params.radius
    c, sn = math.cos(theta / 2), math.sin(theta / 2)
    return (
        math.hypot((u + w) * c + 2 * r * sn, (u - w) * sn),
        math.hypot((u + w) * c - 2 * r * sn, (u - w) * sn),
    )


def _solve_joint(params: SnakeParams, N: int, target: np.ndarray) -> np.ndarray:
    """(theta, slide) of one module's joints whose N chords are the tendon lengths target."""
    r, a = params.radius, params.rest_length / N

    def chords(x: np.ndarray) -> np.ndarray:
        return np.array(tendon_chords(params, N, float(x[0]), float(x[1])))

    t1, t2 = target
    x = np.array([(t1 - t2) / (2 * r), 0.5 * (t1 + t2) - a])
    for _ in range(50):
        res = chords(x) - target
        if np.abs(res).max() < 1e-15:
            break
        jac = np.empty((2, 2))
        for i in range(2):
            dx = np.zeros(2)
            dx[i] = 1e-7
            jac[:, i] = (chords(x + dx) - chords(x - dx)) / 2e-7
        x = x - np.linalg.solve(jac, res)
    return x


def rest_shape_prediction(
    params: SnakeParams, pressures: np.ndarray, links_per_module: int
) -> tuple[np.ndarray, np.ndarray]:
    """Bend phi [rad] and extension [m] per module the equality-coupled chain with spatial
    actuator tendons must rest at (fixed ones rest at the reference's exactly).

    N d_k(theta, s) = L0 + k_p P_k / K for both actuators (d_k the exact chords of
    :func:`tendon_chords`), solved by Newton's method and mapped by
    :func:`reference_from_qpos`.
    """
    p = np.asarray(pressures, float)
    n, N, r = params.n_modules, links_per_module, params.radius
    target = (params.rest_length + params.pressure_gain * p / params.stiffness).reshape(n, 2) / N
    qpos = np.zeros(7 + 2 * n * N)
    qpos[3] = 1.0
    for j in range(n):
        theta, slide = _solve_joint(params, N, target[j])
        qpos[7 + 2 * j * N : 7 + 2 * (j + 1) * N : 2] = slide
        qpos[8 + 2 * j * N : 8 + 2 * (j + 1) * N : 2] = theta
    q = reference_from_qpos(qpos, params, N, "spatial", "tail")  # the spatial chords, tail layout
    return (q[6::2] - q[7::2]) / (2 * r), 0.5 * (q[6::2] + q[7::2])
