"""``WarpBatch``: nworld copies of one compiled MuJoCo model stepped together on MuJoCo Warp.

The low-level hook for batched work (the gait sweep's executor, an RL vector env): set each
world's state, hand in a block of per-world controls, read the states back. Worlds share the
model (MuJoCo Warp can batch some model fields per world, which this class does not use: a batch
is one MJCF); they differ by their initial state and controls. On a CUDA device a block of k
steps runs as one captured CUDA graph (one per block length, captured on first use); on the
CPU device the same kernels are launched one by one.

Precision: MuJoCo Warp computes in float32 only (its ``Model``/``Data`` arrays are float32 and
there is no float64 build), so a batch is float32 whatever the host model says; the measured
error against C MuJoCo's float64 is in docs/warp.md.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np

from ..model.controls import pressure_count
from .engine import apply_controls, check_state, count_step, default_device, mjw, start_chunk, wp

MAX_SPEED = 100.0  # m/s or rad/s: the divergence bound of softsnake_mj.simulate
# Disable flags MuJoCo Warp rejects, cleared on its copy of the model: auto-reset (Warp never
# resets a world) and the midphase, which MjcfOptions(actuation="fixed") switches off for
# speed only (the chain's geoms never collide: the same contacts either way, docs/mujoco.md,
# "Fixed actuators"; Warp's broadphase has no such switch).
HOST_ONLY_FLAGS = mujoco.mjtDisableBit.mjDSBL_AUTORESET | mujoco.mjtDisableBit.mjDSBL_MIDPHASE


def contact_capacity(model: mujoco.MjModel) -> int:
    """Upper bound on the contacts of one world: geom pairs of different bodies whose
    contype/conaffinity bits allow a contact (every pair here is sphere-plane or sphere-sphere,
    one contact each). The snake's models have none (the native support is actuators): 0,
    and the device gets the minimum of one."""
    ct = model.geom_contype.astype(np.int64)
    ca = model.geom_conaffinity.astype(np.int64)
    ok = ((ct[:, None] & ca[None, :]) | (ca[:, None] & ct[None, :])) != 0
    body = model.geom_bodyid
    ok &= body[:, None] != body[None, :]
    return max(1, int(np.triu(ok, 1).sum()))


class WarpBatch:
    """nworld worlds of one MuJoCo model on a warp device.

    Args:
        model: the compiled C model (not modified: a copy without the ``HOST_ONLY_FLAGS``,
            which MuJoCo Warp does not support, goes to the device; Warp never auto-resets, so
            a diverged world keeps its non-finite state and is reported by
            :attr:`first_bad_step`).
        data: a C data of ``model`` whose state fills every world initially.
        nworld: number of worlds (>= 1).
        device: warp device ("cpu", "cuda:0", ...); None picks CUDA when present, else CPU.
        nconmax, njmax: contacts and constraint rows per world; None uses the bound
            :func:`contact_capacity` (and the rows per contact of ``data``), which cannot
            overflow for this model.
        max_speed: a |generalised velocity| beyond this marks the world diverged [m/s, rad/s].
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        nworld: int,
        *,
        device: str | None = None,
        nconmax: int | None = None,
        njmax: int | None = None,
        max_speed: float = MAX_SPEED,
    ) -> None:
        if isinstance(nworld, bool) or not isinstance(nworld, int) or nworld < 1:
            raise ValueError(f"WarpBatch.nworld must be an integer >= 1, got {nworld!r}")
        self.device = default_device(device)
        self.nworld = nworld
        self.timestep = float(model.opt.timestep)
        # nu: the pressures (model.controls); the native support's actuators take no control
        self.nq, self.nv, self.nu = model.nq, model.nv, pressure_count(model)
        self.max_speed = float(max_speed)
        host = copy.copy(model)
        host.opt.disableflags &= ~int(HOST_ONLY_FLAGS)
        host.opt.jacobian = mujoco.mjtJacobian.mjJAC_AUTO  # MJWarp: sparse beyond 60 dofs
        ncon = nconmax or contact_capacity(host)
        rows = max(1, -(-data.nefc // data.ncon)) if data.ncon else 1
        with wp.ScopedDevice(self.device):
            self.model = mjw.put_model(host)
            self.data = mjw.put_data(
                host, data, nworld=nworld, nconmax=ncon, njmax=njmax or ncon * rows
            )
            self._step = wp.zeros(1, dtype=wp.int32)
            self._base = wp.zeros(1, dtype=wp.int32)
            self._first_bad = wp.full(nworld, -1, dtype=wp.int32)
        self._table: wp.array | None = None
        self._graphs: dict[int, object] = {}
        self.steps = 0

    # -- state ---------------------------------------------------------------------------------
    def set_state(self, qpos: np.ndarray, qvel: np.ndarray) -> None:
        """Start every world afresh at time 0 from qpos (nworld, nq) and qvel (nworld, nv);
        controls, warm start and the divergence record are cleared."""
        qpos = np.asarray(qpos, np.float32).reshape(self.nworld, self.nq)
        qvel = np.asarray(qvel, np.float32).reshape(self.nworld, self.nv)
        d = self.data
        d.qpos.assign(qpos)
        d.qvel.assign(qvel)
        d.time.zero_()
        d.ctrl.zero_()
        d.qacc_warmstart.zero_()
        self._first_bad.fill_(-1)
        self._step.zero_()
        self._base.zero_()
        self.steps = 0

    def set_timestep(self, timestep: float) -> None:
        """The step of the steps that follow [s] (every world; the start's refinement runs
        at a fraction of the model's step). Captured CUDA graphs read it from the device."""
        self.model.opt.timestep.fill_(float(timestep))
        self.timestep = float(timestep)

    @property
    def qpos(self) -> np.ndarray:
        """Positions (nworld, nq) after the steps taken (a host copy, float32)."""
        return self.data.qpos.numpy().copy()

    @property
    def qvel(self) -> np.ndarray:
        """Velocities (nworld, nv) after the steps taken (a host copy, float32)."""
        return self.data.qvel.numpy().copy()

    @property
    def first_bad_step(self) -> np.ndarray:
        """Per world, the step count after which its state first diverged (-1: never)."""
        return self._first_bad.numpy().copy()

    def check_capacity(self) -> None:
        """RuntimeError if any world that did not diverge overflowed its contact or
        constraint buffers (a diverged world's overflow is a symptom: its divergence, with
        the time, is what it reports)."""
        over = self.data.overflow.numpy()
        over[self.first_bad_step >= 0] = 0
        if np.any(over != 0):
            worlds = np.flatnonzero(over != 0)
            raise RuntimeError(
                f"MuJoCo Warp buffer overflow (mask {int(over[worlds[0]])}) in worlds "
                f"{worlds[:10].tolist()}: raise nconmax / njmax"
            )

    # -- stepping ------------------------------------------------------------------------------
    def advance(self, ctrl: np.ndarray) -> None:
        """Take k steps; ctrl (k, nworld, nu) holds each step's controls (step j uses ctrl[j])."""
        ctrl = np.asarray(ctrl, np.float32)
        k = ctrl.shape[0]
        if ctrl.shape != (k, self.nworld, self.nu):
            raise ValueError(
                f"ctrl must have shape (k, {self.nworld}, {self.nu}), got {ctrl.shape}"
            )
        if k == 0:
            return
        if self._table is None or self._table.shape[0] < k:
            with wp.ScopedDevice(self.device):
                self._table = wp.zeros((k, self.nworld, self.nu), dtype=wp.float32)
            self._graphs.clear()  # captured graphs point at the old table
        padded = np.zeros(self._table.shape, np.float32)
        padded[:k] = ctrl
        self._table.assign(padded)
        with wp.ScopedDevice(self.device):
            if wp.get_device().is_cuda:
                if k not in self._graphs:
                    with wp.ScopedCapture() as capture:
                        self._launch(k)
                    self._graphs[k] = capture.graph
                wp.capture_launch(self._graphs[k])
            else:
                self._launch(k)
        self.steps += k

    def _launch(self, k: int) -> None:
        m, d, nw = self.model, self.data, self.nworld
        wp.launch(start_chunk, dim=1, inputs=[self._step, self._base])
        for _ in range(k):
            wp.launch(apply_controls, dim=(nw, self.nu), inputs=[self._step, self._table, d.ctrl])
            mjw.step(m, d)
            wp.launch(
                check_state,
                dim=nw,
                inputs=[d.qpos, d.qvel, self.max_speed, self._step, self._base, self._first_bad],
            )
            wp.launch(count_step, dim=1, inputs=[self._step])
