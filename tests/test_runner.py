"""A study end to end: selection, the output folder, resume after kill -9, executors."""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from hsarm.cli import main
from hsarm.runner import run_study

DATA = Path(__file__).parent / "data" / "studies"
SMALL = DATA / "small.yaml"


@pytest.fixture(scope="module")
def small_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "small"
    run_study(SMALL, out_dir=out, quiet=True, report=False)
    return out


def _summary(out: Path) -> dict:
    return json.loads((out / "summary.json").read_text())


def test_thesis_study_selects_the_five_bar(small_run):
    s = _summary(small_run)
    assert s["selected"] == "five_bar"
    assert s["selection"]["ranking"] == ["five_bar", "six_bar", "two_link"]
    two = s["mechanisms"]["two_link"]
    assert not two["success"] and "decoupling infeasible" in two["reason"]
    five, six = s["mechanisms"]["five_bar"], s["mechanisms"]["six_bar"]
    assert five["success"] and six["success"]
    assert five["objectives"]["decoupling_max"] < 1e-8
    assert six["objectives"]["moving_mass"] > five["objectives"]["moving_mass"]
    # power does not discriminate (docs/source.md §3): equal at equal geometry
    assert five["objectives"]["mean_power"] == pytest.approx(
        two["objectives"]["mean_power"], rel=1e-12
    )
    # the NLP optimum is certified by the SOCP core's global optimum (same objective)
    socp = five["socp"]
    assert socp["applicable"] and socp["success"]
    assert abs(socp["nlp_minus_socp_objective"]) < 1e-6
    assert s["mechanisms"]["two_link"]["socp"]["status"] == "infeasible"
    finding = s["findings"]["balanced_two_link"]
    assert finding["counterweight_mass_kg"] > 0 and "counterweight" in finding["summary"]


def test_output_folder_contract(small_run):
    s = _summary(small_run)
    for key in ("study", "selected", "mechanisms", "validation", "hardware", "tables", "versions"):
        assert key in s
    assert len(s["study"]["sha256"]) == 64
    for name in ("success", "objectives", "parameters", "reason"):
        assert name in s["mechanisms"]["five_bar"]
    v = s["validation"]
    assert {"passed", "checks", "accuracy_mm", "repeatability_mm"} <= set(v)
    assert {"name", "value", "limit", "margin", "passed"} <= set(v["checks"][0])
    for table in s["tables"]:
        assert (small_run / "tables" / table).exists(), table
    assert not list(small_run.glob("*-wal")) and not list(small_run.glob("*-shm"))
    assert (small_run / "arm.urdf").read_text().startswith("<?xml")
    assert "<mujoco" in (small_run / "arm.mjcf").read_text()
    cases = pd.read_sql(
        "select kind, status, success, wall_time_s from cases",
        sqlite3.connect(small_run / "cases.sqlite"),
    )
    assert (cases["kind"].str.startswith("design:start")).sum() == 3 * 4  # 3 mechanisms x 4 starts
    assert "validate:run" in set(cases["kind"])
    trace = pd.read_csv(small_run / "tables" / s["validation"]["traces"]["shoulder"])
    assert {"t_s", "q1_des_rad", "q1_rad", "tau_m1_Nm"} <= set(trace.columns)
    ws = pd.read_csv(small_run / "tables" / "workspace_five_bar.csv")
    assert set(ws["stage"]) == {"initial", "optimised"}
    # the source's built arm is decoupled to about 5 % (docs/source.md §5.7) before optimisation
    assert ws.loc[ws.stage == "initial", "decoupling"].max() == pytest.approx(0.054, abs=2e-3)


def _named(data, key):
    """Keys of every mapping under ``key`` anywhere in a summary."""
    if isinstance(data, dict):
        out = set(data[key]) if isinstance(data.get(key), dict) else set()
        return out.union(*(_named(v, key) for v in data.values()))
    if isinstance(data, list):
        return set().union(*(_named(v, key) for v in data))
    return set()


