"""Benchmark: five-bar design with CasADi/IPOPT (exact derivatives) vs SciPy SLSQP (finite differences).

Run: ``python benchmarks/design.py [--repeats 5]``. Not a test (no timing assertions).

The full five-bar problem -- every length, mass, offset, inertia and counterweight a
decision variable -- on the thesis arm's 1,600-point workspace: minimise
``reflected_inertia + 0.1 mean anisotropy + mean_power / 0.1 + moving_mass / 10``
subject to exact decoupling, the parallelogram closure, the forearm's minimum offset,
the reach annulus and counterweight limits; n = 5, 10, 20 variables (the rest fixed
at the source's values). Both solvers start from the same point in the same unit-box
scaling and see the same constraint functions (the NumPy path of the same code);
SLSQP gets finite-difference gradients, IPOPT exact ones. Printed: median time of
repeats (IPOPT warm = NLP cached, cold = build + solve), function evaluations, the
optimum reached and the ratios; then one multi-start mechanism optimisation.

Last, the whole-arm case (``--whole-arm`` runs only it): the thesis study's five-bar
(169-point workspace, 8 starts) optimised on the whole arm (design.whole_arm: wrist,
tool, 3 payloads 0-1 kg, rotors; whole-arm motor-side inertia and moving mass, whole-arm
decoupling <= 0.25) against today's lumped optimisation of the same problem (the drive
links alone, exact decoupling); both cold (NLP built, SOCP seed included). Then the
optimisations of ``studies/whole_arm.yaml`` itself, each mechanism (tube members with
mounted parts, a counterweight, whole-arm decoupling <= 0.1, first natural frequency of
joints 2-6 >= 25 Hz with the base rigid; 169 points, 3 payloads, 8 starts, cold), the same
problem with the all-joint bound at 25 Hz (which no design meets), at 24 Hz (met: a speed
workload) and with the joints 2-3 bound at 25 Hz, each against the thesis study's lumped
optimisation of the same mechanism. Target: a whole-arm optimisation under 2 s.
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import time

# Run as a script, this file's folder would shadow the ``design`` package: drop it.
_HERE = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]

import numpy as np  # noqa: E402
from scipy.optimize import minimize  # noqa: E402

import hsarm_core as hc  # noqa: E402
from design.mechanisms import get_mechanism  # noqa: E402
from design.objectives import (  # noqa: E402
    CounterweightLimit,
    Decoupling,
    ForearmComForward,
    LengthClosure,
    NaturalFrequencyLimit,
    Reach,
    Workspace,
)
from design.problem import DesignProblem, Objective, Variable  # noqa: E402
from design.solvers import ipopt as ip  # noqa: E402
from design.solvers import solve_ipopt  # noqa: E402
from design.whole_arm import payload_samples, whole_arm_model  # noqa: E402
from hsarm.resolve import prepare_study  # noqa: E402


def _source_values() -> dict[str, float]:
    """The five-bar at the source's values: ``studies/thesis.yaml`` at its initial point."""
    problem = prepare_study(_HERE.parent / "studies" / "thesis.yaml").problems["five_bar"]
    p = problem.parameters([v.start for v in problem.variables])
    return {k: float(v) for k, v in p.items() if k != "m_tip"}


SRC = {**_source_values(), "mc3": 0.0, "rc3": 0.0, "mc5": 0.0, "rc5": 0.0}
ALL = [
    # n = 5
    ("g4", 0.0, 0.40), ("g5", 0.0, 0.376), ("m4", 1.0, 4.0), ("m5", 4.0, 8.0), ("l3", 0.15, 0.30),
    # n = 10
    ("m2", 1.5, 3.0), ("m3", 1.0, 2.5), ("g2", 0.10, 0.25), ("g3", 0.05, 0.20), ("l5", 0.30, 0.45),
    # n = 20
    ("l2", 0.25, 0.35), ("l4", 0.25, 0.35), ("I2", 0.01, 0.05), ("I3", 0.005, 0.03),
    ("I4", 0.01, 0.05), ("I5", 0.10, 0.35),
    ("mc3", 0.0, 3.0), ("rc3", 0.0, 0.10), ("mc5", 0.0, 3.0), ("rc5", 0.0, 0.10),
]  # fmt: skip


