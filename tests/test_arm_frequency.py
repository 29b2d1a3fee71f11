"""The optimiser's all-joint natural-frequency bound (``design.arm_frequency``) is the
summary's figure: ``hsarm_core.stiffness.first_natural_frequency`` of the designed arm with
every joint flexible (drives at K1, the member links in series, the largest payload),
computed independently by ``hsarm.arm_measures.stiffness_block``; its mass matrix is
``hsarm_core``'s CRBA (the inertia regressor), its rows have exact derivatives, and the
joints 2-3 variant stays available as a study option."""

import itertools
import re
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import hsarm_core as hc
from design.arm_frequency import arm_frequency_model
from design.handoff import designed_arm
from design.objectives import NaturalFrequencyLimit
from hsarm.arm_measures import stiffness_block
from hsarm.resolve import prepare_study
from hsarm_core import stiffness as stf
from hsarm_core.dynamics import inertia_regressor, mass_matrix
from hsarm_core.errors import ModelError

ROOT = Path(__file__).resolve().parent.parent


def _study(tmp_path_factory, modes: str = "all") -> object:
    text = (ROOT / "studies" / "whole_arm.yaml").read_text().replace("n: 13}", "n: 4}")
    text = re.sub(r"n_payloads: \d+", "n_payloads: 2", text)
    assert "natural_frequency_modes: without_base" in text
    text = text.replace("modes: without_base", f"modes: {modes}")
    d = tmp_path_factory.mktemp("armfreq")
    (d / "whole_arm.yaml").write_text(text)
    return prepare_study(d / "whole_arm.yaml")


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    return _study(tmp_path_factory)


def _point(pb, rng):
    x = {v.name: float(rng.uniform(v.lower, v.upper)) for v in pb.variables}
    for n in list(x):
        if n.startswith("wall_"):
            x[n] = min(x[n], 0.25 * x["outer_diameter_" + n[len("wall_") :]])
    return x


def _constraint(pb):
    return next(c for c in pb.constraints if isinstance(c, NaturalFrequencyLimit))


def test_inertia_regressor_is_the_crba_of_the_added_bodies(rng):
    """M(arm) = M(arm without a frame's bodies) + Y pi, to rounding, both coordinates."""
    arm = hc.load_arm("thesis")
    q = rng.uniform(-1.5, 1.5, (9, arm.n_joints))
    frame = "link3"
    on = [b for b in arm.bodies if b.frame == frame]
    rest = arm.sub_arm([b.name for b in arm.bodies if b.frame != frame])
    pi = np.zeros(10)
    for b in on:
        m, c, inertia = b.mass, np.asarray(b.com), np.asarray(b.inertia)
        Io = inertia + m * (c @ c * np.eye(3) - np.outer(c, c))
        pi += [m, *(m * c), Io[0, 0], Io[1, 1], Io[2, 2], Io[0, 1], Io[0, 2], Io[1, 2]]
    for co in ("joint", "actuator"):
        Y = inertia_regressor(arm, q, [frame], coordinates=co)
        M = mass_matrix(arm, q, coordinates=co, include_drive_inertia=False)
        M0 = mass_matrix(rest, q, coordinates=co, include_drive_inertia=False)
        np.testing.assert_allclose(M0 + Y @ pi, M, rtol=0, atol=1e-12)
    with pytest.raises(ModelError, match="numeric"):
        inertia_regressor(arm, ca.MX.sym("q", arm.n_joints), [frame])