def test_summary_metadata_declares_every_parameter_and_objective(small_run):
    """metadata: each parameter's quantity and unit from the link spec, each objective's
    sense, unit, label and equation from the registry, for every name the summary uses."""
    from design.mechanisms import get_mechanism
    from design.objectives import OBJECTIVES

    s = _summary(small_run)
    meta = s["metadata"]
    params = _named(s, "parameters")
    assert {"m5", "g5", "I5", "l5", "mc3", "rc3"} <= params  # rc3, mc3: the balanced two-link
    assert params <= set(meta["parameters"])
    assert _named(s, "objectives") <= set(meta["objectives"])
    assert meta["parameters"]["m5"] == {"quantity": "mass", "unit": "kg"}
    assert meta["parameters"]["I5"] == {"quantity": "inertia", "unit": "kg m^2"}
    assert meta["parameters"]["g5"] == {"quantity": "offset", "unit": "m"}
    assert meta["parameters"]["l5"] == {"quantity": "length", "unit": "m"}
    assert meta["parameters"]["rc3"] == {"quantity": "offset", "unit": "m"}
    for name in meta["parameters"]:
        mech = next(
            get_mechanism(m) for m in s["mechanisms"] if name in get_mechanism(m).parameter_infos
        )
        assert meta["parameters"][name] == mech.parameter_info(name).to_dict()
    for name, entry in meta["objectives"].items():
        assert set(entry) == {"sense", "unit", "label", "equation", "view"}
        assert entry == OBJECTIVES[name].metadata()
    assert meta["objectives"]["isotropy_mean"]["sense"] == "max"
    assert meta["objectives"]["mean_power"]["unit"] == "W/N^2"
    assert meta["objectives"]["decoupling_max"]["equation"].startswith("(2.2.4)")


def test_summary_whole_arm_and_stiffness_contract(small_run):
    """mechanisms.<name>.whole_arm (one entry per payload, the first at the minimum) and
    .stiffness, equal to an independent computation on the exported arm's model."""
    import numpy as np

    import hsarm_core as hc
    from design.handoff import design_to_arm
    from hsarm.resolve import prepare_study

    s = _summary(small_run)
    setup = prepare_study(SMALL)
    five = s["mechanisms"]["five_bar"]
    wa, st = five["whole_arm"], five["stiffness"]
    assert set(wa) == {"payload_kg", "decoupling_max", "invariance", "isotropy_min"}
    pay = list(setup.spec.whole_arm.payload_range_kg)
    assert wa["payload_kg"][0] == pay[0] and wa["payload_kg"][-1] == pay[1]
    assert all(len(v) == len(wa["payload_kg"]) for v in wa.values())
    # the drive links alone are decoupled, the whole arm is not (and worse with payload)
    assert five["objectives"]["decoupling_max"] < 1e-8
    assert 0.05 < wa["decoupling_max"][0] < wa["decoupling_max"][-1]
    # independent: the designed arm's mass matrix over the workspace at the largest payload
    problem = setup.problems["five_bar"]
    arm = design_to_arm(setup.arm, problem.mechanism, five["parameters"]).with_payload(pay[1])
    ws = problem.workspace
    q = np.c_[
        ws.theta1, ws.theta2, problem.mechanism.dh_from_elbow(ws.elbow), np.zeros((ws.n_points, 3))
    ]
    M = hc.mass_matrix(arm, q, coordinates="actuator", include_drive_inertia=True)
    ratio = np.abs(M[:, 1, 2]) / np.sqrt(M[:, 1, 1] * M[:, 2, 2])
    assert wa["decoupling_max"][-1] == pytest.approx(ratio.max(), rel=1e-10)
    assert set(st) == {
        "tip_deflection_mm", "first_natural_frequency_hz", "payload_kg",
        "first_mode_energy_share", "first_mode_q_deg",
    }  # fmt: skip
    assert sum(st["first_mode_energy_share"]) == pytest.approx(1.0)
    assert st["tip_deflection_mm"] > 0 and st["first_natural_frequency_hz"] > 1.0
    meta = s["metadata"]
    assert meta["whole_arm"]["decoupling_max"]["unit"] == "-"
    assert meta["stiffness"]["first_natural_frequency_hz"]["unit"] == "Hz"


def test_second_run_into_the_same_folder_refuses(small_run, capsys):
    before = (small_run / "summary.json").read_bytes()
    assert main(["run", str(SMALL), "--out", str(small_run), "--quiet"]) == 2
    assert "already holds a finished run" in capsys.readouterr().err
    assert (small_run / "summary.json").read_bytes() == before


