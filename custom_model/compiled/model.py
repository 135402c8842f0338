"""The compiled path of the reference model: set-up, the integration driver and its errors.

:class:`CompiledModel` is a :class:`custom_model.reference.ReferenceModel` whose right-hand
side, Jacobian and outputs run in the numba kernels of this package; the numpy methods it
overrides stay the specification (``ReferenceModel.rhs`` etc.), and ``model.dyn`` (the numpy
``SnakeDynamics``) stays available for diagnostics. Every array the kernels read is derived here
from the same sources the numpy model uses (the quadrature nodes and weights of
``SnakeDynamics``, ``skin.ring_xi``/``ring_sigma``, ``kinematics.series_coefficients``,
``conventions.wave_phases``), so the two paths cannot drift apart in their set-up.
"""

from __future__ import annotations

import time

import numpy as np

from ..conventions import bend_extension, wave_phases
from ..errors import SimulationError
from ..kinematics import MAX_BEND, series_coefficients, split_global_xi
from ..progress import SimulationProgress
from ..reference import ReferenceModel, Solution
from ..scenarios import Scenario
from ..solver import SolverOptions
from ..stats import ReferenceStats, realtime_factor
from ..trajectory import Trajectory, output_times
from ..water.registry import WATER_LAWS
from ..water.volume import VERTICAL_LIMIT
from . import bdf, cache
from .contacts import Contacts, make_contact_work
from .dynamics import NONFINITE, SINGULAR, Body, Buffers, Model, jacobian, pack, rhs
from .gaits import CONSTANT, WAVE, Pressures
from .ground_law import GROUND_VERTICAL, ground_coeffs
from .hull import Hull, make_hull_work
from .kinematics import BEND, EULER, LENGTH, Geometry, make_work, split_coefficients
from .outputs import sample_outputs
from .volume_law import VERTICAL, law_coeffs
from .water import POINTS, VOLUME, Water, make_skin

STEPS_PER_CALL = 256  # BDF steps between returns to Python (progress updates)


def supported(scenario: Scenario, options: SolverOptions) -> str | None:
    """Why ``scenario`` cannot run on the compiled path (None when it can).

    The compiled path runs the BDF method with the analytic Jacobian, wave gaits (with their
    ``ramp_time``) and constant gaits, no pressure lag, and every water law of
    ``WATER_LAWS``; anything else (a ``Gait.from_function`` Python callable,
    ``method="Radau"``/``"LSODA"``, finite-difference Jacobians, ``pressure_time_constant >
    0``) runs on the numpy path. The reason names the field that asks for it.
    """
    if scenario.gait.function is not None:
        return "Scenario.gait is a Python function (Gait.from_function)"
    if scenario.params.pressure_time_constant > 0.0:
        return "SnakeParams.pressure_time_constant > 0 (the pressure lag has no compiled kernel)"
    if options.method != "BDF":
        return f"SolverOptions.method={options.method!r} is scipy's (the compiled one is BDF)"
    if not options.analytic_jacobian:
        return "SolverOptions.analytic_jacobian=False (finite differences are scipy's)"
    return None


def _geometry(
    scenario: Scenario, options: SolverOptions, xi: np.ndarray, n_mass: int, idle: range
) -> Geometry:
    """The kinematics' geometry of the slices at ``xi``: the first ``n_mass`` are the mass
    nodes, ``idle`` the slices the dynamics does not read."""
    p = scenario.params
    n = p.n_modules
    module, local = split_global_xi(xi, n)
    inv2r = 1.0 / (2.0 * p.radius)
    j = np.arange(n)
    lower = (j[None, :] < module[:, None]).astype(float)
    own = (j[None, :] == module[:, None]) * local[:, None]
    dtheta = ((lower + own)[:, :, None] * np.array([inv2r, -inv2r])).reshape(xi.size, 2 * n)
    return Geometry(
        n,
        xi.size,
        np.concatenate([module, j]).astype(np.int64),
        np.concatenate([local, np.ones(n)]),
        np.ascontiguousarray(dtheta),
        *split_coefficients(series_coefficients(options.series_terms)),
        (8 + 2 * module).astype(np.int64),
        float(p.rest_length),
        float(p.radius),
        inv2r,
        n_mass,
        idle.start,
        idle.stop,
    )


