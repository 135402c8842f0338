"""The compiled "volume" law (custom_model.compiled.hull/volume) against its numpy oracle.

Kernels: the right-hand side, the Jacobian (the volume law's Newton-matrix terms of
``custom_model.hull``) and the Trajectory outputs (slice fields included) equal the numpy ones to
1e-10 relative at random states of 1, 3 and 5 modules with the hull dry, crossing the surface and
fully wet. Studies: gait 1 under "volume" swims at the numpy path's speed. The physics tests of
tests/custom_model/test_volume.py run on the default path, which is now the compiled one
(asserted here for their scenarios).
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

KERNEL_RTOL = 1e-10  # same terms summed in another order: ~1e-13 is typical
VOLUME = WaterParams(model="volume")
# Non-default values of every law parameter the kernels read.
ODD_VOLUME = WaterParams(
    model="volume", surface_z=0.01, density=1020.0, hull_radius=0.017, hull_offset=0.006,
    normal_drag_coefficient=1.4, tangential_drag_coefficient=0.03, heave_damping=35.0,
    roll_damping=0.02, slices_per_module=7,
)  # fmt: skip
ODD_PARAMS = dict(rest_length=0.12, radius=0.015, module_mass=0.13, gravity=9.7)


def assert_close(a, b, what):
    scale = max(np.abs(b).max(), 1e-300)
    err = np.abs(np.asarray(a) - np.asarray(b)).max() / scale
    assert err < KERNEL_RTOL, f"{what}: relative error {err:.2e}"


def models(n, water, odd=False):
    params = SnakeParams(n_modules=n, **(ODD_PARAMS if odd else {}))
    gait = Gait(amplitude=0.4 * params.max_pressure, offset=0.5 * params.max_pressure, omega=1.3)
    s = Scenario("kernels", params, water, gait, 1.0)
    return s, ReferenceModel(s), CompiledModel(s)


def random_state(rng, params, water, where):
    """A moving, bent, tilted state with the hull centres above ("dry"), across ("crossing")
    or below ("wet") the surface; a body of <= 0.6 m stays within 0.4 m of its base."""
    n = params.n_modules
    r = water.hull_radius
    z = {"dry": 0.4, "crossing": rng.uniform(-0.3, 0.3) * r, "wet": -0.4}[where]
    q = np.concatenate(
        [
            [*(rng.normal(size=2) * 0.1), water.surface_z - water.hull_offset + z],
            [rng.uniform(-3, 3), rng.uniform(-0.1, 0.1), rng.uniform(-0.3, 0.3)],
            rng.uniform(-0.6, 0.6, 2 * n) * params.free_extension,
        ]
    )
    return np.concatenate([q, rng.normal(size=q.size) * 0.2])


def check_wetness(area, water, where):
    full = math.pi * water.hull_radius**2
    if where == "dry":
        assert np.all(area == 0.0)
    elif where == "wet":
        np.testing.assert_allclose(area, full, rtol=1e-12)
    else:  # some slices partly wet: the section functions' interior
        assert np.any((area > 0.0) & (area < full))


CASES = [(1, False), (3, False), (3, True), (5, False)]


@pytest.mark.parametrize("where", ["dry", "crossing", "wet"])
@pytest.mark.parametrize("n, odd", CASES)
def test_rhs_jacobian_and_outputs_equal_numpy(n, odd, where):
    water = ODD_VOLUME if odd else VOLUME
    s, ref, comp = models(n, water, odd)
    rng = np.random.default_rng(100 * n + 10 * odd + len(where))
    ys, ts = [], []
    for _ in range(3):
        y = random_state(rng, s.params, water, where)
        t = float(rng.uniform(0, 5))
        assert_close(comp.rhs(t, y), ref.rhs(t, y), "rhs")
        assert_close(comp.jacobian(t, y), ref.jacobian(t, y), "jacobian")
        ys.append(y)
        ts.append(t)
    t, y = np.array(ts), np.array(ys)
    a, b = comp.outputs(t, y), ref.outputs(t, y)
    check_wetness(b.slice_area, water, where)
    for name in ("com", "backbone", "skin", "slice_centre", "slice_force", "slice_length"):
        assert_close(getattr(a, name), getattr(b, name), name)
    if where != "dry":
        assert_close(a.slice_area, b.slice_area, "slice_area")
        assert_close(a.slice_moment, b.slice_moment, "slice_moment")
    np.testing.assert_array_equal(a.slice_area == 0.0, b.slice_area == 0.0)
    np.testing.assert_array_equal(a.skin_force, 0.0)  # the slice law puts no force on points
    np.testing.assert_array_equal(a.submerged, b.submerged)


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


def test_slice_law_kernels_equal_numpy_at_every_depth():
    """The one compiled law (custom_model.compiled.volume, also MuJoCo's) against
    ``volume_forces``/``volume_derivatives`` across the section's branches: dry, at the lower
    edge, partly wet below and above the centre, at the centre, at the upper edge, sunk."""
    from custom_model.compiled.volume import law_coeffs, slice_derivatives, slice_law
    from custom_model.water.volume import volume_derivatives, volume_forces

    water, g = ODD_VOLUME, 9.7
    r = water.hull_radius
    depths = np.array([-1.5, -1.0, -0.999, -0.6, -1e-9, 0.0, 0.3, 0.999, 1.0, 1.5]) * r
    rng = np.random.default_rng(4)
    n = depths.size
    t = rng.normal(size=(n, 3))
    t /= np.linalg.norm(t, axis=1)[:, None]
    c = rng.normal(size=(n, 3))
    c[:, 2] = water.surface_z - depths
    v, omega = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    ds = rng.uniform(0.002, 0.01, n)
    law = law_coeffs(water, g)
    f, m = np.empty((n, 3)), np.empty((n, 3))
    areas = [slice_law(law, c, v, t, omega, ds[i], f, m, i) for i in range(n)]
    ref = volume_forces(c, v, t, omega, ds, water, g)
    np.testing.assert_allclose(areas, ref.area, rtol=1e-12, atol=1e-15 * r * r)
    np.testing.assert_allclose(f, ref.force, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(m, ref.moment, rtol=1e-12, atol=1e-18)
    der = volume_derivatives(c, v, t, omega, ds, water, g)
    names = ("dF_dc", "dF_dv", "dF_dt", "dM_dc", "dM_dt", "dM_domega")
    out, sec, e, de = np.empty((6, 3, 3)), np.empty(10), np.empty((3, 3)), np.empty((3, 3, 3))
    for i in range(n):
        assert slice_derivatives(law, c[i], v[i], t[i], omega[i], ds[i], out, sec, e, de)
        for k, name in enumerate(names):
            expected = getattr(der, name)[i]
            scale = max(np.abs(expected).max(), 1e-300)
            assert np.abs(out[k] - expected).max() <= 1e-12 * scale, (depths[i] / r, name)
