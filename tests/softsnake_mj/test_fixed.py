"""Fixed actuator tendons (``MjcfOptions.actuation="fixed"``), the start's transient refinement
and the free-space momentum of the chain."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from custom_model import GAIT1, Gait, Scenario, SnakeParams, WaterParams
from custom_model.scenarios import gait1
from softsnake_mj import MjcfOptions, compile_model, simulate
from softsnake_mj.law.readout import LawReadout
from softsnake_mj.model import (
    chain_geometry,
    qpos_from_reference,
    qvel_from_reference,
    reference_from_qpos,
)

FIXED = dict(links_per_module=5, actuation="fixed", integrator="Euler", timestep=1 / 240)


def test_fixed_tendon_lengths_are_the_reference_extensions() -> None:
    """l = sum s + r sum theta: at the chain pose of any Q the tendons measure the reference's
    actuator extensions l_ja exactly (the sensor length is l, i.e. the length less L0)."""
    p = SnakeParams()
    model = compile_model(p, WaterParams(), MjcfOptions(**FIXED))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.zeros(p.n_dof)
        q[0:3] = rng.normal(scale=0.1, size=3)
        q[3:6] = rng.uniform(-0.5, 0.5, size=3)
        q[6:] = rng.uniform(-0.02, 0.06, size=p.n_actuators)
        data.qpos[:] = qpos_from_reference(q, p, 5, "fixed")
        mujoco.mj_fwdPosition(model, data)
        ids = [
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, f"actuator{j}{a}")
            for j in range(1, 4)
            for a in (1, 2)
        ]
        np.testing.assert_allclose(data.ten_length[ids], q[6:], rtol=0, atol=1e-15)
        np.testing.assert_allclose(reference_from_qpos(data.qpos, p, 5, "fixed"), q, atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("links", [5, 10, 20])
def test_modal_coupling_makes_every_uneven_mode_equally_stiff(links: int) -> None:
    """The coupling's stiffness on one module's joints (the joint springs plus what each
    actuator tendon carries beyond the McKibben K, (k_t - K) J^T J, read from the compiled
    model) is k_c (I - 1 1^T / N) on its slides and on its hinges, with no slide-hinge
    coupling: the uniform mode (the module's own bend or extension, the actuators' business)
    has none and every uneven mode has k_c (``coupling_gains``), the neighbour springs'
    stiffest mode. Tolerance: the MJCF writes k_c and K - k_c / (2 N) with 12 significant
    digits (``xmlfmt.num``, at most 5e-12 relative each), and the uniform mode is the
    difference k_c - 2 N (K - k_t) of two terms of size k_c: it keeps up to 2 k_c x 5e-12;
    the uneven modes (k_c alone) and the slide-hinge block (the two tendons' cancelling
    +-r terms) are k_c and 0 to the same digits."""
    from softsnake_mj.model import coupling_gains
    from softsnake_mj.model.root import joint_addresses

    p = SnakeParams()
    model = compile_model(p, WaterParams(), MjcfOptions(links_per_module=links))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    gains = coupling_gains(p, links, "fixed")
    slide_adr, hinge_adr = joint_addresses(p.n_modules * links, "middle")
    qpos_to_dof = {int(model.jnt_qposadr[j]): int(model.jnt_dofadr[j]) for j in range(model.njnt)}
    assert model.ntendon == 2 * p.n_modules  # the actuator tendons alone
    for j in range(p.n_modules):
        module = slice(j * links, (j + 1) * links)
        dofs = [qpos_to_dof[int(a)] for a in (*slide_adr[module], *hinge_adr[module])]
        joints = [int(np.flatnonzero(model.jnt_dofadr == d)[0]) for d in dofs]
        stiff = np.diag(model.jnt_stiffness[joints])
        for a in (1, 2):
            tid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, f"actuator{j + 1}{a}")
            jac = _dense_tendon_row(model, data, tid)[dofs]
            stiff += (model.tendon_stiffness[tid] - p.stiffness) * np.outer(jac, jac)
        digits = 5e-12  # 12 significant digits
        cross = digits * gains["slide"][0] * p.radius
        np.testing.assert_allclose(stiff[:links, links:], 0.0, atol=cross)
        for kind, block in (("slide", stiff[:links, :links]), ("hinge", stiff[links:, links:])):
            k_c = gains[kind][0]
            eig = np.linalg.eigvalsh(block)
            np.testing.assert_allclose(eig[0], 0.0, atol=2 * k_c * digits)
            np.testing.assert_allclose(eig[1:], k_c, rtol=2 * digits)


def _dense_tendon_row(model: mujoco.MjModel, data: mujoco.MjData, tid: int) -> np.ndarray:
    """Fixed tendon ``tid``'s Jacobian row (nv,): its joints' coefficients (wrap_prm)."""
    row = np.zeros(model.nv)
    adr, num = model.tendon_adr[tid], model.tendon_num[tid]
    for w in range(adr, adr + num):
        row[model.jnt_dofadr[model.wrap_objid[w]]] += model.wrap_prm[w]
    return row


def test_fixed_actuators_rest_at_the_reference_bend() -> None:
    """Under constant pressures the tendon tension vanishes at l = k_p P / K, so the chain
    settles at the reference's bend and extension exactly (no chord error as spatial tendons)."""
    p = SnakeParams(gravity=0.0)
    pressures = (2.0, 0.5, 1.0, 1.0, 0.0, 3.0)
    sc = Scenario("rest", p, WaterParams(model="none"), Gait.constant(pressures), 12.0)
    tr = simulate(sc, MjcfOptions(**FIXED))
    l_rest = p.pressure_gain * np.array(pressures) / p.stiffness
    phi = (l_rest[0::2] - l_rest[1::2]) / (2 * p.radius)
    # rtol 1e-5: the start's step error leaves the free chain turning slowly (momentum drift),
    # whose centrifugal load offsets the bend by ~1e-6 relative (measured 9e-7); the spatial
    # tendons' chord error is ~phi^3 / (24 N^2), 3e-3 relative here.
    np.testing.assert_allclose(tr.bend[-1], phi, rtol=1e-5, atol=1e-5)
    ext = 0.5 * (l_rest[0::2] + l_rest[1::2])
    np.testing.assert_allclose(tr.extension[-1], ext, rtol=1e-5, atol=1e-7)


