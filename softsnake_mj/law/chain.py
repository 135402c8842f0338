"""Where a slice of the modal kinematics sits on MuJoCo's chain, and how a force on it reaches
the links.

The slice laws (the hull's, the ground's) sample the chain itself: the slice at arc fraction f
of step k (between link k's node x_k and link k+1's node x_(k+1), through hinge k's anchor a)
sits on the quadratic Bezier

    c = g^2 x_k + 2 f' g a + f'^2 x_(k+1),  g = 1 - f'

at the parameter f' that puts it at the fraction f of the step's arc (legs u = u0 + s_k and w:
f' = f (u + w) / (u + sqrt(u^2 + (w - u) f (u + w)))), with link k's frame turned by f theta_k
about the hinge axis y (x' = cos x + sin z, t = -sin x + cos z, ds = weight L_j, L_j the module's
length as ``reference_from_qpos`` reads it). A point P = c + r of the slice's section moves at
the exact time derivative of that map (``docs/volume.md``, "The sample velocity"):

    v(P) = g^2 v_k(x_k) + 2 f' g v_(k+1)(a) + f'^2 v_(k+1)(x_(k+1)) + dc/du u' + omega x r,
    omega = (1 - f) omega_k + f omega_(k+1)

(the anchor and the far node ride on link k+1, omega is the turned frame's rate), and a force F
at P with a moment M acts through that map's transpose: g^2 F at x_k on link k, (1 - g^2) F at
(2 f' g a + f'^2 x_(k+1)) / (1 - g^2) on link k+1, the moment r x F + M shared (1 - f, f),
and F . dc/du on slide k: power-conjugate by construction.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .access import ident as _id
from .tables import (
    C_FIXED,
    C_REST,
    C_U0,
    C_W_SIDE,
    O_BODY,
    O_CHAIN,
    O_HINGE_JNT,
    O_HINGE_QPOS,
    O_SLIDE_DOF,
    O_SLIDE_QPOS,
    S_NLINK,
    S_NMODULE,
)  # fmt: skip

# Rows of one chain sample (SAMPLE_ROWS, 3): the backbone point c, the slice's axes x', y, t,
# its angular velocity, c's velocity, dc/du, the near node, the far point (2 f' g a + f'^2
# x_(k+1)) and (g^2, f, k).
P, X, Y, Z, W, VP, DCDU, NEAR, FAR, SCAL = range(10)
SAMPLE_ROWS = 10


@njit(cache=True, error_model="numpy")
def module_lengths(tab: np.ndarray, qpos: np.ndarray, lengths: np.ndarray) -> None:
    """Current module lengths L_j (n,) [m], as ``reference_from_qpos`` reads them: the arc
    through each module's nodes (the sum of chord / sinc(theta / 2) over its steps), or
    L0 + the sum of its slides under the "fixed" actuation."""
    chain = int(tab[O_CHAIN])
    fixed = tab[chain + C_FIXED] > 0.0
    u0, w = tab[chain + C_U0], tab[chain + C_W_SIDE]
    n_link = int(tab[S_NLINK])
    for j in range(int(tab[S_NMODULE])):
        acc = 0.0
        for i in range(n_link):
            k = j * n_link + i
            slide = qpos[_id(tab, O_SLIDE_QPOS, k)]
            if fixed:
                acc += slide
                continue
            th = qpos[_id(tab, O_HINGE_QPOS, k)]
            u = u0 + slide
            chord = math.sqrt(u * u + w * w + 2.0 * u * w * math.cos(th))
            y = math.pi * (th * (0.5 / math.pi)) if th != 0.0 else math.pi * 1.0e-20
            acc += chord / (math.sin(y) / y)
        lengths[j] = tab[chain + C_REST] + acc if fixed else acc


@njit(cache=True, error_model="numpy")
def chain_sample(
    tab: np.ndarray, k: int, f: float, qpos: np.ndarray, qvel: np.ndarray, xpos: np.ndarray,
    xmat: np.ndarray, xanchor: np.ndarray, cvel: np.ndarray, com: np.ndarray, out: np.ndarray,
) -> None:  # fmt: skip
    """The slice at arc fraction f of step k into ``out`` (SAMPLE_ROWS, 3) (the module
    docstring; ``com`` is the c-frame origin of ``cvel``)."""
    chain = int(tab[O_CHAIN])
    u0, w = tab[chain + C_U0], tab[chain + C_W_SIDE]
    u = u0 + qpos[_id(tab, O_SLIDE_QPOS, k)]
    root_d = math.sqrt(u * u + (w - u) * f * (u + w))
    den = u + root_d
    fb = f * (u + w) / den
    dfb = f * (den - (u + w) * (1.0 + u * (1.0 - f) / root_d)) / (den * den)
    g = 1.0 - fb
    b0, b1, b2 = g * g, 2.0 * fb * g, fb * fb
    i0, i1 = _id(tab, O_BODY, k), _id(tab, O_BODY, k + 1)
    ang = f * qpos[_id(tab, O_HINGE_QPOS, k)]
    ca, sa = math.cos(ang), math.sin(ang)
    a = _id(tab, O_HINGE_JNT, k)
    for q in range(3):
        m0, m1, m2 = xmat[i0, 3 * q], xmat[i0, 3 * q + 1], xmat[i0, 3 * q + 2]  # row q of R_k
        out[NEAR, q] = xpos[i0, q]
        out[FAR, q] = b1 * xanchor[a, q] + b2 * xpos[i1, q]
        out[P, q] = b0 * out[NEAR, q] + out[FAR, q]
        out[X, q] = ca * m0 + sa * m2
        out[Y, q] = m1
        out[Z, q] = ca * m2 - sa * m0
        out[W, q] = (1.0 - f) * cvel[i0, q] + f * cvel[i1, q]
        out[DCDU, q] = (2.0 * g * (xanchor[a, q] - xpos[i0, q])
                        + 2.0 * fb * (xpos[i1, q] - xanchor[a, q])) * dfb  # fmt: skip
    out[SCAL, 0], out[SCAL, 1], out[SCAL, 2] = b0, f, k
    # v(c) = b0 v_k(near) + (b1 + b2) v_(k+1) + w_(k+1) x (far - (b1 + b2) o) + dc/du u'
    b12 = b1 + b2
    udot = qvel[_id(tab, O_SLIDE_DOF, k)]
    p0, p1, p2 = out[NEAR, 0] - com[0], out[NEAR, 1] - com[1], out[NEAR, 2] - com[2]
    q0 = out[FAR, 0] - b12 * com[0]
    q1 = out[FAR, 1] - b12 * com[1]
    q2 = out[FAR, 2] - b12 * com[2]
    a0, a1, a2 = cvel[i0, 0], cvel[i0, 1], cvel[i0, 2]
    c0, c1, c2 = cvel[i1, 0], cvel[i1, 1], cvel[i1, 2]
    out[VP, 0] = (b0 * (cvel[i0, 3] + a1 * p2 - a2 * p1) + b12 * cvel[i1, 3]
                  + c1 * q2 - c2 * q1 + out[DCDU, 0] * udot)  # fmt: skip
    out[VP, 1] = (b0 * (cvel[i0, 4] + a2 * p0 - a0 * p2) + b12 * cvel[i1, 4]
                  + c2 * q0 - c0 * q2 + out[DCDU, 1] * udot)  # fmt: skip
    out[VP, 2] = (b0 * (cvel[i0, 5] + a0 * p1 - a1 * p0) + b12 * cvel[i1, 5]
                  + c0 * q1 - c1 * q0 + out[DCDU, 2] * udot)  # fmt: skip


@njit(cache=True, error_model="numpy")
def point_velocity(smp: np.ndarray, r: np.ndarray, out: np.ndarray) -> None:
    """out (3,) = the velocity of the material point c + r of the sample's section."""
    w = smp[W]
    out[0] = smp[VP, 0] + (w[1] * r[2] - w[2] * r[1])
    out[1] = smp[VP, 1] + (w[2] * r[0] - w[0] * r[2])
    out[2] = smp[VP, 2] + (w[0] * r[1] - w[1] * r[0])


