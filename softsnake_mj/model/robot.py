"""The robot's MJCF: the link chain, its actuator tendons, pressure actuators and sensors.

Each builder writes one section; :func:`robot_tree` assembles them. What the elements share
comes from the classes of :mod:`softsnake_mj.model.defaults`. The scene around the robot
(light, cameras, the water plane) is :mod:`softsnake_mj.model.scene`'s.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable

import numpy as np

from custom_model.kinematics import R0
from custom_model.params import GroundParams, SnakeParams, WaterParams

from ..law import tables
from ..options import MjcfOptions
from ..water.coefficients import NativeCoefficients
from ..water.mode import acting_ground, acting_water
from .defaults import chain_defaults, coupling_defaults, native_defaults
from .geometry import ChainGeometry, chain_geometry
from .hull_native import HullNative
from .native import NativeLayout, native_geoms, support_actuators, supports
from .native_ground import native_ground_geoms
from .root import root_node
from .xmlfmt import num, quat, vec

COUPLING_FACTOR = 100.0  # equal-joint coupling stiffness / actuator stiffness on a joint
FIXED_COUPLING_FACTOR = 0.3  # its reduction under "fixed" actuation (explicit stability)
# The modal coupling's k_c per link per actuator stiffness on a joint: the neighbour springs'
# stiffest mode at 10 links, 2 (1 + cos(pi / 10)) FIXED_COUPLING_FACTOR COUPLING_FACTOR, over 10.
MODAL_COUPLING_PER_LINK = (
    FIXED_COUPLING_FACTOR * COUPLING_FACTOR * 2 * (1 + math.cos(math.pi / 10)) / 10
)


def coupling_gains(
    params: SnakeParams, N: int, actuation: str = "spatial", scale: float = 1.0
) -> dict[str, tuple[float, float]]:
    """Stiffness and damping of the equal-joint coupling per joint kind, "slide" [N/m,
    N s/m] and "hinge" [N m/rad, N m s/rad], both times ``scale``
    (``MjcfOptions.coupling_stiffness``).

    "spatial" (the coarse mechanism of ``benchmarks/mujoco.py``): the neighbour tendons
    q_k - q_(k-1), COUPLING_FACTOR times what the two actuators put on one joint (2 K, 2 K r^2),
    with the actuators' damping-to-stiffness ratio eta / K.

    "fixed": the modal coupling, the energy k_c / 2 sum_k (q_k - mean q)^2 over each
    module's joints of a kind, which puts every non-uniform mode of a module at the same
    stiffness k_c (neighbour springs k leave the smooth ones at ~k pi^2 / N^2, and a
    stepped-on start then bends the modules unevenly: ``docs/mujoco.md``, "Coupling").
    k_c = MODAL_COUPLING_PER_LINK N (2 K, 2 K r^2) grows with N as a discretised beam's
    segment stiffness EI / l does: a joint's uneven load is O(1) while its angle is phi / N,
    so a k_c independent of N would let a finer chain bend relatively more unevenly. At
    10 links k_c is the stiffest mode of the neighbour springs it replaced; the joints'
    damping (2 eta N per joint, implicit under every integrator) grows with N too, so the
    explicit stability limit h^2 k_c < 2 m + h d (``docs/mujoco.md``, "Fixed actuators") is
    about the same at every N. Undamped: the joints' damping damps the non-uniform modes.

    Why not MuJoCo equality constraints: ``docs/mujoco.md`` ("Coupling").
    """
    if actuation == "fixed":
        k_slide = scale * MODAL_COUPLING_PER_LINK * N * 2 * params.stiffness
        return {"slide": (k_slide, 0.0), "hinge": (k_slide * params.radius**2, 0.0)}
    k_slide = scale * COUPLING_FACTOR * 2 * params.stiffness
    k_hinge = k_slide * params.radius**2
    ratio = params.damping / params.stiffness
    return {"slide": (k_slide, k_slide * ratio), "hinge": (k_hinge, k_hinge * ratio)}


def header(
    root: ET.Element,
    params: SnakeParams,
    options: MjcfOptions,
    timestep: float,
    density: float | None,
    law: bool = False,
) -> None:
    """compiler, option and size; ``density`` [kg/m^3] of the native water's fluid, or None;
    ``law``: the userdata the law's kernel reports through (``softsnake_mj.law.tables``)."""
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    opt = ET.SubElement(
        root,
        "option",
        timestep=num(timestep),
        integrator=options.integrator,
        gravity=vec(0, 0, -params.gravity),
    )
    if options.integrator == "discrete":
        # The discrete solve works in the metric M + h D + h^2 K, which the matrix-free CG
        # solver applies without assembling the tendon couplings (docs/mujoco.md, "Time
        # step and integrator").
        opt.set("solver", "CG")
    if options.actuation == "fixed":
        # The lean solver set of the fixed mechanism: CG, no island discovery, no midphase
        # (the chain's geoms do not collide with each other). Measured: results equal to
        # 1e-11, ~20 % off a native step (docs/mujoco.md, "Fixed actuators").
        opt.set("solver", "CG")
        ET.SubElement(opt, "flag", island="disable", midphase="disable")
    if density is not None:
        opt.set("density", num(density))
        opt.set("viscosity", "0")
    size = ET.SubElement(root, "size", memory="8M")
    if law:
        size.set("nuserdata", str(tables.N_USERDATA))


