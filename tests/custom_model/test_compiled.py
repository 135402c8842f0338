"""The compiled path (custom_model.compiled): what it runs, and the physics on its integrator.

The kernels' right-hand side, Jacobian and outputs against the numpy oracle at random states are
tests/test_conformance.py's; here: the options and gaits that reach the kernels, the scenarios
and options the path refuses (and "auto" runs on numpy), the invariants of
tests/custom_model/test_dynamics.py on the compiled integrator, its steps and errors against
the numpy run's, gait 1 and gait 2 at the numpy path's speed, and numba's on-disk cache.
"""

import dataclasses
import functools
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from custom_model import Gait, Scenario, SnakeParams, SolverOptions, WaterParams, scenarios
from custom_model.compiled import (
    CompiledModel,
    cache,
    dynamics,
    integrate_compiled,
    model,
    supported,
    warm_up,
)
from custom_model.errors import SimulationError
from custom_model.kinematics import closed_form_arc, euler_rotation
from custom_model.reference import ReferenceModel
from custom_model.simulate import integrate, simulate

ROOT = Path(__file__).resolve().parents[2]
DRY = WaterParams(model="none")
TIGHT = SolverOptions(rtol=1e-10, atol=1e-12)
KERNEL_RTOL = 1e-10  # both paths sum the same terms in another order: ~1e-13 is typical


def wet_state(rng, params, water):
    """A random state with the body across the surface: some points wet, some dry."""
    n = params.n_modules
    q = np.concatenate(
        [
            [*(rng.normal(size=2) * 0.1), water.surface_z + rng.uniform(-0.5, 0.5) * params.radius],
            rng.uniform(-0.25, 0.25, 3),
            rng.uniform(-0.6, 0.6, 2 * n) * params.free_extension,
        ]
    )
    return np.concatenate([q, rng.normal(size=q.size) * 0.2])


def assert_close(a, b, what):
    scale = max(np.abs(b).max(), 1e-300)
    err = np.abs(np.asarray(a) - np.asarray(b)).max() / scale
    assert err < KERNEL_RTOL, f"{what}: relative error {err:.2e}"


def models(n, law):
    params = SnakeParams(n_modules=n)
    water = WaterParams(model=law)
    amp = 0.4 * params.max_pressure
    gait = Gait(amplitude=amp, offset=0.5 * params.max_pressure, omega=1.3, delta=0.7)
    s = Scenario("kernels", params, water, gait, 1.0)
    return s, ReferenceModel(s), CompiledModel(s)


# Non-default values of every body parameter the kernels read.
ODD_PARAMS = dict(
    rest_length=0.12, radius=0.015, module_mass=0.13, stiffness=1500.0, damping=60.0,
    max_pressure=2.5, free_extension=0.05, gravity=9.7,
)  # fmt: skip


@pytest.mark.parametrize("n, odd", [(1, False), (2, True), (5, False), (5, True)])
def test_kinematics_dynamics_and_outputs_equal_numpy(n, odd):
    """The kernels' part that is not a water law (tests/test_conformance.py has the laws):
    with no water, the right-hand side, the Jacobian and every kinematic output (com, head,
    tail, backbone, bend, extension, skin) at random moving states equal the numpy model's,
    for module counts and body parameters the conformance table does not run."""
    params = SnakeParams(n_modules=n, **(ODD_PARAMS if odd else {}))
    amp = 0.4 * params.max_pressure
    gait = Gait(amplitude=amp, offset=0.5 * params.max_pressure, omega=1.3, delta=0.7)
    s = Scenario("kernels", params, DRY, gait, 1.0)
    ref, comp = ReferenceModel(s), CompiledModel(s)
    rng = np.random.default_rng(10 * n + odd)
    ys = np.array([wet_state(rng, params, WaterParams()) for _ in range(4)])
    t = rng.uniform(0, 5, 4)
    for ti, y in zip(t, ys, strict=True):
        assert_close(comp.rhs(ti, y), ref.rhs(ti, y), "rhs")
        assert_close(comp.jacobian(ti, y), ref.jacobian(ti, y), "jacobian")
    a, b = comp.outputs(t, ys), ref.outputs(t, ys)
    for name in ("com", "head", "tail", "backbone", "bend", "extension", "pressure", "skin"):
        assert_close(getattr(a, name), getattr(b, name), name)


