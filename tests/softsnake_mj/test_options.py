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
    ],
)
def test_invalid_values_name_the_field(kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=f"MjcfOptions.{field}"):
        MjcfOptions(**kwargs)


def test_valid_extremes() -> None:
    MjcfOptions(links_per_module=2)
    MjcfOptions(links_per_module=32, coupling="free", water="native", timestep=1e-3)
