"""Drive-train co-design (issue 13): one candidate, and a sweep through the executors.

    .venv/bin/python benchmarks/codesign.py [--repeats 7] [--sweep 10000] [--workers 2]
        [--executor both|processes|dask] [--chunk C] [--seed 13] [--serial 50] [--rounds 1]
    .venv/bin/python benchmarks/codesign.py --sweep 0     # one candidate only
    .venv/bin/python benchmarks/codesign.py --repeats 0 --sweep 300   # the sweep only

The thesis five-bar at the study's initial (the source's) mechanism, the standard cycle
[adept-cycle] (25/305/25 mm, 12.5 mm corners, 1 kg), the thesis hardware on joints 4-6,
joints 1-3 chosen from the bundled catalogue; each leg's joint motion smoothed over the
candidate's two lowest drive modes (``--smoothing drive_mode``, the default, as
``studies/codesign_cycle.yaml`` runs) or the bang-bang plan as it is (``none``).

* **One candidate**: :func:`design.codesign.evaluate_candidate` (grid timing of both
  legs by reachability on the precomputed path and dynamics terms, tightened between the
  grid points, the 1 ms thermal trace, the sustained dwell, every check) against its peer
  in the same process, the project's path for the same candidate:
  :func:`design.codesign.verify_design` = ``hsarm_core.motion.standard_cycle`` (IK, path,
  dynamics and timing from scratch) + ``sustained_cycle`` + the same checks. Medians of
  ``--repeats`` runs over a few part sets, warm-up excluded. Target: under 20 ms.
* **Sweep**: ``--sweep`` candidates, a seeded uniform sample (``--seed``) of the
  catalogue's per-joint options (:func:`design.codesign.joint_options`; joints 1-3 each
  from every compatible motor x drive x amplifier, so passing, failing and unreachable
  candidates mix as in a real search), evaluated by
  :func:`design.codesign.chunked_map` of :func:`design.codesign.evaluate_chunk` through
  ``hsarm.executor.ProcessExecutor(workers)`` and ``hsarm.executor.DaskExecutor(workers=
  workers)`` (a local cluster of single-threaded worker processes), side by side in this
  process (``--rounds`` times each, alternating, medians), ``--chunk`` candidates per task (default: about 8 tasks per worker, at most
  100). Each executor is started and every worker warmed (one-candidate tasks, twice as
  many as workers) before its clock starts; the start-up is printed apart. Printed per
  executor: wall time, candidates/s, the time scaled to 10,000 candidates against the
  target; then the ratio Dask / processes and whether the two gave bit-identical results
  (the SHA-256 of each design's full summary: every float by its repr, the checks, the
  parts, in candidate order), and whether every ``len/--serial``-th candidate evaluated
  in this process gives the same. Target: 10,000 candidates under 10 minutes on 2 cores.

The machine is shared: the numbers are medians or side-by-side runs in one process; no
claim rests on an absolute time without its peer.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import hashlib  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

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


def _context(smoothing: str) -> CandidateContext:
    setup = prepare_study(ROOT / "studies" / "thesis.yaml")
    problem = setup.problems["five_bar"]
    params = problem.parameters([v.start for v in problem.variables])
    arm = design_to_arm(setup.base_arm, problem.mechanism, params)
    settings = CodesignSettings(smoothing=0.0 if smoothing == "none" else smoothing)
    return CandidateContext.build(
        arm, None, load_catalog(), settings, setup.hardware, parameters=params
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


def _fingerprint(designs) -> list[bytes]:
    """Per design the SHA-256 of its full summary (floats by repr: bit-exact)."""
    return [
        hashlib.sha256(json.dumps(d.summary(), sort_keys=True).encode()).digest() for d in designs
    ]


def _sample(ctx: CandidateContext, n: int, seed: int) -> list[tuple[JointOption, ...]]:
    opts = joint_options(ctx.catalog, ctx.settings)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(opts), size=(n, len(ctx.settings.joints)))
    return [tuple(opts[i] for i in row) for row in idx]


def _run(ctx, combos, workers, name, chunk):
    """One executor's sweep: (wall [s], start-up [s], fingerprints, passes)."""
    make = ProcessExecutor if name == "processes" else (lambda w: DaskExecutor(workers=w))
    t0 = time.perf_counter()
    with make(workers) as ex:
        warm = [[combos[k % len(combos)]] for k in range(2 * workers)]
        ex.map(evaluate_chunk, [ctx] * len(warm), warm)
        start = time.perf_counter() - t0
        t = time.perf_counter()
        out = chunked_map(ex.map, evaluate_chunk, ctx, combos, chunk)
        dt = time.perf_counter() - t
    return dt, start, _fingerprint(out), sum(d.passed for d in out)


