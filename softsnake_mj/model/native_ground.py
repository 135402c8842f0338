"""The native ground: MuJoCo's own soft contacts of the actuator tubes with the ground plane.

Geometry. Each link carries one capsule of the tubes' radius a across its two tubes, from the
+r tube axis to the -r one, at its node (the end links': the middle of their half step). A
capsule on the plane makes two contacts, the lowest points of its end spheres, one under each
tube axis, and MuJoCo aligns their frames with the capsule: the first tangent is its level
axis, across the body, the second along the body. Each contact stands for its link's share of
its tube (2 h, h on the end links, at half the free extension).

Contacts. The capsules collide with nothing on their own (contype 0): one explicit contact pair
per capsule with the ground plane carries everything per direction that MuJoCo can express,
condim 3 on an elliptic cone with the friction (mu_lateral, mu_axial) across and along.

Calibration (derivation in ``docs/native-ground.md``). MuJoCo's soft contact force on a
constraint row is f = (a_ref - a_1) / R with a_ref = -B v - K d r, R = (1 - d) A / d (A: the
model's approximate inverse inertia of the contact, ``body_invweight0`` of the link, a model
constant; d: the impedance, constant here) and a_1 the row's acceleration: a spring K d / R and
a damper B / R on the contact plus an added mass 1 / R. The robot's capsules carry the law's
targets linearised at rest (:func:`contact_targets`, their user data); the scene's pairs, made
on the compiled robot, set the direct (negative) solref so that

    K d / R = (k_g / 2) l,   B / R = (c_g / 2) l s(delta_rest)     (l: the contact's tube)

with d = IMPEDANCE small, so the normal rows' added mass is 0.38 % of the body's. The friction rows
have R_t = R / impratio (MuJoCo makes R_t mu^2 equal on both tangents) and a damping B_t
(``solreffriction``): inside the cone a viscous slip B_t / R_t, the law's slope
mu N_rest / v_s across the tube (the larger coefficient), with an added mass
1 / R_t = TANGENT_ADDED_MASS / A that holds the body's roll and slip within the chain's step;
on the cone, Coulomb friction.

What MuJoCo cannot express: its friction is symmetric in each tangent direction, so the law's
mu_forward != mu_backward (head first against tail first) becomes their mean along the body
(an extension wave cannot ratchet on it); on an anisotropic elliptic cone it slides by maximum
dissipation, F = -N M^2 v / |M v| (M = diag(mu)), where the law takes F = -N M v / |v|, so an
oblique slip meets a more lateral friction; the slopes inside the cone go as mu^2, the law's
as mu; the damping cannot fade in over the first delta_s of penetration.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import mujoco
import numpy as np

from custom_model.params import GroundParams, SnakeParams

from .geometry import ChainGeometry, mid_extension
from .xmlfmt import num, to_text, vec

SIDES = ("l", "r")  # +r (actuator 1, sigma = 0) and -r: a capsule's first and second end
GROUND_GEOM = "ground"  # the plane's name (softsnake_mj.model.scene)
# The impedance d of every native contact: the normal row's added mass 1 / R is d / (1 - d) of
# the model's approximate inertia 1 / A, 0.38 % of the body's mass over all contacts (the
# measured bounce in docs/native-ground.md); MuJoCo's lower bound is 1e-4.
IMPEDANCE = 1e-3
# The friction rows' added mass 1 / R_t across the tube, in units of 1 / A (along: times
# (mu_axial / mu_lateral)^2). The friction's slopes and the normal spring are explicit in
# MuJoCo's step; this mass, which the solver holds implicitly, keeps the body's roll on its
# tubes (its contact points a below the tube axes) and the slip within the chain's own step
# (docs/native-ground.md, "Step").
TANGENT_ADDED_MASS = 1.0
# Capsules per link, s: one at the node, where the tangent-polygon chain lies on the module
# arcs (the end links': the middle of their half step). Two per link, at the law's density of
# 20 slices per module, sit off the arcs, cost 1.6 times the step and crawl no closer to the
# reference (docs/native-ground.md, "Geometry"); a finer native ground takes more links.
CAPSULES_PER_LINK = 1


def capsule_names(nb: int, s: int) -> list[str]:
    """The capsules' geom names, link by link, tail to head: tube{k}_{i}."""
    return [f"tube{k}_{i}" for k in range(nb) for i in range(s)]


