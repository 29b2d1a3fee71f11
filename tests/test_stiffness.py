"""Beam formulas, static tip deflection and natural frequencies against independent computations."""

from __future__ import annotations

import doctest
import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

import hsarm_core as hc
from hsarm_core.arm import Arm, Body, DHRow, Joint
from hsarm_core.errors import ModelError
from hsarm_core.members import Counterweight, Member, MountedPart, RoundTube
from hsarm_core.stiffness import (
    BeamDeflection,
    LinkBeam,
    actuator_compliances,
    cantilever_compliance,
    cantilever_point_load,
    cantilever_tip_force,
    cantilever_tip_moment,
    cantilever_uniform_load,
    first_natural_frequency,
    frequency_margins,
    member_tip_deflection,
    natural_frequencies,
    static_deflection,
    tool_deflection,
)

AL = "aluminium_6061_t6"


# --- Euler-Bernoulli against the integrated curvature -------------------------------------------


def _integrated_tip(moment_of_x, L: float, EI: float, n: int = 200_001) -> tuple[float, float]:
    """Tip (deflection, slope) from v'' = M(x) / EI, v(0) = v'(0) = 0 (clamped at x = 0)."""
    x = np.linspace(0.0, L, n)
    kappa = moment_of_x(x) / EI
    slope = cumulative_trapezoid(kappa, x, initial=0.0)
    v = cumulative_trapezoid(slope, x, initial=0.0)
    return float(v[-1]), float(slope[-1])


L, EI = 0.8, 2.0e4


@pytest.mark.parametrize(
    ("formula", "moment"),
    [
        (lambda: cantilever_tip_force(50.0, L, EI), lambda x: 50.0 * (L - x)),
        (lambda: cantilever_tip_moment(7.0, L, EI), lambda x: 7.0 + 0 * x),
        (lambda: cantilever_uniform_load(30.0, L, EI), lambda x: 30.0 * (L - x) ** 2 / 2),
        (
            lambda: cantilever_point_load(50.0, 0.3, L, EI),
            lambda x: 50.0 * np.maximum(0.3 - x, 0.0),
        ),
    ],
)
def test_cantilever_formulas_equal_the_integrated_curvature(formula, moment):
    d = formula()
    v, th = _integrated_tip(moment, L, EI)
    assert d.deflection == pytest.approx(v, rel=1e-8)
    assert d.slope == pytest.approx(th, rel=1e-8)


def test_cantilever_hand_values_and_compliance_matrix():
    d = cantilever_tip_force(100.0, 1.0, 1e4)
    assert (d.deflection, d.slope) == pytest.approx((100 / 3e4, 100 / 2e4))
    C = np.array(cantilever_compliance(1.0, 1e4))
    assert np.allclose(C, [[1 / 3e4, 1 / 2e4], [1 / 2e4, 1 / 1e4]]) and np.allclose(C, C.T)
    F, M = 40.0, 3.0
    both = cantilever_tip_force(F, 1.0, 1e4) + cantilever_tip_moment(M, 1.0, 1e4)
    assert np.allclose(C @ [F, M], [both.deflection, both.slope])  # superposition


def test_member_tip_deflection_with_own_weight_parts_and_tip_load():
    g = 9.81
    motor = MountedPart("motor", 1.2, 0.25)
    m = Member(0.4, RoundTube(0.03, 0.002), AL, mounted=(motor,))
    d = member_tip_deflection(m, tip_force=20.0, gravity=g)
    EI = float(m.bending_stiffness("z"))
    w = float(m.mass_per_length) * g
    v, th = _integrated_tip(
        lambda x: 20.0 * (0.4 - x) + w * (0.4 - x) ** 2 / 2 + 1.2 * g * np.maximum(0.25 - x, 0.0),
        0.4,
        EI,
    )
    assert d.deflection == pytest.approx(v, rel=1e-8) and d.slope == pytest.approx(th, rel=1e-8)
    # a counterweight behind the clamp does not bend the span
    cw = Counterweight(2.0, -0.1, lower=-0.2, upper=0.0)
    m2 = Member(0.4, RoundTube(0.03, 0.002), AL, mounted=(motor,), counterweights=(cw,))
    assert member_tip_deflection(m2, tip_force=20.0, gravity=g) == d


