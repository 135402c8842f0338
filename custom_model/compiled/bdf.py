"""A compiled variable-order BDF integrator: scipy's ``BDF`` ported to numba, step for step.

This follows ``scipy/integrate/_ivp/bdf.py`` (scipy 1.17) line by line: orders 1 to 5 with the
NDF modification (Shampine and Reichelt's kappa), quasi-constant steps with the differences
array D rescaled on a step change (``change_D``), simplified Newton iterations on I - c J with
the LU factors reused until a step changes, a fresh Jacobian when Newton fails to converge,
and the same error norms, safety factors and order selection. ``solve_ivp``'s driver is
ported too: the initial step (``select_initial_step``), the samples at ``t_eval`` from the BDF
interpolant of each step, and a terminal event (the Euler singularity: cos beta changing sign
in the direction away from the start) located on that interpolant. With the same right-hand
side and Jacobian it takes the same steps as ``solve_ivp(method="BDF")``; what differs are
round-off (the compiled kernels sum in another order) and the event's root finder (bisection
here, ``brentq`` there: both to a few ulps of t).

Python is paid only between calls: :func:`advance` runs up to ``max_steps`` steps and returns,
so a caller can show progress; the whole state lives in a :class:`BdfState`.

The step's parts (:func:`initial_step`, :func:`step`, :func:`solve_step`, :func:`newton`) are
inlined into :func:`start` and :func:`advance` in numba's IR (``inline="always"``): every
separately compiled kernel emits its own machine code for all it calls, so each level of
calls kept apart would add a compilation of the right-hand side and Jacobian below it.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .dynamics import Buffers, Model, jacobian, rhs
from .kinematics import OK
from .linalg import lu_factor, lu_solve

MAX_ORDER = 5
NEWTON_MAXITER = 4
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
EPS = np.finfo(float).eps

RUNNING = -1  # advance() stopped after max_steps; call again
FINISHED = 0
TOO_SMALL = 10  # status: required step below the spacing of floating-point numbers
EVENT = 11  # status: the Euler-singularity event (cos beta crossed zero)

_KAPPA = np.array([0.0, -0.1850, -1.0 / 9.0, -0.0823, -0.0415, 0.0])
GAMMA = np.concatenate(([0.0], np.cumsum(1.0 / np.arange(1, MAX_ORDER + 1))))
ALPHA = (1.0 - _KAPPA) * GAMMA
ERROR_CONST = _KAPPA * GAMMA + 1.0 / np.arange(1, MAX_ORDER + 2)

# Indices into BdfState.st.
T, H_ABS, ORDER, N_EQUAL, LU_OK, NFEV, NJEV, NLU, NSTEP, G, I_EVAL, SIDE = range(12)


class BdfState(NamedTuple):
    """The integrator's state: scalars in ``st`` (indexed by the constants above), the current
    y, the differences D (MAX_ORDER + 3, n), the Jacobian J, the LU factors and pivots, the
    Newton work arrays (y_predict, scale, psi, y_new, d, f, dy: rows of ``tmp``) and the
    samples ``ys`` at the output times."""

    st: np.ndarray
    y: np.ndarray
    D: np.ndarray
    J: np.ndarray
    LU: np.ndarray
    piv: np.ndarray
    tmp: np.ndarray
    ys: np.ndarray


def make_state(n: int, n_eval: int) -> BdfState:
    """Allocate a :class:`BdfState` for n equations and ``n_eval`` output samples."""
    z = np.zeros
    return BdfState(
        z(12), z(n), z((MAX_ORDER + 3, n)), z((n, n)), z((n, n)), z(n, np.int64), z((8, n)),
        z((n_eval, n)),
    )  # fmt: skip


@njit(cache=True)
def rms(x: np.ndarray, scale: np.ndarray) -> float:
    """RMS norm of x / scale (scipy's ``norm``)."""
    s = 0.0
    for i in range(x.shape[0]):
        r = x[i] / scale[i]
        s += r * r
    return math.sqrt(s / x.shape[0])


@njit(cache=True)
def compute_r(order: int, factor: float) -> np.ndarray:
    """The matrix that changes the differences array for a step ratio ``factor``."""
    m = np.zeros((order + 1, order + 1))
    m[0, :] = 1.0
    for i in range(1, order + 1):
        for j in range(1, order + 1):
            m[i, j] = (i - 1 - factor * j) / i
    for i in range(1, order + 1):
        for j in range(order + 1):
            m[i, j] *= m[i - 1, j]
    return m


@njit(cache=True)
def change_d(D: np.ndarray, order: int, factor: float) -> None:
    """D[:order + 1] = (R U)^T D[:order + 1], in place (scipy's ``change_D``; loops, not
    matmul: the products are at most 6 x 6 and numba's matmul is slow to compile)."""
    r, u = compute_r(order, factor), compute_r(order, 1.0)
    m = order + 1
    ru = np.zeros((m, m))
    for i in range(m):
        for j in range(m):
            for k in range(m):
                ru[i, j] += r[i, k] * u[k, j]
    new = np.zeros((m, D.shape[1]))
    for i in range(m):
        for j in range(m):
            c = ru[j, i]
            for k in range(D.shape[1]):
                new[i, k] += c * D[j, k]
    D[:m] = new


@njit(cache=True)
def dense(s: BdfState, tq: float, out: np.ndarray) -> None:
    """The BDF interpolant of the last step at time tq (scipy's ``BdfDenseOutput``)."""
    order = int(s.st[ORDER])
    h = s.st[H_ABS]
    t = s.st[T]
    out[:] = s.D[0]
    p = 1.0
    for i in range(order):
        p *= (tq - (t - h * i)) / (h * (1 + i))
        for k in range(out.shape[0]):
            out[k] += s.D[i + 1, k] * p


@njit(cache=True, inline="always")
def newton(
    model: Model, buf: Buffers, s: BdfState, t_new: float, c: float, tol: float
) -> tuple[bool, int, int]:
    """Simplified Newton iterations of one BDF step (scipy's ``solve_bdf_system``).

    Reads y_predict, psi and scale from ``s.tmp``, leaves y_new and d there. Returns
    (converged, iterations, status of the right-hand side).
    """
    y_pred, scale, psi, y = s.tmp[0], s.tmp[1], s.tmp[2], s.tmp[3]
    d, f, dy = s.tmp[4], s.tmp[5], s.tmp[6]
    n = y.shape[0]
    y[:] = y_pred
    d[:] = 0.0
    dy_norm_old = -1.0
    converged = False
    k = 0
    for k in range(NEWTON_MAXITER):
        st = rhs(model, buf, t_new, y, f)
        s.st[NFEV] += 1
        if st != OK:
            return False, k + 1, st
        for i in range(n):
            dy[i] = c * f[i] - psi[i] - d[i]
        lu_solve(s.LU, s.piv, dy)
        dy_norm = rms(dy, scale)
        has_rate = dy_norm_old >= 0.0
        rate = dy_norm / dy_norm_old if has_rate else 0.0
        if has_rate and (
            rate >= 1.0 or rate ** (NEWTON_MAXITER - k) / (1.0 - rate) * dy_norm > tol
        ):
            break
        for i in range(n):
            y[i] += dy[i]
            d[i] += dy[i]
        if dy_norm == 0.0 or (has_rate and rate / (1.0 - rate) * dy_norm < tol):
            converged = True
            break
        dy_norm_old = dy_norm
    return converged, k + 1, OK


@njit(cache=True)
def predict(s: BdfState, order: int, atol: float, rtol: float) -> None:
    """y_predict = sum D[:order + 1], its error scale and psi into ``s.tmp``."""
    y_pred, scale, psi = s.tmp[0], s.tmp[1], s.tmp[2]
    n = y_pred.shape[0]
    for k in range(n):
        acc = 0.0
        for i in range(order + 1):
            acc += s.D[i, k]
        y_pred[k] = acc
        scale[k] = atol + rtol * abs(acc)
        acc = 0.0
        for i in range(1, order + 1):
            acc += s.D[i, k] * GAMMA[i]
        psi[k] = acc / ALPHA[order]


@njit(cache=True, inline="always")
def solve_step(
    model: Model, buf: Buffers, s: BdfState, t_new: float, h: float, order: int, tol: float,
    current_jac: bool,
) -> tuple[bool, int, int, bool]:  # fmt: skip
    """Newton with LU reuse and a Jacobian refresh (the inner loop of ``_step_impl``); one
    refresh per step at most (``current_jac`` carries it over the step's retries)."""
    n = s.y.shape[0]
    c = h / ALPHA[order]
    while True:
        if s.st[LU_OK] == 0.0:
            for i in range(n):
                for j in range(n):
                    s.LU[i, j] = -c * s.J[i, j]
                s.LU[i, i] += 1.0
            lu_factor(s.LU, s.piv)
            s.st[NLU] += 1
            s.st[LU_OK] = 1.0
        converged, n_iter, st = newton(model, buf, s, t_new, c, tol)
        if st != OK or converged or current_jac:
            return converged, n_iter, st, current_jac
        st = jacobian(model, buf, t_new, s.tmp[0], s.J)
        s.st[NJEV] += 1
        if st != OK:
            return False, n_iter, st, current_jac
        s.st[LU_OK] = 0.0
        current_jac = True


@njit(cache=True)
def rescale(s: BdfState, order: int, h_abs: float, new_h_abs: float) -> float:
    """Change the step to new_h_abs: rescale D, restart the equal-step count."""
    change_d(s.D, order, new_h_abs / h_abs)
    s.st[N_EQUAL] = 0.0
    return new_h_abs


@njit(cache=True, inline="always")
def step(
    model: Model, buf: Buffers, s: BdfState, rtol: float, atol: float, max_step: float,
    t_bound: float, tol: float, t_fail: np.ndarray,
) -> int:  # fmt: skip
    """One accepted BDF step (scipy's ``BDF._step_impl``); returns a status code."""
    t = s.st[T]
    order = int(s.st[ORDER])
    min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
    h_abs = s.st[H_ABS]
    if h_abs > max_step:
        h_abs = rescale(s, order, h_abs, max_step)
    elif h_abs < min_step:
        h_abs = rescale(s, order, h_abs, min_step)
    current_jac = False
    while True:
        if h_abs < min_step:
            return TOO_SMALL
        t_new = t + h_abs
        if t_new - t_bound > 0.0:
            t_new = t_bound
            rescale(s, order, h_abs, abs(t_new - t))
            s.st[LU_OK] = 0.0
        h = t_new - t
        h_abs = abs(h)
        predict(s, order, atol, rtol)
        converged, n_iter, st, current_jac = solve_step(
            model, buf, s, t_new, h, order, tol, current_jac
        )
        if st != OK:
            t_fail[0] = t_new
            return st
        if not converged:
            h_abs = rescale(s, order, h_abs, 0.5 * h_abs)
            s.st[LU_OK] = 0.0
            continue
        safety = 0.9 * (2 * NEWTON_MAXITER + 1) / (2 * NEWTON_MAXITER + n_iter)
        y_new, d, scale = s.tmp[3], s.tmp[4], s.tmp[1]
        for k in range(scale.shape[0]):
            scale[k] = atol + rtol * abs(y_new[k])
        error_norm = ERROR_CONST[order] * rms(d, scale)
        if error_norm > 1.0:
            factor = max(MIN_FACTOR, safety * error_norm ** (-1.0 / (order + 1)))
            h_abs = rescale(s, order, h_abs, factor * h_abs)
        else:
            break
    accept(s, t_new, h_abs, order, error_norm, safety)
    return OK


@njit(cache=True)
def inv_root(x: float, k: int) -> float:
    """x ** (-1 / k), inf for x = 0 (numpy's value under errstate(divide="ignore"))."""
    return math.inf if x == 0.0 else x ** (-1.0 / k)


@njit(cache=True)
def accept(
    s: BdfState, t_new: float, h_abs: float, order: int, error_norm: float, safety: float
) -> None:
    """Take the step: update D and, after order + 1 equal steps, choose order and step."""
    D, d, scale = s.D, s.tmp[4], s.tmp[1]
    s.st[N_EQUAL] += 1
    s.st[T] = t_new
    s.y[:] = s.tmp[3]
    s.st[H_ABS] = h_abs
    D[order + 2] = d - D[order + 1]
    D[order + 1] = d
    for i in range(order, -1, -1):
        D[i] += D[i + 1]
    if s.st[N_EQUAL] < order + 1:
        return
    e_m = ERROR_CONST[order - 1] * rms(D[order], scale) if order > 1 else math.inf
    e_p = ERROR_CONST[order + 1] * rms(D[order + 2], scale) if order < MAX_ORDER else math.inf
    f_m, f_0, f_p = inv_root(e_m, order), inv_root(error_norm, order + 1), inv_root(e_p, order + 2)
    best, delta = f_m, -1
    if f_0 > best:
        best, delta = f_0, 0
    if f_p > best:
        best, delta = f_p, 1
    order += delta
    s.st[ORDER] = order
    factor = min(MAX_FACTOR, safety * best)
    s.st[H_ABS] = h_abs * factor
    change_d(D, order, factor)
    s.st[N_EQUAL] = 0.0
    s.st[LU_OK] = 0.0


@njit(cache=True, inline="always")
def initial_step(
    model: Model, buf: Buffers, s: BdfState, t0: float, t_bound: float, rtol: float,
    atol: float, max_step: float,
) -> tuple[float, int]:  # fmt: skip
    """scipy's ``select_initial_step`` (error order 1); f0 in s.tmp[5]. Returns (h, status)."""
    y0, f0, scale, y1, f1 = s.y, s.tmp[5], s.tmp[1], s.tmp[3], s.tmp[6]
    interval = abs(t_bound - t0)
    for k in range(y0.shape[0]):
        scale[k] = atol + abs(y0[k]) * rtol
    d0, d1 = rms(y0, scale), rms(f0, scale)
    h0 = 1e-6 if d0 < 1e-5 or d1 < 1e-5 else 0.01 * d0 / d1
    h0 = min(h0, interval)
    for k in range(y0.shape[0]):
        y1[k] = y0[k] + h0 * f0[k]
    st = rhs(model, buf, t0 + h0, y1, f1)
    s.st[NFEV] += 1
    if st != OK:
        buf.info[1] = t0 + h0
        return 0.0, st
    for k in range(y0.shape[0]):
        f1[k] -= f0[k]
    d2 = rms(f1, scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.5
    return min(100.0 * h0, h1, interval, max_step), OK


@njit(cache=True)
def start(
    model: Model, buf: Buffers, s: BdfState, y0: np.ndarray, t0: float, t_bound: float,
    rtol: float, atol: float, max_step: float, t_fail: np.ndarray,
) -> int:  # fmt: skip
    """Initialise the solver at (t0, y0) as ``BDF.__init__`` does; returns a status code."""
    s.st[:] = 0.0
    s.st[T] = t0
    s.y[:] = y0
    s.D[:, :] = 0.0
    t_fail[0] = t0
    st = rhs(model, buf, t0, s.y, s.tmp[5])
    s.st[NFEV] += 1
    if st != OK:
        return st
    h_abs, st = initial_step(model, buf, s, t0, t_bound, rtol, atol, max_step)
    if st != OK:
        t_fail[0] = buf.info[1]
        return st
    st = jacobian(model, buf, t0, s.y, s.J)
    s.st[NJEV] += 1
    if st != OK:
        return st
    s.st[H_ABS] = h_abs
    s.D[0] = s.y
    s.D[1] = s.tmp[5] * h_abs
    s.st[ORDER] = 1.0
    s.st[SIDE] = math.copysign(1.0, math.cos(y0[4]))
    s.st[G] = s.st[SIDE] * math.cos(y0[4])
    return OK


@njit(cache=True)
def locate_event(s: BdfState, t_old: float) -> float:
    """Root of side * cos(beta(t)) on the last step's interpolant (bracketed by bisection to
    the tolerance scipy gives ``brentq``: 4 eps absolute plus 4 eps relative)."""
    y, side = s.tmp[7], s.st[SIDE]
    lo, hi = t_old, s.st[T]
    for _ in range(200):
        if hi - lo <= 4.0 * EPS + 4.0 * EPS * abs(hi):
            break
        mid = 0.5 * (lo + hi)
        dense(s, mid, y)
        if side * math.cos(y[4]) >= 0.0:
            lo = mid
        else:
            hi = mid
    return hi


@njit(cache=True)
def advance(
    model: Model, buf: Buffers, s: BdfState, t_bound: float, rtol: float, atol: float,
    max_step: float, t_eval: np.ndarray, max_steps: int, t_fail: np.ndarray,
) -> int:  # fmt: skip
    """Run up to ``max_steps`` steps, sampling ``t_eval`` into ``s.ys`` (``solve_ivp``'s loop).

    Returns RUNNING (call again), FINISHED, EVENT (t_fail[0]: the event time) or an error
    status (t_fail[0]: the time of the failing evaluation, buf.info: its details).
    """
    tol = max(10.0 * EPS / rtol, min(0.03, rtol**0.5))
    n_eval = t_eval.shape[0]
    for _ in range(max_steps):
        t_old = s.st[T]
        if t_old == t_bound:
            return FINISHED
        t_fail[0] = t_old
        st = step(model, buf, s, rtol, atol, max_step, t_bound, tol, t_fail)
        if st != OK:
            return st
        s.st[NSTEP] += 1
        t = s.st[T]
        g_new = s.st[SIDE] * math.cos(s.y[4])
        if s.st[G] >= 0.0 and g_new <= 0.0:
            t_fail[0] = locate_event(s, t_old)
            return EVENT
        s.st[G] = g_new
        i = int(s.st[I_EVAL])
        while i < n_eval and t_eval[i] <= t:
            dense(s, t_eval[i], s.ys[i])
            i += 1
        s.st[I_EVAL] = i
        if t - t_bound >= 0.0:
            return FINISHED
    return RUNNING
