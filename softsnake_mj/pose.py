"""Posing the MJCF chain from a ``Trajectory`` (which has no joint coordinates).

The base position is the tail, the base frame the least-squares fit of the first skin ring
(its points are tail + r (cos sigma x_b + sin sigma y_b)), and the joints come from each
module's bend and extension through ``qpos_from_reference``.
"""

from __future__ import annotations

import mujoco
import numpy as np

from custom_model.conventions import actuator_lengths
from custom_model.kinematics import euler_from_rotation, euler_rotation, ring_sigma
from custom_model.params import SnakeParams, WaterParams
from custom_model.trajectory import Trajectory

from .model import qpos_from_reference
from .options import DEFAULT_ACTUATION, DEFAULT_ROOT, MjcfOptions


def trajectory_model(
    traj: Trajectory, links_per_module: int | None = None
) -> tuple[SnakeParams, WaterParams, int]:
    """Robot, water and link count to pose ``traj`` with: from its metadata (the scenario it
    ran, and for MuJoCo trajectories their own links per module), defaults otherwise."""
    scenario = traj.metadata.get("scenario", {}) if traj.metadata else {}
    params = SnakeParams(**scenario["params"]) if "params" in scenario else SnakeParams()
    water = WaterParams(**scenario["water"]) if "water" in scenario else WaterParams()
    if links_per_module is None:
        links_per_module = (traj.metadata or {}).get("solver", {}).get("links_per_module")
        links_per_module = int(links_per_module or MjcfOptions().links_per_module)
    n_rings = water.n_rings(params.n_modules)
    if traj.bend.shape[1:] != (params.n_modules,) or traj.backbone.shape[1] != n_rings:
        raise ValueError(
            f"trajectory has {traj.bend.shape[1]} modules and {traj.backbone.shape[1]} rings, "
            f"its parameters say {params.n_modules} and {n_rings}"
        )
    return params, water, links_per_module


def pose_actuation(traj: Trajectory) -> str:
    """The coordinate map to pose ``traj`` with: a MuJoCo trajectory's own actuation (its
    bend and extension came from that map; "spatial" for runs that did not record it), and
    for a reference trajectory "spatial", whose nodes lie on the reference arcs exactly."""
    solver = (traj.metadata or {}).get("solver", {})
    return str(solver.get("actuation", "spatial")) if traj.backend == "mujoco" else "spatial"


def base_rotation(traj: Trajectory, i: int, params: SnakeParams, water: WaterParams) -> np.ndarray:
    """Base frame R_b (3, 3) at sample i, fitted to the first skin ring (module docstring).

    The points are c + r (cos s_k x + sin s_k y) on the uniform sigma grid, so the least-squares
    x and y are (2 / (S r)) sum cos s_k (p_k - c) and the same with sin; z = x cross y.
    """
    sigma = ring_sigma(water)
    rel = traj.skin[i, : sigma.size] - traj.tail[i]
    scale = 2.0 / (sigma.size * params.radius)
    x = scale * np.cos(sigma) @ rel
    y = scale * np.sin(sigma) @ rel
    x /= np.linalg.norm(x)
    y -= (y @ x) * x
    y /= np.linalg.norm(y)
    return np.stack([x, y, np.cross(x, y)], axis=1)


def trajectory_qpos(
    traj: Trajectory,
    i: int,
    params: SnakeParams,
    water: WaterParams,
    links_per_module: int,
    actuation: str = DEFAULT_ACTUATION,
    root: str = DEFAULT_ROOT,
) -> np.ndarray:
    """MuJoCo qpos of the chain posed from sample i of ``traj`` (module docstring), for a
    model of ``links_per_module`` and ``MjcfOptions.actuation``, ``root``."""
    rot = base_rotation(traj, i, params, water)
    q = np.empty(params.n_dof)
    q[0:3] = traj.tail[i]
    q[3:6] = euler_from_rotation(rot)
    q[6::2], q[7::2] = actuator_lengths(traj.bend[i], traj.extension[i], params.radius)
    qpos = qpos_from_reference(q, params, links_per_module, actuation, root)
    # The fitted frame itself, no Euler detour: the root body's pose is the tail's (the
    # Euler frame) times the chain's; replace the Euler frame by the fitted one in it.
    swap = rot @ euler_rotation(*q[3:6]).T  # identity to round-off away from the pole
    root_rot = np.empty(9)
    mujoco.mju_quat2Mat(root_rot, qpos[3:7])
    mujoco.mju_mat2Quat(qpos[3:7], (swap @ root_rot.reshape(3, 3)).reshape(-1))
    qpos[0:3] = q[0:3] + swap @ (qpos[0:3] - q[0:3])
    return qpos
