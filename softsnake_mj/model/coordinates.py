"""Maps between the reference's coordinates Q, Q' (SPEC 2) and the chain's qpos, qvel.

Per module (bend phi, length L = L0 + mean extension): every hinge turns theta = phi / N and
every slide makes the node-to-node chord the chord of the reference arc, so equal joints put
the nodes on the module's circle at its arc spacing (``docs/mujoco.md``, "Coordinates").
"""

from __future__ import annotations

import mujoco
import numpy as np

from custom_model.conventions import actuator_lengths, bend_extension, euler_rate_matrix
from custom_model.kinematics import euler_from_rotation, euler_rotation, ring_sigma
from custom_model.params import SnakeParams, WaterParams

from ..options import ACTUATIONS, DEFAULT_ACTUATION, DEFAULT_LINKS, DEFAULT_ROOT
from .geometry import hinge_sides
from .root import chain_to, joint_addresses, pose, root_node


def sinc(x: np.ndarray) -> np.ndarray:
    """sin(x) / x, with its Taylor series near 0 (no 0/0)."""
    x = np.asarray(x, float)
    small = np.abs(x) < 1e-4
    safe = np.where(small, 1.0, x)
    return np.where(small, 1.0 - x * x / 6.0, np.sin(safe) / safe)


def _check_actuation(actuation: str) -> None:
    if actuation not in ACTUATIONS:
        raise ValueError(f"actuation must be one of {ACTUATIONS}, got {actuation!r}")


def qpos_from_reference(
    q: np.ndarray,
    params: SnakeParams,
    links_per_module: int = DEFAULT_LINKS,
    actuation: str = DEFAULT_ACTUATION,
    root: str = DEFAULT_ROOT,
) -> np.ndarray:
    """MuJoCo qpos of the reference coordinates Q (SPEC 2).

    Free joint: base position and quat(R_b), R_b = Rz(alpha) Ry(beta) Rx(gamma) R0. Module j
    (bend phi_j, extension e_j, length L_j = L0 + e_j): every hinge theta = phi_j / N; under
    ``actuation`` "spatial" (``MjcfOptions.actuation``) every slide such that the
    node-to-node chord sqrt(u^2 + w^2 + 2 u w cos theta) equals the chord 2 (L_j/N)
    sin(theta/2) / theta of the reference arc; under "fixed" every slide e_j / N, which makes
    the fixed actuator tendons sum s + r sum theta = e_j +- r phi_j the reference's l exactly.
    ``root`` "middle" (``MjcfOptions.root``): the free joint holds the middle node's pose,
    reached from the tail through the joints (:mod:`softsnake_mj.model.root`).
    """
    q = np.asarray(q, float)
    n, N = params.n_modules, links_per_module
    _check_actuation(actuation)
    if q.shape != (params.n_dof,):
        raise ValueError(f"q must have {params.n_dof} values, got shape {q.shape}")
    phi, ext = bend_extension(q[6::2], q[7::2], params.radius)
    length = params.rest_length + ext
    theta = phi / N
    if actuation == "fixed":
        u, u0 = ext / N, 0.0
    else:
        chord = length / N * sinc(theta / 2)
        u0, w = hinge_sides(params, N, 0.0)
        u = -w * np.cos(theta) + np.sqrt(chord**2 - (w * np.sin(theta)) ** 2)
    qpos = np.empty(7 + 2 * n * N)
    slides, hinges = np.repeat(u - u0, N), np.repeat(theta, N)
    base = pose(q[0:3], euler_rotation(*q[3:6]))
    m = root_node(n * N + 1, root)
    if m:
        u_hinge, w = hinge_sides(params, N, slides)
        base = base @ chain_to(m, u_hinge, hinges, w)
    qpos[0:3] = base[:3, 3]
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(base[:3, :3]).reshape(-1))
    qpos[3:7] = quat
    slide_adr, hinge_adr = joint_addresses(n * N, root)
    qpos[slide_adr] = slides
    qpos[hinge_adr] = hinges
    return qpos


def qvel_from_reference(
    q: np.ndarray,
    qd: np.ndarray,
    params: SnakeParams,
    links_per_module: int = DEFAULT_LINKS,
    actuation: str = DEFAULT_ACTUATION,
    root: str = DEFAULT_ROOT,
) -> np.ndarray:
    """MuJoCo qvel of the reference rates Q' at Q.

    Free joint: world linear velocity of the base and its angular velocity in the base frame
    (MuJoCo's convention), from the Euler rates; joints: the directional derivative of
    :func:`qpos_from_reference` along Q' (central difference, relative error ~1e-9).
    """
    q, qd = np.asarray(q, float), np.asarray(qd, float)
    N = links_per_module
    qvel = np.zeros(6 + 2 * params.n_modules * N)
    if root != "tail":
        return _qvel_by_differences(q, qd, params, N, actuation, root)
    qvel[0:3] = qd[0:3]
    qvel[3:6] = euler_rotation(*q[3:6]).T @ (euler_rate_matrix(q[3], q[4]) @ qd[3:6])
    scale = float(np.abs(qd[6:]).max()) if qd.size > 6 else 0.0
    if scale > 0.0:
        eps = 1e-6
        hi = qpos_from_reference(q + eps * qd / scale, params, N, actuation, root)
        lo = qpos_from_reference(q - eps * qd / scale, params, N, actuation, root)
        qvel[6:] = (hi[7:] - lo[7:]) / (2 * eps) * scale
    return qvel


