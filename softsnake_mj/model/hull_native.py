"""The native volume water on each link: two support sites (actuators) and a drag box.

The coefficients are :func:`softsnake_mj.water.volume_native.volume_native_coefficients`'s;
this module places them on the chain: each body stands for its segment of the rest backbone
(interior links [-h, h] about their node, the tail [0, h], the head [-h, 0]), and carries,
beside the segment's centre, the two support sites of its group (class ``support``, each with
its clamped spring-damper actuator, as the points' native support), an inert
ellipsoid-model geom (class ``drag``, zero coefficients: no inertia-box drag of its own) and
a welded child body whose inertia box is the drag (at the hull centre, e above the neutral
axis; its mass is taken from the link). ``docs/volume.md``, "MuJoCo".
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from custom_model.params import SnakeParams, WaterParams

from ..options import MjcfOptions
from ..water.volume_native import FLUID_MASS_FRACTION, VolumeNativeCoefficients
from .geometry import ChainGeometry
from .native import Support, support_groups
from .xmlfmt import vec

SITE_TAGS = ("l", "r")  # the two support sites of a group, at +y_s and -y_s


@dataclass(frozen=True)
class HullNative:
    """The native volume water of one chain: coefficients, hull offset e [m], each body's
    segment centre [m] (along its z; its centre of mass too) and length [m], the node
    spacing 2 h [m] (the straight chain's bodies sit that far apart along z), and each
    body's mass [kg] and diagonal inertia [kg m^2] (``ChainGeometry``'s)."""

    coef: VolumeNativeCoefficients
    hull_offset: float
    centres: np.ndarray
    lengths: np.ndarray
    spacing: float
    masses: np.ndarray
    inertias: np.ndarray

    @classmethod
    def of(
        cls, geo: ChainGeometry, coef: VolumeNativeCoefficients, hull_offset: float
    ) -> HullNative:
        z0 = np.full(geo.nb, -geo.h)
        z1 = np.full(geo.nb, geo.h)
        z0[0], z1[-1] = 0.0, 0.0
        centres = 0.5 * (z0 + z1)
        if not np.allclose(centres, geo.com, rtol=0.0, atol=1e-12 * geo.h):
            raise ValueError("hull_native: the links' centres of mass left their segments")
        return cls(coef, hull_offset, centres, z1 - z0, 2 * geo.h, geo.mass, geo.inertia)

    def support_groups(self) -> list[tuple[int, float, float]]:
        """(carrier body, segment length [m], segment centre in the carrier [m]) of each
        support group (``softsnake_mj.model.native.support_groups``; the chain is rigid out
        of its plane), carried by the first."""
        out = []
        for ks in support_groups(self.lengths.size):
            length = float(self.lengths[ks].sum())
            centre = self.centres[ks] + (ks - ks[0]) * self.spacing
            out.append((int(ks[0]), length, float(self.lengths[ks] @ centre / length)))
        return out

    # what the shared native defaults read (softsnake_mj.model.defaults.native_defaults)
    @property
    def drag_sphere_radius(self) -> float:
        return self.coef.drag_sphere_radius

    def geoms(self, body: ET.Element, k: int) -> None:
        """Link k's inert ellipsoid-model geom ``hulldrag{k}`` and, on a carrier, its group's
        support sites ``hull{k}_l``, ``hull{k}_r`` (their actuators: :meth:`supports`)."""
        c = self.coef
        for carrier, _, zc in self.support_groups():
            if carrier != k:
                continue
            for tag, x in zip(SITE_TAGS, (c.lateral_offset, -c.lateral_offset), strict=True):
                site = ET.SubElement(body, "site", {"name": f"hull{k}_{tag}", "class": "support"})
                site.set("pos", vec(x, c.contact_height, zc))
        # Inert ellipsoid-model geom: switches the link's own inertia-box drag off.
        inert = ET.SubElement(body, "geom", {"name": f"hulldrag{k}", "class": "drag"})
        inert.set("fluidcoef", "0 0 0 0 0")

    def supports(self) -> list[Support]:
        """(site, force at the surface [N], stiffness [N/m], damping [N s/m]) of each support
        actuator: per group of length l, half of the float's offset, waterplane stiffness
        and heave damping (each per length times l) on each of its two sites."""
        c = self.coef
        return [
            (
                f"hull{k}_{tag}",
                0.5 * c.buoyancy_offset * length,
                0.5 * c.stiffness * length,
                0.5 * c.damping * length,
            )
            for k, length, _ in self.support_groups()
            for tag in SITE_TAGS
        ]

    def fluid_bodies(self, root: ET.Element) -> None:
        """Each link's drag box as a welded child body ``hullbox{k}`` at its segment's hull
        centre, appended after the link's child link (the kernels and the readout find links
        and geoms by name, whatever the root). The box's mass comes from the link: the link's
        inertial becomes the rest, so that the two together have the link's mass, centre of
        mass and inertia (parallel axes along the hull offset e)."""
        links = {b.get("name"): b for b in root.iter("body")}
        e = self.hull_offset
        for k, (zc, length) in enumerate(zip(self.centres, self.lengths, strict=True)):
            m = FLUID_MASS_FRACTION * float(self.masses[k])
            bx, by, bz = self.coef.drag_box(float(length))
            box = m / 12.0 * np.array([by * by + bz * bz, bx * bx + bz * bz, bx * bx + by * by])
            child = ET.SubElement(links[f"link{k}"], "body", name=f"hullbox{k}")
            child.set("pos", vec(0.0, e, zc))
            # Full precision: MuJoCo recovers a thin side from a difference of inertias.
            ET.SubElement(
                child, "inertial", pos=vec(0, 0, 0), mass=_exact((m,)), diaginertia=_exact(box)
            )
            rest = float(self.masses[k]) - m
            shift = -m * e / rest  # the rest's centre of mass, below the link's
            offset = np.array([1.0, 0.0, 1.0])  # d^2 E - d d^T for d along y, over d^2
            inertia = self.inertias[k] - box - (m * e * e + rest * shift * shift) * offset
            inertial = links[f"link{k}"].find("inertial")
            inertial.set("pos", _exact((0.0, shift, zc)))
            inertial.set("mass", _exact((rest,)))
            inertial.set("diaginertia", _exact(inertia))


def _exact(values) -> str:
    """Numbers with 17 significant digits (round-trip exact)."""
    return " ".join(f"{float(x):.17g}" for x in values)


def hull_native(params: SnakeParams, water: WaterParams, options: MjcfOptions) -> HullNative:
    """The native volume water of the chain of ``options`` (``robot_tree``'s ``native``)."""
    from ..water.volume_native import volume_native_coefficients
    from .geometry import chain_geometry

    geo = chain_geometry(params, water, options.links_per_module)
    return HullNative.of(geo, volume_native_coefficients(params, water), water.hull_offset)
