"""studies/whole_arm.yaml, shrunk (five-bar only, 5 x 5 workspace, 2 starts, a 3-point
front) with the study's own frequency bound (``natural_frequency_modes: without_base``):
it runs, its designs meet the whole-arm bounds, it reports what whole-arm decoupling costs,
the tip deflection by source, the front with its reference designs and the all-mode verdict
(``stiffness.requirement``).

On all six joints no design within the study's bounds meets 25 Hz: the base mode, with
the catalogue's stiffest drive on joint 1, stays below 25 Hz whatever the tubes
(:func:`test_no_design_reaches_the_all_joint_bound`), which is why the study bounds the
modes without the base. Joints 2-3 alone reach 25 Hz with the CSG-32-100 drives, not with
the source's CSF-25-100 (:func:`test_the_source_drives_cannot_reach_the_frequency_bound`)."""

import json
import re
from pathlib import Path

import pytest

from hsarm.runner import run_study

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def small_whole_arm(tmp_path_factory):
    text = (ROOT / "studies" / "whole_arm.yaml").read_text()
    start, end = text.index("  two_link:\n"), text.index("  five_bar:\n")
    text = text[:start] + text[end:]
    start, end = text.index("  six_bar:\n"), text.index("\nworkspace:")
    text = text[:start] + text[end:]
    text = text.replace("n: 13}", "n: 5}").replace("n_starts: 8", "n_starts: 2")
    assert "natural_frequency_modes: without_base" in text
    text = re.sub(r"n_points: \d+", "n_points: 3", text)
    d = tmp_path_factory.mktemp("whole_arm")
    (d / "whole_arm.yaml").write_text(text)
    run_study(d / "whole_arm.yaml", out_dir=d / "run", quiet=True, report=False)
    return {**json.loads((d / "run" / "summary.json").read_text()), "_run_dir": str(d / "run")}


def test_whole_arm_study_meets_its_bounds_and_reports_the_cost(small_whole_arm):
    s = small_whole_arm
    five = s["mechanisms"]["five_bar"]
    assert five["success"], five["reason"]
    assert five["objectives"]["whole_arm_decoupling_max"] <= 0.1 + 1e-6
    assert five["constraints"]["natural_frequency"]["value"] >= 25.0 - 1e-6
    # the summary's all-joint figure has the base and wrist modes too: not above the bound's
    assert five["stiffness"]["first_natural_frequency_hz"] <= five["constraints"][
        "natural_frequency"
    ]["value"] * (1 + 1e-9)
    assert five["whole_arm"]["decoupling_max"][-1] == pytest.approx(
        five["objectives"]["whole_arm_decoupling_max"], rel=1e-9
    )
    # the bound leaves the base out; the summary says the all-mode figure misses it
    r = five["stiffness"]["requirement"]
    assert r["modes"] == "without_base" and r["min_hz"] == 25.0
    assert r["design_bound_hz"] == pytest.approx(
        five["constraints"]["natural_frequency"]["value"], rel=1e-9
    )
    assert r["all_modes_first_hz"] == five["stiffness"]["first_natural_frequency_hz"] < 25.0
    assert r["all_modes_met"] is False and r["binding_joint"] == 1
    assert five["stiffness"]["first_mode_energy_share"][0] > 0.99
    # Rayleigh's quotient with the mode shape held: K1 scaled so the base's share reaches 25 Hz
    s1 = five["stiffness"]["first_mode_energy_share"][0]
    a = r["base_k1_needed_nm_per_rad"] / r["base_k1_nm_per_rad"]
    assert (a * s1 + 1 - s1) * r["all_modes_first_hz"] ** 2 == pytest.approx(25.0**2, rel=1e-12)
    assert s["selection"]["feasible"] is True
    assert {"outer_diameter_5", "wall_5", "mc5", "rc5"} <= set(five["parameters"])
    assert s["metadata"]["parameters"]["wall_5"] == {"quantity": "length", "unit": "m"}
    cost = s["findings"]["whole_arm_decoupling_cost"]
    assert cost["mechanism"] == "five_bar"
    wa, src, none = cost["whole_arm"], cost["source"], cost["none"]
    # decoupling the whole arm costs mass; the source's view leaves the whole arm coupled
    assert wa["moving_mass_kg"] > src["moving_mass_kg"] >= none["moving_mass_kg"] - 1e-6
    assert src["whole_arm_decoupling_max"] > 0.1 and src["decoupling_max"] <= 0.1 + 1e-6


def test_whole_arm_front_runs_from_no_decoupling_to_the_design(small_whole_arm):
    s = small_whole_arm
    (p,) = s["pareto"]
    five = s["mechanisms"]["five_bar"]["objectives"]
    assert p["held"] == {} and p["decoupling_bound"] == "none"
    assert p["x_end"] == pytest.approx(five["moving_mass"], rel=1e-12)
    refs = p["references"]
    cost = s["findings"]["whole_arm_decoupling_cost"]
    for k in ("whole_arm", "source", "none"):
        assert refs[k]["moving_mass"] == pytest.approx(cost[k]["moving_mass_kg"], rel=1e-12)
    # without the bound, the lightest point is no decoupled design: above the study's bound
    assert p["points"] == 3 and p["non_dominated"] >= 2


