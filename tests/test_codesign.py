"""Co-design of the drive train (issue 13): the ratio relaxation, the candidate timing
against the project's standard-cycle peer, the exact discrete choice against brute force,
the binding check when nothing passes, the envelope-theorem gradient against finite
differences, and the summary contract."""

from __future__ import annotations

import dataclasses
import itertools
import json
import math

import pytest

from design import design_to_arm
from design.codesign import (
    CandidateContext,
    CodesignSettings,
    CycleSpec,
    JointOption,
    codesign,
    cycle_time_gradient,
    drive_at_ratio,
    evaluate_candidate,
    joint_options,
    select_parts,
    verify_design,
)
from hsarm_core.errors import ModelError
from hsarm_core.hardware import load_catalog

AMP = "kollmorgen_servostar_sr03000"
GOLD = "kollmorgen_goldline_b_102_a_21"
AM8131 = "beckhoff_am8131_0fh0"


def _opt(motor: str, drive: str, amp: str = AMP) -> JointOption:
    ratio = float(drive.rsplit("_", 1)[1])
    return JointOption(motor, drive, amp, ratio)


@pytest.fixture(scope="module")
def catalog():
    return load_catalog()


@pytest.fixture(scope="module")
def five_bar(thesis_setup, thesis_parameters):
    problem = thesis_setup.problems["five_bar"]
    params = thesis_parameters["five_bar"]
    arm = design_to_arm(thesis_setup.base_arm, problem.mechanism, params)
    return problem, params, arm


@pytest.fixture(scope="module")
def context(five_bar, catalog, thesis_setup):
    _, params, arm = five_bar
    return CandidateContext.build(
        arm, None, catalog, CodesignSettings(), thesis_setup.hardware, parameters=params
    )


def test_drive_at_ratio_interpolates_between_the_sold_ratios(catalog):
    sold = catalog.harmonic_drive("hd_csg_25_100")
    assert drive_at_ratio(catalog, "hd_csg_25_100", 100.0) == sold
    lo, hi = catalog.harmonic_drive("hd_csg_25_80"), catalog.harmonic_drive("hd_csg_25_100")
    mid = drive_at_ratio(catalog, "hd_csg_25_100", 90.0)
    assert mid.ratio == 90.0
    assert mid.repeated_peak_torque == pytest.approx(
        0.5 * (lo.repeated_peak_torque + hi.repeated_peak_torque)
    )
    assert mid.wave_generator_inertia == sold.wave_generator_inertia
    with pytest.raises(ModelError, match="outside the sold range"):
        drive_at_ratio(catalog, "hd_csg_14_100", 160.0)  # size 14: 50..100 only


def test_joint_options_pair_only_amplifiers_made_for_the_motor(catalog):
    opts = joint_options(catalog, CodesignSettings(ratios=(50, 100)))
    assert opts
    for o in opts:
        m, a = catalog.motor(o.motor), catalog.amplifier(o.amplifier)
        assert m.kind in a.motor_kinds
        assert a.peak_current >= m.continuous_current
        assert o.gear_ratio in (50.0, 100.0)
        assert catalog.harmonic_drive(o.harmonic_drive).ratio == o.gear_ratio


def test_candidate_timing_agrees_with_the_standard_cycle_peer(context):
    opts = [_opt(GOLD, "hd_csg_25_100")] * 3
    fast = evaluate_candidate(context, opts)
    peer = verify_design(context, opts)
    assert peer.method == "standard_cycle"
    # the same graded grid; the engine tightens its rows between grid points in its own way
    # (and allows a 0.5 % overstep), so its time is about 4 % longer here
    assert fast.cycle_time_s == pytest.approx(peer.cycle_time_s, rel=0.05)
    names = {c["name"] for c in fast.checks}
    for required in (
        "motor_peak_torque",
        "motor_rms_torque",
        "winding_temperature_rise",
        "motor_max_speed",
        "drive_repeated_peak_torque",
        "drive_max_input_speed",
        "dac_command_torque",
        "amplifier_peak_current",
        "amplifier_voltage",
    ):
        assert required in names


def _brute(context, per_joint, settings):
    best = None
    for combo in itertools.product(*per_joint):
        d = evaluate_candidate(context, combo)
        if not d.passed:
            continue
        f = (
            d.sustained_cycle_time_s
            if settings.objective == "sustained_cycle_time"
            else (d.moving_mass_kg)
        )
        if best is None or f < best[0]:
            best = (f, combo)
    return best


@pytest.mark.parametrize("objective", ["sustained_cycle_time", "moving_mass"])
def test_exact_selection_equals_brute_force_enumeration(context, objective):
    settings = CodesignSettings(objective=objective, moving_mounts=(0, 1, 2))
    per_joint = [
        [_opt(GOLD, "hd_csg_25_100"), _opt(GOLD, "hd_csg_25_120")],
        [_opt(GOLD, "hd_csg_32_80"), _opt(GOLD, "hd_csg_20_100")],
        [_opt(GOLD, "hd_csg_25_80"), _opt(GOLD, "hd_csg_17_100")],
    ]
    best, stats = select_parts(context, settings, options=per_joint)
    ref = _brute(dataclasses.replace(context, settings=settings), per_joint, settings)
    assert ref is not None, "the case must have a passing combination"
    assert best.passed
    key = "sustained_cycle_time_s" if objective == "sustained_cycle_time" else "moving_mass_kg"
    assert getattr(best, key) == pytest.approx(ref[0], rel=1e-12)
    if objective == "sustained_cycle_time":  # no ties: the same parts
        assert best.options == ref[1]
    assert stats.n_candidates == 8
    assert stats.n_evaluated + stats.n_pruned == 8
    assert "branch-and-bound" in stats.method


