"""The numpy path of the reference model: the first-order system of a scenario under scipy's
``solve_ivp``, the readable specification and the compiled path's test oracle."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from .conventions import bend_extension
from .dynamics import SnakeDynamics
from .errors import KinematicsError, SimulationError
from .progress import SimulationProgress
from .scenarios import Scenario
from .solver import SolverOptions
from .stats import ReferenceStats, realtime_factor
from .trajectory import Trajectory, output_times


class ReferenceModel:
    """The first-order system y = [Q, Q'] of a scenario, with its Jacobian and its outputs.

    With a pressure lag (``SnakeParams.pressure_time_constant`` tau > 0, SPEC 4c) the 2n
    actuator pressures are states too, y = [Q, Q', P], with dP/dt = (P_cmd(t) - P) / tau from
    ``Scenario.initial_pressures``; the equation of motion is then driven by P, not P_cmd.
    """

    def __init__(self, scenario: Scenario, options: SolverOptions | None = None) -> None:
        self.scenario = scenario
        self.options = options or SolverOptions()
        self.dyn = SnakeDynamics(
            scenario.params,
            scenario.water,
            self.options.n_quad,
            self.options.series_terms,
            ground=scenario.ground,
        )
        self.n = scenario.params.n_dof
        self.tau = scenario.params.pressure_time_constant
        self.lag = self.tau > 0.0
        self.nfev = 0
        self.njev = 0

    def pressures(self, t: float) -> np.ndarray:
        """The commanded pressures P_cmd(t) [bar] (the gait's)."""
        p = self.scenario.params
        return self.scenario.gait.pressures(t, p.n_modules, p.max_pressure)

    def initial_state(self) -> np.ndarray:
        """y(0): [q0, q0'] and, with a pressure lag, P(0) (``Scenario.initial_pressures``)."""
        s = self.scenario
        parts = [s.q0_array, s.qd0_array] + ([s.initial_pressures] if self.lag else [])
        return np.concatenate(parts)

    def applied(self, t: float, y: np.ndarray) -> np.ndarray:
        """The pressures acting at state y [bar]: the lagging states, or P_cmd(t) at tau = 0."""
        return y[2 * self.n :] if self.lag else self.pressures(t)

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        self.nfev += 1
        n = self.n
        q, qd = y[:n], y[n : 2 * n]
        try:
            qdd = self.dyn.acceleration(q, qd, self.applied(t, y))
        except KinematicsError as exc:
            raise SimulationError(str(exc), t) from exc
        except np.linalg.LinAlgError as exc:
            raise SimulationError(f"singular mass matrix ({exc})", t) from exc
        if not np.all(np.isfinite(qdd)):
            raise SimulationError("non-finite acceleration (the state diverged)", t)
        if self.lag:
            return np.concatenate([qd, qdd, (self.pressures(t) - y[2 * n :]) / self.tau])
        return np.concatenate([qd, qdd])

    def jacobian(self, t: float, y: np.ndarray) -> np.ndarray:
        self.njev += 1
        n = self.n
        q, qd = y[:n], y[n : 2 * n]
        try:
            jac = self.dyn.state_jacobian(q, qd, self.applied(t, y))
            if not self.lag:
                return jac
            # The lag's terms: dQ''/dP = M^-1 k_p on the extensions, dP'/dP = -1/tau.
            mass, _ = self.dyn.split(self.dyn.kin.evaluate(q, qd))
            m = self.dyn.mass_matrix(mass)
        except KinematicsError as exc:
            raise SimulationError(str(exc), t) from exc
        n_p = len(y) - 2 * n
        full = np.zeros((len(y), len(y)))
        full[: 2 * n, : 2 * n] = jac
        b = np.zeros((n, n_p))
        b[6:, :] = self.dyn.kp * np.eye(n_p)
        full[n : 2 * n, 2 * n :] = np.linalg.solve(m, b)
        full[2 * n :, 2 * n :] = -np.eye(n_p) / self.tau
        return full

    def outputs(self, t: np.ndarray, y: np.ndarray) -> Trajectory:
        """Sample every field of SPEC section 7 at the states y (T, 2N)."""
        s, dyn, n = self.scenario, self.dyn, self.n
        nm = s.params.n_modules
        T = len(t)
        n_pts = s.water.n_points(nm)
        n_rings = s.water.n_rings(nm)
        out = {
            "com": np.empty((T, 3)),
            "backbone": np.empty((T, n_rings, 3)),
            "skin": np.empty((T, n_pts, 3)),
            "skin_force": np.zeros((T, n_pts, 3)),
            "submerged": np.zeros((T, n_pts), bool),
            "pressure": np.empty((T, 2 * nm)),
        }
        if dyn.hull is not None:  # the slices of the volume law (SPEC 4b)
            ns = dyn.hull.n_slices
            for key in ("slice_centre", "slice_force", "slice_moment"):
                out[key] = np.empty((T, ns, 3))
            out["slice_area"], out["slice_length"] = np.empty((T, ns)), np.empty((T, ns))
        if dyn.ground is not None:  # the ground's contacts (SPEC 4d)
            nc = 2 * dyn.ground.n_slices
            out["contact_point"], out["contact_friction"] = (
                np.empty((T, nc, 3)),
                np.empty((T, nc, 3)),
            )
            out["contact_normal"] = np.empty((T, nc))
        for i in range(T):
            q, qd = y[i, :n], y[i, n : 2 * n]
            state = dyn.kin.evaluate(q, qd)
            mass, rings = dyn.split(state)
            ws = dyn.water_state(rings)
            out["com"][i] = dyn.centre_of_mass(mass)
            out["backbone"][i] = rings.x
            out["skin"][i] = ws.x
            out["skin_force"][i] = ws.forces.force
            out["submerged"][i] = ws.forces.submerged
            out["pressure"][i] = self.applied(float(t[i]), y[i])
            if dyn.hull is not None:
                hs = dyn.hull.state(dyn.hull_part(state), q)
                out["slice_centre"][i] = hs.samples.x
                out["slice_force"][i] = hs.forces.force
                out["slice_moment"][i] = hs.forces.moment
                out["slice_area"][i] = hs.forces.area
                out["slice_length"][i] = hs.samples.length
            if dyn.ground is not None:
                cs = dyn.ground.state(dyn.ground_part(state), q)
                out["contact_point"][i] = cs.forces.point
                out["contact_normal"][i] = cs.forces.normal
                out["contact_friction"][i] = cs.forces.friction
        bend, extension = bend_extension(y[:, 6:n:2], y[:, 7:n:2], s.params.radius)
        return Trajectory(
            t=np.asarray(t, float),
            head=out["backbone"][:, -1].copy(),
            tail=out["backbone"][:, 0].copy(),
            bend=bend,
            extension=extension,
            backend="reference",
            metadata={"scenario": s.describe()},
            pressure_command=self._commands(t) if self.lag else None,
            **out,
        )

    def _commands(self, t: np.ndarray) -> np.ndarray:
        return np.array([self.pressures(float(ti)) for ti in t])


@dataclass
class Solution:
    """The raw integration: sample times, states y = [Q, Q'] (T, 2N) and solver statistics."""

    t: np.ndarray
    y: np.ndarray
    stats: ReferenceStats
    model: ReferenceModel


def _check_solution(sol, method: str) -> None:
    """Raise SimulationError (with the simulated time) for a failed or non-finite solve_ivp."""
    if sol.status == 1:
        t_hit = float(sol.t_events[0][0])
        raise SimulationError(
            "Euler singularity: the pitch beta reached +-pi/2 (the snake stands vertically), "
            "outside the swimming envelope of the floating-base coordinates",
            t_hit,
        )
    if sol.status != 0:
        t_fail = float(sol.t[-1]) if sol.t.size else 0.0
        raise SimulationError(f"{method} stopped: {sol.message}", t_fail)
    if not np.all(np.isfinite(sol.y)):
        bad = int(np.argmax(~np.all(np.isfinite(sol.y), axis=0)))
        raise SimulationError("non-finite state in the solution", float(sol.t[bad]))


def integrate_numpy(
    scenario: Scenario,
    options: SolverOptions | None = None,
    *,
    progress: bool = False,
    output_rate: float | None = None,
) -> Solution:
    """The numpy path of :func:`integrate`: this module's model under scipy's ``solve_ivp``."""
    # Imported here so that importing custom_model (as softsnake_mj does, for the contract
    # modules) does not import scipy.integrate.
    from scipy.integrate import solve_ivp

    model = ReferenceModel(scenario, options)
    opt = model.options
    rate = output_rate or scenario.output_rate
    t_eval = output_times(scenario.duration, rate)
    y0 = model.initial_state()
    bar = SimulationProgress(scenario.duration, f"reference {scenario.name}", progress)

    def fun(t: float, y: np.ndarray) -> np.ndarray:
        bar.update(t)
        return model.rhs(t, y)

    kwargs = {}
    if opt.method in ("BDF", "Radau") and opt.analytic_jacobian:
        kwargs["jac"] = model.jacobian
    # The pitch beta crossing +-pi/2 (cos beta changing sign) is the Euler singularity; a step
    # can jump over the narrow band the right-hand side checks, so it is also an event.
    side = math.copysign(1.0, math.cos(y0[4]))

    def singularity(t: float, y: np.ndarray) -> float:
        return side * math.cos(y[4])

    singularity.terminal = True
    singularity.direction = -1
    start = time.perf_counter()
    try:
        sol = solve_ivp(
            fun,
            (0.0, scenario.duration),
            y0,
            method=opt.method,
            t_eval=t_eval,
            rtol=opt.rtol,
            atol=opt.atol,
            max_step=opt.max_step,
            events=singularity,
            **kwargs,
        )
    finally:
        bar.close()
    wall = time.perf_counter() - start
    _check_solution(sol, opt.method)
    stats = ReferenceStats(
        wall_s=wall,
        realtime_factor=realtime_factor(scenario.duration, wall),
        method=opt.method,
        rtol=opt.rtol,
        atol=opt.atol,
        n_quad=opt.n_quad,
        series_terms=opt.series_terms,
        nfev=model.nfev,
        njev=model.njev,
        nlu=int(sol.nlu),
        extra={"path": "numpy"},
    )
    return Solution(sol.t, sol.y.T, stats, model)