def link_body(parent: ET.Element, k: int, geo: ChainGeometry, root_k: int = 0) -> ET.Element:
    """Link k: its joints (the free joint on the root link ``root_k``), inertia, capsule and
    actuator sites. Links beyond the root carry joint k (slide, then hinge); links before it
    (root "middle") carry joint k + 1 reversed (hinge, then slide: the same frames for the
    same joint values, :mod:`softsnake_mj.model.root`)."""
    h, r = geo.h, geo.radius
    if k == root_k:
        pos = R0 @ np.array([0.0, 0.0, 2 * h * k])  # on the straight chain from the origin
        body = ET.SubElement(parent, "body", name=f"link{k}", pos=vec(*pos), quat=vec(*quat(R0)))
        ET.SubElement(body, "freejoint", name="base")
    elif k > root_k:
        body = ET.SubElement(parent, "body", name=f"link{k}", pos=vec(0, 0, 2 * h))
        ET.SubElement(body, "joint", {"name": f"slide{k}", "class": "slide"})
        ET.SubElement(body, "joint", {"name": f"hinge{k}", "class": "hinge"})
    else:
        body = ET.SubElement(parent, "body", name=f"link{k}", pos=vec(0, 0, -2 * h))
        ET.SubElement(body, "joint", {"name": f"hinge{k + 1}", "class": "hinge_rev"})
        ET.SubElement(body, "joint", {"name": f"slide{k + 1}", "class": "slide_rev"})
    ET.SubElement(
        body,
        "inertial",
        pos=vec(0, 0, geo.com[k]),
        mass=num(geo.mass[k]),
        diaginertia=vec(*geo.inertia[k]),
    )
    z0 = 0.0 if k == 0 else -h
    z1 = 0.0 if k == geo.nb - 1 else h
    ET.SubElement(
        body, "geom", {"name": f"capsule{k}", "class": "link"}, fromto=vec(0, 0, z0, 0, 0, z1)
    )
    for a, x in ((1, r), (2, -r)):
        site = ET.SubElement(body, "site", {"name": f"act{a}_{k}", "class": "actuator_site"})
        site.set("pos", vec(x, 0, 0))
    return body


def skin_sites(body: ET.Element, k: int, skin_body: np.ndarray, skin_local: np.ndarray) -> None:
    """The skin points carried by link k as sites ``skin{i}`` (class ``skin``)."""
    for i in np.flatnonzero(skin_body == k):
        ET.SubElement(body, "site", {"name": f"skin{i}", "class": "skin"}, pos=vec(*skin_local[i]))


