"""The physics step: the stability limit of the linearised scheme and the default step.

What each integrator treats implicitly, why the support stays explicit and the measured
margins behind SAFETY and SAFETY_NATIVE are in ``docs/mujoco.md`` ("Time step and integrator").
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import replace

import mujoco
import numpy as np

from custom_model.params import GroundParams, SnakeParams, WaterParams
from custom_model.water.volume import hull_section

from ..law.tables import MAX_DAMPING_STEP
from ..options import MjcfOptions
from ..water.coefficients import water_coefficients
from ..water.mode import acting_ground, acting_water
from . import native_ground
from .assemble import probe_model
from .coordinates import floating_qpos
from .geometry import chain_geometry

RELAXATION_STEPS = 10  # steps per actuator relaxation time eta / K, at least
SAFETY = 0.5  # fraction of the linear stability limit used as the step (nonlinear margin)
SAFETY_NATIVE = 0.8  # the same for the native water (softer impact, see derive_timestep)
# The same for the native ground's contact modes (the body's roll, heave and pitch on its tubes,
# linear and damped; measured margins in docs/native-ground.md, "Step"); the chain's own modes
# keep SAFETY.
SAFETY_NATIVE_GROUND = 0.8
STEP_RANGE = (1e-6, 0.05)  # s, where the limit is searched


def keel_jacobians(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    params: SnakeParams,
    water: WaterParams,
    links_per_module: int,
) -> np.ndarray:
    """d z / d qvel (P_keel, nv) of the skin points on the keel rows (where the floating
    snake is supported), each on its nearest link at its straight-pose offset (the skin sites
    of the "points" model; the native model carries none)."""
    geo = chain_geometry(params, water, links_per_module)
    skin_body, skin_local = geo.skin_layout()
    jacp = np.zeros((3, model.nv))
    out = []
    for i in geo.keel_points():
        body = model.body(f"link{skin_body[i]}").id  # by name: root "middle" renumbers
        point = data.xpos[body] + data.xmat[body].reshape(3, 3) @ skin_local[i]
        mujoco.mj_jac(model, data, jacp, None, point, body)
        out.append(jacp[2].copy())
    return np.array(out)


def tendon_jacobian(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """d tendon length / d qvel (ntendon, nv) by central differences on the manifold."""
    nv = model.nv
    jac = np.empty((model.ntendon, nv))
    q0 = data.qpos.copy()
    eps = 1e-7
    for i in range(nv):
        dv = np.zeros(nv)
        for sign in (1.0, -1.0):
            dv[i] = sign * eps
            data.qpos[:] = q0
            mujoco.mj_integratePos(model, data.qpos, dv, 1.0)
            mujoco.mj_fwdPosition(model, data)
            if sign > 0:
                hi = data.ten_length.copy()
            else:
                jac[:, i] = (hi - data.ten_length) / (2 * eps)
    data.qpos[:] = q0
    mujoco.mj_fwdPosition(model, data)
    return jac


def float_depth(params: SnakeParams, water: WaterParams) -> float:
    """The volume law's floating depth d0 [m] of the hull centre of a straight body at rest:
    rho A(d0) L0 = m per module (SPEC 4b), by bisection on the monotone A(d)."""
    target = params.module_mass / (water.density * params.rest_length)
    lo, hi = -water.hull_radius, water.hull_radius
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if float(hull_section(np.array([mid]), water.hull_radius).area[0]) < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def hull_jacobians(
    model: mujoco.MjModel, data: mujoco.MjData, geo_nb: int, offset: float
) -> np.ndarray:
    """d z / d qvel (nb, nv) of each link's hull centre, its node moved by ``offset`` [m]
    along the link's y (the hull side; the volume law's float acts there)."""
    jacp = np.zeros((3, model.nv))
    out = []
    for k in range(geo_nb):
        body = model.body(f"link{k}").id  # by name: root "middle" renumbers
        point = data.xpos[body] + offset * data.xmat[body].reshape(3, 3)[:, 1]
        mujoco.mj_jac(model, data, jacp, None, point, body)
        out.append(jacp[2].copy())
    return np.array(out)


def _support(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
) -> tuple[np.ndarray, np.ndarray]:
    """The water support in qvel space, stiffness and damping (nv, nv), of the law that acts
    (its native approximation's where MuJoCo runs it natively): the points law's k_w, c_w on
    every keel point (the native coefficients under "native"); the volume law's float
    linearised at its depth d0, rho g w(d0) and c_v w(d0) per length on each link's share,
    at its hull centre; zero without water."""
    mode = acting_water(water, options)
    nv = model.nv
    if mode == "none":
        return np.zeros((nv, nv)), np.zeros((nv, nv))
    if water.model == "volume":
        geo = chain_geometry(params, water, options.links_per_module)
        sec = hull_section(np.array([float_depth(params, water)]), water.hull_radius)
        share = np.full(geo.nb, 2 * geo.h)
        share[[0, -1]] = geo.h
        jz = hull_jacobians(model, data, geo.nb, water.hull_offset)
        k = water.density * params.gravity * float(sec.width[0]) * share
        c = water.heave_damping * float(sec.width[0]) * share
        return jz.T @ (k[:, None] * jz), jz.T @ (c[:, None] * jz)
    k_w, c_w = water.support_stiffness, water.support_damping
    if mode == "native":
        coef = water_coefficients(water, options)
        k_w, c_w = coef.support_stiffness, coef.support_damping
    jz = keel_jacobians(model, data, params, water, options.links_per_module)
    jj = jz.T @ jz
    return k_w * jj, c_w * jj


def _ground_support(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    params: SnakeParams,
    ground: GroundParams | None,
    options: MjcfOptions,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The ground's stiffness, damping and added mass in qvel space (nv, nv) of a body resting
    on it. The ground law: k_g / 2 and c_g / 2 per length on each tube (at +- r along each
    link's x) over each link's share of the body, an external force. MuJoCo's native contacts
    (:func:`_native_ground_support`): the same spring and damper, their friction's slip slopes,
    and the added masses through which MuJoCo's solver holds them. Zero without a ground."""
    nv = model.nv
    mode = acting_ground(ground, options)
    if mode == "native":
        return _native_ground_support(model, data, ground)
    zero = np.zeros((nv, nv))
    if mode != "law":
        return zero, zero.copy(), zero.copy()
    geo = chain_geometry(params, WaterParams(), options.links_per_module)
    share = np.full(geo.nb, 2 * geo.h)
    share[[0, -1]] = geo.h
    jacp = np.zeros((3, nv))
    rows, weights = [], []
    for k in range(geo.nb):
        body = model.body(f"link{k}").id
        frame = data.xmat[body].reshape(3, 3)
        for side in (1.0, -1.0):
            mujoco.mj_jac(
                model, data, jacp, None, data.xpos[body] + side * geo.radius * frame[:, 0], body
            )
            rows.append(jacp[2].copy())
            weights.append(0.5 * share[k])
    jz, w = np.array(rows), np.array(weights)
    return (
        jz.T @ ((ground.stiffness * w)[:, None] * jz),
        jz.T @ ((ground.damping * w)[:, None] * jz),
        zero,
    )


def _native_ground_support(
    model: mujoco.MjModel, data: mujoco.MjData, ground: GroundParams
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """MuJoCo's native ground contacts linearised on the straight body, every contact pressing
    (``softsnake_mj.model.native_ground``): on each contact row (the normal, across and along
    the tube) its force (a_ref - a_1) / R is the spring K d / R and damper B / R, explicit
    (a_ref is evaluated at the step's start), and the added mass 1 / R, which the constraint
    solver holds implicitly with the mass matrix: it enters M. Rows at the capsules' end-sphere
    bottoms, the pairs' own parameters (:func:`native_ground.capsule_calibrations`)."""
    nv = model.nv
    names = native_ground.capsule_names(
        native_ground.link_count(model), native_ground.capsule_count(model)
    )
    cals = native_ground.capsule_calibrations(model, ground)
    up = np.array([0.0, 0.0, 1.0])
    jacp = np.zeros((3, nv))
    stiff, damp, mass = (np.zeros((nv, nv)) for _ in range(3))
    for name, cal in zip(names, cals, strict=True):
        g = model.geom(name).id
        axis = data.geom_xmat[g].reshape(3, 3)[:, 2]  # across the body, +r to -r
        across = axis - axis[2] * up
        across /= np.linalg.norm(across)
        along = np.cross(up, across)
        damping = (cal.damping, *cal.slip_damping)
        added = (cal.normal_mass, *cal.tangent_mass)
        for side in (-1.0, 1.0):
            point = data.geom_xpos[g] + side * model.geom_size[g, 1] * axis
            point[2] -= model.geom_size[g, 0]
            mujoco.mj_jac(model, data, jacp, None, point, int(model.geom_bodyid[g]))
            rows = (jacp[2].copy(), across @ jacp, along @ jacp)
            for row, c, m in zip(rows, damping, added, strict=True):
                outer = np.outer(row, row)
                damp += c * outer
                mass += m * outer
            stiff += cal.stiffness * np.outer(rows[0], rows[0])
    return stiff, damp, mass


def ground_rate(params: SnakeParams, ground: GroundParams) -> float:
    """The ground law's explicit rate [1/s] of a body resting on it: the friction's slip rate
    mu_max g / v_s while it sticks (the regularised friction is a damper of mu N / v_s on the
    mass N / g it carries) and the normal damping's c_g / lambda (lambda the mass per length),
    the larger of the two: they act in other directions."""
    mu = max(ground.mu_forward, ground.mu_backward, ground.mu_lateral)
    per_length = params.module_mass / params.rest_length
    return max(mu * params.gravity / ground.slip_speed, ground.damping / per_length)


def _dof_stiffness(model: mujoco.MjModel) -> np.ndarray:
    """The joint springs per dof (nv,) (slides and hinges; the free joint has none)."""
    out = np.zeros(model.nv)
    one_dof = (int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE))
    for j in np.flatnonzero(np.isin(model.jnt_type, one_dof)):
        out[model.jnt_dofadr[j]] = model.jnt_stiffness[j]
    return out


def _split_terms(
    model: mujoco.MjModel,
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    ground: GroundParams | None = None,
) -> tuple[np.ndarray, ...]:
    """M and the implicit and explicit K and D at the floating pose: (M, K_i, K_e, D_i, D_e)."""
    data = mujoco.MjData(model)
    data.qpos[:] = floating_qpos(
        params, water, options.links_per_module, options.actuation, options.root
    )
    mujoco.mj_forward(model, data)
    nv = model.nv
    mass = np.zeros((nv, nv))
    mujoco.mj_fullM(model, data, mass)
    jt = tendon_jacobian(model, data)
    k_t = jt.T @ (model.tendon_stiffness[:, None] * jt)
    k_t[np.diag_indices(nv)] += _dof_stiffness(model)  # the modal coupling's joint springs
    d_t = jt.T @ (model.tendon_damping[:, None] * jt)
    zero = np.zeros((nv, nv))
    implicit_d = options.integrator in ("implicitfast", "implicit", "discrete")
    implicit_k = options.integrator == "discrete"
    d_i, d_e = (d_t, zero.copy()) if implicit_d else (zero.copy(), d_t.copy())
    if options.integrator == "RK4":  # RK4: every damping explicit, joint damping too
        d_e = d_e + np.diag(model.dof_damping)
    else:  # joint damping: implicit under MuJoCo's Euler and the implicit integrators
        d_i = d_i + np.diag(model.dof_damping)
    k_i, k_e = (k_t, zero.copy()) if implicit_k else (zero.copy(), k_t.copy())
    k_s, d_s = _support(model, data, params, water, options)
    k_g, d_g, m_g = _ground_support(model, data, params, ground, options)
    mass += m_g  # the native contacts' added mass (zero under the ground law)
    k_e, d_e = k_e + k_g, d_e + d_g  # the ground law: an external force, explicit
    # The points law is an external force: explicit everywhere. The native support's
    # actuators enter the implicit integrators' velocity derivatives (their damping) and,
    # under "discrete", its position derivatives too (measured: the drop floats at 1/30 s).
    native = acting_water(water, options) == "native"
    k_i, k_e = (k_i + k_s, k_e) if implicit_k and native else (k_i, k_e + k_s)
    d_i, d_e = (d_i + d_s, d_e) if implicit_d and native else (d_i, d_e + d_s)
    return mass, k_i, k_e, d_i, d_e


def _deflate(terms: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
    """Remove the force-free motions (rigid drift): they decouple exactly in the
    M-orthogonal complement and would only add defective unit eigenvalues to the test."""
    m_r, ki_r, ke_r, di_r, de_r = terms
    _, sv, vt = np.linalg.svd(ki_r + ke_r + di_r + de_r)
    null = vt[np.sum(sv > 1e-9 * sv.max()) :].T
    if not null.shape[1]:
        return terms
    _, sv2, vt2 = np.linalg.svd(null.T @ m_r)
    comp = vt2[np.sum(sv2 > 1e-12 * sv2.max()) :].T
    return tuple(comp.T @ a @ comp for a in terms)


def _spectral_radius(terms: tuple[np.ndarray, ...]) -> Callable[[float], float]:
    """dt -> spectral radius of one step's amplification matrix,
    (M + dt D_i + dt^2 K_i) v' = (M - dt D_e) v - dt K x,  x' = x + dt v'."""
    m_r, ki_r, ke_r, di_r, de_r = terms
    dim = m_r.shape[0]
    k_r = ki_r + ke_r

    def radius(dt: float) -> float:
        a_inv = np.linalg.inv(m_r + dt * di_r + dt * dt * ki_r)
        b = a_inv @ (m_r - dt * de_r)
        c = a_inv @ k_r
        amp = np.block([[np.eye(dim) - dt * dt * c, dt * b], [-dt * c, b]])
        return float(np.abs(np.linalg.eigvals(amp)).max())

    return radius


def stability_limit(
    model: mujoco.MjModel,
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    ground: GroundParams | None = None,
    *,
    settled: Callable[[float, float], bool] | None = None,
) -> float:
    """Largest step [s] in STEP_RANGE at which the linearised semi-implicit scheme is stable.

    Linearised at the straight floating pose (M from MuJoCo, tendon stiffness and damping
    sum k_i J_i^T J_i, the support on the keel points) with what ``options.integrator``
    treats implicitly; bisection on the spectral radius of the amplification matrix (40
    geometric halvings of STEP_RANGE: a relative width of 1e-11). With everything implicit
    (discrete, native) every step is stable: the upper end is returned.

    ``settled(lo, hi)`` ends the bisection early, returning ``lo``, once the caller needs the
    limit no closer than the bracket [lo, hi] that holds it (:func:`derive_timestep` rounds
    it to a divisor of 1/30 s: ~10 halvings instead of 40).
    """
    radius = _spectral_radius(_deflate(_split_terms(model, params, water, options, ground)))
    lo, hi = STEP_RANGE
    if radius(hi) <= 1.0 + 1e-9:
        return hi
    for _ in range(40):
        if settled is not None and settled(lo, hi):
            break
        mid = math.sqrt(lo * hi)
        if radius(mid) <= 1.0 + 1e-9:
            lo = mid
        else:
            hi = mid
    return lo


def support_damping_rate(
    model: mujoco.MjModel, params: SnakeParams, water: WaterParams, links_per_module: int
) -> float:
    """The points law's explicit support damping rate max_b c_w n_b / m_b [1/s] of the
    floating chain with its keel rows wet (n_b the blend weights (1 - f, f) of the keel points
    link b carries, m_b its mass): what the law's kernel reports and the stepper compares with
    MAX_DAMPING_STEP / dt (``softsnake_mj.stepper``)."""
    geo = chain_geometry(params, water, links_per_module)
    ring = geo.keel_points() // geo.sigma.size
    k, f = geo.ring_body[ring], geo.ring_frac[ring]
    carried = np.zeros(geo.nb)
    np.add.at(carried, k, 1 - f)
    np.add.at(carried, k + 1, f)
    mass = np.array([model.body_mass[model.body(f"link{b}").id] for b in range(geo.nb)])
    return float((carried * (water.support_damping / mass)).max())


@functools.lru_cache(maxsize=128)  # a pure function of frozen inputs
def derive_timestep(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    ground: GroundParams | None = None,
) -> float:
    """The default step [s]: a safety fraction of :func:`stability_limit` (SAFETY, or
    SAFETY_NATIVE for the native water), at most (eta / K) / RELAXATION_STEPS (accuracy:
    resolve the actuators' relaxation time even where nothing limits stability) and, where the
    points law acts at every step, at most MAX_DAMPING_STEP over :func:`support_damping_rate`
    (so a floating step never needs the split of ``softsnake_mj.stepper``: the split is for a
    splash or a deep roll, and Python-free runs, which damp instead of splitting, then take
    the same steps as ``simulate``), rounded down to a divisor of 1/30 s so that the paper's
    30 Hz outputs fall on steps; where the ground law acts at every step, at most
    MAX_DAMPING_STEP over :func:`ground_rate` (its friction sticks a resting body, a damper
    of rate mu g / v_s); with MuJoCo's native ground contacts, SAFETY of the chain's own limit
    and at most SAFETY_NATIVE_GROUND of the limit with the contacts (the explicit spring,
    damper and slip slopes that MuJoCo's solver holds with their added masses,
    :func:`_native_ground_support`). Only the acting laws' fields are read.

    Cached per (params, water, options): the linearisation and its bisection cost about as
    much as a short run, and sweeps, envelopes and tests build the same model many times."""
    model = probe_model(params, water, options, 1e-3, ground)
    mode = acting_water(water, options)
    safety = SAFETY_NATIVE if mode == "native" else SAFETY
    native_ground = acting_ground(ground, options) == "native"
    bound = math.inf  # the bounds besides the stability limit
    if native_ground:
        bound = safety * stability_limit(model, params, water, replace(options, ground=None))
    if params.damping > 0.0:
        bound = min(bound, params.damping / params.stiffness / RELAXATION_STEPS)
    if mode == "law" and water.model == "points" and water.support_damping > 0.0:
        rate = support_damping_rate(model, params, water, options.links_per_module)
        bound = min(bound, MAX_DAMPING_STEP / rate)
    if acting_ground(ground, options) == "law":
        bound = min(bound, MAX_DAMPING_STEP / ground_rate(params, ground))

    scale = SAFETY_NATIVE_GROUND if native_ground else safety  # native: the limit with contacts

    def step(limit: float) -> float:  # rounded down to a divisor of 1/30 s
        return 1.0 / (30.0 * math.ceil(1.0 / (30.0 * min(scale * limit, bound))))

    # The step is a nondecreasing function of the limit: once both ends of the bisection's
    # bracket give the same step, so does every limit between them.
    return step(
        stability_limit(
            model, params, water, options, ground, settled=lambda lo, hi: step(lo) == step(hi)
        )
    )
