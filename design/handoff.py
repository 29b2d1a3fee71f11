"""Hand-off: a design's parameters put into a 3-D arm model (``hsarm_core.Arm``).

The base arm is a PUMA-like arm in the thesis's DH convention (Table 4.1, docs/source.md §5.1):
frame ``link2`` turns with the upper arm (x2 along it), ``link3`` with the forearm
(the forearm along -y3), DH row 3's ``a`` is the upper-arm length and row 4's ``d``
the forearm length. :func:`design_to_arm` returns a copy in which

* the DH rows carry the design's upper-arm and forearm lengths;
* the bodies found by ``role`` (``upper_arm``, ``crank``, ``coupler``, ``forearm``)
  carry the design's mass, centre-of-mass offset along the link and inertia; a
  mechanism link with no body in the base arm (the six-bar's link 6) becomes a new
  drive frame and body; base bodies of drive roles the mechanism lacks (a two-link
  has no crank or coupler) are dropped; a counterweight becomes a point-mass body
  ``<link>_counterweight`` at ``rc`` behind the pivot;
* a link given as a member (:mod:`design.link_members`, ``members=``) becomes the
  member's separate bodies instead: its tube ``<name>_tube`` and one body per mounted
  part, each with its own mass, centre of mass, inertia and drawn shape
  (:meth:`hsarm_core.members.Member.bodies`), whose sum is the design's ``m``, ``g``
  and ``I`` (checked); the member's full inertia tensor replaces the scaled one;
  a counterweight body carries a drawn shape (a steel cylinder of its mass);
* the parallel drive is rebuilt from the mechanism: one drive frame per link that
  is not on the DH chain, pivoted at the end of its pivot chain (the coupler at the
  crank length l3 along the crank), a loop closure per parallelogram pair (the
  link's far end pinned to the forearm) and the actuator map
  ``theta2 = phi . P[0]``, ``theta3_DH = (P[1] - P[0]) . phi - (elbow_offset - pi/2)``
  with ``P`` the mechanism's actuator matrix (for the two-link the forearm's
  absolute angle is the actuator).

Inertia tensors keep the base body's shape: the whole tensor is scaled so that its
joint-axis component Izz equals the design's I (scaling keeps it symmetric positive
definite and within the triangle inequality). A new body gets
``diag(0.1 I, I, I)`` with its long axis along the link (a slender link). The tip
mass ``m_tip`` of the design stands for the wrist and payload, which the base arm
models with its own bodies (and ``Arm.with_payload``): it is not added again.

The result satisfies (tested) ``mass_matrix(arm.sub_arm(drive_body_names(arm,
mechanism)), q, coordinates="actuator")[1:3, 1:3] == mechanism.inertia_matrix(params,
theta2, theta3)`` at the corresponding angles.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from hsarm_core import backend as B
from hsarm_core.arm import Arm, Body, DriveFrame, LoopClosure, ParallelDrive, rot_z
from hsarm_core.errors import ModelError
from hsarm_core.materials import material
from hsarm_core.members import COUNTERWEIGHT_MATERIAL, MassProperties, Member, point_mass
from hsarm_core.shapes import cylinder_of_mass

from .mechanisms import LinkSpec, Mechanism, Segment, get_mechanism

if TYPE_CHECKING:
    from .problem import DesignProblem

__all__ = [
    "DRIVE_ROLES",
    "LinkPlacement",
    "design_to_arm",
    "designed_arm",
    "drive_body_names",
    "link_placements",
]

DRIVE_ROLES = ("upper_arm", "crank", "coupler", "forearm")
"""Base-arm body roles that belong to the joint-2/3 drive (replaced or dropped)."""


class _Frames:
    """Drive frames keyed by (angle, pivot chain): parents first, shared when equal."""

    def __init__(self, p: Mapping[str, float], coef: dict[int, tuple[np.ndarray, float]]):
        self.p = p
        self.coef = coef
        self.frames: list[DriveFrame] = []
        self.names: dict[tuple[int, tuple[Segment, ...]], str] = {(0, ()): "link2"}

    def at(self, angle: int, chain: tuple[Segment, ...], name: str) -> str:
        key = (angle, chain)
        if key in self.names:
            return self.names[key]
        if chain:
            last = chain[-1]
            parent = self.at(last.angle, chain[:-1], f"{name}_axis{len(chain) - 1}")
            parent_angle, xyz = last.angle, (last.sign * self.p[last.length], 0.0, 0.0)
        else:
            parent, parent_angle, xyz = "link2", 0, (0.0, 0.0, 0.0)
        (a, b), (pa, pb) = self.coef[angle], self.coef[parent_angle]
        self.frames.append(DriveFrame(name, parent, np.array(xyz), np.zeros(3), a - pa, b - pb))
        self.names[key] = name
        return name


def _check_base(base: Arm) -> None:
    if base.n_joints < 4:
        raise ModelError(
            f"base_arm: expected a PUMA-like arm with >= 4 joints, got {base.n_joints}"
        )
    if abs(base.dh[2].alpha) > 1e-12 or abs(abs(base.dh[1].alpha) - math.pi / 2) > 1e-12:
        raise ModelError(
            "base_arm: expected the thesis DH convention (alpha_1 = 90 deg, alpha_2 = 0: joints 2 and "
            "3 parallel, Table 4.1, docs/source.md §5.1)"
        )


def _upper_arm(mech: Mechanism) -> LinkSpec:
    fa = mech.forearm_link
    if len(fa.pivot) != 1 or fa.pivot[0].angle != 0 or fa.pivot[0].sign != 1:
        raise ModelError(
            f"{mech.name}: the hand-off needs the forearm pivoted at the upper arm's end "
            "(one segment along theta2)"
        )
    for lk in mech.links:
        if lk.length == fa.pivot[0].length and lk.angle == 0 and not lk.pivot and lk.direction > 0:
            return lk
    raise ModelError(
        f"{mech.name}: no upper arm (a theta2 link at the shoulder of length {fa.pivot[0].length})"
    )


def drive_body_names(arm: Arm, mechanism: Mechanism | str) -> tuple[str, ...]:
    """Names of the bodies of a handed-off arm that belong to the drive (and counterweights)."""
    mech = get_mechanism(mechanism) if isinstance(mechanism, str) else mechanism
    roles = {lk.role for lk in mech.links} | {"counterweight"}
    return tuple(b.name for b in arm.bodies if b.role in roles)


def designed_arm(base_arm: Arm, problem: DesignProblem, params: Mapping[str, Any]) -> Arm:
    """The arm of a problem's design: :func:`design_to_arm` with the problem's members.

    ``params`` are the design's parameters as recorded (``summary.json``
    ``mechanisms.<name>.parameters``: member sizes included).
    """
    full = {k: float(v) for k, v in params.items()}
    mech_params = problem.mechanism_parameters(full)
    p = problem.mechanism.resolve(mech_params)
    members = {ml.link: ml.member(problem.mechanism, {**p, **full}) for ml in problem.members}
    return design_to_arm(base_arm, problem.mechanism, mech_params, members=members)


def _member_bodies(
    lk: LinkSpec, member: Member, p: Mapping[str, float], name: str, frame: str,
    axis: np.ndarray, z: float,
) -> tuple[Body, ...]:  # fmt: skip
    """A member link's separate bodies, checked against the design's m, g, I."""
    m, c, inertia = member.mass_properties().numeric()
    for label, got, want in (
        (lk.mass, m, p[lk.mass]), (lk.offset, c[0], p[lk.offset]), (lk.inertia, inertia[2, 2], p[lk.inertia]),
    ):  # fmt: skip
        if abs(got - want) > 1e-9 * max(1.0, abs(want)):
            raise ModelError(
                f"params: {label} = {want:.9g} does not follow from link {lk.id}'s member "
                f"({got:.9g}); pass the member sizes the design was made with"
            )
    R = rot_z(math.atan2(axis[1], axis[0]))
    bodies = member.bodies(frame, rotation=R, origin=(0.0, 0.0, z), role=lk.role, prefix=name)
    return tuple(
        dataclasses.replace(b, source=f"{b.source}; design: {lk.id} as a member") for b in bodies
    )


@dataclass(frozen=True, eq=False)
class LinkPlacement:
    """Where a mechanism link's bodies go in the handed-off arm (module docstring).

    Attributes
    ----------
    link : LinkSpec
    name : str
        Its body's name (the base arm's body of its role, else the role or ``link_<id>``).
    frame : str
        The arm frame that carries it (``link2``, ``link3`` or a drive frame).
    axis : ndarray, shape (3,)
        The link's direction in that frame (its centre of mass at ``g axis``).
    z : float [m]
        Out-of-plane offset (the base body's centre of mass ``z``).
    base_inertia : ndarray, shape (3, 3) or None
        The base body's inertia, whose shape a lumped link keeps (scaled to its ``Izz = I``; a new body ``diag(0.1 I, I, I)``, long axis first).
    """

    link: LinkSpec
    name: str
    frame: str
    axis: np.ndarray
    z: float
    base_inertia: np.ndarray | None

    def lumped(self, p: Mapping[str, Any]) -> MassProperties:
        """The lumped link's body ``(m, g axis + z, I-scaled inertia)``, over the scalar backend."""
        lk = self.link
        m, g, I = p[lk.mass], p[lk.offset], p[lk.inertia]
        if not B.is_casadi(I) and float(I) < 0:
            raise ModelError(f"params: inertia must be >= 0 [kg m^2], got {float(I):g}")
        com = tuple(
            B.add(B.mul(float(self.axis[i]), g), self.z if i == 2 else 0.0) for i in range(3)
        )
        base = self.base_inertia
        if base is not None and base[2, 2] > 0:
            shape = base / base[2, 2]
        else:
            shape = np.diag(np.full(3, 1.0))
            shape[int(np.argmax(np.abs(self.axis))), int(np.argmax(np.abs(self.axis)))] = 0.1
        inertia = tuple(tuple(B.mul(float(shape[i, j]), I) for j in range(3)) for i in range(3))
        return MassProperties(m, com, inertia)

    def counterweight(self, p: Mapping[str, Any]) -> MassProperties:
        """The counterweight's point mass ``mc`` at ``-rc axis + z`` (scalar backend)."""
        lk = self.link
        rc = p[lk.counterweight_distance]
        pos = tuple(
            B.add(B.mul(-float(self.axis[i]), rc), self.z if i == 2 else 0.0) for i in range(3)
        )
        return point_mass(p[lk.counterweight_mass], pos)

    def member_properties(self, member: Member) -> MassProperties:
        """A member link's tube and mounted parts in the arm frame (the sum of its bodies)."""
        R = rot_z(math.atan2(self.axis[1], self.axis[0]))
        return member.mass_properties().transformed(R, (0.0, 0.0, self.z))


def _placements(
    base_arm: Arm, mech: Mechanism, p: Mapping[str, Any]
) -> tuple[_Frames, list[LinkPlacement]]:
    """The drive frames and each link's placement (``p``: the lengths as numbers)."""
    n = base_arm.n_joints
    e2, e3 = np.eye(n)[1], np.eye(n)[2]
    off3 = mech.elbow_offset - math.pi / 2
    coef = {0: (e2, 0.0), 1: (e2 + e3, off3)}  # absolute angles in DH coordinates
    frames = _Frames(p, coef)
    base_by_role = {b.role: b for b in base_arm.bodies if b.role}
    fa, upper = mech.forearm_link, _upper_arm(mech)
    out = []
    for lk in mech.links:
        base_b = base_by_role.get(lk.role) if lk.role else None
        name = base_b.name if base_b is not None else (lk.role or f"link_{lk.id}")
        if lk is upper:
            frame, axis = "link2", np.array([1.0, 0.0, 0.0])
        elif lk is fa:
            frame, axis = "link3", np.array([0.0, -1.0, 0.0])  # the forearm along -y3
        else:
            frame = frames.at(lk.angle, lk.pivot, name if not base_b else base_b.frame)
            axis = np.array([lk.direction, 0.0, 0.0])
        z = float(base_b.com[2]) if base_b is not None else 0.0
        inertia = None if base_b is None else np.asarray(base_b.inertia, dtype=float)
        out.append(LinkPlacement(lk, name, frame, axis, z, inertia))
    return frames, out


def link_placements(
    base_arm: Arm, mechanism: Mechanism, params: Mapping[str, Any]
) -> list[LinkPlacement]:
    """Each link's :class:`LinkPlacement` in :func:`design_to_arm`'s arm.

    ``params`` may hold CasADi symbols, but the lengths must be numbers (they place the
    drive frames).
    """
    _check_base(base_arm)
    p = dict(mechanism.resolve(params))
    for lk in mechanism.links:
        for name in (lk.length, *(s.length for s in lk.pivot)):
            if B.is_casadi(p[name]):
                raise ModelError(
                    f"params: {name} must be fixed (a number) to place the drive frames"
                )
            p[name] = float(p[name])
    return _placements(base_arm, mechanism, p)[1]


def design_to_arm(
    base_arm: Arm,
    mechanism: Mechanism | str,
    params: Mapping[str, float],
    *,
    members: Mapping[str, Member] | None = None,
) -> Arm:
    """The base arm with a design's drive (module docstring).

    Parameters
    ----------
    base_arm : Arm
        E.g. ``hsarm_core.load_arm("thesis")``.
    mechanism : Mechanism or str
    params : mapping of str to float
        The design's parameters (SI), e.g. ``DesignResult.parameters``.
    members : mapping of str to hsarm_core.members.Member, optional
        Link id -> the link's member at the design's sizes (:func:`designed_arm` builds
        them): the link becomes the member's separate bodies (module docstring).

    Returns
    -------
    Arm
        Validated (loop closures checked by :class:`hsarm_core.Arm`).

    Raises
    ------
    ModelError
        For a base arm of another convention, a mechanism the hand-off cannot
        represent, or parameters that violate a loop closure (``l4 != l2``).
    """
    mech = get_mechanism(mechanism) if isinstance(mechanism, str) else mechanism
    _check_base(base_arm)
    members = dict(members or {})
    unknown = sorted(set(members) - {lk.id for lk in mech.links})
    if unknown:
        raise ModelError(f"members: {mech.name} has no link {unknown[0]!r}")
    p = {k: float(v) for k, v in mech.resolve(params).items()}
    fa, upper = mech.forearm_link, _upper_arm(mech)
    n = base_arm.n_joints
    off3 = mech.elbow_offset - math.pi / 2
    frames, places = _placements(base_arm, mech, p)
    mech_roles = {lk.role for lk in mech.links}
    bodies = [
        b
        for b in base_arm.bodies
        if b.role not in set(DRIVE_ROLES) | mech_roles | {"counterweight"}
    ]
    link_frames: dict[str, tuple[str, np.ndarray]] = {}
    for pl in places:
        lk, name, frame, axis, z = pl.link, pl.name, pl.frame, pl.axis, pl.z
        link_frames[lk.id] = (frame, axis)
        if lk.id in members:
            bodies.extend(_member_bodies(lk, members[lk.id], p, name, frame, axis, z))
        else:
            m, c, inertia = pl.lumped(p).numeric()
            bodies.append(
                Body(name=name, frame=frame, mass=m, com=c, inertia=inertia, role=lk.role,
                     source=f"design: {mech.name} parameters")
            )  # fmt: skip
        mc, rc = p[lk.counterweight_mass], p[lk.counterweight_distance]
        if mc > 0:
            bodies.append(
                _counterweight(
                    f"{name}_counterweight", frame, mc, -rc * axis + [0.0, 0.0, z], axis, mech.name
                )
            )
    closures = [_closure(mech, p, a, b, upper, link_frames) for a, b in mech.closures]
    dh = list(base_arm.dh)
    dh[2] = dataclasses.replace(dh[2], a=p[upper.length])
    dh[3] = dataclasses.replace(dh[3], d=p[fa.length])
    Pm = mech.actuator_matrix
    P, c = np.eye(n), np.zeros(n)
    P[1, 1:3] = Pm[0]
    P[2, :] = 0.0
    P[2, 1:3] = Pm[1] - Pm[0]
    c[2] = -off3
    drive = ParallelDrive(mech.name, tuple(frames.frames), tuple(closures), P, c)
    notes = dict(base_arm.notes)
    notes["design"] = f"joint-2/3 drive from the {mech.name} design (design.handoff)"
    return base_arm.replace(dh=tuple(dh), bodies=tuple(bodies), drive=drive, notes=notes)


def _counterweight(
    name: str, frame: str, mass: float, com: np.ndarray, axis: np.ndarray, mech: str
) -> Body:
    """A point-mass counterweight, drawn as a solid steel cylinder of its mass on the link axis."""
    steel = material(COUNTERWEIGHT_MATERIAL)
    note = f"drawn as a solid {steel.name} cylinder of its mass; a point mass in the dynamics"
    shape = cylinder_of_mass(mass, steel.density, com, axis, note)
    return Body(name, frame, mass, com, np.zeros((3, 3)), role="counterweight",
                source=f"design: {mech} counterweight", shape=shape)  # fmt: skip


def _closure(
    mech: Mechanism, p: Mapping[str, float], a: str, b: str, upper: LinkSpec,
    link_frames: Mapping[str, tuple[str, np.ndarray]],
) -> LoopClosure:  # fmt: skip
    """The far end of the closing link, pinned to the forearm line."""
    if upper.length not in (a, b):
        raise ModelError(f"{mech.name}: closure ({a}, {b}) does not involve the upper arm's length")
    other = b if a == upper.length else a
    link = next((lk for lk in mech.links if lk.length == other), None)
    if link is None or link is mech.forearm_link:
        raise ModelError(
            f"{mech.name}: closure ({a}, {b}): {other} is not the length of a drive link"
        )
    if abs(p[a] - p[b]) > 1e-9:
        raise ModelError(
            f"params: closure {a} = {b} violated ({a} = {p[a]:.6g} m, {b} = {p[b]:.6g} m)"
        )
    F = list(link.pivot_coefficients(p))
    F[link.angle] += link.direction * p[link.length]
    t = F[1] * mech.forearm_link.direction  # along the forearm from the elbow
    frame, axis = link_frames[link.id]
    return LoopClosure(
        f"{link.role or 'link_' + link.id}_forearm", frame, link.direction * p[link.length] * np.abs(axis),
        "link3", np.array([0.0, -t, 0.0]),
    )  # fmt: skip
