"""Kinematic calibration, identifiability and tolerance Monte Carlo of the thesis arm."""

from __future__ import annotations

import math

import numpy as np
import pytest

import hsarm_core as hc
from hsarm_core.calibration import (
    ToleranceClass,
    as_built_arm,
    calibrate,
    calibration_names,
    identifiability,
    measure_positions,
    random_configurations,
    sample_built_arms,
    tolerance_monte_carlo,
)
from hsarm_core.errors import ModelError
from hsarm_core.iso9283 import cube_configurations, largest_workspace_cube
from hsarm_core.kinematic_parameters import (
    BASE_NAMES,
    arm_from_parameters,
    identification_jacobian,
    kinematic_parameters,
    tool_positions,
)


@pytest.fixture(scope="module")
def arm():
    return hc.load_arm("thesis")


@pytest.fixture(scope="module")
def model(arm):
    return kinematic_parameters(arm)


@pytest.fixture(scope="module")
def q_ident(arm):
    return random_configurations(arm, 60, seed=1)


@pytest.fixture(scope="module")
def q_valid(arm):
    return random_configurations(arm, 40, seed=2)


# --- the parameter model -------------------------------------------------------------


def test_nominal_parameters_reproduce_forward_kinematics(arm, model):
    q = random_configurations(arm, 25, seed=7)
    np.testing.assert_allclose(
        tool_positions(model, model.nominal, q), hc.forward_kinematics(arm, q)[:, :3, 3], atol=1e-15
    )
    assert tool_positions(model, model.nominal, q[0]).shape == (3,)
    assert model.size == 4 * 6 + 9 and model.units[model.index("dh[1].alpha")] == "rad"


def test_batched_parameters_match_as_built_arms(arm, model):
    # K perturbed parameter vectors at once == K as-built Arms through forward_kinematics
    tol = ToleranceClass.from_mm_deg(0.2, 0.1, twist_deg=0.05)
    V = sample_built_arms(model, tol, 4, seed=11)
    q = random_configurations(arm, 6, seed=12)
    P = tool_positions(model, V, q)
    assert P.shape == (4, 6, 3)
    for k in range(4):
        built = arm_from_parameters(model, V[k])
        assert built.drive is not None and built.drive.loop_closures == ()
        assert "as_built" in built.notes
        np.testing.assert_allclose(P[k], hc.forward_kinematics(built, q)[:, :3, 3], atol=1e-14)
    # one set of angles per parameter vector
    Q = np.stack([q, q[::-1], q, q])
    np.testing.assert_allclose(tool_positions(model, V, Q)[1], P[1, ::-1], atol=1e-15)
    # the measurement frame: p_meas = R_b p + t_b
    v = model.nominal.copy()
    v[model.indices(BASE_NAMES)] = [0.1, 0.2, 0.3, 0.0, 0.0, math.pi / 2]
    p0, p1 = tool_positions(model, model.nominal, q), tool_positions(model, v, q)
    np.testing.assert_allclose(
        p1, np.c_[-p0[:, 1], p0[:, 0], p0[:, 2]] + [0.1, 0.2, 0.3], atol=1e-15
    )
    with pytest.raises(ModelError, match="base"):
        arm_from_parameters(model, v)


def test_identification_jacobian_matches_central_differences(model, q_ident):
    # analytic d p_meas / d theta (module notes) against central differences, away from the
    # nominal values (twists, offsets and the measurement frame all perturbed)
    rng = np.random.default_rng(3)
    v = model.nominal + rng.normal(0.0, 2e-2, model.size)
    q = q_ident[:8]
    J = identification_jacobian(model, v, q)
    h = 1e-6
    Jfd = np.empty_like(J)
    for k in range(model.size):
        e = np.zeros(model.size)
        e[k] = h
        Jfd[:, k] = (
            (tool_positions(model, v + e, q) - tool_positions(model, v - e, q)) / (2 * h)
        ).ravel()
    np.testing.assert_allclose(J, Jfd, atol=1e-8)
    sub = identification_jacobian(model, v, q, ["dh[2].a", "base.rz"])
    np.testing.assert_array_equal(sub, J[:, model.indices(["dh[2].a", "base.rz"])])


# --- identifiability -----------------------------------------------------------------


