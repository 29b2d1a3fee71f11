"""The whole-arm and stiffness blocks of a mechanism's optimum in ``summary.json``.

``mechanisms.<name>.whole_arm`` (docs/output.md): the designed arm's joints 2-3 inertia
with its wrist, tool, payload and rotors (:mod:`design.whole_arm`), per payload sample
of the study's ``whole_arm.payload_range_kg``. ``mechanisms.<name>.stiffness``: the
designed arm's static tip deflection and first natural frequency
(:mod:`hsarm_core.stiffness`), the harmonic drives by their three-slope curves
(``HarmonicDrive.deflection``: the deflection under the static torque; the frequency at
the curve's softest slope K1, the model of the optimiser's all-joint constraint,
:mod:`design.arm_frequency`), the member links compliant (:func:`member_links`; a lumped
link has no section and is rigid), worst over the workspace and wrist samples at the
largest payload; ``tables/stiffness_breakdown.csv``
splits its tip deflection by source (:func:`stiffness_breakdown`). The findings of a
whole-arm study: what whole-arm decoupling costs (:func:`decoupling_cost`) and the
six-bar against the five-bar at equal moving mass (:func:`six_vs_five_equal_mass`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from design.arm_frequency import sample_configurations
from design.handoff import designed_arm
from design.link_members import member_springs
from design.objectives import Evaluation, whole_arm_measures
from design.problem import DesignProblem
from hsarm_core import stiffness as stf

from .resolve import StudySetup, whole_arm_of

__all__ = [
    "MEASURES_METADATA",
    "DecouplingCost",
    "decoupling_cost",
    "member_links",
    "six_vs_five_equal_mass",
    "stiffness_block",
    "stiffness_breakdown",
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
                                       "equation": "hsarm_core.stiffness.first_natural_frequency, "
                                                   "every joint, drives at K1"},
        "payload_kg": {"unit": "kg", "label": "payload the stiffness is evaluated with"},
        "first_mode_energy_share": {"unit": "-", "label": "each joint's share of the first "
                                    "mode's strain energy (joints 1-6): which drives bind"},
        "first_mode_q_deg": {"unit": "deg", "label": "the configuration of the first mode (DH)"},
        "requirement": {"unit": "-", "label": "the study's frequency bound and the all-mode "
                        "verdict: modes, min_hz, design_bound_hz, all_modes_first_hz, "
                        "all_modes_met, binding_joint, base_k1_nm_per_rad, "
                        "base_k1_needed_nm_per_rad (docs/output.md)"},
    },
}  # fmt: skip
"""What the keys of the two blocks are (``metadata.whole_arm``, ``metadata.stiffness``)."""


def workspace_q(setup: StudySetup, problem: DesignProblem) -> np.ndarray:
    """DH joint angles [rad], shape (K N, n): the problem's workspace at every wrist sample
    (:func:`design.arm_frequency.sample_configurations`, the constraint's samples)."""
    return sample_configurations(
        problem.workspace, problem.mechanism, setup.arm.n_joints, setup.spec.whole_arm.wrist_deg
    )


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


def member_links(problem: DesignProblem, params: dict[str, float]) -> tuple[list[stf.Link], str]:
    """The compliant links of a design (:func:`design.link_members.member_springs`).

    The same map the optimiser's natural-frequency constraint uses. Returns the links
    and a sentence saying which parts are rigid (links given lumped, no section).
    """
    links, rigid = member_springs(problem.mechanism, problem.members, {**problem.fixed, **params})
    note = (
        f"links {', '.join(rigid)} rigid (given lumped, no section)"
        if rigid
        else "every link compliant"
    )
    return links, note


@dataclass(frozen=True)
class _StiffnessCase:
    arm: Any
    springs: list[Any]
    links: list[stf.Link]
    payload: float
    com: Any
    qs: np.ndarray
    note: str

    def deflections(self) -> stf.StaticDeflections:
        return stf.static_deflections(
            self.arm, self.qs, self.springs, links=self.links, payload=self.payload,
            payload_com=self.com,
        )  # fmt: skip

    def frequency(self, springs: list[Any] | None = None) -> stf.FirstNaturalFrequency:
        """Every drive at its softest slope K1 (``drive_torque='zero'``): the model of the
        optimiser's all-joint constraint (:mod:`design.arm_frequency` says why).
        ``springs``: other joint stiffnesses (``inf``: rigid) in place of the drives'."""
        return stf.first_natural_frequency(
            self.arm, self.qs, self.springs if springs is None else springs, links=self.links,
            payload=self.payload, payload_com=self.com, drive_torque="zero",
        )  # fmt: skip


def _case(setup: StudySetup, problem: DesignProblem, params: dict[str, float]) -> _StiffnessCase:
    arm = designed_arm(setup.arm, problem, params)
    w = setup.spec.whole_arm
    links, note = member_links(problem, params)
    return _StiffnessCase(
        arm, [h.drive.deflection for h in setup.hardware], links, float(w.payload_range_kg[1]),
        w.payload_com_in_tool_m, workspace_q(setup, problem), note,
    )  # fmt: skip


def stiffness_block(
    setup: StudySetup, problem: DesignProblem, params: dict[str, float]
) -> dict[str, Any]:
    """``{"tip_deflection_mm", "first_natural_frequency_hz", "payload_kg"}`` (module docstring)."""
    case = _case(setup, problem, params)
    sag = case.deflections().magnitudes.max()
    f = case.frequency()
    share = _energy_share(case, f)
    out: dict[str, Any] = {
        "tip_deflection_mm": float(sag) * 1e3,
        "first_natural_frequency_hz": float(f.frequency),
        "payload_kg": case.payload,
        "first_mode_energy_share": share,
        "first_mode_q_deg": [float(v) for v in np.degrees(f.q)],
    }
    c = setup.spec.constraints
    if c.natural_frequency_min_hz is not None:
        out["requirement"] = _requirement(
            case, setup, float(c.natural_frequency_min_hz), c.natural_frequency_modes,
            float(f.frequency), share,
        )  # fmt: skip
    return out


MET_RTOL = 1e-6
"""Relative tolerance of ``all_modes_met`` (the solver meets a bound to its tolerance)."""


def _requirement(
    case: _StiffnessCase, setup: StudySetup, fmin: float, modes: str, f_all: float,
    share: list[float],
) -> dict[str, Any]:  # fmt: skip
    """The study's frequency bound beside the all-mode verdict (docs/output.md).

    ``design_bound_hz``: the figure the optimiser's bound sees, computed here from the
    designed arm (independently of :mod:`design.arm_frequency`): ``'all'`` the all-mode
    figure, ``'without_base'`` joint 1 rigid, ``'joints_2_3'`` joints 1 and 4-6 rigid.
    ``base_k1_needed_nm_per_rad`` (None when the bound is met): the joint-1 drive
    stiffness at which the all-mode first mode reaches ``min_hz`` by Rayleigh's quotient
    with its mode shape held, ``w^2 = v^T K v / v^T M v``: scaling joint 1's stiffness by
    ``a`` scales its share ``s1`` of the strain energy, so ``a = ((min_hz / f_all)^2 -
    (1 - s1)) / s1`` and the figure is ``a K1`` (``K1 (min_hz / f_all)^2`` when the base
    carries all the energy; joint 1 carries no link, so its drive is its spring). It is
    what the base mode needs; with the design unchanged the exact root is far higher
    when the other modes sit on the bound (freeing joint 1 lowers every frequency,
    Rayleigh's theorem of constraint, so a finite base stiffness pulls a mode at the
    bound below it), so a designer takes that drive and designs again with ``modes: all``.
    """
    inf = math.inf
    if modes == "all":
        bound = f_all
    elif modes == "without_base":
        bound = float(case.frequency([inf, *case.springs[1:]]).frequency)
    else:
        keep = {1, 2}
        bound = float(
            case.frequency([s if j in keep else inf for j, s in enumerate(case.springs)]).frequency
        )
    k1 = float(setup.hardware[0].drive.stiffness(0.0))
    met = f_all >= fmin * (1.0 - MET_RTOL)
    s1 = float(share[0])
    needed = None
    if not met and s1 > 0.0:
        needed = k1 * ((fmin / f_all) ** 2 - (1.0 - s1)) / s1
    return {
        "modes": modes,
        "min_hz": fmin,
        "design_bound_hz": bound,
        "all_modes_first_hz": f_all,
        "all_modes_met": bool(met),
        "binding_joint": int(np.argmax(share)) + 1,
        "base_k1_nm_per_rad": k1,
        "base_k1_needed_nm_per_rad": needed,
    }


def _energy_share(case: _StiffnessCase, f: stf.FirstNaturalFrequency) -> list[float]:
    """Each joint's share of the first mode's strain energy ``k_j v_j^2 / v^T K v``: the
    drives (and the links they carry) whose compliance sets the mode."""
    k = stf.natural_frequencies(
        case.arm, f.q, case.springs, links=case.links, payload=case.payload,
        payload_com=case.com, drive_torque="zero",
    ).stiffness  # fmt: skip
    e = np.where(np.isfinite(k), k, 0.0) * f.mode_shape**2
    return [float(v) for v in e / e.sum()]


def stiffness_breakdown(
    setup: StudySetup, problem: DesignProblem, params: dict[str, float], mechanism: str
) -> pd.DataFrame:
    """The tip deflection at its worst configuration, one row per source (drive or link).

    Columns: ``mechanism``, ``source`` (``joint 2 drive (<part>)``, a link beam's member
    name or a coupler-path group), ``kind`` (``drive torsion``, ``link bending``,
    ``coupler path``), ``actuator`` (1-based joint), ``dx_m``, ``dy_m``, ``dz_m`` (its
    part of the tool translation [m]), ``magnitude_mm``, ``along_total_mm`` (its
    projection on the total deflection's direction: these add up to the total),
    ``share`` (``along_total / total``), ``theta2_deg``, ``theta3_deg`` (the worst
    configuration, DH), ``payload_kg``; a last row ``total``. The parts add exactly
    (the deflection is linear in the actuator rotations, hsarm_core.stiffness).
    """
    case = _case(setup, problem, params)
    sd = case.deflections()
    k = sd.worst
    total = sd.tool_displacement[k]
    mag = float(np.linalg.norm(total))
    u = total / mag if mag > 0 else np.zeros(3)
    rows = []
    for j, h in enumerate(setup.hardware):
        rows.append((f"joint {j + 1} drive ({h.drive.name})", "drive torsion", j + 1,
                     sd.per_drive[k, j]))  # fmt: skip
    for i, (lb, name) in enumerate(zip(_terms_kinds(case.links), sd.link_names, strict=True)):
        rows.append((name, lb[0], lb[1] + 1, sd.per_link[k, i]))
    rows.append(("total", "total", 0, total))
    q = sd.q[k]
    return pd.DataFrame(
        [
            {
                "mechanism": mechanism, "source": src, "kind": kind, "actuator": act,
                "dx_m": v[0], "dy_m": v[1], "dz_m": v[2],
                "magnitude_mm": float(np.linalg.norm(v)) * 1e3,
                "along_total_mm": float(v @ u) * 1e3,
                "share": float(v @ u) / mag if mag > 0 else 0.0,
                "theta2_deg": float(np.degrees(q[1])), "theta3_deg": float(np.degrees(q[2])),
                "payload_kg": case.payload, "rigid": case.note,
            }
            for src, kind, act, v in rows
        ]
    )  # fmt: skip


def _terms_kinds(links: list[stf.Link]) -> list[tuple[str, int]]:
    """``(kind, actuator)`` of each term of ``StaticDeflections.per_link`` (its order)."""
    out: list[tuple[str, int]] = []
    seen: set[int] = set()
    for lb in links:
        if isinstance(lb, stf.LinkBeam):
            out.append(("link bending", lb.actuator))
        elif lb.actuator not in seen:
            seen.add(lb.actuator)
            out.append(("coupler path", lb.actuator))
    return out


@dataclass(frozen=True)
class DecouplingCost:
    """A finding: the three designs of :func:`decoupling_cost` (``to_dict`` for summary.json)."""

    data: dict[str, Any]
    problems: dict[str, DesignProblem]
    objectives: dict[str, dict[str, float]] = field(default_factory=dict)
    """Every objective of each of the three designs (not in summary.json's finding)."""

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
    objectives: dict[str, dict[str, float]] = {}
    rows = {"whole_arm": result}
    for key, pb in variants.items():
        rows[key] = solve_ipopt(pb, n_starts=n_starts, seed=seed, options=options)
    for key, r in rows.items():
        ev = problem.evaluate(dict(r.parameters)) if r.parameters else None
        o = ev["objectives"] if ev else {}
        if r.success and ev:
            objectives[key] = {k: float(v) for k, v in o.items()}
        out[key] = {
            "success": bool(r.success),
            "moving_mass_kg": o.get("moving_mass"),
            "whole_arm_reflected_inertia_kgm2": o.get("whole_arm_reflected_inertia"),
            "whole_arm_decoupling_max": o.get("whole_arm_decoupling_max"),
            "decoupling_max": o.get("decoupling_max"),
        }
    return DecouplingCost(out, dict(variants), objectives)


@dataclass(frozen=True)
class EqualMassStiffness:
    """A finding: the six-bar against the five-bar at equal moving mass (``to_dict``)."""

    data: dict[str, Any]
    problems: dict[str, DesignProblem] = field(default_factory=dict)
    parameters: dict[str, dict[str, float]] = field(default_factory=dict)
    """The parameters the designs were evaluated at (``five_bar``, ``six_bar``)."""

    def to_dict(self) -> dict[str, Any]:
        return dict(self.data)


EQUAL_MASS_METHOD = (
    "The six-bar built from the five-bar's optimum: the same lengths, upper arm, crank, "
    "forearm, mounted parts and counterweight; its two couplers (links 4 and 6) of the "
    "five-bar coupler's outer diameter, each with the wall that gives half the five-bar "
    "coupler's cross-section (the same coupler mass in total), so the moving mass is the "
    "five-bar's; link 6 pivoted at the study's l6p. Both evaluated as the stiffness block "
    "(drives by their three-slope curves, member links as Euler-Bernoulli beams, each "
    "coupler path's lever bending and stretch; worst over the workspace, largest payload). "
    "The six-bar so built is not decoupled (link 6 adds -m6 l6p g6 to H12, (2.5.3)); the "
    "crank's extension behind the shoulder that carries link 6 has no mass of its own in the "
    "member model, and its lever has the crank's section."
)


def _half_area_wall(outer: float, wall: float) -> float:
    """The wall of a round tube of outer diameter ``outer`` with half the area of ``wall``'s."""
    area = 0.25 * np.pi * (outer**2 - (outer - 2.0 * wall) ** 2)
    return float((outer - np.sqrt(outer**2 - 2.0 * area / np.pi)) / 2.0)


def _equal_mass_six_bar(
    five: DesignProblem, six: DesignProblem, p5: dict[str, float]
) -> tuple[DesignProblem, dict[str, float]] | str:
    """The six-bar problem and parameters of :data:`EQUAL_MASS_METHOD`, or why not."""
    kinds = {ml.link: ml.section for ml in six.members}
    if set(kinds) != {"2", "3", "4", "5", "6"} or set(kinds.values()) != {"round"}:
        return "needs every six-bar link as a round tube member"
    if {ml.link for ml in five.members} != {"2", "3", "4", "5"}:
        return "needs every five-bar link as a member"
    derived = {n for lk in six.mechanism.links for n in (lk.mass, lk.offset, lk.inertia)}
    names = set(six.fixed) | set(six.variable_names)
    values = {**six.fixed, **{v.name: float(v.start) for v in six.variables}}
    values.update({k: float(v) for k, v in p5.items() if k in names and k not in derived})
    wall = _half_area_wall(p5["outer_diameter_4"], p5["wall_4"])
    values.update(outer_diameter_6=p5["outer_diameter_4"], wall_4=wall, wall_6=wall)
    problem = six.replace(fixed={k: values[k] for k in six.fixed})
    return problem, {
        k: float(v)
        for k, v in problem.parameters({n: values[n] for n in six.variable_names}).items()
    }


def six_vs_five_equal_mass(setup: StudySetup, results: dict[str, Any]) -> EqualMassStiffness | None:
    """The source's "the six-bar is stiffer" (docs/source.md §3(e)) quantified at equal mass.

    None unless the study designs both drives with member links and the five-bar's design
    succeeded; the construction is :data:`EQUAL_MASS_METHOD`.
    """
    probs = setup.problems
    if not {"five_bar", "six_bar"} <= set(probs) or not probs["six_bar"].members:
        return None
    r5 = results.get("five_bar")
    if r5 is None or not r5.success or not r5.parameters:
        return None
    p5 = {k: float(v) for k, v in r5.parameters.items()}
    built = _equal_mass_six_bar(probs["five_bar"], probs["six_bar"], p5)
    if isinstance(built, str):
        return EqualMassStiffness({"method": EQUAL_MASS_METHOD, "skipped": built})
    six, p6 = built
    out: dict[str, Any] = {"description": EQUAL_MASS_METHOD}
    for name, pb, p in (("five_bar", probs["five_bar"], p5), ("six_bar", six, p6)):
        st = stiffness_block(setup, pb, p)
        bd = stiffness_breakdown(setup, pb, p, name)
        out[name] = {
            "moving_mass_kg": float(pb.evaluate(p)["objectives"]["moving_mass"]),
            "tip_deflection_mm": st["tip_deflection_mm"],
            "first_natural_frequency_hz": st["first_natural_frequency_hz"],
            "coupler_paths_mm": float(bd.loc[bd["kind"] == "coupler path", "along_total_mm"].sum()),
            "coupler_wall_mm": p["wall_4"] * 1e3,
            "coupler_outer_diameter_mm": p["outer_diameter_4"] * 1e3,
        }
    f, s = out["five_bar"], out["six_bar"]
    out["ratio_six_to_five"] = {
        "tip_deflection": s["tip_deflection_mm"] / f["tip_deflection_mm"],
        "first_natural_frequency": s["first_natural_frequency_hz"]
        / f["first_natural_frequency_hz"],
    }
    out["payload_kg"] = float(setup.spec.whole_arm.payload_range_kg[1])
    return EqualMassStiffness(out, {"six_bar_equal_mass": six}, {"five_bar": p5, "six_bar": p6})
