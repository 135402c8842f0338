"""Gait sweeps: grid syntax, measures, batched and process executors, resume, Dask, report."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import gaitsearch.executors as executors
from custom_model.trajectory import window_first
from gaitsearch.config import SweepConfig
from gaitsearch.evaluate import evaluate, evaluate_batch
from gaitsearch.grid import GaitPoint, make_grid, parse_values
from gaitsearch.measures import measure
from gaitsearch.report import build_report
from gaitsearch.rows import COLUMNS, SweepRow
from gaitsearch.sweep import run_sweep
from softsnake_cli.main import main
from softsnake_mj import MjcfOptions

FAST = 4.0  # rad/s: a 1.6 s period keeps the MuJoCo runs of the bookkeeping tests short
NATIVE = SweepConfig(backend="mujoco", periods=2)


# -- grid syntax and checks ----------------------------------------------------------------------
def test_grid_syntax_reads_ranges_lists_and_pi_expressions():
    d = parse_values("0:pi:17", "delta")
    assert len(d) == 17 and d[0] == 0.0 and d[-1] == math.pi
    assert d[2] == math.pi / 8 and d[8] == math.pi / 2  # the paper's gait 1 lies on the grid
    assert parse_values("pi/8", "delta") == [math.pi / 8]
    assert parse_values("0, pi/4,2*pi/3, (1+1)/4", "delta") == [
        0.0,
        math.pi / 4,
        2 * math.pi / 3,
        0.5,
    ]
    assert parse_values("0.5,0.5,1", "omega") == [0.5, 1.0]  # duplicates dropped


@pytest.mark.parametrize(
    "text, message",
    [
        ("0:pi", "START:STOP:COUNT"),
        ("0:pi:1", "COUNT .* >= 2"),
        ("0:pi:x", "COUNT .* integer"),
        ("tau", "cannot read 'tau'"),
        ("__import__('os')", "cannot read"),
        ("1/0", "cannot read"),
        ("", "empty grid"),
    ],
)
def test_bad_grid_text_is_a_clear_error(text, message):
    with pytest.raises(ValueError, match=f"^delta: .*{message}"):
        parse_values(text, "delta")


def test_grid_keeps_pressures_within_range_and_adds_the_paper_gaits():
    grid = make_grid([0.0, math.pi / 8], [0.5, 1.0])
    assert len(grid) == 5  # 4 combinations + gait 2 (gait 1 is already on the grid)
    assert {p.label for p in grid} == {"", "gait1", "gait2"}
    with pytest.raises(ValueError, match=r"offset \+- amplitude must stay in \[0, 3\] bar"):
        make_grid([0.0], [0.5], amplitude=[2.0], offset=[1.5])
    with pytest.raises(ValueError, match=r"offset \+- amplitude .* \[-0.5, 1.5\] bar"):
        make_grid([0.0], [0.5], amplitude=[1.0], offset=[0.5])
    with pytest.raises(ValueError, match=r"omega must be in \(0, 10000\]"):
        make_grid([0.0], [0.0], paper_gaits=False)


def test_durations_must_hold_two_periods():
    p = GaitPoint(math.pi / 8, 0.5)
    assert SweepConfig(backend="reference").duration_for(p) == pytest.approx(3 * p.period)
    # two periods (25.13 s) rounded up to the 30 Hz output grid, so the window fits
    assert SweepConfig(backend="reference", periods=2).duration_for(p) == pytest.approx(754 / 30)
    with pytest.raises(ValueError, match=r"duration must be >= 25.13 s"):
        SweepConfig(backend="reference", duration=20.0).duration_for(p)
    with pytest.raises(ValueError, match=r"periods must be in \[2, 1000\]"):
        SweepConfig(periods=1.5)
    with pytest.raises(ValueError, match="backend must be one of"):
        SweepConfig(backend="bullet")


# -- measures ------------------------------------------------------------------------------------
def test_measure_on_a_circular_path():
    """A CoM moving on a circle of radius R at angular rate w: the speed is the chord of the
    two-period arc over its time, the heading the chord's direction, and the swimming
    direction turns by w T per period T."""
    R, w, T = 0.2, 0.1, 4.0
    t = np.arange(0, 2 * T + 1e-9, 1 / 30)
    a = w * t
    com = np.stack([R * np.sin(a), R * (1 - np.cos(a)), np.zeros_like(a)], axis=1)
    force = np.tile([0.3, -0.4, 2.9], (len(t), 1))
    m = measure(t, com, force, T, body_length=0.45)
    chord = 2 * R * math.sin(w * 2 * T / 2)
    assert m.speed == pytest.approx(chord / (2 * T), rel=1e-12)
    assert m.speed_bl == pytest.approx(m.speed / 0.45)
    assert m.heading == pytest.approx(math.degrees(w * T), rel=1e-9)  # half the arc
    assert m.heading_drift == pytest.approx(math.degrees(w * T), rel=1e-9)
    assert m.water_force_xy == pytest.approx(0.5) and m.water_force_z == pytest.approx(2.9)


@pytest.mark.parametrize("omega", [FAST, 2 * math.pi / 1.55])  # window end between samples / on one
def test_batched_native_rollout_reproduces_simulate(omega):
    """The batched rows come from the same steps as ``softsnake_mj.simulate``: identical."""
    import softsnake_mj

    p = GaitPoint(math.pi / 4, omega)
    row = evaluate_batch([p], NATIVE, threads=2)[0]
    traj = softsnake_mj.simulate(NATIVE.scenario(p), NATIVE.mj_options)
    i0 = window_first(traj.t, p.period)
    ref = measure(traj.t[i0:], traj.com[i0:], traj.water_force[i0:], p.period, 0.45)
    # the refined start is a rollout call of its own, which cannot carry the contact solver's
    # warmstart over: states equal to round-off (measured 1e-13 relative)
    assert row.ok and row.speed == pytest.approx(traj.swimming_speed(p.period), rel=1e-12)
    for k, v in dataclasses.asdict(ref).items():
        # a sample's contact forces are re-solved from another warmstart (the CG solver's
        # convergence: measured 5e-7 relative); everything else is the state's
        rel = 1e-5 if k.startswith("water_force") else 1e-12
        assert getattr(row, k) == pytest.approx(v, rel=rel, abs=1e-15), k
    assert row.water_force_z == pytest.approx(0.3 * 9.81, rel=2e-3)  # it floats: the weight


# -- propulsion ----------------------------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.parametrize("backend", ["reference", "mujoco"])
def test_standing_waves_do_not_swim(backend):
    """delta = 0 (all modules in phase) and delta = pi (neighbours in antiphase) are standing
    waves: the body is fore-aft symmetric and a half period later the mirror image of itself,
    so its periodic motion has no net displacement; only the start-up transient moves it.
    delta = pi/8 is a travelling wave and swims. Three periods at omega = 1 rad/s; the
    reference damps the transient to below 1e-3 of the travelling wave's speed (limit 2 %); the
    native MuJoCo water, lumped on fewer spheres, keeps a larger residual drift (0.17 of it
    for delta = 0 when measured; limit 1/3)."""
    grid = make_grid([0.0, math.pi / 8, math.pi], [1.0], paper_gaits=False)
    result = run_sweep(grid, SweepConfig(backend=backend), workers=2, progress=False)
    speed = {round(r.delta, 6): r.speed for r in result.rows}
    travelling = speed[round(math.pi / 8, 6)]
    assert travelling > 2e-3  # m/s: a few mm/s, as the paper's gait 1 at this frequency
    limit = 0.02 if backend == "reference" else 1 / 3
    assert speed[0.0] < limit * travelling
    assert speed[round(math.pi, 6)] < limit * travelling


# -- files, resume, executors --------------------------------------------------------------------
GRID = make_grid([0.0, math.pi / 4, math.pi / 2], [FAST], paper_gaits=False)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    out = tmp_path_factory.mktemp("full")
    result = run_sweep(GRID, NATIVE, out, workers=2, progress=False)
    return out, result


# The file columns of results.csv / results.jsonl (SweepRow's field order is the file order); a
# record without actuator_phase reads as the bending wave (tests/gaitsearch/test_ground.py).
FILE_COLUMNS = (
    "backend,options,label,delta,omega,amplitude,offset,actuator_phase,duration,period,status,"
    "speed,speed_bl,heading,heading_drift,water_force_xy,water_force_z,error"
)


def test_rows_are_written_and_rerun_skips_them(uninterrupted):
    out, result = uninterrupted
    assert result.n_run == 3 and result.n_skipped == 0
    lines = (out / "results.csv").read_text().splitlines()
    assert len(lines) == 4 and lines[0] == FILE_COLUMNS == ",".join(COLUMNS)
    first = __import__("json").loads((out / "results.jsonl").read_text().splitlines()[0])
    assert ",".join(first) == FILE_COLUMNS and SweepRow.from_dict(first) in result.rows
    assert len((out / "results.jsonl").read_text().splitlines()) == 3
    again = run_sweep(GRID, NATIVE, out, workers=2, progress=False)
    assert again.n_run == 0 and again.n_skipped == 3 and again.rows == result.rows


def test_interrupted_sweep_resumes_to_the_same_rows(uninterrupted, tmp_path, monkeypatch):
    full, result = uninterrupted
    real = executors.evaluate_batch
    calls = []

    def interrupted(points, config, threads=2):
        calls.append(len(points))
        if len(calls) == 2:
            raise KeyboardInterrupt  # Ctrl-C while the second gait runs
        return real(points, config, threads)

    monkeypatch.setattr(executors, "evaluate_batch", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(GRID, NATIVE, tmp_path, workers=1, progress=False)
    assert len((tmp_path / "results.jsonl").read_text().splitlines()) == 1  # nothing lost
    with open(tmp_path / "results.jsonl", "a") as fh:
        fh.write('{"backend": "mujoco", "opt')  # and a row cut off mid-write
    monkeypatch.setattr(executors, "evaluate_batch", real)
    resumed = run_sweep(GRID, NATIVE, tmp_path, workers=2, progress=False)
    assert resumed.n_run == 2 and resumed.n_skipped == 1
    assert resumed.rows == result.rows
    for name in ("results.csv", "results.jsonl"):
        assert (tmp_path / name).read_bytes() == (full / name).read_bytes()


@pytest.mark.slow
def test_dask_cluster_gives_the_rows_of_the_local_run(uninterrupted):
    from distributed import LocalCluster

    _, result = uninterrupted
    with LocalCluster(
        n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None
    ) as cluster:
        on_dask = run_sweep(
            GRID[1:], NATIVE, executor="dask", scheduler=cluster.scheduler_address, progress=False
        )
    assert on_dask.n_run == 2 and on_dask.rows == result.rows[1:]


@pytest.mark.slow
@pytest.mark.xdist_group("warp")  # one process compiles warp's kernels (make test)
def test_warp_executor_gives_the_rows_of_the_local_run_within_float32():
    """MuJoCo Warp steps the same native model in float32: speeds within 0.5 % (the Warp
    executor's bound; measured ~1e-4 on these 3.2-s runs, docs/warp.md) and the same status.
    Both refine the start as the options say, here its first 0.05 s (at the default 0.25 s the
    refined start would take more steps on the slow CPU device than the rest of the run)."""
    from softsnake_mj.warp import available

    if not available():
        pytest.skip("MuJoCo Warp is not installed (pip install 'softsnake[warp]')")
    brief = MjcfOptions(water="native", transient_time=0.05)
    config = dataclasses.replace(NATIVE, mj_options=brief)
    local = run_sweep(GRID[1:], config, workers=1, progress=False)
    on_warp = run_sweep(GRID[1:], config, executor="warp", progress=False)
    assert on_warp.n_run == 2
    for row, ref in zip(on_warp.rows, local.rows, strict=True):
        assert row.status == ref.status == "ok" and row.key == ref.key
        assert row.speed == pytest.approx(ref.speed, rel=5e-3)


def test_warp_executor_refuses_python_water():
    points = make_grid([0.0], [FAST], paper_gaits=False)
    with pytest.raises(ValueError, match="--water native"):
        list(executors.run_warp(points, SweepConfig(backend="reference", periods=2)))


@pytest.mark.slow
def test_unreachable_scheduler_is_a_one_line_error(tmp_path, capsys, monkeypatch):
    """Nothing listens on the port: the sweep stops after the short connect timeout with one
    line naming the address and exit status 2, no traceback."""
    import socket

    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]  # free once closed: connections are refused
    monkeypatch.setattr(executors, "CONNECT_TIMEOUT_S", 1.0)
    address = f"tcp://127.0.0.1:{port}"
    argv = ["sweep", "--delta", "pi/8", "--omega", "4", "--periods", "2", "--no-paper-gaits"]
    argv += ["--executor", "dask", "--scheduler", address, "--out", str(tmp_path), "--quiet"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"softsnake: error: cannot reach the Dask scheduler at '{address}'")
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_workers_zero_is_a_usage_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["sweep", "--workers", "0", "--out", str(tmp_path)])
    assert exc.value.code == 2
    assert "argument --workers: must be an integer in [1, 1024], got '0'" in capsys.readouterr().err


def test_bad_executor_settings_are_clear_errors():
    with pytest.raises(ValueError, match="executor must be one of"):
        run_sweep(GRID, NATIVE, executor="ray")
    with pytest.raises(ValueError, match=r"workers must be an integer in \[1, 1024\]"):
        run_sweep(GRID, NATIVE, workers=0)
    with pytest.raises(ValueError, match="scheduler address needs executor 'dask'"):
        run_sweep(GRID, NATIVE, scheduler="tcp://127.0.0.1:8786")
    with pytest.raises(ValueError, match=r"offset \+- amplitude"):
        evaluate(GaitPoint(0.0, 1.0, 2.0, 1.5), NATIVE)


# -- command line and report ---------------------------------------------------------------------
def test_cli_resumes_and_writes_the_report(uninterrupted, tmp_path, capsys):
    import shutil

    full, _ = uninterrupted
    for name in ("results.csv", "results.jsonl"):
        shutil.copy(full / name, tmp_path / name)
    args = ["sweep", "--backend", "mujoco", "--delta", "0:pi/2:3", "--omega", "4", "--periods", "2"]
    assert main([*args, "--no-paper-gaits", "--out", str(tmp_path), "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "3 gaits on mujoco: 0 run, 3 already done" in text
    assert "<table>" in (tmp_path / "index.html").read_text()


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--amplitude", "2"], r"offset \+- amplitude must stay in \[0, 3\] bar"),
        (["--delta", "0:pi"], "delta: a range is START:STOP:COUNT"),
        (["--omega", "-1"], r"omega must be in \(0, 10000\]"),
        (["--duration", "10"], "duration must be >= 25.13 s"),
    ],
)
def test_cli_bad_ranges_are_clear_errors(tmp_path, capsys, extra, message):
    assert main(["sweep", "--out", str(tmp_path), "--quiet", *extra]) == 2
    err = capsys.readouterr().err
    assert err.startswith("softsnake: error: ")
    assert __import__("re").search(message, err), err


def _row(backend, delta, omega, speed, label=""):
    return SweepRow(
        backend=backend, options='{"water":"native"}' if backend == "mujoco" else "x",
        label=label, delta=delta, omega=omega, amplitude=1.5, offset=1.5,
        actuator_phase=math.pi, duration=40.0, period=2 * math.pi / omega, status="ok", speed=speed,
        speed_bl=speed / 0.45, heading=10.0, heading_drift=1.0,
        water_force_xy=0.01, water_force_z=2.94, error="",
    )  # fmt: skip


def test_report_has_the_curve_the_heat_map_and_the_best_gaits():
    """Plot bookkeeping only (the numbers are made up): one curve per backend at the paper's
    omega, a heat map where two omegas exist, the fastest gait relative to gait 1."""
    deltas = np.linspace(0, math.pi, 5).tolist() + [math.pi / 8]
    rows = [_row("reference", d, 0.5, 1e-3 * (1 + math.sin(d))) for d in deltas]
    rows += [_row("mujoco", d, w, 1e-3 * (2 + math.sin(d)) * w) for d in deltas for w in (0.5, 1)]
    rows[-2] = dataclasses.replace(rows[-2], label="gait1")
    html = build_report(rows)
    assert html.count("<img") == 2  # the curve and the one heat map (reference has one omega)
    assert "mujoco native" in html and "reference" in html
    best = max(r.speed for r in rows if r.backend == "mujoco")
    g1 = next(r.speed for r in rows if r.backend == "mujoco" and r.label == "gait1")
    assert f"{best / g1:.4g}" in html
