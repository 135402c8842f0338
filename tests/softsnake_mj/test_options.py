"""MjcfOptions validation: every invalid value is a ValueError naming its field and range, and
every combination that would be ignored or contradict names both fields."""

import dataclasses

import pytest

from custom_model import GAIT1, Scenario, SnakeParams, WaterParams
from custom_model.scenarios import gait_scenario
from softsnake_mj import MjcfOptions, native_coefficients
from softsnake_mj.water import acting_water


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"links_per_module": 1}, "links_per_module"),
        ({"links_per_module": 33}, "links_per_module"),
        ({"links_per_module": 4.0}, "links_per_module"),
        ({"coupling": "rigid"}, "coupling"),
        ({"water": "volume"}, "water"),
        ({"water": "none"}, "water"),
        ({"timestep": 0.0}, "timestep"),
        ({"timestep": float("nan")}, "timestep"),
        ({"integrator": "leapfrog"}, "integrator"),
        ({"actuation": "muscle"}, "actuation"),
        ({"root": "head"}, "root"),
        ({"transient_substeps": 0}, "transient_substeps"),
        ({"transient_substeps": 2.0}, "transient_substeps"),
        ({"transient_time": -0.1}, "transient_time"),
        ({"coupling_stiffness": 0.0}, "coupling_stiffness"),
        ({"coupling_stiffness": float("inf")}, "coupling_stiffness"),
        ({"coupling_stiffness": True}, "coupling_stiffness"),
    ],
)
def test_invalid_values_name_the_field(kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=f"MjcfOptions.{field}"):
        MjcfOptions(**kwargs)


def test_the_plain_mechanism_is_a_set_of_fields() -> None:
    """The benchmarks' plain mechanism (5 links, spatial tendons, implicitfast, the tail root,
    no refined start) is spelled with fields alone: transient_substeps=1 with the default
    transient_time (None) does not contradict, and the stepper then plans no refined start."""
    from softsnake_mj.simulate import SnakeModel

    o = MjcfOptions(
        links_per_module=5, actuation="spatial", integrator="implicitfast", root="tail",
        transient_substeps=1,
    )  # fmt: skip
    snake = SnakeModel.build(gait_scenario("g", GAIT1, SnakeParams(), WaterParams(), 0.1), o)
    assert snake.stepper.transient_steps() == 0
    assert [(p.steps, p.substeps) for p in snake.stepper.plan(10)] == [(10, 1)]
    refined = SnakeModel.build(snake.scenario, MjcfOptions(links_per_module=5))
    dt = refined.model.opt.timestep
    assert refined.stepper.transient_steps() == round(0.25 / dt)  # the default 0.25 s


def test_valid_extremes() -> None:
    MjcfOptions(links_per_module=2)
    MjcfOptions(links_per_module=32, coupling="free", water="native", timestep=1e-3)
    MjcfOptions(transient_time=0.0, transient_substeps=2)
    MjcfOptions(coupling_stiffness=100.0)
    MjcfOptions(integrator="RK4")  # whole steps: the law's damping scaled, not split
    MjcfOptions(actuation="spatial", integrator="implicit")


def test_defaults_of_the_optional_fields() -> None:
    """transient_time and coupling_stiffness default to None; their effective values are the
    0.25 s refined start and the unscaled coupling."""
    o = MjcfOptions()
    assert o.transient_time is None and o.coupling_stiffness is None
    assert o.refine_time == 0.25 and o.coupling_scale == 1.0
    given = MjcfOptions(transient_time=0.5, coupling_stiffness=3.0)
    assert given.refine_time == 0.5 and given.coupling_scale == 3.0


def test_option_sets_are_valid_and_take_overrides() -> None:
    from softsnake_mj.model import derive_timestep

    fast, accurate = MjcfOptions.fast(), MjcfOptions.accurate()
    assert fast.links_per_module < accurate.links_per_module
    assert accurate.coupling_scale > MjcfOptions().coupling_scale
    # the stiffer coupling lowers the stability limit: the derived step follows it down
    p, w = SnakeParams(), WaterParams()
    assert derive_timestep(p, w, accurate) < derive_timestep(p, w, MjcfOptions()) < fast.timestep
    assert MjcfOptions.fast(water="native").water == "native"
    with pytest.raises(ValueError, match="MjcfOptions.root"):
        MjcfOptions.fast(root="head")


