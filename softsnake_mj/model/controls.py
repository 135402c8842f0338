"""Which of the model's actuators take a control: the pressures, first, ctrl[0 : 2 n].

The native water's support actuators (``softsnake_mj.model.native``) come after them and take
none (gain 0: their force is their bias alone), so every caller that commands pressures sets
the first ``pressure_count`` controls and leaves the rest at 0.
"""

from __future__ import annotations

import mujoco
import numpy as np


def pressure_count(model: mujoco.MjModel) -> int:
    """The number 2 n of pressure actuators ``pressure{j}{a}`` (the model's first ones)."""
    count = 0
    while count < model.nu and model.actuator(count).name.startswith("pressure"):
        count += 1
    return count


def full_controls(model: mujoco.MjModel, pressures: np.ndarray) -> np.ndarray:
    """``pressures`` (..., 2 n) [bar] as the model's whole control vector (..., nu): zeros
    for the support actuators after them."""
    pressures = np.asarray(pressures, float)
    n = pressure_count(model)
    if pressures.shape[-1] != n:
        raise ValueError(f"pressures must have {n} columns (2 n), got shape {pressures.shape}")
    if model.nu == n:
        return pressures
    out = np.zeros((*pressures.shape[:-1], model.nu))
    out[..., :n] = pressures
    return out