def test_report_says_the_bound_leaves_the_base_out(small_whole_arm):
    """The whole-arm section carries the all-mode verdict next to the design bound."""
    import html
    import re as _re

    from reports import load_output, render_html

    text, _ = render_html(load_output(small_whole_arm["_run_dir"]))
    plain = html.unescape(_re.sub(r"<[^>]+>", " ", text))
    r = small_whole_arm["mechanisms"]["five_bar"]["stiffness"]["requirement"]
    assert "the design bound excludes the base mode" in plain
    assert (
        f"The all-mode first frequency misses 25 Hz for five_bar ({r['all_modes_first_hz']:.4g} Hz"
        in plain
    )
    assert "base K1 needed" in plain


def test_stiffness_breakdown_table_adds_up(small_whole_arm, tmp_path_factory):
    import pandas as pd

    run = Path(small_whole_arm["_run_dir"])
    df = pd.read_csv(run / "tables" / "stiffness_breakdown.csv")
    total = df[df["kind"] == "total"]["magnitude_mm"].iloc[0]
    parts = df[df["kind"] != "total"]
    assert parts["along_total_mm"].sum() == pytest.approx(total, rel=1e-9)
    assert total == pytest.approx(
        small_whole_arm["mechanisms"]["five_bar"]["stiffness"]["tip_deflection_mm"], rel=1e-9
    )
    kinds = set(parts["kind"])
    assert {"drive torsion", "link bending", "coupler path"} <= kinds
    assert set(parts[parts["kind"] == "link bending"]["source"]) == {"link_2", "link_5"}


def test_the_source_drives_cannot_reach_the_frequency_bound(tmp_path):
    """25 Hz of joints 2-3 with the tubes compliant and the source's CSF-25-100 drives: the
    five-bar fails, and says why."""
    from design.solvers import solve_ipopt
    from hsarm.resolve import prepare_study

    text = (ROOT / "studies" / "whole_arm.yaml").read_text().replace("n: 13}", "n: 5}")
    assert "harmonic_drive: hd_csg_32_100" in text
    text = text.replace("harmonic_drive: hd_csg_32_100", "harmonic_drive: hd_csf_25_100")
    text = text.replace(
        "natural_frequency_modes: without_base", "natural_frequency_modes: joints_2_3"
    )
    (tmp_path / "whole_arm.yaml").write_text(text)
    pb = prepare_study(tmp_path / "whole_arm.yaml").problems["five_bar"]
    r = solve_ipopt(pb, n_starts=2, seed=1)
    assert not r.success
    assert r.reason.startswith("natural_frequency infeasible"), r.reason
    assert "upper bound active" in r.reason


def test_no_design_reaches_the_all_joint_bound():
    """The bundled study's finding. Locking joints 2-6 can only raise the first frequency,
    and the base's inertia only grows with any tube size and the counterweight (every
    mass adds ``m r^2``): the base mode at the lightest design (every size at its lower
    bound, no counterweight) bounds the all-joint first frequency of every design in the
    box. With the CSG-32-100 (K1 67,000 N m/rad, the catalogue's stiffest) that is below
    25 Hz (the solver's last points have the base's mode first, its share of the strain
    energy ~1: summary.json stiffness.first_mode_energy_share). The wrist
    (CSF-14-100 on joint 5) is not what binds; with the size-8 gear it would be."""
    import math

    from design.handoff import designed_arm
    from hsarm.arm_measures import stiffness_block
    from hsarm.resolve import prepare_study
    from hsarm_core import stiffness as stf
    from hsarm_core.hardware import load_catalog

    setup = prepare_study(ROOT / "studies" / "whole_arm.yaml")
    cat = load_catalog()
    stiffest = max(d.stiffness_k1 for d in cat.parts["harmonic_drive"].values())
    assert setup.hardware[0].drive.stiffness_k1 == stiffest == 67000.0
    for name, pb in setup.problems.items():
        lo = {v.name: v.lower for v in pb.variables}
        p = {k: float(v) for k, v in pb.parameters(lo).items()}
        arm = designed_arm(setup.arm, pb, p)
        q = pb.arm_frequency.q
        k1 = [h.drive.stiffness_k1 for h in setup.hardware]
        base = stf.first_natural_frequency(arm, q, [k1[0]] + [math.inf] * 5, payload=1.0)
        assert 24.0 < base.frequency < 25.0, name
        st = stiffness_block(setup, pb, p)
        assert st["first_natural_frequency_hz"] <= base.frequency
        ev = pb.evaluate(lo)["constraints"]
        assert ev["natural_frequency.fixed_joints"]["value"] > 25.0
    size8 = cat.harmonic_drive("hd_size_8_100").stiffness_k1
    wrist = [math.inf] * 4 + [size8, math.inf]
    assert stf.first_natural_frequency(arm, q, wrist, payload=1.0).frequency < 25.0