def test_quadrature_and_series_options_reach_the_kernels():
    """Other n_quad and an odd number of series terms (the parity split of the coefficients)."""
    s, _, _ = models(3, "points")
    opt = SolverOptions(n_quad=3, series_terms=13)
    ref, comp = ReferenceModel(s, opt), CompiledModel(s, opt)
    y = wet_state(np.random.default_rng(5), s.params, s.water)
    assert_close(comp.rhs(0.4, y), ref.rhs(0.4, y), "rhs")
    assert_close(comp.jacobian(0.4, y), ref.jacobian(0.4, y), "jacobian")
    # ... and they matter: the default options give another right-hand side.
    assert np.abs(CompiledModel(s).rhs(0.4, y) - ref.rhs(0.4, y)).max() > 1e-6


def test_ramp_and_constant_gaits_equal_numpy():
    """The compiled pressures (in the right-hand side): a wave fading in over ramp_time, and
    constant pressures; the reported ones are the numpy formula's, bit for bit."""
    params = SnakeParams()
    rng = np.random.default_rng(3)
    for gait in (
        Gait(amplitude=1.2, offset=1.5, omega=0.9, delta=0.5, ramp_time=2.0),
        Gait.constant((0.3, 2.0, 1.0, 0.0, 2.9, 1.4)),
    ):
        s = Scenario("pressures", params, WaterParams(), gait, 4.0)
        ref, comp = ReferenceModel(s), CompiledModel(s)
        y = wet_state(rng, params, s.water)
        for t in (0.0, 0.3, 1.0, 1.9, 2.0, 3.5):
            assert_close(comp.rhs(t, y), ref.rhs(t, y), f"rhs at t = {t}")
        t = np.linspace(0.0, 4.0, 41)
        ys = np.tile(y, (t.size, 1))
        np.testing.assert_array_equal(comp.outputs(t, ys).pressure, ref.outputs(t, ys).pressure)


def test_unsupported_scenarios_are_named():
    """Each reason names the field that asks for the numpy path."""
    s = scenarios.drop(duration=0.1)
    assert supported(s, SolverOptions()) is None
    f = dataclasses.replace(s, gait=Gait.from_function(lambda t: [0.0] * 6))
    assert "Scenario.gait" in supported(f, SolverOptions())
    assert "Gait.from_function" in supported(f, SolverOptions())
    why = supported(s, SolverOptions(method="LSODA"))
    assert "SolverOptions.method" in why and "LSODA" in why
    assert "SolverOptions.analytic_jacobian" in supported(s, SolverOptions(analytic_jacobian=False))
    lag = dataclasses.replace(s, params=SnakeParams(pressure_time_constant=0.1))
    assert "SnakeParams.pressure_time_constant" in supported(lag, SolverOptions())
    with pytest.raises(ValueError, match="compiled path cannot run"):
        CompiledModel(f)


@pytest.mark.parametrize(
    ("field", "value"), [("method", "Radau"), ("method", "LSODA"), ("analytic_jacobian", False)]
)
def test_compiled_path_options_it_cannot_honour_raise_naming_both_fields(field, value):
    with pytest.raises(ValueError, match=f"SolverOptions.{field}=") as info:
        SolverOptions(path="compiled", **{field: value})
    assert "SolverOptions.path='compiled'" in str(info.value)
    assert SolverOptions(path="auto", **{field: value}).path == "auto"  # auto: numpy then