def test_resume_with_a_changed_study_refuses(small_run, tmp_path, capsys):
    changed = tmp_path / "small.yaml"
    changed.write_text(SMALL.read_text().replace("seed: 20261213", "seed: 7"))
    assert main(["run", str(changed), "--out", str(small_run), "--resume", "--quiet"]) == 2
    assert "study file changed" in capsys.readouterr().err


def test_resume_of_a_finished_run_reuses_everything(small_run, tmp_path):
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(small_run, copy)
    before = (copy / "summary.json").read_bytes()
    run_study(SMALL, out_dir=copy, resume=True, quiet=True, report=False)
    assert (copy / "summary.json").read_bytes() == before
    info = json.loads((copy / "run.json").read_text())
    assert info["cases_run"] == 0 and info["cases_reused"] > 0


def test_export_command_writes_the_same_models(small_run, tmp_path):
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(small_run, copy)
    urdf = (copy / "arm.urdf").read_text()
    (copy / "arm.urdf").unlink()
    assert main(["export", str(copy), "--urdf", "--quiet"]) == 0
    assert (copy / "arm.urdf").read_text() == urdf


def _long_study(tmp_path: Path) -> Path:
    text = SMALL.read_text().replace("solver: {n_starts: 4}", "solver: {n_starts: 40}")
    text = text.replace("  repetitions: 3", "  repetitions: 40")
    path = tmp_path / "long.yaml"
    path.write_text(text.replace("name: small", "name: long"))
    return path


@pytest.fixture(scope="module")
def long_reference(tmp_path_factory) -> tuple[Path, Path, int]:
    """A longer study (40 starts, 40 repetitions) and its uninterrupted run."""
    tmp = tmp_path_factory.mktemp("long")
    study = _long_study(tmp)
    reference = tmp / "reference"
    run_study(study, out_dir=reference, quiet=True, report=False)
    return study, reference, _cases(reference / "cases.sqlite")


def _cases(db: Path) -> int:
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1) as con:
            return int(con.execute("select count(*) from cases").fetchone()[0])
    except sqlite3.Error:
        return 0


