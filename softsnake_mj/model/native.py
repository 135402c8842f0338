"""The native water on the links: lumped support actuators and fluid-drag needles.

One support stands for the n points of one keel row on SUPPORT_LINKS consecutive bodies: a
site at their straight-pose centroid, carried by the first of those bodies that carries
points, and a ``general`` actuator with a site transmission measured from the world's
``surface`` site, whose affine bias -n k_w (z - z_s) - n c_w dz/dt is clamped to [0, limit]
(the points law's spring-damper that never pulls; the law is linear, so while its points are
wet it gives their exact resultant force, less their spread's pitch moment: SUPPORT_LINKS
below). One drag needle (a vertical ellipsoid, ``water.coefficients.drag_semi_axes``: the
sphere's drag for any motion with a horizontal component, a tenth of it for a vertical one)
stands for each body's keel points. Only the keel rows carry a support: no other row ever
wets in the validation envelope, and an actuator costs per step whether it pushes or not
(``docs/mujoco.md``, "Water models").
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from ..water.coefficients import NativeCoefficients
from .geometry import ChainGeometry
from .xmlfmt import vec

# Bodies per support site. The chain is rigid out of its plane (its joints bend and stretch it
# in the plane only), so the pair's points rise and sink together: while wet, their site gives
# their exact force and roll moment; what it drops is the pair's own pitch stiffness about its
# centroid (n k_w h^2: the float's pitch stiffness 0.30 % low), and a bend theta between them
# moves their centroid ~ h theta / 2 sideways (1 mm at the gaits' largest link angle, 0.2
# rad). Measured: the envelope's errors unchanged to 3 digits, 20 % less per step than one
# support per body (docs/mujoco.md, "Water models").
SUPPORT_LINKS = 2


def support_groups(nb: int) -> list[np.ndarray]:
    """The bodies (ascending) of each support group of a chain of ``nb`` bodies: SUPPORT_LINKS
    consecutive bodies from the tail (the last group may be shorter). The one grouping rule of
    the points' and the volume's native support and of their readouts."""
    return [np.arange(k, min(k + SUPPORT_LINKS, nb)) for k in range(0, nb, SUPPORT_LINKS)]


def native_groups(
    skin_body: np.ndarray, n_sigma: int, keel: np.ndarray, nb: int
) -> tuple[list[tuple[int, int, np.ndarray]], list[tuple[int, np.ndarray]]]:
    """Lumping of the native water on a chain of ``nb`` bodies: (carrier body, row, points)
    per support (a keel row on one of :func:`support_groups`, carried by the first of its
    bodies that carries points) and (body, points) per drag needle (the body's points on the
    keel rows)."""
    idx = np.arange(skin_body.size)
    support, drag = [], []
    for k in np.unique(skin_body):
        keel_pts = idx[(skin_body == k) & np.isin(idx % n_sigma, keel)]
        if keel_pts.size:
            drag.append((int(k), keel_pts))
    for members in support_groups(nb):
        on = idx[np.isin(skin_body, members)]
        if not on.size:  # with N > 10 some bodies carry no skin ring
            continue
        carrier = int(skin_body[on].min())
        for row in keel:
            pts = on[on % n_sigma == row]
            if pts.size:
                support.append((carrier, int(row), pts))
    return support, drag


@dataclass(frozen=True)
class NativeLayout:
    """Where a chain's native water sits: per carrier body its (row, points) support groups
    and their sites' positions in it [m], per body its keel points (or None) and every skin
    point's straight-pose offset (P, 3) [m] in its own body."""

    support: dict[int, list[tuple[int, np.ndarray]]]
    support_pos: dict[tuple[int, int], np.ndarray]
    drag: dict[int, np.ndarray]
    skin_local: np.ndarray

    @classmethod
    def of(cls, geo: ChainGeometry) -> NativeLayout:
        skin_body, skin_local = geo.skin_layout()
        support, drag = native_groups(skin_body, geo.sigma.size, geo.keel, geo.nb)
        by_body: dict[int, list[tuple[int, np.ndarray]]] = {}
        pos = {}
        for k, row, pts in support:
            by_body.setdefault(k, []).append((row, pts))
            # in the carrier's frame: the straight chain's bodies sit 2 h apart along z
            local = skin_local[pts].copy()
            local[:, 2] += (skin_body[pts] - k) * 2 * geo.h
            pos[(k, row)] = local.mean(axis=0)
        return cls(by_body, pos, dict(drag), skin_local)


def native_geoms(body: ET.Element, k: int, layout: NativeLayout, coef: NativeCoefficients) -> None:
    """The support sites and the drag needle of link k (classes ``support`` and ``drag``)
    under the points law (the volume law's ``HullNative`` places its own: ``robot.chain``)."""
    local = layout.skin_local
    for row, _ in layout.support.get(k, ()):
        site = ET.SubElement(body, "site", {"name": f"support{k}_{row}", "class": "support"})
        site.set("pos", vec(*layout.support_pos[(k, row)]))
    pts = layout.drag.get(k)
    # Every body gets its ellipsoid geom: a body without one would fall back to MuJoCo's
    # inertia-box fluid model (with N > 10 some nodes carry no skin ring): zero drag there.
    centre = local[pts].mean(axis=0) if pts is not None else (0.0, 0.0, 0.0)
    blunt = coef.blunt_drag * (pts.size if pts is not None else 0)
    drag_geom = ET.SubElement(body, "geom", {"name": f"drag{k}", "class": "drag"})
    drag_geom.set("pos", vec(*centre))
    drag_geom.set("fluidcoef", vec(blunt, 0, 0, 0, 0))


Support = tuple[str, float, float, float]  # site, force at the surface [N], N/m, N s/m


def supports(layout: NativeLayout, coef: NativeCoefficients) -> list[Support]:
    """(site name, force at the surface [N], stiffness [N/m], damping [N s/m]) of every support
    actuator under the points law, by body: 0 (the law is zero at the surface), n k_w and
    n c_w for the n points a site stands for (the volume law's: ``HullNative.supports``)."""
    k_w, c_w = coef.support_stiffness, coef.support_damping
    return [
        (f"support{k}_{row}", 0.0, k_w * rows.size, c_w * rows.size)
        for k in sorted(layout.support)
        for row, rows in layout.support[k]
    ]


def support_actuators(root: ET.Element, sites: list[Support], surface_z: float) -> None:
    """The world's ``surface`` site (the reference of every support's depth, at the surface
    height ``surface_z`` [m]) and one actuator per support site of ``sites``
    (:func:`supports`, ``HullNative.supports``), appended after the pressure actuators (so
    the pressures keep ctrl[0 : 2 n], ``softsnake_mj.model.pressure_count``)."""
    world = root.find("worldbody")
    ET.SubElement(world, "site", {"name": "surface", "class": "support"}, pos=vec(0, 0, surface_z))
    act = root.find("actuator")
    for name, offset, stiffness, damping in sites:
        ET.SubElement(
            act,
            "general",
            {"name": name, "class": "support", "site": name, "refsite": "surface"},
            gear="0 0 1 0 0 0",
            biasprm=vec(offset, -stiffness, -damping),
        )
