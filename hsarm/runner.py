"""Run a study end to end and write its output folder (docs/output.md).

Phases, each recorded in ``cases.sqlite`` as it completes:

1. **prepare** - load and resolve the study (:func:`hsarm.resolve.prepare_study`);
2. **design** - optimise every enabled mechanism (IPOPT multi-start, every start a
   recorded task run through the executor; the SOCP core where it applies);
3. **findings** - the balanced two-link (beyond the source), when both the two-link
   and the five-bar are in the study;
4. **pareto** - the study's epsilon-constraint fronts;
5. **select** - rank the mechanisms by the study's rule; hand the winner to the core
   (:func:`design.handoff.designed_arm`);
5b. **codesign** - with a ``codesign`` section, the drive train of the chosen joints
   (gear ratios, catalogue parts) optimised with the mechanism for the standard cycle
   (:mod:`hsarm.codesign`, :func:`design.codesign.codesign` through the executor, every
   candidate a recorded case); the co-designed arm with its hardware replaces the
   selected one: it is the arm exported (URDF, MJCF), validated and timed below;
6. **validate** - the closed-loop validation of the chosen arm with its motors and
   harmonic drives (:mod:`hsarm_core.validate`), Monte Carlo runs through the executor;
   with ``validation.timing: time_optimal`` the moves timed under the hardware's envelope;
7. **motion** - the standard cycle of the chosen arm (``motion.cycle``,
   :mod:`hsarm.motion`): time-optimal and thermally sustainable cycle times;
8. **write** - tables, ``summary.json``, and the report (:mod:`reports`).

A run into a folder that already holds one refuses unless ``resume`` is set; a resumed
run reuses every recorded task and ends with the same ``summary.json``.
"""

from __future__ import annotations

import contextlib
import platform
import sqlite3
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

import hsarm_core as hc
from design.handoff import designed_arm
from design.objectives import OBJECTIVES
from design.pareto import pareto_front
from design.problem import DesignProblem, DesignResult
from design.select import balanced_two_link_finding, select_mechanism
from design.solvers import solve_ipopt, solve_socp
from design.solvers.socp import socp_applicable
from design.tables import design_drawing_table, workspace_table
from hsarm_core.errors import HsarmError, StudyConfigError
from hsarm_core.io import atomic_write_bytes, atomic_write_json, atomic_write_text

from .arm_measures import (
    MEASURES_METADATA,
    decoupling_cost,
    six_vs_five_equal_mass,
    stiffness_block,
    stiffness_breakdown,
    whole_arm_block,
)
from .executor import Executor, make_executor
from .recorder import Recorder, RecordingMap, interrupt_guard, task_key, to_jsonable
from .resolve import StudySetup, build_problem, prepare_study
from .study import study_hash

__all__ = ["check_study", "run_study"]

SUMMARY = "summary.json"
CASES = "cases.sqlite"


def check_study(path: Path) -> StudySetup:
    """Validate a study file and everything it refers to, without running it."""
    return prepare_study(path)


class _Progress:
    """Rich progress bars for the phases (silent when quiet)."""

    def __init__(self, quiet: bool):
        self.quiet = quiet
        self._progress = None
        if not quiet:
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
            )

            self._progress = Progress(
                TextColumn("[bold]{task.description:<28}"),
                BarColumn(),
                MofNCompleteColumn(),
                TimeElapsedColumn(),
                transient=False,
            )

    def __enter__(self) -> _Progress:
        if self._progress is not None:
            self._progress.start()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._progress is not None:
            self._progress.stop()

    @contextlib.contextmanager
    def task(self, description: str, total: int) -> Iterator[Callable[[int], None]]:
        if self._progress is None:
            yield lambda n=1: None
            return
        tid = self._progress.add_task(description, total=max(total, 1))
        yield lambda n=1: self._progress.advance(tid, n)
        self._progress.update(tid, completed=max(total, 1))


class _Run:
    """State of one run: folder, recorder, executor, timings."""

    def __init__(
        self,
        setup: StudySetup,
        out: Path,
        recorder: Recorder,
        executor: Executor,
        progress: _Progress,
    ):
        self.setup = setup
        self.spec = setup.spec
        self.out = out
        self.tables = out / "tables"
        self.recorder = recorder
        self.executor = executor
        self.progress = progress
        self.timings: dict[str, float] = {}
        self.table_notes: dict[str, str] = {}
        self.export_notes: dict[str, str] = {}

    @contextlib.contextmanager
    def phase(self, name: str) -> Iterator[None]:
        t0 = time.perf_counter()
        yield
        self.timings[name] = round(time.perf_counter() - t0, 3)

    def mapper(self, kind: str, on_done: Callable[[int], None]) -> RecordingMap:
        return RecordingMap(
            self.executor, self.recorder, phase=kind.split(":")[0], kind=kind, on_done=on_done
        )

    def cached(
        self, kind: str, key_parts: tuple[Any, ...], compute: Callable[[], Any], label: str = ""
    ) -> Any:
        key = task_key(kind, *key_parts)
        return self.recorder.cached(
            key,
            compute,
            phase=kind.split(":")[0],
            kind=kind,
            label=label,
            inputs=[str(p)[:200] for p in key_parts],
        )

    def write_table(self, name: str, frame: pd.DataFrame, note: str) -> str:
        self.tables.mkdir(exist_ok=True)
        atomic_write_text(self.tables / name, frame.to_csv(index=False, float_format="%.10g"))
        self.table_notes[name] = note
        return name


# --- phases ---------------------------------------------------------------------------


def _design(run: _Run) -> dict[str, DesignResult]:
    spec = run.spec
    solver = spec.solver
    options = {"ipopt.max_iter": solver.max_iter}
    results: dict[str, DesignResult] = {}
    for name, problem in run.setup.problems.items():
        with run.progress.task(f"design {name}", solver.n_starts) as advance:
            mapper = run.mapper(f"design:start:{name}", advance)
            results[name] = run.cached(
                f"design:result:{name}",
                (problem.fingerprint(), solver.n_starts, spec.seed, options, solver.socp_seed),
                lambda p=problem, m=mapper: solve_ipopt(
                    p,
                    n_starts=solver.n_starts,
                    seed=spec.seed,
                    map_fn=m,
                    options=options,
                    socp_seed=solver.socp_seed,
                ),
                label=name,
            )
    return results


