"""Speed of the tolerance Monte Carlo and of calibration, against per-arm loops, side by side.

    .venv/bin/python benchmarks/accuracy.py [--arms 10000] [--repeats 5] [--peer-arms 500]

The tolerance Monte Carlo (``hsarm_core.calibration.tolerance_monte_carlo``) draws
``--arms`` built arms of one tolerance class (seeded) and evaluates every one at the
commanded joint angles of the five ISO 9283 poses of the thesis arm (the largest test cube
about (0.45, 0, -0.1) m, tool pointing down): one batched call of
``hsarm_core.kinematic_parameters.tool_positions``, K parameter vectors against M = 5
configurations, joint 3 of each turned by its built five-bar loop
(``hsarm_core.calibration.FiveBarLoop``, batched too). Its peers, run in the same process
on the same parameter vectors and loop lengths (the loop's turn computed per arm):

* **per-arm loop, Arm + forward_kinematics**: for each built arm, build its ``Arm``
  (``arm_from_parameters``, validated like any arm) and call
  ``hsarm_core.forward_kinematics`` at the five configurations: what a user without the
  batched path would write;
* **per-arm loop, tool_positions**: the same batched function called once per arm (one
  parameter vector at a time): the gain of batching alone.

The peers run on the first ``--peer-arms`` arms; their time per arm is scaled to
``--arms`` (stated in the output) and their results are checked against the batched ones.
Every timing is the median of ``--repeats`` runs after one warm-up. The process pins
itself to one core and asks BLAS for one thread. Target: 10,000 built arms under 10 s.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402

import hsarm_core as hc  # noqa: E402
from hsarm_core.calibration import (  # noqa: E402
    ToleranceClass,
    calibrate,
    five_bar_loop,
    measure_positions,
    random_configurations,
    sample_built_arms,
    sample_loop_lengths,
    tolerance_monte_carlo,
)
from hsarm_core.iso9283 import cube_configurations, largest_workspace_cube  # noqa: E402
from hsarm_core.kinematic_parameters import (  # noqa: E402
    arm_from_parameters,
    kinematic_parameters,
    tool_positions,
)

TARGET_S = 10.0  # 10,000 built arms [s]
SEED = 20261214


def median_time(run: Callable[[], object], repeats: int) -> tuple[float, object]:
    result = run()  # warm-up, not timed
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--arms", type=int, default=10_000, help="built arms of the Monte Carlo")
    parser.add_argument("--repeats", type=int, default=5, help="timed repeats (median reported)")
    parser.add_argument("--peer-arms", type=int, default=500, help="arms the per-arm loops run on")
    args = parser.parse_args(argv)
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else "?"
    K, R, Kp = args.arms, args.repeats, min(args.peer_arms, args.arms)

    arm = hc.load_arm("thesis")
    model = kinematic_parameters(arm)
    cube = largest_workspace_cube(arm, [0.45, 0.0, -0.1])
    q = cube_configurations(arm, cube)
    tol = ToleranceClass.from_mm_deg(0.05, 0.01)  # an example class (estimate), normal, 3 sigma
    print(f"hsarm {hc.__version__}, numpy {np.__version__}; cores used: {cores}")
    print(
        f"ISO 9283 cube side {cube.side * 1e3:.1f} mm about (0.45, 0, -0.1) m; tolerance "
        f"+-{tol.length * 1e3:g} mm, +-{np.degrees(tol.offset):g} deg ({tol.distribution}, "
        f"{tol.sigmas:g} sigma); {K} arms x {q.shape[0]} poses; repeats {R} (median)"
    )

    t_mc, mc = median_time(lambda: tolerance_monte_carlo(arm, tol, q, K, seed=SEED), R)
    V = sample_built_arms(model, tol, K, seed=SEED)
    nominal = hc.forward_kinematics(arm, q)[:, :3, 3]
    loop = five_bar_loop(arm)
    L = sample_loop_lengths(loop, tol, K, seed=SEED)
    g = model.index(loop.ground_parameter)
    directions = loop.geometry(arm, q)  # the nominal loop at the poses: once, as the batch

    def q_built(k: int) -> np.ndarray:
        """q with joint 3 turned by arm k's built five-bar loop (one arm at a time)."""
        qk = q.copy()
        qk[:, loop.joint] += loop.joint_error(directions, *L[k], V[k, g])[0]
        return qk

    def loop_arm() -> np.ndarray:
        return np.stack(
            [
                hc.forward_kinematics(arm_from_parameters(model, V[k]), q_built(k))[:, :3, 3]
                - nominal
                for k in range(Kp)
            ]
        )

    def loop_tool() -> np.ndarray:
        return np.stack([tool_positions(model, V[k], q_built(k)) - nominal for k in range(Kp)])

    t_arm, e_arm = median_time(loop_arm, max(1, R // 2))
    t_tool, e_tool = median_time(loop_tool, R)
    d_arm = float(np.max(np.abs(e_arm - mc.errors[:Kp])))
    d_tool = float(np.max(np.abs(e_tool - mc.errors[:Kp])))
    scale = K / Kp

    print(f"\nTolerance Monte Carlo of {K} built arms")
    print(f"  {'code path':<46} {'median [s]':>11} {'per arm [us]':>13} {'max |diff| [m]':>15}")
    print(
        f"  {'hsarm batched (tolerance_monte_carlo)':<46} {t_mc:11.4f} {t_mc / K * 1e6:13.2f} {'(reference)':>15}"
    )
    print(
        f"  {'per-arm loop, Arm + forward_kinematics':<46} {t_arm * scale:11.4f} "
        f"{t_arm / Kp * 1e6:13.2f} {d_arm:15.2e}"
    )
    print(
        f"  {'per-arm loop, tool_positions':<46} {t_tool * scale:11.4f} {t_tool / Kp * 1e6:13.2f} {d_tool:15.2e}"
    )
    print(f"  (loops run on {Kp} arms, times scaled by {scale:g} to {K} arms)")
    d = mc.to_dict()
    print(
        f"  worst-pose AP of the built arms: median {d['AP_median_mm']:.3f} mm, "
        f"95 % {d['AP_p95_mm']:.3f} mm, max {d['AP_max_mm']:.3f} mm"
    )

    # -- calibration of one built arm (for scale) ------------------------------------------
    qi, qv = random_configurations(arm, 60, seed=1), random_configurations(arm, 40, seed=2)
    truth = V[0]
    p = measure_positions(model, truth, qi, 10e-6, seed=3)
    pv = measure_positions(model, truth, qv, 10e-6, seed=4)
    t_cal, res = median_time(lambda: calibrate(model, qi, p, validation=(qv, pv)), R)
    print(
        f"\nCalibration of one built arm (60 measurements, 10 um noise, {len(res.estimated)} of "
        f"{len(res.identifiability.names)} parameters identifiable, condition number "
        f"{res.condition_number:.1f}): {t_cal * 1e3:.1f} ms median; AP "
        f"{res.before.mean * 1e3:.4f} mm before, {res.after.mean * 1e3:.4f} mm after"
    )

    print("\nTargets")
    verdict = "meets" if t_mc < TARGET_S else "misses"
    print(f"  {K} built arms: {t_mc:.3f} s median ({verdict} < {TARGET_S:g} s)")
    print(
        f"  ratio per-arm loop (Arm + forward_kinematics) / batched: {t_arm / Kp / (t_mc / K):.0f}x; "
        f"per-arm loop (tool_positions) / batched: {t_tool / Kp / (t_mc / K):.0f}x"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
