"""From a validated study to the objects that run it: arm, hardware, design problems.

The study schema (:mod:`hsarm.study`) checks shapes, types and ranges; this module
resolves the names a study refers to (the arm, catalogue parts, mechanisms and their
parameters) and converts to SI. Every problem it finds is reported with the study
file's line, like the schema's: ``studies/x.yaml:23 hardware.joints[0].motor: unknown
motor 'kollmorgen_b102' (known: ...)``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import hsarm_core as hc
from design.arm_frequency import ArmFrequencyModel, arm_frequency_model
from design.link_members import SECTION_SIZES, MemberLink
from design.mechanisms import QUANTITY_UNITS, Mechanism, get_mechanism, load_mechanism
from design.objectives import (
    OBJECTIVES,
    CounterweightLimit,
    Decoupling,
    ForearmComForward,
    LengthClosure,
    NaturalFrequencyLimit,
    Reach,
    Workspace,
)
from design.problem import DesignProblem, Objective, Variable
from design.whole_arm import WholeArmModel, payload_samples, whole_arm_model
from hsarm_core.errors import CatalogError, HsarmError, ModelError, StudyConfigError
from hsarm_core.hardware import (
    JointHardware,
    amplifier_from_dict,
    apply_hardware,
    dac_from_dict,
    harmonic_drive_from_dict,
    load_catalog,
    motor_constants_at_joint,
    motor_from_dict,
    sensor_from_dict,
)
from hsarm_core.materials import available_materials
from hsarm_core.members import MountedPart
from hsarm_core.units import same_dimension
from hsarm_core.validate.reference import THESIS_MOVE_NAMES

from .study import HardwareSpec, StudySpec, load_study_with_lines, size_problems
from .yaml_lines import line_of

__all__ = ["StudySetup", "build_hardware", "build_problem", "prepare_study"]

_PART_KINDS = (
    ("motor", "motor", motor_from_dict),
    ("harmonic_drive", "harmonic_drive", harmonic_drive_from_dict),
    ("sensor", "sensor", sensor_from_dict),
    ("amplifier", "amplifier", amplifier_from_dict),
    ("dac", "dac", dac_from_dict),
)


@dataclass(frozen=True)
class StudySetup:
    """Everything a study run needs, resolved and in SI units.

    Attributes
    ----------
    spec : StudySpec
    path : Path
        The study file.
    base_arm : hsarm_core.Arm
        The arm of the study without drive hardware (as loaded).
    hardware : tuple of JointHardware
        One per joint.
    alternatives : dict of str to tuple of JointHardware
        The study's other hardware sets (``hardware_alternatives``).
    arm : hsarm_core.Arm
        ``base_arm`` with the hardware's gear ratios and rotor inertias.
    mechanisms : dict of str to Mechanism
        The enabled mechanisms.
    problems : dict of str to DesignProblem
    codesign : tuple of hsarm.codesign.JointCandidates
        The candidate parts of each co-designed joint (``codesign``; empty without it).
    """

    spec: StudySpec
    path: Path
    base_arm: hc.Arm
    hardware: tuple[JointHardware, ...]
    alternatives: dict[str, tuple[JointHardware, ...]]
    arm: hc.Arm
    mechanisms: dict[str, Mechanism]
    problems: dict[str, DesignProblem]
    codesign: tuple[Any, ...] = ()


class _Problems:
    """Collects one-line problems with the study file's line numbers."""

    def __init__(self, source: str, lines: Mapping[tuple[Any, ...], int]):
        self.source = source
        self.lines = lines
        self.items: list[str] = []

    def add(self, loc: Sequence[Any], message: str) -> None:
        path = ""
        for p in loc:
            path += f"[{p}]" if isinstance(p, int) else ("." if path else "") + str(p)
        self.items.append(f"{self.source}:{line_of(self.lines, loc)} {path}: {message}")

    def raise_if_any(self) -> None:
        if self.items:
            raise StudyConfigError(self.items)


def _strip_field(message: str) -> str:
    """A core error names its own field first (``field: message``); keep the message."""
    head, sep, rest = message.partition(": ")
    return rest if sep and " " not in head else message