def test_the_old_law_water_name_warns_and_maps_to_law() -> None:
    """``water="points"``, the name the law water had, is "law" with a DeprecationWarning."""
    with pytest.warns(DeprecationWarning, match="water='law'"):
        o = MjcfOptions(water="points")
    assert o.water == "law" and o == MjcfOptions()


def test_no_water_is_the_laws_none() -> None:
    """``MjcfOptions(water="none")`` raises pointing at WaterParams(model="none"); that law
    with the "law" water acts as no water."""
    with pytest.raises(ValueError, match=r"WaterParams\(model='none'\)"):
        MjcfOptions(water="none")
    assert acting_water(WaterParams(model="none"), MjcfOptions()) == "none"


def _raises_naming(fields: tuple[str, str], make) -> None:  # noqa: ANN001
    with pytest.raises(ValueError) as info:
        make()
    message = str(info.value)
    for field in fields:
        assert field in message, (field, message)


@pytest.mark.parametrize(
    ("fields", "kwargs"),
    [
        (
            ("MjcfOptions.transient_time", "MjcfOptions.transient_substeps"),
            {"transient_time": 0.5, "transient_substeps": 1},
        ),
        (
            ("MjcfOptions.coupling_stiffness", "MjcfOptions.coupling"),
            {"coupling_stiffness": 2.0, "coupling": "free"},
        ),
        (
            ("MjcfOptions.native", "MjcfOptions.water"),
            {"native": native_coefficients(WaterParams()), "water": "law"},
        ),
        (
            ("MjcfOptions.actuation", "MjcfOptions.integrator"),
            {"actuation": "spatial", "integrator": "Euler"},
        ),
        (
            ("MjcfOptions.actuation", "MjcfOptions.integrator"),
            {"actuation": "spatial", "integrator": "RK4"},
        ),
    ],
    ids=[
        "transient_time-without-substeps",
        "stiffness-without-coupling",
        "native-law",
        "spatial-euler",
        "spatial-rk4",
    ],  # fmt: skip
)
def test_contradicting_options_name_both_fields(fields: tuple[str, str], kwargs: dict) -> None:
    _raises_naming(fields, lambda: MjcfOptions(**kwargs))


def test_the_native_water_of_no_law_names_both_fields() -> None:
    """MjcfOptions.water="native" approximates a law: with WaterParams(model="none") it raises
    where the water meets the options (acting_water, hence every model builder)."""
    from softsnake_mj import build_mjcf, simulate

    none = WaterParams(model="none")
    native = MjcfOptions(water="native")
    fields = ("MjcfOptions.water", "WaterParams.model")
    _raises_naming(fields, lambda: acting_water(none, native))
    _raises_naming(fields, lambda: build_mjcf(SnakeParams(), none, native))
    p = SnakeParams()
    scenario = Scenario("g", p, none, GAIT1, 0.1, (0.0, 0.0, 0.1) + (0.0,) * (p.n_dof - 3))
    _raises_naming(fields, lambda: simulate(scenario, native))


def test_native_coefficients_of_another_law_name_both_fields() -> None:
    """The native coefficients are the points law's: with the volume law they contradict."""
    options = MjcfOptions(water="native", native=native_coefficients(WaterParams()))
    fields = ("MjcfOptions.native", "WaterParams.model")
    _raises_naming(fields, lambda: acting_water(WaterParams(model="volume"), options))


def test_replace_revalidates() -> None:
    """dataclasses.replace builds a new MjcfOptions: a contradiction introduced by a
    replacement raises too."""
    with pytest.raises(ValueError, match="MjcfOptions.transient_time"):
        dataclasses.replace(MjcfOptions(transient_time=0.5), transient_substeps=1)
