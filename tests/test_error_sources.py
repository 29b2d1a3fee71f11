"""Error sources of the simulation (hsarm_core.simulate.sources, .budget) and their laws."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hsarm_core as hc
from hsarm_core.errors import ModelError
from hsarm_core.hardware import laws
from hsarm_core.simulate import DriveTrain, ErrorSources, SimulationConfig, simulate_move
from hsarm_core.simulate.budget import (
    SOURCE_NAMES,
    SOURCES,
    all_off,
    source_batch,
    source_config,
)
from hsarm_core.trajectory import cubic

ARCMIN = math.radians(1.0 / 60.0)
Q0 = np.radians([-20.0, 40.0, -10.0, -20.0, -20.0, -30.0])
QF = np.radians([10.0, 60.0, 10.0, 20.0, 10.0, 30.0])


@pytest.fixture(scope="module")
def hw(thesis_setup):
    return thesis_setup.hardware


@pytest.fixture(scope="module")
def arm():
    return hc.load_arm("thesis")


@pytest.fixture(scope="module")
def traj():
    return cubic(Q0, QF, 0.4)


@pytest.fixture(scope="module")
def base():
    return SimulationConfig(payload_kg=1.0, hold_time=0.3, seed=7)


# ----------------------------------------------------------------- the hysteresis law


def _deflection_cycle(drive, amplitude, steps=20000):
    """Quasi-static deflection cycle 0 -> +A -> -A -> +A of the spring + hysteresis element."""
    consts = drive.spring_constants
    H, kh = laws.hysteresis_parameters(drive.hysteresis_loss, drive.lost_motion, *consts)
    up = np.linspace(0.0, amplitude, steps)
    down = np.linspace(amplitude, -amplitude, 2 * steps)
    up2 = np.linspace(-amplitude, amplitude, 2 * steps)
    delta = np.concatenate([up, down[1:], up2[1:]])
    h = np.empty_like(delta)
    h[0] = 0.0
    for i in range(1, delta.size):
        h[i] = laws.hysteresis_torque_update(h[i - 1], delta[i] - delta[i - 1], kh, H)
    torque = laws.spring_torque(delta, *consts) + h
    return delta, torque, float(H), float(kh), steps


def _zero_crossing(delta, torque):
    i = int(np.flatnonzero(np.diff(np.sign(torque)) != 0)[0])
    f = torque[i] / (torque[i] - torque[i + 1])
    return delta[i] + f * (delta[i + 1] - delta[i])


def test_hysteresis_loop_width_energy_and_lost_motion_closed_form(hw):
    """A full load cycle to +/- rated torque: the loop is T(delta) +/- H once slipped; its
    width at zero torque is the catalogue's hysteresis loss; after a reversal the drive
    sticks over the lost motion; the energy per cycle is the area 4 H (A - H / k_h)."""
    for drive in {h.drive.name: h.drive for h in hw}.values():
        A = float(drive.deflection(drive.rated_torque))
        delta, torque, H, kh, n = _deflection_cycle(drive, A)
        down = slice(n - 1, 3 * n - 2)
        up = slice(3 * n - 2, None)
        width = _zero_crossing(delta[down], torque[down]) - _zero_crossing(delta[up], torque[up])
        np.testing.assert_allclose(width, drive.hysteresis_loss, rtol=1e-6)
        # the stick range after the reversal at +A: the element's torque goes +H -> -H
        h = torque - laws.spring_torque(delta, *drive.spring_constants)
        seg_d, seg_h = delta[down], h[down]
        stuck = np.abs(seg_h) < H * (1 - 1e-12)
        span = seg_d[stuck].max() - seg_d[stuck].min()
        np.testing.assert_allclose(span, drive.lost_motion, rtol=2e-3)
        # energy of the closed loop (from the reversal at +A round to +A)
        loop = slice(n - 1, None)
        work = np.trapezoid(torque[loop], delta[loop])
        np.testing.assert_allclose(work, laws.hysteresis_cycle_energy(A, kh, H), rtol=1e-5)
        assert work > 0


def test_hysteresis_parameters_of_the_catalogue(hw):
    d = hw[0].drive
    assert d.hysteresis_loss == pytest.approx(1.0 * ARCMIN)
    H, kh = laws.hysteresis_parameters(d.hysteresis_loss, d.lost_motion, *d.spring_constants)
    assert float(H) == pytest.approx(d.stiffness_k1 * d.hysteresis_loss / 2)
    assert float(kh) == pytest.approx(d.stiffness_k1)


# ----------------------------------------------------------------- the efficiency map


def test_efficiency_loss_matches_the_drive_efficiency(hw):
    """Loss at the input = (T / N)(1 / eta - 1) with eta the drive's efficiency map."""
    d = hw[0].drive
    w = 1500.0 * 2 * math.pi / 60 * np.ones(5)
    T = d.rated_torque * np.array([0.15, 0.3, 0.6, 1.0, 1.4])
    eta = d.efficiency(w, T, 30.0)
    eta_r = eta / d.torque_factor(T)
    loss = laws.efficiency_loss_torque(
        w, T, d.ratio, d.rated_torque, eta_r, d.efficiency_torque_factor, 1e-6
    )
    np.testing.assert_allclose(loss, T / d.ratio * (1 / eta - 1), rtol=1e-12)
    zero = laws.efficiency_loss_torque(
        1e3, 0.0, d.ratio, d.rated_torque, eta_r[0], d.efficiency_torque_factor, 1e-6
    )
    x1, y1 = d.efficiency_torque_factor[0]
    assert float(zero) == pytest.approx(d.rated_torque * x1 / (d.ratio * y1 * eta_r[0]))


