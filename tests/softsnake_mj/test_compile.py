"""The model layout: compile_model equals the committed one-file model kept in
tests/softsnake_mj/data (default classes and the scene change no number), the scene includes
or wraps the robot and the suite only adds to it, one decision of which water acts (the
reference's error for a law MuJoCo cannot run, RK4's whole steps), the one place
that chooses MUJOCO_GL, and a light import."""

from __future__ import annotations

import gzip
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np
import pytest

from custom_model import GAIT1, SnakeParams, WaterParams
from custom_model.scenarios import gait_scenario
from softsnake_mj import MjcfOptions, build_mjcf, compile_model, simulate
from softsnake_mj.gl import choose_gl
from softsnake_mj.law import tables
from softsnake_mj.law.readout import LawReadout
from softsnake_mj.model import chain_geometry, model_paths, robot_mjcf, scene_mjcf
from softsnake_mj.model.assemble import model_tree
from softsnake_mj.model.compile import resolve
from softsnake_mj.model.controls import pressure_count
from softsnake_mj.model.root import root_node
from softsnake_mj.model.scene import LIGHT_NAME
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water import SUPPORTED_LAWS, acting_water
from softsnake_mj.water.coefficients import drag_semi_axes

DATA = Path(__file__).parent / "data"
# Name tables differ (named light, new default classes); no number depends on them.
NAME_FIELDS = ("names", "names_map", "paths", "text_data")


def _numeric_fields(model: mujoco.MjModel) -> dict[str, np.ndarray]:
    out = {}
    for name in dir(model):
        if name.startswith(("_", "name_")) or name in NAME_FIELDS:
            continue
        value = getattr(model, name, None)
        if isinstance(value, np.ndarray) and value.dtype != object:
            out[name] = value
    return out


def _assert_same_pressures_and_drag(old: mujoco.MjModel, new: mujoco.MjModel) -> None:
    """The first 2 n actuators (the pressures) equal, field by field; every drag geom at the
    same place with the same coefficients, the sphere of radius a now the needle of
    equivalent radius a (``drag_semi_axes``; its added mass, ``geom_fluid[6:12]``, follows
    the shape and is stripped by ``compile_model``)."""
    n = 2 * SnakeParams().n_modules
    for name in dir(old):
        if name.startswith("actuator_") and isinstance(getattr(old, name), np.ndarray):
            np.testing.assert_array_equal(getattr(old, name)[:n], getattr(new, name)[:n], name)
    drags = [old.geom(i).name for i in range(old.ngeom) if old.geom(i).name.startswith("drag")]
    assert drags
    for geom in drags:
        i, j = old.geom(geom).id, new.geom(geom).id
        for field in ("geom_pos", "geom_group"):
            np.testing.assert_array_equal(getattr(old, field)[i], getattr(new, field)[j], geom)
        np.testing.assert_array_equal(old.geom_fluid[i, :6], new.geom_fluid[j, :6], geom)
        assert old.geom_type[i] == mujoco.mjtGeom.mjGEOM_SPHERE
        assert new.geom_type[j] == mujoco.mjtGeom.mjGEOM_ELLIPSOID
        np.testing.assert_allclose(new.geom_size[j], drag_semi_axes(old.geom_size[i, 0]), 1e-11)


# The mechanism the one-file models in tests/softsnake_mj/data were generated with.
PLAIN = dict(
    links_per_module=5, actuation="spatial", integrator="implicitfast", root="tail",
    transient_substeps=1,
)  # fmt: skip