def _socp(run: _Run) -> dict[str, DesignResult | str]:
    """The certified SOCP core of every mechanism it applies to (else the reason it does not)."""
    out: dict[str, DesignResult | str] = {}
    for name, problem in run.setup.problems.items():
        check = socp_applicable(problem)
        if not check.applicable:
            out[name] = check.reason
            continue
        out[name] = run.cached(
            "design:socp", (problem.fingerprint(),), lambda p=problem: solve_socp(p), label=name
        )
    return out


def _whole_arm_cost(run: _Run, results: dict[str, DesignResult]) -> dict[str, Any]:
    """``whole_arm_decoupling_cost`` of the best successful design (hsarm.arm_measures)."""
    ok = [n for n in results if results[n].success]
    if not ok:
        return {}
    best = min(ok, key=lambda n: results[n].objective)
    sv = run.spec.solver
    with run.progress.task("finding: whole-arm decoupling cost", 1) as advance:
        cost = decoupling_cost(
            run.setup, best, results[best], n_starts=sv.n_starts, seed=run.spec.seed,
            options={"ipopt.max_iter": sv.max_iter},
        )  # fmt: skip
        advance(1)
    return {"whole_arm_decoupling_cost": cost}


def _findings(run: _Run, results: dict[str, DesignResult]) -> dict[str, Any]:
    problems = run.setup.problems
    if run.spec.constraints.decoupling_view == "whole_arm":
        out = _whole_arm_cost(run, results)
        equal = six_vs_five_equal_mass(run.setup, results)
        return out if equal is None else {**out, "six_bar_vs_five_bar_equal_mass": equal}
    if not {"two_link", "five_bar"} <= set(problems) or not results["five_bar"].success:
        return {}
    two = problems["two_link"]
    if two.mechanism.forearm_link.counterweight_mass in two.variable_names:
        return {}  # the study balances the two-link itself: nothing to add
    spec = run.spec
    with run.progress.task("finding: balanced two-link", 1) as advance:
        finding = run.cached(
            "findings:balanced_two_link",
            (
                problems["two_link"].fingerprint(),
                results["five_bar"].to_dict(),
                spec.solver.n_starts,
                spec.seed,
            ),
            lambda: balanced_two_link_finding(
                problems,
                results["five_bar"],
                n_starts=spec.solver.n_starts,
                seed=spec.seed,
                map_fn=run.mapper("findings:start", lambda n=1: None),
            ),
            label="balanced_two_link",
        )
        advance(1)
    return {"balanced_two_link": finding}


def _held_objectives(
    problem: DesignProblem, optimum: DesignResult | None, axes: tuple[str | None, ...]
) -> dict[str, float]:
    """The study's other objectives at the mechanism's optimum: a front holds them no
    worse (:func:`design.pareto.pareto_front`), so the optimum lies on its own front."""
    if optimum is None or not optimum.success:
        return {}
    return {
        o.name: float(optimum.objectives[o.name])
        for o in problem.objectives
        if o.name not in axes and o.name in optimum.objectives
    }


def _pareto_problem(run: _Run, ps: Any) -> DesignProblem:
    """The problem of one front: the study's, at the front's payload, its decoupling bound
    left out with ``decoupling_bound: none``."""
    from design.objectives import Decoupling

    mech = run.setup.mechanisms[ps.mechanism]
    problem = build_problem(
        run.spec, ps.mechanism, mech, run.setup.hardware, payload_kg=ps.payload_kg,
        arm=run.setup.arm,
    )  # fmt: skip
    if ps.decoupling_bound == "none":
        keep = tuple(c for c in problem.constraints if not isinstance(c, Decoupling))
        problem = problem.replace(constraints=keep)
    return problem


def _pareto_references(
    run: _Run, ps: Any, results: dict[str, DesignResult], findings: dict[str, Any]
) -> dict[str, dict[str, float]]:
    """A whole-arm study's front's reference designs (hsarm.arm_measures.decoupling_cost):
    the study's design, the source's partial decoupling and no decoupling, at (x, y)."""
    if run.spec.constraints.decoupling_view != "whole_arm":
        return {}
    r = results.get(ps.mechanism)
    if r is None or not r.success:
        return {}
    cost = findings.get("whole_arm_decoupling_cost")
    if cost is None or cost.data.get("mechanism") != ps.mechanism:
        sv = run.spec.solver
        cost = decoupling_cost(
            run.setup, ps.mechanism, r, n_starts=sv.n_starts, seed=run.spec.seed,
            options={"ipopt.max_iter": sv.max_iter},
        )  # fmt: skip
    axes = [a for a in (ps.x, ps.y, ps.z) if a]
    return {
        k: {a: o[a] for a in axes if a in o}
        for k, o in cost.objectives.items()
        if all(a in o for a in axes)
    }


