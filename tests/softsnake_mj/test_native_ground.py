"""MuJoCo's native ground contacts (``MjcfOptions(ground="native")``): what physics predicts.

The tubes' capsules touch the plane through explicit contact pairs on an elliptic cone, their
soft-contact parameters calibrated to the law's spring, damper and friction slope
(``softsnake_mj.model.native_ground``; the derivation and the measured figures are in
docs/native-ground.md). The predictions are the ground law's (SPEC 4d) where MuJoCo expresses
it: the rest, the bounce, the stopping distances with isotropic friction, an isotropic crawl;
with the law's anisotropic friction the native contacts take its symmetric part, and the
stopping distances show that mapping.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest
from scipy.optimize import curve_fit

from compare.metrics import trajectory_metrics
from custom_model import scenarios
from custom_model import simulate as simulate_reference
from custom_model.gaits import PAPER_GAITS
from custom_model.params import GroundParams
from softsnake_mj import MjcfOptions, simulate
from softsnake_mj.model import chain_geometry, native_ground
from softsnake_mj.model.assemble import probe_model
from softsnake_mj.model.scene import scene_tree
from softsnake_mj.model.timestep import (
    SAFETY,
    SAFETY_NATIVE_GROUND,
    derive_timestep,
    stability_limit,
)
from softsnake_mj.simulate import SnakeModel
from softsnake_mj.water import ground_readout
from tests.custom_model.test_ground import (
    DRY,
    GROUND,
    PARAMS,
    SLIDES,
    V0,
    body_length,
    lever_loss,
    penetration,
    resting,
    resting_penetration,
    tilt,
)

NATIVE = MjcfOptions(ground="native")
ISOTROPIC = GroundParams(mu_forward=0.14, mu_backward=0.14, mu_lateral=0.14)


def native(**fields: object) -> MjcfOptions:
    """The native ground at the default ground's derived step (one derivation for the file:
    the step depends on the contacts' stiffness and masses, not on the friction)."""
    step = derive_timestep(PARAMS, DRY, NATIVE, GROUND)
    return MjcfOptions(**{"ground": "native", "timestep": step, **fields})


def advance(snake: SnakeModel, seconds: float) -> None:
    """Step the snake's data at the held controls of its scenario's start."""
    snake.data.ctrl[:] = snake.controls(np.array([0.0]))[0]
    for _ in range(round(seconds / snake.model.opt.timestep)):
        mujoco.mj_step(snake.model, snake.data)
    mujoco.mj_forward(snake.model, snake.data)


# -- the model -----------------------------------------------------------------------------------
def test_the_contacts_follow_the_tubes_in_the_laws_order():
    """One capsule per link, one pair each: K = 2 nb contacts, all pressing at the start, each
    counted once (the readout's normals sum to the solver's normal rows), in the law's order
    (capsule by capsule, tail to head, +r tube then -r: the points sit at +-r along their
    link's x, at the node or the end links' middle), their friction level, their frames
    across and along the body (what lets the friction differ per direction: the pairs'
    (mu_lateral, mu_axial))."""
    s = resting(0.1)
    snake = SnakeModel.build(s, native())
    m, d = snake.model, snake.data
    nb = 3 * 10 + 1
    assert m.npair == nb and m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    mu_axial, mu_lateral = native_ground.native_friction(GROUND)
    np.testing.assert_allclose(m.pair_friction[:, :2], [[mu_lateral, mu_axial]] * m.npair)
    assert d.ncon == 2 * nb
    fields = snake.native_ground.contacts(m, d)
    assert fields["contact_point"].shape == (2 * nb, 3)
    assert fields["contact_friction"].shape == (2 * nb, 3)
    assert np.all(fields["contact_friction"][:, 2] == 0.0)
    normal_rows = d.efc_force[d.contact.efc_address[: d.ncon]]
    assert fields["contact_normal"].sum() == pytest.approx(normal_rows.sum(), rel=1e-12)
    link = np.repeat(np.arange(nb), 2)
    side = np.tile([1.0, -1.0], nb)  # per capsule: the +r tube, then the -r one
    ids = np.array([m.body(f"link{k}").id for k in link])
    frames = d.xmat[ids].reshape(-1, 3, 3)
    offset = np.einsum("kij,ki->kj", frames, fields["contact_point"] - d.xpos[ids])
    np.testing.assert_allclose(offset[:, 0], side * PARAMS.radius, atol=1e-9)
    geo = chain_geometry(PARAMS, DRY, 10)
    nodes = native_ground.contact_nodes(geo)
    np.testing.assert_allclose(offset[:, 2], (nodes - link) * 2 * geo.h, atol=1e-12)
    for c in range(d.ncon):
        frame = d.contact[c].frame.reshape(3, 3)
        body = m.geom_bodyid[d.contact[c].geom2]
        axes = d.xmat[body].reshape(3, 3)
        assert abs(frame[1] @ axes[:, 0]) == pytest.approx(1.0, abs=1e-9)  # across
        assert abs(frame[2] @ axes[:, 2]) == pytest.approx(1.0, abs=1e-9)  # along