def sweep(
    ctx: CandidateContext,
    n: int,
    workers: int,
    executors: list[str],
    chunk: int | None,
    seed: int,
    serial: int,
    rounds: int,
) -> None:
    combos = _sample(ctx, n, seed)
    n_opts = len(joint_options(ctx.catalog, ctx.settings))
    chunk = chunk or max(1, min(100, math.ceil(n / (8 * workers))))
    print(
        f"sweep of {n} candidates (seeded sample, seed {seed}; {n_opts} options per joint), "
        f"{workers} workers, {chunk} candidates per task ({math.ceil(n / chunk)} tasks), "
        f"{rounds} round(s), the executors alternating:"
    )
    walls: dict[str, list[float]] = {name: [] for name in executors}
    starts: dict[str, list[float]] = {name: [] for name in executors}
    prints: dict[str, list[list[bytes]]] = {name: [] for name in executors}
    passes: dict[str, int] = {}
    for r in range(rounds):
        for name in executors if r % 2 == 0 else executors[::-1]:
            dt, start, fp, passed = _run(ctx, combos, workers, name, chunk)
            walls[name].append(dt)
            starts[name].append(start)
            prints[name].append(fp)
            passes[name] = passed
    med = {name: statistics.median(w) for name, w in walls.items()}
    for name in executors:
        dt = med[name]
        scaled = dt * 10000 / n
        verdict = "met" if scaled < TARGET_SWEEP else "missed"
        runs = ", ".join(f"{w:.1f}" for w in walls[name])
        print(
            f"  {name:9s}: median {dt:7.1f} s ({runs}), {n / dt:6.1f} candidates/s "
            f"({1e3 * dt / n:.1f} ms each; {scaled:.0f} s per 10,000, target < "
            f"{TARGET_SWEEP:.0f} s: {verdict}); start-up and warm-up "
            f"{statistics.median(starts[name]):.1f} s apart; {passes[name]} pass every check"
        )
    for name in executors:
        same = all(fp == prints[name][0] for fp in prints[name])
        print(f"  {name} the same in every round: {same}")
    if len(executors) == 2:
        a, b = (prints[name][0] for name in executors)
        same = a == b
        first = next((k for k, (x, y) in enumerate(zip(a, b)) if x != y), None)
        print(f"  Dask / processes wall time (medians): {med['dask'] / med['processes']:.2f}")
        print(
            f"  processes and Dask bit-identical: {same}"
            + ("" if same else f" (first difference at candidate {first})")
        )
    if serial > 0:
        step = max(1, n // serial)
        picks = list(range(0, n, step))
        local = _fingerprint(evaluate_candidate(ctx, combos[k]) for k in picks)
        for name in executors:
            same = local == [prints[name][0][k] for k in picks]
            print(f"  {name} equal to this process on every {step}th candidate "
                  f"({len(picks)}): {same}")  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--sweep", type=int, default=10000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--executor", choices=["both", "processes", "dask"], default="both")
    ap.add_argument("--chunk", type=int, default=None, help="candidates per task")
    ap.add_argument("--seed", type=int, default=13, help="of the sample of candidates")
    ap.add_argument("--serial", type=int, default=50, help="candidates also run in process")
    ap.add_argument("--rounds", type=int, default=1, help="sweeps per executor (medians)")
    ap.add_argument(
        "--smoothing",
        choices=["drive_mode", "none"],
        default="drive_mode",
        help="each leg's joint motion through the moving averages of its two lowest drive "
        "modes (as studies/codesign_cycle.yaml runs), or the bang-bang plan as it is",
    )
    args = ap.parse_args()
    if min(args.sweep, args.repeats, args.serial) < 0 or min(args.workers, args.rounds) < 1:
        ap.error("--sweep, --repeats, --serial must be >= 0; --workers, --rounds >= 1")
    if args.chunk is not None and args.chunk < 1:
        ap.error("--chunk must be >= 1")
    ctx = _context(args.smoothing)
    print(f"smoothing: {args.smoothing}")
    if args.repeats > 0:
        one_candidate(ctx, args.repeats)
    if args.sweep > 0:
        executors = ["processes", "dask"] if args.executor == "both" else [args.executor]
        sweep(
            ctx, args.sweep, args.workers, executors, args.chunk, args.seed, args.serial,
            args.rounds,
        )  # fmt: skip


if __name__ == "__main__":
    main()