def _start_run(study: Path, out: Path, until_cases: int) -> subprocess.Popen:
    """Start ``hsarm run`` in a subprocess; return once it has recorded ``until_cases``."""
    cmd = [sys.executable, "-m", "hsarm.cli", "run", str(study), "--out", str(out)]
    proc = subprocess.Popen(
        [*cmd, "--no-report", "--quiet"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while _cases(out / "cases.sqlite") < until_cases and proc.poll() is None:
        assert time.monotonic() < deadline, "the run recorded too few cases in 120 s"
        time.sleep(0.02)
    assert proc.poll() is None, "the run finished before it could be stopped"
    return proc


def test_kill_9_then_resume_gives_the_same_summary(tmp_path, long_reference):
    study, reference, total = long_reference
    out = tmp_path / "killed"
    proc = _start_run(study, out, total // 3)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    recorded = _cases(out / "cases.sqlite")
    assert 0 < recorded < total
    assert not (out / "summary.json").exists()

    assert main(["run", str(study), "--out", str(out), "--resume", "--no-report", "--quiet"]) == 0
    assert (out / "summary.json").read_bytes() == (reference / "summary.json").read_bytes()
    info = json.loads((out / "run.json").read_text())
    # every task recorded before the kill was reused; only the missing ones ran
    assert info["cases_run"] == total - recorded
    assert _cases(out / "cases.sqlite") == total


def test_process_and_dask_executors_match_local(small_run, tmp_path):
    pytest.importorskip("dask.distributed")
    for spec in ("processes:2", "dask-local:2"):
        out = tmp_path / spec.replace(":", "_")
        run_study(SMALL, out_dir=out, executor=spec, quiet=True, report=False)
        assert (out / "summary.json").read_bytes() == (small_run / "summary.json").read_bytes(), (
            spec
        )
        assert json.loads((out / "run.json").read_text())["executor"] == spec


def test_hardware_alternatives_and_the_report_of_a_real_run(tmp_path):
    """The run's report is built from the folder: sections, the selection, the alternatives."""
    from pypdf import PdfReader

    text = SMALL.read_text()
    hw = text[text.index("hardware:\n") : text.index("validation:")]
    alt = hw.replace("\n  ", "\n    ").replace(
        "hardware:\n", "hardware_alternatives:\n  csg_gears:\n"
    )
    alt = alt.replace("hd_csf_25_100", "hd_csg_25_100").replace("hd_size_8_100", "hd_csg_14_100")
    study = tmp_path / "alt.yaml"
    study.write_text(text.replace("validation:", alt + "validation:", 1))
    out = tmp_path / "run"
    s = run_study(study, out_dir=out, quiet=True, report=True)
    v = s["hardware_alternatives"]["csg_gears"]["validation"]
    assert {"passed", "checks", "accuracy_mm"} <= set(v)
    assert (
        s["hardware_alternatives"]["csg_gears"]["hardware"][0]["harmonic_drive"] == "hd_csg_25_100"
    )
    assert (out / "tables" / "checks_csg_gears.csv").exists()
    pdf = "\n".join(p.extract_text() for p in PdfReader(out / "report.pdf").pages)
    for heading in (
        "Comparison of the mechanisms",
        "Decoupling maps",
        "Validation",
        "Hardware alternatives",
    ):
        assert heading in pdf
    assert "five_bar" in pdf and "csg_gears" in pdf
    html = (out / "report.html").read_text()
    assert "<img" in html and 'src="data:image/png;base64,' in html
    # nothing is printed past the right margin of an A4 page (no table overflows)
    import numpy as np
    import pypdfium2 as pdfium

    pdf = pdfium.PdfDocument(out / "report.pdf")
    for i in range(len(pdf)):
        page = np.asarray(pdf[i].render(scale=1.0).to_pil().convert("L"))
        inked = np.flatnonzero((page < 200).any(axis=0))
        assert inked.max() < page.shape[1] - 15, f"page {i + 1} prints into the right margin"


def test_ctrl_c_exits_130_keeps_the_records_and_resumes(tmp_path, long_reference):
    study, reference, _ = long_reference
    out = tmp_path / "interrupted"
    proc = _start_run(study, out, 20)
    # Press Ctrl-C until it is heard: while CasADi's JIT runs the C compiler through
    # system(), SIGINT is ignored (a user presses again).
    deadline = time.monotonic() + 30
    while proc.poll() is None and time.monotonic() < deadline:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=0.3)
        except subprocess.TimeoutExpired:
            pass
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert "interrupted" in err and "Traceback" not in err
    recorded = _cases(out / "cases.sqlite")
    assert recorded >= 20
    assert main(["run", str(study), "--out", str(out), "--resume", "--no-report", "--quiet"]) == 0
    assert json.loads((out / "run.json").read_text())["cases_reused"] > 0
    # nothing interrupted was recorded as a result: the same summary as uninterrupted
    assert (out / "summary.json").read_bytes() == (reference / "summary.json").read_bytes()


def test_run_json_prints_the_summary(tmp_path, capsys):
    out = tmp_path / "json"
    assert main(["run", str(SMALL), "--out", str(out), "--json", "--no-report"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["selected"] == "five_bar"
    assert printed["output_dir"] == str(out)
    assert {k: v for k, v in printed.items() if k != "output_dir"} == _summary(out)


def test_resume_refuses_a_run_recorded_by_another_version(small_run, tmp_path, capsys):
    import shutil

    copy = tmp_path / "copy"
    shutil.copytree(small_run, copy)
    con = sqlite3.connect(copy / "cases.sqlite")
    with con:
        con.execute("update meta set value = ? where key = 'hsarm'", (json.dumps("0.0.1"),))
    con.close()
    assert main(["run", str(SMALL), "--out", str(copy), "--resume", "--quiet"]) == 2
    assert "recorded by hsarm 0.0.1" in capsys.readouterr().err


def test_unwritable_or_non_folder_output_is_bad_input(tmp_path, capsys):
    afile = tmp_path / "afile"
    afile.write_text("x")
    assert main(["run", str(SMALL), "--out", str(afile), "--quiet"]) == 2
    assert "is not a folder" in capsys.readouterr().err
    # a folder that cannot be created (its parent is a file), whatever the permissions
    assert main(["run", str(SMALL), "--out", str(afile / "run"), "--quiet"]) == 2
    assert "cannot write the output folder" in capsys.readouterr().err
    assert afile.read_text() == "x"
    # a bad executor is bad input too, and nothing is written
    assert (
        main(["run", str(SMALL), "--out", str(tmp_path / "ex"), "--executor", "gpu", "--quiet"])
        == 2
    )
    assert "unknown executor 'gpu'" in capsys.readouterr().err
    assert not (tmp_path / "ex").exists()
