"""The Python API: one call runs a study (a file or a dict) and returns its results."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

import hsarm
import hsarm_core as hc
from hsarm.cli import main, verdict_lines
from hsarm_core.errors import StudyConfigError

SMALL = Path(__file__).parent / "data" / "studies" / "small.yaml"


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> hsarm.StudyResults:
    return hsarm.run_study(SMALL, out=tmp_path_factory.mktemp("api") / "small")


def test_results_object_reads_the_folder(results):
    assert results.summary == json.loads((results.out / "summary.json").read_text())
    assert results.selected == "five_bar"
    cases = results.cases
    assert {"kind", "key"} <= set(cases.columns) and len(cases) > 10
    assert cases["kind"].str.startswith("design:start:").any()
    comparison = results.table("comparison.csv")
    assert set(comparison["mechanism"]) == {"two_link", "five_bar", "six_bar"}
    with pytest.raises(StudyConfigError, match=r"no table 'nope\.csv'"):
        results.table("nope.csv")


def test_the_arm_is_the_chosen_design(results):
    arm = results.arm
    assert isinstance(arm, hc.Arm)
    params = results.summary["mechanisms"]["five_bar"]["parameters"]
    masses = {b.name: b.mass for b in arm.bodies}
    for body, m in (("upper_arm", "m2"), ("crank", "m3"), ("coupler", "m4"), ("forearm", "m5")):
        assert masses[body] == pytest.approx(params[m], rel=1e-12)
    # the URDF written by the run is the one the results object exports again
    before = (results.out / "arm.urdf").read_text()
    results.export(urdf=True, mjcf=False)
    assert (results.out / "arm.urdf").read_text() == before


def test_load_results_rereads_without_running(results):
    again = hsarm.load_results(results.out)
    assert again.summary == results.summary
    with pytest.raises(StudyConfigError, match="not a finished hsarm run"):
        hsarm.load_results(results.out / "tables")


def test_a_dict_study_runs_like_its_file(results, tmp_path):
    data = yaml.safe_load(SMALL.read_text())
    res = hsarm.run_study(data, out=tmp_path / "from_dict")
    new, old = res.summary, results.summary
    assert new["selected"] == old["selected"]
    assert new["mechanisms"] == old["mechanisms"]
    assert new["validation"] == old["validation"]
    assert yaml.safe_load((res.out / "study.yaml").read_text()) == data


def test_a_bad_dict_study_is_one_line_and_writes_nothing(tmp_path):
    data = yaml.safe_load(SMALL.read_text())
    data["solver"] = {"n_starts": 0}
    with pytest.raises(StudyConfigError) as err:
        hsarm.run_study(data, out=tmp_path / "bad")
    assert "solver.n_starts" in str(err.value)
    assert not (tmp_path / "bad").exists()
    with pytest.raises(StudyConfigError, match="expected a path or a dict"):
        hsarm.run_study(42, out=tmp_path / "bad")


def test_cli_names_each_hardware_sets_verdict(results, capsys):
    lines = verdict_lines(results.summary)
    assert lines[0] == "selected: five_bar"
    checks = results.summary["validation"]["checks"]
    passed = sum(c["passed"] for c in checks)
    assert lines[1].startswith(f"study hardware: {passed}/{len(checks)} checks pass")
    summary = {
        "selected": "x",
        "validation": {"checks": [{"name": "a", "joint": 1, "passed": False}]},
        "hardware_alternatives": {
            "modern": {"validation": {"checks": [{"name": "a", "passed": True}]}}
        },
    }
    assert verdict_lines(summary) == [
        "selected: x",
        "study hardware: 0/1 checks pass (1 fail: a joint 1)",
        "modern: 1/1 checks pass",
    ]
    failed = {
        "selected": "x",
        "selection": {"feasible": False},
        "codesign": {
            "sequential": {"sustained_cycle_time_s": 1.25},
            "codesign": {"sustained_cycle_time_s": 1.0},
            "gain": 0.8,
        },
    }
    lines = verdict_lines(failed)
    assert lines[0].startswith("selected: x (no mechanism met the study's constraints")
    assert (
        lines[1]
        == "co-design: sustained cycle 1 s against the sequential design's 1.25 s (gain 0.8)"
    )
    assert main(["export", str(results.out), "--mjcf", "--quiet"]) == 0
