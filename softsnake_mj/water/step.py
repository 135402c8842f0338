"""One "points" water step: the law between ``mj_step1`` and ``mj_step2``, substepped where the
explicit support damping would reverse a body's heave (a splash or a deep roll)."""

from __future__ import annotations

import math

import mujoco

from .skin import SkinKernel

# Largest explicit damping factor dt x rate of a "points" step before it is split (at 1 a
# body's heave stops dead in one step; beyond, the velocity reverses: a numerical bounce).
MAX_DAMPING_STEP = 0.9


def _finish_split(model: mujoco.MjModel, data: mujoco.MjData, rate: float, law) -> None:
    """``mj_step2``, or, when dt x rate > MAX_DAMPING_STEP, n substeps of dt / n with the water
    law re-evaluated at each (``law(data)`` after every substep's ``mj_step1``; None where the
    law runs inside MuJoCo's step, the plugin, whose first substep then redoes the velocity
    stage at dt / n). The model's timestep is restored afterwards."""
    dt = model.opt.timestep
    if rate * dt <= MAX_DAMPING_STEP:
        mujoco.mj_step2(model, data)
        return
    n = math.ceil(rate * dt / MAX_DAMPING_STEP)
    model.opt.timestep = dt / n
    try:
        if law is None:
            mujoco.mj_fwdVelocity(model, data)  # the plugin's forces for the substep
        mujoco.mj_step2(model, data)
        for _ in range(n - 1):
            mujoco.mj_step1(model, data)
            if law is not None:
                law(data)
            mujoco.mj_step2(model, data)
    finally:
        model.opt.timestep = dt


def finish_points_step(
    model: mujoco.MjModel, data: mujoco.MjData, kernel: SkinKernel, rate: float
) -> None:
    """Complete a "points" water step after ``mj_step1`` and ``kernel.step_forces`` (which
    returned ``rate`` [1/s]): ``mj_step2``, or, when dt x rate > MAX_DAMPING_STEP, n substeps
    of dt / n with the water re-evaluated at each, so the explicit support damping damps by
    1 - (dt / n) rate instead of reversing the heave (the reference, solved implicitly, never
    bounces numerically). The model's timestep is restored afterwards.
    """
    _finish_split(model, data, rate, kernel.step_forces)


def finish_plugin_step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Complete a "points" step after ``mj_step1`` where the compiled plugin runs the law (it
    left its damping rate in ``plugin_state[0]``), split as :func:`finish_points_step` splits
    the numpy path's: ``mj_step2``, or, where dt x rate > MAX_DAMPING_STEP, the velocity stage
    redone at dt / n (the plugin's damping then unscaled) and n substeps, the law re-evaluated
    at each. The same physics as the numpy path, step for step."""
    _finish_split(model, data, float(data.plugin_state[0]), None)


def plugin_points_step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """One "points" step with the law in the compiled plugin: ``mj_step1`` (which evaluates
    it) and :func:`finish_plugin_step` (tests/softsnake_mj/test_plugin.py)."""
    mujoco.mj_step1(model, data)
    finish_plugin_step(model, data)
