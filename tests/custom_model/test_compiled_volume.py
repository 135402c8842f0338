"""The compiled "volume" law on the compiled path (custom_model.compiled.hull/volume_law).

The kernels' right-hand side, Jacobian, outputs and slice law against the numpy oracle (every
depth of the section, random states dry, crossing and wet) are tests/test_conformance.py's;
here: the volume law runs compiled by default (the physics tests of
tests/custom_model/test_volume.py run on that path), a vertical slice is the numpy path's
error, and gait 1 under "volume" swims at the numpy path's speed.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from custom_model import Gait, Scenario, SnakeParams, SolverOptions, WaterParams, scenarios
from custom_model.compiled import CompiledModel, integrate_compiled, supported
from custom_model.errors import SimulationError
from custom_model.reference import ReferenceModel
from custom_model.simulate import integrate

VOLUME = WaterParams(model="volume")


def models(n, water):
    params = SnakeParams(n_modules=n)
    gait = Gait(amplitude=0.4 * params.max_pressure, offset=0.5 * params.max_pressure, omega=1.3)
    s = Scenario("kernels", params, water, gait, 1.0)
    return s, ReferenceModel(s), CompiledModel(s)


def test_the_volume_law_runs_compiled_by_default():
    """No fallback: the scenarios of test_volume.py (drop, a float, the gait studies) take the
    compiled path."""
    for s in (
        scenarios.drop(water=VOLUME, duration=0.2),
        scenarios.gait1(water=VOLUME, duration=0.2),
        Scenario("float", SnakeParams(), VOLUME, Gait.constant((0.0,) * 6), 0.2),
    ):
        assert supported(s, SolverOptions()) is None
        assert integrate(s).stats.extra["path"] == "compiled"


def vertical_state():
    """A 1-module state whose last hull slice's tangent stands exactly vertical while the base
    pitch stays inside the Euler envelope: rolled by pi/2 the module bends in the vertical
    plane (t_y ~ 1e-17), and the pitch is the root of the tangent's x component (numpy)."""
    s, ref, _ = models(1, VOLUME)
    dyn = ref.dyn
    r = s.params.radius

    def pose(beta):
        q = np.zeros(s.params.n_dof)
        q[4], q[5], q[6], q[7] = beta, 0.5 * math.pi, r, -r  # phi = 1 rad over the module
        return q

    def tangent_x(beta):
        slices = dyn.hull_part(dyn.kin.evaluate(pose(beta), np.zeros(s.params.n_dof)))
        return slices.R[-1, 0, 2]

    grid = np.linspace(-1.5, 1.5, 61)
    values = [tangent_x(b) for b in grid]
    k = next(i for i in range(60) if values[i] * values[i + 1] < 0)
    beta = brentq(tangent_x, grid[k], grid[k + 1], xtol=1e-15)
    assert abs(math.cos(beta)) > 0.1  # the base is far from its own singularity
    return s, ref, np.concatenate([pose(beta), np.zeros(s.params.n_dof)])


def test_a_vertical_slice_is_the_numpy_paths_error():
    s, ref, y = vertical_state()
    comp = CompiledModel(s)
    messages = []
    for model in (ref, comp):
        for call in (model.rhs, model.jacobian):
            with pytest.raises(
                SimulationError, match="slice 19 of the hull stands vertically"
            ) as info:
                call(0.25, y)
            assert info.value.t == 0.25
            messages.append(str(info.value))
    assert len(set(m.split("(|t x z|")[0] for m in messages)) == 1


@pytest.mark.slow
def test_gait1_volume_speed_and_path_equal_numpy():
    """3 periods of gait 1 under "volume": speed within 1e-3 relative, CoM path within 1e-4
    body lengths (two correct rtol-1e-6 integrations that round differently differ by this
    order; a wrong term changes the speed by percents)."""
    s = scenarios.gait1(water=VOLUME)
    a = integrate_compiled(s)
    b = integrate(s, SolverOptions(path="numpy"))
    ta, tb = a.model.outputs(a.t, a.y), b.model.outputs(b.t, b.y)
    va, vb = ta.swimming_speed(s.gait.period), tb.swimming_speed(s.gait.period)
    assert abs(va - vb) <= 1e-3 * abs(vb)
    body = s.params.n_modules * s.params.rest_length
    assert np.abs(ta.com - tb.com).max() < 1e-4 * body