def build_hardware(
    hardware: HardwareSpec,
    problems: _Problems | None = None,
    *,
    loc: tuple[Any, ...] = ("hardware",),
) -> tuple[JointHardware, ...]:
    """Joint hardware from catalogue names or inline entries (``loc``: where in the study)."""
    own = problems is None
    problems = problems or _Problems("<study>", {})
    catalog = load_catalog()
    joints = []
    for j, js in enumerate(hardware.joints):
        parts: dict[str, Any] = {}
        for field, kind, from_dict in _PART_KINDS:
            value = getattr(js, field)
            where = (*loc, "joints", j, field)
            try:
                if isinstance(value, str):
                    parts[field] = getattr(catalog, kind)(value)
                else:
                    name = str(value.get("name", f"joint{j + 1}_{field}"))
                    data = {k: v for k, v in value.items() if k != "name"}
                    parts[field] = from_dict(name, data)
            except CatalogError as exc:
                problems.add(where, _strip_field(str(exc)))
        if len(parts) == len(_PART_KINDS):
            joints.append(
                JointHardware(
                    motor=parts["motor"],
                    drive=parts["harmonic_drive"],
                    sensor=parts["sensor"],
                    amplifier=parts["amplifier"],
                    dac=parts["dac"],
                )
            )
    if own:
        problems.raise_if_any()
    return tuple(joints)


def _load_arm(spec: StudySpec, study_path: Path, problems: _Problems) -> hc.Arm | None:
    ref = spec.arm
    candidate = (study_path.parent / ref) if ref.endswith((".yaml", ".yml")) else Path(ref)
    try:
        return hc.load_arm(candidate if candidate.suffix else ref)
    except ModelError as exc:
        problems.add(("arm",), str(exc).removeprefix("arm: "))
        return None


def _mechanism(name: str, mspec: Any, study_path: Path, problems: _Problems) -> Mechanism | None:
    try:
        if mspec.definition:
            return load_mechanism(study_path.parent / mspec.definition)
        return get_mechanism(name)
    except (ModelError, OSError) as exc:
        problems.add(("mechanisms", name), str(exc))
        return None


_UNIT_EXAMPLES = {
    "mass": "kg, g",
    "length": "m, cm, mm",
    "offset": "m, cm, mm",
    "inertia": "kg m^2, kg cm^2, g cm^2",
}


def _kind_of_unit(unit: str) -> str:
    """``'a mass'``, ``'a length'``, ``'an inertia'`` or what else a unit measures."""
    for quantity in ("mass", "length", "inertia"):
        if same_dimension(unit, QUANTITY_UNITS[quantity]):
            return _article(quantity)
    return "not a mass, length or inertia"


def _article(word: str) -> str:
    return f"{'an' if word[0] in 'aeiou' else 'a'} {word}"


def _check_parameters(name: str, mspec: Any, mech: Mechanism, problems: _Problems) -> None:
    """Every named parameter is the mechanism's, in a unit of its quantity (the link spec's)."""
    known = set(mech.parameter_names) | set(mech.optional_parameter_names)
    for group in ("variables", "fixed"):
        for pname, value in getattr(mspec, group).items():
            loc = ("mechanisms", name, group, pname)
            if pname not in known:
                problems.add(
                    loc,
                    f"not a parameter of {mech.name} (known: {', '.join(mech.parameter_names)})",
                )
                continue
            info = mech.parameter_info(pname)
            if not same_dimension(value.unit, info.unit):
                problems.add(
                    loc,
                    f"unit {value.unit!r} is {_kind_of_unit(value.unit)}, {pname} is "
                    f"{_article(info.quantity)} ({_UNIT_EXAMPLES[info.quantity]}, ...)",
                )
                continue
            # every value and bound in its physical domain, before anything is built
            si = value.si()
            named = ("lower", "upper", "initial") if group == "variables" else ("value",)
            for key, v in zip(named, si if isinstance(si, tuple) else (si,), strict=True):
                why = "" if v is None else info.domain_problem(v)
                if why:
                    problems.add((*loc, key), f"{pname}: {why}")


