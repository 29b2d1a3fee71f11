"""The iso9283 accuracy method wired into a study's summary.json (hsarm_core.validate.accuracy).

Runs ``tests/data/studies/small_iso.yaml`` (small.yaml with ``validation.accuracy.method:
iso9283``, 3 cycles, one speed) and a copy with every error source off; the library-level
figures (ISO 9283 statistics, error sources, calibration) have their own tests.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from hsarm.runner import run_study
from hsarm.study import study_size
from hsarm_core.errors import ModelError
from hsarm_core.simulate.budget import SOURCE_NAMES, SOURCES
from hsarm_core.validate import AccuracyTest

SMALL_ISO = Path(__file__).parent / "data" / "studies" / "small_iso.yaml"


@pytest.fixture(scope="module")
def iso_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("iso") / "small_iso"
    summary = run_study(SMALL_ISO, out_dir=out, quiet=True, report=False)
    return summary, out


@pytest.fixture(scope="module")
def off_run(tmp_path_factory):
    """small_iso with every error source off, no budget, no calibration."""
    d = tmp_path_factory.mktemp("iso_off")
    data = yaml.safe_load(SMALL_ISO.read_text())
    data["name"] = "small_iso_off"
    data["validation"]["accuracy"].update(
        error_sources="none", cycles=2, budget_cycles=None, calibration=None
    )
    study = d / "small_iso_off.yaml"
    study.write_text(yaml.safe_dump(data))
    return run_study(study, out_dir=d / "out", quiet=True, report=False)


def test_the_contract_keys(iso_run):
    v = iso_run[0]["validation"]
    assert v["accuracy_method"] == "iso9283"
    iso = v["iso9283"]
    assert [p["name"] for p in iso["poses"]] == ["P1", "P2", "P3", "P4", "P5"]
    for p in iso["poses"]:
        assert {
            "name",
            "position_m",
            "AP_mm",
            "RP_mm",
            "stabilisation_time_s",
            "overshoot_mm",
        } <= set(p)
        assert p["stabilisation_time_s"] >= 0 and p["overshoot_mm"] >= 0
    assert {"AP_mm", "RP_mm", "AT_mm", "RT_mm", "cycles"} <= set(iso)
    assert iso["cycles"] == 3
    assert iso["AT_mm"] > 0 and iso["RT_mm"] > 0
    # the path test's orientation components (ISO 9283 8.2, 8.3): a, b, c each
    assert len(iso["AT_abc_rad"]) == 3 and len(iso["RT_abc_rad"]) == 3
    assert all(x >= 0 for x in iso["AT_abc_rad"] + iso["RT_abc_rad"])
    assert max(iso["RT_abc_rad"]) > 0
    # accuracy_mm and repeatability_mm are the ISO 9283 worst-pose AP and RP
    assert v["accuracy_mm"] == pytest.approx(iso["AP_mm"])
    assert v["repeatability_mm"] == pytest.approx(iso["RP_mm"])
    assert iso["AP_mm"] == pytest.approx(max(p["AP_mm"] for p in iso["poses"]))
    assert {"AP_mm", "RP_mm"} <= set(v["source_method"])
    assert {"AP_before_mm", "AP_after_mm", "identified", "condition_number"} <= set(
        v["calibration"]
    )


def test_ap_rp_against_the_positions_read(iso_run):
    """AP = |barycentre - command|, RP = mean + 3 std of the distances to the barycentre
    (ISO 9283, 7.2.1, 7.2.2), by hand from the table of the positions read."""
    summary, out = iso_run
    iso = summary["validation"]["iso9283"]
    frame = pd.read_csv(out / "tables" / iso["table"])
    assert len(frame) == 5 * iso["cycles"]
    for pose in iso["poses"]:
        rows = frame[frame["pose"] == pose["name"]]
        for pre, ap, rp in (
            ("external", pose["AP_mm"], pose["RP_mm"]),
            ("sensor", None, None),
        ):
            x = rows[[f"{pre}_{a}_m" for a in "xyz"]].to_numpy()
            c = rows[[f"commanded_{a}_m" for a in "xyz"]].to_numpy()[0]
            bar = x.mean(axis=0)
            dist = np.linalg.norm(x - bar, axis=1)
            ap_hand = 1e3 * np.linalg.norm(bar - c)
            rp_hand = 1e3 * (dist.mean() + 3 * dist.std(ddof=1))
            if ap is not None:
                assert ap == pytest.approx(ap_hand, rel=1e-6, abs=1e-9)
                assert rp == pytest.approx(rp_hand, rel=1e-4, abs=1e-6)
        np.testing.assert_allclose(c, pose["position_m"], atol=1e-9)


def test_at_rt_against_the_corresponding_points(iso_run):
    """AT = max_i |x_bar_i - c_i|, RT = max_i (l_bar_i + 3 S_l_i) (ISO 9283, 8.2, 8.3), by
    hand from the table of the path test's corresponding points."""
    summary, out = iso_run
    iso = summary["validation"]["iso9283"]
    frame = pd.read_csv(out / "tables" / iso["path_table"])
    at = rt = 0.0
    for _, rows in frame.groupby("point"):
        x = rows[[f"attained_{a}_m" for a in "xyz"]].to_numpy()
        c = rows[[f"commanded_{a}_m" for a in "xyz"]].to_numpy()[0]
        bar = x.mean(axis=0)
        dist = np.linalg.norm(x - bar, axis=1)
        at = max(at, 1e3 * np.linalg.norm(bar - c))
        rt = max(rt, 1e3 * (dist.mean() + 3 * dist.std(ddof=1)))
    assert frame["cycle"].nunique() == 10
    assert iso["AT_mm"] == pytest.approx(at, rel=1e-6)
    assert iso["RT_mm"] == pytest.approx(rt, rel=1e-4)