@pytest.mark.parametrize(("name", "water"), [("points", "law"), ("native", "native")])
def test_compile_model_equals_the_one_file_model(name: str, water: str) -> None:
    """The one-file MJCF kept gzipped in tests/softsnake_mj/data (no default classes, the
    scene inside the robot) and today's build of its options compile to the same model, every
    numeric field bit for bit (under "native" all but its support, which is made of actuators
    now; under "law" all but the law's tables, a custom numeric the file did not carry, which
    are the tables of the chain, resolved against the file's own bodies); compile_model is that
    model with the added mass stripped, autoreset disabled and, under "native", dense
    Jacobians."""
    old_text = gzip.decompress((DATA / f"soft_snake_{name}_v1.xml.gz").read_bytes()).decode()
    old = mujoco.MjModel.from_xml_string(old_text)
    # at the file's own step (derive_timestep now also bounds the support damping's rate)
    p, w = SnakeParams(), WaterParams()
    o = MjcfOptions(**PLAIN, water=water, timestep=float(old.opt.timestep))
    new = mujoco.MjModel.from_xml_string(build_mjcf(p, w, o))
    a, b = _numeric_fields(old), _numeric_fields(new)
    assert a.keys() == b.keys()
    support = ("geom_", "site_", "actuator_", "bvh_", "body_bvh", "body_geom", "body_con")
    for field in a:
        # native: the support's contact spheres became sites and actuators (and the actuator
        # sites' ids, wrap_objid, moved): the rest of the model, bit for bit; the pressure
        # actuators and the drag spheres below
        if water == "native" and field.startswith((*support, "key_ctrl", "wrap_objid")):
            continue
        if water == "law" and field.startswith("numeric_"):
            continue  # the law's tables, below
        np.testing.assert_array_equal(a[field], b[field], err_msg=field)
    if water == "law":
        assert old.nnumeric == 0 and new.nnumeric == 1 and new.nuserdata == tables.N_USERDATA
        geo = chain_geometry(p, w, o.links_per_module)
        root_link = root_node(geo.nb, o.root)
        expected = tables.build(p, w, geo, o.actuation, root_link=root_link)
        assert expected[tables.S_RESOLVED] == 0.0
        tables.resolve(new, expected)  # the file carries them resolved against its own bodies
        np.testing.assert_array_equal(tables.find(new), expected)  # 17 digits: exact
        np.testing.assert_array_equal(tables.find(compile_model(p, w, o)), expected)
    if water == "native":
        _assert_same_pressures_and_drag(old, new)
    for name in ("timestep", "integrator", "density", "viscosity", "gravity", "disableflags"):
        np.testing.assert_array_equal(getattr(old.opt, name), getattr(new.opt, name), name)
    stepped = compile_model(p, w, o)
    dense = int(mujoco.mjtJacobian.mjJAC_DENSE)
    assert (stepped.opt.jacobian == dense) == (water == "native") and new.opt.jacobian != dense
    ellipsoid = new.geom_fluid[:, 0] > 0
    expected = new.geom_fluid.copy()
    expected[ellipsoid, 6:12] = 0.0
    np.testing.assert_array_equal(stepped.geom_fluid, expected)
    assert stepped.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_AUTORESET
    np.testing.assert_array_equal(stepped.body_mass, old.body_mass)
    assert (water == "native") == bool(ellipsoid.any())


def test_classes_carry_the_shared_attributes() -> None:
    """The 310 skin sites (the law's models; the native one carries its support sites
    instead), the capsules, joints, tendons and actuators name a class and carry only what
    differs between them (name and position)."""
    # spatial tendons (their damping implicit), the native water's support
    options = MjcfOptions(
        water="native", actuation="spatial", root="tail", integrator="implicitfast"
    )
    points = ET.fromstring(robot_mjcf(SnakeParams(), WaterParams(), MjcfOptions()))
    skin = [s for s in points.iter("site") if s.get("name", "").startswith("skin")]
    assert len(skin) == WaterParams().n_points(SnakeParams().n_modules)
    assert all(set(s.attrib) == {"name", "class", "pos"} for s in skin)
    root = ET.fromstring(robot_mjcf(SnakeParams(), WaterParams(), options))
    assert not [s for s in root.iter("site") if s.get("name", "").startswith("skin")]
    sites = [s for s in root.iter("site") if s.get("class") == "support"]
    assert sites and all(set(s.attrib) in ({"name", "class", "pos"},) for s in sites)
    joints = root.find("worldbody").iter("joint")
    assert {e.get("class") for e in joints} == {"slide", "hinge"}
    assert {e.get("class") for e in root.find("tendon").iter("spatial")} == {"actuator"}
    generals = list(root.find("actuator").iter("general"))
    pressures = [g for g in generals if g.get("class") == "actuator"]
    assert len(pressures) == 2 * SnakeParams().n_modules
    assert all(set(g.attrib) == {"name", "class", "tendon"} for g in pressures)
    supports = [g for g in generals if g.get("class") == "support"]
    assert len(supports) == len(generals) - len(pressures)
    assert all(
        set(g.attrib) == {"name", "class", "site", "refsite", "gear", "biasprm"} for g in supports
    )
    spheres = [g for g in root.iter("geom") if g.get("class") == "drag"]
    assert spheres and all("size" not in g.attrib and "type" not in g.attrib for g in spheres)
    classes = [d.get("class") for d in root.find("default")]
    assert None not in classes  # the main class stays MuJoCo's: nothing leaks into a scene


