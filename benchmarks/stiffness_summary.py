"""Benchmark: the summary's stiffness block, batched over the workspace vs the per-point loop.

Run: ``python benchmarks/stiffness_summary.py [--repeats 5] [--study studies/thesis.yaml]``.
Not a test (no timing assertions).

For each mechanism of the study, at its initial design, on the study's workspace (169
points for the thesis study) with the 1 kg payload and the harmonic drives' three-slope
curves: the worst static tip deflection and the worst first natural frequency
(``hsarm.arm_measures.stiffness_block``), computed two ways in the same process:

* **per point** (the code before batching): ``static_deflection`` and
  ``natural_frequencies`` called once per configuration (gravity torques, Jacobian, mass
  matrix and a ``scipy.linalg.eigh`` per point);
* **batched**: ``static_deflections`` and ``first_natural_frequency`` (one gravity,
  Jacobian and mass-matrix call on the (N, n) array, ``numpy.linalg.eigvalsh`` over the
  batch).

Printed: the median time of each, their ratio, and the largest relative difference of
the two results (same numbers to 1e-12 expected).
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import time

_HERE = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]

from design.handoff import design_to_arm  # noqa: E402
from hsarm.arm_measures import member_links, workspace_q  # noqa: E402
from hsarm.resolve import prepare_study  # noqa: E402
from hsarm_core import stiffness as stf  # noqa: E402


def per_point(arm, qs, springs, links, payload, com) -> tuple[float, float]:
    sag = max(
        stf.static_deflection(
            arm, q, springs, links=links, payload=payload, payload_com=com
        ).magnitude
        for q in qs
    )
    f = min(
        stf.natural_frequencies(
            arm, q, springs, links=links, payload=payload, payload_com=com
        ).first
        for q in qs
    )
    return float(sag), float(f)


def batched(arm, qs, springs, links, payload, com) -> tuple[float, float]:
    sd = stf.static_deflections(arm, qs, springs, links=links, payload=payload, payload_com=com)
    f = stf.first_natural_frequency(arm, qs, springs, links=links, payload=payload, payload_com=com)
    return float(sd.magnitudes.max()), float(f.frequency)


def timed(fn, args, repeats: int) -> tuple[float, tuple[float, float]]:
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn(*args)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--study", default=str(_HERE.parent / "studies" / "thesis.yaml"))
    args = ap.parse_args()
    setup = prepare_study(args.study)
    w = setup.spec.whole_arm
    payload, com = float(w.payload_range_kg[1]), w.payload_com_in_tool_m
    springs = [h.drive.deflection for h in setup.hardware]
    print(f"{pathlib.Path(args.study).name}: stiffness block per mechanism, median of "
          f"{args.repeats} (payload {payload:g} kg)")  # fmt: skip
    head = f"{'mechanism':>10} {'points':>6} {'per point':>10} {'batched':>9} {'ratio':>7} {'max rel diff':>13}"
    print(head)
    print("-" * len(head))
    total_loop = total_batch = 0.0
    for name, pb in setup.problems.items():
        params = {k: float(v) for k, v in pb.parameters([v.start for v in pb.variables]).items()}
        arm = design_to_arm(setup.arm, pb.mechanism, pb.mechanism_parameters(params))
        links, _ = member_links(pb, params)
        qs = workspace_q(setup, pb)
        a = (arm, qs, springs, links, payload, com)
        t_loop, r_loop = timed(per_point, a, args.repeats)
        t_batch, r_batch = timed(batched, a, args.repeats)
        diff = max(abs(x - y) / abs(x) for x, y in zip(r_loop, r_batch, strict=True))
        total_loop += t_loop
        total_batch += t_batch
        print(f"{name:>10} {len(qs):>6} {t_loop * 1e3:>8.1f}ms {t_batch * 1e3:>7.1f}ms "
              f"{t_loop / t_batch:>6.1f}x {diff:>13.1e}")  # fmt: skip
    print(f"{'all':>10} {'':>6} {total_loop * 1e3:>8.1f}ms {total_batch * 1e3:>7.1f}ms "
          f"{total_loop / total_batch:>6.1f}x")  # fmt: skip


if __name__ == "__main__":
    main()