def test_identifiability_reports_redundant_and_dead_parameters(model, q_ident):
    ident = identifiability(model, q_ident)
    # what the measurement frame, the parallel joints 2-3 and the tool along z6 absorb
    assert set(ident.unidentifiable) == {
        "dh[0].a",  # = base.x
        "dh[0].d",  # = base.z
        "dh[0].theta_offset",  # = base.rz
        "dh[2].d",  # joints 2 and 3 are parallel: only d2 + d3 is seen
        "dh[5].a",  # = a rotation of joint 5 times the tool length
        "dh[5].d",  # = tool.z
        "dh[5].theta_offset",  # the tool point lies on axis 6: it moves nothing
    }
    null = dict(zip(ident.unidentifiable, ident.null_directions, strict=True))
    assert null["dh[0].d"] == {"dh[0].d": 1.0, "base.z": -1.0}
    assert null["dh[2].d"] == {"dh[2].d": 1.0, "dh[1].d": -1.0}
    assert null["dh[5].theta_offset"] == {"dh[5].theta_offset": 1.0}
    assert null["dh[5].a"]["dh[4].theta_offset"] == pytest.approx(-1.0 / 0.10)  # 1 / tool length
    assert ident.rank == len(ident.identifiable) == 27 - 7
    assert math.isinf(ident.condition_number)
    assert 1.0 < ident.subset_condition_number < 1e3
    # an added redundant parameter: the order decides which of the two is kept
    names = ["dh[0].d", "base.z", "dh[2].a"]
    ident2 = identifiability(model, q_ident, names)
    assert ident2.identifiable == ("dh[0].d", "dh[2].a") and ident2.unidentifiable == ("base.z",)
    assert ident2.to_dict()["null_directions"] == [{"base.z": 1.0, "dh[0].d": -1.0}]
    with pytest.raises(ModelError, match="measure at least"):
        identifiability(model, q_ident[:3])
    with pytest.raises(ModelError, match=r"unknown name 'dh\[9\]\.a'"):
        identifiability(model, q_ident, ["dh[9].a"])


# --- identification ------------------------------------------------------------------


def _planted(model, q, names=None, seed=5, length=1e-4, angle=1e-3):
    """Errors planted in the identifiable parameters (the rest at nominal)."""
    ident = identifiability(model, q, names)
    rng = np.random.default_rng(seed)
    true = model.nominal.copy()
    for nm in ident.identifiable:
        true[model.index(nm)] += rng.normal(0.0, angle if model.is_angle(nm) else length)
    return true, ident


def test_calibration_recovers_planted_errors_exactly_without_noise(model, q_ident, q_valid):
    true, ident = _planted(model, q_ident)
    p = measure_positions(model, true, q_ident)
    pv = measure_positions(model, true, q_valid)
    res = calibrate(model, q_ident, p, validation=(q_valid, pv))
    assert res.success, res.message
    assert res.estimated == ident.identifiable
    np.testing.assert_allclose(res.values, true, atol=1e-10)
    assert res.residual_rms < 1e-12 and res.after.max < 1e-11
    assert res.before.mean > 1e-4  # the planted errors were not small
    d = res.to_dict()
    assert d["AP_after_mm"] < 1e-8 and d["AP_before_mm"] > 0.1
    assert math.isfinite(d["condition_number"]) and d["condition_number"] == res.condition_number
    nm = "dh[2].a"
    assert d["identified"][f"{nm}_mm"] == pytest.approx(
        1e3 * (true[model.index(nm)] - model.nominal[model.index(nm)])
    )
    assert "dh[1].theta_offset_deg" in d["identified"]
    assert set(d["unidentifiable"]) == set(ident.unidentifiable)


def test_calibration_recovers_planted_errors_within_the_noise(model, q_ident, q_valid):
    noise = 10e-6  # 10 um per axis, a laser tracker
    true, _ = _planted(model, q_ident, seed=6)
    p = measure_positions(model, true, q_ident, noise, seed=7)
    pv = measure_positions(model, true, q_valid, noise, seed=8)
    res = calibrate(model, q_ident, p, validation=(q_valid, pv))
    assert res.success
    # every estimate within 4 of its standard errors of the truth
    z = [
        (res.values[model.index(nm)] - true[model.index(nm)]) / res.standard_errors[nm]
        for nm in res.estimated
    ]
    assert np.max(np.abs(z)) < 4.0
    # the residual is the noise; after calibration the validation error is the noise too
    assert res.residual_rms == pytest.approx(noise, rel=0.2)
    mean_noise = noise * math.sqrt(8 / math.pi)  # mean length of a 3-D normal vector
    assert res.after.mean < 1.5 * mean_noise < res.before.mean