def test_compiled_path_raises_on_a_function_gait_and_auto_runs_it_on_numpy():
    """A Gait.from_function is a Python callable the kernels cannot call: path "compiled"
    refuses it naming the field, the default "auto" runs it on the numpy path. Its pressures
    are the wave's, so the run is the compiled run of the wave: the two BDF runs take the same
    steps (test_compiled_run_takes_the_numpy_runs_steps) and their CoM differ by round-off
    (measured 1e-12 m); 1e-9 m leaves that a factor 1000 and is 1e-7 of the 13 mm the CoM
    moves."""
    wave = scenarios.gait1(duration=0.2)
    n, pmax = wave.params.n_modules, wave.params.max_pressure
    f = dataclasses.replace(
        wave, gait=Gait.from_function(lambda t: wave.gait.pressures(t, n, pmax))
    )
    with pytest.raises(ValueError, match="SolverOptions.path='compiled'.*Scenario.gait"):
        integrate(f, SolverOptions(path="compiled"))
    assert SolverOptions().path == "auto"
    traj = simulate(f)
    assert traj.metadata["solver"]["path"] == "numpy"
    compiled = simulate(wave)
    assert compiled.metadata["solver"]["path"] == "compiled"
    np.testing.assert_allclose(traj.com, compiled.com, rtol=0, atol=1e-9)


# -- physics on the compiled integrator (the checks of test_dynamics.py) -------------------------
def test_energy_conserved_without_damping_and_water():
    """eta = 0, water off: T + V - k_p P l constant. BDF damps oscillations numerically, by an
    amount that falls with the tolerance: at rtol 1e-10 the swing stays far below 1e-7."""
    params = SnakeParams(damping=0.0, stiffness=100.0, free_extension=0.01)
    p = np.array([0.5, 2.0, 1.0, 0.2, 2.5, 1.5])
    qd0 = np.zeros(12)
    qd0[3:6] = (0.4, -0.3, 0.8)
    qd0[6:] = (0.05, -0.04, 0.02, 0.06, -0.05, 0.01)
    s = Scenario("energy", params, DRY, Gait.constant(p), 2.0, qd0=tuple(qd0))
    sol = integrate_compiled(s, TIGHT, output_rate=100)
    dyn = sol.model.dyn
    e = np.array([dyn.energy(y[:12], y[12:], p) for y in sol.y])
    kinetic = 0.5 * qd0 @ dyn.evaluate(s.q0_array, qd0, p).M @ qd0
    scale = kinetic + np.ptp([dyn.energy(y[:12], 0 * y[12:], p) for y in sol.y])
    assert np.ptp(e) / scale < 1e-7


def test_momentum_conserved_and_com_fixed_without_gravity_and_water():
    params = SnakeParams(gravity=0.0)
    wave = Gait(amplitude=1.5, offset=1.5, omega=3.0, delta=1.0)
    q0 = np.zeros(12)
    q0[3:6] = (0.3, 0.2, -0.4)
    s = Scenario("momentum", params, DRY, wave, 2.0, q0=tuple(q0))
    sol = integrate_compiled(s, TIGHT, output_rate=50)
    dyn = sol.model.dyn
    com, mom = [], []
    for y in sol.y:
        mass, _ = dyn.split(dyn.kin.evaluate(y[:12], y[12:]))
        com.append(dyn.centre_of_mass(mass))
        mom.append(dyn.linear_momentum(mass))
    assert np.ptp(sol.y[:, 6:], axis=0).max() > 0.01  # the actuators really move
    assert np.abs(np.array(com) - com[0]).max() < 1e-7  # as test_dynamics.py argues
    assert np.abs(mom).max() < 1e-7


def test_rest_shape_is_constant_curvature_arcs():
    params = SnakeParams(gravity=0.0)
    p = np.array([3.0, 0.0, 1.0, 2.0, 0.5, 1.5])
    s = Scenario("rest", params, DRY, Gait.constant(p), 3.0)
    sol = integrate_compiled(s, TIGHT, output_rate=10)
    q = sol.y[-1, :12]
    l = params.pressure_gain * p / params.stiffness
    np.testing.assert_allclose(q[6:], l, atol=1e-9)
    rot, pos = euler_rotation(*q[3:6]), q[:3].copy()
    for j in range(3):
        phi = (l[2 * j] - l[2 * j + 1]) / (2 * params.radius)
        length = params.rest_length + 0.5 * (l[2 * j] + l[2 * j + 1])
        pos = pos + rot @ closed_form_arc(np.array(phi), length, 1.0)
        c, sn = math.cos(phi), math.sin(phi)
        rot = rot @ np.array([[c, 0, -sn], [0, 1, 0], [sn, 0, c]])
    np.testing.assert_allclose(sol.model.outputs(sol.t[-1:], sol.y[-1:]).head[0], pos, atol=1e-9)


