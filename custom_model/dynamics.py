"""Integral-Lagrangian dynamics of the floating snake (SPEC section 3).

    M(Q) Q'' + C(Q, Q') Q' + D Q' + G(Q) = [0; tau_e] + sum_jk J_jk^T S_jk

Mass model: each module's mass is spread uniformly along its neutral axis as a stack of thin
discs of radius r (per unit mass, inertia r^2/4, r^2/4, r^2/2 about the slice x, y, z axes).
The integrals over xi are done by Gauss-Legendre quadrature with ``n_quad`` nodes per module
(exact for polynomials of degree 2 n_quad - 1; the integrands are analytic, so the error falls
geometrically: ``tests/custom_model/test_dynamics.py`` shows it). With the kinetic energy

    T = 1/2 sum_modules int_0^1 m (|v|^2 + w^T I w) dxi,

the generalised inertia is M = sum m (Jv Jv^T + Jw I Jw^T) and the Coriolis/centrifugal vector
C Q' is formed in Kane's (equivalent) form, sum m [Jv (J'v Q') + Jw (I J'w Q' + w x I w)],
from the bias accelerations the kinematics propagates along the chain. G holds gravity and the
actuator elasticity K l; D = eta on the 2n joint rates; tau_e = k_p P.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .conventions import cross
from .ground.contacts import ContactState, GroundContacts
from .hull import HullSlices, HullState
from .kinematics import (
    _EPS_FLAT,
    DEFAULT_SERIES_TERMS,
    EPS,
    SliceState,
    SnakeKinematics,
)
from .params import GroundParams, SnakeParams, WaterParams
from .skin import skin_grid
from .water import NoWater, PointForces, make_water_law

DEFAULT_QUADRATURE = 6
# (D.reshape(9) @ _LEVI_FLAT)_i = sum_jk eps_ijk D_jk: the moment from d^T F.
_LEVI_FLAT = -EPS.transpose(1, 2, 0).reshape(9, 3)


@dataclass
class WaterState:
    """Skin points and their water forces at one state (ring-major, n_rings * n_sigma points)."""

    x: np.ndarray  # (N, 3) positions [m]
    v: np.ndarray  # (N, 3) velocities [m/s]
    forces: PointForces
    offsets: np.ndarray  # (R, n_sigma, 3) offsets from the ring centres [m]


@dataclass
class Evaluation:
    """The equation of motion M Q'' = h at one state (:meth:`SnakeDynamics.evaluate`).

    Attributes:
        M: (N, N) generalised inertia [kg, kg m, kg m^2 by coordinate].
        h: (N,) right-hand side [N, N m]: actuation, elasticity, damping, gravity, Coriolis and
            water forces.
        mass: kinematics of the mass nodes.
        rings: kinematics of the skin rings.
        water: the skin points and their water forces (None without water).
        hull: the hull slices and their forces ("volume" only, else None).
        contacts: the ground contacts and their forces (with a ground, else None).
    """

    M: np.ndarray
    h: np.ndarray
    mass: SliceState
    rings: SliceState
    water: WaterState | None
    hull: HullState | None = None
    contacts: ContactState | None = None


class SnakeDynamics:
    """Terms of the equation of motion for one robot in one water.

    Args:
        params, water: the robot and the water.
        n_quad: Gauss-Legendre nodes per module for the mass integrals.
        terms: terms of the modal series.
        ground: the ground (SPEC 4d) or None; its contacts add to the water's forces.
    """

    def __init__(
        self,
        params: SnakeParams,
        water: WaterParams,
        n_quad: int = DEFAULT_QUADRATURE,
        terms: int = DEFAULT_SERIES_TERMS,
        *,
        ground: GroundParams | None = None,
    ) -> None:
        if not isinstance(n_quad, int) or not 1 <= n_quad <= 64:
            raise ValueError(f"n_quad must be an integer in [1, 64], got {n_quad!r}")
        self.params, self.water = params, water
        self.n_quad = n_quad
        n = params.n_modules
        nodes, weights = np.polynomial.legendre.leggauss(n_quad)
        local = 0.5 * (nodes + 1.0)
        self.mass_xi = (np.arange(n)[:, None] + local[None, :]).reshape(-1)
        self.mass = np.tile(0.5 * weights * params.module_mass, n)  # kg per node
        self.skin = skin_grid(params, water)
        self.ring_xi = self.skin.ring_xi
        self.sigma = self.skin.sigma
        self._ring_cs = self.skin.ring_circle(params.radius)
        self.n_mass = self.mass_xi.size
        self.n_ring = self.ring_xi.size
        # A slice law ("volume", SPEC 4b) is evaluated on its own slices, after the rings.
        self.water_model = make_water_law(water, gravity=params.gravity, samples=("skin", "hull"))
        self.hull = HullSlices(params, self.water_model) if water.model == "volume" else None
        hull_xi = self.hull.xi if self.hull is not None else np.zeros(0)
        # The ground's contact slices (SPEC 4d), after the hull's.
        self.ground = GroundContacts(params, ground) if ground is not None else None
        ground_xi = self.ground.xi if self.ground is not None else np.zeros(0)
        self.n_hull = hull_xi.size
        self.kin = SnakeKinematics(
            params, np.concatenate([self.mass_xi, self.ring_xi, hull_xi, ground_xi]), terms
        )
        r2 = params.radius**2
        self.disc_inertia = r2 * np.array([0.25, 0.25, 0.5])  # per unit mass, slice axes
        # sqrt weights so that M = A A^T with one matrix product.
        self._sqrt_m = np.sqrt(self.mass)[:, None, None]
        self._sqrt_mi = np.sqrt(self.mass[:, None] * self.disc_inertia[None, :])[:, None, :]
        # has_water: a point law acts on the skin points.
        self.has_water = self.hull is None and not isinstance(self.water_model, NoWater)
        self.ndof = params.n_dof
        self.kp = params.pressure_gain

    # -- pieces --------------------------------------------------------------------------------
    def split(self, state: SliceState) -> tuple[SliceState, SliceState]:
        """Split an evaluation into its mass-node and skin-ring parts."""
        rings = slice(self.n_mass, self.n_mass + self.n_ring)
        return self._part(state, slice(0, self.n_mass)), self._part(state, rings)

    def hull_part(self, state: SliceState) -> SliceState:
        """The hull slices' part of an evaluation ("volume" only)."""
        start = self.n_mass + self.n_ring
        return self._part(state, slice(start, start + self.n_hull))

    def ground_part(self, state: SliceState) -> SliceState:
        """The ground's contact slices' part of an evaluation (with a ground only)."""
        return self._part(state, slice(self.n_mass + self.n_ring + self.n_hull, None))

    @staticmethod
    def _part(state: SliceState, sl: slice) -> SliceState:
        get = lambda a: None if a is None else a[sl]  # noqa: E731
        return SliceState(
            *(get(getattr(state, f)) for f in ("x", "R", "Jv", "Jw", "v", "w", "a", "al"))
        )

    def mass_matrix(self, mass: SliceState) -> np.ndarray:
        """M (N, N) from the mass-node kinematics."""
        jwb = mass.Jw @ mass.R  # angular Jacobian in slice axes
        a = np.concatenate([mass.Jv * self._sqrt_m, jwb * self._sqrt_mi], axis=2)
        a = a.transpose(1, 0, 2).reshape(self.ndof, -1)
        return a @ a.T

    def coriolis(self, mass: SliceState) -> np.ndarray:
        """C(Q, Q') Q' (N,), Kane's form of the Lagrangian velocity-product terms."""
        jwb = mass.Jw @ mass.R
        rt = mass.R.transpose(0, 2, 1)
        wb = np.einsum("sij,sj->si", rt, mass.w)
        alb = np.einsum("sij,sj->si", rt, mass.al)
        iw = self.disc_inertia * wb
        rot = self.disc_inertia * alb + cross(wb, iw)
        m = self.mass[:, None]
        return np.einsum("skc,sc->k", mass.Jv, m * mass.a) + np.einsum("skc,sc->k", jwb, m * rot)

    def gravity(self, mass: SliceState) -> np.ndarray:
        """Gravity's generalised force dV/dQ (N,)."""
        return self.params.gravity * (mass.Jv[:, :, 2].T @ self.mass)

    def elastic(self, q_all: np.ndarray) -> np.ndarray:
        g = np.zeros(self.ndof)
        g[6:] = self.params.stiffness * q_all[6:]
        return g

    def damping(self, qd_all: np.ndarray) -> np.ndarray:
        d = np.zeros(self.ndof)
        d[6:] = self.params.damping * qd_all[6:]
        return d

    def actuation(self, pressures: np.ndarray) -> np.ndarray:
        tau = np.zeros(self.ndof)
        tau[6:] = self.kp * np.asarray(pressures, float)
        return tau

    def water_state(self, rings: SliceState) -> WaterState:
        """Skin point positions, velocities and water forces from the ring kinematics."""
        nr = rings.x.shape[0]
        d_t = rings.R[:, :, :2] @ self._ring_cs  # (R, 3, n_sigma) offsets from the ring centres
        d = d_t.transpose(0, 2, 1)
        x = (rings.x[:, None, :] + d).reshape(-1, 3)
        if rings.v is None:
            v = np.zeros_like(x)
        else:
            w_x_d = (rings.w @ _EPS_FLAT).reshape(nr, 3, 3) @ d_t  # w x d
            v = (rings.v[:, :, None] + w_x_d).transpose(0, 2, 1).reshape(-1, 3)
        if self.hull is not None:  # a slice law: no point forces; submerged = below the surface
            forces = PointForces(np.zeros_like(x), x[:, 2] < self.water.surface_z)
        else:
            forces = self.water_model.forces(x, v)
        return WaterState(x, v, forces, d)

    def water_generalised(self, rings: SliceState, ws: WaterState) -> np.ndarray:
        """sum_jk J_jk^T S_jk, reduced per ring to a force and a moment about its centre."""
        nr = rings.x.shape[0]
        f = ws.forces.force.reshape(ws.offsets.shape)
        fsum = f.sum(axis=1)
        # sum_k d_k x F_k = eps_ijk (D^T F)_jk, one product for all rings.
        msum = ((ws.offsets.transpose(0, 2, 1) @ f).reshape(nr, 9)) @ _LEVI_FLAT
        return np.einsum("rkc,rc->k", rings.Jv, fsum) + np.einsum("rkc,rc->k", rings.Jw, msum)

    def point_jacobians(self, rings: SliceState, offsets: np.ndarray) -> np.ndarray:
        """Translational Jacobians (N_points, ndof, 3) of the skin points."""
        jp = rings.Jv[:, None] + cross(rings.Jw[:, None], offsets[:, :, None, :])
        return jp.reshape(-1, self.ndof, 3)

    # -- the equation of motion ------------------------------------------------------------------
    def evaluate(self, q_all: np.ndarray, qd_all: np.ndarray, pressures: np.ndarray) -> Evaluation:
        """All terms at one state: M, and the right-hand side h with M Q'' = h."""
        state = self.kin.evaluate(q_all, qd_all)
        mass, rings = self.split(state)
        m = self.mass_matrix(mass)
        h = -self.coriolis(mass) - self.gravity(mass)
        # Joint forces: pressure, elasticity K l and damping eta l' act on the extensions only.
        p = self.params
        h[6:] += self.kp * pressures - p.stiffness * q_all[6:] - p.damping * qd_all[6:]
        ws = hs = cs = None
        if self.has_water:
            ws = self.water_state(rings)
            h = h + self.water_generalised(rings, ws)
        if self.hull is not None:
            slices = self.hull_part(state)
            hs = self.hull.state(slices, q_all)
            h = h + self.hull.generalised(slices, hs)
        if self.ground is not None:
            cs = self.ground.state(self.ground_part(state), q_all)
            h = h + self.ground.generalised(cs)
        return Evaluation(m, h, mass, rings, ws, hs, cs)

    def acceleration(
        self, q_all: np.ndarray, qd_all: np.ndarray, pressures: np.ndarray
    ) -> np.ndarray:
        """Q'' (N,)."""
        e = self.evaluate(q_all, qd_all, pressures)
        return np.linalg.solve(e.M, e.h)

    def state_jacobian(
        self, q_all: np.ndarray, qd_all: np.ndarray, pressures: np.ndarray
    ) -> np.ndarray:
        """Approximate d f / d y of the first-order system y = [Q, Q'] (2N, 2N).

        Keeps the stiff parts exactly: actuator elasticity and damping, and the water's
        J^T (dS/dx) J and J^T (dS/dv) J; it drops dM/dQ, the Coriolis and gravity
        derivatives, which are small at swimming speeds. It is only the Newton matrix of the
        implicit solver, so it changes the cost of a step, never its accuracy.
        """
        n = self.ndof
        state = self.kin.evaluate(q_all, qd_all)
        mass, rings = self.split(state)
        m = self.mass_matrix(mass)
        kq = np.zeros((n, n))
        cv = np.zeros((n, n))
        idx = np.arange(6, n)
        kq[idx, idx] = -self.params.stiffness
        cv[idx, idx] = -self.params.damping
        if self.has_water:
            ws = self.water_state(rings)
            sub = ws.forces.submerged
            if np.any(sub):
                jp = self.point_jacobians(rings, ws.offsets)[sub]
                dfdx, dfdv = self.water_model.derivatives(ws.x[sub], ws.v[sub])
                kq += np.einsum("pkc,pcd,pld->kl", jp, dfdx, jp)
                cv += np.einsum("pkc,pcd,pld->kl", jp, dfdv, jp)
        if self.hull is not None:  # the volume law's terms (custom_model.hull)
            slices = self.hull_part(state)
            k_hull, c_hull = self.hull.stiffness_damping(slices, self.hull.state(slices, q_all))
            kq += k_hull
            cv += c_hull
        if self.ground is not None:  # the ground's terms (custom_model.ground.contacts)
            cs = self.ground.state(self.ground_part(state), q_all)
            k_ground, c_ground = self.ground.stiffness_damping(cs)
            kq += k_ground
            cv += c_ground
        minv = np.linalg.inv(m)
        jac = np.zeros((2 * n, 2 * n))
        jac[:n, n:] = np.eye(n)
        jac[n:, :n] = minv @ kq
        jac[n:, n:] = minv @ cv
        return jac

    # -- diagnostics -----------------------------------------------------------------------------
    def centre_of_mass(self, mass: SliceState) -> np.ndarray:
        return self.mass @ mass.x / self.mass.sum()

    def linear_momentum(self, mass: SliceState) -> np.ndarray:
        return self.mass @ mass.v

    def energy(self, q_all: np.ndarray, qd_all: np.ndarray, pressures: np.ndarray) -> float:
        """Kinetic + gravitational + elastic energy - work potential of constant pressures [J]."""
        state = self.kin.evaluate(q_all, qd_all)
        mass, _ = self.split(state)
        m = self.mass_matrix(mass)
        kinetic = 0.5 * qd_all @ m @ qd_all
        grav = self.params.gravity * (self.mass @ mass.x[:, 2])
        l = q_all[6:]
        elastic = 0.5 * self.params.stiffness * (l @ l)
        work = self.kp * (np.asarray(pressures, float) @ l)
        return float(kinetic + grav + elastic - work)