@pytest.mark.parametrize("name", ["two_link", "five_bar", "six_bar"])
def test_constraint_value_is_the_summary_figure(setup, name, rng):
    pb = setup.problems[name]
    con = _constraint(pb)
    assert con.modes == "all" and pb.arm_frequency is not None
    k1 = [h.drive.stiffness_k1 for h in setup.hardware]
    assert pb.arm_frequency.stiffness == tuple(k1)
    for _ in range(2):
        x = _point(pb, rng)
        p = {k: float(v) for k, v in pb.parameters(x).items()}
        c = pb.evaluate(x)["constraints"]["natural_frequency"]
        st = stiffness_block(setup, pb, p)
        assert c["value"] == pytest.approx(st["first_natural_frequency_hz"], rel=1e-9, abs=0)
        assert sum(st["first_mode_energy_share"]) == pytest.approx(1.0)
        # the drive bodies' parameters are the designed arm's bodies
        arm = designed_arm(setup.arm, pb, p)
        M = mass_matrix(
            arm.with_payload(1.0), pb.arm_frequency.q, coordinates="actuator",
            include_drive_inertia=False,
        )  # fmt: skip
        ev = pb.evaluation(pb.parameters(x))
        members = {ml.link: ml.member(pb.mechanism, {**ev.params, **p}) for ml in pb.members}
        pi = pb.arm_frequency.frame_parameters(pb.mechanism, ev.params, members)
        np.testing.assert_allclose(pb.arm_frequency.mass_matrices(pi), M, rtol=0, atol=1e-12)
        # the smooth rows agree with the bound's verdict (Sylvester's law of inertia)
        f = c["value"]
        for fmin in (0.95 * f, 1.05 * f):
            worst = max(
                float(np.max(t)) for e in NaturalFrequencyLimit(fmin).entries(ev) for t in e.le
            )
            assert (worst <= 0) == (f >= fmin)
        # the wrist's part does not depend on the design: its own entry, its own eigen-solve
        assert pb.arm_frequency.fixed_joints == (3, 4, 5)
        wrist = [np.inf] * 3 + k1[3:]
        fw = stf.first_natural_frequency(arm, pb.arm_frequency.q, wrist, payload=1.0).frequency
        fixed = pb.evaluate(x)["constraints"]["natural_frequency.fixed_joints"]["value"]
        assert fixed == pytest.approx(fw, rel=1e-9) and fixed >= f


@pytest.fixture(scope="module")
def base_setup(tmp_path_factory):
    return _study(tmp_path_factory, "without_base")


@pytest.mark.parametrize("name", ["two_link", "six_bar"])
def test_without_base_is_the_eigen_solve_with_joint_1_locked(base_setup, name, rng):
    """``modes: without_base`` (the bundled study's): the same model with joint 1 rigid. Its
    value is the lowest eigenvalue of ``K v = w^2 M v`` on joints 2-6 (scipy, per sample:
    M from ``hsarm_core``'s CRBA of the designed arm, K the drives at K1 in series with the
    links), the summary's ``requirement.design_bound_hz``, and not below the all-joint figure
    (freeing a joint lowers every frequency); its rows agree with its verdict."""
    import scipy.linalg

    from design.link_members import member_springs

    pb = base_setup.problems[name]
    con = _constraint(pb)
    assert con.modes == "without_base" and con.rigid_joints == (0,)
    assert pb.arm_frequency is not None
    k1 = [h.drive.stiffness_k1 for h in base_setup.hardware]
    x = _point(pb, rng)
    p = {k: float(v) for k, v in pb.parameters(x).items()}
    c = pb.evaluate(x)["constraints"]["natural_frequency"]
    arm = designed_arm(base_setup.arm, pb, p)
    q = pb.arm_frequency.q
    links, _ = member_springs(pb.mechanism, pb.members, p)
    M = mass_matrix(arm.with_payload(1.0), q, coordinates="actuator", include_drive_inertia=False)
    f = []
    for i, qi in enumerate(q):
        k = stf.natural_frequencies(arm, qi, k1, links=links, payload=1.0, drive_torque="zero")
        w2 = scipy.linalg.eigh(np.diag(k.stiffness[1:]), M[i][1:, 1:], eigvals_only=True)
        f.append(np.sqrt(w2[0]) / (2 * np.pi))
    assert c["value"] == pytest.approx(min(f), rel=1e-9, abs=0)
    st = stiffness_block(base_setup, pb, p)
    r = st["requirement"]
    assert r["modes"] == "without_base" and r["min_hz"] == 25.0
    assert r["design_bound_hz"] == pytest.approx(c["value"], rel=1e-9, abs=0)
    assert r["all_modes_first_hz"] == st["first_natural_frequency_hz"] <= c["value"]
    assert r["all_modes_met"] == (r["all_modes_first_hz"] >= 25.0 * (1 - 1e-6))
    ev = pb.evaluation(pb.parameters(x))
    for fmin in (0.95 * c["value"], 1.05 * c["value"]):
        (entry, _) = NaturalFrequencyLimit(fmin, modes="without_base").entries(ev)
        assert len(entry.le) == 2  # joints 2 and 3 (the wrist checked once, joint 1 rigid)
        assert (max(float(np.max(t)) for t in entry.le) <= 0) == (c["value"] >= fmin)