def _check_members(name: str, mspec: Any, mech: Mechanism, problems: _Problems) -> None:
    """Member links: a link of the mechanism, a known material, its section's sizes in a
    length unit, a wall at most half the section, parts within the link, no lumped m/g/I."""
    lumped = set(mspec.variables) | set(mspec.fixed)
    for lid, ms in mspec.members.items():
        loc = ("mechanisms", name, "members", lid)
        if lid not in {lk.id for lk in mech.links}:
            problems.add(loc, f"no link {lid!r} in {mech.name} (links: {', '.join(lk.id for lk in mech.links)})")  # fmt: skip
            continue
        lk = mech.link(lid)
        for n in (lk.mass, lk.offset, lk.inertia):
            if n in lumped:
                grp = "variables" if n in mspec.variables else "fixed"
                problems.add(("mechanisms", name, grp, n),
                             f"follows from link {lid}'s member (members.{lid}): remove it")  # fmt: skip
        if ms.material not in available_materials():
            problems.add((*loc, "material"), f"unknown material {ms.material!r} "
                         f"(known: {', '.join(available_materials())})")  # fmt: skip
        need = SECTION_SIZES[ms.section]
        given = {**ms.variables, **ms.fixed}
        for g in ("variables", "fixed"):
            for k, v in getattr(ms, g).items():
                if k not in need:
                    problems.add((*loc, g, k), f"not a size of a {ms.section} section (sizes: {', '.join(need)})")  # fmt: skip
                elif not same_dimension(v.unit, "m"):
                    problems.add((*loc, g, k), f"unit {v.unit!r} is {_kind_of_unit(v.unit)}, {k} is a length (m, mm, ...)")  # fmt: skip
        missing = [k for k in need if k not in given]
        if missing:
            problems.add(loc, f"missing section size {missing[0]!r} (neither fixed nor a variable)")
            continue
        if any(k not in need or not same_dimension(v.unit, "m") for k, v in given.items()):
            continue

        lo = {k: v.si() if k in ms.fixed else v.si()[0] for k, v in given.items()}
        hi = {k: v.si() if k in ms.fixed else v.si()[1] for k, v in given.items()}
        for k in need:
            if k != "wall" and lo["wall"] > 0.5 * hi[k] * (1 + 1e-12):
                grp = "fixed" if "wall" in ms.fixed else "variables"
                problems.add((*loc, grp, "wall"), f"wall {lo['wall'] * 1e3:g} mm thicker than "
                             f"half the section's {k} ({hi[k] * 1e3:g} mm at most)")  # fmt: skip


def build_problem(
    spec: StudySpec,
    name: str,
    mechanism: Mechanism,
    hardware: Sequence[JointHardware],
    *,
    payload_kg: float | None = None,
    arm: hc.Arm | None = None,
) -> DesignProblem:
    """The design problem of one mechanism of the study (SI units).

    Joints 1-3's hardware gives the motor constants k at the joints (2.3.1) for the
    power objective (2.3.3), the gear ratios and the motor-side inertias. ``arm`` (the
    study's arm with its hardware) gives the whole-arm model when the study uses the
    whole-arm view (an objective or ``constraints.decoupling_view: whole_arm``).
    """
    mspec = spec.mechanisms[name]
    variables = []
    for pname, b in mspec.variables.items():
        lo, hi, x0 = b.si()
        variables.append(Variable(pname, lo, hi, initial=x0, unit=mechanism.parameter_unit(pname)))
    fixed = {k: v.si() for k, v in mspec.fixed.items()}
    radii: dict[str, float] = {}
    if mspec.inertia_scales_with_mass:
        # I = m rho^2 with rho from the given inertia and the mass's initial value.
        for lk in mechanism.links:
            if lk.inertia not in fixed:
                continue
            m0 = fixed.get(lk.mass)
            if m0 is None:
                var = next((v for v in variables if v.name == lk.mass), None)
                m0 = None if var is None else var.start
            if m0:
                radii[lk.id] = math.sqrt(fixed.pop(lk.inertia) / m0)
    cons: list[Any] = []
    c = spec.constraints
    if c.decoupling_tolerance is not None:
        cons.append(Decoupling(tol=c.decoupling_tolerance, view=c.decoupling_view))
    if c.natural_frequency_min_hz is not None:
        if c.natural_frequency_modes == "joints_2_3":
            k = tuple(float(hardware[j].drive.stiffness(0.0)) for j in (1, 2))
            cons.append(NaturalFrequencyLimit(c.natural_frequency_min_hz, k, "joints_2_3"))
        else:
            cons.append(
                NaturalFrequencyLimit(c.natural_frequency_min_hz, modes=c.natural_frequency_modes)
            )
    if c.forearm_com_min_m is not None:
        cons.append(ForearmComForward(c.forearm_com_min_m))
    if c.parallelogram_closure and mechanism.closures:
        cons.append(LengthClosure())
    r = c.reach
    if r is not None:
        cons.append(
            Reach(
                points_m=np.asarray(r.points_m, float) if r.points_m else None,
                radius_min_m=r.radius_min_m,
                radius_max_m=r.radius_max_m,
                margin_m=r.margin_m,
            )
        )
    members = []
    for lid, ms in mspec.members.items():
        ml = MemberLink(
            lid, ms.section, ms.material,
            tuple(MountedPart(m.name, m.mass_kg, m.position_m, source="study") for m in ms.mounted),
        )  # fmt: skip
        members.append(ml)
        for size, pname in ml.size_parameters.items():
            if size in ms.fixed:
                fixed[pname] = ms.fixed[size].si()
            else:
                lo, hi, x0 = ms.variables[size].si()
                variables.append(Variable(pname, lo, hi, initial=x0, unit="m"))
    for cw in mspec.counterweights:
        lk = mechanism.link(cw.link)
        variables.append(Variable(lk.counterweight_mass, 0.0, cw.max_mass_kg, unit="kg"))
        variables.append(Variable(lk.counterweight_distance, 0.0, cw.max_distance_m, unit="m"))
        cons.append(CounterweightLimit(lk.id, cw.max_mass_kg, cw.max_distance_m))
    t1, t2, t3 = spec.workspace.grid_rad()
    hw = tuple(hardware[:3])
    problem = DesignProblem(
        mechanism=mechanism,
        variables=tuple(variables),
        fixed=fixed,
        workspace=Workspace.from_dh(np.array(t1), np.array(t2), np.array(t3)),
        motor_constants=motor_constants_at_joint(hw),
        objectives=tuple(Objective(o.name, o.weight, o.scale or 1.0) for o in spec.objectives),
        epsilon=dict(c.epsilon),
        constraints=tuple(cons),
        gear_ratios=np.array([h.ratio for h in hw]),
        rotor_inertias=np.array([h.motor_side_inertia for h in hw]),
        payload_kg=c.payload_kg if payload_kg is None else payload_kg,
        wrist_mass_kg=c.wrist_mass_kg,
        gyration_radii=radii,
        name=f"{spec.name}_{name}",
        whole_arm=whole_arm_of(spec, mechanism, arm) if uses_whole_arm(spec) and arm else None,
        members=tuple(members),
    )
    if any(isinstance(x, NaturalFrequencyLimit) and x.modes != "joints_2_3" for x in cons):
        if arm is None:
            raise ModelError("natural_frequency: the all-joint constraint needs the study's arm")
        problem = problem.replace(arm_frequency=arm_frequency_of(spec, problem, arm, hardware))
    return problem


