"""The slice laws on the chain: the volume law's hull slices (SPEC 4b) and the ground's tube
contacts (SPEC 4d), sampled as :mod:`.chain` samples them and mapped back through its
transpose. The laws are ``custom_model.compiled.volume_law``'s and ``.ground_law``'s.

- hull slice: centre c = p + e y (e = ``hull_offset``, the section's top), tangent t,
  ds = weight L_j; the force acts at c, the moment (roll damping) is a pure moment;
- tube contacts: axes o = p +- r x (the actuators, sigma = 0 and pi), the tube's section
  turning with the slice; the normal force and the friction act at the contact point.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from custom_model.compiled.ground_law import GroundCoeffs, contact_law
from custom_model.compiled.volume_law import LawCoeffs, slice_law

from .access import at as _at
from .access import ident as _id
from .chain import SCAL as SAMPLE_SCAL
from .chain import P, W, X, Y, Z, apply_sample, chain_sample, point_velocity
from .tables import (
    C_MODULE_MASS,
    C_RADIUS,
    O_CHAIN,
    O_CONTACT_FRAC,
    O_CONTACT_K,
    O_CONTACT_MODULE,
    O_CONTACT_WEIGHT,
    O_GROUND,
    O_INV_MASS,
    O_ROLL_RATE,
    O_SLICE_FRAC,
    O_SLICE_K,
    O_SLICE_MODULE,
    O_SLICE_WEIGHT,
    O_VOLUME,
    S_NB,
    S_NCONTACT_SLICE,
    S_NMODULE,
    S_NSLICE,
    V_LAW,
    V_LIN,
    V_OFFSET,
    V_QUAD,
)  # fmt: skip

OK = 0
# Rows of the hull slices' results (7, S, 3): c, v, t, omega, force, moment, (ds, 0, area).
C, V, T, OMEGA, FORCE, MOMENT, SCAL = range(7)
N_SLICE_ROWS = 7
# Rows of the contacts' results (6, K, 3), K = 2 S: contact point, friction, axis point o, its
# velocity, (normal, ds, 0).
CP, CF, CO, CV, CS = range(5)
N_CONTACT_ROWS = 5


@njit(cache=True, error_model="numpy")
def _volume_law(tab: np.ndarray) -> LawCoeffs:
    o = int(tab[O_VOLUME]) + V_LAW
    return LawCoeffs(tab[o], tab[o + 1], tab[o + 2], tab[o + 3], tab[o + 4], tab[o + 5],
                     tab[o + 6], tab[o + 7])  # fmt: skip


@njit(cache=True, error_model="numpy")
def _ground_law(tab: np.ndarray) -> GroundCoeffs:
    o = int(tab[O_GROUND])
    return GroundCoeffs(tab[o], tab[o + 1], tab[o + 2], tab[o + 3], tab[o + 4], tab[o + 5],
                        tab[o + 6], tab[o + 7], tab[o + 8])  # fmt: skip


@njit(cache=True, error_model="numpy")
def hull_slices(
    tab: np.ndarray, lengths: np.ndarray, qpos: np.ndarray, qvel: np.ndarray, xpos: np.ndarray,
    xmat: np.ndarray, xanchor: np.ndarray, cvel: np.ndarray, com: np.ndarray, sl: np.ndarray,
    smp: np.ndarray, info: np.ndarray,
) -> int:  # fmt: skip
    """Every hull slice's sample and the volume law's force, moment and area into ``sl``
    (N_SLICE_ROWS, S, 3), its chain sample into smp (S, SAMPLE_ROWS, 3) (``lengths``: the
    modules', ``chain.module_lengths``); returns OK, or the law's VERTICAL status
    (info[0:2] = |t x z|, slice) for a vertical slice."""
    law = _volume_law(tab)
    e = tab[int(tab[O_VOLUME]) + V_OFFSET]
    r = np.empty(3)
    for s in range(int(tab[S_NSLICE])):
        j = _id(tab, O_SLICE_MODULE, s)
        chain_sample(tab, _id(tab, O_SLICE_K, s), _at(tab, O_SLICE_FRAC, s), qpos, qvel, xpos,
                     xmat, xanchor, cvel, com, smp[s])  # fmt: skip
        a = smp[s]
        for q in range(3):
            r[q] = e * a[Y, q]
            sl[C, s, q] = a[P, q] + r[q]
            sl[T, s, q] = a[Z, q]
            sl[OMEGA, s, q] = a[W, q]
        point_velocity(a, r, sl[V, s])
        ds = _at(tab, O_SLICE_WEIGHT, s) * lengths[j]
        sl[SCAL, s, 0], sl[SCAL, s, 1] = ds, 0.0
        area = slice_law(law, sl[C], sl[V], sl[T], sl[OMEGA], ds, sl[FORCE], sl[MOMENT], s)
        if area < 0.0:
            info[0], info[1] = -1.0 - area, s
            return 6  # custom_model.compiled.volume_law.VERTICAL
        sl[SCAL, s, 2] = area
    return OK


@njit(cache=True, error_model="numpy")
def hull_wrenches(tab: np.ndarray, sl: np.ndarray, smp: np.ndarray, body: np.ndarray,
                  slide: np.ndarray) -> float:  # fmt: skip
    """The slices' forces and moments through the chain map's transpose into body and slide
    (``chain.apply_sample``); returns a bound [1/s] on the largest explicit damping rate of a
    link: the drag gain of a wet slice, dF/dv <= 2 k_max |v| + c_v 2R ds (k_max = 1/2 rho ds
    max(C_n 2R, C_t 2 pi R)) at the largest slice speed and length, times the slices a link
    carries (force-weighted) over its mass, and likewise the roll damping c_r ds / I_roll."""
    vo = int(tab[O_VOLUME])
    nb = int(tab[S_NB])
    carried = np.zeros(nb)
    wet = False
    vmax2 = 0.0
    ds_max = 0.0
    for s in range(int(tab[S_NSLICE])):
        a = smp[s]
        apply_sample(a, sl[C, s], sl[FORCE, s], sl[MOMENT, s], body, slide)
        near, k = a[SAMPLE_SCAL, 0], int(a[SAMPLE_SCAL, 2])
        carried[k] += near
        carried[k + 1] += 1.0 - near
        wet = wet or sl[SCAL, s, 2] > 0.0
        v0, v1, v2 = sl[V, s, 0], sl[V, s, 1], sl[V, s, 2]
        vmax2 = max(vmax2, v0 * v0 + v1 * v1 + v2 * v2)
        ds_max = max(ds_max, sl[SCAL, s, 0])
    if not wet:
        return 0.0
    lin_gain = (2.0 * tab[vo + V_QUAD] * math.sqrt(vmax2) + tab[vo + V_LIN]) * ds_max
    rate = 0.0
    for b in range(nb):
        rate = max(
            rate,
            lin_gain * carried[b] * _at(tab, O_INV_MASS, b),
            ds_max * carried[b] * _at(tab, O_ROLL_RATE, b),
        )
    return rate


@njit(cache=True, error_model="numpy")
def contacts(
    tab: np.ndarray, lengths: np.ndarray, qpos: np.ndarray, qvel: np.ndarray, xpos: np.ndarray,
    xmat: np.ndarray, xanchor: np.ndarray, cvel: np.ndarray, com: np.ndarray, ct: np.ndarray,
    smp: np.ndarray, info: np.ndarray,
) -> int:  # fmt: skip
    """Every tube contact's sample and the ground law's forces into ``ct`` (N_CONTACT_ROWS,
    K, 3), the slices' chain samples into smp (S, SAMPLE_ROWS, 3); returns OK, or 7 (the ground
    law's GROUND_VERTICAL: info[0:2] = |t_h|, slice) for a vertical slice."""
    law = _ground_law(tab)
    rad = tab[int(tab[O_CHAIN]) + C_RADIUS]
    r = np.empty(3)
    e = np.empty((5, 3))
    for s in range(int(tab[S_NCONTACT_SLICE])):
        j = _id(tab, O_CONTACT_MODULE, s)
        chain_sample(tab, _id(tab, O_CONTACT_K, s), _at(tab, O_CONTACT_FRAC, s), qpos, qvel,
                     xpos, xmat, xanchor, cvel, com, smp[s])  # fmt: skip
        a = smp[s]
        ds = _at(tab, O_CONTACT_WEIGHT, s) * lengths[j]
        for side in range(2):
            c = 2 * s + side
            sign = 1.0 if side == 0 else -1.0
            for q in range(3):
                r[q] = sign * rad * a[X, q]
                ct[CO, c, q] = a[P, q] + r[q]
            point_velocity(a, r, ct[CV, c])
            n = contact_law(law, ct[CO, c], ct[CV, c], a[Z], a[W], ds, e, ct[CF, c])
            if n < 0.0:
                info[0], info[1] = -1.0 - n, s
                return 7  # custom_model.compiled.ground_law.GROUND_VERTICAL
            for q in range(3):
                ct[CP, c, q] = e[3, q]
            ct[CS, c, 0], ct[CS, c, 1], ct[CS, c, 2] = n, ds, 0.0
    return OK


@njit(cache=True, error_model="numpy")
def contact_wrenches(tab: np.ndarray, ct: np.ndarray, smp: np.ndarray, body: np.ndarray,
                     slide: np.ndarray) -> float:  # fmt: skip
    """The contacts' normal forces and friction through the chain map's transpose into body
    and slide; returns the explicit rate [1/s] of the contacts' velocity dependence on the bodies
    they carry: per module, sum over its contacts of mu_max N / D + (c_g / 2) s ds
    (D = sqrt(|v_h|^2 + v_s^2): the friction's slip rate, mu g / v_s while the body sticks),
    over the module's mass."""
    law = _ground_law(tab)
    mu = max(law.mu_forward, law.mu_backward, law.mu_lateral)
    mass = tab[int(tab[O_CHAIN]) + C_MODULE_MASS]
    per_module = np.zeros(int(tab[S_NMODULE]))
    f = np.empty(3)
    zero = np.zeros(3)
    for s in range(int(tab[S_NCONTACT_SLICE])):
        j = _id(tab, O_CONTACT_MODULE, s)
        for side in range(2):
            c = 2 * s + side
            normal = ct[CS, c, 0]
            if normal <= 0.0:
                continue
            f[0], f[1], f[2] = ct[CF, c, 0], ct[CF, c, 1], ct[CF, c, 2] + normal
            apply_sample(smp[s], ct[CP, c], f, zero, body, slide)
            vx, vy = ct[CV, c, 0], ct[CV, c, 1]
            slip = math.sqrt(vx * vx + vy * vy + law.slip_speed * law.slip_speed)
            depth = max(law.ground_z - ct[CP, c, 2], 0.0)
            fade = depth / (depth + law.damping_depth)
            per_module[j] += mu * normal / slip + 0.5 * law.damping * fade * ct[CS, c, 1]
    return per_module.max() / mass if per_module.size else 0.0
