"""The "native" approximation of the volume law (SPEC 4b): MuJoCo's own actuators and fluid model.

For batched or GPU rollouts (no Python in the step) the volume law is replaced, per link body,
by MuJoCo machinery whose coefficients all come from :func:`volume_native_coefficients`:

- **support**: two support sites beside the body's segment centre, each pushed up by a
  clamped spring-damper actuator measured from the surface (as the points' native
  support, ``softsnake_mj.model.native``), linearised about the floating depth d0
  (rho A(d0) L = n m): a linear spring of the waterplane stiffness K = rho g w(d0) l per
  body (l its share of the rest length) whose force is the buoyancy F = rho g A(d0) l at d0,
  and the heave damping C = c_v w l, half of each on a site at +-y_s. Two sites have the
  four linear terms of the law's float: the pair's roll damping C y_s^2 is the law's
  c_r (A / pi R^2) l for y_s^2 = c_r (A / pi R^2) / (c_v w), and its roll stiffness
  K y_s^2 + F z_s (z_s the sites' height above the neutral axis: the forces' pendulum term)
  is the buoyancy's F e for sites delta = K y_s^2 / F below the hull centre; the bias
  offset of each actuator makes its force F / 2 at d0 wherever the site sits (the spring
  then reaches zero where the linearised buoyancy does, A / w - d0 above the surface);
- **drag**: MuJoCo's inertia-box fluid model, whose quadratic drag is per body axis,
  -1/2 rho b_j b_k |v_i| v_i (b the body's equivalent inertia box): the law's structure
  (-1/2 rho C ds |v.e| (v.e) e along t, b, u) for a level body. Each link carries one welded
  child body at its segment's hull centre whose inertia encodes the box (b_z = l along the
  link, b_y = C_n h across, b_x = C_t P l / C_n h), so that its lateral and axial areas are
  the law's C_n h l and C_t P l (draft and wetted perimeter at d0); its mass
  (``FLUID_MASS_FRACTION`` of the link's) is taken from its link, whose inertial is
  corrected so that the two together have the link's mass, centre of mass and inertia.
  With b_z = l the box's yaw drag torque rho b_y (b_x^4 + b_z^4) / 64 is, to O(b^4 / l^4),
  the law's drag on a turning segment, 1/2 rho C_n h l^4 / 32. The heave drag is the box's
  b_x l, a few per cent of the law's C_n w' l: a box has three areas and two of them fix its
  sides, and a second box per link (it gave the law's heave area) cost a quarter of the step
  and changed the gaits' speed by 0.1 % (docs/volume.md). The link bodies themselves get an
  ellipsoid-model geom with zero coefficients, which switches their own inertia-box drag
  off. No added mass (stripped by ``prepare``).

What this cannot do (measured in docs/volume.md, "MuJoCo"): the fluid acts in the air too
(with the small heave drag a drop lands on time, then bounces once), the coefficients are
frozen at the float of the unstretched body, the drag is sampled once per link (the law: four
slices) and uses the link's axes (the law: the horizontal lateral b and u = b x t), the
quadratic heave drag is a few per cent of the law's, a box's roll drag is quadratic (the law
has none), and the buoyancy is linear in depth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from custom_model.params import SnakeParams, WaterParams
from custom_model.water import make_water_law
from custom_model.water.volume import hull_section

DRAG_CLASS_RADIUS = 1e-3  # m: the "drag" default class's size (the links' inert geoms)
# The drag boxes' bodies need a mass (MuJoCo infers the box from mass and inertia); it is
# taken from their links (the float is unchanged): this fraction of each link's. Large
# enough that the link's corrected centre of mass (m e / (m_link - m) off its axis) stays
# above the offset MuJoCo's compiler rounds to zero (its "sameframe" test dropped the shift
# of a 1e-6 kg box) and the box sides above MuJoCo's floor sqrt(6 mjMINVAL / m).
FLUID_MASS_FRACTION = 0.01
# The narrowest box side.
THIN_BOX = 1e-4  # m


@dataclass(frozen=True)
class VolumeNativeCoefficients:
    """Per-body MuJoCo parameters of the native volume water (SI units).

    Attributes:
        drag_sphere_radius: size of the "drag" default class [m] (the links' inert geoms).
        float_depth: d0, the hull-centre depth of the unstretched float [m].
        contact_height: height z_s of the two support sites above the neutral axis [m].
        lateral_offset: y_s of the sites [m].
        stiffness, damping, buoyancy_offset: per unit body length, shared equally by the two
            sites: K / l [N/m^2], C / l [N s/m^2], and the springs' force at the surface
            (depth 0 of a site), rho g (A - w (d0 + delta)) [N/m].
        drag_lateral, drag_axial: C_n h, C_t P at d0 [m]: the lateral and axial drag areas
            per unit length (the law's gain over 1/2 rho ds; the box's heave area follows
            from them, ``drag_box``).
        support_stiffness, support_damping: the support spread over the keel points (P of
            them), for the step's stability estimate (``derive_timestep``) [N/m, N s/m].
    """

    drag_sphere_radius: float
    float_depth: float
    contact_height: float
    lateral_offset: float
    stiffness: float
    damping: float
    buoyancy_offset: float
    drag_lateral: float
    drag_axial: float
    support_stiffness: float
    support_damping: float

    def drag_box(self, length: float) -> np.ndarray:
        """The drag box (b_x lateral, b_y up, b_z along) [m] of a link of ``length`` [m]: its
        areas b_y b_z and b_x b_y are the law's C_n h l and C_t P l (draft and wetted
        perimeter at d0), b_z = l; its heave area b_x b_z = C_t P l^2 / (C_n h) is what is left
        of the law's C_n w' l (each side at least THIN_BOX: a drag switched off leaves
        eps-sized areas)."""
        b_y = max(self.drag_lateral, THIN_BOX)
        b_x = max(self.drag_axial * length / b_y, THIN_BOX)
        return np.array([b_x, b_y, length])


def float_depth(params: SnakeParams, water: WaterParams, length: float) -> float:
    """d0 [m] solving rho A(d) length = n m (SPEC 4b): bisection on the closed-form A(d),
    increasing in d (no scipy.optimize at import time of the MuJoCo backend)."""
    target = params.total_mass / (water.density * length)
    lo, hi = -water.hull_radius, water.hull_radius
    for _ in range(80):  # 2R / 2^80: far below round-off
        mid = 0.5 * (lo + hi)
        if hull_section(np.array([mid]), water.hull_radius).area[0] < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def volume_native_coefficients(params: SnakeParams, water: WaterParams) -> VolumeNativeCoefficients:
    """Every coefficient of the native volume water, from the law at the unstretched float
    (the derivation is the module docstring; figures in docs/volume.md, "MuJoCo")."""
    law = make_water_law(water, gravity=params.gravity, samples=("hull",))
    body_length = params.n_modules * params.rest_length
    d0 = float_depth(params, water, body_length)
    sec = hull_section(np.array([d0]), law.hull_radius)
    area, width = float(sec.area[0]), float(sec.width[0])
    rho_g = law.density * law.gravity
    heave = law.heave_damping * width
    fraction = area / (math.pi * law.hull_radius**2)
    roll = law.roll_damping * fraction  # per length, at d0
    if heave > 0.0:
        y_s2 = roll / heave  # the pair's roll damping heave y_s^2
    elif roll == 0.0:
        y_s2 = 0.0  # no damping: the two sites meet at the hull centre
    else:
        raise ValueError(
            "the native volume water needs WaterParams.heave_damping > 0 to carry "
            f"roll_damping = {water.roll_damping} (its two vertical dampers give both); "
            "got heave_damping = 0"
        )
    delta = width * y_s2 / area  # sites below the hull centre: K y_s^2 = F delta
    n_keel = 2 * water.n_rings(params.n_modules)
    return VolumeNativeCoefficients(
        drag_sphere_radius=DRAG_CLASS_RADIUS,
        float_depth=d0,
        contact_height=law.hull_offset - delta,
        lateral_offset=math.sqrt(y_s2),
        stiffness=rho_g * width,
        damping=heave,
        buoyancy_offset=rho_g * (area - width * (d0 + delta)),
        drag_lateral=law.normal_drag_coefficient * float(sec.draft[0]),
        drag_axial=law.tangential_drag_coefficient * float(sec.perimeter[0]),
        support_stiffness=rho_g * width * body_length / n_keel,
        support_damping=heave * body_length / n_keel,
    )