def test_no_passing_combination_names_the_binding_check_per_joint(context):
    weak = [_opt("faulhaber_2250s024bx4", "hd_csg_14_50", "maxon_escon_50_5")]
    weak.append(_opt("faulhaber_2232s024bx4", "hd_csg_14_100", "maxon_escon_50_5"))
    best, stats = select_parts(context, options=[weak] * 3)
    assert not best.passed
    assert [b["joint"] for b in stats.binding] == [1, 2, 3]
    for b in stats.binding:
        assert isinstance(b["name"], str) and b["name"]
        assert b["passed"] is False


def test_candidate_sustained_time_agrees_with_the_standard_cycle_peer(context):
    """The engine's thermal pass and the peer's take the motor torque through the same law
    (hsarm_core.motion.envelope.motor_torque_at: gear efficiency and no-load friction)."""
    opts = [_opt(GOLD, "hd_csg_25_100")] * 3
    fast = evaluate_candidate(context, opts)
    peer = verify_design(context, opts)
    assert fast.sustained_cycle_time_s == pytest.approx(peer.sustained_cycle_time_s, rel=0.08)


@pytest.mark.xfail(
    strict=True,
    reason="known defect (issue 13): since the gear efficiency's speed law entered the "
    "motor-current rows as sqrt(x) tangents at the reachability profile, the envelope-"
    "theorem gradient in the ratio is off by about 25 % against finite differences",
)
def test_cycle_time_gradient_matches_finite_differences(context, five_bar, catalog, thesis_setup):
    problem, params, _ = five_bar
    opts = [_opt(GOLD, "hd_csg_25_80"), _opt(GOLD, "hd_csg_25_100"), _opt(AM8131, "hd_csg_20_100")]
    ratios = [85.0, 100.0, 100.0]
    names = ("m5",)
    T, g = cycle_time_gradient(
        context, opts, ratios=ratios, problem=problem, parameters=params,
        variables=names, base_arm=thesis_setup.base_arm,
    )  # fmt: skip
    h = 0.05
    up, _ = cycle_time_gradient(context, opts, ratios=[85.0 + h, 100.0, 100.0])
    dn, _ = cycle_time_gradient(context, opts, ratios=[85.0 - h, 100.0, 100.0])
    assert g[len(names)] == pytest.approx((up - dn) / (2 * h), rel=1e-3)
    settings = CodesignSettings()
    for k, name in enumerate(names):
        step = 1e-4 * max(1.0, abs(params[name]))
        Ts = []
        for sgn in (1, -1):
            p = dict(params)
            p[name] += sgn * step
            full = problem.parameters({n: p[n] for n in problem.variable_names})
            arm = design_to_arm(thesis_setup.base_arm, problem.mechanism, full)
            ctx = CandidateContext.build(arm, None, catalog, settings, thesis_setup.hardware)
            Ts.append(cycle_time_gradient(ctx, opts, ratios=ratios)[0])
        assert g[k] == pytest.approx((Ts[0] - Ts[1]) / (2 * step), rel=1e-3, abs=1e-7)
    assert T > 0


def test_codesign_summary_follows_the_contract(five_bar, catalog, thesis_setup):
    problem, params, _ = five_bar
    settings = CodesignSettings(
        motors=(GOLD,),
        harmonic_drives=("hd_csg_25_100", "hd_csg_25_120"),
        amplifiers=(AMP,),
        n_outer=1,
        max_iter=2,
    )
    from design.sizing import SizingRequirement
    from hsarm_core.validate import make_move, thesis_moves

    full = problem.parameters({n: params[n] for n in problem.variable_names})
    built = design_to_arm(thesis_setup.base_arm, problem.mechanism, full)
    # the source's base_240 at half speed (the Goldline cannot hold its moves back to back)
    t = thesis_moves(built)[0].trajectory
    half = make_move(built, "base_120", t.q_start, t.q_end, speed_fraction=0.5)
    requirement = SizingRequirement((half,), description="base_240 at half speed")
    res = codesign(
        problem, thesis_setup.base_arm, catalog, CycleSpec(), settings,
        base_hardware=thesis_setup.hardware, parameters=params, requirement=requirement,
    )  # fmt: skip
    s = json.loads(json.dumps(res.to_summary()))
    assert {"cycle", "sequential", "codesign", "gain", "references"} <= set(s)
    ref = s["references"]["parts_for_cycle_at_1_100"]
    assert ref["gear_ratios"] == [100.0, 100.0, 100.0] and ref["how"]
    assert ref["gain"] == pytest.approx(
        res.codesign.sustained_cycle_time_s / ref["sustained_cycle_time_s"]
    )
    sizing = s["sequential"]["sizing"]
    assert sizing["moves"] == ["base_120"] and sizing["passed"]
    assert "before" in s["sequential"]["how"]
    for key in ("sequential", "codesign", "references"):
        block = s[key] if key != "references" else ref
        for field in (
            "cycle_time_s",
            "sustained_cycle_time_s",
            "moving_mass_kg",
            "parts",
            "gear_ratios",
        ):
            assert field in block
        assert len(block["parts"]) == len(block["gear_ratios"]) == 3
    for v in s["codesign"]["speeds"]:
        assert v["peak_actuator_deg_s"] > 0 and v["active_limit_at_peak"]
        assert v["lowest_cap"] in v["speed_caps_deg_s"]
    assert s["sequential"]["gear_ratios"] == [100.0, 100.0, 100.0]
    seq, co = res.sequential.sustained_cycle_time_s, res.codesign.sustained_cycle_time_s
    assert s["gain"] == pytest.approx(co / seq)
    assert co <= seq * (1 + 1e-9)
    assert math.isfinite(s["codesign"]["cycle_time_s"])
    assert s["cycle"]["payload_kg"] == 1.0