def five_bar_problem(n: int, ws: Workspace) -> DesignProblem:
    chosen = ALL[:n]
    names = {c[0] for c in chosen}
    mech = get_mechanism("five_bar")
    variables = tuple(
        Variable(name, lo, hi, initial=float(np.clip(SRC[name], lo, hi)),
                 unit=mech.parameter_unit(name))
        for name, lo, hi in chosen
    )  # fmt: skip
    fixed = {k: v for k, v in SRC.items() if k not in names}
    return DesignProblem(
        "five_bar", variables, fixed, ws, motor_constants=(0.6, 0.8, 0.8),
        objectives=(Objective("reflected_inertia"), Objective("isotropy_mean", 0.1),
                    Objective("mean_power", 1.0, 0.1), Objective("moving_mass", 1.0, 10.0)),
        constraints=(Decoupling(), LengthClosure(), ForearmComForward(0.05),
                     Reach(radius_min_m=0.125, radius_max_m=0.62),
                     CounterweightLimit("3", 3.0, 0.1), CounterweightLimit("5", 3.0, 0.1)),
    )  # fmt: skip


def numpy_functions(problem: DesignProblem):
    """F(z), inequality (>= 0) and equality rows on the unit box, with the NumPy path.

    Rows that no variable affects are dropped, as the IPOPT path does (SLSQP fails on
    their zero gradients with "Singular matrix C").
    """
    import casadi as ca

    lo, hi, _ = problem.effective_bounds()
    zs = ca.MX.sym("z", len(lo))
    ev_s = problem.evaluation(
        problem.parameters([lo[i] + (hi[i] - lo[i]) * zs[i] for i in range(len(lo))])
    )
    es_s = problem.constraint_entries(ev_s)
    keep_le = [isinstance(t, ca.MX) and ca.depends_on(t, zs) for e in es_s for t in e.le]
    keep_eq = [isinstance(t, ca.MX) and ca.depends_on(t, zs) for e in es_s for t in e.eq]

    def entries(z):
        x = lo + (hi - lo) * np.clip(z, 0, 1)
        ev = problem.evaluation(problem.parameters(list(x)))
        return ev, problem.constraint_entries(ev)

    def f(z):
        ev, _ = entries(z)
        return float(problem.objective_terms(ev))

    def ineq(z):
        _, es = entries(z)
        rows = [-float(t) for e in es for t in e.le]
        return np.array([r for r, k in zip(rows, keep_le, strict=True) if k])

    def eq(z):
        _, es = entries(z)
        rows = [float(t) for e in es for t in e.eq]
        return np.array([r for r, k in zip(rows, keep_eq, strict=True) if k])

    return f, ineq, eq


def run_slsqp(problem: DesignProblem) -> dict:
    lo, hi, _ = problem.effective_bounds()
    z0 = (np.array([v.start for v in problem.variables]) - lo) / (hi - lo)
    f, ineq, eq = numpy_functions(problem)
    t0 = time.perf_counter()
    res = minimize(
        f, z0, method="SLSQP", bounds=[(0.0, 1.0)] * len(z0),
        constraints=[{"type": "ineq", "fun": ineq}, {"type": "eq", "fun": eq}],
        options={"maxiter": 500, "ftol": 1e-10},
    )  # fmt: skip
    wall = time.perf_counter() - t0
    x = lo + (hi - lo) * np.clip(res.x, 0, 1)
    ev = problem.evaluate(x)
    return {"time": wall, "nfev": res.nfev, "F": ev["objective"], "viol": ev["max_violation"],
            "ok": bool(res.success), "status": res.message}  # fmt: skip


