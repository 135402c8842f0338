"""The pressure lag of SPEC 4c on the reference model: dP/dt = (P_cmd - P) / tau."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from custom_model import scenarios
from custom_model.gaits import Gait
from custom_model.params import SnakeParams, WaterParams
from custom_model.reference import ReferenceModel
from custom_model.scenarios import Scenario
from custom_model.simulate import integrate, simulate
from custom_model.trajectory import Trajectory

TAU = 0.1  # s
STEP = 1.5  # bar, the command held from t = 0


def step_scenario(tau: float, duration: float = 0.5) -> Scenario:
    """Every actuator commanded from P(0) = 0 to STEP bar at t = 0, no water (the lag does not
    depend on the body: the test isolates it)."""
    params = SnakeParams(pressure_time_constant=tau)
    gait = Gait.constant((STEP,) * params.n_actuators)
    q0 = np.zeros(params.n_dof)
    return Scenario(
        "step",
        params,
        WaterParams(model="none"),
        gait,
        duration,
        tuple(q0),
        output_rate=100.0,
        p0=(0.0,) * params.n_actuators,
    )


def test_time_constant_is_validated():
    with pytest.raises(ValueError, match=r"SnakeParams.pressure_time_constant.*\[0, 100\]"):
        SnakeParams(pressure_time_constant=-0.1)
    with pytest.raises(ValueError, match="pressure_time_constant"):
        SnakeParams(pressure_time_constant=math.nan)
    assert SnakeParams().pressure_time_constant == 0.0  # the paper's: no lag


def test_initial_pressures_validated_and_defaulted():
    with pytest.raises(ValueError, match=r"Scenario.p0 must have 6 values"):
        dataclasses.replace(step_scenario(TAU), p0=(0.0,))
    with pytest.raises(ValueError, match=r"Scenario.p0\[2\]"):
        dataclasses.replace(step_scenario(TAU), p0=(0.0, 0.0, 3.5, 0.0, 0.0, 0.0))
    # gait1/gait2 start from the equilibrium at the wave's mean, 1.5 bar on every actuator.
    g1 = scenarios.gait1(duration=1.0)
    np.testing.assert_array_equal(g1.initial_pressures, np.full(6, 1.5))
    assert "p0" not in g1.describe()  # unchanged metadata when p0 is not given


def test_step_response_is_first_order():
    """P(t) = STEP (1 - exp(-t / tau)) to 1 % of the step (BDF at rtol 1e-6 resolves it)."""
    traj = simulate(step_scenario(TAU))
    expected = STEP * (1.0 - np.exp(-traj.t / TAU))
    assert traj.pressure.shape == (len(traj.t), 6)
    np.testing.assert_allclose(traj.pressure, expected[:, None] * np.ones(6), atol=0.01 * STEP)
    np.testing.assert_array_equal(traj.pressure_command, np.full((len(traj.t), 6), STEP))


def test_lag_delays_the_extension():
    """With the lag the actuators extend later than under the instantaneous command: at
    t = tau the pressure has reached 63 %, so the extension is behind (and the same at the
    start: both at rest)."""
    lagged = simulate(step_scenario(TAU, 0.3))
    instant = simulate(step_scenario(0.0, 0.3))
    i = lagged.sample_at(TAU)
    assert lagged.extension[i].mean() < 0.8 * instant.extension[i].mean()
    assert instant.pressure_command is None  # tau = 0: the pressures are the commands


def test_jacobian_matches_finite_differences():
    """The lag's Jacobian blocks (dQ''/dP, dP'/dP) against central differences of rhs."""
    s = scenarios.gait1(SnakeParams(pressure_time_constant=TAU), duration=1.0)
    model = ReferenceModel(s)
    y = model.initial_state()
    y[2 * s.params.n_dof :] += np.linspace(0.1, 0.6, 6)  # P away from the command
    jac = model.jacobian(0.3, y)
    n = s.params.n_dof
    for k in range(2 * n, 2 * n + 6):
        e = np.zeros_like(y)
        e[k] = 1e-4
        fd = (model.rhs(0.3, y + e) - model.rhs(0.3, y - e)) / 2e-4
        np.testing.assert_allclose(jac[:, k], fd, rtol=1e-5, atol=1e-6 * np.abs(fd).max())


def test_states_and_roundtrip(tmp_path):
    sol = integrate(step_scenario(TAU, 0.1))
    assert sol.y.shape[1] == 2 * 12 + 6  # [Q, Q', P]
    traj = sol.model.outputs(sol.t, sol.y)
    back = Trajectory.load(traj.save(tmp_path / "lag.npz"))
    np.testing.assert_array_equal(back.pressure_command, traj.pressure_command)
    np.testing.assert_array_equal(back.pressure, traj.pressure)
