"""The skin points' positions and velocities of :class:`softsnake_mj.water.skin.SkinKernel`
compiled with numba: the per-sample readout of ``simulate`` (every 30 Hz output evaluates 310
points), where the numpy version's ~20 small array operations cost more than the physics steps
between two outputs. Same arithmetic as ``SkinKernel.points_numpy`` (its oracle, compared in
tests/softsnake_mj/test_model.py)."""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def skin_points(
    xpos: np.ndarray,
    anchor: np.ndarray,
    xmat: np.ndarray,
    angle: np.ndarray,
    cvel: np.ndarray,
    com: np.ndarray,
    k: np.ndarray,
    f: np.ndarray,
    rcos: np.ndarray,
    rsin: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ring centres (R, 3), skin positions and velocities (R, S, 3) [m, m/s].

    Args:
        xpos, xmat: the links' positions (nb, 3) and row-major frames (nb, 9).
        anchor: the hinges' anchors (nb - 1, 3).
        angle: each ring's hinge angle (R,) [rad] (of hinge k + 1 for ring interval k).
        cvel: the links' velocities (nb, 6), [angular, linear at ``com``] (MuJoCo's cvel).
        com: the root subtree's centre of mass (3,), cvel's reference point.
        k, f: each ring's node interval k .. k+1 and fraction f.
        rcos, rsin: r cos(sigma), r sin(sigma) of the ring's points (S,).
    """
    n_ring, n_sigma = k.size, rcos.size
    centre = np.empty((n_ring, 3))
    pts = np.empty((n_ring, n_sigma, 3))
    vel = np.empty((n_ring, n_sigma, 3))
    for i in range(n_ring):
        a, b, fi = k[i], k[i] + 1, f[i]
        w0, wh, w1 = (1.0 - fi) ** 2, 2.0 * fi * (1.0 - fi), fi * fi
        ca, sa = np.cos(fi * angle[i]), np.sin(fi * angle[i])
        xh = np.empty(3)
        yh = np.empty(3)
        wv = np.empty(6)
        for j in range(3):
            centre[i, j] = w0 * xpos[a, j] + wh * anchor[a, j] + w1 * xpos[b, j]
            xh[j] = ca * xmat[a, 3 * j] + sa * xmat[a, 3 * j + 2]
            yh[j] = xmat[a, 3 * j + 1]
        for j in range(6):
            wv[j] = (1.0 - fi) * cvel[a, j] + fi * cvel[b, j]
        for s in range(n_sigma):
            r = np.empty(3)
            for j in range(3):
                pts[i, s, j] = centre[i, j] + rcos[s] * xh[j] + rsin[s] * yh[j]
                r[j] = pts[i, s, j] - com[j]
            vel[i, s, 0] = wv[3] + wv[1] * r[2] - wv[2] * r[1]
            vel[i, s, 1] = wv[4] + wv[2] * r[0] - wv[0] * r[2]
            vel[i, s, 2] = wv[5] + wv[0] * r[1] - wv[1] * r[0]
    return centre, pts, vel