def test_calibration_of_a_built_arm_and_a_redundant_parameter(arm, model, q_ident, q_valid):
    # An as-built arm (every length and offset off, measurement frame displaced) with a
    # redundant parameter added: the fit is exact in position, the redundant one reported.
    tol = ToleranceClass.from_mm_deg(0.1, 0.05)
    true = sample_built_arms(model, tol, 1, seed=3)[0]
    true[model.indices(BASE_NAMES)] = [0.01, -0.02, 0.005, 1e-3, -2e-3, 3e-3]
    p = measure_positions(model, true, q_ident)
    pv = measure_positions(model, true, q_valid)
    with pytest.raises(ModelError, match="each parameter at most once"):
        calibrate(model, q_ident, p, (*calibration_names(model), "dh[0].d"))
    # dh[0].d moved to the front: base.z, which only repeats it, is now the redundant one
    names = tuple(dict.fromkeys(("dh[0].d", *calibration_names(model))))
    res = calibrate(model, q_ident, p, names, validation=(q_valid, pv))
    assert res.success and "base.z" in res.identifiability.unidentifiable
    assert "dh[0].d" in res.estimated
    # unmodelled second-order effects of the unidentifiable parameters stay below 0.1 um
    assert res.after.mean < 1e-7 and res.before.mean > 1e-5


def test_calibrate_refuses_bad_shapes(model, q_ident):
    p = measure_positions(model, model.nominal, q_ident)
    with pytest.raises(
        ModelError, match="measured: expected finite positions of shape \\(60, 3\\)"
    ):
        calibrate(model, q_ident, p[:10])
    with pytest.raises(ModelError, match="q: expected shape \\(M, 6\\)"):
        calibrate(model, q_ident[:, :5], p)
    with pytest.raises(ModelError, match="validation"):
        calibrate(model, q_ident, p, validation=(q_ident[:4], p[:3]))


# --- tolerances and the Monte Carlo ------------------------------------------------------


def test_tolerance_class_sampling(model):
    tol = ToleranceClass.from_mm_deg(0.05, 0.01)
    assert tol.length == pytest.approx(5e-5) and tol.offset == pytest.approx(math.radians(0.01))
    V = sample_built_arms(model, tol, 20_000, seed=1)
    dev = V - model.nominal
    a = model.indices(model.names_of(["a", "d"]))
    o = model.indices(model.names_of(["theta_offset"]))
    # normal: the tolerance is 3 sigma
    np.testing.assert_allclose(dev[:, a].std(axis=0), tol.length / 3, rtol=0.03)
    np.testing.assert_allclose(dev[:, o].std(axis=0), tol.offset / 3, rtol=0.03)
    assert np.all(dev[:, model.indices(model.names_of(["alpha"]))] == 0.0)
    assert np.all(dev[:, model.indices(BASE_NAMES)] == 0.0)
    uni = sample_built_arms(model, ToleranceClass(5e-5, 1e-4, distribution="uniform"), 5000, seed=1)
    du = uni - model.nominal
    assert np.abs(du[:, a]).max() <= 5e-5 and np.abs(du[:, a]).max() > 0.99 * 5e-5
    with pytest.raises(ModelError, match="distribution: expected one of normal, uniform"):
        ToleranceClass(1e-5, 1e-5, distribution="gauss")  # type: ignore[arg-type]
    with pytest.raises(ModelError, match=r"tolerance\.length: must be >= 0"):
        ToleranceClass(-1e-5, 1e-5)


