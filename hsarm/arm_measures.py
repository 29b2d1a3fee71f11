"""The whole-arm and stiffness blocks of a mechanism's optimum in ``summary.json``.

``mechanisms.<name>.whole_arm`` (docs/output.md): the designed arm's joints 2-3 inertia
with its wrist, tool, payload and rotors (:mod:`design.whole_arm`), per payload sample
of the study's ``whole_arm.payload_range_kg``. ``mechanisms.<name>.stiffness``: the
designed arm's static tip deflection and first natural frequency
(:mod:`hsarm_core.stiffness`), the harmonic drives by their three-slope curves
(``HarmonicDrive.deflection``; tangent stiffness at the static torque), the links
rigid (a lumped link has no section), worst over the workspace at the largest payload.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from design.handoff import design_to_arm
from design.objectives import Evaluation, whole_arm_measures
from design.problem import DesignProblem
from hsarm_core import stiffness as stf

from .resolve import StudySetup, whole_arm_of

__all__ = [
    "MEASURES_METADATA",
    "DecouplingCost",
    "decoupling_cost",
    "stiffness_block",
    "whole_arm_block",
    "workspace_q",
]

MEASURES_METADATA: dict[str, dict[str, dict[str, str]]] = {
    "whole_arm": {
        "payload_kg": {"unit": "kg", "label": "payload at the tool"},
        "decoupling_max": {"unit": "-", "sense": "min", "equation": "(2.2.4) on the whole arm",
                           "label": "whole arm: max |H12|/√(H11 H22)"},
        "invariance": {"unit": "-", "sense": "min", "equation": "(2.2.3) on the whole arm",
                       "label": "whole arm: variation of H"},
        "isotropy_min": {"unit": "-", "sense": "max", "equation": "(2.4.3) on the whole arm",
                         "label": "whole arm: min minor/major axis"},
    },
    "stiffness": {
        "tip_deflection_mm": {"unit": "mm", "sense": "min", "label": "static tool deflection",
                              "equation": "hsarm_core.stiffness.static_deflection"},
        "first_natural_frequency_hz": {"unit": "Hz", "sense": "max",
                                       "label": "first natural frequency",
                                       "equation": "hsarm_core.stiffness.first_natural_frequency"},
        "payload_kg": {"unit": "kg", "label": "payload the stiffness is evaluated with"},
    },
}  # fmt: skip
"""What the keys of the two blocks are (``metadata.whole_arm``, ``metadata.stiffness``)."""


def workspace_q(setup: StudySetup, problem: DesignProblem) -> np.ndarray:
    """DH joint angles [rad], shape (N, n), of the problem's workspace at the first wrist sample."""
    ws, mech = problem.workspace, problem.mechanism
    n = setup.arm.n_joints
    q = np.zeros((ws.n_points, n))
    q[:, 0], q[:, 1] = ws.theta1, ws.theta2
    q[:, 2] = mech.dh_from_elbow(ws.elbow)
    q[:, 3:6] = np.radians(setup.spec.whole_arm.wrist_deg[0])
    return q


def whole_arm_block(
    setup: StudySetup, problem: DesignProblem, params: dict[str, float]
) -> dict[str, list[float]]:
    """``{"payload_kg", "decoupling_max", "invariance", "isotropy_min"}`` lists (module docstring)."""
    model = problem.whole_arm or whole_arm_of(setup.spec, problem.mechanism, setup.arm)
    p = {k: v for k, v in problem.mechanism_parameters(params).items() if k != "m_tip"}
    ev = Evaluation(
        problem.mechanism, p, problem.workspace, gear_ratios=problem.gear_ratios,
        rotor_inertias=problem.rotor_inertias, whole_arm=model,
    )  # fmt: skip
    return whole_arm_measures(ev)


def stiffness_block(
    setup: StudySetup, problem: DesignProblem, params: dict[str, float]
) -> dict[str, Any]:
    """``{"tip_deflection_mm", "first_natural_frequency_hz"}`` (module docstring)."""
    arm = design_to_arm(setup.arm, problem.mechanism, problem.mechanism_parameters(params))
    springs = [h.drive.deflection for h in setup.hardware]
    w = setup.spec.whole_arm
    payload, com = float(w.payload_range_kg[1]), w.payload_com_in_tool_m
    qs = workspace_q(setup, problem)
    sag = stf.static_deflections(arm, qs, springs, payload=payload, payload_com=com).magnitudes.max()
    f = stf.first_natural_frequency(arm, qs, springs, payload=payload, payload_com=com)
    return {
        "tip_deflection_mm": float(sag) * 1e3,
        "first_natural_frequency_hz": float(f.frequency),
        "payload_kg": payload,
    }


@dataclass(frozen=True)
class DecouplingCost:
    """A finding: the three designs of :func:`decoupling_cost` (``to_dict`` for summary.json)."""

    data: dict[str, Any]
    problems: dict[str, DesignProblem]

    def to_dict(self) -> dict[str, Any]:
        return dict(self.data)


def decoupling_cost(
    setup: StudySetup, name: str, result: Any, *, n_starts: int, seed: int, options: Any = None
) -> DecouplingCost:
    """What whole-arm decoupling costs: the mechanism designed three ways, compared.

    ``whole_arm``: the study's design (whole-arm view). ``source``: the same problem with
    the source's view instead (the drive links alone decoupled to the study's tolerance,
    (2.5.1)-(2.5.3); whole-arm objectives replaced by their source counterparts).
    ``none``: no decoupling bound and no decoupling objective. For each: success, moving
    mass [kg], whole-arm motor-side inertia [kg m^2], the whole arm's worst decoupling.
    """
    from design.objectives import Decoupling
    from design.problem import Objective
    from design.solvers import solve_ipopt

    problem = setup.problems[name]
    tol = setup.spec.constraints.decoupling_tolerance or 0.0
    keep = tuple(c for c in problem.constraints if not isinstance(c, Decoupling))
    swap = {
        "whole_arm_decoupling_mean": "decoupling_mean",
        "whole_arm_decoupling_max": "decoupling_max",
    }
    src_obj = tuple(
        Objective(swap.get(o.name, o.name), o.weight, o.scale) for o in problem.objectives
    )
    none_obj = tuple(o for o in problem.objectives if "decoupling" not in o.name)
    variants = {
        "source": problem.replace(constraints=(*keep, Decoupling(tol=tol)), objectives=src_obj),
        "none": problem.replace(constraints=keep, objectives=none_obj),
    }
    out: dict[str, Any] = {"mechanism": name}
    rows = {"whole_arm": result}
    for key, pb in variants.items():
        rows[key] = solve_ipopt(pb, n_starts=n_starts, seed=seed, options=options)
    for key, r in rows.items():
        ev = problem.evaluate(dict(r.parameters)) if r.parameters else None
        o = ev["objectives"] if ev else {}
        out[key] = {
            "success": bool(r.success),
            "moving_mass_kg": o.get("moving_mass"),
            "whole_arm_reflected_inertia_kgm2": o.get("whole_arm_reflected_inertia"),
            "whole_arm_decoupling_max": o.get("whole_arm_decoupling_max"),
            "decoupling_max": o.get("decoupling_max"),
        }
    return DecouplingCost(out, dict(variants))
