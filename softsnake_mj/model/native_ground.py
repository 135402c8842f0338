"""The native ground: MuJoCo's own soft contacts of the actuator tubes with the ground plane.

Each link carries four spheres of the tubes' radius a: two on each tube (at +- r along the
link's x), a quarter of the link's length from its node on either side, so that each stands for
half the tube length the link carries (the end links' halves, a quarter of theirs). A sphere
touches the plane at one point, the tube's lowest line there. Their contacts (``condim`` 3:
normal and isotropic sliding friction) use MuJoCo's direct soft-contact parameters (a negative
``solref``: stiffness and damping per unit of the contact's effective mass), set so that the
spring and damper per length equal the law's k_g / 2 and c_g / 2 per tube at the mass a sphere
carries (``docs/ground.md``, "Native ground").

What MuJoCo cannot express: its friction is symmetric and the same in every tangent direction
of a contact whose frame it chooses itself; the law's is anisotropic (mu_forward, mu_backward
along the body, mu_lateral across). The spheres take one coefficient, ``NATIVE_FRICTION`` of the
law's: the mean of its three, an extension wave cannot ratchet on it (mu_backward = mu_forward),
and a serpentine wave loses what the lateral grip over the axial slip gave it.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from custom_model.params import GroundParams, SnakeParams

from .geometry import ChainGeometry
from .xmlfmt import num, vec

SIDES = ("l", "r")  # +r (actuator 1, sigma = 0) and -r
ENDS = ("0", "1")  # the sphere a quarter of the link before its node, and after
TUBE_BITS = 2  # contype of the spheres; the ground plane's conaffinity (no self-contact)


def sphere_names(nb: int) -> list[str]:
    """The spheres' geom names, link by link: tube{k}_{side}{end}."""
    return [f"tube{k}_{s}{e}" for k in range(nb) for s in SIDES for e in ENDS]


def native_friction(ground: GroundParams) -> float:
    """The one sliding friction coefficient of the native contacts: the mean of the law's
    three (mu_forward, mu_backward, mu_lateral)."""
    return (ground.mu_forward + ground.mu_backward + ground.mu_lateral) / 3.0


def sphere_layout(geo: ChainGeometry) -> tuple[np.ndarray, np.ndarray]:
    """Per link (nb,): the spheres' offsets along z from the node [m] (two values, before and
    after it) and the tube length each stands for [m]."""
    h = geo.h  # half a step: a link spans +-h about its node, the end links half of that
    offsets = np.tile([-0.5 * h, 0.5 * h], (geo.nb, 1))
    length = np.full((geo.nb, 2), h)
    offsets[0] = (0.25 * h, 0.75 * h)  # the tail link spans [0, h]
    offsets[-1] = (-0.75 * h, -0.25 * h)  # the head link spans [-h, 0]
    length[[0, -1]] = 0.5 * h
    return offsets, length


def contact_parameters(
    params: SnakeParams, ground: GroundParams, geo: ChainGeometry, length: float, mass: float
) -> tuple[str, str]:
    """solref (direct: -stiffness, -damping per unit mass) of a sphere standing for ``length``
    [m] of tube on a link of ``mass`` [kg] carrying four spheres, and its solimp (the
    impedance at its maximum from the first contact: the spring is linear in penetration)."""
    m = mass / 4.0
    k = 0.5 * ground.stiffness * length / m
    b = 0.5 * ground.damping * length / m
    return vec(-k, -b), "0.99 0.99 0.001 0.5 2"


def native_ground_geoms(
    body: ET.Element, k: int, params: SnakeParams, ground: GroundParams, geo: ChainGeometry
) -> None:
    """Link k's four tube spheres (class-free: their contact parameters are per link)."""
    offsets, length = sphere_layout(geo)
    mu = native_friction(ground)
    for s, x in zip(SIDES, (params.radius, -params.radius), strict=True):
        for e, (z, ell) in enumerate(zip(offsets[k], length[k], strict=True)):
            solref, solimp = contact_parameters(params, ground, geo, ell, float(geo.mass[k]))
            ET.SubElement(
                body, "geom", name=f"tube{k}_{s}{ENDS[e]}", type="sphere",
                size=num(ground.contact_radius), pos=vec(x, 0.0, z), contype=str(TUBE_BITS),
                conaffinity="0", condim="3", friction=vec(mu, 0.0, 0.0), solref=solref,
                solimp=solimp, group="3", rgba="0.3 0.3 0.3 0.3",
            )  # fmt: skip