def test_beam_derivatives_casadi_equal_finite_differences():
    x = ca.SX.sym("x", 2)  # outer diameter, wall

    def tip(D, t):
        return member_tip_deflection(
            Member(0.5, RoundTube(D, t), AL), tip_force=30.0, gravity=9.81
        ).deflection

    f = ca.Function("tip", [x], [tip(x[0], x[1])])
    J = np.array(ca.Function("tip_gradient", [x], [ca.jacobian(f(x), x)])([0.04, 0.002])).ravel()
    x0 = np.array([0.04, 0.002])
    assert float(f(x0)) == pytest.approx(tip(*x0), rel=1e-13)
    for k in range(2):
        e = np.zeros(2)
        e[k] = 1e-7 * x0[k]
        fd = (tip(*(x0 + e)) - tip(*(x0 - e))) / (2 * e[k])
        assert J[k] == pytest.approx(fd, rel=1e-6)
    assert J[0] < 0 and J[1] < 0  # a thicker or wider tube deflects less


# --- small arms built by hand ---------------------------------------------------------------------


def _joint(name: str) -> Joint:
    return Joint(name, -math.pi, math.pi, 1.0, 1.0)


def _disc(m: float, I: float) -> np.ndarray:
    return np.diag([I / 2, I / 2, I])  # a flat disc about z: Ixx = Iyy = Izz / 2


def planar_2r(l1, bodies, gravity=(0.0, 0.0, -9.81), l2=0.0) -> Arm:
    """Two revolute joints about parallel z axes, link 1 of length l1, tool at x = l2 on link 2."""
    tool = np.eye(4)
    tool[0, 3] = l2
    return Arm(
        "planar_2r",
        (DHRow(0.0, 0.0, 0.0), DHRow(0.0, l1, 0.0)),
        (_joint("j1"), _joint("j2")),
        tuple(bodies),
        tool=tool,
        gravity=np.array(gravity),
    )


def one_link(L: float, gravity=(0.0, -9.81, 0.0)) -> Arm:
    tool = np.eye(4)
    tool[0, 3] = L
    body = Body("link", "link1", 0.0, np.zeros(3), np.zeros((3, 3)))
    return Arm(
        "one_link",
        (DHRow(0.0, 0.0, 0.0),),
        (_joint("j1"),),
        (body,),
        tool=tool,
        gravity=np.array(gravity),
    )


def test_one_link_with_payload_is_the_cantilever_formula():
    # a massless tube link, clamped at a rigid joint, 2 kg at its tip: delta = F L^3 / (3 E I)
    Lk = 0.5
    member = Member(Lk, RoundTube(0.03, 0.002), AL)
    EI = float(member.bending_stiffness())
    sd = static_deflection(
        one_link(Lk), np.zeros(1), math.inf, links=[LinkBeam(member, 0)], payload=2.0
    )
    F = 2.0 * 9.81
    assert sd.torque == pytest.approx([F * Lk])
    assert sd.tool_displacement == pytest.approx([0.0, -F * Lk**3 / (3 * EI), 0.0], abs=1e-15)
    assert sd.from_drives == pytest.approx(np.zeros(3))
    # a drive of 1e4 N m/rad adds F L / k of rotation, L F L / k at the tip
    sd2 = static_deflection(
        one_link(Lk), np.zeros(1), 1e4, links=[LinkBeam(member, 0)], payload=2.0
    )
    assert sd2.from_drives[1] == pytest.approx(-F * Lk * Lk / 1e4)
    assert sd2.tool_displacement[1] == pytest.approx(-F * Lk**3 / (3 * EI) - F * Lk**2 / 1e4)
    assert sd2.magnitude == pytest.approx(abs(sd2.tool_displacement[1]))