def test_scene_includes_the_robot_file(tmp_path: Path) -> None:
    """As Menagerie's scene.xml: the scene file includes the robot file and adds the named
    light, the cameras and the water plane; loaded from disk it is build_mjcf's model."""
    p, w, o = SnakeParams(), WaterParams(), MjcfOptions(water="native")
    robot, scene = model_paths("native", tmp_path)
    robot.write_text(robot_mjcf(p, w, o))
    scene.write_text(scene_mjcf(robot.name, w, "native"))
    root = ET.parse(scene).getroot()
    assert root.find("include").get("file") == robot.name
    assert root.find("./worldbody/light").get("name") == LIGHT_NAME
    assert root.find("./worldbody/body") is None  # the robot is only included
    loaded = mujoco.MjModel.from_xml_path(str(scene))
    inline = mujoco.MjModel.from_xml_string(build_mjcf(p, w, o))
    a, b = _numeric_fields(loaded), _numeric_fields(inline)
    for name in a:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)
    assert mujoco.mj_name2id(loaded, mujoco.mjtObj.mjOBJ_LIGHT, LIGHT_NAME) == 0


@pytest.mark.parametrize("target", [False, True])
def test_suite_scene_adds_to_the_scene_without_patching(target: bool) -> None:
    """The suite's MJCF starts with exactly the generator's tree (its look chosen through the
    scene style and the robot's marker group) but for one rename, dm_control's reward
    visualisation convention (its capsules' material "skin" is "self"), and only appends
    sections: the reward materials, the tracking cameras, the target marker, render quality
    and the CoM-velocity sensor."""
    from softsnake_mj.suite.scene import HIDDEN_GROUP, scene_xml

    p, w, o = SnakeParams(), WaterParams(), MjcfOptions(timestep=0.01)
    suite_root = ET.fromstring(scene_xml(p, w, o, target=target))
    from softsnake_mj.suite import scene as suite_scene

    style = suite_scene.SceneStyle("fixed_", suite_scene.WATER_MATERIAL, "0", (1280, 720))
    dt = resolve(p, w, o)
    base = model_tree(p, w, o, dt, style=style, marker_group=HIDDEN_GROUP)
    renamed = [g for g in base.iter("geom") if g.get("material") == "skin"]
    assert renamed  # the capsules' class (and whatever else wears the body's material)
    for geom in renamed:
        geom.set("material", "self")
    ET.indent(base, space="  ")
    n = len(base)
    assert [ET.tostring(e).strip() for e in suite_root[:n]] == [
        ET.tostring(e).strip() for e in base
    ]
    added = suite_root[n:]
    assert [e.tag for e in added] == ["asset", "worldbody", "visual", "sensor"]
    materials = {m.get("name") for m in added[0].iter("material")}
    for name in suite_scene.REWARD_MATERIALS:  # what dm_control's _set_reward_colors reads
        assert {name, f"{name}_default", f"{name}_highlight"} <= materials
    world = added[1]
    assert {c.get("name") for c in world.iter("camera")} == {"top", "side"}
    assert (world.find("body[@name='target']") is not None) == target
    model = mujoco.MjModel.from_xml_string(ET.tostring(suite_root, encoding="unicode"))
    if target:
        assert model.body("target").id == model.nbody - 1  # after the links: 1 .. nb stay
    else:
        with pytest.raises(KeyError):
            model.body("target")