def arm_frequency_of(
    spec: StudySpec, problem: DesignProblem, arm: hc.Arm, hardware: Sequence[JointHardware]
) -> ArmFrequencyModel:
    """The all-joint frequency model of a problem: the summary's stiffness model
    (``hsarm.arm_measures.stiffness_block``): every drive at K1, the largest payload of
    ``whole_arm.payload_range_kg``, every wrist sample."""
    w = spec.whole_arm
    return arm_frequency_model(
        arm, problem, stiffness=[float(h.drive.stiffness(0.0)) for h in hardware],
        payload_kg=float(w.payload_range_kg[1]), payload_com=w.payload_com_in_tool_m,
        wrist_deg=w.wrist_deg,
    )  # fmt: skip


def _check_cycle(spec: StudySpec, base: hc.Arm, problems: _Problems) -> None:
    """The standard cycle's placement is reachable on the study's arm (IK along its path)."""
    cycle = spec.motion.cycle if spec.motion is not None else None
    if cycle is None:
        return
    from hsarm_core.motion import standard_cycle_path

    try:
        standard_cycle_path(
            base, cycle.start_m, cycle.direction, 1e-3 * cycle.corner_radius_mm,
            corner_blend=cycle.corner_blend,
        )  # fmt: skip
    except ModelError as exc:
        problems.add(("motion", "cycle", "start_m"), _strip_field(str(exc)))


def _codesign_candidates(
    spec: StudySpec, hardware: Sequence[JointHardware], problems: _Problems
) -> tuple[Any, ...]:
    """The co-design's candidate parts per joint (:func:`hsarm.codesign.resolve_candidates`);
    its mechanism must be enabled."""
    cd = spec.codesign
    if cd is None or not cd.enabled:
        return ()
    from .codesign import resolve_candidates, study_catalog

    if cd.mechanism is not None and not spec.mechanisms[cd.mechanism].enabled:
        problems.add(("codesign", "mechanism"), f"mechanism {cd.mechanism!r} is disabled")
    if len(hardware) != len(spec.hardware.joints):
        return ()  # a joint's parts are already reported
    return resolve_candidates(spec, study_catalog(load_catalog(), hardware), problems.add)


