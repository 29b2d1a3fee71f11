"""The optimiser's joints 2-3 natural-frequency bound with member links (``modes: joints_2_3``).

``NaturalFrequencyLimit`` builds the links' springs with ``design.link_members.member_springs``
(the map ``hsarm.arm_measures.member_links`` uses) and sums them with
``hsarm_core.stiffness.link_compliances``; its frequency must equal
``hsarm_core.stiffness.first_natural_frequency`` of the designed arm with the same links,
joints 2-3 flexible at the constraint's drive stiffness (base and wrist rigid, the model the
constraint states), and its smooth rows must have exact derivatives in the tube sizes."""

import math
import re
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from design.handoff import designed_arm
from design.link_members import member_springs
from design.objectives import NaturalFrequencyLimit
from hsarm.arm_measures import member_links, workspace_q
from hsarm.resolve import prepare_study
from hsarm_core import stiffness as stf

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    text = (ROOT / "studies" / "whole_arm.yaml").read_text().replace("n: 13}", "n: 4}")
    text = re.sub(r"n_payloads: \d+", "n_payloads: 2", text)
    assert "natural_frequency_modes: without_base" in text
    text = text.replace(
        "natural_frequency_modes: without_base", "natural_frequency_modes: joints_2_3"
    )
    d = tmp_path_factory.mktemp("freq")
    (d / "whole_arm.yaml").write_text(text)
    return prepare_study(d / "whole_arm.yaml")


def _point(pb, rng):
    """A design inside the bounds, away from the start (walls at most a quarter of the size)."""
    x = {}
    for v in pb.variables:
        x[v.name] = float(rng.uniform(v.lower, v.upper))
    for n in list(x):
        if n.startswith("wall_"):
            lid = n[len("wall_") :]
            x[n] = min(x[n], 0.25 * x[f"outer_diameter_{lid}"])
    return pb.parameters(x)


def _constraint(pb):
    c = next(c for c in pb.constraints if isinstance(c, NaturalFrequencyLimit))
    assert c.modes == "joints_2_3" and pb.arm_frequency is None
    return c


@pytest.mark.parametrize("name", ["two_link", "five_bar", "six_bar"])
def test_constraint_frequency_equals_hsarm_core_eigen_solve(setup, name, rng):
    pb = setup.problems[name]
    con = _constraint(pb)
    k = con.stiffness_nm_per_rad
    springs = [math.inf, k[0], k[1], math.inf, math.inf, math.inf]
    com = setup.spec.whole_arm.payload_com_in_tool_m
    for _ in range(2):
        p = _point(pb, rng)
        (entry,) = con.entries(pb.evaluation(p))
        links, note = member_links(pb, p)
        assert note == "every link compliant"
        kinds = sorted(type(lk).__name__ for lk in links)
        n_paths = {"two_link": 0, "five_bar": 1, "six_bar": 2}[name]
        assert kinds == ["CouplerPath"] * n_paths + ["LinkBeam"] * 2
        arm = designed_arm(setup.arm, pb, p)
        qs = workspace_q(setup, pb)
        f = min(
            stf.first_natural_frequency(
                arm, qs, springs, links=links, payload=m, payload_com=com
            ).frequency
            for m in pb.whole_arm.payloads_kg
        )
        assert entry.value == pytest.approx(f, rel=1e-9, abs=0)
        # the tubes are compliant: the frequency is below the drives' alone
        rigid = min(
            stf.first_natural_frequency(arm, qs, springs, payload=m, payload_com=com).frequency
            for m in pb.whole_arm.payloads_kg
        )
        assert f < rigid
        # the smooth rows agree with the bound's verdict (Sylvester's law of inertia)
        for fmin in (0.9 * f, 1.1 * f):
            c = NaturalFrequencyLimit(fmin, k, "joints_2_3")
            (e,) = c.entries(pb.evaluation(p))
            worst = max(float(np.max(t)) for t in e.le)
            assert (worst <= 0) == (f >= fmin)


def test_member_links_is_the_shared_map(setup):
    pb = setup.problems["six_bar"]
    p = pb.parameters({v.name: float(v.start) for v in pb.variables})
    links, _ = member_links(pb, p)
    shared, rigid = member_springs(pb.mechanism, pb.members, p)
    assert rigid == ()
    assert [type(a) for a in links] == [type(b) for b in shared]
    phi = [np.zeros(1), np.array([0.3]), np.array([1.4])]
    for a, b in zip(stf.link_compliances(links, phi), stf.link_compliances(shared, phi)):
        np.testing.assert_array_equal(np.broadcast_to(a, (1,)), np.broadcast_to(b, (1,)))


@pytest.mark.parametrize("name", ["five_bar", "six_bar"])
def test_constraint_rows_have_exact_derivatives(setup, name):
    pb = setup.problems[name]
    con = _constraint(pb)
    x = ca.MX.sym("x", len(pb.variables))
    ev = pb.evaluation(pb.parameters([x[i] for i in range(x.numel())]))
    (entry,) = con.entries(ev)
    rows = ca.vertcat(*entry.le)
    w = np.linspace(0.5, 1.5, rows.numel())
    g = ca.Function("g", [x], [ca.dot(ca.DM(w), rows), entry.value])
    x0 = np.array([v.start for v in pb.variables])
    # the symbolic value is the numeric one
    (num,) = con.entries(pb.evaluation(pb.parameters(x0)))
    assert float(g(x0)[1]) == pytest.approx(num.value, rel=1e-12)
    grad = ca.Function("dg", [x], [ca.gradient(g(x)[0], x)])(x0).full().ravel()
    sizes = [i for i, v in enumerate(pb.variables) if v.name.startswith(("outer_", "wall_"))]
    assert np.all(np.abs(grad[sizes]) > 0), "the tube sizes must enter the bound"
    h = 1e-7
    fd = [(float(g(x0 + h * e)[0]) - float(g(x0 - h * e)[0])) / (2 * h) for e in np.eye(len(x0))]
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-7)