def _pareto(
    run: _Run, results: dict[str, DesignResult], findings: dict[str, Any] | None = None
) -> list[dict[str, Any]]:
    out = []
    for i, ps in enumerate(run.spec.pareto):
        problem = _pareto_problem(run, ps)
        # held at the optimum of the same problem only (a front at another payload is a
        # different problem: nothing is held there)
        same = ps.payload_kg is None or ps.payload_kg == run.setup.problems[ps.mechanism].payload_kg
        held = (
            _held_objectives(
                problem, results.get(ps.mechanism) if same else None, (ps.x, ps.y, ps.z)
            )
            if ps.hold == "optimum"
            else {}
        )
        total = ps.n_points ** (2 if ps.z else 1)
        entry: dict[str, Any] = {
            "mechanism": ps.mechanism,
            "x": ps.x,
            "y": ps.y,
            "z": ps.z,
            "payload_kg": problem.payload_kg,
            "held": held,
            "decoupling_bound": ps.decoupling_bound,
        }
        x_end = None
        if ps.x_to == "optimum":
            r = results.get(ps.mechanism)
            if r is None or not r.success or ps.x not in r.objectives:
                out.append({**entry, "table": None, "points": 0, "non_dominated": None,
                            "error": f"x_to: optimum: {ps.mechanism} has no optimum"})  # fmt: skip
                continue
            x_end = float(r.objectives[ps.x])
            entry["x_end"] = x_end
        refs = _pareto_references(run, ps, results, findings or {})
        if refs:
            entry["references"] = refs
        with run.progress.task(f"pareto {ps.mechanism} {ps.x}/{ps.y}", total) as advance:
            try:
                frame = pareto_front(
                    problem,
                    ps.x,
                    ps.y,
                    ps.n_points,
                    z_objective=ps.z,
                    map_fn=run.mapper(f"pareto:{i}", advance),
                    seed=run.spec.seed,
                    hold=held,
                    x_end=x_end,
                )
            except HsarmError as exc:  # an infeasible anchor: the front does not exist
                out.append(
                    {**entry, "table": None, "points": 0, "non_dominated": None, "error": str(exc)}
                )
                continue
        name = f"pareto_{ps.mechanism}_{ps.x}_{ps.y}.csv"
        sense = "max" if OBJECTIVES[ps.y].sense == "max" else "min"
        bound = ">=" if OBJECTIVES[ps.x].sense == "max" else "<="
        kept = f"; held no worse than at the optimum: {', '.join(held)}" if held else ""
        if ps.decoupling_bound == "none":
            kept += "; the study's decoupling bound left out"
        run.write_table(
            name,
            frame,
            f"Pareto front of {ps.mechanism}: {sense} {ps.y} subject to {ps.x} {bound} epsilon "
            f"(epsilon-constraint sweep){kept}",
        )
        out.append(
            {
                **entry,
                "table": name,
                "points": len(frame),
                "non_dominated": int(frame["non_dominated"].sum())
                if "non_dominated" in frame
                else None,
            }
        )
    return out


_TIMING_KEYS = frozenset({"wall_time_s", "solve_time_s"})


def _results_only(data: Any) -> Any:
    """Drop wall-clock timings: summary.json holds results, identical for every executor
    and for a resumed run (timings are in cases.sqlite and run.json)."""
    if isinstance(data, dict):
        return {k: _results_only(v) for k, v in data.items() if k not in _TIMING_KEYS}
    if isinstance(data, list):
        return [_results_only(v) for v in data]
    return data


def _named_in(data: Any, key: str) -> set[str]:
    """Keys of every mapping found under ``key`` anywhere in ``data``."""
    out: set[str] = set()
    if isinstance(data, dict):
        for k, v in data.items():
            if k == key and isinstance(v, dict):
                out |= set(v)
            out |= _named_in(v, key)
    elif isinstance(data, list):
        for v in data:
            out |= _named_in(v, key)
    return out


def _metadata(
    summary: dict[str, Any], problems: dict[str, DesignProblem], findings: dict[str, Any]
) -> dict[str, Any]:
    """``metadata``: quantity and unit of every parameter, sense, unit, label and equation
    of every objective that the summary names (declared by the problems -- the study's and
    the findings' -- not re-derived from names)."""
    known: dict[str, dict[str, Any]] = {"parameters": {}, "objectives": {}}
    every = [*problems.values(), *(p for f in findings.values() for p in f.problems.values())]
    for problem in every:
        for group, entries in problem.metadata().items():
            known[group].update(entries)
    objectives = _named_in(summary, "objectives")
    objectives |= {p[a] for p in summary.get("pareto", []) for a in "xyz" if p.get(a)}
    names = {"parameters": _named_in(summary, "parameters"), "objectives": objectives}
    return {
        group: {n: known[group][n] for n in sorted(names[group]) if n in known[group]}
        for group in known
    }


def _initial_parameters(problem: DesignProblem) -> dict[str, float]:
    return {
        k: float(v) for k, v in problem.parameters([v.start for v in problem.variables]).items()
    }


def _arm_measures(
    setup: StudySetup, problem: DesignProblem, result: DesignResult
) -> dict[str, Any]:
    """``whole_arm`` and ``stiffness`` of the optimum (hsarm.arm_measures, docs/output.md)."""
    if not result.parameters:
        return {"whole_arm": None, "stiffness": None}
    params = {k: float(v) for k, v in result.parameters.items()}
    return {
        "whole_arm": whole_arm_block(setup, problem, params),
        "stiffness": stiffness_block(setup, problem, params),
    }


def _mechanism_summary(
    problem: DesignProblem, result: DesignResult, socp: DesignResult | str
) -> dict[str, Any]:
    d = to_jsonable(result.to_dict())
    initial = problem.evaluate(_initial_parameters(problem))
    gap = None
    if not isinstance(socp, str) and socp.success and result.parameters:
        # the study's weighted objective at the NLP optimum minus at the certified SOCP
        # optimum of the convex core: <= 0 (to tolerance) certifies the NLP result
        gap = float(problem.evaluate(dict(result.parameters))["objective"]) - float(
            problem.evaluate(dict(socp.parameters))["objective"]
        )
    return {
        "success": bool(result.success),
        "status": result.status,
        "reason": result.reason,
        "solver": result.solver,
        "iterations": result.iterations,
        "objectives": d.get("objectives", {}),
        "parameters": d.get("parameters", {}),
        "constraints": d.get("constraints", {}),
        "parts_count": problem.mechanism.parts_count,
        "n_starts": len(result.starts),
        "initial": {
            "objectives": to_jsonable(initial.get("objectives", {})),
            "parameters": to_jsonable(initial.get("parameters", {})),
        },
        "socp": {"applicable": False, "reason": socp}
        if isinstance(socp, str)
        else {
            "applicable": True,
            "success": bool(socp.success),
            "status": socp.status,
            "reason": socp.reason,
            "objectives": to_jsonable(socp.objectives),
            "parameters": to_jsonable(socp.parameters),
            "message": socp.message,
            "stats": to_jsonable(getattr(socp, "stats", {})),
            "nlp_minus_socp_objective": gap,
        },
    }


def _workspace_tables(run: _Run, results: dict[str, DesignResult]) -> None:
    for name, problem in run.setup.problems.items():
        stages = {"initial": problem.mechanism_parameters(_initial_parameters(problem))}
        if results[name].parameters:
            stages["optimised"] = problem.mechanism_parameters(results[name].parameters)
        frame = pd.concat(
            [workspace_table(problem, p).assign(stage=s) for s, p in stages.items()],
            ignore_index=True,
        )
        run.write_table(
            f"workspace_{name}.csv",
            frame,
            f"{name} over the {problem.workspace.n_points}-point workspace sample: H (2.5.1)-(2.5.3), "
            "decoupling |H12|/sqrt(H11 H22), Cartesian inertia C = J^-T H J^-1 (2.4.3), power A (2.3.3)",
        )
        run.write_table(
            f"design_{name}.csv",
            design_drawing_table(problem.mechanism, stages.get("optimised", stages["initial"])),
            f"{name} links at theta2 = 60 deg, elbow = 90 deg, to scale",
        )