def test_planar_2r_static_deflection_by_hand():
    l1, l2, m = 0.4, 0.3, 1.5
    arm = planar_2r(
        l1, [Body("b", "link2", 0.0, np.zeros(3), np.zeros((3, 3)))], gravity=(0, -9.81, 0), l2=l2
    )
    k1, k2 = 2e4, 5e3
    sd = static_deflection(arm, np.zeros(2), [k1, k2], payload=m)
    F = m * 9.81
    tau = np.array([F * (l1 + l2), F * l2])
    assert sd.torque == pytest.approx(tau)
    dq = -tau / [k1, k2]
    assert sd.drive_deflection == pytest.approx(dq)
    # J at q = 0: the tool at (l1 + l2, 0); dy = (l1 + l2) dq1 + l2 dq2
    assert sd.tool_displacement == pytest.approx(
        [0.0, (l1 + l2) * dq[0] + l2 * dq[1], 0.0], abs=1e-15
    )
    assert sd.tool_rotation == pytest.approx([0.0, 0.0, dq.sum()])


def test_payload_through_the_jacobian_equals_the_payload_body():
    arm = hc.load_arm("thesis")
    rng = np.random.default_rng(5)
    pc = np.array([0.01, -0.02, 0.05])
    for q in rng.uniform(arm.lower, arm.upper, size=(5, 6)):
        sd = static_deflection(arm, q, 1e4, payload=1.3, payload_com=pc)
        ref = hc.gravity_torques(arm.with_payload(1.3, pc), q, coordinates="actuator")
        assert sd.torque == pytest.approx(ref, abs=1e-10)


def test_callable_drive_is_the_three_slope_curve():
    arm = hc.load_arm("thesis")
    cat = hc.hardware.load_catalog()
    hd25, hd14 = cat.harmonic_drive("hd_csf_25_100"), cat.harmonic_drive("hd_csf_14_100")
    q = np.radians([10, 45, -30, 20, 30, 0])
    sd = static_deflection(arm, q, [hd25.deflection] * 3 + [hd14.deflection] * 3, payload=1.0)
    assert sd.drive_deflection == pytest.approx(
        -np.concatenate([hd25.deflection(sd.torque[:3]), hd14.deflection(sd.torque[3:])])
    )
    assert abs(sd.torque[1]) > hd25.break_torque_t1  # past the first break: K2 governs
    c = actuator_compliances([hd25.deflection] * 3 + [hd14.deflection] * 3, 6, torque=sd.torque)
    assert 1 / c[1] == pytest.approx(float(hd25.stiffness(sd.torque[1])), rel=1e-6)


# --- natural frequencies ---------------------------------------------------------------------------


def test_two_inertia_closed_form():
    # link 1 with an offset mass, link 2 a disc centred on joint 2's axis: in absolute angles
    # the kinetic energy is 1/2 Ja th1'^2 + 1/2 Jb th2'^2, springs k1 (ground-1) and k2 (1-2)
    l1, m1, c1, I1, m2, I2 = 0.35, 2.0, 0.15, 0.02, 3.0, 0.01
    arm = planar_2r(
        l1,
        [
            Body("b1", "link1", m1, np.array([c1, 0, 0]), _disc(m1, I1)),
            Body("b2", "link2", m2, np.zeros(3), _disc(m2, I2)),
        ],
    )
    Ja, Jb = I1 + m1 * c1**2 + m2 * l1**2, I2
    k1, k2 = 4e4, 1.5e3
    s = (k1 + k2) / Ja + k2 / Jb
    w2 = (
        np.array(
            [
                s - math.sqrt(s * s - 4 * k1 * k2 / (Ja * Jb)),
                s + math.sqrt(s * s - 4 * k1 * k2 / (Ja * Jb)),
            ]
        )
        / 2
    )
    expected = np.sqrt(w2) / (2 * math.pi)
    for q2 in (0.0, 1.0, -2.5):
        nf = natural_frequencies(arm, np.array([0.3, q2]), [k1, k2])
        assert nf.frequencies == pytest.approx(expected, rel=1e-10)
        V = nf.mode_shapes
        M = hc.mass_matrix(
            arm, np.array([0.3, q2]), coordinates="actuator", include_drive_inertia=False
        )
        assert V.T @ M @ V == pytest.approx(np.eye(2), abs=1e-10)


