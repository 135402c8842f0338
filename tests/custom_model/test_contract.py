"""The shared contract modules of custom_model: conventions, skin grid, water registry, errors,
progress, atomic output, run statistics and the swimming measure."""

from __future__ import annotations

import dataclasses
import io
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from custom_model import GAIT1, GAIT2, Gait, SnakeParams, WaterParams
from custom_model.atomic_io import json_default, write_atomic
from custom_model.conventions import (
    actuator_lengths,
    bend_extension,
    cross,
    euler_rate_matrix,
    ramp_envelope,
    wave_pressures,
)
from custom_model.errors import SimulationError, UnsupportedWaterModel
from custom_model.gaits import PAPER_GAITS, paper_gait_by_name
from custom_model.kinematics import EPS, euler_rotation, skin_points
from custom_model.progress import SimulationProgress
from custom_model.skin import keel_rows, ring_sigma, skin_grid
from custom_model.stats import ReferenceStats, RunStats
from custom_model.trajectory import output_times, speed_window, swimming, window_swim
from custom_model.water import (
    WATER_LAWS,
    NoWater,
    PointsLaw,
    check_supported,
    make_water_law,
    supported_models,
)


# -- conventions -----------------------------------------------------------------------------
@pytest.mark.parametrize("gait", [GAIT1, GAIT2, Gait(amplitude=1.0, offset=1.2, omega=2.0)])
def test_wave_pressures_is_the_gait_formula(gait):
    times = np.linspace(0.0, 20.0, 57)
    batch = wave_pressures(times, 3, gait.amplitude, gait.offset, gait.omega, gait.delta)
    assert batch.shape == (57, 6)
    for t, row in zip(times, batch, strict=True):
        one = gait.pressures(float(t), 3)
        np.testing.assert_array_equal(row, one)  # the same arithmetic: bit for bit
    # SPEC 5 written out: P_jk = offset + A sin(omega t + (k-1) pi + (j-1) delta).
    t = 1.7
    expect = [
        gait.offset + gait.amplitude * math.sin(gait.omega * t + k * math.pi + j * gait.delta)
        for j in range(3)
        for k in range(2)
    ]
    np.testing.assert_allclose(gait.pressures(t, 3), expect, rtol=0, atol=1e-14)


def test_ramp_fades_the_wave_in_smoothly():
    T = 4.0
    gait = dataclasses.replace(GAIT1, ramp_time=T)
    # Starts at the mean pressure: no pressure step at t = 0.
    np.testing.assert_array_equal(gait.pressures(0.0, 3), np.full(6, GAIT1.offset))
    # From T on, exactly the paper's wave.
    for t in (T, T + 0.3, 11.0):
        np.testing.assert_array_equal(gait.pressures(t, 3), GAIT1.pressures(t, 3))
    # C1: the envelope and its slope are continuous at 0 and T (slopes 0 at both ends), and it
    # rises monotonically in between.
    h = 1e-6
    e = lambda t: float(ramp_envelope(t, T))  # noqa: E731
    assert e(0.0) == 0.0 and e(T) == 1.0
    for t0 in (0.0, T):
        left = (e(t0) - e(t0 - h)) / h
        right = (e(t0 + h) - e(t0)) / h
        assert abs(left) < 1e-5 and abs(right) < 1e-5
    grid = np.linspace(0.0, T, 401)
    assert np.all(np.diff(ramp_envelope(grid, T)) > 0)
    # The slope peaks at T/2 with 3/(2T), the smoothstep's maximum.
    assert (e(T / 2 + h) - e(T / 2 - h)) / (2 * h) == pytest.approx(1.5 / T, rel=1e-8)
    # Within the bounds of the wave: the gait's range check stays valid.
    p = np.array([gait.pressures(t, 3) for t in grid])
    assert p.min() >= GAIT1.offset - GAIT1.amplitude and p.max() <= GAIT1.offset + 1.5
    with pytest.raises(ValueError, match="Gait.ramp_time"):
        Gait(ramp_time=-1.0)
    with pytest.raises(ValueError, match="Gait.ramp_time fades in the wave only"):
        dataclasses.replace(Gait.constant((1.0,) * 6), ramp_time=1.0)


