"""The time-optimal time law through a moving-average filter (hsarm_core.motion.smoothing):
its closed forms on one joint, the zero it puts on the drive mode's frequency, the path
kept, the limits held by the least slow-down, the drive-mode frequency against an
eigen-solve, and bad input."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

import hsarm_core as hc
from hsarm.resolve import prepare_study
from hsarm_core.errors import ModelError
from hsarm_core.motion import (
    JointLine,
    SmoothedTrajectory,
    drive_mode_frequencies,
    smooth_time_law,
    standard_cycle,
    time_optimal,
)
from hsarm_core.motion.smoothing import SLOWDOWN_RTOL, limit_ratios, two_mass_frequencies
from hsarm_core.motion.time_optimal import BOUND_TOLERANCE, _constraints

ROOT = Path(__file__).resolve().parent.parent
START = [0.40, -0.1525, -0.10]


@pytest.fixture(scope="module")
def hardware():
    return prepare_study(ROOT / "studies" / "thesis.yaml").hardware


@pytest.fixture(scope="module")
def one_joint(thesis_arm):
    line = JointLine(np.zeros(6), np.array([1.0, 0, 0, 0, 0, 0]))
    return time_optimal(thesis_arm, line, velocity=100.0, acceleration=4.0, n_grid=51)


def test_one_joint_bang_bang_averaged_lasts_the_window_longer_with_bounded_jerk(one_joint):
    """1 rad under 4 rad/s^2: the plan is bang-bang in 1 s; averaged over T the move lasts
    1 + T, its acceleration stays within 4 rad/s^2, is continuous, and the jerk is the
    plan's acceleration steps over T (+-4/T at the start and end, -8/T at the switch)."""
    T = 0.05
    sm = smooth_time_law(one_joint, T, velocity=100.0, acceleration=4.0, space="path")
    assert sm.slowdown == 1.0
    assert sm.duration == pytest.approx(1.0 + T, abs=1e-9)
    t = np.linspace(0.0, sm.duration, 4001)
    p = sm.evaluate(t)
    assert np.max(np.abs(p.qdd[:, 0])) <= 4.0 * (1 + 1e-9)
    assert np.max(np.abs(np.diff(p.qdd[:, 0]))) < 8.0 / T * (t[1] - t[0]) * 1.01
    jerk = sm.jerk(t)
    assert jerk.max() == pytest.approx(4.0 / T, rel=1e-9)
    assert jerk.min() == pytest.approx(-8.0 / T, rel=1e-9)
    # rest to rest, at the plan's end points
    assert np.allclose(sm.evaluate(0.0).q, 0.0)
    assert sm.evaluate(sm.duration).q[0] == pytest.approx(1.0, abs=1e-12)
    assert np.allclose(sm.evaluate([0.0, sm.duration]).qd, 0.0, atol=1e-12)
    # the distance is kept: the average of s runs 0 -> 1
    s, sd, _ = sm.parameter(t)
    assert s[0] == 0.0 and s[-1] == pytest.approx(1.0, abs=1e-12)
    assert np.all(np.diff(s) >= -1e-15) and np.all(sd >= 0)


def test_the_window_leaves_its_own_frequency_unexcited(one_joint):
    """An undamped mode of period T driven by the motion's acceleration rings after the
    move in proportion to ``|integral q_ddot(t) exp(-i w t) dt|`` at ``w = 2 pi / T``:
    the moving average of length T has a zero there, so the smoothed motion leaves the
    mode at rest (to the quadrature), the plan does not."""
    T = 0.08
    w = 2 * np.pi / T
    sm = smooth_time_law(one_joint, T, velocity=100.0, acceleration=4.0)

    def residual(traj, w):
        t = np.linspace(0.0, traj.duration, 200001)
        qdd = traj.evaluate(t).qdd[:, 0]
        return abs(np.trapezoid(qdd * np.exp(-1j * w * t), t))

    plan, smoothed = residual(one_joint, w), residual(sm, w)
    assert plan > 0.1
    assert smoothed < 1e-5 * plan
    # off the window's zeros the filter only attenuates: at 1.5 / T by |sinc| = 2 / (3 pi)
    ratio = residual(sm, 1.5 * w) / residual(one_joint, 1.5 * w)
    assert ratio == pytest.approx(2.0 / (3.0 * np.pi), rel=1e-3)