def _stiffness_table(run: _Run, results: dict[str, DesignResult]) -> None:
    """``tables/stiffness_breakdown.csv``: each optimum's tip deflection at its worst
    configuration split into each drive's torsion and each link's bending
    (hsarm.arm_measures.stiffness_breakdown)."""
    frames = [
        stiffness_breakdown(
            run.setup, problem, {k: float(v) for k, v in results[name].parameters.items()}, name
        )
        for name, problem in run.setup.problems.items()
        if results[name].parameters
    ]
    if not frames:
        return
    payload = float(run.spec.whole_arm.payload_range_kg[1])
    run.write_table(
        "stiffness_breakdown.csv",
        pd.concat(frames, ignore_index=True),
        f"static tool deflection of each optimum under gravity and the {payload:g} kg payload at "
        "its worst workspace configuration, split into each harmonic drive's torsion "
        "(three-slope curve) and each link's bending (Euler-Bernoulli; coupler paths: levers' "
        "bending and the coupler's stretch); along_total_mm adds up to the total",
    )


def _hardware_rows(hardware: tuple[Any, ...]) -> list[dict[str, Any]]:
    rows = []
    for j, h in enumerate(hardware):
        m, d = h.motor, h.drive
        rows.append(
            {
                "joint": j + 1,
                "motor": m.name,
                "harmonic_drive": d.name,
                "sensor": h.sensor.name,
                "amplifier": h.amplifier.name,
                "dac": h.dac.name,
                "gear_ratio": h.ratio,
                "motor_constant_Nm_per_sqrtW": m.motor_constant,
                "k_joint_Nm_per_sqrtW": h.joint_motor_constant,
                "rotor_inertia_kgm2": m.rotor_inertia,
                "reflected_inertia_kgm2": h.reflected_inertia,
                "motor_continuous_torque_Nm": m.continuous_torque,
                "motor_peak_torque_Nm": m.peak_torque,
                "motor_max_speed_rad_s": m.max_speed,
                "drive_rated_torque_Nm": d.rated_torque,
                "drive_repeated_peak_torque_Nm": d.repeated_peak_torque,
                "drive_momentary_peak_torque_Nm": d.momentary_peak_torque,
                "drive_max_input_speed_rad_s": d.max_input_speed,
                "drive_average_input_speed_rad_s": d.average_input_speed_limit,
                "estimated": sorted(
                    set(m.estimated_fields) | {f"drive.{f}" for f in d.estimated_fields}
                ),
            }
        )
    return rows


def _catalog_digest() -> str:
    """A digest of every catalogue value (a resumed run must see the same parts)."""
    import hashlib

    from hsarm_core.hardware import load_catalog

    text = "\n".join(repr(r) for r in load_catalog().records())
    return hashlib.sha256(text.encode()).hexdigest()


def _joint_limits(run: _Run, arm: hc.Arm) -> dict[str, Any]:
    """The joint bounds of a time-optimal timing besides the hardware (``motion.joint_limits``)."""
    motion = run.spec.motion
    if motion is not None and motion.joint_limits == "table":
        return {"velocity": arm.max_velocity, "acceleration": arm.max_acceleration}
    return {}


def _time_optimal_moves(
    run: _Run, arm: hc.Arm, hardware: tuple[Any, ...], moves: tuple[Any, ...]
) -> tuple[Any, ...]:
    """Each move's joint line timed time-optimally on the arm carrying the validation
    payload, under the hardware's envelope (``validation.timing: time_optimal``), then
    smoothed as ``motion.smoothing`` says (its drive modes at the move's start)."""
    from hsarm_core.motion import smooth_time_law, time_optimal_move
    from hsarm_core.motion.smoothing import smoothing_windows
    from hsarm_core.validate import Move

    vspec = run.spec.validation
    assert vspec is not None
    motion = run.spec.motion
    n_grid = motion.n_grid if motion is not None else 100
    carried = arm.with_payload(vspec.payload_kg) if vspec.payload_kg > 0 else arm
    out = []
    for m in moves:
        tr = time_optimal_move(
            carried,
            m.trajectory.q_start,
            m.trajectory.q_end,
            hardware=hardware,
            n_grid=n_grid,
            **_joint_limits(run, arm),
        )
        shares: dict[str, float] = {}
        for s0, s1, limit in tr.active_spans():
            shares[limit] = shares.get(limit, 0.0) + s1 - s0
        active = ", ".join(sorted(shares, key=lambda k: -shares[k])[:3])
        note = f"time-optimal on the joint line, {tr.duration:.3f} s (active: {active})"
        if not tr.converged:
            note += f"; limits overstepped by up to {tr.max_ratio - 1:.2%} between grid points"
        traj = tr.to_trajectory()
        if motion is not None:
            space = motion.smoothing_space
            windows = smoothing_windows(
                motion.smoothing, carried, hardware, m.trajectory.q_start, space
            )
            if windows:
                sm = smooth_time_law(
                    tr, windows[0], hardware=hardware, space=space, cascade=windows[1:],
                    **_joint_limits(run, arm),
                )  # fmt: skip
                traj = sm.to_trajectory()
                note += (
                    f"; its {'joint motion' if space == 'joint' else 'time law'} averaged over "
                    f"{' then '.join(f'{1e3 * w:.1f}' for w in windows)} ms "
                    f"(motion.smoothing), {sm.duration:.3f} s"
                    + (f", the plan {sm.slowdown:.4g} x slower" if sm.slowdown > 1 else "")
                )
        out.append(Move(m.name, traj, note))
    return tuple(out)


def _moves(run: _Run, arm: hc.Arm, hardware: tuple[Any, ...] = ()) -> tuple[Any, ...]:
    """The study's validation moves as named trajectories (DH joint angles); with
    ``validation.timing: time_optimal`` retimed under ``hardware``'s envelope."""
    vspec = run.spec.validation
    assert vspec is not None
    moves = _given_moves(run, arm)
    if vspec.timing == "time_optimal":
        return _time_optimal_moves(run, arm, hardware, moves)
    return moves