BOXES = """<mujoco><option cone="{cone}"/><worldbody><geom type="plane" size="1 1 .1" condim="1"/>
{bodies}</worldbody></mujoco>"""
BOX = """<body pos="{x} 0 .0099"><freejoint/>
<geom type="box" size=".01 .01 .01" condim="{condim}" friction=".3 .2 .01"/></body>"""


@pytest.mark.parametrize("cone", ["elliptic", "pyramidal"])
def test_the_readouts_contact_forces_are_mj_contact_force(cone: str):
    """``ground_readout.contact_forces`` reads every contact's force at once as
    ``mj_contactForce`` does one by one, to the last bit (the same copies and sums): boxes of
    every contact dimension sliding on a plane, on either cone."""
    bodies = "".join(BOX.format(x=0.05 * i, condim=c) for i, c in enumerate((1, 3, 4, 6)))
    m = mujoco.MjModel.from_xml_string(BOXES.format(cone=cone, bodies=bodies))
    d = mujoco.MjData(m)
    d.qvel[0::6], d.qvel[1::6] = 0.2, -0.1
    for _ in range(20):
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    assert set(d.contact.dim) == {1, 3, 4, 6}  # every dimension, each box on its corners
    expected = np.zeros((d.ncon, 6))
    for c in range(d.ncon):
        mujoco.mj_contactForce(m, d, c, expected[c])
    assert np.abs(expected[:, 1:3]).max() > 1e-3  # the friction acts
    got = ground_readout.contact_forces(m, d, np.ones(d.ncon, bool))
    np.testing.assert_array_equal(got, expected[:, :3])


def test_the_native_ground_needs_the_robots_tree():
    """The pairs are calibrated on the compiled robot: a scene that only includes a robot
    file cannot be given them."""
    with pytest.raises(ValueError, match="ground_mode='native'"):
        scene_tree("robot.xml", DRY, "none", ground=GROUND, ground_mode="native")


def test_the_derived_step_keeps_the_chains_and_the_contacts_margins():
    """The derived step is the chain's own (SAFETY of its limit: the contacts' added masses
    hold them) and at most SAFETY_NATIVE_GROUND of the limit with the contacts."""
    model = probe_model(PARAMS, DRY, NATIVE, 1e-3, GROUND)
    chain = stability_limit(model, PARAMS, DRY, MjcfOptions())
    full = stability_limit(model, PARAMS, DRY, NATIVE, GROUND)
    dt = derive_timestep(PARAMS, DRY, NATIVE, GROUND)
    assert full < chain
    assert dt <= SAFETY * chain and dt <= SAFETY_NATIVE_GROUND * full
    assert dt == pytest.approx(1.0 / (30.0 * math.ceil(1.0 / (30.0 * SAFETY * chain))))


# -- 1. rest and bounce ---------------------------------------------------------------------------
def test_the_native_ground_rests_at_lambda_g_over_k_g_carrying_the_weight():
    """At rest MuJoCo's soft contact force is (a_ref - a_1) / R with a_1 = 0: the calibrated
    spring exactly, so after 0.5 s every contact penetrates lambda g / k_g = 0.269 mm (the
    extended body's lambda) within 1e-9 m, the body lies level within 1e-7 rad, the normal
    forces sum to the weight within 1e-9 and the friction is below 1e-5 of it (measured
    1.4e-10 m, 1.1e-8 rad, 1.7e-12 and 1.7e-6: what is left of the start, the reference's
    rest mapped to the chain, which the viscous slip inside the cone holds; bounds a
    margin of ten above)."""
    s = resting(0.5)
    traj = simulate(s, native())
    pen = penetration(traj, s.ground)
    assert np.abs(pen - resting_penetration(s)).max() < 1e-9
    roll, pitch = tilt(traj.contact_point[-1])
    assert roll < 1e-7 and pitch < 1e-7
    assert traj.contact_normal[-1].sum() == pytest.approx(s.params.weight, rel=1e-9)
    assert np.abs(traj.contact_friction[-1].sum(axis=0)).max() < 1e-5 * s.params.weight