def test_volume_water_runs_alike_on_both_backends() -> None:
    """MuJoCo runs the volume law: from the same floating straight body the law
    at every step samples the reference's slices and forces, and the buoyancy carries the
    weight on both (the start is the reference's floating equilibrium); the native variant runs
    too, without slices. Root "middle" (the links renumbered) samples the same slices, in
    simulate and in the dm_control physics.

    Tolerances: a straight chain is exact, so centres, lengths and forces agree to round-off
    (1e-12); the weight balance to 1e-6 of the weight (the statics' solve)."""
    from custom_model.simulate import simulate as simulate_reference
    from softsnake_mj.physics import SnakePhysics

    assert "volume" in SUPPORTED_LAWS
    volume = WaterParams(model="volume")
    scenario = gait_scenario("g", GAIT1, SnakeParams(), volume, 0.02)
    ref = simulate_reference(scenario)
    mj = simulate(scenario, MjcfOptions())
    n_slices = volume.slices_per_module * scenario.params.n_modules
    assert mj.slice_centre.shape == ref.slice_centre.shape == (len(ref), n_slices, 3)
    for name in ("slice_centre", "slice_length", "slice_force", "slice_moment"):
        np.testing.assert_allclose(getattr(mj, name)[0], getattr(ref, name)[0], atol=1e-12)
    np.testing.assert_allclose(mj.slice_area[0], ref.slice_area[0], rtol=1e-9)
    weight = scenario.params.weight
    for traj in (ref, mj):
        assert abs(traj.water_force[0, 2] / weight - 1.0) < 1e-6
    native = simulate(scenario, MjcfOptions(water="native"))
    assert native.slice_area is None and np.all(np.isfinite(native.water_force))
    middle = MjcfOptions(root="middle")
    mid = simulate(scenario, middle)
    for name in ("slice_centre", "slice_length", "slice_force", "slice_moment"):
        np.testing.assert_allclose(getattr(mid, name)[0], getattr(ref, name)[0], atol=1e-12)
    physics = SnakePhysics.build(water=volume, options=middle)
    physics.forward()
    sl = physics.readout.slices(physics.data.ptr)
    assert sl["slice_centre"].shape == (n_slices, 3) and np.all(np.isfinite(sl["slice_force"]))
    # at qpos0, the unextended straight chain: every slice is L0 / slices_per_module long
    p = scenario.params
    np.testing.assert_allclose(sl["slice_length"], p.rest_length / volume.slices_per_module)


def test_which_water_acts() -> None:
    """The law "none" is no water (under the "law" water; the "native" water of no law is an
    error naming both fields); otherwise MjcfOptions.water says how the law runs."""
    for law in ("points", "volume", "none"):
        for mode in ("law", "native"):
            water, options = WaterParams(model=law), MjcfOptions(water=mode)
            if law == "none" and mode == "native":
                with pytest.raises(ValueError, match="WaterParams.model='none'"):
                    acting_water(water, options)
                continue
            assert acting_water(water, options) == ("none" if law == "none" else mode)


@pytest.mark.parametrize("water", ["law", "native"])
def test_rk4_takes_whole_steps(water: str) -> None:
    """RK4 has no halves to split a step between: the stepper takes whole ``mj_step``s under
    either water (under the law its kernel scales the points law's support damping where
    dt x rate would exceed MAX_DAMPING_STEP, as in a batch), bit for bit MuJoCo's own steps;
    with spatial tendons (explicit damping under RK4) the options raise."""
    scenario = gait_scenario("g", GAIT1, SnakeParams(), WaterParams(), 0.1)
    snake = SnakeModel.build(scenario, MjcfOptions(integrator="RK4", water=water))
    assert snake.model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    assert snake.stepper.law == (water == "law") and not snake.stepper.split
    twin = snake.sibling(scenario)
    for _ in range(3):
        snake.stepper.step(snake.data)
        mujoco.mj_step(twin.model, twin.data)
    np.testing.assert_array_equal(snake.data.qpos, twin.data.qpos)
    assert np.abs(snake.data.qpos - snake.sibling(scenario).data.qpos).max() > 0  # it moved
    with pytest.raises(ValueError, match=r"MjcfOptions\.actuation='spatial'.*integrator='RK4'"):
        MjcfOptions(integrator="RK4", actuation="spatial", water=water)


