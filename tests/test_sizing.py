"""The co-design's sequential baseline (issue 13): the parts sized for the design
requirement before any cycle exists (:mod:`design.sizing`). The per-joint search against
brute-force enumeration of every combination (each evaluated on the whole arm with its
hardware applied), the chosen parts in an independent closed-loop validation on the
source's moves, and the one-line errors of bad input."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from design import design_to_arm
from design.codesign import CodesignSettings, JointOption, joint_checks
from design.sizing import SizingRequirement, size_parts, sizing_key
from hsarm.codesign import study_catalog
from hsarm.resolve import prepare_study
from hsarm_core.dynamics import inverse_dynamics, joint_to_actuator
from hsarm_core.errors import ModelError
from hsarm_core.hardware import JointHardware, apply_hardware, load_catalog
from hsarm_core.motion.envelope import motor_torque_at
from hsarm_core.validate import thesis_moves, validate_design

STUDY = "studies/codesign_cycle.yaml"
AMP400 = "servo_drive_400v_5a"  # the study's inline 400 V drive (an estimate, marked there)
SR = "kollmorgen_servostar_sr03000"
GOLD = "kollmorgen_goldline_b_102_a_21"
AM8122 = "beckhoff_am8122_0fh1"
AM8131 = "beckhoff_am8131_0fh0"


@pytest.fixture(scope="module")
def setup():
    s = prepare_study(STUDY)
    problem = s.problems["five_bar"]
    p = problem.parameters([v.start for v in problem.variables])
    arm = design_to_arm(s.base_arm, problem.mechanism, {k: float(v) for k, v in p.items()})
    catalog = study_catalog(load_catalog(), s.hardware)
    return s, arm, catalog


def _opt(motor: str, drive: str, amp: str) -> JointOption:
    return JointOption(motor, drive, amp, float(drive.rsplit("_", 1)[1]))


def _requirement(arm) -> SizingRequirement:
    return SizingRequirement(thesis_moves(arm), payload_kg=1.0, description="the source's moves")


def _whole_arm_passes(arm, hardware, requirement, joints) -> bool:
    """Every check of the chosen joints on every move, the whole arm with its hardware
    applied (reflected inertia inside the dynamics: no per-joint decomposition)."""
    req = requirement
    built = apply_hardware(arm, hardware)
    carried = built.with_payload(req.payload_kg)
    zero = joint_to_actuator(arm, np.zeros(arm.n_joints))
    for _, traj in req.moves:
        m = max(1, round(traj.duration / req.dt))
        q, qd, qdd = traj.evaluate(req.dt * np.arange(m))
        act = inverse_dynamics(carried, q, qd, qdd, coordinates="actuator")
        phid = joint_to_actuator(arm, qd) - zero
        phidd = joint_to_actuator(arm, qdd) - zero
        qe = np.asarray(traj.q_end, dtype=float)
        hold = inverse_dynamics(carried, qe, 0 * qe, 0 * qe, coordinates="actuator")
        for j in joints:
            h = hardware[j]
            w = h.ratio * phid[:, j]
            tm = motor_torque_at(h, act[:, j], w)
            cur = h.motor.current(tm)
            volt = h.motor.voltage(cur, w)
            drive = act[:, j] - h.reflected_inertia * phidd[:, j]
            hm = float(motor_torque_at(h, hold[j], 0.0))
            for c in joint_checks(j + 1, h, tm, drive, w, cur, volt, hm, float(hold[j]), 0, req.dt, req.ambient_c):  # fmt: skip
                if not c["passed"]:
                    return False
    return True


def _hw(catalog, base, joints, combo):
    hw = list(base)
    for j, o in zip(joints, combo, strict=True):
        hw[j] = JointHardware(
            catalog.motor(o.motor),
            catalog.harmonic_drive(o.harmonic_drive),
            base[j].sensor,
            catalog.amplifier(o.amplifier),
            base[j].dac,
        )
    return tuple(hw)


PER_JOINT = [
    [_opt(GOLD, "hd_csg_20_100", SR), _opt(AM8122, "hd_csg_25_100", AMP400),
     _opt(AM8131, "hd_csg_25_100", AMP400), _opt(AM8131, "hd_csg_20_100", SR)],
    [_opt(GOLD, "hd_csg_20_100", SR), _opt(AM8122, "hd_csg_20_100", AMP400),
     _opt(AM8131, "hd_csg_25_100", SR), _opt(GOLD, "hd_csg_25_100", AMP400)],
    [_opt(GOLD, "hd_csg_20_100", SR), _opt(AM8122, "hd_csg_20_100", AMP400),
     _opt(AM8131, "hd_csg_32_100", AMP400), _opt(GOLD, "hd_csg_25_100", SR)],
]  # fmt: skip


def test_sizing_equals_brute_force_enumeration(setup):
    s, arm, catalog = setup
    settings = CodesignSettings()
    req = _requirement(arm)
    res = size_parts(arm, catalog, settings, s.hardware, req, options=PER_JOINT)
    best = None
    n_pass = 0
    for combo in itertools.product(*PER_JOINT):
        if not _whole_arm_passes(arm, _hw(catalog, s.hardware, settings.joints, combo), req, settings.joints):  # fmt: skip
            continue
        n_pass += 1
        keys = [sizing_key(catalog, o) for o in combo]
        f = (sum(k[1] for k in keys), sum(k[2] for k in keys), sum(k[3] for k in keys))
        if best is None or f < best[0]:
            best = (f, combo)
    assert best is not None, "the case must have a passing combination"
    assert n_pass < 4**3, "the case must have failing combinations too"
    assert res.options == best[1]
    assert res.total_mass_kg == pytest.approx(best[0][0], rel=1e-12)
    # the search is not trivial: on some joint a lighter option fails
    assert any(e > 1 for e in res.n_evaluated)
    assert res.passed and all(c["passed"] for c in res.checks)
    summary = res.to_summary()
    assert summary["objective"].startswith("per joint the least motor + harmonic-drive mass")
    est = [p["mass_sources"]["motor"]["estimate"] for p in summary["parts"]]
    assert all(isinstance(e, bool) for e in est)


def test_the_sized_parts_pass_the_source_moves_in_closed_loop(setup):
    """An independent run: hsarm_core.validate's closed-loop simulation of the source's
    moves with the sized parts (its own drive-train model and verdict table)."""
    s, arm, catalog = setup
    settings = CodesignSettings()
    req = _requirement(arm)
    res = size_parts(arm, catalog, settings, s.hardware, req, options=PER_JOINT)
    hw = _hw(catalog, s.hardware, settings.joints, res.options)
    val = validate_design(arm, hw, thesis_moves(arm), payload_kg=1.0, repetitions=2)
    chosen = {j + 1 for j in settings.joints}
    rows = [c for c in val.checks if c.joint in chosen]
    assert {c.name for c in rows} >= {
        "motor_peak_torque",
        "motor_rms_torque",
        "winding_temperature_rise",
    }
    failed = [f"{c.name} j{c.joint}: {c.value:.4g} > {c.limit:.4g}" for c in rows if not c.passed]
    assert not failed, failed


def test_bad_input_is_one_line(setup):
    s, arm, catalog = setup
    with pytest.raises(ModelError, match="expected at least one move") as e:
        SizingRequirement(())
    assert "\n" not in str(e.value)
    with pytest.raises(ModelError, match=r"sizing\.dt"):
        SizingRequirement(thesis_moves(arm), dt=0.0)
    with pytest.raises(ModelError, match=r"sizing\.moves"):
        SizingRequirement((object(),))
    weak = [[_opt("beckhoff_am8112_0f21", "hd_csg_20_100", "beckhoff_elm7211")]] * 3
    with pytest.raises(ModelError) as e:
        size_parts(arm, catalog, CodesignSettings(), s.hardware, _requirement(arm), options=weak)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith(
        "sequential sizing: no candidate drive train of joint 1"
    )
    assert "fails" in msg
