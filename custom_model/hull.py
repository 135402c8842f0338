"""The reference's hull slices: the "volume" law (SPEC 4b) on the modal kinematics.

The law (:mod:`custom_model.water.volume`) works on slice samples; this module makes them from
the kinematics of the backbone at the law's slice xi (midpoints, ``VolumeLaw.slice_xi``) and
maps the result back to generalised forces:

- hull centre c = x + e y_s (the slice frame's Rz(pi/2) Tx(e): the skin point at sigma = pi/2
  and radius e, y_s the slice's y axis), its velocity v_c = v + omega x (e y_s), the tangent
  t = z_s (the slice's neutral axis) and ds = weight L_j with L_j the module's current length;
- generalised force sum_s Jc_s^T F_s + Jw_s^T M_s, with Jc = Jv + Jw x (e y_s) the Jacobian of
  the hull centre (the force acts at c, the moment is a pure moment);
- its derivatives for the implicit solver's Newton matrix:

      d/dQ  = sum_s Jc^T (dF/dc Jc + dF/dt T) + Jw^T (dM/dc Jc + dM/dt T) + (ds term),
      d/dQ' = sum_s Jc^T dF/dv Jc + Jw^T dM/domega Jw,

  with T_k = Jw_k x t the turn of the tangent, and the ds term the change of the slice length
  with the module's extensions (F and M are linear in ds). As for the points law, the change of
  the velocity Jacobians with Q (a velocity-product term) is left out: small at swimming speeds,
  and only the cost of a step, never its accuracy, depends on this matrix.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .conventions import cross
from .kinematics import SliceState, slice_lengths, split_global_xi
from .params import SnakeParams
from .water.base import WetSamples
from .water.volume import VolumeForces, VolumeLaw


@dataclass
class HullState:
    """The hull slices at one state: samples, the law's result and the centre Jacobian.

    Attributes:
        samples: what the law read (x = hull centres [m], v, tangent, omega, length = ds [m]).
        forces: the law's result (force at c [N], moment [N m], area [m^2], depth [m]).
        offsets: (S, 3) hull centre minus backbone point, e y_s [m].
        jc: (S, N, 3) Jacobian of the hull centres, dof-major.
    """

    samples: WetSamples
    forces: VolumeForces
    offsets: np.ndarray
    jc: np.ndarray


class HullSlices:
    """The volume law's slices on one robot (S = n ``slices_per_module`` midpoints).

    Args:
        params: the robot; law: the volume law (its water and gravity).
    """

    def __init__(self, params: SnakeParams, law: VolumeLaw) -> None:
        self.law = law
        self.params = params
        self.xi, self.weight = law.slice_xi(params.n_modules)
        self.module, _ = split_global_xi(self.xi, params.n_modules)
        self.n_slices = self.xi.size
        self.ndof = params.n_dof

    def lengths(self, q_all: np.ndarray) -> np.ndarray:
        """ds (S,) [m]: each slice's share of its module's current length."""
        return slice_lengths(self.params, self.weight, self.module, q_all)

    def state(self, slices: SliceState, q_all: np.ndarray) -> HullState:
        """Samples and forces at the slices' kinematics (``slices`` at :attr:`xi`)."""
        off = self.law.hull_offset * slices.R[:, :, 1]
        c = slices.x + off
        if slices.v is None or slices.w is None:
            v = np.zeros_like(c)
            omega = np.zeros_like(c)
        else:
            v = slices.v + cross(slices.w, off)
            omega = slices.w
        samples = WetSamples(c, v, slices.R[:, :, 2].copy(), omega, self.lengths(q_all))
        jc = slices.Jv + cross(slices.Jw, off[:, None, :])
        return HullState(samples, self.law.slice_forces(samples), off, jc)

    def generalised(self, slices: SliceState, hs: HullState) -> np.ndarray:
        """sum_s Jc_s^T F_s + Jw_s^T M_s (N,) [N, N m]."""
        f, m = hs.forces.force, hs.forces.moment
        return np.einsum("skc,sc->k", hs.jc, f) + np.einsum("skc,sc->k", slices.Jw, m)

    def stiffness_damping(self, slices: SliceState, hs: HullState) -> tuple[np.ndarray, np.ndarray]:
        """d(generalised force)/dQ and d/dQ' (N, N each), the Newton-matrix terms above."""
        wet = hs.forces.submerged
        n = self.ndof
        kq, cv = np.zeros((n, n)), np.zeros((n, n))
        if not np.any(wet):
            return kq, cv
        s = hs.samples
        sub = WetSamples(s.x[wet], s.v[wet], s.tangent[wet], s.omega[wet], s.length[wet])
        der = self.law.slice_derivatives(sub)
        jc, jw = hs.jc[wet], slices.Jw[wet]
        turn = cross(jw, sub.tangent[:, None, :])  # (S, N, 3) d t / d Q_k
        # Jacobians are dof-major, (S, N, 3): each slice's J^T.
        kq = _sandwich(jc, der.dF_dc, jc) + _sandwich(jc, der.dF_dt, turn)
        kq += _sandwich(jw, der.dM_dc, jc) + _sandwich(jw, der.dM_dt, turn)
        cv = _sandwich(jc, der.dF_dv, jc) + _sandwich(jw, der.dM_domega, jw)
        # ds = weight (L0 + (l1 + l2) / 2): d(gen_s)/d l_jk = gen_s / (2 L_j) on its module.
        f, m = hs.forces.force[wet], hs.forces.moment[wet]
        gen = np.einsum("skc,sc->sk", jc, f) + np.einsum("skc,sc->sk", jw, m)
        mod = self.module[wet]
        half_per_length = 0.5 * self.weight[wet] / sub.length
        per_module = np.zeros((self.params.n_modules, n))
        np.add.at(per_module, mod, gen * half_per_length[:, None])
        kq[:, 6::2] += per_module.T
        kq[:, 7::2] += per_module.T
        return kq, cv


def _sandwich(left: np.ndarray, mid: np.ndarray, right: np.ndarray) -> np.ndarray:
    """sum_s left_s mid_s right_s^T for left, right (S, N, 3) and mid (S, 3, 3): (N, N)."""
    s, n, _ = left.shape
    a = left @ mid  # (S, N, 3)
    return a.transpose(1, 0, 2).reshape(n, 3 * s) @ right.transpose(0, 2, 1).reshape(3 * s, n)