def contact_nodes(geo: ChainGeometry) -> np.ndarray:
    """Where each of the K = 2 s nb contacts sits along the chain, in node units (K,): link k's
    node is k, its capsules' offsets over the node spacing 2 h added; in the Trajectory's order
    (capsule by capsule, tail to head, the +r tube then the -r one). The module of a contact
    is floor(node / links per module), clipped to the modules (a contact on a node between
    two modules is the head-side module's)."""
    offsets = capsule_offsets(geo, CAPSULES_PER_LINK)
    node = np.arange(geo.nb)[:, None] + offsets / (2 * geo.h)
    return np.repeat(node.ravel(), 2)


def native_friction(ground: GroundParams) -> tuple[float, float]:
    """The contacts' sliding friction (along the tube, across it): the mean of the law's
    mu_forward and mu_backward (MuJoCo's friction is symmetric in each direction; the mean is
    the law's axial coefficient averaged over slip towards the head and the tail, and equals
    both where they are equal) and the law's mu_lateral."""
    return 0.5 * (ground.mu_forward + ground.mu_backward), ground.mu_lateral


def impratio() -> float:
    """MuJoCo's ``impratio`` R / R_t of the native contacts: TANGENT_ADDED_MASS over the
    normal row's added mass d / (1 - d) (both in units of 1 / A)."""
    return TANGENT_ADDED_MASS * (1.0 - IMPEDANCE) / IMPEDANCE


def capsule_offsets(geo: ChainGeometry, s: int) -> np.ndarray:
    """The capsules' offsets along each link's z from its node (nb, s) [m]: the midpoints of
    s equal parts of the link's span ([-h, h]; [0, h] on the tail link, [-h, 0] on the head)."""
    h = geo.h
    lo = np.full(geo.nb, -h)
    hi = np.full(geo.nb, h)
    lo[0], hi[-1] = 0.0, 0.0
    part = (hi - lo) / s
    return lo[:, None] + part[:, None] * (np.arange(s) + 0.5)


def contact_targets(params: SnakeParams, ground: GroundParams, geo: ChainGeometry) -> np.ndarray:
    """The law's spring, damper and steepest friction slope of every contact, linearised at
    rest (nb, s, 3): (k_g / 2) l [N/m], (c_g / 2) l s(delta_rest) [N s/m] and
    mu_max N_rest / v_s [N s/m]. l is the tube length the contact stands for at half the free
    extension (the paper's gaits' mean pressure; the law's springs are per metre of the
    extended body), N_rest = lambda g l / 2 its share of the weight (each of a link's 2 s
    contacts carries 1 / (2 s) of the link's mass), delta_rest = N_rest / ((k_g / 2) l) the
    resting penetration, where the law's damping has faded in to s = delta / (delta +
    delta_s) of c_g (MuJoCo's damper cannot fade: it takes the law's value at rest)."""
    s = CAPSULES_PER_LINK
    span = np.full(geo.nb, 2 * geo.h + mid_extension(params, geo.N))
    span[[0, -1]] *= 0.5  # the end links carry half a step
    length = np.repeat(span[:, None] / s, s, axis=1)
    n_rest = np.repeat(geo.mass[:, None] * params.gravity / (2 * s), s, axis=1)
    stiffness = 0.5 * ground.stiffness * length
    depth = n_rest / stiffness
    fade = depth / (depth + ground.damping_depth)
    mu = max(native_friction(ground))
    return np.stack(
        (stiffness, 0.5 * ground.damping * length * fade, mu * n_rest / ground.slip_speed),
        axis=-1,
    )


def native_ground_geoms(
    body: ET.Element, k: int, params: SnakeParams, ground: GroundParams, geo: ChainGeometry
) -> None:
    """Link k's capsules across its two tubes, each with its contacts' targets as its user
    data (:func:`contact_targets`, which the scene's pairs are calibrated to,
    :func:`ground_contacts`); no collision of their own."""
    s = CAPSULES_PER_LINK
    r = params.radius
    targets = contact_targets(params, ground, geo)[k]
    for i, z in enumerate(capsule_offsets(geo, s)[k]):
        ET.SubElement(
            body, "geom", name=f"tube{k}_{i}", type="capsule", size=num(ground.contact_radius),
            fromto=vec(r, 0.0, z, -r, 0.0, z), contype="0", conaffinity="0", group="3",
            rgba="0.3 0.3 0.3 0.3", mass="0", user=vec(*targets[i]),
        )  # fmt: skip