def test_free_fall_then_drop_settles_with_water_force_equal_to_weight():
    s = scenarios.drop()
    sol = integrate_compiled(s, output_rate=100)
    traj = sol.model.outputs(sol.t, sol.y)
    g, z0 = s.params.gravity, s.q0[2]
    t_contact = math.sqrt(2 * (z0 - s.params.radius) / g)
    before = traj.t < t_contact - 0.005
    np.testing.assert_allclose(traj.com[before, 2], z0 - 0.5 * g * traj.t[before] ** 2, atol=1e-6)
    assert not traj.submerged[before].any()
    assert traj.water_force[-1, 2] == pytest.approx(s.params.weight, rel=1e-3)
    assert np.abs(traj.water_force[-1, :2]).max() < 1e-6


def test_euler_singularity_is_a_loud_error_with_its_time():
    qd0 = np.zeros(12)
    qd0[4] = 5.0
    s = Scenario("tumble", SnakeParams(gravity=0.0), DRY, duration=1.0, qd0=tuple(qd0))
    with pytest.raises(SimulationError, match="Euler singularity") as info:
        integrate_compiled(s)
    assert info.value.t == pytest.approx(math.pi / 10, abs=0.02)


@pytest.mark.slow
def test_leaving_the_bend_range_is_the_numpy_paths_error():
    """An undamped snap of module 1 (l' = +-20 m/s) bends it past MAX_BEND within ~33 ms: both
    paths stop there with the same message; their times differ by where a step lands."""
    qd0 = np.zeros(12)
    qd0[6:8] = (20.0, -20.0)
    params = SnakeParams(damping=0.0, gravity=0.0)
    s = Scenario("snap", params, DRY, duration=0.5, qd0=tuple(qd0))
    errors = []
    for path in ("compiled", "numpy"):
        with pytest.raises(SimulationError, match="module 1 bends by .* validity range") as info:
            integrate(s, SolverOptions(path=path))
        errors.append(info.value.t)
    assert 0.02 < errors[0] < 0.05
    assert errors[0] == pytest.approx(errors[1], abs=1e-3)


@pytest.mark.slow
def test_max_step_bounds_the_compiled_steps():
    s = scenarios.drop(duration=1.0)
    opt = SolverOptions(max_step=0.01)
    a, b = integrate_compiled(s, opt), integrate(s, dataclasses.replace(opt, path="numpy"))
    assert a.stats.n_steps >= 100
    assert abs(a.stats["nfev"] - b.stats["nfev"]) <= 0.05 * b.stats["nfev"]
    np.testing.assert_allclose(a.y, b.y, rtol=0, atol=1e-7)


@pytest.mark.slow
def test_compiled_run_takes_the_numpy_runs_steps():
    """The port of scipy's BDF: same work counts up to the round-off of the kernels."""
    s = scenarios.gait1(duration=3.0)
    a, b = integrate_compiled(s), integrate(s, SolverOptions(path="numpy"))
    assert a.stats.extra["path"] == "compiled"
    for key in ("nfev", "njev", "nlu"):
        assert abs(a.stats[key] - b.stats[key]) <= 0.05 * b.stats[key], key
    np.testing.assert_allclose(a.y, b.y, rtol=0, atol=1e-5)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["gait1", "gait2"])
def test_gait_speed_and_path_equal_numpy(name):
    """Full 3-period studies: speeds within 1e-3 relative, CoM paths within 1e-4 body lengths
    (the solver tolerance rtol 1e-6 allows differences of this order between two correct
    integrations that round differently; a wrong term changes the speed by percents)."""
    s = scenarios.by_name(name)
    a = integrate_compiled(s)
    b = integrate(s, SolverOptions(path="numpy"))
    ta, tb = a.model.outputs(a.t, a.y), b.model.outputs(b.t, b.y)
    va, vb = ta.swimming_speed(s.gait.period), tb.swimming_speed(s.gait.period)
    assert abs(va - vb) <= 1e-3 * vb
    body = s.params.n_modules * s.params.rest_length
    assert np.abs(ta.com - tb.com).max() < 1e-4 * body


