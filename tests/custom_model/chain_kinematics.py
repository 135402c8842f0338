"""Modal kinematics of the floating soft snake (SPEC section 2).

A module j bends by ``phi_j = (l_j1 - l_j2) / (2 r)`` in its section x-z plane and has length
``L_j = L0 + (l_j1 + l_j2) / 2``. In its base frame, the point at xi in [0, 1] is

    p(xi) = L xi (-f1(xi phi), 0, f2(xi phi)),   R(xi) = Ry(-xi phi),
    f1(theta) = (1 - cos theta) / theta,          f2(theta) = sin theta / theta,

the constant-curvature arc. Following Godage's modal kinematics, f1 and f2 (and through
cos = 1 - theta f1, sin = theta f2 the rotation) are evaluated as truncated Taylor series, which
have no singularity at phi = 0. ``DEFAULT_SERIES_TERMS = 12`` terms in theta^2 keep the error
against the closed form below 1e-13 m for |phi| <= 3 rad and below 1e-8 m up to
``MAX_BEND = 5`` rad (the remainder is ~ L theta^24 / 25!); ``tests/custom_model`` shows both and
the convergence with the number of terms.

The whole body is ``T(Q, xi) = T_b(Q) prod_j T_j``: the kinematics is a chain, evaluated module
by module. For every requested slice it returns position, orientation, the translational and
angular Jacobians with respect to the 12 (6 + 2n) generalised coordinates Q and, given Q', the
velocities and the velocity-product ("bias") accelerations J' Q' that the Coriolis term needs.
Jacobians are stored dof-major, ``Jv[s, k, :] = d x_s / d Q_k``, so that cross products act on
the last axis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from custom_model.params import SnakeParams, WaterParams

DEFAULT_SERIES_TERMS = 12
MAX_BEND = 5.0  # rad: beyond this the 12-term series loses 1e-8 m accuracy; a run stops there
EULER_LIMIT = 1e-3  # |cos beta| below this is the Euler singularity (snake standing vertical)

# Section frame -> world at Q = 0: neutral axis (+z) along world +x, actuator 1 (+x) along
# world +y, bending axis (+y) along world +z, so the straight snake lies horizontally.
R0 = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


class KinematicsError(ValueError):
    """A pose outside the model's domain (Euler singularity, bend beyond the series' range)."""


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (broadcasting; cheaper than np.cross on small arrays)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0), axis=-1)


def _series_coefficients(terms: int) -> np.ndarray:
    """Coefficients in u = theta^2 of f1/theta, f1', f1''/theta, f2, f2'/theta, f2''."""
    c = np.zeros((6, terms))
    for k in range(terms):
        a = (-1) ** k / math.factorial(2 * k + 2)  # f1 = sum a_k theta^(2k+1)
        b = (-1) ** k / math.factorial(2 * k + 1)  # f2 = sum b_k theta^(2k)
        c[0, k] = a
        c[1, k] = a * (2 * k + 1)
        c[3, k] = b
        if k >= 1:
            c[2, k - 1] = a * (2 * k + 1) * (2 * k)
            c[4, k - 1] = b * 2 * k
            c[5, k - 1] = b * 2 * k * (2 * k - 1)
    return c


def _modal_eval(theta: np.ndarray, coeffs: np.ndarray) -> np.ndarray:
    """Series evaluation on a flat theta array: powers of theta^2 times the coefficients."""
    u = theta * theta
    powers = np.empty((theta.size, coeffs.shape[1]))
    powers[:, 0] = 1.0
    powers[:, 1:] = u[:, None]
    np.cumprod(powers, axis=1, out=powers)
    s = (powers @ coeffs.T).T
    return np.stack((theta * s[0], s[3], s[1], theta * s[4], theta * s[2], s[5]))


def modal_functions(theta: np.ndarray, terms: int = DEFAULT_SERIES_TERMS) -> np.ndarray:
    """f1, f2 and their first two derivatives at theta, from the truncated series.

    Returns an array (6, *theta.shape): f1, f2, f1', f2', f1'', f2''.
    """
    theta = np.asarray(theta, float)
    out = _modal_eval(theta.reshape(-1), _series_coefficients(terms))
    return out.reshape((6, *theta.shape))


def closed_form_arc(phi: np.ndarray, length: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """The closed-form arc point p(xi) in the module frame (reference for tests; phi != 0)."""
    th = xi * phi
    return np.stack(
        (-length * (1 - np.cos(th)) / phi, np.zeros_like(th), length * np.sin(th) / phi), -1
    )


def euler_rotation(alpha: float, beta: float, gamma: float) -> np.ndarray:
    """R_b = Rz(alpha) Ry(beta) Rx(gamma) R0 (SPEC section 2)."""
    ca, sa, cb, sb, cg, sg = (
        math.cos(alpha),
        math.sin(alpha),
        math.cos(beta),
        math.sin(beta),
        math.cos(gamma),
        math.sin(gamma),
    )
    rz = np.array([[ca, -sa, 0.0], [sa, ca, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cb, 0.0, sb], [0.0, 1.0, 0.0], [-sb, 0.0, cb]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cg, -sg], [0.0, sg, cg]])
    return rz @ ry @ rx @ R0


def euler_from_rotation(r: np.ndarray) -> tuple[float, float, float]:
    """Inverse of :func:`euler_rotation`: (alpha, beta, gamma) with beta in (-pi/2, pi/2)."""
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


def split_global_xi(xi: np.ndarray, n_modules: int) -> tuple[np.ndarray, np.ndarray]:
    """Module index and local xi of global xi in [0, n]; a boundary point is the lower tip."""
    xi = np.asarray(xi, float)
    if np.any(xi < -1e-12) or np.any(xi > n_modules + 1e-12):
        raise ValueError(f"xi must lie in [0, {n_modules}], got range [{xi.min()}, {xi.max()}]")
    module = np.clip(np.ceil(xi - 1e-12).astype(int) - 1, 0, n_modules - 1)
    return module, xi - module


# Levi-Civita tensor: skew(w) = EPS @ w is the matrix with skew(w) @ x = w x x.
EPS = np.zeros((3, 3, 3))
EPS[0, 2, 1], EPS[1, 0, 2], EPS[2, 1, 0] = 1.0, 1.0, 1.0
EPS[0, 1, 2], EPS[1, 2, 0], EPS[2, 0, 1] = -1.0, -1.0, -1.0
_EPS_FLAT = EPS.reshape(9, 3).T  # (w @ _EPS_FLAT).reshape(-1, 3, 3) = skew(w), batched

# Linear maps from the six modal functions (f1, f2, f1', f2', f1'', f2'') to the local shape
# vectors g = (-f1, 0, f2), g' and g'' (p = L xi g(xi phi)).
_SHAPE_MAP = np.zeros((6, 3, 3))
_SHAPE_MAP[0, 0, 0], _SHAPE_MAP[1, 0, 2] = -1.0, 1.0
_SHAPE_MAP[2, 1, 0], _SHAPE_MAP[3, 1, 2] = -1.0, 1.0
_SHAPE_MAP[4, 2, 0], _SHAPE_MAP[5, 2, 2] = -1.0, 1.0
_SHAPE_MAP = _SHAPE_MAP.reshape(6, 9)
# Ry(-theta) = constant + cos(theta) RC + sin(theta) RS.
_R_CONST = np.zeros((3, 3))
_R_CONST[1, 1] = 1.0
_R_COS = np.zeros((3, 3))
_R_COS[0, 0] = _R_COS[2, 2] = 1.0
_R_SIN = np.zeros((3, 3))
_R_SIN[0, 2], _R_SIN[2, 0] = -1.0, 1.0


class SnakeKinematics:
    """Kinematics of the slices at fixed global xi values, for one robot.

    The module-frame (local) shape functions of every slice and of every module tip are
    evaluated in one vectorised pass; the tips are then chained into the module base frames
    (a loop over the n modules, never over points), and all slices are composed with their
    module's base frame at once.

    Args:
        params: the robot.
        xi: global xi values in [0, n] of the slices to evaluate.
        terms: number of terms of the modal series.
    """

    def __init__(
        self, params: SnakeParams, xi: np.ndarray, terms: int = DEFAULT_SERIES_TERMS
    ) -> None:
        self.params = params
        self.n = params.n_modules
        self.ndof = params.n_dof
        self.xi = np.asarray(xi, float).reshape(-1)
        self.terms = terms
        module, local = split_global_xi(self.xi, self.n)
        self.n_slices = self.xi.size
        # Entries: the slices, then the n module tips (local xi = 1).
        self._mod = np.concatenate([module, np.arange(self.n)])
        self._xi = np.concatenate([local, np.ones(self.n)])
        # One-hot selectors of each slice's own two columns, for the module's own Jacobian part.
        cols = 6 + 2 * module
        self._own = np.zeros((self.n_slices, self.ndof, 2))
        self._own[np.arange(self.n_slices), cols, 0] = 1.0
        self._own[np.arange(self.n_slices), cols + 1, 1] = 1.0
        self._own_pm = self._own[:, :, 0] - self._own[:, :, 1]
        self._coeffs = _series_coefficients(terms)

    def evaluate(self, q_all: np.ndarray, qd_all: np.ndarray | None = None) -> SliceState:
        """World kinematics of all slices at Q (and Q', for velocities and bias accelerations)."""
        p = self.params
        q_all = np.asarray(q_all, float)
        n, ndof, r = self.n, self.ndof, p.radius
        alpha, beta, gamma = (float(v) for v in q_all[3:6])
        if abs(math.cos(beta)) < EULER_LIMIT:
            raise KinematicsError(
                f"Euler singularity: pitch beta = {beta:.6f} rad is at +-pi/2 (the snake stands "
                "vertically), outside the swimming envelope of the floating-base coordinates"
            )
        l1, l2 = q_all[6::2], q_all[7::2]
        length = p.rest_length + 0.5 * (l1 + l2)
        phi = (l1 - l2) / (2.0 * r)
        if np.any(np.abs(phi) > MAX_BEND):
            j = int(np.argmax(np.abs(phi)))
            raise KinematicsError(
                f"module {j + 1} bends by {phi[j]:.3f} rad, beyond the modal series' validity "
                f"range |phi| <= {MAX_BEND} rad"
            )
        if np.any(length <= 0.0):
            j = int(np.argmin(length))
            raise KinematicsError(f"module {j + 1} has non-positive length {length[j]:.4g} m")
        with_vel = qd_all is not None
        inv2r = 1.0 / (2.0 * r)

        # -- local shape functions of all entries, in their module's base frame ------------------
        mod, xi = self._mod, self._xi
        th = xi * phi[mod]
        f = _modal_eval(th, self._coeffs)
        shapes = (f.T @ _SHAPE_MAP).reshape(-1, 3, 3)
        g, dg, ddg = shapes[:, 0], shapes[:, 1], shapes[:, 2]
        lp = length[mod] * xi
        p_loc = lp[:, None] * g
        dp_dl = xi[:, None] * g  # d p / d L
        dp_dphi = (lp * xi)[:, None] * dg  # d p / d phi
        dp1 = 0.5 * dp_dl + inv2r * dp_dphi  # d p / d l_j1
        dp2 = 0.5 * dp_dl - inv2r * dp_dphi  # d p / d l_j2
        rloc = (
            _R_CONST
            + (1.0 - th * f[0])[:, None, None] * _R_COS
            + (th * f[1])[:, None, None] * _R_SIN
        )
        if with_vel:
            qd_all = np.asarray(qd_all, float)
            ld1, ld2 = qd_all[6::2], qd_all[7::2]
            lengthd = 0.5 * (ld1 + ld2)
            phid = (ld1 - ld2) * inv2r
            lde, phide = lengthd[mod], phid[mod]
            pd = dp_dl * lde[:, None] + dp_dphi * phide[:, None]
            pdd = (2.0 * lde * phide * xi * xi)[:, None] * dg + (phide * phide * lp * xi * xi)[
                :, None
            ] * ddg

        # -- the floating base and the chain of module base frames -------------------------------
        ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
        o = q_all[0:3].copy()
        rot = euler_rotation(alpha, beta, gamma)
        jv = np.zeros((ndof, 3))
        jv[0:3] = np.eye(3)
        jw = np.zeros((ndof, 3))
        jw[3] = (0.0, 0.0, 1.0)
        jw[4] = (-sa, ca, 0.0)  # Rz(alpha) ey
        jw[5] = (ca * cb, sa * cb, -sb)  # Rz(alpha) Ry(beta) ex
        frames_o = np.empty((n, 3))
        frames_r = np.empty((n, 3, 3))
        frames_jv = np.empty((n, ndof, 3))
        frames_jw = np.empty((n, ndof, 3))
        if with_vel:
            ad, bd, gd = qd_all[3:6]
            w = jw[3:6].T @ qd_all[3:6]
            acc = np.zeros(3)
            # d/dt of the Euler axes: a4' = alpha' ez x a4, a5' = (alpha' ez + beta' a4) x a5.
            w_a = np.array([0.0, 0.0, ad])
            al = bd * (EPS @ w_a) @ jw[4] + gd * (EPS @ (w_a + bd * jw[4])) @ jw[5]
            frames_w = np.empty((n, 3))
            frames_a = np.empty((n, 3))
            frames_al = np.empty((n, 3))
            frames_sw = np.empty((n, 3, 3))
        s0 = self.n_slices
        for m in range(n):
            frames_o[m], frames_r[m], frames_jv[m], frames_jw[m] = o, rot, jv, jw
            tip = s0 + m
            rp = rot @ p_loc[tip]
            col = 6 + 2 * m
            jv = jv + jw @ (EPS @ rp)  # d(o + R p)/dQ: rotation of the frame moves the tip
            jv[col] += rot @ dp1[tip]
            jv[col + 1] += rot @ dp2[tip]
            ax = -inv2r * rot[:, 1]
            jw = jw.copy()
            jw[col] += ax
            jw[col + 1] -= ax
            if with_vel:
                frames_w[m], frames_a[m], frames_al[m] = w, acc, al
                pdw = rot @ pd[tip]
                wl = -phid[m] * rot[:, 1]
                sw = EPS @ w
                frames_sw[m] = sw
                wrp = sw @ rp
                acc = acc + (EPS @ al) @ rp + sw @ (wrp + 2.0 * pdw) + rot @ pdd[tip]
                al = al + sw @ wl
                w = w + wl
            o = o + rp
            rot = rot @ rloc[tip]

        # -- all slices at once -------------------------------------------------------------------
        ms = mod[:s0]
        rot_s = frames_r[ms]
        if with_vel:
            world = rot_s @ np.stack((p_loc[:s0], dp1[:s0], dp2[:s0], pd[:s0], pdd[:s0]), -1)
        else:
            world = rot_s @ np.stack((p_loc[:s0], dp1[:s0], dp2[:s0]), -1)
        rp = world[:, :, 0]
        x = frames_o[ms] + rp
        rs = rot_s @ rloc[:s0]
        jw_o = frames_jw[ms]
        skew_rp = (rp @ _EPS_FLAT).reshape(-1, 3, 3)
        jv_s = frames_jv[ms] + jw_o @ skew_rp + self._own @ world[:, :, 1:3].transpose(0, 2, 1)
        axis = -(xi[:s0] * inv2r)[:, None] * rot_s[:, :, 1]
        jw_s = jw_o + self._own_pm[:, :, None] * axis[:, None, :]
        if not with_vel:
            return SliceState(x, rs, jv_s, jw_s)
        v_s = qd_all @ jv_s
        w_s = qd_all @ jw_s
        pdw, pddw = world[:, :, 3], world[:, :, 4]
        wl = -(xi[:s0] * phide[:s0])[:, None] * rot_s[:, :, 1]
        c1 = -skew_rp @ np.stack((frames_w[ms], frames_al[ms]), -1)  # w x rp, al x rp
        c2 = frames_sw[ms] @ np.stack((c1[:, :, 0] + 2.0 * pdw, wl), -1)
        a_s = frames_a[ms] + c1[:, :, 1] + c2[:, :, 0] + pddw
        al_s = frames_al[ms] + c2[:, :, 1]
        return SliceState(x, rs, jv_s, jw_s, v_s, w_s, a_s, al_s)


def ring_xi(params: SnakeParams, water: WaterParams) -> np.ndarray:
    """Global xi of the skin rings: linspace(0, n, points_per_module n + 1)."""
    n = params.n_modules
    return np.linspace(0.0, n, water.n_rings(n))


def ring_sigma(water: WaterParams) -> np.ndarray:
    """Angles sigma_k = 2 pi k / n_sigma of the points around a ring [rad]."""
    return 2.0 * np.pi * np.arange(water.n_sigma) / water.n_sigma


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
