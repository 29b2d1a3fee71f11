"""studies/whole_arm.yaml, shrunk (five-bar only, 5 x 5 workspace, 2 starts, a 3-point
front): it runs, its designs meet the whole-arm bounds, it reports what whole-arm
decoupling costs, the tip deflection by source and the front with its reference designs.

The bundled study's 25 Hz on joints 2-3 (drives at K1 in series with the tubes) is met with
its CSG-32-100 drives; with the source's CSF-25-100 it cannot be met within the tube bounds
(:func:`test_the_source_drives_cannot_reach_the_frequency_bound`)."""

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
    assert "natural_frequency_min_hz: 25.0" in text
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
    assert five["constraints"]["natural_frequency"]["value"] >= 15.0 - 1e-6
    # the summary's all-joint figure has the base and wrist modes too: not above the bound's
    assert five["stiffness"]["first_natural_frequency_hz"] <= five["constraints"][
        "natural_frequency"
    ]["value"] * (1 + 1e-9)
    assert five["whole_arm"]["decoupling_max"][-1] == pytest.approx(
        five["objectives"]["whole_arm_decoupling_max"], rel=1e-9
    )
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
    (tmp_path / "whole_arm.yaml").write_text(text)
    pb = prepare_study(tmp_path / "whole_arm.yaml").problems["five_bar"]
    r = solve_ipopt(pb, n_starts=2, seed=1)
    assert not r.success
    assert r.reason.startswith("natural_frequency infeasible"), r.reason
    assert "upper bound active" in r.reason
