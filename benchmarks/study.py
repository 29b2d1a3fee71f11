"""A study run and its report, side by side in one run, with the time of each phase.

Each repetition runs, in subprocesses (cold start: imports and JIT compilation included),
``hsarm run STUDY --no-report`` into a fresh folder and then ``hsarm report`` of that
folder. It prints the median of each phase of the run (from ``run.json``), the median wall
time of the run and of the report, the report's time as a ratio to the run's against the
target of issue 9 (report <= 0.75 x run), the same ratio of their CPU times, and the total
against the run's 60 s target.

    python benchmarks/study.py [--repeats 3] [--executor local] [--study studies/thesis.yaml]
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUN_TARGET_S = 60.0
REPORT_TO_RUN_TARGET = 0.75


def _timed(cmd: list[str], cpu: list[float]) -> float:
    """Wall time of ``cmd`` [s]; its CPU time (user + system, its children included) is
    appended to ``cpu`` (on a machine shared with other work the CPU times compare better
    than the wall times)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--executor", default="local")
    ap.add_argument("--study", default=str(ROOT / "studies" / "thesis.yaml"))
    args = ap.parse_args()
    hsarm = [sys.executable, "-m", "hsarm.cli"]
    runs, reports, phases = [], [], []
    run_cpu: list[float] = []
    report_cpu: list[float] = []
    for i in range(args.repeats):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "run"
            run = [*hsarm, "run", args.study, "--out", str(out), "--quiet", "--no-report"]
            runs.append(_timed([*run, "--executor", args.executor], run_cpu))
            phases.append(json.loads((out / "run.json").read_text())["phases_s"])
            reports.append(_timed([*hsarm, "report", str(out)], report_cpu))
            print(
                f"repetition {i + 1}: run --no-report {runs[-1]:.2f} s, report {reports[-1]:.2f} s",
                flush=True,
            )
    name = Path(args.study).name
    print(f"\nhsarm run {name} --no-report (executor {args.executor}), median of {args.repeats}:")
    for phase in phases[0]:
        print(f"  {phase:<10} {statistics.median(p[phase] for p in phases):8.3f} s")
    run, report = statistics.median(runs), statistics.median(reports)
    print(f"  {'total':<10} {run:8.3f} s wall (process start, imports and JIT included)")
    sys.path.insert(0, str(ROOT))
    from reports.render import workers

    print(
        f"hsarm report of that folder, median of {args.repeats}: {report:8.3f} s wall "
        f"({workers()} process(es): reports.render.workers(); HSARM_REPORT_WORKERS overrides)"
    )
    ratio = report / run
    verdict = "meets it" if ratio <= REPORT_TO_RUN_TARGET else "misses it"
    print(f"report / run = {ratio:.3f} against the target {REPORT_TO_RUN_TARGET:.2f} ({verdict})")
    cpu_ratio = statistics.median(report_cpu) / statistics.median(run_cpu)
    print(
        f"CPU time (user + system), medians: run {statistics.median(run_cpu):.2f} s, report "
        f"{statistics.median(report_cpu):.2f} s, ratio {cpu_ratio:.3f}"
    )
    total = run + report
    print(
        f"run + report = {total:.2f} s: {total / RUN_TARGET_S:.3f} of the {RUN_TARGET_S:.0f} s target"
    )


if __name__ == "__main__":
    main()
