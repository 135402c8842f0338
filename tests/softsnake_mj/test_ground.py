"""The ground law (SPEC 4d) on the MuJoCo chain: what physics predicts of a body on the ground.

The law is the reference's compiled formula, evaluated inside every physics step on the tube
contacts sampled from the chain (the passive callback, ``softsnake_mj.law.kernel``), its
friction explicit (the step bound ``ground_rate``, ``softsnake_mj.model.timestep``). The
predictions are the reference tests' (tests/custom_model/test_ground.py); the tolerances are
justified at each test, the measured values are in docs/ground.md ("Checks").
"""

from __future__ import annotations

import numpy as np
import pytest

from compare.metrics import trajectory_metrics, water_metrics
from compare.tolerances import ENVELOPE_TARGETS, TOLERANCES
from custom_model import scenarios
from custom_model import simulate as simulate_reference
from custom_model.gaits import PAPER_GAITS
from custom_model.trajectory import Trajectory
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.law import tables
from softsnake_mj.model.timestep import derive_timestep, ground_rate
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water.mode import acting_ground
from tests.custom_model.test_ground import (
    DROP,
    SHALLOW,
    SHALLOW_WATER,
    SLIDES,
    V0,
    assert_rests,
    bent_at_rest,
    predicted_stopping_distance,
    resting,
    shallow_share,
    sliding,
    stopping_distance,
)

GAIT1 = PAPER_GAITS["gait1"]


def test_mujoco_runs_the_ground_law_at_a_step_its_friction_allows():
    """A scenario with a ground gets the law (``MjcfOptions.ground`` None means "law"), its
    tables carry the ground, and the derived step resolves the friction's explicit rate:
    dt <= MAX_DAMPING_STEP / ground_rate (ground_rate = max(mu_max g / v_s, c_g / lambda) =
    981 /s at the defaults, the sticking friction's damper)."""
    s = resting(0.1)
    assert acting_ground(s.ground, MjcfOptions()) == "law"
    snake = SnakeModel.build(s)
    assert snake.ground == "law" and snake.readout.has_ground
    assert tables.find(snake.model)[tables.S_GROUND] > 0.0
    rate = ground_rate(s.params, s.ground)
    mu = max(s.ground.mu_forward, s.ground.mu_backward, s.ground.mu_lateral)
    assert rate == pytest.approx(mu * s.params.gravity / s.ground.slip_speed)
    dt = derive_timestep(s.params, s.water, snake.options, s.ground)
    assert snake.model.opt.timestep == pytest.approx(dt)
    assert dt * rate <= tables.MAX_DAMPING_STEP * (1 + 1e-12)


@pytest.mark.slow
def test_gait2_crawls_alike_at_twice_the_derived_step():
    """Past the derived step the stepper splits each law step whose dt x rate exceeds
    MAX_DAMPING_STEP, where the friction sticks (``softsnake_mj.stepper``), so twice the step
    stays stable; and a slow crawl's speed carries no step error worth the name: gait 2 over
    two periods crawls at 1/540 s as at the derived 1/1110 s within 0.2 %, the bound
    docs/suite.md states for the paper's gaits (measured 0.06 %, 0.005 % over the study's
    three periods; the omega = 2 rad/s wave moves 7 %: "Speed of the crawl task")."""
    s = scenarios.crawl(PAPER_GAITS["gait2"], duration=2 * PAPER_GAITS["gait2"].period)
    dt = derive_timestep(s.params, s.water, MjcfOptions(), s.ground)
    assert dt == pytest.approx(1 / 1110)
    speed = {  # 1/540 s: the divisor of 1/30 s next to 2 dt (the outputs fall on steps)
        n: simulate(s, MjcfOptions(timestep=1 / n)).swimming_speed(s.gait.period)
        for n in (1110, 540)
    }
    assert speed[540] == pytest.approx(speed[1110], rel=2e-3)