def _given_moves(run: _Run, arm: hc.Arm) -> tuple[Any, ...]:
    """The study's validation moves as given (profile, Table 6.1 limits)."""
    from hsarm_core.trajectory import synchronized_move
    from hsarm_core.validate import Move, thesis_moves

    vspec = run.spec.validation
    assert vspec is not None
    if vspec.moves == "thesis":
        return thesis_moves(arm)
    out = []
    for m in vspec.moves:
        f = m.speed_fraction
        traj = synchronized_move(
            np.radians(m.from_deg),
            np.radians(m.to_deg),
            arm.max_velocity * f,
            arm.max_acceleration * f,
            m.profile,
        )
        if m.duration_s is not None:
            traj = traj.retimed(m.duration_s)
        out.append(Move(m.name, traj, f"{m.profile} move, {traj.duration:.3f} s"))
    return tuple(out)


def _validate(
    run: _Run,
    chosen: hc.Arm,
    hardware: tuple[Any, ...],
    label: str | None = None,
    *,
    hw_key: Any = None,
    extra_moves: tuple[Any, ...] = (),
) -> dict[str, Any] | None:
    """Validate the chosen arm with one hardware set (``label``: an alternative's name;
    ``hw_key``: the co-designed parts, ``extra_moves``: the co-designed arm's cycle)."""
    vspec = run.spec.validation
    if vspec is None or not vspec.enabled:
        return None
    from hsarm_core.validate import DutyCycle, validate_design

    moves = _moves(run, chosen, hardware) + tuple(extra_moves)
    config, gains = _simulation_settings(run)
    hw_spec = run.spec.hardware if label is None else run.spec.hardware_alternatives[label]
    key = (
        hc.urdf_string(chosen),
        hw_spec.model_dump() if hw_key is None else (hw_spec.model_dump(), hw_key),
        _catalog_digest(),
        vspec.model_dump(),
        run.spec.hardware.servo_period_ms,
        run.spec.seed,
        [
            (m.name, m.trajectory.breaks.tobytes(), m.trajectory.coefficients.tobytes())
            for m in moves
        ],
    )
    suffix = "" if label is None else f"_{label}"
    accuracy, iso_runs = _accuracy_test(vspec.accuracy)
    with run.progress.task(
        f"validate{' ' + label if label else ''}", len(moves) * vspec.repetitions + iso_runs
    ) as advance:
        result = run.cached(
            f"validate:result{suffix}",
            key,
            lambda: validate_design(
                chosen,
                hardware,
                moves,
                payload_kg=vspec.payload_kg,
                repetitions=vspec.repetitions,
                gains=gains,
                config=config,
                map_fn=run.mapper(f"validate:run{suffix}", advance),
                seed=run.spec.seed,
                duty_cycle=DutyCycle(vspec.duty_cycle.dwell_s, vspec.duty_cycle.ambient_c),
                saturation_allowance=vspec.saturation_allowance,
                accuracy_limit_mm=vspec.accuracy_limit_mm,
                repeatability_limit_mm=vspec.repeatability_limit_mm,
                accuracy=accuracy,
            ),
            label="validation" + suffix,
        )
    summary = to_jsonable(result.to_dict())
    _validation_tables(run, result, summary, label)
    return summary


def _simulation_settings(run: _Run) -> tuple[Any, Any]:
    """The study's simulation settings and, with a stated bandwidth, the PID gains."""
    from hsarm_core.control import gains_for_bandwidth
    from hsarm_core.simulate import SimulationConfig

    vspec = run.spec.validation
    c, noise = vspec.controller, vspec.noise
    config = SimulationConfig(
        servo_period=run.spec.hardware.servo_period_ms * 1e-3,
        control_law=c.law,
        quantization=noise.quantization,
        friction_variation=noise.friction_variation,
        start_offset_counts=noise.start_offset_counts,
        link_length_error=noise.calibration_error_mm * 1e-3,
        hold_time=vspec.hold_s,
    )
    gains = None
    if c.bandwidth_hz is not None:
        gains = gains_for_bandwidth(
            2 * np.pi * c.bandwidth_hz, c.damping, integral=True, integral_ratio=c.integral_ratio
        )
    return config, gains


def _validation_tables(run: _Run, result: Any, summary: dict[str, Any], label: str | None) -> None:
    """The traces, repeatability, ISO 9283 and verdict tables of one validation."""
    suffix = "" if label is None else f"_{label}"
    traces = {}
    for move_name, frame in result.traces.items():
        traces[move_name] = run.write_table(
            f"trace{suffix}_{move_name}.csv",
            frame,
            f"closed-loop simulation of move {move_name} (nominal run, no noise){' with ' + label if label else ''}",
        )
    summary["traces"] = traces
    for pm in result.per_move:
        d = np.asarray(pm.pose.distances, dtype=float)
        frame = pd.DataFrame({"run": np.arange(d.size), "distance_to_barycentre_m": d})
        run.write_table(
            f"repeatability{suffix}_{pm.name}.csv",
            frame,
            f"ISO 9283 distances l_j of the {d.size} attained end positions of move {pm.name} from their barycentre",
        )
    if result.accuracy is not None:
        summary["iso9283"]["table"] = run.write_table(
            f"iso9283{suffix}.csv",
            result.accuracy.attained_frame(),
            "ISO 9283 pose test: the position read at every visit of P1-P5 [m], external and "
            "through the motor-side sensors",
        )
        summary["iso9283"]["path_table"] = run.write_table(
            f"iso9283_path{suffix}.csv",
            result.accuracy.path_frame(),
            "ISO 9283 path test on the line P2-P4: the attained paths' points corresponding "
            "to the commanded points [m]",
        )
    run.write_table(
        f"checks{suffix}.csv",
        result.checks_frame(),
        f"validation verdict table{' with ' + label if label else ''}",
    )


