"""The whole-arm view: equal to hsarm_core's mass matrix, and a hand-solvable optimum."""

import numpy as np
import pytest

import hsarm_core as hc
from design.handoff import design_to_arm, drive_body_names
from design.mechanisms import get_mechanism
from design.objectives import OBJECTIVES, Workspace, evaluate_objectives
from design.problem import DesignProblem, Objective, Variable
from design.solvers import solve_ipopt
from design.whole_arm import payload_samples, whole_arm_entries, whole_arm_model
from tests.test_objectives import geared

CHANGES = {
    # lengths other than the source's (the carried bodies move with l2 and the forearm),
    # and counterweights
    "two_link": dict(l2=0.33, l3=0.41, mc2=0.5, rc2=0.08),
    "five_bar": dict(l2=0.33, l4=0.33, l5=0.40, l3=0.2, mc3=0.4, rc3=0.1, g4=0.2),
    "six_bar": dict(l2=0.28, l4=0.28, l6=0.28, l5=0.35, g6=0.1),
}


@pytest.mark.parametrize("name", list(CHANGES))
def test_whole_arm_block_equals_hsarm_core_mass_matrix(name, thesis_arm, thesis_parameters, rng):
    arm = geared(thesis_arm)
    mech = get_mechanism(name)
    p = dict(thesis_parameters[name], **CHANGES[name])
    wrist = np.array([[0.0, 0.0, 0.0], [35.0, -50.0, 120.0]])
    model = whole_arm_model(arm, mech, (0.0, 0.7), wrist, payload_com_in_tool=(0.01, 0.0, 0.03))
    built = design_to_arm(arm, mech, p)
    for i, pay in enumerate(model.payloads_kg):
        a = built.with_payload(pay, (0.01, 0.0, 0.03)) if pay > 0 else built
        for k, w in enumerate(wrist):
            q2 = rng.uniform(-0.3, 2.2, 6)
            q3 = rng.uniform(-1.3, 1.3, 6)
            q = np.c_[np.full(6, 0.4), q2, q3, np.tile(np.radians(w), (6, 1))]
            M = hc.mass_matrix(a, q, coordinates="actuator", include_drive_inertia=True)
            t3 = mech.theta3(q2, mech.elbow_from_dh(q3))
            e = whole_arm_entries(model, mech, p, q2, t3, i, k)
            np.testing.assert_allclose(M[:, 1, 1], e.h11, rtol=0, atol=1e-12)
            np.testing.assert_allclose(M[:, 1, 2], e.h12, rtol=0, atol=1e-12)
            np.testing.assert_allclose(M[:, 2, 2], e.h22, rtol=0, atol=1e-12)
    # the drive links alone are the source's view (2.5.1)-(2.5.3)
    drive = built.sub_arm(drive_body_names(built, mech)).replace(joints=thesis_arm.joints)
    q = np.array([0.0, 0.4, 0.3, 0.0, 0.0, 0.0])
    H = mech.inertia_matrix(p, 0.4, mech.theta3(0.4, mech.elbow_from_dh(0.3)))
    np.testing.assert_allclose(hc.mass_matrix(drive, q, coordinates="actuator")[1:3, 1:3], H,
                               atol=1e-12)  # fmt: skip


