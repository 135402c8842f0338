"""Machine-independent cost of MuJoCo's step: instructions per ``mj_step`` counted by
valgrind's callgrind, for the native models and the default one, in one run:
``python benchmarks/instructions.py [--steps N]``.

Wall-clock rates on a shared machine move by up to 2x between runs (``benchmarks/volume.py``
and ``benchmarks/mujoco.py`` print them side by side for that reason); an instruction count
does not move at all, so it compares per-step cost across commits and machines exactly. Each
row: instructions per step, per simulated second (the step's count times steps per second),
the ratio to the points' native model, the instruction rate a core would need for 100x real
time (the native rows' target, docs/benchmarks.md) and, for calibration, the same steps timed
here without valgrind (``mujoco.rollout`` of the same steps, best of REPEATS): the rate this
machine delivered at that moment and the real-time factor it gave. What the count leaves
out: cache misses and instruction-level parallelism (a wall-clock row can differ by their
share), and anything outside ``mj_step`` (Python, outputs; the default's law is MuJoCo's
passive callback, a compiled numba ``cfunc`` that ``mj_step`` calls: inside it).

Needs valgrind (Debian: ``apt install valgrind``); without it, a message and exit code 0.
Each row runs N steps of gait 1 from its floating start under callgrind, instrumented from the
first step on (the interpreter's start-up and imports run uninstrumented, ~6 s a row; the law's
row imports numba and loads its callback there too).
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

# Run as a script this folder comes first on the import path, where benchmarks/mujoco.py would
# shadow the mujoco package: drop it and put the repository root there instead.
_HERE = os.path.dirname(os.path.abspath(__file__))
_ROOT = os.path.dirname(_HERE)
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != _HERE]
sys.path.insert(0, _ROOT)

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from mujoco import rollout  # noqa: E402

from custom_model import scenarios  # noqa: E402
from custom_model.params import WaterParams  # noqa: E402
from softsnake_mj import MjcfOptions  # noqa: E402
from softsnake_mj.model.controls import full_controls  # noqa: E402
from softsnake_mj.simulate import SnakeModel  # noqa: E402

ROWS = {  # name: (water law, MjcfOptions)
    "points native": ("points", MjcfOptions(water="native")),
    "volume native": ("volume", MjcfOptions(water="native")),
    "points law (callback)": ("points", MjcfOptions()),
}
BASELINE = "points native"
TARGET = 100.0  # x real time (the native volume rows' target)
REPEATS = 5  # timed runs of the same steps without valgrind: the best is shown

# What runs under callgrind: the model, its start and controls from files, nothing else but,
# for a law model, the law's passive callback (installed before the first step, and checked to
# have run: it leaves its damping bound and status in userdata). Under callgrind (a fourth
# argument "count") callgrind starts uninstrumented and the child switches instrumentation on
# just before its steps (callgrind_control): the interpreter's start-up and the imports run
# about 4x faster uninstrumented, and --toggle-collect=mj_step counts inside the steps only.
CHILD = """
import os, subprocess, sys, numpy as np, mujoco
law = sys.argv[3] == "law"
if law:
    from softsnake_mj.law import kernel, tables
    kernel.install()
m = mujoco.MjModel.from_binary_path(sys.argv[1])
z = np.load(sys.argv[2])
d = mujoco.MjData(m)
d.qpos[:] = z["qpos"]
mujoco.mj_forward(m, d)
if sys.argv[4:] == ["count"]:
    on = ["callgrind_control", "--instr=on", str(os.getpid())]
    subprocess.run(on, check=True, stdout=subprocess.DEVNULL)
for ctrl in z["ctrl"]:
    d.ctrl[:] = ctrl
    mujoco.mj_step(m, d)
if law and not (d.userdata[tables.U_RATE] > 0 and d.userdata[tables.U_STATUS] == 0):
    sys.exit("the law's callback did not act")
