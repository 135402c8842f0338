"""Every implementation of every water law and of the ground law against its numpy oracle: one
table, one test.

The numpy laws of ``custom_model.water`` (``PointsLaw``, ``volume_forces`` and
``volume_derivatives``) and of ``custom_model.ground.law`` (``ground_forces``,
``ground_derivatives``) are the specification. Each law's formulas are written once, compiled
(``custom_model.compiled.points_law``, ``.volume_law``, ``.ground_law``), and every path calls
that source: the reference's kernels on its modal kinematics and MuJoCo's passive callback on
the chain. The table :data:`IMPLEMENTATIONS` lists each of them with the sampler that feeds it;
the test runs every row at random states with the body dry, partly wet and fully wet (for the
ground: above it, touching it within the damping depth, pressed into it; each at sliding and
at sticking velocities, :data:`GROUND_STATES`), and compares the forces (and, where the
implementation has them, their derivatives) with the oracle's at the same samples.

Tolerance: ``RTOL`` = 1e-10 relative to the largest entry compared. Each row evaluates the same
formulas as its oracle in double precision, summed in another order (~1e-13 typical); a wrong
term or sign differs by O(1).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np
import pytest

from custom_model import Gait, Scenario, SnakeParams, WaterParams
from custom_model.compiled import CompiledModel
from custom_model.compiled.ground_law import contact_derivatives, contact_law, ground_coeffs
from custom_model.compiled.points_law import points_coeffs, points_force, points_gains
from custom_model.compiled.volume_law import law_coeffs, slice_derivatives, slice_law
from custom_model.ground.law import ground_derivatives, ground_forces
from custom_model.params import GroundParams
from custom_model.reference import ReferenceModel
from custom_model.water import PointsLaw
from custom_model.water.volume import volume_derivatives, volume_forces
from softsnake_mj import MjcfOptions
from softsnake_mj.law import chain, slices, tables
from softsnake_mj.model.root import joint_addresses
from softsnake_mj.simulate import SnakeModel
from tests.softsnake_mj.test_law_kernel import law_qfrc

RTOL = 1e-10
WETNESS = ("dry", "partly", "fully")
Pair = tuple[str, np.ndarray, np.ndarray]  # what, implementation, oracle

# Non-default values of every parameter the kernels read.
ODD_PARAMS = dict(rest_length=0.12, radius=0.015, module_mass=0.13, gravity=9.7)
POINTS = WaterParams(
    surface_z=0.01, density=1020.0, drag_coefficient=1.2, point_area=1.5e-4,
    xi_points_per_module=7, n_sigma=8, support_stiffness=130.0, support_damping=1.5,
)  # fmt: skip
VOLUME = WaterParams(
    model="volume", surface_z=0.01, density=1020.0, hull_radius=0.017, hull_offset=0.006,
    normal_drag_coefficient=1.4, tangential_drag_coefficient=0.03, heave_damping=35.0,
    roll_damping=0.02, slices_per_module=7,
)  # fmt: skip
WATERS = {"points": POINTS, "volume": VOLUME}
# The ground (SPEC 4d) with every parameter off its default, on dry land (the water laws' rows
# cover the water; both add in shallow water). Its states, by the water's names: the body above
# the ground, touching it (the deepest contact within the damping depth, where the damping
# fades in, the others lifted off) and pressed into it (every contact deeper than the damping
# depth); each at sliding (|v_h| >> v_s) and at sticking (|v_h| << v_s) velocities.
GROUND = GroundParams(
    ground_z=0.01, stiffness=3e4, damping=130.0, damping_depth=3e-4, mu_forward=0.12,
    mu_backward=0.17, mu_lateral=0.23, slip_speed=3e-3, contact_radius=0.007,
    slices_per_module=7,
)  # fmt: skip
DRY = WaterParams(model="none")
GROUND_STATES = {"dry": "above", "partly": "touching", "fully": "pressed"}
SPEEDS = {"sliding": 0.3, "sticking": 0.01 * GROUND.slip_speed}  # velocity scales [m/s]


def _height(rng: np.random.Generator, water: WaterParams, wetness: str, size: float) -> float:
    """A height of the body's base: above the water, across the surface, or under it."""
    return (
        water.surface_z
        + {
            "dry": 0.4,
            "partly": rng.uniform(-0.3, 0.3) * size,
            "fully": -0.4,
        }[wetness]
    )


