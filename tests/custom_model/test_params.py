"""Every invalid input is a ValueError that names the field and its allowed range."""

import dataclasses
import math

import numpy as np
import pytest

from custom_model import Gait, Scenario, SnakeParams, WaterParams, scenarios
from custom_model.params import LAW_FIELDS, WATER_MODELS


@pytest.mark.parametrize(
    ("field", "value", "needle"),
    [
        ("n_modules", 0, "SnakeParams.n_modules"),
        ("n_modules", 2.5, "SnakeParams.n_modules"),
        ("rest_length", -0.1, "SnakeParams.rest_length"),
        ("radius", 0.0, "SnakeParams.radius"),
        ("module_mass", float("nan"), "SnakeParams.module_mass"),
        ("stiffness", -1.0, "SnakeParams.stiffness"),
        ("damping", -1.0, "SnakeParams.damping"),
        ("max_pressure", 0.0, "SnakeParams.max_pressure"),
        ("free_extension", 1.0, "SnakeParams.free_extension"),
        ("gravity", float("inf"), "SnakeParams.gravity"),
    ],
)
def test_snake_params_errors_name_the_field(field, value, needle):
    with pytest.raises(ValueError, match=needle) as info:
        SnakeParams(**{field: value})
    assert "[" in str(info.value) or "(" in str(info.value)  # the allowed range is given


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("density", -1.0),
        ("drag_coefficient", float("nan")),
        ("point_area", -1e-4),
        ("xi_points_per_module", 0),
        ("n_sigma", 2),
        ("support_stiffness", -1.0),
        ("support_damping", -1.0),
        ("model", "soup"),
    ],
)
def test_water_params_errors_name_the_field(field, value):
    with pytest.raises(ValueError, match=f"WaterParams.{field}"):
        WaterParams(**{field: value})


def test_defaults_are_the_papers():
    p = SnakeParams()
    assert p.n_dof == 12 and p.n_actuators == 6
    assert p.pressure_gain == pytest.approx(1900 * 0.065 / 3)  # 41.17 N/bar (SPEC 1)
    assert p.weight == pytest.approx(2.943)
    assert WaterParams().n_points(3) == 310


def test_gait_pressures_outside_range_are_errors():
    with pytest.raises(ValueError, match=r"\[0, 3\] bar"):
        Scenario("x", gait=Gait(amplitude=2.0, offset=1.5))  # reaches -0.5 and 3.5 bar
    with pytest.raises(ValueError, match="P12 = 4 bar"):
        Gait.constant([0, 4, 0, 0, 0, 0]).pressures(0.0, 3, 3.0)
    with pytest.raises(ValueError, match="6 actuators"):
        Gait.constant([1.0, 1.0]).pressures(0.0, 3, 3.0)
    bad = Gait.from_function(lambda t: [0.0] * 5 + [3.0 + t])
    with pytest.raises(ValueError, match="outside the allowed range"):
        Scenario("x", gait=bad, duration=1.0)
    with pytest.raises(ValueError, match="non-finite"):
        Gait.from_function(lambda t: [math.nan] * 6).pressures(0.0, 3, 3.0)
    with pytest.raises(ValueError, match="Gait.amplitude"):
        Gait(amplitude=-1.0)


def test_paper_wave():
    """P_jk = 1.5 (1 + sin(t/2 + (k-1) pi + (j-1) delta)) (the paper's eq. 4, 5)."""
    g = scenarios.gait1().gait
    t = 1.3
    expected = [
        1.5 * (1 + math.sin(0.5 * t + k * math.pi + j * math.pi / 8))
        for j in range(3)
        for k in range(2)
    ]
    np.testing.assert_allclose(g.pressures(t, 3, 3.0), expected, rtol=0, atol=1e-14)
    assert g.period == pytest.approx(4 * math.pi)


def test_scenario_validation():
    with pytest.raises(ValueError, match="Scenario.q0 must have 12 values"):
        Scenario("x", q0=(0.0,) * 3)
    with pytest.raises(ValueError, match="Scenario.duration"):
        Scenario("x", duration=0.0)
    with pytest.raises(ValueError, match="Euler singularity"):
        Scenario("x", q0=(0, 0, 0, 0, math.pi / 2) + (0.0,) * 7)
    with pytest.raises(ValueError, match="unknown scenario"):
        scenarios.by_name("swim")
    s = dataclasses.replace(scenarios.drop(), duration=1.0)  # dataclasses.replace makes variants
    assert s.duration == 1.0 and s.q0[2] == pytest.approx(0.30)


def _away_from_default(name):
    """A valid value of the WaterParams field ``name`` other than its default."""
    default = getattr(WaterParams(), name)
    return default + 1 if isinstance(default, int) else 0.5 * default


LAW_FIELD_CASES = [
    (law, name, model)
    for law, names in LAW_FIELDS.items()
    for name in names
    for model in WATER_MODELS
    if model != law
]


def test_every_law_with_fields_is_tested():
    assert {law for law, _, _ in LAW_FIELD_CASES} == {k for k, v in LAW_FIELDS.items() if v}
    assert set(LAW_FIELDS) == set(WATER_MODELS)


@pytest.mark.parametrize(("law", "name", "model"), LAW_FIELD_CASES)
def test_water_params_reject_a_field_of_another_law(law, name, model):
    """A field only ``law`` reads, set away from its default under another model (which
    would ignore it), is an error naming the field and WaterParams.model; under its own law
    the same value is accepted."""
    value = _away_from_default(name)
    assert WaterParams(model=law, **{name: value}).model == law
    with pytest.raises(ValueError, match=f"WaterParams.{name}=") as info:
        WaterParams(model=model, **{name: value})
    assert f"WaterParams.model={model!r}" in str(info.value)
    assert WaterParams(model=model, **{name: getattr(WaterParams(), name)}).model == model