@dataclass(frozen=True)
class PairCalibration:
    """The MuJoCo parameters of one contact pair (capsule and plane), SI units; each of its
    two contacts (one per tube) has them.

    Attributes:
        solref: (-K d^2, -B d), the normal row's direct stiffness and damping.
        solreffriction: (0, -B_t d), the friction rows' direct damping.
        stiffness, damping: the contact's spring K d / R [N/m] and damper B / R [N s/m].
        normal_mass: the normal row's added mass 1 / R [kg].
        slip_damping: the friction's slopes B_t / R_t inside the cone, (across, along) the
            tube [N s/m].
        tangent_mass: the friction rows' added masses 1 / R_t, (across, along) [kg].
    """

    solref: tuple[float, float]
    solreffriction: tuple[float, float]
    stiffness: float
    damping: float
    normal_mass: float
    slip_damping: tuple[float, float]
    tangent_mass: tuple[float, float]


def pair_calibration(
    targets: np.ndarray, ground: GroundParams, invweight: float
) -> PairCalibration:
    """MuJoCo's parameters of a contact with the law's ``targets`` (spring [N/m], damper
    [N s/m], steepest friction slope [N s/m]: :func:`contact_targets`) on a link of the
    approximate inverse inertia ``invweight`` [1/kg] (MuJoCo's ``body_invweight0``, what it
    scales R by).

    The friction rows share one damping B_t and MuJoCo sets R_t mu^2 equal on both, so their
    slopes B_t / R_t go as mu^2: the steeper one is the target (across the tube for the law's
    defaults, where mu_lateral is the larger) and the other is shallower: the slip is nowhere
    stiffer than the law's."""
    k, c, steepest = (float(x) for x in targets)
    d = IMPEDANCE
    r0 = (1.0 - d) * invweight / d  # R of the normal row
    rt = r0 / impratio()  # R_t of the first friction row (across the tube)
    mu_axial, mu_lateral = native_friction(ground)
    slope = steepest * (mu_lateral / max(mu_axial, mu_lateral)) ** 2  # across
    ratio = (mu_axial / mu_lateral) ** 2  # R_t(across) / R_t(along)
    return PairCalibration(
        solref=(-k * r0 * d, -c * r0 * d),  # K = k R / d, B = c R
        solreffriction=(0.0, -slope * rt * d),  # B_t = slope R_t
        stiffness=k,
        damping=c,
        normal_mass=1.0 / r0,
        slip_damping=(slope, slope * ratio),
        tangent_mass=(1.0 / rt, ratio / rt),
    )


def link_count(model: mujoco.MjModel) -> int:
    """The number of link bodies link0, link1, ... of a compiled snake."""
    nb = 0
    while mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"link{nb}") >= 0:
        nb += 1
    return nb


def capsule_count(model: mujoco.MjModel) -> int:
    """The capsules per link s of a compiled snake with the native ground (0: none)."""
    s = 0
    while mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"tube0_{s}") >= 0:
        s += 1
    return s


def capsule_calibrations(robot: mujoco.MjModel, ground: GroundParams) -> list[PairCalibration]:
    """The calibration of every capsule's pair (in :func:`capsule_names` order), from the
    compiled robot: the capsules' targets (their user data) and their links'
    ``body_invweight0``."""
    names = capsule_names(link_count(robot), capsule_count(robot))
    out = []
    for name in names:
        g = robot.geom(name).id
        body = int(robot.geom_bodyid[g])
        out.append(pair_calibration(robot.geom_user[g, :3], ground, robot.body_invweight0[body, 0]))
    return out


def ground_contacts(root: ET.Element, robot: ET.Element, ground: GroundParams) -> None:
    """The native ground's contact model in the scene ``root``: MuJoCo's elliptic cone and
    its ``impratio`` (an ``option`` that adds to the robot's), and one pair per tube capsule
    of ``robot`` with the plane, calibrated on the robot compiled alone (the links'
    ``body_invweight0`` are constants of the robot's tree; the scene adds no mass)."""
    model = mujoco.MjModel.from_xml_string(to_text(robot))
    names = capsule_names(link_count(model), capsule_count(model))
    ET.SubElement(root, "option", cone="elliptic", impratio=num(impratio()))
    contact = ET.SubElement(root, "contact")
    mu_axial, mu_lateral = native_friction(ground)
    d = num(IMPEDANCE)
    for name, cal in zip(names, capsule_calibrations(model, ground), strict=True):
        ET.SubElement(
            contact, "pair", name=f"ground_{name}", geom1=GROUND_GEOM, geom2=name,
            condim="3", friction=vec(mu_lateral, mu_axial, 0, 0, 0), solref=vec(*cal.solref),
            solreffriction=vec(*cal.solreffriction), solimp=f"{d} {d} 0.001 0.5 2",
            margin="0", gap="0",
        )  # fmt: skip