def test_monte_carlo_is_seeded_and_matches_a_loop(arm, model):
    cube = largest_workspace_cube(arm, [0.45, 0.0, -0.1])
    q = cube_configurations(arm, cube)
    np.testing.assert_allclose(hc.forward_kinematics(arm, q)[:, :3, 3], cube.positions, atol=1e-12)
    tol = ToleranceClass.from_mm_deg(0.05, 0.01)
    a = tolerance_monte_carlo(arm, tol, q, 500, seed=42, block=128)
    b = tolerance_monte_carlo(arm, tol, q, 500, seed=42)
    c = tolerance_monte_carlo(arm, tol, q, 500, seed=43)
    np.testing.assert_array_equal(a.errors, b.errors)
    assert not np.array_equal(a.errors, c.errors)
    assert a.ap.shape == (500, 5) and a.worst.shape == (500,)
    # the batched result equals building each arm (its DH chain) and calling
    # forward_kinematics at q with joint 3 turned by its built five-bar loop
    from hsarm_core.calibration import five_bar_loop, sample_loop_lengths

    V = sample_built_arms(model, tol, 500, seed=42)
    loop = five_bar_loop(arm)
    L = sample_loop_lengths(loop, tol, 500, seed=42)
    nominal = hc.forward_kinematics(arm, q)[:, :3, 3]
    for k in (0, 17, 499):
        built = arm_from_parameters(model, V[k])
        q_k = q.copy()
        q_k[:, 2] += loop.joint_error(loop.geometry(arm, q), *L[k], V[k, model.index("dh[2].a")])[0]
        np.testing.assert_allclose(
            a.errors[k], hc.forward_kinematics(built, q_k)[:, :3, 3] - nominal, atol=1e-14
        )
    d = a.to_dict()
    assert d["arms"] == 500 and d["tolerance"]["length_mm"] == pytest.approx(0.05)
    assert 0.0 < d["AP_median_mm"] < d["AP_p95_mm"] <= d["AP_max_mm"] < 1.0
    # twice the tolerance, twice the error (the errors are linear in small tolerances)
    a2 = tolerance_monte_carlo(arm, ToleranceClass.from_mm_deg(0.1, 0.02), q, 500, seed=42)
    assert a2.percentile(50) == pytest.approx(2 * a.percentile(50), rel=1e-3)
    one = as_built_arm(arm, tol, seed=42)  # its DH chain; the loop's turn added at q
    q_0 = q.copy()
    q_0[:, 2] += loop.joint_error(loop.geometry(arm, q), *L[0], V[0, model.index("dh[2].a")])[0]
    np.testing.assert_allclose(
        hc.forward_kinematics(one, q_0)[:, :3, 3] - nominal,
        tolerance_monte_carlo(arm, tol, q, 1, seed=42).errors[0],
        atol=1e-14,
    )


def test_source_style_calibration_of_lengths_and_home_position(arm, model, q_ident, q_valid):
    # As the source did: link lengths and the home position (zero offsets) only, with the
    # measurement frame the base frame. dh[0]'s parameters are then identifiable (nothing
    # absorbs them); the parallel-axes pair and the tool-axis offset are still not.
    names = calibration_names(model, tool=False, base=False)
    ident = identifiability(model, q_ident, names)
    assert {"dh[0].a", "dh[0].d", "dh[0].theta_offset"} <= set(ident.identifiable)
    assert {"dh[2].d", "dh[5].theta_offset"} <= set(ident.unidentifiable)
    true, _ = _planted(model, q_ident, names, seed=9)
    p = measure_positions(model, true, q_ident, 5e-6, seed=10)
    pv = measure_positions(model, true, q_valid, 5e-6, seed=11)
    res = calibrate(model, q_ident, p, names, validation=(q_valid, pv))
    assert res.success and res.after.mean < 2e-5 < res.before.mean
    # with twists too, more parameters and a worse (still finite) condition number
    with_twists = identifiability(model, q_ident, calibration_names(model, twists=True))
    assert len(with_twists.identifiable) > len(ident.identifiable)
    assert math.isfinite(with_twists.subset_condition_number)


# --- the five-bar's closed loop -----------------------------------------------------------


def _loop_error_numerically(arm, q, lengths, ground):
    """The lever's angle error by root finding in 3-D: scale the crank, the upper arm and
    the lever of the nominal arm's frames at q to the built lengths and turn the lever
    about the elbow's axis until the coupler's length is the built one (independent of the
    planar closed form)."""
    from scipy.optimize import brentq

    from hsarm_core.calibration import five_bar_loop
    from hsarm_core.kinematics import frame_transforms

    loop = five_bar_loop(arm)
    a, b, c = lengths
    T = frame_transforms(arm, q)
    i2, ic, il = (arm.frame_index("link2"), arm.frame_index("coupler"), arm.frame_index("link3"))
    o, z = T[i2, :3, 3], T[i2, :3, 2]
    A = o + (T[ic, :3, 3] - o) * a / loop.crank
    E = o + (T[il, :3, 3] - o) * ground / 0.300
    lever = T[il, :3, :3] @ np.array([0.0, 0.220, 0.0]) * c / loop.lever

    def gap(t):
        k = np.cross(z, lever)
        rotated = lever * np.cos(t) + k * np.sin(t) + z * (z @ lever) * (1 - np.cos(t))
        return np.linalg.norm(E + rotated - A) - b

    return brentq(gap, -0.05, 0.05, xtol=1e-15)