def _hand_mass_matrix(q2, l1, m1, c1, I1, m2, c2, I2):
    """The textbook planar 2R mass matrix (Craig ch. 6; Lynch & Park 8.1)."""
    cq = math.cos(q2)
    M11 = I1 + m1 * c1**2 + I2 + m2 * (l1**2 + c2**2 + 2 * l1 * c2 * cq)
    M12 = I2 + m2 * (c2**2 + l1 * c2 * cq)
    M22 = I2 + m2 * c2**2
    return np.array([[M11, M12], [M12, M22]])


def test_two_dof_against_an_independent_eigen_solve_with_link_beams():
    l1, m1, c1, I1, m2, c2, I2 = 0.35, 2.0, 0.15, 0.02, 1.5, 0.12, 0.008
    arm = planar_2r(
        l1,
        [
            Body("b1", "link1", m1, np.array([c1, 0, 0]), _disc(m1, I1)),
            Body("b2", "link2", m2, np.array([c2, 0, 0]), _disc(m2, I2)),
        ],
    )
    upper = Member(l1, RoundTube(0.04, 0.002), AL, name="upper")
    fore = Member(0.30, RoundTube(0.03, 0.0015), AL, name="fore")
    k1, k2 = 3e4, 8e3
    links = [LinkBeam(upper, 0), LinkBeam(fore, 1)]
    EI1, EI2 = (float(m.bending_stiffness()) for m in (upper, fore))
    K = np.diag([1 / (1 / k1 + l1 / (3 * EI1)), 1 / (1 / k2 + 0.30 / (3 * EI2))])  # in series
    for q2 in (0.0, 0.7, 2.0):
        M = _hand_mass_matrix(q2, l1, m1, c1, I1, m2, c2, I2)
        lam = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
        # and the characteristic polynomial det(K - lam M) = 0 by hand
        a = M[0, 0] * M[1, 1] - M[0, 1] ** 2
        b = -(K[0, 0] * M[1, 1] + K[1, 1] * M[0, 0])
        c = K[0, 0] * K[1, 1]
        roots = np.sort((-b + np.array([-1, 1]) * math.sqrt(b * b - 4 * a * c)) / (2 * a))
        assert lam == pytest.approx(roots, rel=1e-12)
        nf = natural_frequencies(arm, np.array([0.0, q2]), [k1, k2], links=links)
        assert nf.frequencies == pytest.approx(np.sqrt(lam) / (2 * math.pi), rel=1e-10)
        assert nf.stiffness == pytest.approx(np.diag(K))


def test_a_rigid_actuator_is_a_locked_coordinate():
    l1, m1, c1, I1, m2, c2, I2 = 0.35, 2.0, 0.15, 0.02, 1.5, 0.12, 0.008
    arm = planar_2r(
        l1,
        [
            Body("b1", "link1", m1, np.array([c1, 0, 0]), _disc(m1, I1)),
            Body("b2", "link2", m2, np.array([c2, 0, 0]), _disc(m2, I2)),
        ],
    )
    M = _hand_mass_matrix(0.5, l1, m1, c1, I1, m2, c2, I2)
    nf = natural_frequencies(arm, np.array([0.0, 0.5]), [2e4, math.inf])
    assert nf.frequencies == pytest.approx([math.sqrt(2e4 / M[0, 0]) / (2 * math.pi)])
    assert nf.mode_shapes[1, 0] == 0.0 and nf.stiffness[1] == math.inf