"""


def dump(law: str, options: MjcfOptions, steps: int, folder: str) -> tuple[str, str, float]:
    """The compiled model (.mjb), its start and its controls (.npz) in ``folder``; the step [s]."""
    snake = SnakeModel.build(scenarios.gait1(water=WaterParams(model=law)), options)
    m = snake.model
    t = np.arange(steps) * m.opt.timestep
    model = os.path.join(folder, f"{law}-{options.water}.mjb")
    state = os.path.join(folder, f"{law}-{options.water}.npz")
    mujoco.mj_saveModel(m, model)
    np.savez(state, qpos=snake.data.qpos, ctrl=full_controls(m, snake.controls(t)))
    return model, state, float(m.opt.timestep)


def count(model: str, state: str, folder: str, law: bool = False) -> int:
    """Instructions executed inside ``mj_step`` (all of its calls) by the child run (which
    installs the law's passive callback first where ``law``)."""
    out = os.path.join(folder, "callgrind.out")
    tool = ["valgrind", "--tool=callgrind", "--instr-atstart=no", "--toggle-collect=mj_step"]
    flag = "law" if law else ""
    child = [sys.executable, "-c", CHILD, model, state, flag, "count"]
    cmd = [*tool, f"--callgrind-out-file={out}", *child]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=_ROOT)
    with open(out) as f:
        for line in f:
            if line.startswith(("summary:", "totals:")):
                return int(line.split()[1])
    raise RuntimeError(f"callgrind wrote no totals to {out}")


def wall_per_step(model: str, state: str) -> float:
    """Best wall time [s] of one step of the same run through ``mujoco.rollout`` (no Python
    in the loop), in this process."""
    m = mujoco.MjModel.from_binary_path(model)
    z = np.load(state)
    d = mujoco.MjData(m)
    d.qpos[:] = z["qpos"]
    mujoco.mj_forward(m, d)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    start = np.empty(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, start, spec)
    ctrl = z["ctrl"][None]
    best = math.inf
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        rollout.rollout(m, [d], start[None], ctrl)
        best = min(best, time.perf_counter() - t0)
    return best / ctrl.shape[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=200, help="steps counted per row (200)")
    args = ap.parse_args(argv)
    if args.steps < 1:
        ap.error(f"--steps must be at least 1, got {args.steps}")
    if shutil.which("valgrind") is None:
        print("valgrind not found (Debian: apt install valgrind): nothing measured")
        return 0
    rows = {}
    with tempfile.TemporaryDirectory() as folder:
        for i, (name, (law, options)) in enumerate(ROWS.items(), 1):
            print(f"[{i}/{len(ROWS)}] {name}: counting under callgrind ...", file=sys.stderr)
            model, state, dt = dump(law, options, args.steps, folder)
            instr = count(model, state, folder, law=options.water == "law") / args.steps
            rows[name] = (instr, dt, wall_per_step(model, state))
    base = rows[BASELINE][0] / rows[BASELINE][1]
    print(f"gait 1, {args.steps} steps from the floating start; instructions inside mj_step;")
    print("timed here without valgrind: the machine's rate now and its real-time factor")
    print(f"{'row':22s} {'step':>8s} {'instr/step':>10s} {'M instr/sim s':>13s} "
          f"{'ratio':>6s} {'G instr/s for 100x':>18s} {'here G/s':>9s} {'here':>7s}")  # fmt: skip
    for name, (per_step, dt, wall) in rows.items():
        per_second = per_step / dt
        print(f"{name:22s} {'1/' + format(1 / dt, '.0f') + ' s':>8s} {per_step:10.0f} "
              f"{per_second / 1e6:13.1f} {per_second / base:6.2f} "
              f"{TARGET * per_second / 1e9:18.1f} {per_step / wall / 1e9:9.1f} "
              f"{dt / wall:6.1f}x")  # fmt: skip
    print(f"(ratio: per simulated second, to {BASELINE})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