# ----------------------------------------------------------------- configuration


def test_error_sources_validate_and_default_off():
    e = ErrorSources()
    assert not e.hysteresis and e.drive_loss == "friction" and not e.sensor_error
    assert SimulationConfig().errors == e
    with pytest.raises(ModelError, match=r"errors\.drive_loss: expected one of 'friction'"):
        ErrorSources(drive_loss="map")
    with pytest.raises(ModelError, match=r"errors\.sensor_noise_counts: must be >= 0"):
        ErrorSources(sensor_noise_counts=-1.0)
    with pytest.raises(ModelError, match="errors: unknown field 'noise'"):
        e.replace(noise=1.0)
    with pytest.raises(ModelError, match=r"config\.errors: expected ErrorSources"):
        SimulationConfig(errors={"hysteresis": True})
    with pytest.raises(ModelError, match="source: expected one of 'friction_variation'"):
        source_config("backlash")


def test_all_off_switches_every_source_off():
    cfg = SimulationConfig(
        friction_variation=0.1,
        start_offset_counts=2.0,
        errors=ErrorSources(hysteresis=True, sensor_noise_counts=1.0),
    )
    off = all_off(cfg)
    assert off.errors == ErrorSources() and not off.quantization
    assert off.friction_variation == 0 and off.start_offset_counts == 0
    full = source_config("all", cfg)
    assert full.errors.hysteresis and full.errors.drive_loss == "efficiency"
    assert full.quantization and full.friction_variation == pytest.approx(0.1)