def test_to_trajectory_is_the_same_motion(one_joint, thesis_arm, hardware):
    c = standard_cycle(thesis_arm, START, [0, 1, 0], hardware=hardware, smoothing=0.03)
    for m in c.smoothed:
        pp = m.to_trajectory()
        assert pp.duration == pytest.approx(m.duration, abs=1e-12)
        t = np.linspace(0.0, m.duration, 777)
        a, b = pp.evaluate(t), m.evaluate(t)
        assert np.max(np.abs(a.q - b.q)) < 1e-9
        assert np.max(np.abs(a.qd - b.qd)) < 1e-7
        assert np.max(np.abs(a.qdd - b.qdd)) < 1e-4 * np.max(np.abs(b.qdd))
    assert c.trajectory.duration == pytest.approx(c.cycle_time, abs=1e-12)


def test_the_cycle_keeps_its_tool_path_and_its_limits(thesis_arm, hardware):
    """Smoothing changes the timing only: the tool passes the same points (the plan's path
    at the averaged parameter); every limit of the envelope holds at the check points,
    at the least slow-down (a factor a tolerance below it oversteps)."""
    plan = standard_cycle(thesis_arm, START, [0, 1, 0], hardware=hardware)
    c = standard_cycle(
        thesis_arm, START, [0, 1, 0], hardware=hardware, smoothing="drive_mode",
        smoothing_space="path",
    )  # fmt: skip
    f = drive_mode_frequencies(c.arm, hardware, c.q_start)
    assert c.smoothing_window == pytest.approx(1.0 / f.min(), rel=1e-12)
    assert c.converged
    built = _constraints(c.arm, None, None, None, hardware, "joint")
    for leg, m in zip(plan.legs, c.smoothed):
        assert m.base.duration == pytest.approx(leg.duration, rel=1e-12)
        t = np.linspace(0.0, m.duration, 301)
        s = m.parameter(t)[0]
        assert np.allclose(m.evaluate(t).q, leg.path(s), atol=1e-12)
        assert m.max_ratio <= 1.0 + BOUND_TOLERANCE
        if m.slowdown > 1.0:
            below = SmoothedTrajectory(
                m.base, m.window, m.slowdown * (1 - 2 * SLOWDOWN_RTOL), space="path"
            )
            assert np.max(limit_ratios(below, built)) > 1.0 + BOUND_TOLERANCE
        assert m.duration == pytest.approx(m.slowdown * leg.duration + m.window, rel=1e-12)
    assert c.cycle_time > plan.cycle_time + 2 * c.smoothing_window * (1 - 1e-9)
    # the plan's active limits and the geometry are the plan's
    assert c.active_spans() == plan.active_spans()


def test_joint_averaging_leaves_every_joints_acceleration_free_of_the_window_frequency(
    thesis_arm, hardware
):
    """Averaging each joint's motion (space='joint') puts the window's zero on every
    joint's acceleration, the path's own geometric steps included; averaging the time law
    (space='path') leaves what the path's curvature does at speed. The joint-averaged
    motion keeps every limit at its check points and the tool within 2 mm of its
    path; its to_trajectory is the same motion."""
    T = 0.03
    w = 2 * np.pi / T
    kw = {"hardware": hardware, "smoothing": T}
    joint = standard_cycle(thesis_arm, START, [0, 1, 0], smoothing_space="joint", **kw)
    path = standard_cycle(thesis_arm, START, [0, 1, 0], smoothing_space="path", **kw)

    def residual(m):
        t = np.linspace(0.0, m.duration, 100001)
        qdd = m.evaluate(t).qdd[:, :3]
        return np.abs(np.trapezoid(qdd * np.exp(-1j * w * t)[:, None], t, axis=0))

    for mj, mp, leg in zip(joint.smoothed, path.smoothed, joint.legs):
        rj, rp, r0 = residual(mj), residual(mp), residual(leg)
        assert np.all(rj < 1e-4 * np.maximum(r0, rp))
        assert np.max(rp) > 1e3 * np.max(rj)
        assert mj.max_ratio <= 1.0 + BOUND_TOLERANCE
        assert 0.0 < mj.path_deviation() < 2e-3
        pp = mj.to_trajectory()
        t = np.linspace(0.0, mj.duration, 555)
        assert np.max(np.abs(pp.evaluate(t).q - mj.evaluate(t).q)) < 1e-9
        assert np.max(np.abs(pp.evaluate(t).qd - mj.evaluate(t).qd)) < 1e-7