def free_drift(options: MjcfOptions, ramp_time: float = 0.0, duration: float = 3.0) -> float:
    """Centre-of-mass displacement [m] of gait 1 in free space (no water, no gravity): the
    reference conserves momentum (it moves 0.02 mm in 10 s), so all of it is step error."""
    p = SnakeParams(gravity=0.0)
    gait = dataclasses.replace(GAIT1, ramp_time=ramp_time)
    q0 = np.zeros(p.n_dof)
    q0[6:] = p.pressure_gain * gait.offset / p.stiffness
    sc = Scenario("free", p, WaterParams(model="none"), gait, duration, tuple(q0))
    tr = simulate(sc, options)
    return float(np.linalg.norm(tr.com[-1] - tr.com[0]))


# The plain mechanism (spatial tendons, implicitfast, the tail root, no refined start), where
# the free-space drift was measured (131 mm in 10 s at 1/240 s, 33 mm at 1/960 s). The scenarios
# of free_drift have no water (WaterParams(model="none")).
BEFORE = dict(
    links_per_module=5, actuation="spatial", integrator="implicitfast", root="tail",
    transient_substeps=1,
)  # fmt: skip


@pytest.mark.parametrize("extra", [BEFORE, {**BEFORE, **FIXED}], ids=["spatial", "fixed"])
def test_free_space_drift_falls_with_the_step(extra) -> None:
    """The drift is first order in h (measured: 131 mm in 10 s at 1/240 s, 33 mm at 1/960 s):
    halving the step must at least roughly halve it."""
    kw = {k: v for k, v in extra.items() if k != "timestep"}
    coarse = free_drift(MjcfOptions(**kw, timestep=1 / 240))
    fine = free_drift(MjcfOptions(**kw, timestep=1 / 480))
    assert coarse > 1e-3  # the effect under test exists at 1/240 s
    assert fine < 0.6 * coarse


def test_transient_refinement_cuts_the_stepped_on_drift() -> None:
    """The stepped-on drift builds up in the first ~0.25 s of violent joint rates: 16
    substeps there cut it (measured 131 -> 8 mm over 10 s)."""
    plain = free_drift(MjcfOptions(**{**BEFORE, "timestep": 1 / 240}))
    refined = free_drift(MjcfOptions(**{**BEFORE, "timestep": 1 / 240, "transient_substeps": 16}))
    assert refined < 0.15 * plain