def _qvel_by_differences(
    q: np.ndarray, qd: np.ndarray, params: SnakeParams, N: int, actuation: str, root: str
) -> np.ndarray:
    """qvel of Q' by central differences of the whole qpos map (the root body's velocity
    depends on the joints' rates too): world linear velocity, body-frame angular velocity
    (``mju_subQuat``), joint rates; relative error ~1e-9."""
    qvel = np.zeros(6 + 2 * params.n_modules * N)
    scale = float(np.abs(qd).max())
    if scale == 0.0:
        return qvel
    eps = 1e-6
    hi = qpos_from_reference(q + eps * qd / scale, params, N, actuation, root)
    lo = qpos_from_reference(q - eps * qd / scale, params, N, actuation, root)
    qvel[0:3] = (hi[0:3] - lo[0:3]) / (2 * eps) * scale
    ang = np.empty(3)
    mujoco.mju_subQuat(ang, hi[3:7], lo[3:7])
    qvel[3:6] = ang / (2 * eps) * scale
    qvel[6:] = (hi[7:] - lo[7:]) / (2 * eps) * scale
    return qvel


def module_shape(
    qpos: np.ndarray,
    params: SnakeParams,
    links_per_module: int = DEFAULT_LINKS,
    actuation: str = DEFAULT_ACTUATION,
    root: str = DEFAULT_ROOT,
) -> tuple[np.ndarray, np.ndarray]:
    """Bend phi [rad] and length L [m] of every module (n,) of a chain state, as
    :func:`reference_from_qpos` reads them (without the base pose, which the per-sample
    outputs do not need)."""
    n, N = params.n_modules, links_per_module
    _check_actuation(actuation)
    slide_adr, hinge_adr = joint_addresses(n * N, root)
    theta = qpos[hinge_adr].reshape(n, N)
    phi = theta.sum(axis=1)
    if actuation == "fixed":
        return phi, params.rest_length + qpos[slide_adr].reshape(n, N).sum(axis=1)
    u, w = hinge_sides(params, N, qpos[slide_adr].reshape(n, N))
    chord = np.sqrt(u * u + w * w + 2 * u * w * np.cos(theta))
    return phi, (chord / sinc(theta / 2)).sum(axis=1)


def reference_from_qpos(
    qpos: np.ndarray,
    params: SnakeParams,
    links_per_module: int = DEFAULT_LINKS,
    actuation: str = DEFAULT_ACTUATION,
    root: str = DEFAULT_ROOT,
    tail_pose: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """Reference coordinates Q of a chain state: the inverse of :func:`qpos_from_reference`.

    Per module phi = sum theta_k; under "spatial" actuation L = sum c_k (theta_k/2) /
    sin(theta_k/2), c_k the node-to-node chord: the arc length of the circle through the
    nodes (exact for equal joints, a consistent mean otherwise); under "fixed" L = L0 + sum
    s_k (what the fixed actuator tendons measure). The base comes from the tail body's pose:
    ``tail_pose`` = (position (3,), rotation (3, 3)) where known (mjData's ``xpos``, ``xmat``
    of link0 after kinematics), else from qpos (through the joints for root "middle").
    """
    qpos = np.asarray(qpos, float)
    n, N = params.n_modules, links_per_module
    slide_adr, hinge_adr = joint_addresses(n * N, root)
    slides, hinges = qpos[slide_adr], qpos[hinge_adr]
    phi, length = module_shape(qpos, params, N, actuation, root)
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, qpos[3:7] / np.linalg.norm(qpos[3:7]))
    base = pose(qpos[0:3], rot.reshape(3, 3))
    m = root_node(n * N + 1, root)
    if tail_pose is not None:
        base = pose(np.asarray(tail_pose[0]), np.asarray(tail_pose[1]).reshape(3, 3))
    elif m:
        u_hinge, w_hinge = hinge_sides(params, N, slides)
        base = base @ np.linalg.inv(chain_to(m, u_hinge, hinges, w_hinge))
    q = np.empty(params.n_dof)
    q[0:3] = base[:3, 3]
    q[3:6] = euler_from_rotation(base[:3, :3])
    q[6::2], q[7::2] = actuator_lengths(phi, length - params.rest_length, params.radius)
    return q


def floating_qpos(
    params: SnakeParams,
    water: WaterParams,
    links_per_module: int,
    actuation: str = DEFAULT_ACTUATION,
    root: str = DEFAULT_ROOT,
) -> np.ndarray:
    """Straight pose with the keel just below the surface (where the step is linearised)."""
    q = np.zeros(params.n_dof)
    q[2] = water.surface_z - params.radius * np.sin(ring_sigma(water)).min() - 5e-4
    return qpos_from_reference(q, params, links_per_module, actuation, root)