def chain(
    world: ET.Element,
    geo: ChainGeometry,
    native: NativeCoefficients | HullNative | None,
    root_k: int = 0,
    layout: NativeLayout | None = None,
    tubes: Callable[[ET.Element, int], None] | None = None,
) -> ET.Element:
    """The nested link bodies from the root link ``root_k``: first the tail-side branch, then
    the head side (the body order :func:`softsnake_mj.model.root.joint_addresses` assumes);
    ``native`` (its coefficients, with ``layout``) adds the native sites and geoms instead of
    the skin sites (which cost a step ~4 %, and the native water does not read them);
    ``tubes(body, k)`` adds link k's native ground spheres. Returns the root body."""
    skin_body, skin_local = geo.skin_layout()

    def add(parent: ET.Element, k: int) -> ET.Element:
        body = link_body(parent, k, geo, root_k)
        if native is None:  # the native water's sites show where it acts instead
            skin_sites(body, k, skin_body, skin_local)
        elif isinstance(native, HullNative):  # the volume law's own sites and inert geom
            native.geoms(body, k)
        else:
            native_geoms(body, k, layout, native)
        if tubes is not None:
            tubes(body, k)
        return body

    root_body = parent = add(world, root_k)
    for k in range(root_k - 1, -1, -1):
        parent = add(parent, k)
    parent = root_body
    for k in range(root_k + 1, geo.nb):
        parent = add(parent, k)
    return root_body


def actuators(
    root: ET.Element, params: SnakeParams, N: int, actuation: str = "spatial"
) -> ET.Element:
    """Two tendons per module, one ``general`` actuator per tendon (force k_p ctrl, ctrl the
    pressure [bar]); returns the tendon section. "spatial": through the sites of the
    module's N + 1 nodes; "fixed": coefficient 1 on each of its slides and +r (actuator 1)
    or -r (actuator 2) on each of its hinges, l = sum s + r sum theta."""
    tendons = ET.SubElement(root, "tendon")
    r = num(params.radius)
    for j in range(params.n_modules):
        for a in (1, 2):
            attrs = {"name": f"actuator{j + 1}{a}", "class": "actuator"}
            if actuation == "fixed":
                ten = ET.SubElement(tendons, "fixed", attrs)
                for k in range(j * N + 1, (j + 1) * N + 1):
                    ET.SubElement(ten, "joint", joint=f"slide{k}", coef="1")
                    coef = r if a == 1 else f"-{r}"
                    ET.SubElement(ten, "joint", joint=f"hinge{k}", coef=coef)
                continue
            ten = ET.SubElement(tendons, "spatial", attrs)
            for k in range(j * N, (j + 1) * N + 1):
                ET.SubElement(ten, "site", site=f"act{a}_{k}")
    act = ET.SubElement(root, "actuator")
    tau = params.pressure_time_constant
    # A pressure lag (SPEC 4c): act = the actual pressure, d act/dt = (ctrl - act) / tau,
    # integrated exactly over a step ("filterexact": the response to a held command is
    # 1 - exp(-t/tau) at every step, with no O(dt/tau) error of the Euler "filter").
    lag = {"dyntype": "filterexact", "dynprm": num(tau)} if tau > 0 else {}
    for j in range(params.n_modules):
        for a in (1, 2):
            attrs = {"name": f"pressure{j + 1}{a}", "class": "actuator", **lag}
            ET.SubElement(act, "general", attrs, tendon=f"actuator{j + 1}{a}")
    return tendons


def coupling_tendons(
    tendons: ET.Element, params: SnakeParams, N: int, actuation: str = "spatial"
) -> None:
    """The equal-joint coupling's tendons (coupling "equality"; classes ``even_slide``,
    ``even_hinge``, :func:`coupling_gains`). "spatial": fixed tendons q_k - q_(k-1)
    (springlength 0) between consecutive joints of each module. "fixed": none: the modal
    coupling k_c / 2 sum (q_k - mean q)^2 is k_c on every joint (their classes) and
    -k_c / (2 N) on each actuator tendon
    (:func:`softsnake_mj.model.defaults.coupling_defaults`)."""
    if actuation == "fixed":
        return
    for j in range(params.n_modules):
        for k in range(j * N + 2, (j + 1) * N + 1):
            for kind in ("slide", "hinge"):
                attrs = {"name": f"even_{kind}{k}", "class": f"even_{kind}"}
                ten = ET.SubElement(tendons, "fixed", attrs)
                ET.SubElement(ten, "joint", joint=f"{kind}{k}", coef="1")
                ET.SubElement(ten, "joint", joint=f"{kind}{k - 1}", coef="-1")