def _pressures(scenario: Scenario) -> Pressures:
    g, n = scenario.gait, scenario.params.n_modules
    if g.constant_pressures is not None:
        values = np.asarray(g.mean_pressures(n), float)
        return Pressures(CONSTANT, 0.0, 0.0, 0.0, 0.0, np.zeros(2 * n), values)
    ramp = float(g.ramp_time)
    phases = wave_phases(n, g.delta, g.actuator_phase)
    return Pressures(WAVE, g.offset, g.amplitude, g.omega, ramp, phases, np.zeros(2 * n))


def _hull(model: ReferenceModel, first: int) -> Hull:
    """The hull slices of the volume law (``dyn.hull``, custom_model.hull), or none."""
    s, hull = model.scenario, model.dyn.hull
    if hull is None:
        return Hull(law_coeffs(s.water, s.params.gravity), 0.0, first, np.zeros(0),
                    np.zeros(0, np.int64))  # fmt: skip
    return Hull(
        law_coeffs(s.water, s.params.gravity),
        float(s.water.hull_offset),
        first,
        np.asarray(hull.weight, float),
        np.asarray(hull.module, np.int64),
    )


def _ground(model: ReferenceModel, first: int) -> Contacts:
    """The ground's contact slices (``dyn.ground``, custom_model.ground), or none."""
    s, contacts = model.scenario, model.dyn.ground
    from ..params import GroundParams

    ground = s.ground if s.ground is not None else GroundParams()
    if contacts is None:
        return Contacts(ground_coeffs(ground), first, np.zeros(0), np.zeros(0, np.int64), 0.0)
    return Contacts(
        ground_coeffs(ground),
        first,
        np.asarray(contacts.weight, float),
        np.asarray(contacts.module, np.int64),
        float(s.params.radius),
    )


def build(model: ReferenceModel) -> tuple[Model, Buffers]:
    """The kernels' immutable model and writable buffers for a numpy ``ReferenceModel``."""
    s, dyn = model.scenario, model.dyn
    p, w = s.params, s.water
    hull_xi = dyn.hull.xi if dyn.hull is not None else np.zeros(0)
    ground_xi = dyn.ground.xi if dyn.ground is not None else np.zeros(0)
    xi = np.concatenate([dyn.mass_xi, dyn.ring_xi, hull_xi, ground_xi])
    n_mass, n_rings = int(dyn.n_mass), int(dyn.ring_xi.size)
    # The skin rings are the points law's samples; no other law's dynamics reads them (the
    # outputs, which evaluate every slice, do).
    points = WATER_LAWS[w.model].code == POINTS
    rings = range(n_mass, n_mass) if points else range(n_mass, n_mass + n_rings)
    geo = _geometry(s, model.options, xi, n_mass, rings)
    body = Body(
        np.asarray(dyn.mass, float),
        np.asarray(dyn.disc_inertia, float),
        float(p.gravity),
        float(p.stiffness),
        float(p.damping),
        float(p.pressure_gain),
    )
    # The coefficients come from the numpy law object itself (NoWater has none: zeros).
    law = dyn.water_model
    sigma = np.asarray(dyn.sigma, float)
    wat = Water(
        WATER_LAWS[w.model].code,
        float(getattr(law, "drag_gain", 0.0)),
        float(getattr(law, "support_stiffness", 0.0)),
        float(getattr(law, "support_damping", 0.0)),
        float(getattr(law, "surface_z", 0.0)),
        p.radius * np.cos(sigma),
        p.radius * np.sin(sigma),
        int(dyn.n_mass),
        _hull(model, int(dyn.n_mass) + n_rings),
    )
    N = p.n_dof
    buf = Buffers(
        make_work(p.n_modules, xi.size),
        make_skin(n_rings * sigma.size, N),
        make_hull_work(hull_xi.size, N),
        make_contact_work(ground_xi.size, N),
        np.zeros((N, N)),
        np.zeros(N),
        np.zeros(2 * p.n_modules),
        np.zeros((N, N)),
        np.zeros((N, N)),
        np.zeros(4),
    )
    first_contact = int(dyn.n_mass) + n_rings + hull_xi.size
    return Model(geo, body, wat, _pressures(s), n_rings, _ground(model, first_contact)), buf