def run_ipopt(problem: DesignProblem, cold: bool) -> dict:
    if cold:
        ip._NLP_CACHE.clear()
    t0 = time.perf_counter()
    nlp = ip._get_nlp(problem, None)
    x0 = [v.start for v in problem.variables]
    sol = nlp.solver(x0=ip._to_unit(nlp, x0), lbx=0, ubx=1, lbg=nlp.lbg, ubg=nlp.ubg)
    wall = time.perf_counter() - t0
    st = nlp.solver.stats()
    ev = problem.evaluate(ip._from_unit(nlp, sol["x"].full()))
    nfev = st.get("n_call_nlp_f", 0)
    return {"time": wall, "nfev": nfev, "ngrad": st.get("n_call_nlp_grad_f", 0),
            "F": ev["objective"], "viol": ev["max_violation"], "ok": bool(st["success"]),
            "status": st["return_status"]}  # fmt: skip


def median_run(fn, repeats: int) -> dict:
    runs = [fn() for _ in range(repeats)]
    out = dict(runs[-1])
    out["time"] = statistics.median(r["time"] for r in runs)
    return out


def whole_arm_case() -> None:
    """One whole-arm mechanism optimisation vs the lumped one (module docstring)."""
    setup = prepare_study(_HERE.parent / "studies" / "thesis.yaml")
    lumped = setup.problems["five_bar"]
    model = whole_arm_model(setup.arm, lumped.mechanism, payload_samples(0.0, 1.0, 3))
    cons = tuple(c for c in lumped.constraints if not isinstance(c, Decoupling))
    whole = lumped.replace(
        whole_arm=model,
        constraints=(*cons, Decoupling(tol=0.25, view="whole_arm")),
        objectives=(Objective("whole_arm_reflected_inertia"), Objective("moving_mass", 1.0, 10.0)),
    )
    times = {}
    for label, pb in (("lumped", lumped), ("whole-arm", whole)):
        runs = []
        for _ in range(3):
            ip._NLP_CACHE.clear()
            t0 = time.perf_counter()
            r = solve_ipopt(pb, n_starts=8)
            runs.append(time.perf_counter() - t0)
        times[label] = statistics.median(runs)
        print(f"{label:>9}: {pb.workspace.n_points} points x {len(model.payloads_kg) if pb.whole_arm else 1} "
              f"payloads, 8 starts (cold): {times[label] * 1e3:.0f} ms, success {r.success}, "
              f"whole-arm decoupling {whole.evaluate(dict(r.parameters))['objectives']['whole_arm_decoupling_max']:.3f}")  # fmt: skip
    print(f"ratio whole-arm / lumped: {times['whole-arm'] / times['lumped']:.2f} "
          f"(target: whole-arm < 2 s: {'met' if times['whole-arm'] < 2.0 else 'NOT met'})")  # fmt: skip
    print()
    study = prepare_study(_HERE.parent / "studies" / "whole_arm.yaml")
    opts = {"ipopt.max_iter": study.spec.solver.max_iter}
    print("studies/whole_arm.yaml (members, counterweight, frequency bound without the base) "
          "against the thesis study's lumped problem of the same mechanism, 8 starts, cold, the "
          f"study's max_iter {study.spec.solver.max_iter}, median of 3. 'study': the study's "
          "problem (natural_frequency_modes: without_base, 25 Hz); 'all 25 Hz': the same with "
          "every joint flexible (no design meets it: every start fails, the time of a "
          "failure); 'all 24 Hz': every joint at 24 Hz, which every mechanism meets (a speed "
          "workload, not a design result); 'j23 25 Hz': the joints 2-3 bound at 25 Hz "
          "(natural_frequency_modes: joints_2_3):")  # fmt: skip
    for name, pb in study.problems.items():
        keep = tuple(c for c in pb.constraints if not isinstance(c, NaturalFrequencyLimit))
        k23 = tuple(float(study.hardware[j].drive.stiffness(0.0)) for j in (1, 2))
        variants = {
            "study": pb,
            "all 25 Hz": pb.replace(constraints=(*keep, NaturalFrequencyLimit(25.0))),
            "all 24 Hz": pb.replace(constraints=(*keep, NaturalFrequencyLimit(24.0))),
            "j23 25 Hz": pb.replace(
                constraints=(*keep, NaturalFrequencyLimit(25.0, k23, "joints_2_3")),
                arm_frequency=None,
            ),
        }
        t = {}
        for label, problem in (("lumped", setup.problems[name]), *variants.items()):
            runs, cpus = [], []
            for _ in range(3):
                ip._NLP_CACHE.clear()
                t0, c0 = time.perf_counter(), time.process_time()
                r = solve_ipopt(problem, n_starts=8, seed=study.spec.seed, options=opts)
                runs.append(time.perf_counter() - t0)
                cpus.append(time.process_time() - c0)
            t[label] = (statistics.median(runs), statistics.median(cpus), r.success)
        tl, cl, okl = t["lumped"]
        print(f"{name:>9} ({pb.workspace.n_points} points x {len(pb.whole_arm.payloads_kg)} payloads, "
              f"{len(pb.variables)} variables): lumped {tl * 1e3:4.0f} ms wall, {cl * 1e3:4.0f} ms CPU "
              f"(success {okl})")  # fmt: skip
        for label in variants:
            tw, cw, okw = t[label]
            print(f"{'':>11}{label:>10}: {tw * 1e3:6.0f} ms wall, {cw * 1e3:6.0f} ms CPU, success "
                  f"{okw!s:>5}; ratio to lumped {tw / tl:6.1f} wall, {cw / cl:6.1f} CPU; < 2 s: "
                  f"{'met' if tw < 2.0 else 'NOT met'} (wall), {'met' if cw < 2.0 else 'NOT met'} "
                  "(CPU)")  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--whole-arm", action="store_true", help="run only the whole-arm case")
    args = parser.parse_args()
    if args.whole_arm:
        whole_arm_case()
        return
    ws = Workspace.from_arm(hc.load_arm("thesis"), 40, 40)
    print(f"five-bar design, workspace {ws.n_points} points, median of {args.repeats} repeats\n")
    head = (f"{'n':>3} | {'IPOPT warm':>10} {'cold':>8} {'f-evals':>7} {'F':>12} {'viol':>8} | "
            f"{'SLSQP':>8} {'f-evals':>7} {'F':>12} {'viol':>8} | {'speed-up':>8} {'cold':>6} {'dF':>9}")  # fmt: skip
    print(head)
    print("-" * len(head))
    for n in (5, 10, 20):
        pb = five_bar_problem(n, ws)
        cold = median_run(lambda pb=pb: run_ipopt(pb, cold=True), max(1, args.repeats // 2))
        warm = median_run(lambda pb=pb: run_ipopt(pb, cold=False), args.repeats)
        sl = median_run(lambda pb=pb: run_slsqp(pb), args.repeats)
        print(f"{n:>3} | {warm['time'] * 1e3:>8.1f}ms {cold['time'] * 1e3:>6.0f}ms {warm['nfev']:>7d} "
              f"{warm['F']:>12.8f} {warm['viol']:>8.1e} | {sl['time'] * 1e3:>6.0f}ms {sl['nfev']:>7d} "
              f"{sl['F']:>12.8f} {sl['viol']:>8.1e} | {sl['time'] / warm['time']:>7.1f}x "
              f"{sl['time'] / cold['time']:>5.1f}x {sl['F'] - warm['F']:>+9.2e}")  # fmt: skip
        if not (warm["ok"] and sl["ok"]):
            print(f"    status: IPOPT {warm['status']}, SLSQP {sl['status']}")
    print("\n(dF = F_SLSQP - F_IPOPT; > 0 means IPOPT found the better optimum)\n")
    for n in (10, 20):
        pb = five_bar_problem(n, ws)
        ip._NLP_CACHE.clear()
        t0 = time.perf_counter()
        r = solve_ipopt(pb, n_starts=8)
        wall = time.perf_counter() - t0
        print(f"one mechanism optimisation, n = {n}, 8 starts (cold, SOCP seed included): "
              f"{wall * 1e3:.0f} ms, success {r.success}, F = {r.objective:.8f}, "
              f"{sum(s.iterations for s in r.starts)} IPOPT iterations")  # fmt: skip
    print()
    whole_arm_case()


if __name__ == "__main__":
    main()