def test_drive_train_carries_the_catalogue_numbers(hw):
    dt = DriveTrain.from_hardware(hw)
    assert dt.efficiency_table.shape[0] == 6 and dt.efficiency_table.shape[2] == 2
    assert dt.sensor_is_resolver.tolist() == [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    assert dt.sensor_error_cycles.tolist() == [2.0, 2.0, 2.0, 1000.0, 1000.0, 1000.0]


# ----------------------------------------------------------------- in the plant


def test_hysteresis_in_the_plant_keeps_the_energy_balance(arm, hw, traj, base):
    """The element's work enters the dissipated energy; the balance still closes."""
    cfg = base.replace(errors=ErrorSources(hysteresis=True), quantization=False)
    res = simulate_move(arm, hw, traj, config=cfg)
    eb = res.energy_balance()
    assert eb.relative_error < 1e-4
    H = laws.hysteresis_parameters(
        res.drive_train.hysteresis_loss,
        res.drive_train.lost_motion,
        *res.drive_train.spring_constants,
    )[0]
    from hsarm_core.simulate.plant import STATE

    h_end = res.final_state[STATE.slice("hyst", 6)]
    assert np.all(np.abs(h_end) <= H + 1e-12)
    assert np.any(h_end != res.initial_state[STATE.slice("hyst", 6)])


def test_efficiency_map_in_the_plant_changes_the_losses(arm, hw, traj, base):
    fr = simulate_move(arm, hw, traj, config=base)
    em = simulate_move(
        arm, hw, traj, config=base.replace(errors=ErrorSources(drive_loss="efficiency"))
    )
    assert np.all(em.friction_work[-1] > 0)
    assert not np.allclose(em.friction_work[-1], fr.friction_work[-1])
    assert em.energy_balance().relative_error < 1e-4


def test_sources_off_reproduce_the_default_plant_exactly(arm, hw, traj, base):
    """Explicit zero-valued sources are today's plant, number for number."""
    a = simulate_move(arm, hw, traj, config=base)
    b = simulate_move(
        arm,
        hw,
        traj,
        config=base.replace(errors=ErrorSources(hysteresis_scale=2.0, drive_temperature_c=30.0)),
    )
    np.testing.assert_array_equal(a.q, b.q)


@pytest.mark.parametrize(
    "names", [(), ("quantization",), ("efficiency_map", "hysteresis"), SOURCE_NAMES]
)
def test_the_superset_plant_reproduces_the_plant_built_for_the_sources(arm, hw, traj, base, names):
    """One compiled plant with every term, the run-time parameters selecting them
    (ErrorSources.superset), runs what the plant built for exactly those sources runs;
    (N psi) / N instead of psi is the only difference (rounding)."""
    cfg = all_off(base)
    for s in SOURCES:
        if s.name in names:
            cfg = s.apply(cfg, 1.0)
    a = simulate_move(arm, hw, traj, config=cfg)
    b = simulate_move(arm, hw, traj, config=cfg.replace(errors=cfg.errors.replace(superset=True)))
    assert cfg.structure_key() != all_off(base).structure_key() or not names
    assert b.config.errors.superset
    np.testing.assert_allclose(b.q, a.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(b.q_meas, a.q_meas, rtol=0, atol=1e-12)
    np.testing.assert_allclose(b.current, a.current, rtol=1e-9, atol=1e-9)


def test_the_superset_plant_is_one_compiled_plant(arm, hw, base):
    from hsarm_core.simulate.plant import _plant_key

    dt = DriveTrain.from_hardware(hw)
    keys = set()
    for name in (None, *SOURCE_NAMES, "all"):
        cfg = source_config(name, base)
        keys.add(_plant_key(arm, dt, cfg.replace(errors=cfg.errors.replace(superset=True))))
    assert len(keys) == 1


# ----------------------------------------------------------------- the budget


RUNS = 5
#: RP of identical positions: the barycentre's rounding only [m]
ROUNDING = 1e-15


@pytest.fixture(scope="module")
def batches(arm, hw, traj, base):
    out = {None: source_batch(arm, hw, traj, None, config=base, runs=RUNS)}
    for name in SOURCE_NAMES:
        for scale in (1.0, 2.0):
            out[name, scale] = source_batch(
                arm, hw, traj, name, config=base, runs=RUNS, scale=scale
            )
    out["all"] = source_batch(arm, hw, traj, "all", config=base, runs=RUNS)
    return out


def test_all_sources_off_is_deterministic(batches):
    b = batches[None]
    # identical end positions, bit for bit; RP is zero up to the rounding of the barycentre
    assert np.all(b.positions == b.positions[0])
    assert np.all(b.sensor_positions == b.sensor_positions[0])
    assert b.statistics().repeatability < ROUNDING


@pytest.mark.parametrize("name", [s.name for s in SOURCES if s.kind == "random"])
def test_each_random_source_alone_gives_rp_and_doubling_increases_it(batches, name):
    rp1 = batches[name, 1.0].statistics().repeatability
    rp2 = batches[name, 2.0].statistics().repeatability
    assert rp1 > 0
    assert rp2 > rp1


@pytest.mark.parametrize("name", [s.name for s in SOURCES if s.kind == "systematic"])
def test_each_systematic_source_alone_moves_ap_not_rp(batches, name):
    b = batches[name, 1.0]
    assert np.all(b.positions == b.positions[0])
    assert b.statistics().repeatability < ROUNDING
    ap0 = batches[None].statistics().barycentre
    shift = np.linalg.norm(b.statistics().barycentre - ap0)
    assert shift > 0
    if next(s for s in SOURCES if s.name == name).scalable:
        shift2 = np.linalg.norm(batches[name, 2.0].statistics().barycentre - ap0)
        assert shift2 > shift


def test_the_source_method_does_not_see_the_homing_offset(batches):
    """The source read its own sensors: a zero offset moves the tool, not the reading."""
    b, none = batches["homing", 1.0], batches[None]
    moved = np.linalg.norm(b.statistics().barycentre - none.statistics().barycentre)
    seen = np.linalg.norm(b.sensor_statistics().barycentre - none.sensor_statistics().barycentre)
    assert moved > 10 * seen


def test_all_sources_on_and_seeded(arm, hw, traj, base, batches):
    b = batches["all"]
    assert b.statistics().repeatability > 0
    again = source_batch(arm, hw, traj, "all", config=base, runs=RUNS)
    np.testing.assert_array_equal(b.positions, again.positions)


def test_pose_read_after_settling(arm, hw, traj, base):
    b = source_batch(arm, hw, traj, "all", config=base, runs=3, settle_band=5e-6)
    assert np.all(np.isfinite(b.settling_times)) and np.all(b.settling_times >= 0)
    assert np.all(b.settling_times < base.hold_time)
    fixed = source_batch(arm, hw, traj, "all", config=base, runs=3)
    assert np.all(np.isnan(fixed.settling_times))
    assert np.all(np.linalg.norm(b.positions - fixed.positions, axis=1) <= 5e-6 + 1e-6)


def test_hysteresis_loop_in_the_closed_loop_plant(arm, hw):
    """A slow external load cycle +/- rated torque on joint 1 (vertical axis) while the
    servo holds: the drive's torque-deflection loop in the simulation has the catalogue's
    width at zero torque and the closed-form energy per cycle (damping adds a little)."""
    q0 = np.radians([0.0, 60.0, 0.0, 0.0, 0.0, 0.0])
    traj = cubic(q0, q0, 0.01)
    period, hold = 4.0, 8.0
    cfg = SimulationConfig(
        hold_time=hold, quantization=False, friction=False, errors=ErrorSources(hysteresis=True)
    )
    m = round((traj.duration + hold) / cfg.servo_period) + 1
    t = cfg.servo_period * np.arange(m)
    dist = np.zeros((m, 6))
    drive = hw[0].drive
    dist[:, 0] = drive.rated_torque * np.sin(2 * np.pi * t / period)
    res = simulate_move(arm, hw, traj, config=cfg, disturbance=dist)
    late = t > 0.5 * period  # on the loop (past the first loading)
    d, tau = res.deflection[late, 0], res.drive_torque[late, 0]
    i = np.flatnonzero(np.diff(np.sign(tau)) != 0)
    zeros = d[i] + (d[i + 1] - d[i]) * tau[i] / (tau[i] - tau[i + 1])
    assert zeros.size >= 3
    np.testing.assert_allclose(np.ptp(zeros), drive.hysteresis_loss, rtol=0.05)
    on = (t >= period) & (t <= 2 * period)  # one full cycle
    d, tau = res.deflection[on, 0], res.drive_torque[on, 0]
    H, kh = laws.hysteresis_parameters(
        drive.hysteresis_loss, drive.lost_motion, *drive.spring_constants
    )
    A = 0.5 * np.ptp(d)
    work = float(np.sum(0.5 * (tau[1:] + tau[:-1]) * np.diff(d)))
    loop = float(laws.hysteresis_cycle_energy(A, kh, H))
    assert loop <= abs(work) <= 1.1 * loop