def sensors(root: ET.Element, n_modules: int) -> None:
    """The actuator lengths ``length{j}{a}`` [m]."""
    sensor = ET.SubElement(root, "sensor")
    for j in range(n_modules):
        for a in (1, 2):
            ET.SubElement(
                sensor, "tendonpos", name=f"length{j + 1}{a}", tendon=f"actuator{j + 1}{a}"
            )


def resolve_in_tree(root: ET.Element) -> None:
    """Resolve the tables of the robot's tree against the robot compiled alone, in place: the
    ids then hold for the robot's file and for any scene that adds its bodies and joints
    after it (the project's scenes do); another composition renumbers them, which the kernel
    detects (``softsnake_mj.law.tables.consistent``) until ``prepare`` resolves them again."""
    import mujoco

    from .xmlfmt import to_text

    model = mujoco.MjModel.from_xml_string(to_text(root))
    found = tables.find(model)
    tables.resolve(model, found)
    numeric = root.find("custom/numeric")
    numeric.set("data", " ".join(repr(float(v)) for v in found))


def robot_tree(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    timestep: float,
    native: NativeCoefficients | HullNative | None = None,
    *,
    ground: GroundParams | None = None,
    marker_group: int | None = None,
) -> ET.Element:
    """The robot's MJCF tree (no scene) at ``timestep`` [s].

    ``native`` (the coefficients, or a ``HullNative`` under the volume law) adds the native
    water (its fluid density in ``option``, its drag geoms or bodies, support sites and
    actuators); ``ground`` the ground's law (the tables) or its native contacts, as
    ``options.ground`` says (:func:`softsnake_mj.water.mode.acting_ground`);
    ``marker_group`` moves sites and tendons to
    that visual group (:func:`softsnake_mj.model.defaults.chain_defaults`).
    """
    geo = chain_geometry(params, water, options.links_per_module)
    name = f"soft_snake_{geo.n}x{geo.N}_{options.water}_{options.coupling}"
    root = ET.Element("mujoco", model=name)
    law = acting_water(water, options) == "law"
    ground_law = acting_ground(ground, options) == "law"
    density = water.density if native is not None else None
    header(root, params, options, timestep, density, law or ground_law)
    top = chain_defaults(root, params, geo.N, marker_group, options.actuation, options.root)
    fixed_act = options.actuation == "fixed"
    if options.coupling == "equality":
        gains = coupling_gains(params, geo.N, options.actuation, options.coupling_scale)
        coupling_defaults(top, gains, marker_group, modal_n=geo.N if fixed_act else None)
    if native is not None:
        native_defaults(top, native)
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "material", name="skin", rgba="0.85 0.45 0.2 1")
    root_k = root_node(geo.nb, options.root)
    layout = NativeLayout.of(geo) if native is not None else None
    tubes = None
    if acting_ground(ground, options) == "native":

        def tubes(body: ET.Element, k: int) -> None:
            native_ground_geoms(body, k, params, ground, geo)

    chain(ET.SubElement(root, "worldbody"), geo, native, root_k, layout, tubes)
    if law or ground_law:  # the laws' tables, read by the kernel inside MuJoCo's step
        tab = tables.build(
            params, water, geo, options.actuation, law=water.model if law else "none",
            ground=ground if ground_law else None, root_link=root_k,
        )  # fmt: skip
        tables.numeric_element(root, tab)
        resolve_in_tree(root)
    tendons = actuators(root, params, geo.N, options.actuation)
    if options.coupling == "equality":
        coupling_tendons(tendons, params, geo.N, options.actuation)
    if native is not None:
        sites = native.supports() if isinstance(native, HullNative) else supports(layout, native)
        support_actuators(root, sites, water.surface_z)
    if isinstance(native, HullNative):  # the volume's drag boxes, welded to the links
        native.fluid_bodies(root)
    sensors(root, geo.n)
    return root