def test_thesis_arm_first_frequency_worst_over_a_sample():
    arm = hc.load_arm("thesis")
    cat = hc.hardware.load_catalog()
    hd25, hd14 = cat.harmonic_drive("hd_csf_25_100"), cat.harmonic_drive("hd_csf_14_100")
    drives = [hd25.deflection] * 3 + [hd14.deflection] * 3
    rng = np.random.default_rng(1)
    qs = rng.uniform(arm.lower, arm.upper, size=(6, 6))
    worst = first_natural_frequency(arm, qs, drives, payload=1.0)
    each = [natural_frequencies(arm, q, drives, payload=1.0).first for q in qs]
    assert worst.frequency == pytest.approx(min(each)) and worst.frequencies == pytest.approx(each)
    assert worst.q == pytest.approx(qs[int(np.argmin(each))])
    assert 1.0 < worst.frequency < 200.0
    # the softest slope (zero torque) and the rotors on the link side both lower it
    q = worst.q
    base = natural_frequencies(arm, q, drives, payload=1.0).first
    assert (
        natural_frequencies(arm, q, drives, payload=1.0, drive_torque="zero").first <= base + 1e-9
    )
    arm_rotor = arm.replace(
        joints=tuple(
            Joint(j.name, j.lower, j.upper, j.max_velocity, j.max_acceleration, 100.0, 5e-5)
            for j in arm.joints
        )
    )
    assert (
        natural_frequencies(arm_rotor, q, drives, payload=1.0, include_drive_inertia=True).first
        < base
    )
    # link members in series soften it further
    fore = Member(0.376, RoundTube(0.05, 0.002), AL, name="fore")
    assert natural_frequencies(arm, q, drives, payload=1.0, links=[LinkBeam(fore, 2)]).first < base


# --- bad input -------------------------------------------------------------------------------------


def test_bad_input_is_one_line_naming_the_field():
    arm = hc.load_arm("thesis")
    q = np.zeros(6)
    fore = Member(0.376, RoundTube(0.05, 0.002), AL, name="fore")
    cases = [
        (lambda: static_deflection(arm, q, [1e4] * 5), r"joint_stiffness: expected 6 entries"),
        (lambda: static_deflection(arm, q, -1.0), r"joint_stiffness\[0\]: must be > 0 N m/rad"),
        (lambda: static_deflection(arm, q, "stiff"), r"joint_stiffness: expected 6 entries"),
        (lambda: static_deflection(arm, np.zeros(5), 1e4), r"q: expected shape \(6,\), got \(5,\)"),
        (lambda: static_deflection(arm, q, 1e4, payload=-1.0), r"payload_kg: must be >= 0, got -1"),
        (
            lambda: static_deflection(arm, q, 1e4, links=[LinkBeam(fore, 6)]),
            r"links.fore.actuator: must be < 6",
        ),
        (lambda: LinkBeam(fore, 1, axis="x"), r"links.fore.axis: expected 'y' or 'z', got 'x'"),
        (lambda: natural_frequencies(arm, q, math.inf), r"every actuator is rigid"),
        (
            lambda: natural_frequencies(arm, q, 1e4, drive_torque="max"),
            r"drive_torque: expected 'static' or 'zero'",
        ),
        (
            lambda: first_natural_frequency(arm, [q], 1e4, payloads=1.0),
            r"unknown keyword 'payloads'",
        ),
        (lambda: first_natural_frequency(arm, q, 1e4), r"q_samples: expected shape \(N, 6\)"),
    ]
    for build, message in cases:
        with pytest.raises(ModelError, match=message) as exc:
            build()
        assert "\n" not in str(exc.value)


def test_beam_deflection_adds():
    s = BeamDeflection(1.0, 2.0) + BeamDeflection(0.5, 0.25)
    assert (s.deflection, s.slope) == (1.5, 2.25)


# --- the smooth constraint form -----------------------------------------------------------------