def test_the_native_ground_bounces_as_the_law_at_rest():
    """A small heave (10 mm/s down, 52 um, no lift-off) on the settled body oscillates at the
    law's omega = sqrt(k_g L / m) = 191 rad/s and decays with its damping ratio at rest,
    c_g s(delta) L / (2 sqrt(k_g L m)) = 0.274 (s = delta / (delta + delta_s) = 0.57: the law's
    faded damping, which the native damper takes at the resting depth). Fitted over 60 ms at
    dt = 1e-4 s, within 0.5 % of the prediction with MuJoCo's added mass 1 / R of the normal
    rows (0.38 % of the body's mass, which lowers both by 0.19 %): the scheme's own error is
    sigma dt = 0.5 % on the decay (explicit damping) and (omega dt)^2 / 24 on the frequency;
    within 1 % of the law's."""
    s = resting(0.1)
    snake = SnakeModel.build(s, native(timestep=1e-4))
    m, d = snake.model, snake.data
    advance(snake, 0.3)
    cals = native_ground.capsule_calibrations(m, s.ground)
    k = 2 * sum(c.stiffness for c in cals)
    c = 2 * sum(c.damping for c in cals)
    added = 2 * sum(c.normal_mass for c in cals)
    mass = s.params.total_mass
    assert k == pytest.approx(s.ground.stiffness * body_length(s), rel=1e-12)
    z0 = d.subtree_com[1][2]
    d.qvel[2] -= 0.01
    n = 600
    t, z = np.empty(n), np.empty(n)
    for i in range(n):
        mujoco.mj_step(m, d)
        t[i], z[i] = (i + 1) * m.opt.timestep, d.subtree_com[1][2] - z0
    assert np.all(snake.native_ground.contacts(m, d)["contact_normal"] > 0.0)

    def wave(t, amp, sigma, omega, phase, shift):  # noqa: ANN001, ANN202
        return amp * np.exp(-sigma * t) * np.sin(omega * t + phase) + shift

    (_, sigma, omega_d, _, _), _ = curve_fit(wave, t, z, p0=(-5e-5, 50.0, 185.0, 0.0, 0.0))
    omega = math.hypot(sigma, omega_d)
    predicted = math.sqrt(k / (mass + added))
    ratio = c / (2 * math.sqrt(k * (mass + added)))
    assert omega == pytest.approx(predicted, rel=5e-3)
    assert sigma / omega == pytest.approx(ratio, rel=5e-3)
    g, length = s.ground, body_length(s)
    delta = resting_penetration(s)
    fade = delta / (delta + g.damping_depth)
    assert omega == pytest.approx(math.sqrt(g.stiffness * length / mass), rel=1e-2)
    law_ratio = g.damping * fade * length / (2 * math.sqrt(g.stiffness * length * mass))
    assert sigma / omega == pytest.approx(law_ratio, rel=1e-2)


# -- 2. sliding to a stop -------------------------------------------------------------------------
SLIDE_STEP = 1e-4  # s: the slide's step, fine enough that the viscous stop is resolved


def slide(direction: str, ground: GroundParams) -> tuple[float, float]:
    """The native body slid from V0 in ``direction`` on ``ground`` for 0.6 s at SLIDE_STEP:
    its CoM's distance along the direction [m] and MuJoCo's prediction
    of it (:func:`predicted_slide`)."""
    s = resting(0.6)
    qd0 = np.zeros(PARAMS.n_dof)
    qd0[:2] = V0 * np.array(SLIDES[direction][0])
    s = dataclasses.replace(s, ground=ground, qd0=tuple(qd0), name="slide")
    snake = SnakeModel.build(s, native(timestep=SLIDE_STEP))
    start = snake.data.subtree_com[1].copy()
    advance(snake, s.duration)
    unit = np.array([*SLIDES[direction][0], 0.0])
    distance = float((snake.data.subtree_com[1] - start) @ unit)
    return distance, predicted_slide(direction, s, snake.model)