def test_whole_arm_optimum_of_a_hand_solvable_case(thesis_arm, thesis_parameters):
    """Five-bar, no wrist bodies, a point payload p on the forearm's axis at lf + 0.1 m.

    The whole arm's H12 is ``(m4 l3 g4 - m5 l2 g5 - p l2 (lf + 0.1)) cos(theta3 - theta2)``
    ((2.5.2) plus the payload's first moment about the elbow; the tool is 0.1 m beyond the
    wrist centre), so it is decoupled everywhere at ``g4* = (m5 l2 g5 + p l2 (lf + 0.1))
    / (m4 l3)``.
    """
    five = thesis_parameters["five_bar"]
    arm = geared(thesis_arm)
    arm = arm.replace(bodies=tuple(b for b in arm.bodies if b.role != "wrist"))
    mech = get_mechanism("five_bar")
    pay = 0.2
    model = whole_arm_model(arm, mech, (pay,))
    fixed = {k: v for k, v in five.items() if k != "g4"}
    ws = Workspace.from_ranges((-0.3, 2.0), (-2.6, -0.3), 13, 13)
    problem = DesignProblem(
        mechanism=mech, variables=(Variable("g4", 0.0, 0.30, initial=0.1),), fixed=fixed,
        workspace=ws, motor_constants=np.ones(3), whole_arm=model,
        objectives=(Objective("whole_arm_decoupling_max"),),
    )  # fmt: skip
    r = solve_ipopt(problem, n_starts=2)
    m4, l3, m5, l2, g5, lf = (five[k] for k in ("m4", "l3", "m5", "l2", "g5", "l5"))
    g4 = (m5 * l2 * g5 + pay * l2 * (lf + 0.1)) / (m4 * l3)
    assert r.success
    assert r.parameters["g4"] == pytest.approx(g4, rel=1e-6)
    assert r.objectives["whole_arm_decoupling_max"] < 1e-6
    # the source's view at that optimum is not decoupled: it ignores the payload
    src = evaluate_objectives(mech, dict(fixed, g4=g4), ws, names=["decoupling_max"])
    assert src["decoupling_max"] > 0.03


def test_bad_whole_arm_input(thesis_arm):
    mech = get_mechanism("five_bar")
    with pytest.raises(hc.ModelError, match=r"payload_kg: min must be <= max, got \[1, 0\]"):
        payload_samples(1.0, 0.0, 3)
    assert payload_samples(0.0, 1.0, 3) == (0.0, 0.5, 1.0)
    assert payload_samples(0.5, 0.5, 3) == (0.5,)
    with pytest.raises(hc.ModelError, match=r"wrist_deg: expected shape \(K, 3\)"):
        whole_arm_model(thesis_arm, mech, (0.0,), [[0.0, 0.0]])
    from design.objectives import Decoupling

    with pytest.raises(hc.ModelError, match=r"decoupling.tol: the whole-arm view needs"):
        Decoupling(view="whole_arm")
    with pytest.raises(hc.ModelError, match=r"decoupling.view: expected"):
        Decoupling(tol=0.1, view="wholearm")


def test_member_link_mass_properties_closed_form_and_gradient(thesis_setup):
    """A round aluminium tube with a 1 kg part at its end: m, g, I by hand, and the exact
    CasADi gradient of the whole-arm decoupling through the sizes vs finite differences."""
    import casadi as ca

    from design.link_members import MemberLink
    from hsarm_core.materials import material
    from hsarm_core.members import MountedPart

    pb = thesis_setup.problems["five_bar"]
    ml = MemberLink("5", "round", "aluminium_6061_t6", (MountedPart("wrist", 1.0, 0.376),))
    rho = material("aluminium_6061_t6").density
    D, t, L = 0.05, 0.003, 0.376
    Ro, Ri = D / 2, D / 2 - t
    mt = rho * np.pi * (Ro**2 - Ri**2) * L
    m = mt + 1.0
    g = (mt * L / 2 + 1.0 * L) / m
    Izz = mt * (3 * (Ro**2 + Ri**2) + L**2) / 12 + mt * (L / 2 - g) ** 2 + 1.0 * (L - g) ** 2
    got = ml.link_parameters(pb.mechanism, dict(l5=L, outer_diameter_5=D, wall_5=t))
    assert got["m5"] == pytest.approx(m, rel=1e-12)
    assert got["g5"] == pytest.approx(g, rel=1e-12)
    assert got["I5"] == pytest.approx(Izz, rel=1e-12)
    # in a problem: the sizes are the variables
    fixed = {k: v for k, v in pb.fixed.items() if k != "I5"}
    variables = (
        *(v for v in pb.variables if v.name not in ("m5", "g5")),
        Variable("outer_diameter_5", 0.02, 0.08, initial=D),
        Variable("wall_5", 0.001, 0.01, initial=t),
    )
    radii = {k: v for k, v in pb.gyration_radii.items() if k != "5"}
    model = whole_arm_model(thesis_setup.arm, pb.mechanism, (0.0, 1.0))
    mp = pb.replace(variables=variables, fixed=fixed, gyration_radii=radii, members=(ml,),
                    constraints=(), whole_arm=model)  # fmt: skip
    x = ca.MX.sym("x", len(variables))
    xs = [x[i] for i in range(len(variables))]
    ev = mp.evaluation(mp.parameters(xs))
    f = ca.Function("f", [x], [OBJECTIVES["whole_arm_decoupling_mean"].value(ev)])
    x0 = np.array([v.start for v in variables])
    grad = ca.Function("g", [x], [ca.gradient(f(x), x)])(x0).full().ravel()
    h = 1e-7
    fd = [(float(f(x0 + h * e)) - float(f(x0 - h * e))) / (2 * h) for e in np.eye(len(x0))]
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-9)
    out = mp.evaluate(x0)
    assert out["parameters"]["m5"] == pytest.approx(m)
    assert out["constraints"]["member_5.wall"]["violation"] == 0.0
    assert mp.metadata()["parameters"]["wall_5"] == {"quantity": "length", "unit": "m"}


