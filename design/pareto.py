"""Pareto fronts by epsilon-constraint sweeps (Haimes' method).

For two objectives x and y: solve the two single-objective problems (the anchors),
take the range of x between them, and for each epsilon in that range minimise y
subject to ``x <= epsilon`` (``x >= epsilon`` for a maximised objective such as
isotropy). With a third objective z the sweep is a grid over (x, z). Each point is a
full multi-start IPOPT solve (:func:`design.solvers.solve_ipopt`), mapped with the
caller's ``map_fn``; the rows are filtered for dominance afterwards.

A study optimises more objectives than the two a front shows. A front of y against x
alone lets every other objective go where it helps y (a front point may then beat the
study's optimum on both axes only by being heavier, say), so the optimum would lie off
its own front. ``hold`` bounds the other objectives by their values at that optimum
(epsilon-constraints, anchors included): the front is then the trade-off between x and y
at no cost in the rest, and a weighted-sum optimum lies on it (a point dominating it in
(x, y) with the rest no worse would dominate it in the full objective space).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from hsarm_core.errors import InfeasibleDesign, ModelError

from .objectives import OBJECTIVES, objective_spec
from .problem import DesignProblem, DesignResult, Objective
from .solvers import solve_ipopt

__all__ = ["non_dominated", "pareto_front", "solve_point"]


def solve_point(problem: DesignProblem, n_starts: int, seed: int) -> DesignResult:
    """One sweep point (a picklable task): multi-start IPOPT, starts run in this process."""
    return solve_ipopt(problem, n_starts=n_starts, seed=seed, socp_seed=False)


def _scale(problem: DesignProblem, name: str) -> float:
    for o in problem.objectives:
        if o.name == name:
            return o.scale
    return 1.0


def _single(problem: DesignProblem, name: str) -> DesignProblem:
    return problem.replace(objectives=(Objective(name, 1.0, _scale(problem, name)),))


def non_dominated(values: np.ndarray, senses: Sequence[str], valid: np.ndarray) -> np.ndarray:
    """Mask of the valid rows no other valid row dominates (``senses``: 'min' | 'max')."""
    v = np.where(np.array([s == "max" for s in senses]), -values, values)
    out = np.zeros(len(v), dtype=bool)
    for i in range(len(v)):
        if not valid[i]:
            continue
        others = v[valid]
        dominated = np.any(
            np.all(others <= v[i] + 1e-12, axis=1) & np.any(others < v[i] - 1e-9, axis=1)
        )
        out[i] = not dominated
    return out


def pareto_front(
    problem: DesignProblem,
    x_objective: str,
    y_objective: str,
    n_points: int = 11,
    *,
    z_objective: str | None = None,
    map_fn: Callable[..., Iterable[Any]] = map,
    seed: int = 0,
    n_starts: int = 4,
    hold: Mapping[str, float] | None = None,
    x_end: float | None = None,
) -> pd.DataFrame:
    """Epsilon-constraint Pareto front of ``y`` against ``x`` (and ``z``).

    Parameters
    ----------
    problem : DesignProblem
        Its objectives are replaced; its constraints and epsilon bounds are kept.
    x_objective, y_objective, z_objective : str
        Objective names (:data:`design.objectives.OBJECTIVES`); y is optimised,
        x (and z) are epsilon-constrained over the range between their anchors.
    n_points : int
        Points per swept axis (``n_points**2`` with z).
    map_fn : callable
        ``map_fn(solve_point, problems, n_starts, seeds)`` with builtin ``map`` semantics.
    hold : mapping of str to float, optional
        Other objectives held no worse than these values at every point (``<=`` for a
        minimised objective, ``>=`` for a maximised one), e.g. the study optimum's; see
        the module notes.
    x_end : float, optional
        Where the sweep of x ends (e.g. x at the study's optimum) instead of x at the
        y-anchor; the y-anchor is then not solved (for a y whose optimum alone is
        ill-posed, such as a worst-case decoupling with the mass free). Two-objective
        fronts only.

    Returns
    -------
    pandas.DataFrame
        One row per point: every parameter, every objective, ``epsilon_<x>``
        (and ``epsilon_<z>``), ``status``, ``success``, ``reason``, ``non_dominated``.

    Raises
    ------
    InfeasibleDesign
        If an anchor problem fails (the specification itself is infeasible).
    """
    names = [x_objective, y_objective] + ([z_objective] if z_objective else [])
    for n in names:
        objective_spec(n)
    if len(set(names)) != len(names):
        raise ModelError(f"pareto_front: objectives must differ, got {names}")
    if n_points < 2:
        raise ModelError(f"n_points: must be >= 2, got {n_points}")
    held = dict(hold or {})
    for n in held:
        objective_spec(n)
        if n in names:
            raise ModelError(f"pareto_front: hold: {n!r} is an axis of the front, not held")
    if x_end is not None and (z_objective or not math.isfinite(float(x_end))):
        raise ModelError(f"pareto_front: x_end needs a finite value and no z, got {x_end!r}")
    problem = problem.replace(epsilon={**problem.epsilon, **held})
    swept = [x_objective] + ([z_objective] if z_objective else [])
    ends = swept if x_end is not None else [*swept, y_objective]
    anchors = list(map_fn(solve_point, [_single(problem, n) for n in ends],
                          [n_starts] * len(ends), [seed] * len(ends)))  # fmt: skip
    for n, a in zip(ends, anchors, strict=True):
        if not a.success:
            raise InfeasibleDesign(f"pareto_front: the anchor 'optimise {n}' failed: {a.reason}")
    axes = []
    for n, a in zip(swept, anchors[: len(swept)], strict=True):
        own = a.objectives[n]
        other = float(x_end) if x_end is not None else anchors[-1].objectives[n]
        axes.append(
            np.linspace(own, other, n_points) if not math.isclose(own, other) else np.array([own])
        )
    grid = list(itertools.product(*axes))
    tasks = [
        problem.replace(
            objectives=(Objective(y_objective, 1.0, _scale(problem, y_objective)),),
            epsilon={**problem.epsilon, **dict(zip(swept, eps, strict=True))},
        )
        for eps in grid
    ]
    results = list(map_fn(solve_point, tasks, [n_starts] * len(tasks), [seed] * len(tasks)))
    rows = []
    for eps, r in zip(grid, results, strict=True):
        row: dict[str, Any] = dict(r.parameters)
        row.update(r.objectives)
        row.update({f"epsilon_{n}": float(e) for n, e in zip(swept, eps, strict=True)})
        row.update(status=r.status, success=r.success, reason=r.reason)
        rows.append(row)
    df = pd.DataFrame(rows)
    vals = df[names].to_numpy(dtype=float)
    df["non_dominated"] = non_dominated(
        vals, [OBJECTIVES[n].sense for n in names], df["success"].to_numpy()
    )
    return df