def predicted_slide(direction: str, s: object, model: mujoco.MjModel) -> float:
    """The stopping distance [m] of the rigid body on MuJoCo's native friction: Coulomb on the
    cone (M a = -mu W), until the slip falls to v1 = mu g tau, below which the rows' slope C
    and added mass M_t hold it viscously (f = -(C v + M_t a), so (M + M_t) a = -C v, tau =
    (M + M_t) / C): D = v0^2 / (2 mu g) + mu g tau^2 / 2, less the semi-implicit Euler's
    v0 dt / 2 and the friction lever's ``lever_loss`` (the reference's, the same tubes)."""
    mu_axial, mu_lateral = native_ground.native_friction(s.ground)
    row = 0 if direction == "sideways" else 1  # across, along
    mu = (mu_lateral, mu_axial)[row]
    cals = native_ground.capsule_calibrations(model, s.ground)
    slope = 2 * sum(c.slip_damping[row] for c in cals)  # two contacts per pair
    added = 2 * sum(c.tangent_mass[row] for c in cals)
    g = PARAMS.gravity
    tau = (PARAMS.total_mass + added) / slope
    coulomb = V0**2 / (2 * mu * g) + 0.5 * mu * g * tau**2
    return (
        coulomb
        - 0.5 * V0 * SLIDE_STEP
        - lever_loss(
            direction,
            dataclasses.replace(
                s, ground=dataclasses.replace(s.ground, **{SLIDES[direction][1]: mu})
            ),
        )
    )


@pytest.mark.slow
@pytest.mark.parametrize("direction", list(SLIDES))
def test_isotropic_native_friction_stops_after_v0_squared_over_2_mu_g(direction: str):
    """With mu = 0.14 in every direction the native friction is the law's: on the cone
    Coulomb's, so from V0 = 0.3 m/s the body stops after v0^2 / (2 mu g) = 32.8 mm plus the
    viscous stop of MuJoCo's regularised slip (mu g tau^2 / 2 = 1e-3 of it: the rows' added
    mass, 3.8 times the body's, holds the slip viscous from 4.8 v_s down) less the step's
    v0 dt / 2 (4.6e-4) within 1e-4 of the distance (``predicted_slide``; measured 1.4e-5: the
    prediction's rigid body leaves out the chain's give; the law's own regularisation adds
    2.8e-4, ``regularised_stopping_distance``); within 5e-3 of v0^2 / (2 mu g) (5.5e-4)."""
    distance, predicted = slide(direction, ISOTROPIC)
    assert distance == pytest.approx(predicted, rel=1e-4)
    assert distance == pytest.approx(V0**2 / (2 * 0.14 * PARAMS.gravity), rel=5e-3)


@pytest.mark.slow
@pytest.mark.parametrize("direction", list(SLIDES))
def test_the_native_friction_is_the_laws_symmetric_part_per_direction(direction: str):
    """With the law's anisotropic friction the native contacts slide with mu_lateral across
    the body and the mean of mu_forward and mu_backward along it, head first or tail first
    alike (MuJoCo's friction is symmetric in each direction): the same prediction and bound
    (36.71 mm along, 22.93 mm across; measured within 1e-5)."""
    distance, predicted = slide(direction, GROUND)
    assert distance == pytest.approx(predicted, rel=1e-4)


# -- 3. an isotropic crawl against the reference --------------------------------------------------
def isotropic_crawl(duration: float) -> tuple[object, object, object]:
    """Gait 2 on the isotropic ground for ``duration`` on both backends."""
    s = scenarios.crawl(PAPER_GAITS["gait2"], ground=ISOTROPIC, duration=duration)
    return s, simulate_reference(s), simulate(s, native())


def path_errors(s, ref, mj) -> dict[str, float]:  # noqa: ANN001
    """The head and CoM RMS distances / L (``compare.metrics``)."""
    return {m.name: m.value for m in trajectory_metrics(s, ref, mj)}


def test_an_isotropic_native_crawl_follows_the_reference():
    """Where MuJoCo expresses the law's friction (isotropic) the first 4 s of gait 2 (the
    stepped-on start, the violent part) follow the reference's head and CoM within 0.005 L
    RMS, a tenth of the cross-validation's 0.05 L (measured 0.0016 L, 0.0006 L): the native's
    remaining differences are its discretisation (one contact per tube and link, half the
    law's 20 slices per module) and its contact dynamics (no damping fade, slip linear inside
    the cone, the friction rows' added mass)."""
    s, ref, mj = isotropic_crawl(4.0)
    err = path_errors(s, ref, mj)
    assert err["head_rms"] < 5e-3 and err["com_rms"] < 5e-3


@pytest.mark.slow
def test_an_isotropic_native_crawl_crawls_at_the_reference_speed():
    """Gait 2 over its first period on the isotropic ground: the native crawls within 10 % of
    the reference's speed (1.09 mm/s) and within 0.05 L of its head and CoM paths (the
    cross-validation's targets; measured +1.0 %, 0.0017 L, 0.0006 L)."""
    s, ref, mj = isotropic_crawl(13.0)
    period = s.gait.period
    assert mj.swimming_speed(period, 1) == pytest.approx(ref.swimming_speed(period, 1), rel=0.1)
    err = path_errors(s, ref, mj)
    assert err["head_rms"] < 0.05 and err["com_rms"] < 0.05