def test_ramp_time_zero_changes_nothing():
    assert GAIT1.ramp_time == 0.0
    t = np.linspace(0, 5, 11)
    np.testing.assert_array_equal(ramp_envelope(t, 0.0), np.ones(11))


def test_bend_extension_round_trip():
    rng = np.random.default_rng(1)
    l1, l2 = rng.uniform(-0.02, 0.06, (2, 5, 3))
    phi, ext = bend_extension(l1, l2, 0.0125)
    back1, back2 = actuator_lengths(phi, ext, 0.0125)
    np.testing.assert_allclose(back1, l1, rtol=0, atol=1e-17)
    np.testing.assert_allclose(back2, l2, rtol=0, atol=1e-17)
    # Equal extensions: straight; opposite: pure bend of l / r.
    phi, ext = bend_extension(0.01, -0.01, 0.0125)
    assert phi == pytest.approx(0.8) and ext == 0.0


def test_euler_rate_matrix_gives_the_angular_velocity():
    """omega from E must equal the one of the rotation's time derivative, skew(w) = R' R^T."""
    rng = np.random.default_rng(2)
    for _ in range(5):
        ang = rng.uniform(-1.2, 1.2, 3)
        rate = rng.normal(size=3)
        h = 1e-6
        rd = (euler_rotation(*(ang + h * rate)) - euler_rotation(*(ang - h * rate))) / (2 * h)
        skew = rd @ euler_rotation(*ang).T
        w_fd = np.array([skew[2, 1], skew[0, 2], skew[1, 0]])
        np.testing.assert_allclose(euler_rate_matrix(ang[0], ang[1]) @ rate, w_fd, atol=1e-8)
    assert abs(np.linalg.det(euler_rate_matrix(0.3, math.pi / 2))) < 1e-15  # the singularity


def test_cross_is_the_cross_product():
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(2, 4, 7, 3))
    np.testing.assert_allclose(cross(a, b), np.cross(a, b), rtol=0, atol=1e-15)
    np.testing.assert_allclose(cross(a[0, 0], b), np.cross(a[0, 0], b), rtol=0, atol=1e-15)
    w = rng.normal(size=3)
    np.testing.assert_allclose(EPS @ w @ b[0, 0], cross(w, b[0, 0]), atol=1e-15)


# -- skin ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("n_sigma", [3, 4, 7, 10, 12])
def test_keel_rows_are_the_two_lowest_rows(n_sigma):
    water = WaterParams(n_sigma=n_sigma)
    keel = keel_rows(water)
    height = np.sin(ring_sigma(water))
    others = np.delete(height, keel)
    assert keel.size == 2 and height[keel].max() <= others.min() + 1e-15
    # On the straight, level snake they are the two lowest points of every ring.
    params = SnakeParams()
    z = skin_points(np.zeros(params.n_dof), params, water)[:, 2].reshape(-1, n_sigma)
    lowest = np.sort(z, axis=1)[:, :2]
    np.testing.assert_allclose(np.sort(z[:, keel], axis=1), lowest, atol=1e-15)


def test_skin_grid_numbering():
    grid = skin_grid(SnakeParams(), WaterParams())
    assert (grid.n_rings, grid.n_sigma, grid.n_points) == (31, 10, 310)
    np.testing.assert_array_equal(grid.keel, [7, 8])
    assert grid.keel_points.size == 62  # the 62 points the floating snake rests on
    assert np.all(np.isin(grid.keel_points % 10, [7, 8]))
    assert grid.point_ring[grid.keel_points[-1]] == 30


# -- water registry ------------------------------------------------------------------------------
def test_water_laws_cover_every_model():
    from custom_model.params import WATER_MODELS

    assert set(WATER_LAWS) == set(WATER_MODELS)
    for name in supported_models():
        law = make_water_law(WaterParams(model=name))
        assert law.name == name and law.samples == WATER_LAWS[name].samples == "skin"
    assert isinstance(make_water_law(WaterParams(model="none")), NoWater)


