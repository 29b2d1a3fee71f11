"""The exports carry the designed bodies (tubes, mounted parts, counterweights), each its own body.

Built from the member data of ``studies/whole_arm.yaml`` (the study's tube sizes at their
start values, a counterweight on the forearm) through ``design.handoff.designed_arm``;
read back by Pinocchio (URDF, open tree, fixed links merged) and MuJoCo (MJCF, closed by
``<connect>``, armature on the actuator hinges). With the exports' constant maps
``q_tree = G q + g0`` the reductions ``G^T M_tree G`` and ``G^T tau_tree`` are compared
with hsarm_core's mass matrix (the joints 2-3 block in actuator coordinates, the block
the whole-arm measures use) and gravity torques.
"""

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import hsarm_core as hc
from design.handoff import designed_arm
from hsarm.resolve import prepare_study
from hsarm_core.export import mjcf_coordinates, mjcf_string, urdf_coordinates, urdf_string
from hsarm_core.hardware import apply_hardware

pin = pytest.importorskip("pinocchio")
mujoco = pytest.importorskip("mujoco")

STUDY = Path(__file__).parent.parent / "studies" / "whole_arm.yaml"
TOL = 1e-10


@pytest.fixture(scope="module")
def whole_arm_setup():
    return prepare_study(STUDY)


def built_arm(setup, name: str) -> hc.Arm:
    """The mechanism's design at the study's start values, a 2.5 kg counterweight 0.12 m
    behind the elbow; the study's joint hardware (rotors) applied."""
    pb = setup.problems[name]
    x = {v.name: v.start for v in pb.variables}
    fa = pb.mechanism.forearm_link
    x[fa.counterweight_mass], x[fa.counterweight_distance] = 2.5, 0.12
    return apply_hardware(designed_arm(setup.arm, pb, pb.parameters(x)), setup.hardware)


MECHANISMS = ["two_link", "five_bar", "six_bar"]


@pytest.fixture(scope="module", params=MECHANISMS)
def arm(request, whole_arm_setup):
    return built_arm(whole_arm_setup, request.param)


def _samples(arm: hc.Arm, n: int = 40) -> np.ndarray:
    return np.random.default_rng(7).uniform(arm.lower, arm.upper, (n, arm.n_joints))


def test_the_designed_arm_has_the_member_bodies(arm):
    shaped = {b.name: b for b in arm.bodies if b.shape is not None}
    assert {"upper_arm_tube", "forearm_tube", "forearm_counterweight"} <= set(shaped)
    assert any("j4_motor" in n for n in shaped) and any("elbow_bearings" in n for n in shaped)
    tube = shaped["forearm_tube"]
    d = tube.shape.dimensions
    assert tube.shape.kind == "round_tube" and d["length"] == pytest.approx(0.376)
    # the tube's mass from its sizes: rho pi (Ro^2 - Ri^2) L, aluminium 7075-T6
    ro, ri = d["outer_diameter"] / 2, d["outer_diameter"] / 2 - d["wall"]
    assert tube.mass == pytest.approx(2810 * np.pi * (ro**2 - ri**2) * d["length"], rel=1e-12)
    assert shaped["forearm_counterweight"].mass == 2.5


def test_urdf_carries_each_body_with_its_geometry(arm):
    root = ET.fromstring(urdf_string(arm))
    links = {el.get("name"): el for el in root.findall("link")}
    joints = {el.get("name"): el for el in root.findall("joint")}
    for b in (b for b in arm.bodies if b.shape is not None):
        link = links[b.name]
        assert float(link.find("inertial/mass").get("value")) == b.mass
        xyz = [float(v) for v in link.find("inertial/origin").get("xyz").split()]
        np.testing.assert_array_equal(xyz, b.com)
        j = joints[f"{b.name}_fixed"]
        assert j.get("type") == "fixed" and j.find("parent").get("link") == b.frame
        kind, size = b.shape.primitive()
        for tag in ("visual", "collision"):
            g = link.find(f"{tag}/geometry/{kind}")
            assert g is not None, (b.name, tag)
            if kind == "cylinder":
                assert float(g.get("radius")) == size[0] and float(g.get("length")) == size[1]


def test_pinocchio_reproduces_mass_matrix_gravity_and_mass(arm):
    model = pin.buildModelFromXML(urdf_string(arm), mimic=False)
    data = model.createData()
    model.gravity.linear = arm.gravity
    C = urdf_coordinates(arm)
    idx = np.array([model.joints[model.getJointId(n)].idx_q for n in C.joints])
    total = sum(model.inertias[i].mass for i in range(model.njoints))
    assert total == pytest.approx(arm.total_mass, abs=1e-12)
    P = arm.actuator_matrix
    worst_m = worst_g = 0.0
    for q in _samples(arm):
        qf = np.empty(model.nq)
        qf[idx] = C.tree_positions(q)
        Mf = pin.crba(model, data, qf)
        Mf = (np.triu(Mf) + np.triu(Mf, 1).T)[np.ix_(idx, idx)]
        M = C.reduce_matrix(Mf)
        M_hc = hc.mass_matrix(arm, q, include_drive_inertia=False)  # URDF has no rotors
        np.testing.assert_allclose(M, M_hc, atol=TOL, rtol=0)
        # the whole-arm block: joints 2-3 in actuator coordinates
        Mphi = (P.T @ M @ P)[1:3, 1:3]
        ref = hc.mass_matrix(arm, q, coordinates="actuator", include_drive_inertia=False)[1:3, 1:3]
        worst_m = max(worst_m, np.abs(Mphi - ref).max())
        g = C.reduce_forces(pin.computeGeneralizedGravity(model, data, qf)[idx])
        worst_g = max(worst_g, np.abs(g - hc.gravity_torques(arm, q)).max())
    assert worst_m < TOL and worst_g < TOL