def _accuracy_test(spec: Any) -> tuple[Any, int]:
    """The ``iso9283`` accuracy method of ``validation.accuracy`` (None for ``end_points``)
    and its number of closed-loop runs."""
    if spec.method != "iso9283":
        return None, 0
    from hsarm_core.simulate.budget import SOURCE_NAMES
    from hsarm_core.validate import AccuracyTest, CalibrationTest

    src = spec.error_sources
    names = SOURCE_NAMES if src == "all" else () if src == "none" else tuple(src)
    cal = spec.calibration
    test = AccuracyTest(
        sources=names,
        cycles=spec.cycles,
        speeds=tuple(spec.speeds),
        centre=spec.centre_m,
        settle_band=spec.settle_band_mm * 1e-3,
        budget_cycles=spec.budget_cycles,
        calibration=None
        if cal is None
        else CalibrationTest(
            length_tolerance=cal.length_tolerance_mm * 1e-3,
            offset_tolerance=float(np.radians(cal.offset_tolerance_deg)),
            measurement_noise=cal.measurement_noise_mm * 1e-3,
            poses=cal.poses,
        ),
    )
    return test, test.closed_loop_runs


def _alternatives(run: _Run, chosen: hc.Arm) -> dict[str, Any]:
    """The chosen design validated with every alternative hardware set of the study."""
    out = {}
    for name, hardware in run.setup.alternatives.items():
        validation = _validate(run, chosen, hardware, label=name)
        out[name] = {"hardware": to_jsonable(_hardware_rows(hardware)), "validation": validation}
    return out


def _motion(
    run: _Run, chosen: hc.Arm, hardware: tuple[Any, ...], hw_key: Any = None
) -> dict[str, Any] | None:
    """The standard cycle of the chosen design (``motion.cycle``): time-optimal and
    thermally sustainable cycle times with its hardware (the study's, or the co-designed
    parts named by ``hw_key``) and the study's alternatives."""
    motion = run.spec.motion
    if motion is None or motion.cycle is None:
        return None
    from .motion import cycle_summary

    key = (
        hc.urdf_string(chosen),
        run.spec.hardware.model_dump()
        if hw_key is None
        else (run.spec.hardware.model_dump(), hw_key),
        {k: v.model_dump() for k, v in run.spec.hardware_alternatives.items()},
        _catalog_digest(),
        motion.model_dump(),
    )
    with run.progress.task("motion: standard cycle", 1) as advance:
        block, trace = run.cached(
            "motion:cycle",
            key,
            lambda: cycle_summary(chosen, hardware, motion, run.setup.alternatives),
            label="standard_cycle",
        )
        advance(1)
    if trace is not None:
        block["table"] = run.write_table(
            "motion_cycle.csv",
            trace,
            "the standard cycle of the chosen design, time-optimal under the hardware's "
            "envelope with its payload, sampled every 1 ms",
        )
    return block


def _codesign(
    run: _Run, results: dict[str, DesignResult], selected: str
) -> tuple[dict[str, Any], hc.Arm, tuple[Any, ...], tuple[Any, ...]]:
    """The ``codesign`` phase (:mod:`hsarm.codesign`): the engine through the executor,
    its tables, and the co-designed arm with its hardware (the arm validated and
    exported) and, with ``codesign.validate_cycle``, its cycle as a validation move."""
    from hsarm_core.hardware import apply_hardware, load_catalog

    from .codesign import codesign_hardware, codesign_summary, codesign_tables, run_codesign

    spec, setup = run.spec, run.setup
    cd = spec.codesign
    assert cd is not None and spec.motion is not None
    name = cd.mechanism or selected
    problem = setup.problems[name]
    optimum = results[name].parameters if results[name].success else None
    catalog = load_catalog()
    # the engine's map calls: about one bound per joint option, then batches of leaves
    total = sum(c.n_combinations for c in setup.codesign)
    key = (
        problem.fingerprint(),
        hc.urdf_string(setup.arm),
        spec.hardware.model_dump(),
        _catalog_digest(),
        cd.model_dump(),
        spec.motion.model_dump(),
        [c.as_dict() for c in setup.codesign],
        None if optimum is None else {k: float(v) for k, v in optimum.items()},
        None if spec.validation is None else spec.validation.model_dump(),
        spec.hardware.servo_period_ms,
    )
    requirement = _sizing_requirement(run, problem, optimum)
    with run.progress.task(f"codesign {name}", total) as advance:
        result, designs = run.cached(
            "codesign:result",
            key,
            lambda: run_codesign(
                spec, problem, setup.arm, catalog, setup.codesign, setup.hardware,
                run.mapper("codesign:candidate", advance), parameters=optimum,
                requirement=requirement,
            ),
            label=name,
        )  # fmt: skip
    block = codesign_summary(result, cd, name, setup.codesign, designs)
    hardware = codesign_hardware(result.codesign.options, cd.joints, setup.hardware, catalog)
    params = dict(result.codesign.parameters)
    if set(problem.variable_names) <= set(params):
        params = problem.parameters({k: params[k] for k in problem.variable_names})
    arm = designed_arm(setup.arm, problem, params)
    chosen = apply_hardware(arm, hardware)
    notes = {
        "codesign_designs.csv": "the sequential, the reference (summary.json "
        "codesign.references) and the co-designed drive trains: parts, gear ratio and the "
        "cycle's peak speed per co-designed joint, cycle times, moving mass",
        "codesign_checks.csv": "the engine's checks of the sequential, the reference and the "
        "co-designed design over the cycle (summary.json codesign.<design>.checks)",
        "codesign_candidates.csv": "every candidate design the engine evaluated through the "
        "executor: cycle and sustained cycle time, moving mass, parts and ratios",
    }
    tables = {}
    for tname, frame in codesign_tables(block, designs, cd.joints).items():
        tables[tname.removeprefix("codesign_").removesuffix(".csv")] = run.write_table(
            tname, frame, notes[tname]
        )
    block["tables"] = tables
    block["exported"] = {"arm.urdf": "the co-designed arm", "arm.mjcf": "the co-designed arm"}
    moves: tuple[Any, ...] = ()
    if cd.validate_cycle and spec.validation is not None and spec.validation.enabled:
        moves = (_cycle_move(run, chosen, hardware, getattr(result.codesign, "slowdown", 1.0)),)
    return block, chosen, hardware, moves


