"""``tables/arm_geometry.json``: the chosen design's bodies in 3-D at two poses (docs/output.md).

The geometry is :func:`hsarm_core.geometry.arm_geometry` of the chosen design's arm (the
one exported as ``arm.urdf`` / ``arm.mjcf``: :func:`design.handoff.designed_arm`) at

* ``reference``: the design drawing's configuration (``design.tables``: theta2 = 60 deg,
  the elbow at -90 deg, theta1 = 0), the wrist at the study's first wrist sample;
* ``worst_decoupling``: the pose of the chosen design's worst whole-arm decoupling
  ``|H12| / sqrt(H11 H22)`` ((2.2.4) on the whole arm: joints 2-3 of the arm's
  actuator-space mass matrix with wrist, tool, payload and rotors, :mod:`design.whole_arm`),
  searched over the study's workspace, wrist samples and payload samples: the maximum
  that ``summary.json`` ``mechanisms.<name>.whole_arm.decoupling_max`` reports.

The report reads the file and nothing else to draw the arm (reports.sections_arm_view).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from design.objectives import Evaluation
from design.problem import DesignProblem
from design.tables import DRAWING_ELBOW, DRAWING_THETA2
from hsarm_core import Arm
from hsarm_core.geometry import arm_geometry

from .resolve import StudySetup, whole_arm_of

__all__ = ["ARM_GEOMETRY", "arm_geometry_data", "worst_decoupling_pose"]

ARM_GEOMETRY = "arm_geometry.json"
"""The file name under ``tables/``."""


def worst_decoupling_pose(
    setup: StudySetup, problem: DesignProblem, params: dict[str, float]
) -> dict[str, Any]:
    """Where the whole arm's decoupling is worst: ``{"q_rad", "payload_kg", "decoupling"}``.

    The same evaluation as :func:`hsarm.arm_measures.whole_arm_block`; the pose is the
    arg-max over every payload sample, wrist sample and workspace point.
    """
    mech, ws = problem.mechanism, problem.workspace
    model = problem.whole_arm or whole_arm_of(setup.spec, mech, setup.arm)
    p = {k: v for k, v in problem.mechanism_parameters(params).items() if k != "m_tip"}
    ev = Evaluation(
        mech, p, ws, gear_ratios=problem.gear_ratios, rotor_inertias=problem.rotor_inertias,
        whole_arm=model,
    )  # fmt: skip
    best = (-1.0, 0, 0)
    for i, view in enumerate(ev.whole_arm_views):
        r = np.sqrt(np.asarray(view.ratio_squared(), dtype=float).ravel())
        j = int(np.argmax(r))
        if r[j] > best[0]:
            best = (float(r[j]), i, j)
    ratio, i, j = best
    n = ws.n_points
    point, wrist = j % n, j // n
    q = np.zeros(setup.arm.n_joints)
    q[0], q[1] = ws.theta1[point], ws.theta2[point]
    q[2] = float(mech.dh_from_elbow(ws.elbow[point]))
    q[3:6] = np.radians(model.wrist_deg[wrist])
    return {"q_rad": q, "payload_kg": float(model.payloads_kg[i]), "decoupling": ratio}


def arm_geometry_data(
    setup: StudySetup, problem: DesignProblem, params: dict[str, float], arm: Arm
) -> dict[str, Any]:
    """The content of ``tables/arm_geometry.json`` for the chosen design (module docstring)."""
    n = arm.n_joints
    ref = np.zeros(n)
    ref[1] = DRAWING_THETA2
    ref[2] = float(problem.mechanism.dh_from_elbow(DRAWING_ELBOW))
    ref[3:6] = np.radians(setup.spec.whole_arm.wrist_deg[0])
    worst = worst_decoupling_pose(setup, problem, params)
    geo = arm_geometry(arm, {"reference": ref, "worst_decoupling": worst["q_rad"]})
    d = round(math.degrees(DRAWING_THETA2), 6), round(math.degrees(DRAWING_ELBOW), 6)
    poses = [
        {
            "name": "reference",
            "label": f"reference pose (the design drawing's: theta2 = {d[0]:g} deg, "
            f"elbow {d[1]:g} deg)",
            "q_deg": [round(math.degrees(v), 6) for v in ref],
            "payload_kg": None,
            "decoupling": None,
        },
        {
            "name": "worst_decoupling",
            "label": "worst whole-arm decoupling |H12|/√(H11 H22) over the workspace, "
            "wrist and payload samples",
            "q_deg": [round(math.degrees(v), 6) for v in worst["q_rad"]],
            "payload_kg": worst["payload_kg"],
            "decoupling": round(worst["decoupling"], 12),
        },
    ]
    return {
        "mechanism": problem.mechanism.name,
        "arm": arm.name,
        "units": {"length": "m", "mass": "kg", "angle": "deg"},
        "total_mass_kg": round(arm.total_mass, 6),
        "poses": poses,
        "bodies": geo["bodies"],
        "skeleton": geo["skeleton"],
        "tool": geo["tool"],
        "lumped": geo["lumped"],
        "source": "hsarm_core.geometry.arm_geometry of the exported arm (design.handoff."
        "designed_arm); worst pose: hsarm.arm_view.worst_decoupling_pose",
    }