def test_natural_frequency_limit_against_an_eigen_solve(thesis_setup):
    """The joints 2-3 first frequency of the whole arm equals hsarm_core.stiffness's
    eigen-solve of the built arm (joints 2-3 flexible, rotors servo-held); its smooth pivots
    agree in sign with the bound, and their gradient matches finite differences."""
    import casadi as ca

    from design.objectives import NaturalFrequencyLimit
    from hsarm_core import stiffness as stf

    s = thesis_setup
    pb = s.problems["five_bar"]
    k = (31000.0, 25000.0)
    model = whole_arm_model(s.arm, pb.mechanism, (0.0, 1.0))
    for fmin in (15.0, 25.0):
        p2 = pb.replace(
            whole_arm=model, constraints=(NaturalFrequencyLimit(fmin, k, "joints_2_3"),)
        )
        p = {n: float(v) for n, v in p2.parameters([v.start for v in p2.variables]).items()}
        c = p2.evaluate(p)["constraints"]["natural_frequency"]
        arm = design_to_arm(s.arm, pb.mechanism, {a: b for a, b in p.items() if a != "m_tip"})
        ws = pb.workspace
        q3 = pb.mechanism.dh_from_elbow(ws.elbow)
        qs = np.c_[ws.theta1, ws.theta2, q3, np.zeros((ws.n_points, 3))]
        springs = [np.inf, k[0], k[1], np.inf, np.inf, np.inf]
        f = min(
            stf.first_natural_frequency(
                arm, qs, springs, payload=m, include_drive_inertia=False
            ).frequency
            for m in (0.0, 1.0)
        )
        assert c["value"] == pytest.approx(f, rel=1e-10)
        ev = p2.evaluation(p)
        (entry,) = p2.constraint_entries(ev)
        worst = max(float(np.max(t)) for t in entry.le)
        assert (worst <= 0) == (f >= fmin)
    x = ca.MX.sym("x", len(pb.variables))
    ev = p2.evaluation(p2.parameters([x[i] for i in range(x.numel())]))
    (entry,) = p2.constraint_entries(ev)
    g = ca.Function("g", [x], [ca.sum1(entry.le[0])])
    x0 = np.array([v.start for v in pb.variables])
    grad = ca.Function("dg", [x], [ca.gradient(g(x), x)])(x0).full().ravel()
    h = 1e-6
    fd = [(float(g(x0 + h * e)) - float(g(x0 - h * e))) / (2 * h) for e in np.eye(len(x0))]
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-8)