def test_mujoco_reproduces_mass_matrix_gravity_and_mass(arm):
    m = mujoco.MjModel.from_xml_string(mjcf_string(arm))
    d = mujoco.MjData(m)
    C = mjcf_coordinates(arm)
    qadr = np.array([m.joint(n).qposadr[0] for n in C.joints])
    vadr = np.array([m.joint(n).dofadr[0] for n in C.joints])
    assert float(m.body_mass.sum()) == pytest.approx(arm.total_mass, abs=1e-12)
    for b in (b for b in arm.bodies if b.shape is not None):
        assert m.body(b.name).mass[0] == pytest.approx(b.mass, abs=0)
        kind, size = b.shape.primitive()
        geom = m.geom(f"{b.name}_geom")
        if kind == "cylinder":
            np.testing.assert_allclose(geom.size[:2], [size[0], size[1] / 2], rtol=1e-15)
    P = arm.actuator_matrix
    Mf = np.empty((m.nv, m.nv))
    worst_m = worst_g = 0.0
    for q in _samples(arm):
        d.qpos[qadr] = C.tree_positions(q)
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, Mf)
        M = C.reduce_matrix(Mf[np.ix_(vadr, vadr)])
        np.testing.assert_allclose(M, hc.mass_matrix(arm, q), atol=TOL, rtol=0)
        # the whole-arm block with the rotors (armature on the actuator hinges)
        Mphi = (P.T @ M @ P)[1:3, 1:3]
        ref = hc.mass_matrix(arm, q, coordinates="actuator")[1:3, 1:3]
        worst_m = max(worst_m, np.abs(Mphi - ref).max())
        g = C.reduce_forces(d.qfrc_bias[vadr])
        worst_g = max(worst_g, np.abs(g - hc.gravity_torques(arm, q)).max())
        eq = d.efc_pos[d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
        assert eq.size >= m.neq and np.abs(eq).max(initial=0.0) < 1e-14  # loops, rotors held
    assert worst_m < TOL and worst_g < TOL


def test_a_rotor_no_hinge_measures_gets_its_own_hinge(whole_arm_setup):
    """The two-link's motor 3 turns the forearm's absolute angle phi3 = q2 + q3: no hinge of
    the tree measures it, so the MJCF adds a rotor hinge on the base held by a fixed-tendon
    equality, its reflected inertia as armature; the rotor body's floor mass adds < 1e-12."""
    arm = built_arm(whole_arm_setup, "two_link")
    text = mjcf_string(arm)
    m = mujoco.MjModel.from_xml_string(text)
    C = mjcf_coordinates(arm)
    assert C.joints[-1] == "rotor3_joint"
    np.testing.assert_array_equal(C.matrix[-1], np.linalg.inv(arm.actuator_matrix)[2])
    arm_of = {n: m.dof_armature[m.joint(n).dofadr[0]] for n in ("rotor3_joint", "j2", "j3")}
    assert arm_of["rotor3_joint"] == arm.joints[2].reflected_inertia
    assert arm_of["j2"] == arm.joints[1].reflected_inertia and arm_of["j3"] == 0.0
    d = mujoco.MjData(m)
    # drive a point off the constraint: the equality reports the gap
    qadr = np.array([m.joint(n).qposadr[0] for n in C.joints])
    d.qpos[qadr] = C.tree_positions(np.radians([0, 30, 20, 0, 0, 0]))
    d.qpos[m.joint("rotor3_joint").qposadr[0]] += 0.01
    mujoco.mj_forward(m, d)
    eq = d.efc_pos[d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
    assert np.abs(eq).max() == pytest.approx(0.01, rel=1e-9)


def test_mujoco_reproduces_the_whole_arm_decoupling(whole_arm_setup):
    """The summary's whole-arm figure (worst |H12|/sqrt(H11 H22) at the first payload, 0 kg)
    from the MJCF alone: joints 2-3 of MuJoCo's mass matrix in actuator coordinates."""
    from hsarm.arm_measures import whole_arm_block, workspace_q

    setup, name = whole_arm_setup, "five_bar"
    pb = setup.problems[name]
    x = {v.name: v.start for v in pb.variables}
    fa = pb.mechanism.forearm_link
    x[fa.counterweight_mass], x[fa.counterweight_distance] = 2.5, 0.12
    params = pb.parameters(x)
    arm = built_arm(setup, name)
    m = mujoco.MjModel.from_xml_string(mjcf_string(arm))
    d = mujoco.MjData(m)
    C = mjcf_coordinates(arm)
    qadr = np.array([m.joint(n).qposadr[0] for n in C.joints])
    vadr = np.array([m.joint(n).dofadr[0] for n in C.joints])
    P, Mf, worst = arm.actuator_matrix, np.empty((m.nv, m.nv)), 0.0
    for q in workspace_q(setup, pb):
        d.qpos[qadr] = C.tree_positions(q)
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, Mf)
        H = (P.T @ C.reduce_matrix(Mf[np.ix_(vadr, vadr)]) @ P)[1:3, 1:3]
        worst = max(worst, abs(H[0, 1]) / np.sqrt(H[0, 0] * H[1, 1]))
    block = whole_arm_block(setup, pb, params)
    assert block["payload_kg"][0] == 0.0
    assert worst == pytest.approx(block["decoupling_max"][0], abs=1e-10)