def test_unsupported_model_is_the_same_error_on_every_backend():
    supported = ("points", "none")
    messages = []
    for backend in ("reference", "mujoco"):
        with pytest.raises(ValueError) as info:
            check_supported("volume", backend, supported)
        assert isinstance(info.value, NotImplementedError)  # what the reference raised before
        assert info.value.backend == backend and info.value.model == "volume"
        messages.append(str(info.value))
    assert messages[0] == messages[1]
    assert "WaterParams.model='volume'" in messages[0] and "'points' or 'none'" in messages[0]
    check_supported("points", "mujoco", supported)  # a supported model passes


def test_points_law_exposes_its_coefficients():
    water = WaterParams(drag_coefficient=0.8, point_area=2e-4, support_stiffness=50.0)
    law = PointsLaw(water)
    assert law.drag_gain == pytest.approx(0.5 * 0.8 * 1000.0 * 2e-4)
    # A point moving sideways at depth: drag from drag_gain, support from k_w and c_w.
    x = np.array([[0.0, 0.0, -0.01]])
    v = np.array([[0.2, 0.0, -0.1]])
    f = law.forces(x, v).force[0]
    speed = math.hypot(0.2, 0.1)
    drag = -law.drag_gain * speed * v[0]
    support = law.support_stiffness * 0.01 + law.support_damping * 0.1
    np.testing.assert_allclose(f, drag + [0, 0, support], rtol=1e-14)


def test_make_water_law_gives_a_slice_law_only_to_who_feeds_hull_slices():
    """A backend that feeds skin points only is refused the slice law with the one message;
    the hull-slice law needs the robot's gravity for its buoyancy."""
    volume = WaterParams(model="volume")
    assert WATER_LAWS["volume"].samples == "hull"
    with pytest.raises(UnsupportedWaterModel, match="not available on this backend"):
        make_water_law(volume)
    with pytest.raises(ValueError, match="needs gravity"):
        make_water_law(volume, samples=("skin", "hull"))
    law = make_water_law(volume, gravity=9.81, samples=("skin", "hull"))
    assert law.samples == "hull" and law.name == "volume"


# -- errors, progress, atomic output ---------------------------------------------------------
def test_simulation_error_names_the_time():
    err = SimulationError("non-finite state", 1.25)
    assert str(err) == "simulation failed at t = 1.25 s: non-finite state" and err.t == 1.25


def test_progress_in_a_log_writes_plain_lines():
    log = io.StringIO()  # not a terminal
    bar = SimulationProgress(10.0, "reference gait1", True, stream=log)
    for t in np.linspace(0.0, 10.0, 1001):
        bar.update(float(t))
    bar.close()
    text = log.getvalue()
    assert "\r" not in text
    lines = text.splitlines()
    assert 1 <= len(lines) <= 10 and lines[-1].startswith("reference gait1: 100%")
    quiet = io.StringIO()
    off = SimulationProgress(10.0, "x", False, stream=quiet)
    off.update(5.0)
    off.close()
    assert quiet.getvalue() == ""


def test_progress_on_a_terminal_is_a_bar():
    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    tty = Tty()
    bar = SimulationProgress(1.0, "run", True, stream=tty)
    bar.update(0.5)
    bar.close()
    assert "\r" in tty.getvalue()  # tqdm redraws in place on a terminal