def _sizing_requirement(run: _Run, problem: Any, optimum: Any) -> Any:
    """The design requirement the co-design's sequential parts are sized for
    (:class:`design.sizing.SizingRequirement`): the study's validation moves as given
    (``validation.moves``, ``thesis`` = the source's; their profile at the arm's Table 6.1
    limits, never the time-optimal retiming, which needs the parts) on the sequential
    mechanism, with the validation's payload and duty cycle and the servo period. None
    (the engine's default, the source's moves) without a validation section or an
    optimum."""
    from design.sizing import SizingRequirement

    vspec = run.spec.validation
    if vspec is None or not vspec.enabled or optimum is None:
        return None
    arm = designed_arm(run.setup.arm, problem, optimum)
    given = (
        "the source's moves (validation.moves: thesis)"
        if vspec.moves == "thesis"
        else ("the study's validation moves")
    )
    return SizingRequirement(
        _given_moves(run, arm),
        payload_kg=vspec.payload_kg,
        dwell_s=vspec.duty_cycle.dwell_s,
        ambient_c=vspec.duty_cycle.ambient_c,
        dt=1e-3 * run.spec.hardware.servo_period_ms,
        description=f"{given} as given, at the arm's Table 6.1 speed and acceleration limits",
    )


def _cycle_move(run: _Run, arm: hc.Arm, hardware: tuple[Any, ...], slowdown: float = 1.0) -> Any:
    """The standard cycle on the co-designed arm, slowed by the engine's least passing
    factor, with its sustained dwell: a validation move (:func:`hsarm.codesign.cycle_move`)."""
    from .codesign import cycle_move

    return cycle_move(run.spec, arm, hardware, _joint_limits(run, arm), slowdown)


def _closed_loop_verdict(
    validation: dict[str, Any] | None, moves: tuple[Any, ...]
) -> dict[str, Any]:
    """Whether every closed-loop check of the co-designed arm passed (summary.json
    ``validation``), and which did not."""
    if validation is None:
        return {"validated": False, "passed": None, "failed_checks": [], "moves": []}
    failed = [
        f"{c['name']}" + (f" (joint {c['joint']})" if c.get("joint") else "")
        for c in validation.get("checks", [])
        if not c.get("passed")
    ]
    return {
        "validated": True,
        "passed": bool(validation.get("passed")),
        "failed_checks": failed,
        "moves": [m.name for m in moves],
    }


# --- the run --------------------------------------------------------------------------


def _versions() -> dict[str, str]:
    import casadi
    import cvxpy
    import scipy

    return {
        "hsarm": hc.__version__,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "casadi": casadi.__version__,
        "cvxpy": cvxpy.__version__,
        "pandas": pd.__version__,
    }


def _prepare_folder(out: Path, study: Path, resume: bool) -> None:
    summary, cases = out / SUMMARY, out / CASES
    if resume:
        if not cases.exists():
            raise StudyConfigError(f"{out}: nothing to resume (no {CASES}); run without --resume")
        copy = out / "study.yaml"
        if copy.exists() and copy.read_bytes() != study.read_bytes():
            raise StudyConfigError(
                f"{out}: the study file changed since this run started ({study} differs from {copy}); "
                "resume needs the same study, or run into a new folder"
            )
        return
    if out.exists() and not out.is_dir():
        raise StudyConfigError(f"{out}: exists and is not a folder; choose another --out")
    if out.exists() and any(out.iterdir()):
        what = "a finished run" if summary.exists() else "a run"
        raise StudyConfigError(
            f"{out}: already holds {what}; use --resume to continue it or --out to choose another folder"
        )
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".hsarm-write-test"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise StudyConfigError(
            f"{out}: cannot write the output folder ({exc.strerror or exc})"
        ) from None


def _recorded_cases(path: Path) -> int:
    if not path.exists():
        return 0
    con = sqlite3.connect(path)
    try:
        return int(con.execute("select count(*) from cases").fetchone()[0])
    except sqlite3.DatabaseError:
        return 0
    finally:
        con.close()


def _discard_if_nothing_recorded(out: Path, created: bool) -> None:
    """A run that failed before recording any result leaves nothing behind that would
    block the next run: the files it wrote go, and the folder if it made it. A run with
    recorded results keeps them (continue it with ``resume``)."""
    if _recorded_cases(out / CASES):
        return
    for name in ("study.yaml", CASES, f"{CASES}-wal", f"{CASES}-shm"):
        with contextlib.suppress(FileNotFoundError):
            (out / name).unlink()
    if created:
        with contextlib.suppress(OSError):
            out.rmdir()  # only if empty: nothing of anyone else's is removed


def _open_folder(out: Path, study: Path, resume: bool, executor: str) -> Executor:
    """Make the executor, then claim the output folder (a bad executor writes nothing)."""
    ex = make_executor(executor)
    try:
        _prepare_folder(out, study, resume)
    except BaseException:
        ex.close()
        raise
    if not (out / "study.yaml").exists():
        atomic_write_bytes(out / "study.yaml", study.read_bytes())
    return ex


def _claim_recorder(recorder: Recorder, out: Path, resume: bool, spec: Any, study: Path) -> None:
    recorded = recorder.meta().get("hsarm")
    if resume and recorded not in (None, hc.__version__):
        # the recorded tasks are pickled objects of the code that wrote them
        raise StudyConfigError(
            f"{out}: recorded by hsarm {recorded}, this is hsarm {hc.__version__}; "
            "a run resumes only with the version that started it (run into a new folder)"
        )
    recorder.set_meta(study=spec.name, study_sha256=study_hash(study), hsarm=hc.__version__)


def _select_and_export(run: _Run, results: dict[str, DesignResult]) -> tuple[Any, hc.Arm]:
    """Rank the mechanisms and hand the winner to the core (exported by :func:`_export`)."""
    rule = run.spec.selection.rule
    selection = select_mechanism(
        results, rule=rule if rule == "source" else dict(run.spec.selection.weights)
    )
    name = selection.selected
    chosen = designed_arm(run.setup.arm, run.setup.problems[name], results[name].parameters)
    _write_arm_geometry(run, name, results[name].parameters, chosen)
    return selection, chosen


def _export(run: _Run, chosen: hc.Arm) -> None:
    """Write the URDF / MJCF of the arm the run validates."""
    hc.export_urdf(chosen, run.out / "arm.urdf")
    try:
        hc.export_mjcf(chosen, run.out / "arm.mjcf")
    except hc.ModelError as exc:  # a drive MJCF cannot represent: said in summary.json
        run.export_notes["arm.mjcf"] = f"not written: {exc}"


