"""The MJCF ``<default>`` classes of the snake: what the 310 skin sites, the capsules, joints,
tendons, actuators and the native water's spheres share is written once.

Only named child classes are defined (elements opt in with ``class=``): the main class stays
MuJoCo's, so nothing here leaks into a scene that includes the robot.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from custom_model.params import SnakeParams

from ..water.coefficients import NativeCoefficients, drag_semi_axes
from .geometry import mid_extension
from .xmlfmt import num, vec

SUPPORT_SITE_SIZE = "0.0005"  # m: the native support's sites (only their centres matter)
SUPPORT_FORCE_LIMIT = 1e9  # N: the support actuators' force range [0, this] (never reached)
ACTUATOR_SITE_SIZE = "0.002"  # m
SKIN_SITE_SIZE = "0.0015"  # m
TENDON_WIDTH = "0.002"  # m


def _cls(parent: ET.Element, name: str, kind: str, **attrs: str) -> ET.Element:
    """A child class ``name`` whose ``kind`` element (geom, site, ...) carries ``attrs``."""
    cls = ET.SubElement(parent, "default", {"class": name})
    ET.SubElement(cls, kind, attrs)
    return cls


def chain_defaults(
    root: ET.Element,
    params: SnakeParams,
    N: int,
    marker_group: int | None = None,
    actuation: str = "spatial",
    root_at: str = "tail",
) -> ET.Element:
    """The classes of the links, joints, sites and actuator tendons.

    ``marker_group`` moves every site and tendon to that visual group (a scene that hides
    them, as the suite's renderer does); None keeps the generator's groups. ``actuation``
    "fixed" (``MjcfOptions.actuation``): the actuator tendons measure the extension l
    (springlength 0) and carry no damping; the joints carry it instead, 2 eta N per slide and
    2 eta r^2 N per hinge, the two actuators' damping on the coupled manifold (all joints of a
    module equal), which MuJoCo integrates implicitly with every integrator. ``root_at``
    "middle" (``MjcfOptions.root``) adds the reversed joint classes ``slide_rev``, ``hinge_rev``.
    """
    top = ET.SubElement(root, "default")
    h, r = params.rest_length / (2 * N), params.radius
    hinge_pos = vec(0, 0, -(h + 0.5 * mid_extension(params, N)))
    fixed = actuation == "fixed"
    slide_d = {"damping": num(2 * params.damping * N)} if fixed else {}
    hinge_d = {"damping": num(2 * params.damping * r * r * N)} if fixed else {}
    _cls(top, "slide", "joint", type="slide", axis="0 0 1", **slide_d)
    _cls(top, "hinge", "joint", type="hinge", axis="0 -1 0", pos=hinge_pos, **hinge_d)
    if root_at == "middle":  # the tail side's reversed joints (softsnake_mj.model.root)
        rev_pos = vec(0, 0, h - 0.5 * mid_extension(params, N))
        _cls(top, "slide_rev", "joint", type="slide", axis="0 0 -1", **slide_d)
        _cls(top, "hinge_rev", "joint", type="hinge", axis="0 1 0", pos=rev_pos, **hinge_d)
    link = dict(type="capsule", size=num(r), material="skin", contype="0", conaffinity="0")
    _cls(top, "link", "geom", **link, group="1", mass="0")
    marker = {} if marker_group is None else {"group": str(marker_group)}
    _cls(top, "actuator_site", "site", size=ACTUATOR_SITE_SIZE, **marker)
    skin = {"group": "2", **marker}
    _cls(top, "skin", "site", size=SKIN_SITE_SIZE, rgba="0.9 0.9 0.9 1", **skin)
    tendon = dict(
        stiffness=num(params.stiffness),
        damping=num(0.0 if fixed else params.damping),
        springlength=num(0.0 if fixed else params.rest_length),
        width=TENDON_WIDTH,
    )
    act = _cls(top, "actuator", "tendon", **tendon, **marker)
    ET.SubElement(act, "general", gainprm=num(params.pressure_gain))
    act.find("general").set("ctrlrange", vec(0, params.max_pressure))
    return top


def coupling_defaults(
    top: ET.Element,
    gains: dict[str, tuple[float, float]],
    marker_group: int | None = None,
    modal_n: int | None = None,
) -> None:
    """The equal-joint coupling's classes (``gains``: kind -> (stiffness, damping),
    :func:`softsnake_mj.model.robot.coupling_gains`).

    ``modal_n`` = N (the "fixed" actuation's modal coupling): the joint classes of each kind
    get the stiffness k_c, and the energy -k_c / (2 N) (sum q)^2 of a module's N joints of a
    kind sits on its two actuator tendons: with k_c(hinge) = r^2 k_c(slide), l_a = S +- r H
    (S, H the sums of the slides and hinges) gives (S^2 + r^2 H^2) = (l_1^2 + l_2^2) / 2, so
    each actuator tendon's stiffness K gains -k_c(slide) / (2 N), exactly (no tendon of its
    own: one fewer tendon per module and kind, ``docs/mujoco.md``, "Coupling"). None: the
    classes ``even_slide`` and ``even_hinge`` of the neighbour tendons, which carry the gains
    themselves."""
    marker = {} if marker_group is None else {"group": str(marker_group)}
    if modal_n is not None:
        k_slide, k_hinge = gains["slide"][0], gains["hinge"][0]
        actuator = next(c for c in top.findall("default") if c.get("class") == "actuator")
        tendon = actuator.find("tendon")
        tendon.set("stiffness", num(float(tendon.get("stiffness")) - k_slide / (2 * modal_n)))
        for cls in top.findall("default"):
            kind = cls.get("class", "").removesuffix("_rev")
            if kind in ("slide", "hinge"):
                cls.find("joint").set("stiffness", num(k_slide if kind == "slide" else k_hinge))
        return
    for kind, (stiff, damp) in gains.items():
        attrs = dict(stiffness=num(stiff), damping=num(damp), springlength="0")
        _cls(top, f"even_{kind}", "tendon", **attrs, **marker)


def native_defaults(top: ET.Element, coef: NativeCoefficients) -> None:
    """Classes ``support`` (a site and the clamped spring-damper actuator that pushes it up
    while it is below the surface, ``softsnake_mj.model.native``) and ``drag``
    (ellipsoid-fluid needles, ``water.coefficients.drag_semi_axes``) of the native water."""
    cls = _cls(top, "support", "site", size=SUPPORT_SITE_SIZE, group="4", rgba="0.2 0.6 1 1")
    # force = clamp(b1 (z - z_s) + b2 dz/dt, 0, limit): gain 0 (no control), an affine bias
    # per actuator (its stiffness and damping), never a pull.
    ET.SubElement(
        cls,
        "general",
        gainprm="0",
        biastype="affine",
        forcelimited="true",
        forcerange=vec(0, SUPPORT_FORCE_LIMIT),
        ctrllimited="false",
        group="4",
    )
    _cls(
        top,
        "drag",
        "geom",
        type="ellipsoid",
        contype="0",
        conaffinity="0",
        mass="0",
        size=vec(*drag_semi_axes(coef.drag_sphere_radius)),
        group="5",
        fluidshape="ellipsoid",
    )