def uses_whole_arm(spec: StudySpec) -> bool:
    """Whether a study's problems need the whole-arm model (its objectives or constraint)."""
    names = [o.name for o in spec.objectives] + list(spec.constraints.epsilon)
    return spec.constraints.decoupling_view == "whole_arm" or any(
        OBJECTIVES[n].view == "whole_arm" for n in names
    )


def whole_arm_of(spec: StudySpec, mechanism: Mechanism, arm: hc.Arm) -> WholeArmModel:
    """The study's whole-arm model of a mechanism (``whole_arm`` section, SI)."""
    w = spec.whole_arm
    return whole_arm_model(
        arm, mechanism, payload_samples(*w.payload_range_kg, w.n_payloads), w.wrist_deg,
        w.payload_com_in_tool_m,
    )  # fmt: skip


def prepare_study(path: str | Path) -> StudySetup:
    """Load, validate and resolve a study file.

    Raises
    ------
    StudyConfigError
        One line per problem (schema and references), with the study file's lines.
    """
    path = Path(path)
    spec, lines = load_study_with_lines(path)
    problems = _Problems(str(path), lines)
    base = _load_arm(spec, path, problems)
    for loc, message in size_problems(spec, len(THESIS_MOVE_NAMES)):  # before anything is built
        problems.add(loc, message)
    hardware = build_hardware(spec.hardware, problems)
    alternatives = {
        name: build_hardware(hw, problems, loc=("hardware_alternatives", name))
        for name, hw in spec.hardware_alternatives.items()
    }
    if base is not None and len(spec.hardware.joints) != base.n_joints:
        problems.add(
            ("hardware", "joints"),
            f"expected {base.n_joints} joints (one per joint of arm {base.name!r}), got {len(spec.hardware.joints)}",
        )
    mechanisms: dict[str, Mechanism] = {}
    for name, mspec in spec.mechanisms.items():
        if not mspec.enabled:
            continue
        mech = _mechanism(name, mspec, path, problems)
        if mech is None:
            continue
        _check_parameters(name, mspec, mech, problems)
        _check_members(name, mspec, mech, problems)
        for i, cw in enumerate(mspec.counterweights):
            if cw.link not in {lk.id for lk in mech.links}:
                problems.add(
                    ("mechanisms", name, "counterweights", i, "link"),
                    f"no link {cw.link!r} in {mech.name} (links: {', '.join(lk.id for lk in mech.links)})",
                )
        mechanisms[name] = mech
    if not mechanisms and not problems.items:
        problems.add(("mechanisms",), "no mechanism is enabled")
    for i, p in enumerate(spec.pareto):
        if p.mechanism in spec.mechanisms and not spec.mechanisms[p.mechanism].enabled:
            problems.add(("pareto", i, "mechanism"), f"mechanism {p.mechanism!r} is disabled")
    if base is not None and spec.validation is not None and isinstance(spec.validation.moves, list):
        lo, hi = np.degrees(base.lower), np.degrees(base.upper)
        for i, mv in enumerate(spec.validation.moves):
            for key in ("from_deg", "to_deg"):
                vals = np.asarray(getattr(mv, key), float)
                if vals.shape != lo.shape:
                    continue
                bad = np.flatnonzero((vals < lo - 1e-9) | (vals > hi + 1e-9))
                if bad.size:
                    j = int(bad[0])
                    problems.add(
                        ("validation", "moves", i, key, j),
                        f"joint {j + 1} angle {vals[j]:g} deg outside its limits [{lo[j]:g}, {hi[j]:g}] deg",
                    )
    if base is not None:
        _check_cycle(spec, base, problems)
    candidates = _codesign_candidates(spec, hardware, problems)
    problems.raise_if_any()
    assert base is not None
    arm = apply_hardware(base, hardware)
    built: dict[str, DesignProblem] = {}
    for name, mech in mechanisms.items():
        try:
            built[name] = build_problem(spec, name, mech, hardware, arm=arm)
        except HsarmError as exc:
            problems.add(("mechanisms", name), str(exc))
    problems.raise_if_any()
    return StudySetup(spec, path, base, hardware, alternatives, arm, mechanisms, built, candidates)