def test_the_five_bar_loop_is_read_from_the_arm(arm):
    from hsarm_core.calibration import five_bar_loop

    loop = five_bar_loop(arm)
    assert loop is not None and loop.joint == 2 and loop.ground_parameter == "dh[2].a"
    assert (loop.crank, loop.coupler, loop.lever) == pytest.approx((0.220, 0.300, 0.220))
    assert five_bar_loop(hc.load_arm("puma560")) is None


def test_the_loop_error_against_root_finding_in_3d(arm):
    """Built crank, coupler, lever and upper-arm lengths off by tenths of a millimetre:
    the closed-form joint-3 error equals the 3-D root-found one; a built loop that stays a
    parallelogram (a = c, b = g) turns nothing."""
    from hsarm_core.calibration import five_bar_loop

    loop = five_bar_loop(arm)
    q = np.radians([[0, 30, -20, 0, 0, 0], [10, 90, 60, 5, -5, 0], [0, -10, -70, 0, 30, 0]])
    dirs = loop.geometry(arm, q)
    cases = np.array(
        [
            [0.2203, 0.2998, 0.2199, 0.3001],
            [0.2197, 0.3004, 0.2202, 0.2996],
            [0.221, 0.3, 0.22, 0.3],
        ]
    )
    got = loop.joint_error(dirs, *cases.T)
    for k, (a, b, c, g) in enumerate(cases):
        for m in range(q.shape[0]):
            ref = _loop_error_numerically(arm, q[m], (a, b, c), g)
            assert got[k, m] == pytest.approx(ref, abs=1e-12)
    assert np.all(np.abs(got) > 1e-5)  # the loop errors matter: tens of microradians
    same = loop.joint_error(dirs, [0.2205], [0.2995], [0.2205], [0.2995])
    np.testing.assert_allclose(same, 0.0, atol=1e-14)
    with pytest.raises(ModelError, match="do not close"):
        loop.joint_error(dirs, [0.22], [0.05], [0.22], [0.30])


def test_the_tolerance_monte_carlo_includes_the_loop(arm):
    """Each built arm's error is the tool position of its DH parameters at q plus the
    loop's joint-3 error (root-found in 3-D): the upper arm is the loop's ground, so its
    length error turns the forearm even with exact crank, coupler and lever (linkage =
    0); a loop tolerance makes the AP grow. The DH draws do not depend on the loop."""
    from hsarm_core.calibration import five_bar_loop, sample_loop_lengths

    q = random_configurations(arm, 4, 3)
    base = ToleranceClass.from_mm_deg(0.1, 0.05)
    exact_loop = ToleranceClass(base.length, base.offset, linkage=0.0)
    loose = ToleranceClass(base.length, base.offset, linkage=5e-4)
    mc0 = tolerance_monte_carlo(arm, exact_loop, q, 300, seed=5)
    mc1 = tolerance_monte_carlo(arm, loose, q, 300, seed=5)
    model = kinematic_parameters(arm)
    values = sample_built_arms(model, base, 300, 5)
    nominal = tool_positions(model, model.nominal, q)
    loop = five_bar_loop(arm)
    for mc, tol in ((mc0, exact_loop), (mc1, loose)):
        L = sample_loop_lengths(loop, tol, 300, 5)
        for k, m in ((7, 1), (123, 3)):
            dq = _loop_error_numerically(arm, q[m], L[k], values[k, model.index("dh[2].a")])
            q_k = q[m].copy()
            q_k[2] += dq
            expect = tool_positions(model, values[k], q_k) - nominal[m]
            np.testing.assert_allclose(mc.errors[k, m], expect, atol=1e-12)
    np.testing.assert_allclose(sample_loop_lengths(loop, exact_loop, 3, 5)[:, 1], 0.300)
    assert np.median(mc1.worst) > np.median(mc0.worst)
    assert mc1.to_dict()["five_bar_loop_toleranced"] and base.linkage == base.length
