"""Every combination of MuJoCo options and water laws runs or raises at construction.

The product of the option values (``MjcfOptions``' discrete fields, each optional field unset or
set, and the three ``WaterParams.model`` laws) is checked in full at construction: a combination
that would ignore a field or contradict itself raises a ValueError naming both fields, where
``MjcfOptions`` is made or, for the fields that meet the water law, where the model is built
(``acting_water``); every other combination constructs. A seeded sample of the combinations that
construct then runs a short simulation on a small chain: each must run, finite.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from custom_model import WaterParams, scenarios
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.options import INTEGRATORS
from softsnake_mj.water import acting_water, native_coefficients

NATIVE = native_coefficients(WaterParams())
VALUES = {
    "water": ("law", "native"),
    "integrator": INTEGRATORS,
    "actuation": ("fixed", "spatial"),
    "root": ("middle", "tail"),
    "coupling": ("equality", "free"),
    "transient_substeps": (1, 4),
    "transient_time": (None, 0.1),
    "coupling_stiffness": (None, 2.0),
    "native": (None, NATIVE),
}
LAWS = ("points", "volume", "none")
# (the two fields a ValueError names, when the combination asks for it): the contradictions.
RULES = (
    (
        ("MjcfOptions.actuation", "MjcfOptions.integrator"),
        lambda o, law: o["actuation"] == "spatial" and o["integrator"] in ("Euler", "RK4"),
    ),
    (
        ("MjcfOptions.transient_time", "MjcfOptions.transient_substeps"),
        lambda o, law: o["transient_time"] is not None and o["transient_substeps"] == 1,
    ),
    (
        ("MjcfOptions.coupling_stiffness", "MjcfOptions.coupling"),
        lambda o, law: o["coupling_stiffness"] is not None and o["coupling"] == "free",
    ),
    (
        ("MjcfOptions.native", "MjcfOptions.water"),
        lambda o, law: o["native"] is not None and o["water"] != "native",
    ),
    (
        ("MjcfOptions.native", "WaterParams.model"),
        lambda o, law: o["native"] is not None and law != "points",
    ),
    (
        ("MjcfOptions.water", "WaterParams.model"),
        lambda o, law: o["water"] == "native" and law == "none",
    ),
)


def combinations() -> list[tuple[dict, str]]:
    keys = list(VALUES)
    return [
        (dict(zip(keys, values, strict=True)), law)
        for values in itertools.product(*VALUES.values())
        for law in LAWS
    ]


def construct(fields: dict, law: str) -> MjcfOptions:
    """What a build does before compiling: the options, then the water that acts."""
    options = MjcfOptions(**fields)
    acting_water(WaterParams(model=law), options)
    return options


def test_every_combination_constructs_or_names_both_fields() -> None:
    checked = raised = 0
    for fields, law in combinations():
        broken = [names for names, rule in RULES if rule(fields, law)]
        checked += 1
        if not broken:
            construct(fields, law)
            continue
        with pytest.raises(ValueError) as info:
            construct(fields, law)
        message = str(info.value)
        assert any(all(n in message for n in names) for names in broken), (fields, law, message)
        raised += 1
    assert checked == math.prod(len(v) for v in VALUES.values()) * len(LAWS)
    assert 0 < raised < checked


RUN_SAMPLE = 24  # combinations run: a seeded draw of those that construct (~0.1-1 s each)


def _runnable() -> list[tuple[dict, str]]:
    """The sample, with every integrator under every law at least once (RK4's explicit
    damping makes its derived step the smallest: the combination most likely to diverge)."""
    ok = [(f, law) for f, law in combinations() if not any(r(f, law) for _, r in RULES)]
    rng = np.random.default_rng(23)
    picks = set(rng.choice(len(ok), size=RUN_SAMPLE, replace=False).tolist())
    for integrator, law in itertools.product(INTEGRATORS, LAWS):
        if not any(ok[i][0]["integrator"] == integrator and ok[i][1] == law for i in picks):
            picks.add(
                next(i for i, (f, w) in enumerate(ok) if (f["integrator"], w) == (integrator, law))
            )
    return [ok[i] for i in sorted(picks)]


@pytest.mark.parametrize(
    "fields, law", _runnable(), ids=lambda x: x if isinstance(x, str) else "-".join(
        f"{k}={v}" for k, v in x.items() if k != "native" or v is not None
    )
)  # fmt: skip
def test_a_sample_of_the_combinations_runs(fields: dict, law: str) -> None:
    """Two modules of two links, 20 ms from the floating start of gait 1 (from rest in the air
    without water): the derived step and the refined start of the options, finite throughout."""
    options = MjcfOptions(**{**fields, "links_per_module": 2})
    from custom_model import SnakeParams

    params = SnakeParams(n_modules=2)
    water = WaterParams(model=law)
    if law == "none":
        sc = scenarios.drop(params, water, duration=0.02)
    else:
        sc = scenarios.gait1(params, water, duration=0.02)
    traj = simulate(sc, options)
    assert np.all(np.isfinite(traj.com)) and len(traj) >= 1