def test_write_atomic(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    text = write_atomic(tmp_path / "sub" / "a.txt", "héllo")
    assert text.read_text(encoding="utf-8") == "héllo"
    assert (text.stat().st_mode & 0o777) == 0o666 & ~mask
    raw = write_atomic(tmp_path / "b.bin", b"\x00\x01")
    assert raw.read_bytes() == b"\x00\x01"
    with pytest.raises(TypeError):
        write_atomic(tmp_path / "c", 3)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["a.txt", "b.bin", "sub"]


def test_json_default():
    @dataclasses.dataclass
    class Row:
        a: float

    data = {"x": np.float64(1.5), "n": np.int64(2), "b": np.bool_(True), "arr": np.arange(2)}
    data["row"] = Row(0.5)
    back = json.loads(json.dumps(data, default=json_default))
    assert back == {"x": 1.5, "n": 2, "b": True, "arr": [0, 1], "row": {"a": 0.5}}


# -- stats, gaits, swimming ------------------------------------------------------------------
def test_run_stats():
    s = RunStats(wall_s=2.0, realtime_factor=2.5, n_steps=100, extra={"timestep": 0.001})
    assert s.to_dict() == {"wall_s": 2.0, "realtime_factor": 2.5, "n_steps": 100, "timestep": 0.001}
    r = ReferenceStats(
        wall_s=1.0,
        realtime_factor=5.0,
        method="BDF",
        rtol=1e-6,
        atol=1e-9,
        n_quad=6,
        series_terms=24,
        nfev=10,
        njev=2,
        nlu=3,
    )
    assert "n_steps" not in r.to_dict() and r["nfev"] == 10
    assert list(r.to_dict())[-2:] == ["wall_s", "realtime_factor"]


def test_paper_gaits_lookup():
    assert PAPER_GAITS == {"gait1": GAIT1, "gait2": GAIT2}
    assert paper_gait_by_name("gait2").delta == pytest.approx(math.pi / 3)
    with pytest.raises(ValueError, match="gait1"):
        paper_gait_by_name("gait3")


def test_swimming_of_a_straight_run():
    t = np.arange(0, 301) / 30.0  # 10 s
    heading = 0.4
    com = np.zeros((301, 3))
    com[:, 0] = 0.02 * t * math.cos(heading)
    com[:, 1] = 0.02 * t * math.sin(heading)
    com[:, 2] = 0.01 * np.sin(t)  # vertical motion does not count
    swim = swimming(t, com, period=2.0)
    assert swim.speed == pytest.approx(0.02, rel=1e-12)
    assert swim.heading == pytest.approx(heading, rel=1e-12)
    # the window: the last 2 periods = 4 s, from sample 180 (6 s) to the last (10 s)
    assert speed_window(t, 2.0) == pytest.approx((6.0, 10.0), abs=1e-12)
    assert window_swim(t[180], t[300], com[180], com[300]) == swim
    with pytest.raises(ValueError, match="needs 24.00 s"):
        swimming(t, com, period=12.0)
    with pytest.raises(ValueError, match="finite positive"):
        swimming(t, com, period=math.inf)


def test_swimming_speed_window_is_exactly_two_periods():
    """SPEC 6: a swimmer's CoM x(t) = v t + A sin(omega t) (the steady swimming speed v and
    the body's oscillation at the gait frequency), sampled at 30 Hz over 3 periods T: the
    window [T, 3 T] holds two whole periods, so the oscillation cancels and the speed is v.
    The window's ends fall between samples (3 T up to one sample beyond the last one); their
    cubic interpolation errs by at most dt^4 times the fourth derivative A omega^4 |sin|, and
    |sin| <= 3 omega dt within 3 samples of a boundary: 6e-11 m at each end, 5e-10 of the
    0.27 m swum in all, so 1e-9.

    The nearest-sample window of the last 2 T before the last sample (the rule this replaces)
    misses the period boundaries by a fraction of a sample at each end: here it starts 0.28
    of a sample after T and ends 0.16 before 3 T, so it keeps A omega 0.44 dt of the
    oscillation, 2.9e-4 of v; asserted > 1e-4, so only the exact window passes."""
    v, amplitude, omega = 0.012, 0.01, 0.55  # m/s, m, rad/s
    period = 2 * math.pi / omega
    t = output_times(3 * period, 30.0)
    com = np.zeros((t.size, 3))
    com[:, 0] = v * t + amplitude * np.sin(omega * t)
    assert t[-1] < 3 * period and (period * 30) % 1 > 0.25  # both ends between samples
    start, end = speed_window(t, period)
    assert (start, end) == pytest.approx((period, 3 * period), rel=1e-12)
    assert swimming(t, com, period).speed == pytest.approx(v, rel=1e-9)
    i0 = int(np.argmin(np.abs(t - (t[-1] - 2 * period))))  # the nearest-sample window
    nearest = np.hypot(*(com[-1, :2] - com[i0, :2])) / (t[-1] - t[i0])
    assert abs(nearest - v) > 1e-4 * v


def test_contract_modules_do_not_import_the_solver():
    code = (
        "import sys\n"
        "import custom_model.errors, custom_model.progress, custom_model.atomic_io\n"
        "import custom_model.conventions, custom_model.skin, custom_model.water\n"
        "import custom_model.stats\n"
        "assert 'scipy.integrate' not in sys.modules, 'scipy.integrate imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
