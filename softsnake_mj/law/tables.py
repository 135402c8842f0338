"""The tables the law's step reads: one float array per model, carried in the MJCF.

A model whose water law or ground law acts at every step carries its tables as the custom
numeric ``softsnake_law`` (:func:`numeric_element`): the laws' codes and coefficients, the
chain's skin rings, its slices (the hull's and the ground's), and the ids of the
links and joints (resolved from their names after compilation, :func:`resolve`, which
``softsnake_mj.model.prepare`` calls). The kernel (:mod:`.kernel`) and the readout of every
output sample read the same array, so the step and the outputs cannot sample differently.

Layout: ``HEADER`` slots, then the arrays at the offsets the header records (``O_*`` slots).
Integers (ids, counts) are stored as doubles: exact below 2^53.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

from custom_model.params import GroundParams, SnakeParams, WaterParams
from custom_model.water import WATER_LAWS, make_water_law

from ..model.geometry import ChainGeometry, hinge_sides

NAME = "softsnake_law"
MAGIC = 7.3190127e8  # slot 0 of the tables: how the kernel recognises them (and their layout)
# Header slots.
(
    S_MAGIC, S_LAW, S_GROUND, S_RESOLVED, S_NB, S_NRING, S_NSIGMA, S_NSLICE, S_NCONTACT_SLICE,
    S_NMODULE, S_NLINK, S_MAX_DAMPING, S_ROOT_BODY,
    O_BODY, O_HINGE_JNT, O_HINGE_QPOS, O_SLIDE_QPOS, O_SLIDE_DOF, O_HINGE_DOF, O_INV_MASS,
    O_ROLL_RATE, O_RING_K, O_RING_F, O_RCOS, O_RSIN, O_CHAIN, O_POINTS, O_VOLUME, O_GROUND,
    O_SLICE_MODULE, O_SLICE_K, O_SLICE_FRAC, O_SLICE_WEIGHT, O_CONTACT_MODULE, O_CONTACT_K,
    O_CONTACT_FRAC, O_CONTACT_WEIGHT, O_PARENT_LINK,
    HEADER,
) = range(39)  # fmt: skip
# The chain block (O_CHAIN): what a slice's place on the chain and a module's length are computed
# from (the hinge sides u0, w of the straight chain, L0, whether the actuation is "fixed"), r and
# the module's mass.
C_U0, C_W_SIDE, C_REST, C_FIXED, C_RADIUS, C_MODULE_MASS = range(6)
CHAIN_BLOCK = 6
# The volume block (O_VOLUME): the law's 8 coefficients (custom_model.compiled.volume_law's
# LawCoeffs order), the hull offset e and the damping-rate bound's gains.
V_LAW = 0
V_OFFSET, V_QUAD, V_LIN = range(8, 11)
VOLUME_BLOCK = 11
# The points block (O_POINTS): drag gain, support stiffness, damping, surface (PointsCoeffs).
POINTS_BLOCK = 4
# The ground block (O_GROUND): the law's 9 coefficients (custom_model.compiled.ground_law's
# GroundCoeffs order).
GROUND_BLOCK = 9
# userdata of a model with tables: what the last evaluation left (the stepper reads it).
U_RATE, U_STATUS, U_VALUE, U_INDEX = range(4)
N_USERDATA = 4
# Largest explicit damping factor dt x rate of a law step before it is split or scaled (at 1 a
# body's heave stops dead in one step; beyond, the velocity reverses: a numerical bounce).
MAX_DAMPING_STEP = 0.9


class _Packer:
    """Appends arrays after the header and records their offsets in it."""

    def __init__(self) -> None:
        self.header = np.zeros(HEADER)
        self.parts: list[np.ndarray] = []
        self.size = HEADER

    def add(self, slot: int, values: np.ndarray | list[float]) -> None:
        arr = np.asarray(values, float).reshape(-1)
        self.header[slot] = self.size
        self.parts.append(arr)
        self.size += arr.size

    def array(self) -> np.ndarray:
        return np.concatenate([self.header, *self.parts])


def _chain_slices(xi: np.ndarray, n: int, N: int) -> tuple[np.ndarray, ...]:
    """Module, step k and arc fraction f in [0, 1] of step k of slices at global xi (the modal
    kinematics': module j spans xi in [j, j + 1], its steps jN .. jN + N - 1)."""
    g = xi * N
    k = np.minimum(np.floor(g + 1e-9).astype(int), n * N - 1)
    return np.minimum(np.floor(xi).astype(int), n - 1), k, g - k


def build(
    params: SnakeParams,
    water: WaterParams,
    geo: ChainGeometry,
    actuation: str,
    law: str | None = None,
    ground: GroundParams | None = None,
    root_link: int = 0,
) -> np.ndarray:
    """The tables of a chain (ids unresolved: see :func:`resolve`).

    Args:
        params, water, geo: the robot, the water and its chain.
        actuation: ``MjcfOptions.actuation`` (how a module's length is read from its joints).
        law: the water law that acts at every step (a ``WaterParams.model`` name); default
            ``water.model``. "none" gives the skin rings alone (the readout of a model whose
            water MuJoCo runs natively, or of no water).
        ground: the ground whose law acts at every step, or None.
        root_link: the link that carries the free joint (``softsnake_mj.model.root``).
    """
    law = water.model if law is None else law
    nb, n, N = geo.nb, geo.n, geo.N
    p = _Packer()
    h = p.header
    h[S_MAGIC], h[S_LAW], h[S_RESOLVED] = MAGIC, WATER_LAWS[law].code, 0.0
    h[S_GROUND] = 1.0 if ground is not None else 0.0
    h[S_NB], h[S_NRING], h[S_NSIGMA] = nb, geo.ring_body.size, geo.sigma.size
    h[S_NMODULE], h[S_NLINK], h[S_MAX_DAMPING] = n, N, MAX_DAMPING_STEP
    h[S_ROOT_BODY] = -1.0
    for slot, size in (
        (O_BODY, nb), (O_HINGE_JNT, nb - 1), (O_HINGE_QPOS, nb - 1), (O_SLIDE_QPOS, nb - 1),
        (O_SLIDE_DOF, nb - 1), (O_HINGE_DOF, nb - 1), (O_INV_MASS, nb), (O_ROLL_RATE, nb),
    ):  # fmt: skip
        p.add(slot, np.full(size, -1.0))  # ids and masses: resolve() fills them
    p.add(O_PARENT_LINK, parent_links(nb, root_link))
    p.add(O_RING_K, geo.ring_body)
    p.add(O_RING_F, geo.ring_frac)
    p.add(O_RCOS, np.cos(geo.sigma) * geo.radius)
    p.add(O_RSIN, np.sin(geo.sigma) * geo.radius)
    u0, w_side = hinge_sides(params, N, 0.0)
    chain = np.zeros(CHAIN_BLOCK)
    chain[C_U0], chain[C_W_SIDE], chain[C_REST] = float(u0), w_side, params.rest_length
    chain[C_FIXED] = 1.0 if actuation == "fixed" else 0.0
    chain[C_RADIUS], chain[C_MODULE_MASS] = params.radius, params.module_mass
    p.add(O_CHAIN, chain)
    points = np.zeros(POINTS_BLOCK)
    volume = np.zeros(VOLUME_BLOCK)
    xi, weight = np.zeros(0), np.zeros(0)
    if law == "points":
        from custom_model.compiled.points_law import points_coeffs

        points[:] = points_coeffs(make_water_law(water))
    elif law == "volume":
        from custom_model.compiled.volume_law import law_coeffs

        vlaw = make_water_law(water, gravity=params.gravity, samples=("hull",))
        xi, weight = vlaw.slice_xi(n)
        r, half = water.hull_radius, 0.5 * water.density
        # Bounds of the damping rates for the split (docs/volume.md, "MuJoCo"): the largest
        # drag gain per unit speed and the linear heave gain, per slice length.
        quad = half * max(
            water.normal_drag_coefficient * 2 * r,
            water.tangential_drag_coefficient * 2 * math.pi * r,
        )
        volume[V_LAW : V_LAW + 8] = law_coeffs(water, params.gravity)
        volume[V_OFFSET], volume[V_QUAD] = water.hull_offset, quad
        volume[V_LIN] = water.heave_damping * 2 * r
    groundb = np.zeros(GROUND_BLOCK)
    gxi, gweight = np.zeros(0), np.zeros(0)
    if ground is not None:
        from custom_model.compiled.ground_law import ground_coeffs

        groundb[:] = ground_coeffs(ground)
        gxi, gweight = ground.slice_xi(n)
    p.add(O_POINTS, points)
    p.add(O_VOLUME, volume)
    p.add(O_GROUND, groundb)
    h[S_NSLICE], h[S_NCONTACT_SLICE] = xi.size, gxi.size
    for slots, x, wt in (
        ((O_SLICE_MODULE, O_SLICE_K, O_SLICE_FRAC, O_SLICE_WEIGHT), xi, weight),
        ((O_CONTACT_MODULE, O_CONTACT_K, O_CONTACT_FRAC, O_CONTACT_WEIGHT), gxi, gweight),
    ):
        for slot, values in zip(slots, (*_chain_slices(x, n, N), wt), strict=True):
            p.add(slot, values)
    return p.array()


def parent_links(nb: int, root_link: int) -> np.ndarray:
    """Each link's parent link in the chain's tree rooted at ``root_link`` (-1 for the root):
    the structure the kernel checks the resolved body ids against."""
    k = np.arange(nb)
    return np.where(k > root_link, k - 1, np.where(k < root_link, k + 1, -1))


def consistent(model: mujoco.MjModel, tables: np.ndarray) -> bool:
    """Whether the tables' body ids are the model's chain: every link's body has the body of
    its parent link as its parent (what the kernel checks at every call)."""
    nb = int(tables[S_NB])
    body = tables[int(tables[O_BODY]) :][:nb].astype(int)
    parent = tables[int(tables[O_PARENT_LINK]) :][:nb].astype(int)
    if np.any(body < 0) or np.any(body >= model.nbody):
        return False
    inner = parent >= 0
    return bool(np.all(model.body_parentid[body[inner]] == body[parent[inner]]))


def resolve(model: mujoco.MjModel, tables: np.ndarray) -> None:
    """Fill the tables' ids and masses from ``model`` (links ``link{k}``, joints ``slide{k}``,
    ``hinge{k}``): body ids, joint ids, qpos and dof addresses, 1 / m and c_r / I_roll per
    link, the root body (whose subtree CoM is MuJoCo's c-frame origin). In place.

    Raises:
        ValueError: a link or joint of the tables is missing from the model.
    """
    obj = mujoco.mjtObj
    nb = int(tables[S_NB])

    def ids(kind: int, names: list[str]) -> np.ndarray:
        out = np.array([mujoco.mj_name2id(model, kind, s) for s in names])
        if np.any(out < 0):
            missing = names[int(np.argmax(out < 0))]
            raise ValueError(f"the model has no {missing!r}: it is not a softsnake chain")
        return out

    body = ids(obj.mjOBJ_BODY, [f"link{k}" for k in range(nb)])
    hinge = ids(obj.mjOBJ_JOINT, [f"hinge{k}" for k in range(1, nb)])
    slide = ids(obj.mjOBJ_JOINT, [f"slide{k}" for k in range(1, nb)])

    def put(slot: int, values: np.ndarray) -> None:
        start = int(tables[slot])
        tables[start : start + values.size] = values

    put(O_BODY, body)
    put(O_HINGE_JNT, hinge)
    put(O_HINGE_QPOS, model.jnt_qposadr[hinge])
    put(O_SLIDE_QPOS, model.jnt_qposadr[slide])
    put(O_SLIDE_DOF, model.jnt_dofadr[slide])
    put(O_HINGE_DOF, model.jnt_dofadr[hinge])
    put(O_INV_MASS, 1.0 / model.body_mass[body])
    roll = tables[int(tables[O_VOLUME]) + V_LAW + 7]  # c_r (0 under the points law)
    put(O_ROLL_RATE, roll / model.body_inertia[body, 2])
    tables[S_ROOT_BODY] = model.body_rootid[body[0]]
    tables[S_RESOLVED] = 1.0


def find(model: mujoco.MjModel) -> np.ndarray | None:
    """The model's tables (a view of its ``numeric_data``: writable), or None."""
    for i in range(model.nnumeric):
        start, size = int(model.numeric_adr[i]), int(model.numeric_size[i])
        if size > HEADER and model.numeric_data[start] == MAGIC:
            return model.numeric_data[start : start + size]
    return None


def numeric_element(root: ET.Element, tables: np.ndarray) -> None:
    """Declare the tables as the model's custom numeric (exact: 17 significant digits) and the
    userdata the kernel reports through."""
    custom = ET.SubElement(root, "custom")
    data = " ".join(repr(float(v)) for v in tables)
    ET.SubElement(custom, "numeric", name=NAME, size=str(tables.size), data=data)
