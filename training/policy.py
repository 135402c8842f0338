"""A small policy for the soft-snake tasks: a learned periodic pattern plus linear steering.

For the 2n normalised commands u (``softsnake_mj.suite.actions``):

    u(t) = clip(b + a sin(w t) + c cos(w t) + K s, -1, 1),   w = W0 exp(theta_w)

with b, a, c (2n each) the pattern, K (2n x 2) the steering gain on s, the observed task
direction (cos, sin) from the body heading ("direction" observation), and the angular
frequency w around W0 = 1 rad/s (theta_w = 0). 10n + 1 parameters in all (31 for 3 modules).
A serpentine wave is such a pattern (the paper's gait 1 is b = 0, a and c of amplitude 1 with
the phases of SPEC 5, w = 0.5 rad/s): the search starts from the zero pattern, not from it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

W0 = 1.0  # rad/s, the frequency at theta_w = 0


class PeriodicPolicy:
    """The policy's parameter layout and its action.

    Args:
        n_actuators: 2n.
    """

    def __init__(self, n_actuators: int) -> None:
        if not isinstance(n_actuators, int) or n_actuators < 2 or n_actuators % 2:
            raise ValueError(f"n_actuators must be an even integer >= 2, got {n_actuators!r}")
        self.n = n_actuators

    @property
    def size(self) -> int:
        """Number of parameters: 3 x 2n pattern, 2n x 2 steering, 1 frequency."""
        return 5 * self.n + 1

    def split(self, theta: np.ndarray) -> tuple[np.ndarray, ...]:
        """(b, a, c, K, theta_w) of a parameter vector."""
        theta = np.asarray(theta, float)
        if theta.shape != (self.size,):
            raise ValueError(f"policy parameters must have shape ({self.size},), got {theta.shape}")
        n = self.n
        b, a, c = theta[:n], theta[n : 2 * n], theta[2 * n : 3 * n]
        k = theta[3 * n : 5 * n].reshape(n, 2)
        return b, a, c, k, theta[-1]

    def omega(self, theta: np.ndarray) -> float:
        """The pattern's angular frequency w [rad/s]."""
        return W0 * math.exp(float(self.split(theta)[4]))

    def action(
        self, theta: np.ndarray, t: float, observation: Mapping[str, np.ndarray]
    ) -> np.ndarray:
        """u at time t [s] given the observation (its "direction")."""
        b, a, c, k, _ = self.split(theta)
        w = self.omega(theta)
        s = np.asarray(observation["direction"], float)
        u = b + a * math.sin(w * t) + c * math.cos(w * t) + k @ s
        return np.clip(u, -1.0, 1.0)


def wave_theta(
    policy: PeriodicPolicy,
    omega: float,
    delta: float = math.pi / 8,
    actuator_phase: float = math.pi,
) -> np.ndarray:
    """The parameters of SPEC 5's wave (A = offset = 1.5 bar: u = sin(omega t + (k-1)
    actuator_phase + (j-1) delta)) at ``omega`` [rad/s]: the paper's serpentine wave with the
    default actuator phase pi (gait 1 is omega = 0.5), an extension wave with 0."""
    theta = np.zeros(policy.size)
    n = policy.n
    i = np.arange(n)
    phase = (i % 2) * actuator_phase + (i // 2) * delta
    theta[n : 2 * n] = np.cos(phase)  # sin(w t + phi) = sin(w t) cos(phi) + cos(w t) sin(phi)
    theta[2 * n : 3 * n] = np.sin(phase)
    theta[-1] = math.log(omega / W0)
    return theta
