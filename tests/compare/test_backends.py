"""``compare.backends``: the one table of backends; every backend runs or refuses every
``WaterParams.model`` alike."""

from __future__ import annotations

import dataclasses

import pytest

from compare import backends
from custom_model import scenarios
from custom_model.errors import UnsupportedWaterModel
from custom_model.params import WATER_MODELS
from softsnake_mj import MjcfOptions


def _runs():
    """(label, backend name, options) for every backend and MuJoCo water mode of the table."""
    for name, backend in backends.BACKENDS.items():
        if not backend.takes_options:
            yield name, name, None
        for water in backend.waters:
            yield f"{name}/{water}", name, MjcfOptions(water=water)


@pytest.mark.compiles_kernels  # its first run compiles the reference's and the law path's kernels
@pytest.mark.parametrize("model", WATER_MODELS)
def test_every_backend_runs_or_refuses_a_water_model_alike(model):
    """A 0.05 s drop with ``WaterParams(model=...)`` on every row of the table: each run
    either gives a trajectory of that backend or raises UnsupportedWaterModel, and every
    refusal of the same model reads the same (the message names the model, not the backend).
    MuJoCo's native water approximates a law: with no water ("none") it is a contradiction of
    the options, a ValueError naming both fields."""
    base = scenarios.by_name("drop", 0.05)
    scenario = dataclasses.replace(base, water=dataclasses.replace(base.water, model=model))
    refusals = {}
    for label, name, options in _runs():
        if model == "none" and options is not None and options.water == "native":
            # no law to approximate: the options contradict the water, not a refusal
            with pytest.raises(ValueError) as info:
                backends.run(name, scenario, options)
            assert not isinstance(info.value, UnsupportedWaterModel), label
            text = str(info.value)
            assert "MjcfOptions.water='native'" in text and "WaterParams.model='none'" in text
            continue
        try:
            traj = backends.run(name, scenario, options)
        except UnsupportedWaterModel as exc:
            refusals[label] = str(exc)
        else:
            assert traj.backend == name and len(traj) == 2, label
    assert len(set(refusals.values())) <= 1, refusals
    for text in refusals.values():
        assert repr(model) in text


def test_unknown_backend_and_misplaced_options_are_clear_errors():
    assert backends.BACKEND_NAMES == ("reference", "mujoco")
    with pytest.raises(ValueError, match=r"unknown backend 'bullet'; choose one of \('reference'"):
        backends.run("bullet", scenarios.drop())
    with pytest.raises(ValueError, match="the reference backend takes no MjcfOptions"):
        backends.run("reference", scenarios.drop(), MjcfOptions())