def test_the_largest_payload_is_the_worst(setup):
    """Mass adds a positive semidefinite term: the frequency falls with the payload."""
    pb = setup.problems["five_bar"]
    p = {k: float(v) for k, v in pb.parameters([v.start for v in pb.variables]).items()}
    arm = designed_arm(setup.arm, pb, p)
    from design.link_members import member_springs

    links, _ = member_springs(pb.mechanism, pb.members, p)
    k1 = [h.drive.stiffness_k1 for h in setup.hardware]
    f = [
        stf.first_natural_frequency(arm, pb.arm_frequency.q, k1, links=links, payload=m).frequency
        for m in (0.0, 0.25, 0.5, 1.0)
    ]
    assert all(a > b for a, b in itertools.pairwise(f))


@pytest.mark.parametrize("name", ["two_link", "six_bar"])
def test_constraint_rows_have_exact_derivatives(setup, name):
    pb = setup.problems[name]
    con = _constraint(pb)
    z = ca.MX.sym("x", len(pb.variables))
    entry, fixed = con.entries(pb.evaluation(pb.parameters([z[i] for i in range(z.numel())])))
    assert not any(isinstance(t, ca.MX) for t in fixed.le)  # the wrist's pivots are numbers
    rows = ca.vertcat(*entry.le)
    assert rows.numel() == pb.arm_frequency.n_points * 3
    w = np.linspace(0.5, 1.5, rows.numel())
    g = ca.Function("g", [z], [ca.dot(ca.DM(w), rows)])
    x0 = np.array([v.start for v in pb.variables])
    num, _ = con.entries(pb.evaluation(pb.parameters(x0)))
    num_rows = np.concatenate([np.ravel(t) for t in num.le])
    assert float(g(x0)) == pytest.approx(float(w @ num_rows), rel=1e-12)
    grad = ca.Function("dg", [z], [ca.gradient(g(z), z)])(x0).full().ravel()
    sizes = [i for i, v in enumerate(pb.variables) if v.name.startswith(("outer_", "wall_", "mc"))]
    assert np.all(np.abs(grad[sizes]) > 0), "the tube sizes and the counterweight must enter"
    h = 1e-7 * np.maximum(1.0, np.abs(x0))
    fd = [
        (float(g(x0 + hi * e)) - float(g(x0 - hi * e))) / (2 * hi)
        for hi, e in zip(h, np.eye(len(x0)))
    ]
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-6 * np.max(np.abs(grad)))


def test_joints_2_3_modes_stay_a_study_option(tmp_path_factory):
    s = _study(tmp_path_factory, "joints_2_3")
    con = _constraint(s.problems["five_bar"])
    assert con.modes == "joints_2_3" and len(con.stiffness_nm_per_rad) == 2
    assert s.problems["five_bar"].arm_frequency is None


def test_bad_input_is_one_line(setup):
    with pytest.raises(ModelError, match="modes"):
        NaturalFrequencyLimit(25.0, modes="wrist")
    with pytest.raises(ModelError, match="K1"):
        NaturalFrequencyLimit(25.0, (1e4, 1e4))
    pb = setup.problems["five_bar"]
    lo = pb.fixed["l2"]
    from design.problem import Variable

    free = pb.replace(
        variables=(*pb.variables, Variable("l2", 0.9 * lo, 1.1 * lo, unit="m")),
        fixed={k: v for k, v in pb.fixed.items() if k != "l2"},
        arm_frequency=None,
    )
    with pytest.raises(ModelError, match="l2 is a decision variable"):
        arm_frequency_model(setup.arm, free, stiffness=pb.arm_frequency.stiffness, payload_kg=1.0)


def test_the_study_schema_offers_the_modes_the_constraint_knows():
    """hsarm/study.py spells the modes out (the schema imports no design code); they
    must be design.objectives.FREQUENCY_MODES, in the same order."""
    from typing import get_args

    from design.objectives import FREQUENCY_MODES
    from hsarm.study import ConstraintsSpec

    annotation = ConstraintsSpec.model_fields["natural_frequency_modes"].annotation
    assert get_args(annotation) == FREQUENCY_MODES