@pytest.mark.parametrize("actuation", ["spatial", "fixed"])
def test_middle_root_gives_the_same_chain(actuation) -> None:
    """With the free joint on the middle node the same Q, Q' put every body, skin point and
    tendon where the tail-rooted chain has them (the reversed joints keep the frames), and
    the maps invert exactly."""
    p, w = SnakeParams(), WaterParams()
    rng = np.random.default_rng(5)
    q = np.zeros(p.n_dof)
    q[0:3] = rng.normal(scale=0.1, size=3)
    q[3:6] = rng.uniform(-0.5, 0.5, size=3)
    q[6:] = rng.uniform(-0.02, 0.06, size=p.n_actuators)
    qd = rng.normal(scale=0.2, size=p.n_dof)
    out = {}
    for root in ("tail", "middle"):
        integrator = "implicitfast" if actuation == "spatial" else "Euler"  # implicit tendons
        o = MjcfOptions(links_per_module=5, actuation=actuation, root=root, integrator=integrator)
        model = compile_model(p, w, o)
        data = mujoco.MjData(model)
        data.qpos[:] = qpos_from_reference(q, p, 5, actuation, root)
        data.qvel[:] = qvel_from_reference(q, qd, p, 5, actuation, root)
        mujoco.mj_forward(model, data)
        readout = LawReadout(model, p, w, chain_geometry(p, w, 5), actuation)
        _, x, v = readout.rings(data)
        out[root] = (x, v, data.ten_length[:6].copy(), data.subtree_com[1].copy())
        back = reference_from_qpos(data.qpos, p, 5, actuation, root)
        np.testing.assert_allclose(back, q, atol=1e-12)
    (xt, vt, lt, ct), (xm, vm, lm, cm) = out["tail"], out["middle"]
    np.testing.assert_allclose(xm, xt, atol=1e-14)
    np.testing.assert_allclose(lm, lt, atol=1e-14)
    np.testing.assert_allclose(cm, ct, atol=1e-14)
    # qvel by central differences of the pose map (relative error ~1e-9 of rates ~1 m/s)
    np.testing.assert_allclose(vm, vt, atol=1e-8)


@pytest.mark.slow
@pytest.mark.parametrize("preset", [None, "fast"])
def test_free_space_drift_targets(preset) -> None:
    """The free-space targets over 10 s at the default options and the fast preset (the
    reference moves 0.02 mm): at most 2 mm with gait 1 faded in over 2 s, at most 20 mm
    stepped on (measured at the defaults 0.8 and 7.9 mm, 0.5 and 4.0 mm with a neighbour
    coupling; fast 1.0 and 8.9 mm; 17 and 131 mm with the plain mechanism, ``BEFORE``)."""
    options = MjcfOptions.fast() if preset else MjcfOptions()
    assert free_drift(options, ramp_time=2.0, duration=10.0) <= 2e-3
    assert free_drift(options, ramp_time=0.0, duration=10.0) <= 20e-3


def square_wave(freq: float):
    """Antagonistic 0 / 3 bar square wave at ``freq`` [Hz] on every module."""

    def pressures(t: float) -> np.ndarray:
        on = float(np.floor(2 * freq * t) % 2 == 0)
        out = np.empty(6)
        out[0::2], out[1::2] = 3.0 * on, 3.0 * (1.0 - on)
        return out

    return pressures


def run_pressures(function, options: MjcfOptions | None = None, duration: float = 4.0) -> None:
    base = gait1(duration=duration)
    gait = Gait.from_function(function)
    sc = Scenario("actions", base.params, base.water, gait, duration, base.q0)
    simulate(sc, options or MjcfOptions())


@pytest.mark.slow
@pytest.mark.parametrize("freq", [0.5, 2.0, 5.0, 10.0, 15.0])
def test_no_square_wave_diverges_on_the_fast_options(freq) -> None:
    """Property (``MjcfOptions.fast()``: middle root, fixed actuators): square waves of
    0 / 3 bar at 0.5-15 Hz and random pressures run 4 s without divergence."""
    run_pressures(square_wave(freq), MjcfOptions.fast())
    levels = np.random.default_rng(int(freq * 10)).uniform(0.0, 3.0, size=(41, 6))
    run_pressures(lambda t: levels[min(int(t / 0.1), 40)], MjcfOptions.fast())


@pytest.mark.slow
@pytest.mark.parametrize("freq", [0.5, 2.0, 5.0, 10.0, 15.0])
def test_square_waves_inside_the_range_do_not_diverge(freq) -> None:
    """Property (default options, tau = 0): 0 / 3 bar antagonistic square waves at 0.5-15 Hz
    run 4 s. With the plain mechanism (tail root, spatial tendons) 5-15 Hz drove the tail
    link's angular rate past MAX_SPEED (100 rad/s), even without water."""
    run_pressures(square_wave(freq))


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1])
def test_random_actions_inside_the_range_do_not_diverge(seed) -> None:
    """Property (default options): pressures drawn in [0, 3] bar, held 0.1 s each."""
    levels = np.random.default_rng(seed).uniform(0.0, 3.0, size=(41, 6))
    run_pressures(lambda t: levels[min(int(t / 0.1), 40)])