def test_choose_gl_respects_the_users_backend(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    assert choose_gl() == "osmesa"
    monkeypatch.delenv("MUJOCO_GL")
    assert choose_gl() == "egl"


@pytest.mark.slow
def test_import_does_not_pull_the_reference_integrator() -> None:
    """``import softsnake_mj`` (and building a model) loads neither scipy.integrate (the
    reference's integrator) nor dm_control."""
    code = (
        "import sys\n"
        "import softsnake_mj\n"
        "from custom_model import SnakeParams, WaterParams\n"
        "softsnake_mj.build_mjcf(SnakeParams(), WaterParams())\n"
        "bad = [m for m in ('scipy.integrate', 'dm_control') if m in sys.modules]\n"
        "assert not bad, bad\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr


def test_posing_a_trajectory_follows_the_root() -> None:
    """``pose.trajectory_qpos`` poses any layout: with root "middle" (the free joint on the
    middle node, its frame reached through the joints) the posed skin is the tail root's to
    round-off (1e-12 m), for either actuation, at a bent, turned sample."""
    from softsnake_mj.pose import trajectory_model, trajectory_qpos

    traj = simulate(gait_scenario("g", GAIT1, SnakeParams(), WaterParams(), 0.5))
    params, water, links = trajectory_model(traj)
    i = len(traj) - 1
    assert np.abs(traj.bend[i]).max() > 0.1  # bent: the chain product matters
    for actuation in ("spatial", "fixed"):
        skins = []
        for root in ("tail", "middle"):
            integrator = "implicitfast" if actuation == "spatial" else "Euler"
            o = MjcfOptions(
                links_per_module=links, actuation=actuation, root=root, integrator=integrator
            )
            m = compile_model(params, water, o)
            d = mujoco.MjData(m)
            d.qpos[:] = trajectory_qpos(traj, i, params, water, links, actuation, root)
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            readout = LawReadout(m, params, water, chain_geometry(params, water, links), actuation)
            skins.append(readout.rings(d)[1])
        np.testing.assert_allclose(skins[1], skins[0], rtol=0, atol=1e-12)


@pytest.mark.parametrize("law", ["points", "volume"])
def test_native_support_follows_the_root(law: str) -> None:
    """The native support's actuators are found by name: with root "middle" (bodies
    renumbered) every support keeps the tail root's spring-damper and its site's place on
    its link; they come after the pressures, which alone take a control."""
    water = WaterParams(model=law)
    models = [
        compile_model(SnakeParams(), water, MjcfOptions(water="native", root=root))
        for root in ("tail", "middle")
    ]
    m0 = models[0]
    names = [
        m0.actuator(i).name for i in range(m0.nu) if m0.actuator(i).name[:4] in ("supp", "hull")
    ]
    assert len(names) >= 16
    n = 2 * SnakeParams().n_modules
    for m in models:
        assert pressure_count(m) == n and m.nu == n + len(names)
        assert np.all(m.actuator_gainprm[n:, 0] == 0.0)  # no control reaches them
    for name in names:
        a, b = m0.actuator(name), models[1].actuator(name)
        np.testing.assert_array_equal(b.biasprm, a.biasprm, err_msg=name)
        assert a.biasprm[1] < 0.0 and a.biasprm[2] <= 0.0 and a.forcerange[0] == 0.0
        np.testing.assert_allclose(models[1].site(name).pos, m0.site(name).pos, atol=1e-12)
