"""MjcfOptions validation: every invalid value is a ValueError naming its field and range."""

import pytest

from softsnake_mj import MjcfOptions


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"links_per_module": 1}, "links_per_module"),
        ({"links_per_module": 33}, "links_per_module"),
        ({"links_per_module": 4.0}, "links_per_module"),
        ({"coupling": "rigid"}, "coupling"),
        ({"water": "volume"}, "water"),
        ({"timestep": 0.0}, "timestep"),
        ({"timestep": float("nan")}, "timestep"),
        ({"integrator": "leapfrog"}, "integrator"),
        ({"law_path": "numba"}, "law_path"),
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


def test_valid_extremes() -> None:
    MjcfOptions(links_per_module=2)
    MjcfOptions(links_per_module=32, coupling="free", water="native", timestep=1e-3)


def test_option_sets_are_valid_and_take_overrides() -> None:
    from custom_model import SnakeParams, WaterParams
    from softsnake_mj.model import derive_timestep

    fast, accurate = MjcfOptions.fast(), MjcfOptions.accurate()
    assert fast.links_per_module < accurate.links_per_module
    assert accurate.coupling_stiffness > MjcfOptions().coupling_stiffness
    # the stiffer coupling lowers the stability limit: the derived step follows it down
    p, w = SnakeParams(), WaterParams()
    assert derive_timestep(p, w, accurate) < derive_timestep(p, w, MjcfOptions()) < fast.timestep
    assert MjcfOptions.fast(water="native").water == "native"
    with pytest.raises(ValueError, match="MjcfOptions.root"):
        MjcfOptions.fast(root="head")


def test_legacy_options_are_the_mechanism_before_issue_12() -> None:
    """MjcfOptions.legacy(): the defaults the envelope replaced, overridable field by field."""
    o = MjcfOptions.legacy(water="native")
    assert (o.links_per_module, o.actuation, o.integrator, o.root, o.transient_substeps) == (
        5,
        "spatial",
        "implicitfast",
        "tail",
        1,
    )
    assert o.water == "native" and MjcfOptions.legacy(links_per_module=8).links_per_module == 8
