"""Modal kinematics of the floating soft snake (SPEC section 2).

A module j bends by ``phi_j = (l_j1 - l_j2) / (2 r)`` in its section x-z plane and has length
``L_j = L0 + (l_j1 + l_j2) / 2``. In its base frame, the point at xi in [0, 1] is

    p(xi) = L xi (-f1(xi phi), 0, f2(xi phi)),   R(xi) = Ry(-xi phi),
    f1(theta) = (1 - cos theta) / theta,          f2(theta) = sin theta / theta,

the constant-curvature arc. Written as a complex number x + i z of the section x-z plane,
p = L xi i E(xi phi) with E(theta) = (e^{i theta} - 1) / (i theta) = sum_k (i theta)^k / (k+1)!,
and Ry(-theta) is the multiplication by e^{i theta} = 1 + i theta E(theta). Following Godage's
modal kinematics, E and its derivatives are evaluated as this truncated Taylor series, which has
no singularity at phi = 0 (the closed form divides by phi). With ``DEFAULT_SERIES_TERMS = 24``
powers of theta the truncation error is below L |theta|^24 / 25!: under 1e-13 m for
|phi| <= 3 rad and under 1e-8 m up to ``MAX_BEND = 5`` rad, where a run stops;
``tests/custom_model/test_kinematics.py`` checks both and the convergence with the order.

The whole body is ``T(Q, xi) = T_b(Q) prod_j T_j``. Every module bends about its section y axis,
which Ry leaves unchanged, so the product of the module transforms stays in the base frame's
x-z plane: frame angles are cumulative sums of the bends and module origins cumulative sums of
the rotated tip vectors, all in complex arithmetic vectorised over slices and modules. The base
transform then places the plane in the world. For every requested slice the kinematics returns
position, orientation, the translational and angular Jacobians with respect to the 6 + 2n
generalised coordinates Q and, given Q', the velocities and the velocity-product ("bias")
accelerations J' Q' that the Coriolis term needs. Jacobians are stored dof-major,
``Jv[s, k, :] = d x_s / d Q_k``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .conventions import bend_extension, cross, euler_rate_matrix
from .errors import KinematicsError
from .params import SnakeParams, WaterParams
from .skin import ring_sigma, ring_xi

__all__ = [
    "DEFAULT_SERIES_TERMS",
    "EPS",
    "MAX_BEND",
    "R0",
    "KinematicsError",
    "SliceState",
    "SnakeKinematics",
    "backbone",
    "check_pose",
    "closed_form_arc",
    "cross",
    "euler_from_rotation",
    "euler_rotation",
    "modal_arc",
    "modal_series",
    "ring_sigma",
    "ring_xi",
    "skin_offsets",
    "skin_points",
]

DEFAULT_SERIES_TERMS = 24
MAX_BEND = 5.0  # rad: beyond this the 24-term series loses 1e-8 m accuracy; a run stops there
EULER_LIMIT = 1e-3  # |cos beta| below this is the Euler singularity (snake standing vertical)

# Section frame -> world at Q = 0: neutral axis (+z) along world +x, actuator 1 (+x) along
# world +y, bending axis (+y) along world +z, so the straight snake lies horizontally.
R0 = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])

# skew(w) = EPS @ w is the matrix with skew(w) @ x = w x x.
EPS = np.zeros((3, 3, 3))
EPS[0, 2, 1], EPS[1, 0, 2], EPS[2, 1, 0] = 1.0, 1.0, 1.0
EPS[0, 1, 2], EPS[1, 2, 0], EPS[2, 0, 1] = -1.0, -1.0, -1.0
_EPS_FLAT = EPS.reshape(9, 3).T  # (r @ _EPS_FLAT).reshape(-1, 3, 3) = skew(r), batched
_EYE3 = np.eye(3)


def series_coefficients(terms: int) -> np.ndarray:
    """Complex coefficients (terms, 3) of theta^j in E, E' and E'' (see the module docstring)."""
    c = np.zeros((terms, 3), complex)
    for k in range(terms):
        a = 1j**k / math.factorial(k + 1)
        c[k, 0] += a
        if k >= 1:
            c[k - 1, 1] += k * a
        if k >= 2:
            c[k - 2, 2] += k * (k - 1) * a
    return c