def test_frequency_margins_agree_with_the_eigen_solve_and_have_exact_derivatives():
    l1, m1, c1, I1, m2, c2, I2 = 0.35, 2.0, 0.15, 0.02, 1.5, 0.12, 0.008
    arm = planar_2r(
        l1,
        [
            Body("b1", "link1", m1, np.array([c1, 0, 0]), _disc(m1, I1)),
            Body("b2", "link2", m2, np.array([c2, 0, 0]), _disc(m2, I2)),
        ],
    )
    q = np.array([0.0, 0.8])
    k = [3e4, 8e3]
    f1 = natural_frequencies(arm, q, k).first
    M = hc.mass_matrix(arm, q, coordinates="actuator", include_drive_inertia=False)
    assert min(frequency_margins(M, k, 0.99 * f1)) > 0
    assert min(frequency_margins(M, k, 1.01 * f1)) < 0
    # the last pivot is det(A) / det(A_11): zero exactly at the first frequency
    assert frequency_margins(M, k, f1)[-1] == pytest.approx(0.0, abs=1e-6 * max(k))
    # a batch of configurations: one pivot array per coordinate
    qs = np.array([[0.0, 0.8], [0.0, 2.0], [0.0, -1.0]])
    Ms = hc.mass_matrix(arm, qs, coordinates="actuator", include_drive_inertia=False)
    batch = frequency_margins(Ms, k, 0.9 * f1)
    for i in range(len(qs)):
        single = frequency_margins(Ms[i], k, 0.9 * f1)
        assert [float(b[i]) for b in batch] == pytest.approx([float(s) for s in single])
    # CasADi: symbolic stiffness, jacobian against finite differences
    ks = ca.SX.sym("k", 2)
    g = ca.Function(
        "margins", [ks], [ca.vertcat(*frequency_margins(ca.DM(M), [ks[0], ks[1]], 20.0))]
    )
    Jg = np.array(ca.Function("margins_jacobian", [ks], [ca.jacobian(g(ks), ks)])(k))
    assert np.array(g(k)).ravel() == pytest.approx(frequency_margins(M, k, 20.0), rel=1e-12)
    for j in range(2):
        e = np.zeros(2)
        e[j] = 1.0
        fd = (
            np.array(frequency_margins(M, list(np.add(k, e)), 20.0))
            - np.array(frequency_margins(M, list(np.subtract(k, e)), 20.0))
        ) / 2
        assert Jg[:, j] == pytest.approx(fd, rel=1e-6, abs=1e-9)