def test_progress_pauses_do_not_change_the_run():
    """With progress the compiled loop returns to Python every STEPS_PER_CALL steps; the
    solver state carries over unchanged, so the run is bit for bit the same."""
    s = scenarios.gait1(duration=2.0)
    a = integrate_compiled(s, progress=True)
    b = integrate_compiled(s, progress=False)
    np.testing.assert_array_equal(a.y, b.y)
    assert a.stats.n_steps == b.stats.n_steps > model.STEPS_PER_CALL


@pytest.mark.slow
def test_compiled_code_is_loaded_from_the_disk_cache():
    """A new process finds the kernels in numba's on-disk cache (filled by this test session)
    instead of compiling them again."""
    code = (
        "from custom_model.compiled import bdf, dynamics, outputs, warm_up\n"
        "warm_up()\n"
        "fns = (dynamics.rhs, dynamics.jacobian, bdf.start, bdf.advance, outputs.sample_outputs)\n"
        "hits = sum(len(f.stats.cache_hits) for f in fns)\n"
        "print(hits, sum(len(f.stats.cache_misses) for f in fns))\n"
    )
    warm_up()  # compiles (and writes the cache) if nothing has yet
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    hits, misses = map(int, out.stdout.split())
    assert (hits, misses) == (5, 0)


def _copy_sources(root, folders):
    """The .py files of ``folders`` (repository-relative) under ``root``, no caches."""
    for folder in folders:
        shutil.copytree(ROOT / folder, root / folder, ignore=shutil.ignore_patterns("__*__"))


def _locator(monkeypatch, root, py_file):
    """(stamp, subfolder, cache folder) of a fresh ``KernelCacheLocator`` of a kernel in
    ``py_file`` of the tree ``root`` (a process computes each digest once: afresh here)."""
    with monkeypatch.context() as m:
        m.setattr(cache, "ROOT", root)
        m.setattr(cache, "sources_digest", functools.cache(cache.sources_digest.__wrapped__))
        loc = cache.KernelCacheLocator(dynamics.rhs.py_func, str(py_file))
        return loc.get_source_stamp(), loc.subfolder(), Path(loc.get_cache_path())


@pytest.mark.parametrize("key", sorted(cache.KERNEL_FOLDERS))
def test_kernel_cache_subfolder_is_a_digest_of_every_source_it_reads(key, tmp_path, monkeypatch):
    """numba checks a cached kernel against its own file only; the locator stamps every
    kernel of a folder with the digest of all the sources its kernels read (its callees'
    folders included) and caches it in a subfolder named by that digest: changing, adding or
    renaming any of those sources moves every kernel of the folder to a new subfolder."""
    folders = cache.KERNEL_FOLDERS[key]
    _copy_sources(tmp_path, folders)
    py_file = sorted((tmp_path / key).glob("*.py"))[0]
    stamp, subfolder, path = _locator(monkeypatch, tmp_path, py_file)
    digest = cache.sources_digest(folders)  # of the repository's own sources, the same bytes
    assert stamp == digest
    assert subfolder == "kernels-" + digest[:16] and path.name == subfolder
    seen = {subfolder}
    for folder in folders:
        source = sorted((tmp_path / folder).glob("*.py"))[-1]  # not the kernel's own file
        text = source.read_text()
        source.write_text(text + "# edited\n")
        edited = _locator(monkeypatch, tmp_path, py_file)
        assert edited[0] != digest and edited[2].name == edited[1], source
        seen.add(edited[1])
        source.write_text(text)
        assert _locator(monkeypatch, tmp_path, py_file)[1] == subfolder  # back as it was
    added = tmp_path / folders[-1] / "added.py"
    added.write_text("x = 1\n")
    seen.add(_locator(monkeypatch, tmp_path, py_file)[1])
    added.unlink()
    renamed = py_file.rename(py_file.with_name("renamed.py"))
    seen.add(_locator(monkeypatch, tmp_path, renamed)[1])
    assert len(seen) == len(folders) + 3  # every version of the sources its own subfolder


