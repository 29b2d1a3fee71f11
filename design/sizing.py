"""Sequential sizing of the drive train: the parts chosen for the design requirement
before any cycle exists (issue 13's sequential baseline).

In sequential practice the drive train is sized *before* the trajectory of an
application exists: for the design requirement, here the source's moves at the
source's speed and acceleration limits (Table 6.1 of docs/source.md §6.4; by default
:func:`hsarm_core.validate.thesis_moves`, or a study's validation moves) with its
payload, at the source's 1:100 ratio (``CodesignSettings.sequential_ratios``). The parts
are the smallest that pass every check on those moves; only then is the standard cycle
[adept-cycle]_ timed time-optimally with them (:func:`design.codesign.codesign`).

**The sizing objective** (:data:`SIZING_OBJECTIVE`): per joint the least motor +
harmonic-drive mass (the catalogue's ``mass_kg``; a part without one ranks after every
part with one), ties broken by the motor-side inertia (rotor + wave generator), then by
the amplifier's continuous current (the smaller amplifier), then by the names. Whether a
mass is the maker's value or an estimate is read from the catalogue's sources and
reported (:attr:`SizingResult.mass_sources`).

**The checks** are those of :func:`design.codesign.joint_checks` (motor peak and RMS
torque and speed, the drive's peak, momentary, average torque and input speeds, the D/A
command span, the amplifier's peak current, voltage, continuous current and kind, the
winding temperature) on each move's *planned* trace: the move sampled every servo period,
the joint torques by Newton-Euler (2.2.2) on the arm carrying the payload without
reflected inertia, the drive train adding ``N^2 J`` on the actuator diagonal (docs/source.md
§2.2), the motor torque through the gear's efficiency and friction
(:func:`hsarm_core.motion.envelope.motor_torque_at`), each move repeated back to back
with the requirement's dwell holding its end point (the validation's duty cycle,
:class:`hsarm_core.validate.DutyCycle`). An option passes if every check passes on every
move (no tolerance). The closed-loop validation of the chosen parts is separate
(``tests/test_sizing.py`` runs :func:`hsarm_core.validate.validate_design` on them).

**Exact, and why.** With the reflected inertia diagonal in actuator coordinates, joint
``k``'s planned torques, speeds, currents and voltages depend only on joint ``k``'s drive
train, and so do its checks; the objective is a sum over joints (lexicographic sums of
mass and inertia). So the best combination is the best option of each joint on its own:
the options of a joint are taken in the objective's order and the first one that passes
is that joint's optimum (nothing lighter passes). ``tests/test_sizing.py`` checks the
result against brute-force enumeration of every combination, each evaluated on the whole
arm with its hardware applied.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hsarm_core.arm import Arm
from hsarm_core.dynamics import inverse_dynamics, joint_to_actuator
from hsarm_core.errors import ModelError
from hsarm_core.hardware import JointHardware
from hsarm_core.motion.envelope import motor_torque_at

from .codesign import CodesignSettings, JointOption, joint_checks, joint_options

__all__ = [
    "SIZING_OBJECTIVE",
    "MoveTerms",
    "SizingRequirement",
    "SizingResult",
    "move_terms",
    "option_checks",
    "size_parts",
    "sizing_key",
]

#: The sequential sizing's objective, in words (summary.json and the report quote it).
SIZING_OBJECTIVE = (
    "per joint the least motor + harmonic-drive mass (catalogue mass_kg; a part without "
    "one ranks after every part with one), ties by the motor-side inertia (rotor + wave "
    "generator), then by the amplifier's continuous current, then by the names"
)


@dataclass(frozen=True)
class SizingRequirement:
    """The design requirement the sequential parts are sized for.

    Parameters
    ----------
    moves : sequence
        Named trajectories in DH joint coordinates: objects with ``name`` and
        ``trajectory`` (:class:`hsarm_core.validate.Move`) or ``(name, Trajectory)``.
    payload_kg : float
        At the tool [kg].
    dwell_s : float
        Rest holding each move's end point before it repeats [s] (the validation's duty
        cycle; 0: back to back).
    ambient_c : float
        Ambient of the motors [C].
    dt : float
        Sample period of the planned trace [s] (the servo period).
    description : str
        What the moves are (reported).
    """

    moves: tuple[Any, ...]
    payload_kg: float = 1.0
    dwell_s: float = 0.0
    ambient_c: float = 40.0
    dt: float = 1e-3
    description: str = ""

    def __post_init__(self) -> None:
        moves = []
        for i, m in enumerate(self.moves):
            if isinstance(m, tuple) and len(m) == 2:
                name, traj = m
            else:
                name, traj = getattr(m, "name", None), getattr(m, "trajectory", None)
            if not isinstance(name, str) or not hasattr(traj, "evaluate"):
                raise ModelError(
                    f"sizing.moves[{i}]: expected a Move or (name, Trajectory), got "
                    f"{type(m).__name__}"
                )
            moves.append((name, traj))
        if not moves:
            raise ModelError("sizing.moves: expected at least one move to size the parts for")
        object.__setattr__(self, "moves", tuple(moves))
        for key in ("payload_kg", "dwell_s"):
            v = getattr(self, key)
            if not (math.isfinite(v) and v >= 0):
                raise ModelError(f"sizing.{key}: expected a finite value >= 0, got {v!r}")
        if not (math.isfinite(self.dt) and self.dt > 0):
            raise ModelError(f"sizing.dt: expected a positive sample period [s], got {self.dt!r}")
        if not math.isfinite(self.ambient_c):
            raise ModelError(f"sizing.ambient_c: expected a finite value, got {self.ambient_c!r}")


@dataclass(frozen=True, eq=False)
class MoveTerms:
    """One move's planned trace without the drive train, actuator coordinates:
    ``act`` the actuator torques of the arm with the payload and no reflected inertia
    (M, n), ``phid``/``phidd`` the actuator speeds and accelerations, ``hold`` the
    torques holding the end point."""

    name: str
    act: np.ndarray
    phid: np.ndarray
    phidd: np.ndarray
    hold: np.ndarray


def move_terms(arm: Arm, requirement: SizingRequirement) -> tuple[MoveTerms, ...]:
    """Each move sampled every ``dt`` over its duration (as the validation's duty cycle
    counts rows), its actuator torques by one batched Newton-Euler call (2.2.2) on the arm
    carrying the payload with the rotor inertias set to zero."""

    req = requirement
    carried = arm.with_payload(req.payload_kg) if req.payload_kg > 0 else arm
    bare = carried.without_rotors()
    zero = joint_to_actuator(arm, np.zeros(arm.n_joints))
    out = []
    for name, traj in req.moves:
        if getattr(traj, "n_joints", arm.n_joints) != arm.n_joints:
            raise ModelError(f"sizing.moves ({name}): expected {arm.n_joints} joints")
        m = max(1, round(traj.duration / req.dt))
        q, qd, qdd = traj.evaluate(req.dt * np.arange(m))
        act = inverse_dynamics(bare, q, qd, qdd, coordinates="actuator")
        q_end = np.asarray(traj.q_end, dtype=float)
        hold = inverse_dynamics(
            bare, q_end, np.zeros_like(q_end), np.zeros_like(q_end), coordinates="actuator"
        )
        out.append(
            MoveTerms(
                name,
                np.atleast_2d(act),
                joint_to_actuator(arm, qd) - zero,
                joint_to_actuator(arm, qdd) - zero,
                np.asarray(hold, dtype=float).ravel(),
            )
        )
    return tuple(out)


def _hardware(catalog: Any, base: JointHardware, option: JointOption) -> JointHardware:
    return JointHardware(
        motor=catalog.motor(option.motor),
        drive=catalog.harmonic_drive(option.harmonic_drive),
        sensor=catalog.sensor(option.sensor) if option.sensor else base.sensor,
        amplifier=catalog.amplifier(option.amplifier),
        dac=base.dac,
    )


def option_checks(
    j: int,
    h: JointHardware,
    terms: Sequence[MoveTerms],
    requirement: SizingRequirement,
) -> list[dict[str, Any]]:
    """Joint ``j``'s (0-based) checks with hardware ``h`` on every move: per check the
    move where it has the least margin (``move`` names it)."""
    req = requirement
    D, N = h.reflected_inertia, h.ratio
    n_d = round(req.dwell_s / req.dt)
    worst: dict[str, dict[str, Any]] = {}
    for mt in terms:
        act = mt.act[:, j] + D * mt.phidd[:, j]
        w = N * mt.phid[:, j]
        tm = motor_torque_at(h, act, w)
        cur = h.motor.current(tm)
        volt = h.motor.voltage(cur, w)
        hold_m = float(motor_torque_at(h, mt.hold[j], 0.0))
        for c in joint_checks(
            j + 1, h, tm, mt.act[:, j], w, cur, volt, hold_m, float(mt.hold[j]), n_d, req.dt,
            req.ambient_c,
        ):  # fmt: skip
            prev = worst.get(c["name"])
            if prev is None or _ratio(c) > _ratio(prev):
                worst[c["name"]] = {**c, "move": mt.name}
    return list(worst.values())


def _ratio(c: Mapping[str, Any]) -> float:
    v, lim = float(c["value"]), float(c["limit"])
    if not math.isfinite(v):
        return math.inf
    if lim == 0:
        return 0.0 if v <= 0 else math.inf
    return v / lim


def _mass(part: Any) -> float | None:
    m = getattr(part, "mass", None)
    return None if m is None else float(m)


def sizing_key(catalog: Any, option: JointOption) -> tuple[Any, ...]:
    """The sizing objective's order of one option (:data:`SIZING_OBJECTIVE`): unknown
    mass last, then the motor + drive mass, the motor-side inertia, the amplifier's
    continuous current, the names."""
    mo, d, a = (
        catalog.motor(option.motor),
        catalog.harmonic_drive(option.harmonic_drive),
        catalog.amplifier(option.amplifier),
    )
    mm, md = _mass(mo), _mass(d)
    known = mm is not None and md is not None
    return (
        0 if known else 1,
        (mm or 0.0) + (md or 0.0),
        mo.rotor_inertia + d.wave_generator_inertia,
        a.continuous_current,
        option.motor,
        option.harmonic_drive,
        option.amplifier,
    )


def _mass_source(part: Any) -> dict[str, Any]:
    m = _mass(part)
    src = str(getattr(part, "sources", {}).get("mass", "")) if m is not None else ""
    return {
        "name": part.name,
        "mass_kg": m,
        "estimate": m is None or src.strip().lower().startswith("estimate"),
        "source": src or "no mass in the catalogue",
    }


@dataclass(frozen=True)
class SizingResult:
    """The sequential parts and how they were chosen."""

    options: tuple[JointOption, ...]
    joints: tuple[int, ...]
    masses_kg: tuple[float | None, ...]
    motor_side_inertia: tuple[float, ...]
    checks: tuple[Mapping[str, Any], ...]
    n_options: tuple[int, ...]
    n_evaluated: tuple[int, ...]
    moves: tuple[str, ...]
    mass_sources: tuple[Mapping[str, Any], ...]
    requirement: str = ""
    ratios: tuple[float, ...] = (100.0,)
    payload_kg: float = 1.0

    @property
    def passed(self) -> bool:
        return all(bool(c["passed"]) for c in self.checks)

    @property
    def total_mass_kg(self) -> float | None:
        if any(m is None for m in self.masses_kg):
            return None
        return float(sum(m for m in self.masses_kg if m is not None))

    def to_summary(self) -> dict[str, Any]:
        """summary.json's ``codesign.sequential.sizing`` (docs/output.md)."""

        def num(v: Any) -> float | None:
            return None if v is None or not math.isfinite(float(v)) else float(v)

        return {
            "requirement": self.requirement,
            "moves": list(self.moves),
            "payload_kg": float(self.payload_kg),
            "ratios": [float(r) for r in self.ratios],
            "objective": SIZING_OBJECTIVE,
            "method": (
                "per joint, the options in the objective's order, the first passing every "
                "check on every move; exact because a joint's planned checks depend only on "
                "its own drive train (reflected inertia diagonal in actuator coordinates) "
                "and the objective is a sum over joints"
            ),
            "parts": [
                {
                    "joint": j + 1,
                    "motor": o.motor,
                    "harmonic_drive": o.harmonic_drive,
                    "amplifier": o.amplifier,
                    "gear_ratio": float(o.gear_ratio),
                    "motor_drive_mass_kg": num(m),
                    "motor_side_inertia_kg_m2": float(J),
                    "mass_sources": dict(s),
                    "options": int(n),
                    "evaluated": int(e),
                }
                for j, o, m, J, s, n, e in zip(
                    self.joints,
                    self.options,
                    self.masses_kg,
                    self.motor_side_inertia,
                    self.mass_sources,
                    self.n_options,
                    self.n_evaluated,
                    strict=True,
                )
            ],
            "total_mass_kg": num(self.total_mass_kg),
            "passed": self.passed,
            "checks": [
                {k: (num(v) if k in ("value", "limit") else v) for k, v in c.items()}
                for c in self.checks
            ],
        }