# -- 1. resting on dry ground -------------------------------------------------------------------
def test_the_crawl_start_rests_at_lambda_g_over_k_g():
    """The reference's rest (``statics.rest_equilibrium``) mapped to the chain is the chain's:
    a straight chain's contact samples are the reference's to round-off (its nodes lie on the
    straight axis, tests/softsnake_mj/test_volume.py), so after 0.5 s the penetration is
    lambda g / k_g within 1e-9 m (1 % would be 2.7 um), level within 1e-9 rad, and the
    normal forces sum to the weight within 1e-9 (what it reaches: 1e-15, round-off)."""
    s = resting(0.5)
    assert_rests(simulate(s), s, depth_tol=1e-9, force_tol=1e-9)


def test_a_dropped_chain_settles_at_lambda_g_over_k_g():
    """Dropped from 3 mm, the chain settles as the reference does (the same bounce, decaying
    at ~52 /s: 3 mm e^-31 after 0.6 s), to round-off: the same bounds as the rest."""
    s = resting(0.6, rise=DROP)
    assert_rests(simulate(s), s, depth_tol=1e-9, force_tol=1e-9)


# -- 2. sliding to a stop -----------------------------------------------------------------------
@pytest.mark.parametrize("direction", list(SLIDES))
def test_a_slid_chain_stops_after_v0_squared_over_2_mu_g(direction: str):
    """From V0 = 0.3 m/s (qd0 mapped by ``qvel_from_reference``) the chain stops after
    v0^2 / (2 mu g) within 3 % (SPEC 4d), and within v0 dt / 2 + 1e-4 of the distance of the
    reference's prediction (``predicted_stopping_distance``): MuJoCo's semi-implicit Euler,
    x_(n+1) = x_n + dt v_(n+1), comes up short by v0 dt / 2 (0.14 mm at dt = 1/1110 s) under
    a constant deceleration, and 1e-4 is the reference's own bound on the prediction."""
    s = sliding(direction, 0.6)
    traj = simulate(s)
    dt = traj.metadata["solver"]["timestep"]
    unit = np.array([*SLIDES[direction][0], 0.0])
    mu = getattr(s.ground, SLIDES[direction][1])
    first_frame = (traj.com[1] - traj.com[0]) @ unit * s.output_rate
    # it starts at V0: over the first frame the mean speed is V0 - mu g / (2 * 30 Hz)
    assert first_frame == pytest.approx(V0 - 0.5 * mu * s.params.gravity / s.output_rate, rel=0.01)
    distance = float((traj.com[-1] - traj.com[0]) @ unit)
    ideal = stopping_distance(direction)
    assert distance == pytest.approx(ideal, rel=0.03)
    bound = 0.5 * V0 * dt + 1e-4 * ideal
    assert abs(distance - predicted_stopping_distance(direction, s)) < bound
    assert np.linalg.norm(traj.com[-1] - traj.com[-2]) * s.output_rate < 1e-6 * V0


# -- 3. rest --------------------------------------------------------------------------------------
@pytest.mark.slow
def test_a_chain_at_rest_stays_put():
    """The bent body at rest under held pressures (gait 1's at t = 0) moves less than 0.1 mm
    in 10 s. The reference's rest is not exactly the bent chain's (its arcs are split into
    straight links), so the chain first settles into its own (measured 0.2 um) while the
    regularised friction holds it: any residual horizontal force would creep it at
    F v_s / (mu N)."""
    traj = simulate(bent_at_rest(10.0))
    moved = np.linalg.norm(traj.backbone - traj.backbone[0], axis=-1).max()
    assert moved < 1e-4


# -- 4. shallow water -----------------------------------------------------------------------------
@pytest.mark.slow
def test_in_shallow_water_the_ground_carries_the_statics_share():
    """Ground 6 mm below the surface, the volume law and the ground law acting: the chain's
    resting share of the weight on the ground is ``shallow_share`` (0.1407) within 1e-6, at
    the crawl's start and after a drop from 3 mm settles (2 s, the heave decaying at ~22 /s).
    The straight chain's hull slices and tube contacts are the reference's to round-off
    (test_volume.py), so only the settling is left (measured 3e-11); water and ground
    together carry the weight within the same bound."""
    expected = shallow_share(resting(1.0, SHALLOW, SHALLOW_WATER))
    for rise, duration in ((0.0, 0.5), (DROP, 2.0)):
        s = resting(duration, SHALLOW, SHALLOW_WATER, rise=rise)
        traj = simulate(s)
        assert traj.slice_area is not None and traj.contact_normal is not None  # both act
        weight = s.params.weight
        assert traj.ground_force[-1, 2] / weight == pytest.approx(expected, abs=1e-6)
        total = traj.ground_force[-1, 2] + traj.water_force[-1, 2]
        assert total / weight == pytest.approx(1.0, abs=1e-6)