def test_the_error_budget_rows(iso_run):
    rows = iso_run[0]["validation"]["error_budget"]
    assert [r["source"] for r in rows] == [*SOURCE_NAMES, "all"]
    for r, s in zip(rows, SOURCES, strict=False):
        assert r["reference"] == s.reference and r["reference"]
        assert r["parameters"] == s.parameters
        assert r["AP_mm"] > 0 and r["RP_mm"] >= 0
    by = {r["source"]: r for r in rows}
    for s in SOURCES:  # a systematic source alone repeats exactly (up to rounding)
        if s.kind == "systematic":
            assert by[s.name]["RP_mm"] < 1e-9
    assert by["all"]["RP_mm"] > 0


def test_the_comparison_holds_like_with_like(iso_run):
    v = iso_run[0]["validation"]
    rows = {r["robot"]: r for r in v["comparison"]}
    ext = next(
        r for n, r in rows.items() if n.startswith("this design") and "source's method" not in n
    )
    sen = next(r for n, r in rows.items() if "source's method" in n)
    assert ext["accuracy_mm"] == pytest.approx(v["iso9283"]["AP_mm"])
    assert sen["accuracy_mm"] == pytest.approx(v["source_method"]["AP_mm"])
    assert sen["repeatability_mm"] == pytest.approx(v["source_method"]["RP_mm"])
    note = v["source_method"]["note"]
    assert f"{v['source_method']['RP_mm']:.3g} mm" in note
    sweep = v["source_method"]["reading_delay"]
    delays = [r["delay_s"] for r in sweep]
    assert (
        delays[0] == 0.0 and delays == sorted(delays) and delays[-1] <= v["settings"]["hold_time_s"]
    )
    assert all(r["AP_mm"] > 0 and r["RP_mm"] > 0 for r in sweep)
    ok = [r for r in sweep if 0.5 <= r["RP_mm"] / 0.070 <= 2.0]
    assert ("RP falls within a factor 2" in note) and (
        ("at none of the delays" in note.split("RP falls")[1].split(",")[0]) == (not ok)
    )
    ratio = v["source_method"]["RP_mm"] / 0.070
    assert ("RP not explained within a factor 2" in note) == (not 0.5 <= ratio <= 2.0)


def test_calibration_recovers_the_planted_errors(iso_run):
    cal = iso_run[0]["validation"]["calibration"]
    noise = cal["measurement_noise_mm"]
    assert cal["AP_after_mm"] < 0.3 * cal["AP_before_mm"]
    # the mean 3-D distance of N(0, s^2) per axis noise is 1.6 s: the residual error is
    # the measurement noise, not the planted errors
    assert cal["AP_after_mm"] < 3.0 * noise
    assert cal["residual_rms_mm"] == pytest.approx(noise, rel=0.5)
    assert math.isfinite(cal["condition_number"]) and cal["condition_number"] > 1
    # the lengths no other parameter can stand in for are found to within a few noise levels
    for name in ("dh[1].a_mm", "dh[2].a_mm"):
        assert cal["identified"][name] == pytest.approx(cal["planted"][name], abs=3 * noise)
    mc = cal["built_arms"]
    assert mc["arms"] == 10_000 and mc["poses"] == 5
    assert 0 < mc["AP_median_mm"] < mc["AP_p95_mm"] <= mc["AP_max_mm"]


def test_all_sources_off_repeat_exactly(off_run):
    v = off_run["validation"]
    assert v["iso9283"]["error_sources"] == []
    assert v["repeatability_mm"] < 1e-9
    assert all(p["RP_mm"] < 1e-9 for p in v["iso9283"]["poses"])
    assert v["iso9283"]["RT_mm"] < 1e-9
    assert v["source_method"]["RP_mm"] < 1e-9
    sweep = v["source_method"]["reading_delay"]
    assert sweep and all(r["RP_mm"] < 1e-9 for r in sweep)  # deterministic at every delay
    assert v["error_budget"] == [] and v["calibration"] is None
    assert v["accuracy_mm"] > 0  # the drives' sag under gravity stays