def size_parts(
    arm: Arm,
    catalog: Any,
    settings: CodesignSettings,
    base_hardware: Sequence[JointHardware],
    requirement: SizingRequirement,
    *,
    options: Sequence[Sequence[JointOption]] | None = None,
) -> SizingResult:
    """The sequential parts: per chosen joint the first option, in the sizing objective's
    order (:func:`sizing_key`), that passes every check on every move of ``requirement``.

    Parameters
    ----------
    arm : Arm
        The sequential mechanism, built (its joint limits made the moves).
    catalog : hsarm_core.hardware.Catalog
    settings : CodesignSettings
        ``joints`` and the candidate parts; the ratios are ``sequential_ratios``.
    base_hardware : sequence of JointHardware
        Sensors and D/A of each joint.
    requirement : SizingRequirement
    options : per chosen joint a sequence of JointOption, optional
        Default :func:`design.codesign.joint_options` at ``settings.sequential_ratios``.

    Raises
    ------
    ModelError
        One line naming the joint and the check that binds when no option of a joint
        passes.
    """
    hw = tuple(base_hardware)
    if len(hw) != arm.n_joints:
        raise ModelError(f"base_hardware: expected {arm.n_joints} JointHardware, got {len(hw)}")
    J = len(settings.joints)
    if options is None:
        per_joint = [
            joint_options(catalog, settings, settings.sequential_ratios, jp) for jp in range(J)
        ]
    else:
        per_joint = [list(o) for o in options]
        if len(per_joint) != J:
            raise ModelError(
                f"options: expected one list per chosen joint ({J}), got {len(per_joint)}"
            )
    terms = move_terms(arm, requirement)
    chosen, masses, inertias, checks, n_opts, n_eval, sources = [], [], [], [], [], [], []
    for jp, j in enumerate(settings.joints):
        ranked = sorted(per_joint[jp], key=lambda o: sizing_key(catalog, o))
        if not ranked:
            raise ModelError(f"sequential sizing: joint {j + 1} has no candidate drive train")
        closest: tuple[float, JointOption, Mapping[str, Any]] | None = None
        pick = None
        for k, o in enumerate(ranked, start=1):
            h = _hardware(catalog, hw[j], o)
            cs = option_checks(j, h, terms, requirement)
            failed = [c for c in cs if not c["passed"]]
            if not failed:
                pick = (o, h, cs, k)
                break
            worst = max(failed, key=_ratio)
            if closest is None or (len(failed), _ratio(worst)) < closest[0]:
                closest = ((len(failed), _ratio(worst)), o, worst)
        if pick is None:
            assert closest is not None
            _, o, c = closest
            raise ModelError(
                f"sequential sizing: no candidate drive train of joint {j + 1} passes every "
                f"check on the requirement's moves ({', '.join(requirement_names(requirement))}); "
                f"the closest ({o.motor}, {o.harmonic_drive}, {o.amplifier}) fails "
                f"{c['name']} on move {c['move']}: {float(c['value']):.4g} > "
                f"{float(c['limit']):.4g} {c['unit']}"
            )
        o, h, cs, k = pick
        mo, d = catalog.motor(o.motor), catalog.harmonic_drive(o.harmonic_drive)
        mm, md = _mass(mo), _mass(d)
        chosen.append(o)
        masses.append(None if mm is None or md is None else mm + md)
        inertias.append(h.motor_side_inertia)
        checks.extend(cs)
        n_opts.append(len(ranked))
        n_eval.append(k)
        sources.append({"motor": _mass_source(mo), "harmonic_drive": _mass_source(d)})
    return SizingResult(
        options=tuple(chosen),
        joints=tuple(settings.joints),
        masses_kg=tuple(masses),
        motor_side_inertia=tuple(inertias),
        checks=tuple(checks),
        n_options=tuple(n_opts),
        n_evaluated=tuple(n_eval),
        moves=requirement_names(requirement),
        mass_sources=tuple(sources),
        requirement=requirement.description,
        ratios=tuple(float(r) for r in settings.sequential_ratios),
        payload_kg=requirement.payload_kg,
    )


def requirement_names(requirement: SizingRequirement) -> tuple[str, ...]:
    """The names of the requirement's moves."""
    return tuple(name for name, _ in requirement.moves)