def _powers(theta: np.ndarray, terms: int) -> np.ndarray:
    p = np.empty((theta.size, terms))
    p[:, 0] = 1.0
    p[:, 1:] = theta[:, None]
    return np.cumprod(p, axis=1, out=p)


def modal_series(theta: np.ndarray, terms: int = DEFAULT_SERIES_TERMS) -> np.ndarray:
    """E, E' and E'' at theta from the truncated series: complex array (3, *theta.shape)."""
    theta = np.asarray(theta, float)
    out = _powers(theta.reshape(-1), terms) @ series_coefficients(terms)
    return out.T.reshape((3, *theta.shape))


def modal_arc(
    phi: np.ndarray, length: np.ndarray, xi: np.ndarray, terms: int = DEFAULT_SERIES_TERMS
) -> np.ndarray:
    """The arc point p(xi) (..., 3) in the module frame, from the modal series."""
    phi, length, xi = np.broadcast_arrays(*(np.asarray(a, float) for a in (phi, length, xi)))
    e = modal_series(xi * phi, terms)[0]
    z = 1j * length * xi * e
    return np.stack((z.real, np.zeros_like(z.real), z.imag), -1)


def closed_form_arc(phi: np.ndarray, length: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """The closed-form arc point p(xi) in the module frame (the reference for tests; phi != 0)."""
    th = xi * phi
    return np.stack(
        (-length * (1 - np.cos(th)) / phi, np.zeros_like(th), length * np.sin(th) / phi), -1
    )


def euler_rotation(alpha: float, beta: float, gamma: float) -> np.ndarray:
    """R_b = Rz(alpha) Ry(beta) Rx(gamma) R0 (SPEC section 2)."""
    ca, sa = math.cos(alpha), math.sin(alpha)
    cb, sb = math.cos(beta), math.sin(beta)
    cg, sg = math.cos(gamma), math.sin(gamma)
    rzyx = np.array(
        [
            [ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg],
            [sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg],
            [-sb, cb * sg, cb * cg],
        ]
    )
    return rzyx @ R0


def euler_from_rotation(r: np.ndarray) -> tuple[float, float, float]:
    """Inverse of :func:`euler_rotation`: (alpha, beta, gamma) with beta in [-pi/2, pi/2]."""
    m = r @ R0.T  # = Rz Ry Rx
    beta = math.asin(max(-1.0, min(1.0, -m[2, 0])))
    alpha = math.atan2(m[1, 0], m[0, 0])
    gamma = math.atan2(m[2, 1], m[2, 2])
    return alpha, beta, gamma


@dataclass
class SliceState:
    """World kinematics of a set of slices (cross-sections of the body).

    Attributes (S slices, N = 6 + 2n coordinates):
        x: (S, 3) neutral-axis positions [m].
        R: (S, 3, 3) slice orientations (columns: slice x, y, z axes in world).
        Jv, Jw: (S, N, 3) translational [m per unit Q] and angular Jacobians.
        v, w: (S, 3) linear [m/s] and angular [rad/s] velocities (None without Q').
        a, al: (S, 3) bias accelerations J' Q' [m/s^2, rad/s^2] (None without Q').
    """

    x: np.ndarray
    R: np.ndarray
    Jv: np.ndarray
    Jw: np.ndarray
    v: np.ndarray | None = None
    w: np.ndarray | None = None
    a: np.ndarray | None = None
    al: np.ndarray | None = None


@dataclass
class _Plane:
    """Intermediate results of the base-plane chain (complex x + i z), per entry (slices, then
    module tips) or per slice (``fs``, ``X``, ``eth``, ``dX``)."""

    f: np.ndarray  # (S + n, 3) E, E', E''
    ide: np.ndarray  # i E'
    lx: np.ndarray  # L xi
    pos: np.ndarray  # p(xi)
    dp_dl: np.ndarray
    dp_dphi: np.ndarray
    frame: np.ndarray  # (n,) e^{i Phi_m}
    fs: np.ndarray  # (S,) frame of each slice's module
    X: np.ndarray  # (S,) slice positions in the base plane
    eth: np.ndarray  # (S,) slice orientations e^{i (Phi + theta)}
    dX: np.ndarray  # (S, 2n) d X / d l


def split_global_xi(xi: np.ndarray, n_modules: int) -> tuple[np.ndarray, np.ndarray]:
    """Module index and local xi of global xi in [0, n]; a boundary point is the lower tip."""
    xi = np.asarray(xi, float)
    if np.any(xi < -1e-12) or np.any(xi > n_modules + 1e-12):
        raise ValueError(f"xi must lie in [0, {n_modules}], got range [{xi.min()}, {xi.max()}]")
    module = np.clip(np.ceil(xi - 1e-12).astype(int) - 1, 0, n_modules - 1)
    return module, xi - module


def slice_lengths(
    params: SnakeParams, weight: np.ndarray, module: np.ndarray, q_all: np.ndarray
) -> np.ndarray:
    """ds (S,) [m]: each slice's share ``weight`` of its module's (``module``) current length
    L0 + (l1 + l2) / 2, the hull slices' and the ground's tube contacts' alike."""
    _, extension = bend_extension(q_all[6::2], q_all[7::2], params.radius)
    return weight * (params.rest_length + extension)[module]


def check_pose(q_all: np.ndarray, params: SnakeParams) -> None:
    """Raise KinematicsError for a pose outside the model's domain."""
    q = q_all.tolist()
    beta = q[4]
    if abs(math.cos(beta)) < EULER_LIMIT:
        raise KinematicsError(
            f"Euler singularity: pitch beta = {beta:.6f} rad is at +-pi/2 (the snake stands "
            "vertically), outside the swimming envelope of the floating-base coordinates"
        )
    phis, exts = bend_extension(q[6::2], q[7::2], params.radius)
    for j, (phi, ext) in enumerate(zip(phis.tolist(), exts.tolist(), strict=True)):
        if abs(phi) > MAX_BEND:
            raise KinematicsError(
                f"module {j + 1} bends by {phi:.3f} rad, beyond the modal series' validity "
                f"range |phi| <= {MAX_BEND} rad"
            )
        if params.rest_length + ext <= 0.0:
            raise KinematicsError(f"module {j + 1} has non-positive length")


class SnakeKinematics:
    """Kinematics of the slices at fixed global xi values, for one robot.

    Args:
        params: the robot.
        xi: global xi values in [0, n] of the slices to evaluate.
        terms: number of powers of theta in the modal series.
    """

    def __init__(
        self, params: SnakeParams, xi: np.ndarray, terms: int = DEFAULT_SERIES_TERMS
    ) -> None:
        self.params = params
        n = self.n = params.n_modules
        self.ndof = params.n_dof
        self.xi = np.asarray(xi, float).reshape(-1)
        self.terms = terms
        module, local = split_global_xi(self.xi, n)
        S = self.n_slices = self.xi.size
        # Entries: the slices, then the n module tips (local xi = 1).
        self._mod = np.concatenate([module, np.arange(n)])
        self._xi = np.concatenate([local, np.ones(n)])
        self._coeffs = series_coefficients(terms)
        inv2r = 1.0 / (2.0 * params.radius)
        self._dphi = np.array([inv2r, -inv2r])  # d phi_j / d (l_j1, l_j2)
        j = np.arange(n)
        self._lower = (j[None, :] < module[:, None])[:, :, None]  # modules before the slice's
        self._own = (j[None, :] == module[:, None])[:, :, None]
        # d Theta / d l is constant: dphi on every module below, xi dphi on the slice's own.
        lower_f = self._lower[:, :, 0].astype(float)
        own_xi = self._own[:, :, 0] * local[:, None]
        self._dtheta = ((lower_f + own_xi)[:, :, None] * self._dphi).reshape(S, 2 * n)

    def _plane(self, q_all: np.ndarray) -> _Plane:
        """Shape functions and the chain of module frames in the base plane (complex x + i z)."""
        n, S = self.n, self.n_slices
        inv2r = self._dphi[0]
        l1, l2 = q_all[6::2], q_all[7::2]
        # conventions.bend_extension, with phi multiplied by the stored 1/(2r) the Jacobians use
        # (cheaper; it may differ from the division by one rounding, so it stays as it was).
        length = self.params.rest_length + 0.5 * (l1 + l2)
        phi = (l1 - l2) * inv2r

        # -- module-plane shape functions of all entries (slices and tips) ------------------------
        mod, xi = self._mod, self._xi
        th = xi * phi[mod]
        f = _powers(th, self.terms) @ self._coeffs  # E, E', E''
        ie, ide = 1j * f[:, 0], 1j * f[:, 1]
        lx = length[mod] * xi
        pos = lx * ie  # p(xi)
        dp_dl = xi * ie  # d p / d L
        dp_dphi = lx * xi * ide  # d p / d phi
        dp = np.stack((0.5 * dp_dl + inv2r * dp_dphi, 0.5 * dp_dl - inv2r * dp_dphi), -1)
        turn = 1.0 + th * ie  # e^{i theta} = 1 + i theta E

        # -- chain of module frames in the base plane: cumulative products and sums ---------------
        frame = np.ones(n, complex)  # e^{i Phi_m}, Phi_m = bend of all modules below m
        frame[1:] = np.cumprod(turn[S:])[:-1]
        origin = np.zeros(n + 1, complex)
        origin[1:] = np.cumsum(frame * pos[S:])
        ms = mod[:S]
        fs = frame[ms]
        X = origin[ms] + fs * pos[:S]
        eth = fs * turn[:S]
        # d X / d l_jk: own module: rotated shape derivative; modules below: their tip moves and
        # everything beyond it turns about it.
        below = (frame[:, None] * dp[S:])[None] + 1j * self._dphi * (X[:, None] - origin[None, 1:])[
            :, :, None
        ]
        dX = np.where(self._lower, below, 0.0) + self._own * (fs[:, None] * dp[:S])[:, None, :]
        dX = dX.reshape(S, 2 * n)
        return _Plane(f, ide, lx, pos, dp_dl, dp_dphi, frame, fs, X, eth, dX)

    def _plane_rates(self, pl: _Plane, qd_all: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Plane velocity dX Q' and bias acceleration (Q'' = 0) of the slices, complex (S,)."""
        n, S, mod, xi = self.n, self.n_slices, self._mod, self._xi
        ld1, ld2 = qd_all[6::2], qd_all[7::2]
        lengthd = 0.5 * (ld1 + ld2)
        phid = (ld1 - ld2) * self._dphi[0]
        frame_rate = np.zeros(n)
        frame_rate[1:] = np.cumsum(phid)[:-1]
        # d^2/dt^2 (e^{i Phi} p) with Q'' = 0 = e^{i Phi} (-Phi'^2 p + 2 i Phi' p' + p'').
        lde, phide, fre = lengthd[mod], phid[mod], frame_rate[mod]
        pdot = pl.dp_dl * lde + pl.dp_dphi * phide
        pddot = xi * xi * phide * (2.0 * pl.ide * lde + pl.lx * (1j * pl.f[:, 2]) * phide)
        acc = np.concatenate([pl.fs, pl.frame]) * (-fre * fre * pl.pos + 2j * fre * pdot + pddot)
        acc_base = np.zeros(n, complex)
        acc_base[1:] = np.cumsum(acc[S:])[:-1]
        return pl.dX @ qd_all[6:], acc_base[mod[:S]] + acc[:S]

    def evaluate(self, q_all: np.ndarray, qd_all: np.ndarray | None = None) -> SliceState:
        """World kinematics of all slices at Q (and Q', for velocities and bias accelerations)."""
        q_all = np.asarray(q_all, float)
        check_pose(q_all, self.params)
        n, S = self.n, self.n_slices
        pl = self._plane(q_all)
        columns = [pl.X[:, None], pl.eth[:, None], 1j * pl.eth[:, None], pl.dX]
        with_vel = qd_all is not None
        if with_vel:
            qd_all = np.asarray(qd_all, float)
            xd, xdd = self._plane_rates(pl, qd_all)
            columns += [xd[:, None], xdd[:, None]]
        planar = np.concatenate(columns, axis=1)

        # -- into the world: Re(Z (ex - i ez)) maps a plane vector Z = x + i z to world ------------
        alpha, beta, gamma = q_all[3:6].tolist()
        rb = euler_rotation(alpha, beta, gamma)
        ey = rb[:, 1]
        world = planar.view(np.float64).reshape(S, -1, 2) @ rb[:, 0:3:2].T
        r_s = world[:, 0]
        x = q_all[0:3] + r_s
        rot = np.stack((world[:, 1], np.broadcast_to(ey, (S, 3)), world[:, 2]), axis=2)
        axes = np.ascontiguousarray(euler_rate_matrix(alpha, beta).T)  # rows: Euler axes
        jv = np.empty((S, self.ndof, 3))
        jv[:, 0:3] = _EYE3
        # a_k x r = -skew(r) a_k: one product for the three Euler axes.
        jv[:, 3:6] = -((r_s @ _EPS_FLAT).reshape(S, 3, 3) @ axes.T).transpose(0, 2, 1)
        jv[:, 6:] = world[:, 3 : 3 + 2 * n]
        jw = np.zeros((S, self.ndof, 3))
        jw[:, 3:6] = axes
        jw[:, 6:] = -self._dtheta[:, :, None] * ey
        if not with_vel:
            return SliceState(x, rot, jv, jw)
        a, al = self._bias(qd_all, axes, ey, r_s, world[:, -2], world[:, -1])
        return SliceState(x, rot, jv, jw, qd_all @ jv, qd_all @ jw, a, al)

    def _bias(
        self,
        qd_all: np.ndarray,
        axes: np.ndarray,
        ey: np.ndarray,
        r_s: np.ndarray,
        xd_w: np.ndarray,
        xdd_w: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Bias accelerations J' Q' (Q'' = 0), linear (S, 3) and angular (S, 3), from the base's
        turning frame and the plane's own rates (world velocity xd_w, acceleration xdd_w)."""
        # Base angular velocity and its bias derivative (the Euler axes turn with alpha, beta).
        ad, bd, gd = qd_all[3:6].tolist()
        wb = axes.T @ qd_all[3:6]
        # alb = bd (ad ez x a4) + gd ((ad ez + bd a4) x a5); ez x a4 written out.
        a4, a5 = axes[1], axes[2]
        u = np.array([bd * a4[0], bd * a4[1], ad])
        alb = bd * ad * np.array([-a4[1], a4[0], 0.0]) + gd * cross(u, a5)
        sw, sal = EPS @ wb, EPS @ alb
        a = r_s @ (sal + sw @ sw).T + 2.0 * xd_w @ sw.T + xdd_w
        al = alb - (self._dtheta @ qd_all[6:])[:, None] * (sw @ ey)
        return a, al


def skin_offsets(state: SliceState, radius: float, sigma: np.ndarray) -> np.ndarray:
    """World offsets (S, n_sigma, 3) of the skin points from their rings' neutral-axis points."""
    return radius * (
        np.cos(sigma)[None, :, None] * state.R[:, None, :, 0]
        + np.sin(sigma)[None, :, None] * state.R[:, None, :, 1]
    )


def skin_points(q_all: np.ndarray, params: SnakeParams, water: WaterParams) -> np.ndarray:
    """World positions (n_rings * n_sigma, 3) of the skin points, ring-major (SPEC section 2)."""
    kin = SnakeKinematics(params, ring_xi(params, water))
    state = kin.evaluate(q_all)
    d = skin_offsets(state, params.radius, ring_sigma(water))
    return (state.x[:, None, :] + d).reshape(-1, 3)


def backbone(q_all: np.ndarray, params: SnakeParams, xi: np.ndarray) -> SliceState:
    """Kinematics (positions, orientations, Jacobians) of the neutral axis at global xi."""
    return SnakeKinematics(params, xi).evaluate(q_all)