def _write_arm_geometry(run: _Run, name: str, params: Any, arm: hc.Arm) -> None:
    """``tables/arm_geometry.json``: the chosen arm's bodies at its two poses (hsarm.arm_view)."""
    from .arm_view import ARM_GEOMETRY, arm_geometry_data

    data = arm_geometry_data(
        run.setup, run.setup.problems[name], {k: float(v) for k, v in params.items()}, arm
    )
    run.tables.mkdir(exist_ok=True)
    atomic_write_json(run.tables / ARM_GEOMETRY, data)


def _study_block(run: _Run, study: Path) -> dict[str, Any]:
    spec = run.spec
    return {
        "name": spec.name,
        "description": spec.description,
        "file": study.name,
        "sha256": study_hash(study),
        "seed": spec.seed,
        "arm": spec.arm,
        "workspace_points": next(iter(run.setup.problems.values())).workspace.n_points,
    }


def _run_phases(run: _Run, study: Path) -> dict[str, Any]:
    """Every phase of the run, in order; returns the summary (results only)."""
    with run.phase("design"):
        results = _design(run)
        socp = _socp(run)
    with run.phase("findings"):
        findings = _findings(run, results)
    with run.phase("pareto"):
        pareto = _pareto(run, results, findings)
    with run.phase("select"):
        selection, chosen = _select_and_export(run, results)
    hardware, hw_key, extra_moves = run.setup.hardware, None, ()
    codesign = None
    if run.setup.codesign:
        with run.phase("codesign"):
            codesign, chosen, hardware, extra_moves = _codesign(run, results, selection.selected)
            hw_key = codesign["codesign"]["drive_trains"]
    _export(run, chosen)
    with run.phase("validate"):
        validation = _validate(run, chosen, hardware, hw_key=hw_key, extra_moves=extra_moves)
        alternatives = _alternatives(run, chosen)
    with run.phase("motion"):
        motion = _motion(run, chosen, hardware, hw_key)
    if codesign is not None:
        codesign["closed_loop"] = _closed_loop_verdict(validation, extra_moves)
    with run.phase("tables"):
        _workspace_tables(run, results)
        _stiffness_table(run, results)
        run.write_table(
            "comparison.csv",
            selection.table.reset_index(),
            f"mechanisms ranked by the {selection.rule} rule",
        )
    problems = run.setup.problems
    summary = {
        "study": _study_block(run, study),
        "selected": selection.selected,
        "selection": to_jsonable(
            {
                "rule": selection.rule,
                "ranking": list(selection.ranking),
                "reasons": dict(selection.reasons),
                "feasible": bool(results[selection.selected].success),
            }
        ),
        "mechanisms": {
            n: {
                **_mechanism_summary(problems[n], results[n], socp.get(n)),
                **_arm_measures(run.setup, problems[n], results[n]),
            }
            for n in problems
        },
        "findings": {k: to_jsonable(v.to_dict()) for k, v in findings.items()},
        "pareto": pareto,
        "hardware": to_jsonable(_hardware_rows(hardware)),
        "validation": validation,
        "hardware_alternatives": alternatives,
        "tables": dict(sorted(run.table_notes.items())),
        "versions": _versions(),
    }
    if run.export_notes:
        summary["exports"] = dict(run.export_notes)
    if motion is not None:
        from .motion import MOTION_METADATA

        summary["motion"] = motion
    if codesign is not None:
        summary["codesign"] = to_jsonable(codesign)
    summary["metadata"] = {**_metadata(summary, problems, findings), **MEASURES_METADATA}
    if motion is not None:
        summary["metadata"]["motion"] = MOTION_METADATA
    if codesign is not None:
        from .codesign import CODESIGN_METADATA

        summary["metadata"]["codesign"] = CODESIGN_METADATA
    return _results_only(summary)


def run_study(
    study: Path,
    *,
    out_dir: Path | None = None,
    resume: bool = False,
    executor: str | None = None,
    quiet: bool = False,
    report: bool = True,
) -> dict[str, Any]:
    """Run a study and write its output folder; returns the summary (summary.json).

    The engine under :func:`hsarm.api.run_study` (which returns a results object) and
    the ``hsarm run`` command.

    Parameters
    ----------
    study : Path
        The study YAML file.
    out_dir : Path, optional
        Default ``runs/<study name>`` in the current directory.
    resume : bool
        Continue a run whose folder holds ``cases.sqlite``: recorded tasks are reused.
    executor : str, optional
        Overrides the study's executor (``local``, ``processes[:N]``, ``dask-local[:N]``,
        ``dask://HOST:PORT``).
    quiet : bool
        No progress bars.
    report : bool
        Build report.html and report.pdf.

    Raises
    ------
    StudyConfigError
        Bad study (one line per problem), an occupied folder without ``resume``, or a
        resume with a changed study file. Nothing is written in these cases.
    """
    t_start = time.perf_counter()
    study = Path(study)
    setup = prepare_study(study)
    out = Path(out_dir) if out_dir is not None else Path("runs") / setup.spec.name
    created = not out.exists()
    ex = _open_folder(out, study, resume, executor or setup.spec.executor)
    try:
        with (
            interrupt_guard(),
            Recorder(out / CASES) as recorder,
            ex,
            _Progress(quiet) as progress,
        ):
            _claim_recorder(recorder, out, resume, setup.spec, study)
            run = _Run(setup, out, recorder, ex, progress)
            summary = _run_phases(run, study)
            atomic_write_json(out / SUMMARY, summary)
            run_info = {
                "executor": ex.describe(),
                "resumed": resume,
                "phases_s": run.timings,
                "cases_reused": recorder.hits,
                "cases_run": recorder.misses,
            }
    except BaseException:
        if not resume:
            _discard_if_nothing_recorded(out, created)
        raise
    if report:
        t0 = time.perf_counter()
        from reports import build_report

        build_report(out)
        run_info["phases_s"]["report"] = round(time.perf_counter() - t0, 3)
    run_info["total_s"] = round(time.perf_counter() - t_start, 3)
    atomic_write_json(out / "run.json", run_info)
    summary["output_dir"] = str(out)
    return summary
