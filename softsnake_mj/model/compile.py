"""Public entry points: MJCF text of the robot and its scene, and the compiled model.

``build_mjcf`` gives one self-contained file (the scene wrapping the robot), ``robot_mjcf`` and
``scene_mjcf`` the pair the committed ``models/`` hold (the scene includes the robot's file, as
in MuJoCo Menagerie), and :func:`compile_model` the ``MjModel`` that both the simulator and the
dm_control physics step.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco

from custom_model.params import GroundParams, SnakeParams, WaterParams

from ..law import tables
from ..options import MjcfOptions
from ..water.mode import acting_water
from .assemble import model_tree, native_water
from .controls import pressure_count
from .robot import robot_tree
from .scene import SceneStyle, scene_tree
from .timestep import derive_timestep
from .xmlfmt import to_text

MODELS_DIR = Path(__file__).resolve().parent.parent.parent / "models"
COMMITTED_WATERS = {"points": "law", "native": "native"}  # file name -> MjcfOptions.water


def resolve(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions,
    ground: GroundParams | None = None,
) -> float:
    """The step [s]: ``options.timestep`` or :func:`derive_timestep`."""
    return options.timestep or derive_timestep(params, water, options, ground)


def build_mjcf(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions | None = None,
    *,
    ground: GroundParams | None = None,
) -> str:
    """Self-contained MJCF text of the snake in its scene (``docs/mujoco.md``).

    Args:
        params, water: the reference's robot and water (SI units, pressure in bar).
        options: discretisation, coupling, water model, timestep, integrator.
        ground: the ground (SPEC 4d) or None.

    Returns:
        The XML, loadable by ``mujoco.MjModel.from_xml_string`` and ``dm_control.mjcf``.
    """
    options = options or MjcfOptions()
    dt = resolve(params, water, options, ground)
    return to_text(model_tree(params, water, options, dt, ground=ground))


def robot_mjcf(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions | None = None,
    *,
    marker_group: int | None = None,
) -> str:
    """MJCF text of the robot alone (what a scene includes)."""
    options = options or MjcfOptions()
    dt = resolve(params, water, options)
    native = native_water(params, water, options)
    return to_text(robot_tree(params, water, options, dt, native, marker_group=marker_group))


def scene_mjcf(
    robot_file: str, water: WaterParams, mode: str, style: SceneStyle | None = None
) -> str:
    """MJCF text of a scene that includes ``robot_file`` (relative to the scene's folder)."""
    return to_text(scene_tree(robot_file, water, mode, style))


def strip_added_mass(model: mujoco.MjModel) -> None:
    """Zero the virtual mass and inertia of the ellipsoid fluid geoms of a compiled model.

    MuJoCo gives every ellipsoid fluid geom the added mass of its shape (~1e-6 kg for the
    drag needles, ``geom_fluid[:, 6:12]``; MJCF cannot set it). The points law has none,
    and without it the step is cheaper (``docs/mujoco.md``, "Water models"). The committed
    MJCF keeps MuJoCo's values: a model compiled from those files differs by this added mass.
    """
    ellipsoid = model.geom_fluid[:, 0] > 0
    model.geom_fluid[ellipsoid, 6:12] = 0.0


def prepare(model: mujoco.MjModel) -> mujoco.MjModel:
    """What every stepped model gets after compilation: the law's tables resolved against
    its bodies and joints (``softsnake_mj.law.tables.resolve``: a model whose law acts steps
    only once they are), no added mass, no autoreset (divergence must stop the run with its
    time, not silently restart it from qpos0) and, under the native water, dense Jacobians:
    it has no constraint rows (its support is actuators), and MuJoCo's dense path is then the
    cheaper one (measured 0-5 % a step on the points' native model, 5-9 % on the volume's).
    Not in the MJCF: MuJoCo Warp takes sparse Jacobians only beyond 60 dofs
    (``softsnake_mj.warp`` resets it)."""
    found = tables.find(model)
    if found is not None:
        tables.resolve(model, found)
    strip_added_mass(model)
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET
    if pressure_count(model) < model.nu:  # the native support's actuators
        model.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
    return model


def compile_model(
    params: SnakeParams,
    water: WaterParams,
    options: MjcfOptions | None = None,
    *,
    ground: GroundParams | None = None,
) -> mujoco.MjModel:
    """The stepped ``MjModel`` of :func:`build_mjcf`, prepared by :func:`prepare`."""
    text = build_mjcf(params, water, options, ground=ground)
    return prepare(mujoco.MjModel.from_xml_string(text))


def model_paths(water_model: str, folder: Path = MODELS_DIR) -> tuple[Path, Path]:
    """The committed robot and scene files of one water model."""
    return folder / f"soft_snake_{water_model}.xml", folder / f"scene_{water_model}.xml"


def default_models() -> dict[str, str]:
    """The committed files, name -> text: default parameters and options, the points law
    executed both ways (the law at every step, "points", and the native water), each as a
    robot file and a scene that includes it. The law's file carries its tables (a custom
    numeric): stepped with ``softsnake_mj`` imported and the model prepared
    (:func:`prepare`), the law acts; in any other MuJoCo the file loads and has no water."""
    files = {}
    params, water = SnakeParams(), WaterParams()
    for name, w in COMMITTED_WATERS.items():
        robot, scene = model_paths(name)
        files[robot.name] = robot_mjcf(params, water, MjcfOptions(water=w))
        files[scene.name] = scene_mjcf(robot.name, water, acting_water(water, MjcfOptions(water=w)))
    return files


def main(argv: list[str] | None = None) -> None:
    """``python -m softsnake_mj --write models/``: regenerate the committed MJCF."""
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--write", type=Path, default=MODELS_DIR, help="output folder")
    args = parser.parse_args(argv)
    args.write.mkdir(parents=True, exist_ok=True)
    for name, text in default_models().items():
        path = args.write / name
        path.write_text(text)
        print(f"wrote {path}")
