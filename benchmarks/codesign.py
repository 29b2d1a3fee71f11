"""Drive-train co-design (issue 13): one candidate, and a sweep through the executors.

    .venv/bin/python benchmarks/codesign.py [--repeats 7] [--sweep 10000] [--workers 2]
    .venv/bin/python benchmarks/codesign.py --sweep 0     # one candidate only

The thesis five-bar at the study's initial (the source's) mechanism, the standard cycle
[adept-cycle] (25/305/25 mm, 12.5 mm corners, 1 kg), the thesis hardware on joints 4-6,
joints 1-3 chosen from the bundled catalogue.

* **One candidate**: :func:`design.codesign.evaluate_candidate` (grid timing of both
  legs by reachability on the precomputed path and dynamics terms, tightened between the
  grid points, the 1 ms thermal trace, the sustained dwell, every check) against its peer
  in the same process, the project's path for the same candidate:
  :func:`design.codesign.verify_design` = ``hsarm_core.motion.standard_cycle`` (IK, path,
  dynamics and timing from scratch) + ``sustained_cycle`` + the same checks. Medians of
  ``--repeats`` runs over a few part sets, warm-up excluded. Target: under 20 ms.
* **Sweep**: the first ``--sweep`` combinations of the catalogue's per-joint options (in
  :func:`design.codesign.joint_options` order, joint 3 fastest) evaluated through
  ``hsarm.executor.ProcessExecutor(workers)`` and ``DaskExecutor(workers)`` (a local
  cluster), chunks of 100 candidates per task; wall time of each and whether the two
  give identical results (every cycle time, sustained time and check verdict equal).
  Target: 10,000 candidates under 10 minutes on 2 cores.

The machine is shared: the numbers are medians in one process; no claim rests on an
absolute time without its peer.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import itertools  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

# Run as a script, this file's folder would shadow the ``design`` package: drop it.
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

from design import design_to_arm  # noqa: E402
from design.codesign import (  # noqa: E402
    CandidateContext,
    CodesignSettings,
    JointOption,
    chunked_map,
    evaluate_candidate,
    evaluate_chunk,
    joint_options,
    verify_design,
)
from hsarm.executor import DaskExecutor, ProcessExecutor  # noqa: E402
from hsarm.resolve import prepare_study  # noqa: E402
from hsarm_core.hardware import load_catalog  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TARGET_CANDIDATE = 0.020  # s
TARGET_SWEEP = 600.0  # s for 10,000 candidates on 2 cores
AMP = "kollmorgen_servostar_sr03000"
PART_SETS = [
    [JointOption("kollmorgen_goldline_b_102_a_21", "hd_csg_25_100", AMP, 100.0)] * 3,
    [JointOption("kollmorgen_goldline_b_102_a_21", "hd_csg_25_120", AMP, 120.0)] * 3,
    [JointOption("beckhoff_am8131_0fh0", "hd_csg_25_80", AMP, 80.0)] * 3,
]


def _context() -> CandidateContext:
    setup = prepare_study(ROOT / "studies" / "thesis.yaml")
    problem = setup.problems["five_bar"]
    params = problem.parameters([v.start for v in problem.variables])
    arm = design_to_arm(setup.base_arm, problem.mechanism, params)
    return CandidateContext.build(
        arm, None, load_catalog(), CodesignSettings(), setup.hardware, parameters=params
    )


def _median(fn, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def one_candidate(ctx: CandidateContext, repeats: int) -> None:
    print("one candidate (median of", repeats, "runs per part set):")
    fast, peer = [], []
    for opts in PART_SETS:
        a = _median(lambda o=opts: evaluate_candidate(ctx, o), repeats)
        b = _median(lambda o=opts: verify_design(ctx, o), max(1, repeats // 2))
        d, v = evaluate_candidate(ctx, opts), verify_design(ctx, opts)
        fast.append(a)
        peer.append(b)
        print(
            f"  {opts[0].motor} {opts[0].harmonic_drive}: evaluate_candidate {1e3 * a:7.1f} ms "
            f"(cycle {d.cycle_time_s:.4f} s, sustained {d.sustained_cycle_time_s:.4f} s) | "
            f"peer standard_cycle+sustained_cycle+checks {1e3 * b:7.1f} ms (cycle "
            f"{v.cycle_time_s:.4f} s, sustained {v.sustained_cycle_time_s:.4f} s)"
        )
    a, b = statistics.median(fast), statistics.median(peer)
    verdict = "met" if a < TARGET_CANDIDATE else "missed"
    print(
        f"  median {1e3 * a:.1f} ms vs peer {1e3 * b:.1f} ms: {b / a:.1f}x faster; "
        f"target < {1e3 * TARGET_CANDIDATE:.0f} ms: {verdict}"
    )


def _fingerprint(designs) -> list[tuple]:
    return [
        (d.cycle_time_s, d.sustained_cycle_time_s, tuple(c["passed"] for c in d.checks))
        for d in designs
    ]


def sweep(ctx: CandidateContext, n: int, workers: int) -> None:
    opts = joint_options(ctx.catalog, ctx.settings)
    combos = list(itertools.islice(itertools.product(opts, repeat=3), n))
    print(f"sweep of {len(combos)} candidates ({len(opts)} options per joint), {workers} workers:")
    results = {}
    for name, make in (
        ("processes", lambda: ProcessExecutor(workers)),
        ("dask-local", lambda: DaskExecutor(workers=workers)),
    ):
        with make() as ex:
            ex.map(evaluate_chunk, [ctx], [combos[:2]])  # start the workers
            t = time.perf_counter()
            out = chunked_map(ex.map, evaluate_chunk, ctx, combos, 100)
            dt = time.perf_counter() - t
        results[name] = _fingerprint(out)
        passed = sum(d.passed for d in out)
        scaled = dt * 10000 / max(len(combos), 1)
        verdict = "met" if scaled < TARGET_SWEEP else "missed"
        print(
            f"  {name:10s}: {dt:7.1f} s ({1e3 * dt / len(combos):.1f} ms per candidate; "
            f"{scaled:.0f} s per 10,000, target < {TARGET_SWEEP:.0f} s: {verdict}); "
            f"{passed} pass every check"
        )
    same = results["processes"] == results["dask-local"]
    print(f"  processes and Dask identical: {same}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--sweep", type=int, default=10000)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    ctx = _context()
    one_candidate(ctx, args.repeats)
    if args.sweep > 0:
        sweep(ctx, args.sweep, args.workers)


if __name__ == "__main__":
    main()