def test_a_cascade_of_averages_puts_a_zero_on_each_window_and_matches_quadrature(one_joint):
    """Two moving averages of the joint motion: the exact polynomial result
    (``moving_average``) equals the averages by quadrature, the move lasts both windows
    longer, and each window's frequency is left out of the acceleration; 'drive_mode'
    averages over the periods of the two lowest drive modes."""
    from hsarm_core.motion.smoothing import DRIVE_MODE_STAGES, drive_mode_windows

    T1, T2 = 0.05, 0.031
    sm = smooth_time_law(
        one_joint, T1, velocity=100.0, acceleration=4.0, space="joint", cascade=(T2,)
    )
    assert sm.duration == pytest.approx(1.0 + T1 + T2, abs=1e-12)
    plan = one_joint.to_trajectory()
    u = np.linspace(0.0, 1.0, 201)
    t = np.linspace(0.0, sm.duration, 41)
    # the double average by quadrature over both windows' offsets at once
    x = t[:, None, None] - T2 * u[None, :, None] - T1 * u[None, None, :]
    q = plan.evaluate(x.ravel()).q[:, 0].reshape(x.shape)
    twice = np.trapezoid(np.trapezoid(q, u, axis=2), u, axis=1)
    assert np.max(np.abs(sm.evaluate(t).q[:, 0] - twice)) < 1e-6
    tt = np.linspace(0.0, sm.duration, 200001)
    qdd = sm.evaluate(tt).qdd[:, 0]
    for T in (T1, T2):
        assert abs(np.trapezoid(qdd * np.exp(-2j * np.pi * tt / T), tt)) < 1e-6
    assert np.max(np.abs(qdd)) <= 4.0 * (1 + 1e-9)
    assert DRIVE_MODE_STAGES == 2
    assert drive_mode_windows([40.0, np.inf, 25.0, 50.0]) == pytest.approx((1 / 25, 1 / 40))
    assert drive_mode_windows([40.0, 25.0], 1) == pytest.approx((1 / 25,))


def test_two_mass_frequency_against_an_eigen_solve(thesis_arm, hardware):
    """Rotor ``J_r`` and link ``J_l`` joined by the drive's K1: the nonzero eigenvalue of
    ``K [[1, -1], [-1, 1]] v = w^2 diag(J_r, J_l) v``."""
    carried = thesis_arm.with_payload(1.0)
    q = np.radians([0, 60, -30, 0, -30, 0])
    f = drive_mode_frequencies(carried, hardware, q)
    bare = carried.replace(
        joints=tuple(dataclasses.replace(j, rotor_inertia=0.0) for j in carried.joints)
    )
    P = np.asarray(carried.actuator_matrix)
    M = P.T @ hc.mass_matrix(bare, q) @ P
    for j, h in enumerate(hardware):
        K = h.drive.stiffness_k1
        w2 = scipy.linalg.eigh(
            K * np.array([[1.0, -1.0], [-1.0, 1.0]]), np.diag([h.reflected_inertia, M[j, j]])
        )[0]
        assert f[j] == pytest.approx(np.sqrt(w2.max()) / (2 * np.pi), rel=1e-10)
    assert two_mass_frequencies(np.diag(M), hardware) == pytest.approx(f, rel=1e-14)


def test_bad_input_gets_one_line_errors(one_joint, thesis_arm, hardware):
    with pytest.raises(ModelError, match="window"):
        smooth_time_law(one_joint, -0.01, velocity=100.0, acceleration=4.0)
    with pytest.raises(ModelError, match="slowdown"):
        SmoothedTrajectory(one_joint, 0.01, 0.5)
    with pytest.raises(ModelError, match="base"):
        SmoothedTrajectory(one_joint.to_trajectory(), 0.01)
    with pytest.raises(ModelError, match="smoothing: expected"):
        standard_cycle(thesis_arm, START, [0, 1, 0], hardware=hardware, smoothing="fast")
    with pytest.raises(ModelError, match="needs the hardware"):
        standard_cycle(
            thesis_arm, START, [0, 1, 0], velocity=thesis_arm.max_velocity,
            acceleration=thesis_arm.max_acceleration, smoothing="drive_mode",
        )  # fmt: skip
    with pytest.raises(ModelError, match="unbounded"):
        SmoothedTrajectory(one_joint, 0.0, space="path").jerk(0.1)
    with pytest.raises(ModelError, match="space: expected one of 'path', 'joint'"):
        SmoothedTrajectory(one_joint, 0.01, space="tool")
    with pytest.raises(ModelError, match="space='path'"):
        SmoothedTrajectory(one_joint, 0.01, space="joint").jerk(0.1)
    with pytest.raises(ModelError, match="cascade: further averages need space='joint'"):
        SmoothedTrajectory(one_joint, 0.01, space="path", cascade=(0.01,))