# -- the compiled laws themselves -----------------------------------------------------------------
def compiled_points(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """``points_force`` and ``points_gains`` at points below, across and above the surface."""
    law = PointsLaw(POINTS)
    c = points_coeffs(law)
    n = 40
    x = rng.normal(scale=0.05, size=(n, 3))
    x[:, 2] = _height(rng, POINTS, wetness, 0.02) + rng.normal(scale=0.01, size=n)
    v = rng.normal(scale=0.3, size=(n, 3))
    v[0] = 0.0  # at rest: the gains' 0/0 branch
    force = np.zeros((n, 3))
    dfdx, dfdv = np.zeros((n, 3, 3)), np.zeros((n, 3, 3))
    wet = x[:, 2] < POINTS.surface_z  # the callers' test: points above feel nothing
    for i in np.flatnonzero(wet):
        force[i] = points_force(*c, x[i, 2], *v[i])
        a, b, cz, kz = points_gains(*c, x[i, 2], *v[i])
        dfdv[i] = a * np.eye(3) + b * np.outer(v[i], v[i])
        dfdv[i, 2, 2] += cz
        dfdx[i, 2, 2] = kz
    ref = law.forces(x, v)
    ref_dx, ref_dv = law.derivatives(x, v)
    return [("force", force, ref.force), ("dF/dx", dfdx, ref_dx), ("dF/dv", dfdv, ref_dv)]


def compiled_volume(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """``slice_law`` and ``slice_derivatives`` at slices of every branch of the section."""
    water, g = VOLUME, 9.7
    r = water.hull_radius
    depth = {
        "dry": np.array([-1.5, -1.0, -1.2]),
        "partly": np.array([-1.5, -0.999, -0.6, -1e-9, 0.0, 0.3, 0.999, 1.5]),
        "fully": np.array([1.0, 1.5, 3.0]),
    }[wetness] * r
    n = depth.size
    t = rng.normal(size=(n, 3))
    t /= np.linalg.norm(t, axis=1)[:, None]
    c = rng.normal(size=(n, 3))
    c[:, 2] = water.surface_z - depth
    v, omega = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    ds = rng.uniform(0.002, 0.01, n)
    law = law_coeffs(water, g)
    f, m = np.empty((n, 3)), np.empty((n, 3))
    area = np.array([slice_law(law, c, v, t, omega, ds[i], f, m, i) for i in range(n)])
    ref = volume_forces(c, v, t, omega, ds, water, g)
    der = volume_derivatives(c, v, t, omega, ds, water, g)
    out, sec, e, de = np.empty((6, 3, 3)), np.empty(10), np.empty((3, 3)), np.empty((3, 3, 3))
    got = np.empty((n, 6, 3, 3))
    for i in range(n):
        assert slice_derivatives(law, c[i], v[i], t[i], omega[i], ds[i], out, sec, e, de)
        got[i] = out
    names = ("dF_dc", "dF_dv", "dF_dt", "dM_dc", "dM_dt", "dM_domega")
    expected = np.stack([getattr(der, k) for k in names], axis=1)
    return [
        ("area", area, ref.area),
        ("force", f, ref.force),
        ("moment", m, ref.moment),
        ("derivatives", got, expected),
    ]


# -- the reference's kernels on its modal kinematics ---------------------------------------------
def _reference_state(rng: np.random.Generator, s: Scenario, wetness: str) -> np.ndarray:
    """A moving, bent, tilted state of the base at the wetness' height (the volume law's
    height is the hull centre's)."""
    p, w = s.params, s.water
    size = w.hull_radius if w.model == "volume" else p.radius
    z = _height(rng, w, wetness, size) - (w.hull_offset if w.model == "volume" else 0.0)
    q = np.concatenate(
        [
            [*(rng.normal(size=2) * 0.1), z],
            [rng.uniform(-3, 3), rng.uniform(-0.1, 0.1), rng.uniform(-0.3, 0.3)],
            rng.uniform(-0.6, 0.6, 2 * p.n_modules) * p.free_extension,
        ]
    )
    return np.concatenate([q, rng.normal(size=q.size) * 0.2])


def reference_kernels(law: str) -> Callable[[np.random.Generator, str], list[Pair]]:
    """The compiled right-hand side, Newton matrix and outputs (the law's generalised force,
    its derivatives' J^T dS J terms, the per-point or per-slice forces) against the numpy
    ``ReferenceModel`` at states of 1 and 3 modules."""

    def check(rng: np.random.Generator, wetness: str) -> list[Pair]:
        pairs = []
        for n in (1, 3):
            params = SnakeParams(n_modules=n, **ODD_PARAMS)
            gait = Gait(amplitude=1.0, offset=1.25, omega=1.3, delta=0.7)
            s = Scenario("conformance", params, WATERS[law], gait, 1.0)
            ref, comp = ReferenceModel(s), CompiledModel(s)
            ys = np.array([_reference_state(rng, s, wetness) for _ in range(2)])
            t = rng.uniform(0, 1, 2)
            for ti, y in zip(t, ys, strict=True):
                pairs.append((f"rhs n={n}", comp.rhs(ti, y), ref.rhs(ti, y)))
                pairs.append((f"jacobian n={n}", comp.jacobian(ti, y), ref.jacobian(ti, y)))
            a, b = comp.outputs(t, ys), ref.outputs(t, ys)
            fields = ("skin_force",) if law == "points" else (
                "slice_force", "slice_moment", "slice_centre", "slice_length"
            )  # fmt: skip
            pairs += [(f"{k} n={n}", getattr(a, k), getattr(b, k)) for k in fields]
            if law == "volume":
                pairs.append((f"area n={n}", a.slice_area, b.slice_area))
            pairs.append((f"submerged n={n}", a.submerged, b.submerged))
        return pairs

    return check


# -- MuJoCo's passive callback on the chain -------------------------------------------------------
def _snake(law: str) -> SnakeModel:
    """A 2-module, 4-link chain at a small step (1e-4 s: the points law's damping never needs
    the step-aware scaling there, so the callback applies the law as it is)."""
    params = SnakeParams(n_modules=2, **ODD_PARAMS)
    gait = Gait.constant((1.5,) * params.n_actuators)
    s = Scenario("conformance", params, WATERS[law], gait, duration=0.1)
    return SnakeModel.build(s, MjcfOptions(links_per_module=4, timestep=1e-4))


def _mujoco_state(rng: np.random.Generator, snake: SnakeModel, wetness: str) -> None:
    d, w = snake.data, snake.scenario.water
    size = w.hull_radius if w.model == "volume" else snake.scenario.params.radius
    snake.reset()
    d.qpos[2] = _height(rng, w, wetness, size) - (w.hull_offset if w.model == "volume" else 0)
    # bend and stretch the chain: slides of a few mm, hinges of a few degrees
    o = snake.options
    slide, hinge = joint_addresses((snake.model.njnt - 1) // 2, o.root)
    d.qpos[slide] += rng.uniform(-2e-3, 2e-3, size=slide.size)
    d.qpos[hinge] += rng.uniform(-0.1, 0.1, size=hinge.size)
    d.qvel[:] = rng.normal(scale=0.3, size=d.qvel.size)
    mujoco.mj_forward(snake.model, d)


def mujoco_points(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """The callback's generalised force against the oracle's point forces at the kernel's skin
    points (its readout), shared by each ring's two links with the weights (1 - f, f) and
    mapped by ``mj_applyFT``; and the readout's per-point forces."""
    snake = _snake("points")
    m, d = snake.model, snake.data
    law = PointsLaw(POINTS)
    pairs = []
    for _ in range(3):
        _mujoco_state(rng, snake, wetness)
        _, x, v = snake.readout.rings(d)
        oracle = law.forces(x, v)
        tab = snake.readout.tables
        body = tab[int(tab[tables.O_BODY]) :][: int(tab[tables.S_NB])].astype(int)
        ring_k = tab[int(tab[tables.O_RING_K]) :][: int(tab[tables.S_NRING])].astype(int)
        ring_f = tab[int(tab[tables.O_RING_F]) :][: int(tab[tables.S_NRING])]
        ns = int(tab[tables.S_NSIGMA])
        expected = np.zeros(m.nv)
        for i in range(x.shape[0]):
            k, f = ring_k[i // ns], ring_f[i // ns]
            for b, share in ((body[k], 1 - f), (body[k + 1], f)):
                mujoco.mj_applyFT(m, d, share * oracle.force[i], np.zeros(3), x[i], b, expected)
        pairs.append(("generalised force", law_qfrc(snake), expected))
        force, wet = snake.readout.point_forces(x, v)
        pairs += [("readout force", force, oracle.force), ("submerged", wet, oracle.submerged)]
    return pairs


def mujoco_volume(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """The callback's slices (its own samples: hull centres, their velocities, tangents,
    angular velocities, lengths) against the oracle's force, moment and area there."""
    snake = _snake("volume")
    d = snake.data
    pairs = []
    for _ in range(3):
        _mujoco_state(rng, snake, wetness)
        sl, _ = snake.readout.hull(d)
        ds = sl[slices.SCAL, :, 0]
        ref = volume_forces(
            sl[slices.C], sl[slices.V], sl[slices.T], sl[slices.OMEGA], ds, VOLUME, 9.7
        )
        pairs += [
            ("force", sl[slices.FORCE], ref.force),
            ("moment", sl[slices.MOMENT], ref.moment),
            ("area", sl[slices.SCAL, :, 2], ref.area),
        ]
    return pairs


# -- the ground law (SPEC 4d) ----------------------------------------------------------------------
def _ground_rise(rng: np.random.Generator, depth: np.ndarray, wetness: str) -> float:
    """How far [m] to raise a body whose contacts are ``depth`` deep so that it is in the
    state: its deepest contact above the ground, its deepest within the damping depth, or its
    shallowest deeper than that (a rise r makes every depth d - r)."""
    ds = GROUND.damping_depth
    if wetness == "dry":
        return float(depth.max() + rng.uniform(0.05, 1.0) * ds)
    if wetness == "partly":
        return float(depth.max() - rng.uniform(0.3, 0.9) * ds)
    return float(depth.min() - rng.uniform(1.5, 5.0) * ds)


def _speed_seen(velocity: np.ndarray, speed: str) -> None:
    """The contacts slip as claimed: every one slower than v_s (sticking), most faster than
    10 v_s (sliding)."""
    slip = np.hypot(velocity[:, 0], velocity[:, 1])
    if speed == "sticking":
        assert slip.max() < GROUND.slip_speed, slip.max()
    else:
        assert np.median(slip) > 10.0 * GROUND.slip_speed, np.median(slip)


def compiled_ground(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """``contact_law`` and ``contact_derivatives`` at contacts of tilted slices (|t_z| up to
    0.6) at the state's depths, sliding and sticking (and one at rest: the zero-slip branch),
    the damping clipping some pressed contacts that lift fast (N = 0)."""
    c, a, n = ground_coeffs(GROUND), GROUND.contact_radius, 12
    depths = {"dry": (-3.0, -1e-3), "partly": (-0.9, 0.9), "fully": (1.2, 8.0)}[wetness]
    pairs = []
    for speed, scale in SPEEDS.items():
        t = rng.normal(size=(n, 3))
        t[:, 2] *= 0.3
        t /= np.linalg.norm(t, axis=1)[:, None]
        depth = rng.uniform(*depths, n) * GROUND.damping_depth
        o = rng.normal(scale=0.1, size=(n, 3))
        o[:, 2] = GROUND.ground_z - depth + a * np.hypot(t[:, 0], t[:, 1])  # p_z = o_z - a |t_h|
        v_o = rng.normal(scale=scale, size=(n, 3))
        omega = rng.normal(scale=0.2 * scale / a, size=(n, 3))
        v_o[0], omega[0] = 0.0, 0.0
        ds = rng.uniform(0.005, 0.03, n)
        normal, friction, e = np.empty(n), np.empty((n, 3)), np.empty((n, 5, 3))
        dfdpz, dfdv = np.empty((n, 3)), np.empty((n, 3, 3))
        for i in range(n):
            normal[i] = contact_law(c, o[i], v_o[i], t[i], omega[i], ds[i], e[i], friction[i])
            scratch = np.empty((5, 3))
            assert contact_derivatives(c, o[i], v_o[i], t[i], omega[i], ds[i], scratch,
                                       dfdpz[i], dfdv[i])  # fmt: skip
        ref = ground_forces(o, v_o, t, omega, ds, GROUND)
        der = ground_derivatives(o, v_o, t, omega, ds, GROUND)
        _speed_seen(ref.velocity, speed)
        pairs += [
            (f"normal {speed}", normal, ref.normal),
            (f"friction {speed}", friction, ref.friction),
            (f"point {speed}", e[:, 3], ref.point),
            (f"velocity {speed}", e[:, 4], ref.velocity),
            (f"depth {speed}", GROUND.ground_z - e[:, 3, 2], ref.depth),
            (f"dF/dp_z {speed}", dfdpz, der.dF_dpz),
            (f"dF/dv {speed}", dfdv, der.dF_dv),
        ]
    return pairs


def _oracle_contacts(ref: ReferenceModel, y: np.ndarray):  # noqa: ANN202 (GroundForces)
    """The numpy contacts' forces (``GroundContacts``, the oracle's law) at state y."""
    dyn, n = ref.dyn, ref.n
    state = dyn.kin.evaluate(y[:n], y[n:])
    return dyn.ground.state(dyn.ground_part(state), y[:n]).forces


def reference_ground(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """The compiled contacts (``custom_model.compiled.contacts``: the right-hand side, the
    Newton matrix's ground terms, the contact outputs) against the numpy ``ReferenceModel``
    (its ``GroundContacts`` call the oracle) at bent, slightly pitched and rolled states of 1
    and 3 modules, so that the contacts' depths spread over the state."""
    pairs = []
    for n in (1, 3):
        params = SnakeParams(n_modules=n, **ODD_PARAMS)
        gait = Gait(amplitude=1.0, offset=1.25, omega=1.3, delta=0.7)
        s = Scenario("conformance", params, DRY, gait, 1.0, ground=GROUND)
        ref, comp = ReferenceModel(s), CompiledModel(s)
        for speed, scale in SPEEDS.items():
            q = np.concatenate(
                [
                    [*(rng.normal(size=2) * 0.1), GROUND.ground_z + GROUND.contact_radius],
                    [rng.uniform(-3, 3), rng.uniform(-2e-3, 2e-3), rng.uniform(-0.02, 0.02)],
                    rng.uniform(-0.6, 0.6, 2 * n) * params.free_extension,
                ]
            )
            y = np.concatenate([q, rng.normal(size=q.size) * scale])
            y[2] += _ground_rise(rng, _oracle_contacts(ref, y).depth, wetness)
            oracle = _oracle_contacts(ref, y)
            _speed_seen(oracle.velocity, speed)
            ti = float(rng.uniform(0, 1))
            what = f"n={n} {speed}"
            pairs.append((f"rhs {what}", comp.rhs(ti, y), ref.rhs(ti, y)))
            pairs.append((f"jacobian {what}", comp.jacobian(ti, y), ref.jacobian(ti, y)))
            a, b = comp.outputs(np.array([ti]), y[None]), ref.outputs(np.array([ti]), y[None])
            for k in ("contact_point", "contact_normal", "contact_friction"):
                pairs.append((f"{k} {what}", getattr(a, k), getattr(b, k)))
            pairs.append((f"depth {what}", GROUND.ground_z - a.contact_point[0, :, 2],
                          oracle.depth))  # fmt: skip
    return pairs


def _ground_snake() -> SnakeModel:
    """A 2-module, 4-link chain on the ground, dry, at a small step."""
    params = SnakeParams(n_modules=2, **ODD_PARAMS)
    gait = Gait.constant((1.5,) * params.n_actuators)
    s = Scenario("conformance", params, DRY, gait, duration=0.1, ground=GROUND)
    return SnakeModel.build(s, MjcfOptions(links_per_module=4, timestep=1e-4))


def mujoco_ground(rng: np.random.Generator, wetness: str) -> list[Pair]:
    """The callback's tube contacts (``softsnake_mj.law.slices.contacts`` through
    ``LawReadout.ground``: its own samples, the tube axes, their velocities, the slices'
    tangents, angular velocities and lengths) against the oracle's contact point, normal force
    and friction there, on a bent chain pitched and rolled a little."""
    snake = _ground_snake()
    m, d = snake.model, snake.data
    slide, hinge = joint_addresses((m.njnt - 1) // 2, snake.options.root)
    pairs = []
    for speed, scale in SPEEDS.items():
        for _ in range(2):
            snake.reset()
            d.qpos[2] = GROUND.ground_z + GROUND.contact_radius
            tilt = np.empty(4)
            for axis, angle in (((0.0, 1.0, 0.0), 2e-3), ((1.0, 0.0, 0.0), 0.02)):
                mujoco.mju_axisAngle2Quat(tilt, np.array(axis), rng.uniform(-angle, angle))
                mujoco.mju_mulQuat(d.qpos[3:7], tilt, d.qpos[3:7].copy())
            d.qpos[slide] += rng.uniform(-2e-3, 2e-3, size=slide.size)
            d.qpos[hinge] += rng.uniform(-0.1, 0.1, size=hinge.size)
            d.qvel[:] = rng.normal(scale=scale, size=d.qvel.size)
            mujoco.mj_forward(m, d)
            ct, _ = snake.readout.ground(d)
            d.qpos[2] += _ground_rise(rng, GROUND.ground_z - ct[slices.CP, :, 2], wetness)
            mujoco.mj_forward(m, d)
            ct, smp = snake.readout.ground(d)
            t, omega = (np.repeat(smp[:, row], 2, axis=0) for row in (chain.Z, chain.W))
            ref = ground_forces(ct[slices.CO], ct[slices.CV], t, omega, ct[slices.CS, :, 1], GROUND)
            _speed_seen(ref.velocity, speed)
            pairs += [
                (f"point {speed}", ct[slices.CP], ref.point),
                (f"normal {speed}", ct[slices.CS, :, 0], ref.normal),
                (f"friction {speed}", ct[slices.CF], ref.friction),
                (f"depth {speed}", GROUND.ground_z - ct[slices.CP, :, 2], ref.depth),
            ]
    return pairs


@dataclass(frozen=True)
class Implementation:
    """One row of the table: a law, what implements it (and samples it), and the check that
    returns its values beside the oracle's."""

    law: str
    name: str
    check: Callable[[np.random.Generator, str], list[Pair]]


IMPLEMENTATIONS = (
    Implementation("points", "compiled law (points_law)", compiled_points),
    Implementation("points", "reference kernels (modal skin rings)", reference_kernels("points")),
    Implementation("points", "MuJoCo callback (chain skin rings)", mujoco_points),
    Implementation("volume", "compiled law (volume_law)", compiled_volume),
    Implementation("volume", "reference kernels (modal hull slices)", reference_kernels("volume")),
    Implementation("volume", "MuJoCo callback (chain hull slices)", mujoco_volume),
    Implementation("ground", "compiled law (ground_law)", compiled_ground),
    Implementation("ground", "reference kernels (modal tube contacts)", reference_ground),
    Implementation("ground", "MuJoCo callback (chain tube contacts)", mujoco_ground),
)


def _wetness_seen(pairs: list[Pair], law: str, wetness: str) -> None:
    """The states are what they claim: nothing wet; some points wet or some slices partly
    wet (0 < A < pi R^2); everything (nearly: a raised point of a bent body) wet. For the
    ground (:data:`GROUND_STATES`): every contact above it; some within the damping depth
    (0 < delta < delta_s); every one deeper than that."""
    full = np.pi * VOLUME.hull_radius**2
    for what, _, b in pairs:
        kind = what.split()[0]
        if kind == "depth":
            b = np.asarray(b, float).reshape(-1)
            ds = GROUND.damping_depth
            state = GROUND_STATES[wetness]
            ok = {
                "above": (b < 0.0).all(),
                "touching": ((b > 0.0) & (b < ds)).any(),
                "pressed": (b > ds).all(),
            }[state]
            assert ok, f"{what}: not {state} (depths {b.min():.3g} .. {b.max():.3g} m)"
            continue
        if kind not in ("submerged", "area"):
            continue
        b = np.asarray(b, float).reshape(-1)
        wet = b > 0.0
        if wetness == "dry":
            assert not wet.any(), what
        elif wetness == "partly":
            inside = (b > 0.0) & (b < full * (1 - 1e-12)) if kind == "area" else np.zeros(1, bool)
            assert inside.any() or 0.0 < wet.mean() < 1.0, what
        else:
            assert wet.mean() > 0.9, what


@pytest.mark.parametrize("wetness", WETNESS)
@pytest.mark.parametrize("impl", IMPLEMENTATIONS, ids=lambda i: f"{i.law}: {i.name}")
def test_implementation_conforms_to_the_numpy_law(impl: Implementation, wetness: str) -> None:
    rng = np.random.default_rng(abs(hash((impl.name, wetness))) % 2**32)
    pairs = impl.check(rng, wetness)
    _wetness_seen(pairs, impl.law, wetness)
    for what, got, expected in pairs:
        got, expected = np.asarray(got), np.asarray(expected)
        assert got.shape == expected.shape, what
        if expected.dtype == bool:
            np.testing.assert_array_equal(got, expected, err_msg=what)
            continue
        scale = max(np.abs(expected).max(), 1e-300)
        err = np.abs(got - expected).max() / scale
        assert err < RTOL, f"{what}: relative error {err:.2e}"


def test_every_law_and_compiled_path_is_in_the_table() -> None:
    """A law added to WATER_LAWS (but "none"), and the ground law, need their rows here: the
    compiled law, the reference's kernels and MuJoCo's callback."""
    from custom_model.water import WATER_LAWS

    laws = {name for name in WATER_LAWS if name != "none"} | {"ground"}
    for law in laws:
        names = [i.name for i in IMPLEMENTATIONS if i.law == law]
        assert len(names) == 3, (law, names)
    assert dataclasses.fields(Implementation)
