"""The reference's ground contacts: the ground law (SPEC 4d) on the modal kinematics.

The law (:mod:`.law`) works on contact samples; this module makes them from the kinematics of
the backbone at the ground's slice xi (midpoints, ``GroundParams.slice_xi``) and maps the result
back to generalised forces:

- two contacts per slice, the tube axes o = x +- r x_s (the slice frame's points at sigma = 0
  and pi, the actuators of SPEC 2), o' = v + omega x (+- r x_s), the tangent t = z_s and
  ds = weight L_j with L_j the module's current length (half of k_g and c_g per metre on each
  tube: the law's);
- generalised force sum_c Jp_c^T (N e_z + F)_c, Jp = Jv + Jw x (p - x) the Jacobian of the
  material point at the contact point p;
- its derivatives for the implicit solver's Newton matrix (the friction is stiff: its slip rate
  mu N / (v_s m) is ~1000/s):

      d/dQ  = sum_c Jp^T dF/dp_z (Jp e_z)^T + (ds term),   d/dQ' = sum_c Jp^T dF/dv Jp,

  the ds term being the change of the slices' length with the module's extensions (N is linear
  in ds); as for the water laws, the change of the Jacobians with Q and the turn of the law's
  directions with t are left out: only the cost of a step depends on this matrix.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..conventions import cross
from ..kinematics import SliceState, slice_lengths, split_global_xi
from ..params import GroundParams, SnakeParams
from .law import GroundForces, ground_derivatives, ground_forces

TUBE_SIDES = (1.0, -1.0)  # actuator 1 at +x (sigma = 0), actuator 2 at -x (sigma = pi)


@dataclass
class ContactState:
    """The contacts at one state (K = 2 S, slice-major: tube +r then -r of each slice).

    Attributes:
        axis: (K, 3) tube axis points o [m]; axis_velocity: (K, 3) their velocities.
        tangent: (K, 3), omega: (K, 3), length: (K,) ds of their slices.
        forces: the law's result (contact point, normal force, friction, depth).
        jp: (K, N, 3) Jacobian of the contact points (material points of the tubes), dof-major.
    """

    axis: np.ndarray
    axis_velocity: np.ndarray
    tangent: np.ndarray
    omega: np.ndarray
    length: np.ndarray
    forces: GroundForces
    jp: np.ndarray


class GroundContacts:
    """The ground's contacts on one robot (S = n ``slices_per_module`` slices, two tubes each).

    Args:
        params: the robot (r, the tubes' distance from the neutral axis); ground: the ground.
    """

    def __init__(self, params: SnakeParams, ground: GroundParams) -> None:
        self.params = params
        self.ground = ground
        self.xi, self.weight = ground.slice_xi(params.n_modules)
        self.module, _ = split_global_xi(self.xi, params.n_modules)
        self.n_slices = self.xi.size
        self.ndof = params.n_dof

    def lengths(self, q_all: np.ndarray) -> np.ndarray:
        """ds (S,) [m]: each slice's share of its module's current length."""
        return slice_lengths(self.params, self.weight, self.module, q_all)

    def state(self, slices: SliceState, q_all: np.ndarray) -> ContactState:
        """Samples and forces at the slices' kinematics (``slices`` at :attr:`xi`)."""
        r = self.params.radius
        side = np.array(TUBE_SIDES)
        off = (side[None, :, None] * r) * slices.R[:, None, :, 0]  # (S, 2, 3): +- r x_s
        o = (slices.x[:, None, :] + off).reshape(-1, 3)
        if slices.v is None or slices.w is None:
            v_o = np.zeros_like(o)
            omega = np.zeros_like(o)
        else:
            v_o = (slices.v[:, None, :] + cross(slices.w[:, None, :], off)).reshape(-1, 3)
            omega = np.repeat(slices.w, 2, axis=0)
        t = np.repeat(slices.R[:, :, 2], 2, axis=0)
        ds = np.repeat(self.lengths(q_all), 2)
        forces = ground_forces(o, v_o, t, omega, ds, self.ground)
        arm = forces.point - np.repeat(slices.x, 2, axis=0)  # p - x of each contact
        jp = np.repeat(slices.Jv, 2, axis=0) + cross(
            np.repeat(slices.Jw, 2, axis=0), arm[:, None, :]
        )
        return ContactState(o, v_o, t, omega, ds, forces, jp)

    def generalised(self, cs: ContactState) -> np.ndarray:
        """sum_c Jp_c^T (N e_z + F)_c (N,) [N, N m]."""
        return np.einsum("ckd,cd->k", cs.jp, cs.forces.force)

    def stiffness_damping(self, cs: ContactState) -> tuple[np.ndarray, np.ndarray]:
        """d(generalised force)/dQ and d/dQ' (N, N each), the Newton-matrix terms above."""
        n = self.ndof
        kq, cv = np.zeros((n, n)), np.zeros((n, n))
        on = cs.forces.touching
        if not np.any(on):
            return kq, cv
        der = ground_derivatives(
            cs.axis[on], cs.axis_velocity[on], cs.tangent[on], cs.omega[on], cs.length[on],
            self.ground,
        )  # fmt: skip
        jp = cs.jp[on]
        kq = np.einsum("ckd,cd,cl->kl", jp, der.dF_dpz, jp[:, :, 2])
        cv = np.einsum("ckd,cde,cle->kl", jp, der.dF_dv, jp)
        # ds = weight (L0 + (l1 + l2) / 2): d(gen_c)/d l_jk = gen_c / (2 L_j) on its module.
        gen = np.einsum("ckd,cd->ck", jp, cs.forces.force[on])
        mod = np.repeat(self.module, 2)[on]
        half_per_length = 0.5 * np.repeat(self.weight, 2)[on] / cs.length[on]
        per_module = np.zeros((self.params.n_modules, n))
        np.add.at(per_module, mod, gen * half_per_length[:, None])
        kq[:, 6::2] += per_module.T
        kq[:, 7::2] += per_module.T
        return kq, cv