@njit(cache=True, error_model="numpy")
def apply_sample(smp: np.ndarray, point: np.ndarray, f: np.ndarray, m: np.ndarray,
                 body: np.ndarray, slide: np.ndarray) -> None:  # fmt: skip
    """The force f at ``point`` (on the sample's section) and the moment m through the map's
    transpose: the links' wrenches (force, moment about the world origin) into body (nb, 6),
    the slide's share into slide (nb - 1,)."""
    near, turn, k = smp[SCAL, 0], smp[SCAL, 1], int(smp[SCAL, 2])
    r0, r1, r2 = point[0] - smp[P, 0], point[1] - smp[P, 1], point[2] - smp[P, 2]
    t0 = r1 * f[2] - r2 * f[1] + m[0]  # the moment r x f + m the frame's rate carries
    t1 = r2 * f[0] - r0 * f[2] + m[1]
    t2 = r0 * f[1] - r1 * f[0] + m[2]
    nd, far = smp[NEAR], smp[FAR]
    body[k, 0] += near * f[0]
    body[k, 1] += near * f[1]
    body[k, 2] += near * f[2]
    body[k, 3] += near * (nd[1] * f[2] - nd[2] * f[1]) + (1.0 - turn) * t0
    body[k, 4] += near * (nd[2] * f[0] - nd[0] * f[2]) + (1.0 - turn) * t1
    body[k, 5] += near * (nd[0] * f[1] - nd[1] * f[0]) + (1.0 - turn) * t2
    body[k + 1, 0] += (1.0 - near) * f[0]
    body[k + 1, 1] += (1.0 - near) * f[1]
    body[k + 1, 2] += (1.0 - near) * f[2]
    body[k + 1, 3] += far[1] * f[2] - far[2] * f[1] + turn * t0
    body[k + 1, 4] += far[2] * f[0] - far[0] * f[2] + turn * t1
    body[k + 1, 5] += far[0] * f[1] - far[1] * f[0] + turn * t2
    slide[k] += f[0] * smp[DCDU, 0] + f[1] * smp[DCDU, 1] + f[2] * smp[DCDU, 2]


@njit(cache=True, error_model="numpy")
def slide_forces(tab: np.ndarray, slide: np.ndarray, qfrc: np.ndarray) -> None:
    """qfrc += the samples' shares on the slides."""
    for k in range(slide.shape[0]):
        qfrc[_id(tab, O_SLIDE_DOF, k)] += slide[k]


__all__ = [
    "SAMPLE_ROWS", "apply_sample", "chain_sample", "module_lengths", "point_velocity",
    "slide_forces",
]  # fmt: skip