def status_message(status: int, info: np.ndarray) -> str:
    """The numpy path's message for a compiled status code (info: from ``Buffers.info``)."""
    value, j = float(info[2]), int(info[3])
    if status == EULER:
        return (
            f"Euler singularity: pitch beta = {value:.6f} rad is at +-pi/2 (the snake stands "
            "vertically), outside the swimming envelope of the floating-base coordinates"
        )
    if status == BEND:
        return (
            f"module {j + 1} bends by {value:.3f} rad, beyond the modal series' validity "
            f"range |phi| <= {MAX_BEND} rad"
        )
    if status == LENGTH:
        return f"module {j + 1} has non-positive length"
    if status == VERTICAL:
        return (
            f"Euler singularity: slice {j} of the hull stands vertically (|t x z| = "
            f"{value:.3g} < {VERTICAL_LIMIT:g}), outside the swimming envelope of the volume "
            "water law"
        )
    if status == GROUND_VERTICAL:
        return (
            f"Euler singularity: ground contact slice {j} stands vertically (|t_h| = "
            f"{value:.3g} < 1e-09), outside the crawling envelope of the ground law"
        )
    if status == NONFINITE:
        return "non-finite acceleration (the state diverged)"
    if status == SINGULAR:
        return "singular mass matrix (not positive definite)"
    if status == bdf.TOO_SMALL:
        return "BDF stopped: Required step size is less than spacing between numbers."
    if status == bdf.EVENT:
        return (
            "Euler singularity: the pitch beta reached +-pi/2 (the snake stands vertically), "
            "outside the swimming envelope of the floating-base coordinates"
        )
    return f"compiled integrator status {status}"


class CompiledModel(ReferenceModel):
    """A ``ReferenceModel`` whose rhs, Jacobian and outputs run compiled (same signatures)."""

    def __init__(self, scenario: Scenario, options: SolverOptions | None = None) -> None:
        super().__init__(scenario, options)
        why = supported(scenario, self.options)
        if why is not None:
            raise ValueError(f"the compiled path cannot run this scenario: {why}")
        self.kernel, self.buffers = build(self)
        self.refs = pack(self.kernel, self.buffers)  # what the kernels take (one pointer each)

    def _check(self, status: int, t: float) -> None:
        if status != 0:
            raise SimulationError(status_message(status, self.buffers.info), t)

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        self.nfev += 1
        out = np.empty(2 * self.n)
        self._check(rhs(*self.refs, float(t), np.asarray(y, float), out), t)
        return out

    def jacobian(self, t: float, y: np.ndarray) -> np.ndarray:
        self.njev += 1
        out = np.empty((2 * self.n, 2 * self.n))
        self._check(jacobian(*self.refs, float(t), np.asarray(y, float), out), t)
        return out

    def sampled_pressures(self, t: np.ndarray) -> np.ndarray:
        """The gait's pressures (T, 2n) [bar] at the times t, vectorised (numpy formula)."""
        g, nm = self.scenario.gait, self.scenario.params.n_modules
        if g.constant_pressures is not None:
            return np.tile(g.mean_pressures(nm), (t.size, 1))
        return g.wave(t, nm)

    def outputs(self, t: np.ndarray, y: np.ndarray) -> Trajectory:
        """Every field of SPEC 7 at the states y (T, 2N), as ``ReferenceModel.outputs``."""
        s, n = self.scenario, self.n
        t = np.ascontiguousarray(t, float)
        y = np.ascontiguousarray(y, float)
        T, nm = t.size, s.params.n_modules
        n_pts, n_rings = s.water.n_points(nm), s.water.n_rings(nm)
        out = {
            "com": np.empty((T, 3)),
            "backbone": np.empty((T, n_rings, 3)),
            "skin": np.empty((T, n_pts, 3)),
            "skin_force": np.empty((T, n_pts, 3)),
            "submerged": np.empty((T, n_pts), bool),
        }
        n_s = self.buffers.hw.ds.size  # the volume law's slices (0 for the point laws)
        slices = {
            "slice_centre": np.empty((T, n_s, 3)),
            "slice_force": np.empty((T, n_s, 3)),
            "slice_moment": np.empty((T, n_s, 3)),
            "slice_area": np.empty((T, n_s)),
            "slice_length": np.empty((T, n_s)),
        }
        n_c = self.buffers.cw.ds.size  # the ground's contacts (0 without a ground)
        contacts = {
            "contact_point": np.empty((T, n_c, 3)),
            "contact_normal": np.empty((T, n_c)),
            "contact_friction": np.empty((T, n_c, 3)),
        }
        bad = sample_outputs(*self.refs, t, y, *out.values(), *slices.values(), *contacts.values())
        if bad >= 0:
            self._check(int(self.buffers.info[0]), float(t[bad]))
        out["pressure"] = self.sampled_pressures(t)
        if self.kernel.wat.law == VOLUME:
            out.update(slices)
        if n_c:
            out.update(contacts)
        bend, extension = bend_extension(y[:, 6:n:2], y[:, 7:n:2], s.params.radius)
        return Trajectory(
            t=t,
            head=out["backbone"][:, -1].copy(),
            tail=out["backbone"][:, 0].copy(),
            bend=bend,
            extension=extension,
            backend="reference",
            metadata={"scenario": s.describe()},
            **out,
        )