def test_worked_examples_in_the_docstrings_hold():
    import hsarm_core.stiffness as stiffness_module

    result = doctest.testmod(stiffness_module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted >= 6


def test_tool_deflection_numpy_casadi_and_derivatives():
    arm = hc.load_arm("thesis")
    q0 = np.radians([10, 45, -30, 20, 30, 0])
    k = np.array([3.1e4, 3.1e4, 3.1e4, 4.7e3, 4.7e3, 4.7e3])
    pc = np.array([0.0, 0.0, 0.05])
    ref = static_deflection(arm, q0, list(k), payload=1.0, payload_com=pc).tool_displacement
    assert tool_deflection(arm, q0, list(1 / k), payload=1.0, payload_com=pc) == pytest.approx(
        ref, rel=1e-12
    )
    # symbolic configuration
    qs = ca.SX.sym("q", 6)
    dx = tool_deflection(arm, qs, list(1 / k), payload=1.0, payload_com=pc)
    f = ca.Function("dx", [qs], [dx])
    assert np.array(f(q0)).ravel() == pytest.approx(ref, rel=1e-12)
    J = np.array(ca.Function("dx_jacobian", [qs], [ca.jacobian(dx, qs)])(q0))
    for j in range(6):
        e = np.zeros(6)
        e[j] = 1e-6
        fd = (
            tool_deflection(arm, q0 + e, list(1 / k), payload=1.0, payload_com=pc)
            - tool_deflection(arm, q0 - e, list(1 / k), payload=1.0, payload_com=pc)
        ) / 2e-6
        assert J[:, j] == pytest.approx(fd, rel=1e-5, abs=1e-12)
    # symbolic member size: the forearm tube's outer diameter in series with drive 3
    d = ca.SX.sym("d")

    def compliance(D):
        link = LinkBeam(Member(0.376, RoundTube(D, 0.002), AL, name="fore"), 2)
        c = list(1 / k)
        c[2] = c[2] + link.compliance
        return c

    g = ca.Function("dz", [d], [tool_deflection(arm, q0, compliance(d), payload=1.0)[2]])
    dg = float(ca.Function("dz_gradient", [d], [ca.jacobian(g(d), d)])(0.05))
    num = [
        tool_deflection(arm, q0, compliance(D), payload=1.0)[2] for D in (0.05 + 1e-7, 0.05 - 1e-7)
    ]
    assert dg == pytest.approx((num[0] - num[1]) / 2e-7, rel=1e-6)
    assert float(g(0.05)) == pytest.approx(
        tool_deflection(arm, q0, compliance(0.05), payload=1.0)[2]
    )


# --- batched over configurations, against a per-point computation -------------------------------


def _per_point_deflection(arm, q, drives, payload, pc):
    """The static deflection of one configuration written out independently of the batch:
    single-configuration gravity torques, Jacobian and forward kinematics."""
    P = arm.actuator_matrix
    tau = np.asarray(hc.gravity_torques(arm, q, coordinates="actuator"), float)
    J = np.asarray(hc.jacobian(arm, q), float)
    R = np.asarray(hc.forward_kinematics(arm, q), float)[:3, :3]
    r = R @ pc
    # the point's velocity column j: v_j + w_j x r (= J_v - [r]x J_w)
    v = J[:3] + np.array([np.cross(J[3:, j], r) for j in range(J.shape[1])]).T
    Jp = np.vstack([v, J[3:]]) @ P
    tau = tau - Jp[:3].T @ (payload * np.asarray(arm.gravity))
    dphi = -np.array([float(np.asarray(d(t))) for d, t in zip(drives, tau, strict=True)])
    return Jp[:3] @ dphi


def test_batched_deflection_and_frequency_equal_the_per_point_loop():
    from hsarm_core.stiffness import static_deflections

    arm = hc.load_arm("thesis")
    cat = hc.hardware.load_catalog()
    hd25, hd14 = cat.harmonic_drive("hd_csf_25_100"), cat.harmonic_drive("hd_csf_14_100")
    drives = [hd25.deflection] * 3 + [hd14.deflection] * 3
    pc = np.array([0.0, 0.01, 0.05])
    qs = np.random.default_rng(7).uniform(arm.lower, arm.upper, size=(40, 6))
    sd = static_deflections(arm, qs, drives, payload=1.0, payload_com=pc)
    for k, q in enumerate(qs):
        ref = _per_point_deflection(arm, q, drives, 1.0, pc)
        assert np.max(np.abs(sd.tool_displacement[k] - ref)) <= 1e-12 * max(1.0, np.abs(ref).max())
    worst = first_natural_frequency(arm, qs, drives, payload=1.0, payload_com=pc)
    # per point through scipy.linalg.eigh (the single-configuration path)
    each = np.array(
        [natural_frequencies(arm, q, drives, payload=1.0, payload_com=pc).first for q in qs]
    )
    assert np.max(np.abs(worst.frequencies - each) / each) < 1e-12
    assert sd.magnitudes.max() == pytest.approx(
        max(static_deflection(arm, q, drives, payload=1.0, payload_com=pc).magnitude for q in qs),
        rel=1e-12,
    )


def test_breakdown_parts_add_up_to_the_total():
    from hsarm_core.stiffness import static_deflections

    arm = hc.load_arm("thesis")
    up = Member(0.30, RoundTube(0.04, 0.002), AL, name="upper")
    fore = Member(0.376, RoundTube(0.03, 0.002), AL, name="fore")
    qs = np.random.default_rng(2).uniform(arm.lower, arm.upper, size=(9, 6))
    links = [LinkBeam(up, 1), LinkBeam(fore, 2)]
    sd = static_deflections(arm, qs, [3e4] * 6, links=links, payload=0.7)
    assert sd.link_names == ("upper", "fore")
    np.testing.assert_allclose(
        sd.per_drive.sum(axis=1) + sd.per_link.sum(axis=1), sd.tool_displacement, atol=1e-15
    )
    # a link's part is its actuator's Jacobian column times its own rotation -c tau
    k = sd.worst
    one = sd.at(k)
    assert one.from_links == pytest.approx(sd.per_link[k].sum(axis=0), abs=1e-15)
    c_fore = fore.length / (3.0 * fore.bending_stiffness("z"))
    assert sd.link_deflection[:, 2] == pytest.approx(-c_fore * sd.torque[:, 2], rel=1e-12)


def test_coupler_path_compliance_by_hand_and_paths_in_parallel():
    from hsarm_core.stiffness import CouplerPath, static_deflections

    crank = Member(0.22, RoundTube(0.02, 0.0015), AL, name="crank")
    coupler = Member(0.30, RoundTube(0.015, 0.001), AL, name="coupler")
    fore = Member(0.376, RoundTube(0.03, 0.0015), AL, name="fore")
    r = 0.22
    path = CouplerPath(crank, coupler, fore, r, 2, 1, name="p")
    gamma = np.radians([90.0, 40.0])
    hand = (
        r / (3 * crank.bending_stiffness("z"))
        + r / (3 * fore.bending_stiffness("z"))
        + 1.0 / (coupler.axial_stiffness * (r * np.sin(gamma)) ** 2)
    )
    assert path.compliance(gamma) == pytest.approx(hand, rel=1e-14)
    # two equal paths in parallel: half the compliance, applied on actuator 2 of the arm
    arm = hc.load_arm("thesis")
    qs = np.random.default_rng(4).uniform(arm.lower, arm.upper, size=(5, 6))
    phi = hc.joint_to_actuator(arm, qs)
    one = static_deflections(arm, qs, [3e4] * 6, links=[path], payload=1.0)
    two = static_deflections(arm, qs, [3e4] * 6, links=[path, path], payload=1.0)
    c = path.compliance(phi[:, 2] - phi[:, 1])
    assert one.link_deflection[:, 2] == pytest.approx(-c * one.torque[:, 2], rel=1e-12)
    assert two.link_deflection[:, 2] == pytest.approx(-0.5 * c * two.torque[:, 2], rel=1e-12)
    assert two.link_names == ("p || p",)
    # stiffer in parallel: a higher first frequency
    f1 = first_natural_frequency(arm, qs, [3e4] * 6, links=[path]).frequency
    f2 = first_natural_frequency(arm, qs, [3e4] * 6, links=[path, path]).frequency
    assert f2 > f1


def test_coupler_path_bad_input():
    from hsarm_core.stiffness import CouplerPath

    m = Member(0.2, RoundTube(0.02, 0.001), AL, name="m")
    with pytest.raises(ModelError, match=r"links\.p\.parallel_to: must differ"):
        CouplerPath(m, m, m, 0.2, 2, 2, name="p")
    with pytest.raises(ModelError, match=r"links\.p\.lever: must be > 0 m"):
        CouplerPath(m, m, m, 0.0, 2, 1, name="p")
    with pytest.raises(ModelError, match=r"links\.p: a CouplerPath depends on the configuration"):
        actuator_compliances(1e4, 6, links=[CouplerPath(m, m, m, 0.2, 2, 1, name="p")])
    arm = hc.load_arm("thesis")
    with pytest.raises(ModelError, match=r"links\.p\.parallel_to: must be < 6"):
        static_deflection(arm, np.zeros(6), 1e4, links=[CouplerPath(m, m, m, 0.2, 2, 7, name="p")])