def _shallow_gait1(periods: int) -> tuple[Trajectory, Trajectory, float]:
    """Gait 1 in the shallow water for ``periods`` gait periods from rest on the bottom, on
    the reference and on MuJoCo, and the resting share of the weight on the ground."""
    s = scenarios.crawl(
        GAIT1, ground=SHALLOW, water=SHALLOW_WATER, duration=periods * GAIT1.period,
        name="shallow",
    )  # fmt: skip
    return simulate_reference(s), simulate(s), shallow_share(s)


# The cross-validation's metrics of a crawl in shallow water (compare/tolerances.py): paths,
# shape and heading, the water's forces. Not "equilibrium_force": in shallow water the water
# carries ~86 % of the weight, the ground the rest; the balance is checked on their sum.
CROSS_METRICS = (
    "head_rms", "head_max", "tail_rms", "tail_max", "com_rms", "com_max", "bend_rms",
    "extension_rms", "heading_rms", "water_fz_rms", "water_fxy_rms", "displaced_volume_rms",
)  # fmt: skip


def _assert_cross_validated(ref: Trajectory, mj: Trajectory, share: float) -> None:
    """Every CROSS_METRICS tolerance holds; on both, water and ground together carry the
    weight on average within equilibrium_force's 0.5 %, and the ground its resting share
    within 1e-4 of the weight: the gait bends the body in the horizontal plane, which moves
    neither its slices' nor its contacts' depths, so the split stays the height's (measured
    5e-7 on the reference and 1.2e-6 on MuJoCo over three periods)."""
    s = scenarios.crawl(GAIT1, ground=SHALLOW, water=SHALLOW_WATER, duration=ref.t[-1])
    metrics = {m.name: m for m in trajectory_metrics(s, ref, mj) + water_metrics(s, ref, mj)}
    for name in CROSS_METRICS:
        assert TOLERANCES[name].passes(metrics[name].value), (name, metrics[name].value)
    weight = s.params.weight
    for traj in (ref, mj):
        total = traj.ground_force[:, 2] + traj.water_force[:, 2]
        assert abs(total.mean() / weight - 1.0) < TOLERANCES["equilibrium_force"].hi
        assert traj.ground_force[:, 2].mean() / weight == pytest.approx(share, abs=1e-4)


@pytest.mark.slow
def test_gait1_in_shallow_water_agrees_over_one_period():
    """One period of gait 1 in shallow water: the MuJoCo law path and the reference agree
    within the cross-validation's tolerances (``_assert_cross_validated``; measured head RMS
    0.0030 L against 0.05 L, bend RMS 8e-5 rad against 0.15 rad)."""
    _assert_cross_validated(*_shallow_gait1(1))


@pytest.mark.slow
def test_gait1_in_shallow_water_crawls_at_the_reference_speed():
    """Three periods of gait 1 in shallow water (the study's length): the cross-validation's
    tolerances hold, the crawling speed over the last two periods agrees within
    speed_ratio_volume (10 %) and the "law" envelope's speed_error (5 %), the direction within
    swimming_heading (15 deg). Measured: 0.552 mm/s (reference), 0.544 mm/s (MuJoCo), ratio
    0.986, 0.44 deg."""
    ref, mj, share = _shallow_gait1(3)
    _assert_cross_validated(ref, mj, share)
    period = GAIT1.period
    vr, vm = ref.swimming_speed(period), mj.swimming_speed(period)
    assert vr > 0.0
    assert TOLERANCES["speed_ratio_volume"].passes(vm / vr)
    assert ENVELOPE_TARGETS["law"]["speed_error"].passes(abs(vm - vr) / vr)
    turn = ref.swimming_heading(period) - mj.swimming_heading(period)
    heading = abs(np.degrees(np.angle(np.exp(1j * turn))))  # wrapped to (-180, 180]
    assert TOLERANCES["swimming_heading"].passes(heading)