def integrate_compiled(
    scenario: Scenario,
    options: SolverOptions | None = None,
    *,
    progress: bool = False,
    output_rate: float | None = None,
) -> Solution:
    """Integrate a scenario with the compiled BDF (see ``custom_model.simulate.integrate``).

    Raises:
        ValueError: the scenario needs the numpy path (:func:`supported`).
        SimulationError: the state left the model's domain, diverged or the step size
            underflowed; ``t`` is the simulated time.
    """
    _warm_once()
    model = CompiledModel(scenario, options)
    opt = model.options
    t_eval = output_times(scenario.duration, output_rate or scenario.output_rate)
    y0 = model.initial_state()
    state = bdf.make_state(y0.size, t_eval.size)
    t_fail = np.zeros(1)
    args = (opt.rtol, opt.atol, float(opt.max_step))
    bar = SimulationProgress(scenario.duration, f"reference {scenario.name}", progress)
    start = time.perf_counter()
    try:
        st = bdf.start(*model.refs, state, y0, 0.0, scenario.duration, *args, t_fail)
        if st == bdf.OK:
            st = bdf.RUNNING
        while st == bdf.RUNNING:
            st = bdf.advance(
                *model.refs, state, scenario.duration, *args, t_eval,
                STEPS_PER_CALL if progress else 1 << 40, t_fail,
            )  # fmt: skip
            bar.update(float(state.st[bdf.T]))
    finally:
        bar.close()
    wall = time.perf_counter() - start
    if st != bdf.FINISHED:
        raise SimulationError(status_message(st, model.buffers.info), float(t_fail[0]))
    n_out = int(state.st[bdf.I_EVAL])
    ys = state.ys[:n_out]
    if not np.all(np.isfinite(ys)):
        bad = int(np.argmax(~np.all(np.isfinite(ys), axis=1)))
        raise SimulationError("non-finite state in the solution", float(t_eval[bad]))
    counts = state.st
    model.nfev, model.njev = int(counts[bdf.NFEV]), int(counts[bdf.NJEV])
    stats = ReferenceStats(
        wall_s=wall,
        realtime_factor=realtime_factor(scenario.duration, wall),
        n_steps=int(counts[bdf.NSTEP]),
        extra={"path": "compiled"},
        method=opt.method,
        rtol=opt.rtol,
        atol=opt.atol,
        n_quad=opt.n_quad,
        series_terms=opt.series_terms,
        nfev=model.nfev,
        njev=model.njev,
        nlu=int(counts[bdf.NLU]),
    )
    return Solution(t_eval[:n_out], ys.copy(), stats, model)


_WARMED = False  # whether this process has warmed the solver (:func:`_warm_once`)


def _warm_once() -> None:
    """Before a process's first compiled run: :func:`warm_up` under the cache's compile lock
    (:func:`.cache.compile_lock`), so that processes starting together compile the solver
    once and the others load it (~1 s under the lock once it is cached). The split of the
    main job stays parallel: ``warm_up(solver=False)`` takes no lock."""
    global _WARMED
    if _WARMED:
        return
    _WARMED = True  # warm_up's own run comes back here
    with cache.compile_lock("solver"):
        warm_up()


def warm_up(*, solver: bool = True) -> float:
    """Compile (first run on a machine) or load (later) the kernels now; returns the wall time
    [s]. Call it once before starting worker processes, so that they load the on-disk cache
    instead of all compiling at once.

    With ``solver=False`` only the Jacobian and output kernels: what a second process
    compiles while a first run compiles the solver (``bdf.start`` compiles the right-hand
    side, and meets the Jacobian and later the outputs already in the disk cache:
    docs/reference-speed.md, "Compile time").
    """
    from ..scenarios import drop

    start = time.perf_counter()
    if not solver:
        model = CompiledModel(drop(duration=0.05))
        y0 = model.initial_state()
        model.jacobian(0.0, y0)
        model.outputs(np.zeros(1), y0[None])
        return time.perf_counter() - start
    sol = integrate_compiled(drop(duration=0.05))
    model = sol.model
    model.outputs(sol.t, sol.y)
    model.rhs(0.0, sol.y[0])
    model.jacobian(0.0, sol.y[0])
    return time.perf_counter() - start