def test_kernel_cache_locator_is_for_the_kernel_folders_only():
    assert cache.kernel_folder(dynamics.__file__) == "custom_model/compiled"
    assert cache.kernel_folder(ROOT / "softsnake_mj" / "law" / "kernel.py") == "softsnake_mj/law"
    assert cache.kernel_folder(ROOT / "custom_model" / "simulate.py") is None
    assert cache.KernelCacheLocator.from_function(integrate, integrate.__code__.co_filename) is None
    stamps = {cache.sources_digest(f) for f in cache.KERNEL_FOLDERS.values()}
    assert len(stamps) == len(cache.KERNEL_FOLDERS)  # each folder its own digest


def test_importing_the_compiled_package_deletes_no_file(tmp_path):
    """A copy of the package with cache files of every kind beside its kernels (entries of
    numba's flat layout, a stamp of other sources, another digest's subfolder): importing
    custom_model.compiled and compiling a kernel leaves every one of them, byte for byte,
    and writes the new kernel into the subfolder of the sources' digest."""
    shutil.copytree(
        ROOT / "custom_model",
        tmp_path / "custom_model",
        ignore=shutil.ignore_patterns("__pycache__"),
    )
    pyc = tmp_path / "custom_model" / "compiled" / "__pycache__"
    (pyc / "kernels-0123456789abcdef").mkdir(parents=True)
    sentinels = {
        pyc / "dynamics.rhs-1.py311.nbi": b"index",
        pyc / "dynamics.rhs-1.py311.1.nbc": b"code",
        pyc / "kernels.sha256": b"0" * 64 + b"\n",
        pyc / "kernels-0123456789abcdef" / "gaits.envelope-35.py311.nbi": b"index",
        pyc / "kernels-0123456789abcdef" / "gaits.envelope-35.py311.1.nbc": b"code",
    }
    for path, data in sentinels.items():
        path.write_bytes(data)
    before = sorted(p for p in pyc.rglob("*") if p.is_file())
    code = (
        "import custom_model.compiled as c, custom_model.compiled.gaits as g\n"
        f"assert c.__file__.startswith({str(tmp_path)!r}), c.__file__\n"
        "assert g.envelope(0.5, 1.0) == 0.5\n"
        "print(g.envelope.stats.cache_path)\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["PYTHONDONTWRITEBYTECODE"] = "1"  # numba's files are the subject, not Python's .pyc
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True,
        cwd=tmp_path, env=env,
    )  # fmt: skip
    for path, data in sentinels.items():
        assert path.read_bytes() == data, path
    after = sorted(p for p in pyc.rglob("*") if p.is_file())
    assert set(before) <= set(after)
    digest = cache.sources_digest(cache.KERNEL_FOLDERS["custom_model/compiled"])
    new = pyc / ("kernels-" + digest[:16])
    assert Path(out.stdout.strip()) == new
    assert {p.parent for p in set(after) - set(before)} == {new}
    assert any(p.suffix == ".nbi" for p in new.iterdir())


def test_the_compile_lock_makes_a_second_process_wait(tmp_path, monkeypatch):
    """A process holding ``cache.compile_lock`` (here a child, for 1.5 s) keeps another from
    entering it until it lets go: the parent's wait covers the child's remaining hold. The
    lock file lives in the kernel cache (NUMBA_CACHE_DIR here)."""
    import time

    from numba.core import config

    monkeypatch.setattr(config, "CACHE_DIR", str(tmp_path))
    code = (
        "import sys, time\n"
        "from custom_model.compiled import cache\n"
        "with cache.compile_lock('solver'):\n"
        "    print('held', flush=True)\n"
        "    time.sleep(1.5)\n"
    )
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    child = subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, cwd=ROOT, env=env
    )
    try:
        assert child.stdout.readline().strip() == "held"
        start = time.perf_counter()
        with cache.compile_lock("solver"):
            waited = time.perf_counter() - start
        assert child.wait(timeout=30) == 0
    finally:
        child.kill()
    assert waited > 0.5  # the child held it for 1.5 s after saying so
    assert (Path(cache.cache_folders("custom_model/compiled")[0]) / "solver.lock").exists()
