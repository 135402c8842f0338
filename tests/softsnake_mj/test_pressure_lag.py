"""The pressure lag of SPEC 4c on the MuJoCo backend: actuator filter dynamics."""

from __future__ import annotations

import numpy as np
import pytest

from custom_model.gaits import Gait
from custom_model.params import SnakeParams, WaterParams
from custom_model.scenarios import Scenario, gait1
from softsnake_mj.model import compile_model
from softsnake_mj.options import MjcfOptions
from softsnake_mj.simulate import SnakeModel, simulate

TAU = 0.1  # s
STEP = 1.5  # bar


def step_scenario(tau: float, duration: float = 0.5, water: str = "none") -> Scenario:
    """Every actuator commanded from P(0) = 0 to STEP bar at t = 0. Sampled at 30 Hz, a
    multiple of the default step (1/240 s), so that every sample is at its nominal time."""
    params = SnakeParams(pressure_time_constant=tau)
    return Scenario(
        "step",
        params,
        WaterParams(model=water),
        Gait.constant((STEP,) * params.n_actuators),
        duration,
        output_rate=30.0,
        p0=(0.0,) * params.n_actuators,
    )


def test_no_lag_no_actuator_state():
    """tau = 0: plain force actuators (no act); tau > 0 adds one filter state per actuator."""
    model = compile_model(SnakeParams(), WaterParams(), MjcfOptions())
    assert model.na == 0
    lagged = compile_model(SnakeParams(pressure_time_constant=TAU), WaterParams(), MjcfOptions())
    assert lagged.na == 6
    np.testing.assert_allclose(lagged.actuator_dynprm[:, 0], TAU)


@pytest.mark.parametrize(("law", "water"), [("points", "law"), ("none", "none")])
def test_step_response_is_first_order(law, water):
    """act(t) = STEP (1 - exp(-t / tau)) within 1 % of the step."""
    s = step_scenario(TAU, water=law)
    traj = simulate(s, MjcfOptions())
    assert traj.metadata["solver"]["water"] == water
    expected = STEP * (1.0 - np.exp(-traj.t / TAU))
    np.testing.assert_allclose(traj.pressure, expected[:, None] * np.ones(6), atol=0.01 * STEP)
    np.testing.assert_array_equal(traj.pressure_command, np.full((len(traj.t), 6), STEP))


def test_reset_sets_the_initial_pressures():
    """MuJoCo resets act to 0; SnakeModel.reset puts P(0) there (1.5 bar for gait1)."""
    snake = SnakeModel.build(gait1(SnakeParams(pressure_time_constant=TAU), duration=1.0))
    np.testing.assert_array_equal(snake.data.act, np.full(6, 1.5))
    snake.data.act[:] = 0.0
    snake.reset()
    np.testing.assert_array_equal(snake.data.act, np.full(6, 1.5))


def test_lag_matches_reference_body():
    """Both backends carry the same lag: the mean extension of the step run agrees with the
    reference's to the MuJoCo discretisation's level (measured: 0.65 % of the final mean
    extension; bound 2 %), and the lag's own effect is far larger (measured 80x the error)."""
    from custom_model.simulate import simulate as reference

    s = step_scenario(TAU, 0.4)
    mj = simulate(s, MjcfOptions())
    ref = reference(s)
    final = ref.extension[-1].mean()
    err = np.abs(mj.extension.mean(axis=1) - ref.extension.mean(axis=1)).max()
    inst = reference(step_scenario(0.0, 0.4))
    lag_effect = np.abs(inst.extension.mean(axis=1) - ref.extension.mean(axis=1)).max()
    assert err < 0.02 * final
    assert lag_effect > 5 * err