def test_study_size_counts_the_iso_runs():
    from hsarm.study import load_study

    spec = load_study(SMALL_ISO)
    acc = spec.validation.accuracy
    plain = spec.validation.repetitions * len(spec.validation.moves)
    # the pose tests, the path test's 10 cycles, a random source alone with the budget's
    # cycles, a systematic one with 2; the 'all' row is the pose test itself
    random = sum(s.kind == "random" for s in SOURCES)
    budget = random * acc.budget_cycles + (len(SOURCES) - random) * 2
    iso = 5 * (acc.cycles * len(acc.speeds) + budget) + 10
    assert study_size(spec, 4).simulations == plain + iso


def test_the_run_count_is_what_the_method_simulates(thesis_setup):
    """AccuracyTest.closed_loop_runs (the progress bar's total) counts the runs that go
    through map_fn: every source and a subset (the 'all' row then runs on its own)."""
    import hsarm_core as hc
    from hsarm_core.simulate import SimulationConfig
    from hsarm_core.validate import iso9283_accuracy

    arm = hc.load_arm("thesis")
    cfg = SimulationConfig(payload_kg=1.0, hold_time=0.3, seed=1)
    for sources in (SOURCE_NAMES, ("homing", "quantization")):
        test = AccuracyTest(
            sources=sources, cycles=2, speeds=(1.0,), budget_cycles=3, calibration=None
        )
        calls = []

        def counting(fn, tasks, calls=calls):
            tasks = list(tasks)
            calls.append(len(tasks))
            return map(fn, tasks)

        res = iso9283_accuracy(arm, thesis_setup.hardware, test, config=cfg, map_fn=counting)
        assert sum(calls) == test.closed_loop_runs
        assert [r["source"] for r in res.budget] == [*SOURCE_NAMES, "all"]
        by = {r["source"]: r for r in res.budget}
        for s in SOURCES:
            assert by[s.name]["cycles"] == (2 if s.kind == "systematic" else 3)
        if set(sources) == set(SOURCE_NAMES):
            assert by["all"]["RP_mm"] == pytest.approx(1e3 * res.tests[0].external.repeatability)


def test_unknown_source_names_raise_in_the_study(tmp_path):
    from hsarm.study import load_study
    from hsarm_core.errors import StudyConfigError

    data = yaml.safe_load(SMALL_ISO.read_text())
    data["validation"]["accuracy"]["error_sources"] = ["hysteresis", "nope"]
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(StudyConfigError) as info:
        load_study(bad)
    assert "validation.accuracy.error_sources" in str(info.value) and "'nope'" in str(info.value)


def test_unknown_source_names_raise():
    with pytest.raises(ModelError, match=r"accuracy\.error_sources: expected names of .*'nope'"):
        AccuracyTest(sources=("nope",))


def test_the_report_shows_the_pose_results_the_budget_and_both_measurements(iso_run):
    """reports.sections_accuracy: every number from the output folder's summary.json."""
    from reports.data import load_output
    from reports.doc import Doc
    from reports.sections_accuracy import accuracy_section
    from reports.units import fmt

    summary, out = iso_run
    doc = Doc()
    accuracy_section(doc, load_output(out))
    (sec,) = doc.sections
    tables = [b for b in sec.blocks if b["kind"] == "table"]
    figures = [b for b in sec.blocks if b["kind"] == "figure"]
    # poses, like with like, reading delays, budget, calibration
    assert len(tables) == 5 and len(figures) == 1
    v = summary["validation"]

    def texts(table):
        return [[str(c.text) for c in row] for row in table["rows"]]

    poses = texts(tables[0])
    n_speeds = len(v["iso9283"]["speeds"])
    assert len(poses) == 6 * n_speeds  # P1-P5 and the worst pose, per speed
    p2 = v["iso9283"]["speeds"][0]["poses"][1]
    assert [poses[1][1], poses[1][2], poses[1][3]] == ["P2", fmt(p2["AP_mm"]), fmt(p2["RP_mm"])]
    like = texts(tables[1])
    assert like[1][1] == fmt(v["source_method"]["AP_mm"])
    assert like[0][2] == fmt(v["iso9283"]["RP_mm"])
    budget = texts(tables[3])
    assert [r[0].replace("<wbr>", "") for r in budget] == [*SOURCE_NAMES, "all"]
    for row, rec in zip(budget, v["error_budget"], strict=True):
        assert row[1] == rec["kind"] and row[6] == fmt(rec["AP_mm"]) and row[7] == fmt(rec["RP_mm"])
        if rec["reference"].startswith("estimate"):
            assert row[3] == "estimate"
    doc.render_figures()
    assert figures[0]["uri"].startswith("data:image/png")


def test_the_report_says_when_the_pose_test_did_not_run(tmp_path):
    from reports.doc import Doc
    from reports.sections_accuracy import accuracy_section

    class Out:
        def __init__(self):
            self.summary = {"validation": {"accuracy_method": "end_points", "checks": []}}

    doc = Doc()
    accuracy_section(doc, Out())
    (sec,) = doc.sections
    assert [b["kind"] for b in sec.blocks] == ["note"]
    assert "did not run" in str(sec.blocks[0]["html"])
