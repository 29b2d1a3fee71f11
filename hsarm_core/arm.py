"""The arm model: a frozen, validated description of a (possibly parallel-driven) arm.

An :class:`Arm` holds

* the modified Denavit-Hartenberg rows of its serial chain (Craig's convention,
  Table 4.1, docs/source.md §5.1), one revolute joint each, with limits (Table 6.1, docs/source.md §6.4);
* a tool frame fixed on the last DH frame;
* rigid bodies, each attached to one *frame* (a DH frame ``link1`` .. ``link6`` or a
  drive frame) with its mass, centre of mass and inertia tensor about the centre of
  mass, written in that frame's axes;
* optionally a **parallel drive**: extra frames (crank, coupler, ...) whose rotation
  relative to their parent is a constant linear combination of the DH joint angles,
  the loop closures that hold the drive together, and the constant linear map from
  actuator angles (e.g. the absolute crank angle) to DH joint angles,
  ``q = P phi + c`` (docs/source.md §5.5).

Every frame of the model therefore rotates about its own z axis by an angle
``a . q + b`` relative to its parent: a kinematic tree with coupled joints. The
closed loop of a five-bar is exact in these coordinates (the parallelogram holds at
every q), so the rigid-body algorithms of :mod:`hsarm_core.dynamics` run on the tree
and project onto the DH coordinates by the principle of virtual work.
"""

from __future__ import annotations

import dataclasses
import math
import threading
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .errors import ModelError
from .kinematics import dh_fixed_transform, frame_transforms
from .shapes import Shape
from .validators import (
    check_finite,
    check_inertia,
    check_keys,
    check_positive,
    check_shape,
    frozen_array,
)

__all__ = [
    "Arm",
    "Body",
    "DHRow",
    "DriveFrame",
    "Joint",
    "LoopClosure",
    "ParallelDrive",
    "arm_from_dict",
    "available_presets",
    "load_arm",
    "rot_x",
    "rot_z",
    "rpy_matrix",
]

_PRESET_DIR = Path(__file__).parent / "data" / "arms"
#: The parallel drives whose loops were checked, with the DH rows and joints they were
#: checked with (by identity: a copy that changes only bodies, tool or gravity,
#: :meth:`Arm.with_payload`, shares them and need not sample the loops again).
_CHECKED_DRIVES: dict[tuple[int, int, int], tuple[Any, Any, Any]] = {}
_CHECKED_LOCK = threading.Lock()


def rot_x(angle: float) -> np.ndarray:
    """Rotation about x by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_z(angle: float) -> np.ndarray:
    """Rotation about z by ``angle`` [rad]."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rpy_matrix(rpy: Sequence[float]) -> np.ndarray:
    """Rotation from roll-pitch-yaw angles [rad], URDF convention ``Rz(y) Ry(p) Rx(r)``."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(p),
        math.sin(p),
        math.cos(y),
        math.sin(y),
    )
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


@dataclass(frozen=True, slots=True)
class DHRow:
    """One modified-DH row (Craig): ``T = Rx(alpha) Tx(a) Rz(theta + offset) Tz(d)``.

    Parameters
    ----------
    alpha : float [rad]
        Twist alpha_(i-1) about the previous x axis.
    a : float [m]
        Length a_(i-1) along the previous x axis.
    d : float [m]
        Offset d_i along the new z axis.
    theta_offset : float [rad]
        Constant added to the joint variable.
    """

    alpha: float
    a: float
    d: float
    theta_offset: float = 0.0


@dataclass(frozen=True, slots=True)
class Joint:
    """A revolute joint's limits and the drive attached to it.

    Parameters
    ----------
    name : str
    lower, upper : float [rad]
        Position limits of the DH joint angle.
    max_velocity : float or None [rad/s]
        Speed limit; None where the arm description gives none (kinematics and
        dynamics never need it; trajectory timing and validation do, see
        :attr:`Arm.max_velocity`).
    max_acceleration : float or None [rad/s^2]
        Acceleration limit, likewise optional.
    gear_ratio : float
        Reduction N of the gear between motor and actuator coordinate (1 = direct).
    rotor_inertia : float [kg m^2]
        Inertia on the motor side of the gear (rotor plus wave generator). The
        actuator sees ``N**2 * rotor_inertia`` (the reflected inertia).
    """

    name: str
    lower: float
    upper: float
    max_velocity: float | None = None
    max_acceleration: float | None = None
    gear_ratio: float = 1.0
    rotor_inertia: float = 0.0

    @property
    def reflected_inertia(self) -> float:
        """``N**2 * J_rotor`` [kg m^2], the drive inertia seen at the actuator."""
        return self.gear_ratio**2 * self.rotor_inertia


@dataclass(frozen=True, slots=True)
class Body:
    """A rigid body attached to one frame of the arm.

    Parameters
    ----------
    name : str
    frame : str
        ``link1`` .. ``linkN`` (DH frames) or the name of a drive frame.
    mass : float [kg]
    com : ndarray, shape (3,) [m]
        Centre of mass in the frame.
    inertia : ndarray, shape (3, 3) [kg m^2]
        Inertia tensor about the centre of mass, in the frame's axes.
    role : str
        Free label (``upper_arm``, ``crank``, ...) used by the design hand-off.
    source : str
        Where the values come from.
    shape : Shape or None
        Its drawn geometry in the frame (:mod:`hsarm_core.shapes`: a member's tube, a
        mounted part, a counterweight); None for a lumped body. The exports write a body
        with a shape as a body of its own with its visual and collision geometry.
    """

    name: str
    frame: str
    mass: float
    com: np.ndarray
    inertia: np.ndarray
    role: str = ""
    source: str = ""
    shape: Shape | None = None

    def __post_init__(self) -> None:
        f = f"bodies.{self.name}"
        object.__setattr__(self, "mass", check_positive(self.mass, f"{f}.mass_kg", allow_zero=True))
        object.__setattr__(self, "com", frozen_array(check_shape(self.com, (3,), f"{f}.com_m")))
        inertia = check_inertia(self.inertia, f"{f}.inertia_kgm2", allow_zero=True)
        object.__setattr__(self, "inertia", frozen_array(inertia))
        if self.shape is not None and not isinstance(self.shape, Shape):
            raise ModelError(f"{f}.shape: expected a Shape, got {type(self.shape).__name__}")


@dataclass(frozen=True, slots=True)
class DriveFrame:
    """A frame of a parallel drive (crank, coupler, ...).

    Its pose is ``T_parent @ Trans(xyz) @ Rot(rpy) @ Rz(coefficients . q + offset)``:
    a pivot fixed on the parent, then a rotation about the pivot's z axis by a
    constant linear combination of the DH joint angles q.
    """

    name: str
    parent: str
    xyz: np.ndarray
    rpy: np.ndarray
    coefficients: np.ndarray
    offset: float = 0.0

    def __post_init__(self) -> None:
        f = f"parallel_drive.frames.{self.name}"
        object.__setattr__(self, "xyz", frozen_array(check_shape(self.xyz, (3,), f"{f}.xyz_m")))
        object.__setattr__(self, "rpy", frozen_array(check_shape(self.rpy, (3,), f"{f}.rpy_deg")))
        coeffs = np.array(self.coefficients, dtype=float)
        if coeffs.ndim != 1:
            raise ModelError(f"{f}.angle: coefficients must be a vector, got {coeffs.shape}")
        object.__setattr__(self, "coefficients", frozen_array(coeffs))
        object.__setattr__(self, "offset", check_finite(self.offset, f"{f}.angle.offset_deg"))


@dataclass(frozen=True, slots=True)
class LoopClosure:
    """A joint of a closed loop that the tree cuts open: two points that must coincide.

    ``point_a`` in frame ``frame_a`` and ``point_b`` in frame ``frame_b`` [m]; the
    kinematic parameterisation must keep them together at every q (checked when the
    arm is built). The MJCF export turns this into an equality constraint.
    """

    name: str
    frame_a: str
    point_a: np.ndarray
    frame_b: str
    point_b: np.ndarray

    def __post_init__(self) -> None:
        f = f"parallel_drive.loop_closures.{self.name}"
        object.__setattr__(
            self, "point_a", frozen_array(check_shape(self.point_a, (3,), f"{f}.point_a_m"))
        )
        object.__setattr__(
            self, "point_b", frozen_array(check_shape(self.point_b, (3,), f"{f}.point_b_m"))
        )


@dataclass(frozen=True, slots=True)
class ParallelDrive:
    """The parallel drive of an arm: extra frames, loop closures and the actuator map.

    ``q = actuator_matrix @ phi + actuator_offset`` maps actuator angles phi (for a
    five-bar, the absolute upper-arm and crank angles) to DH joint angles q.
    """

    name: str
    frames: tuple[DriveFrame, ...]
    loop_closures: tuple[LoopClosure, ...]
    actuator_matrix: np.ndarray
    actuator_offset: np.ndarray


@dataclass(frozen=True, slots=True)
class _Node:
    """One frame of the kinematic tree (internal)."""

    name: str
    parent: int
    R_fix: np.ndarray
    p_fix: np.ndarray
    coefficients: np.ndarray
    offset: float


@dataclass(frozen=True)
class Arm:
    """A validated arm description. Build with :func:`load_arm` or :func:`arm_from_dict`.

    Attributes
    ----------
    name : str
    dh : tuple of DHRow
        Modified DH rows, one per joint (Table 4.1, docs/source.md §5.1).
    joints : tuple of Joint
    bodies : tuple of Body
    tool : ndarray, shape (4, 4)
        Tool frame in the last DH frame.
    drive : ParallelDrive or None
    gravity : ndarray, shape (3,) [m/s^2]
        Gravity in the base frame.
    notes : dict
        Free-form provenance notes (assumptions, sources).
    """

    name: str
    dh: tuple[DHRow, ...]
    joints: tuple[Joint, ...]
    bodies: tuple[Body, ...]
    tool: np.ndarray = field(default_factory=lambda: np.eye(4))
    drive: ParallelDrive | None = None
    gravity: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -9.81]))
    notes: Mapping[str, str] = field(default_factory=dict)
    nodes: tuple[_Node, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        n = len(self.dh)
        if n == 0:
            raise ModelError("dh: an arm needs at least one joint")
        if len(self.joints) != n:
            raise ModelError(
                f"joints: expected {n} entries (one per DH row), got {len(self.joints)}"
            )
        object.__setattr__(self, "tool", frozen_array(check_shape(self.tool, (4, 4), "tool")))
        object.__setattr__(
            self, "gravity", frozen_array(check_shape(self.gravity, (3,), "gravity_m_s2"))
        )
        for j in self.joints:
            f = f"joints.{j.name}"
            if not j.lower < j.upper:
                raise ModelError(
                    f"{f}: lower_deg {math.degrees(j.lower):g} must be < upper_deg {math.degrees(j.upper):g}"
                )
            if j.max_velocity is not None:
                check_positive(j.max_velocity, f"{f}.max_velocity_deg_s")
            if j.max_acceleration is not None:
                check_positive(j.max_acceleration, f"{f}.max_acceleration_deg_s2")
            check_positive(j.gear_ratio, f"{f}.gear_ratio")
            check_positive(j.rotor_inertia, f"{f}.rotor_inertia_kgm2", allow_zero=True)
        names = [j.name for j in self.joints]
        if len(set(names)) != n:
            raise ModelError(f"joints: names must be unique, got {names}")
        nodes = self._build_nodes()
        object.__setattr__(self, "nodes", nodes)
        frame_names = {nd.name for nd in nodes}
        seen: set[str] = set()
        for b in self.bodies:
            if b.name in seen:
                raise ModelError(f"bodies.{b.name}: duplicate body name")
            seen.add(b.name)
            if b.frame not in frame_names:
                raise ModelError(
                    f"bodies.{b.name}.frame: unknown frame {b.frame!r} (known: {', '.join(sorted(frame_names))})"
                )
        if self.drive is not None:
            key = (id(self.drive), id(self.dh), id(self.joints))
            refs = (self.drive, self.dh, self.joints)
            with _CHECKED_LOCK:
                seen_drive = _CHECKED_DRIVES.get(key)
            if seen_drive is None or any(a is not b for a, b in zip(seen_drive, refs)):
                self._check_drive()
                with _CHECKED_LOCK:
                    _CHECKED_DRIVES[key] = refs
                    while len(_CHECKED_DRIVES) > 32:
                        del _CHECKED_DRIVES[next(iter(_CHECKED_DRIVES))]

    # -- structure -------------------------------------------------------------
    @property
    def n_joints(self) -> int:
        return len(self.dh)

    @property
    def frame_names(self) -> tuple[str, ...]:
        return tuple(nd.name for nd in self.nodes)

    def frame_index(self, name: str) -> int:
        for i, nd in enumerate(self.nodes):
            if nd.name == name:
                return i
        raise ModelError(f"unknown frame {name!r} (known: {', '.join(self.frame_names)})")

    @property
    def actuator_matrix(self) -> np.ndarray:
        """P in ``q = P phi + c`` (identity for a serial arm)."""
        if self.drive is None:
            return np.eye(self.n_joints)
        return self.drive.actuator_matrix

    @property
    def actuator_offset(self) -> np.ndarray:
        """c in ``q = P phi + c`` [rad] (zeros for a serial arm)."""
        if self.drive is None:
            return np.zeros(self.n_joints)
        return self.drive.actuator_offset

    @property
    def lower(self) -> np.ndarray:
        return np.array([j.lower for j in self.joints])

    @property
    def upper(self) -> np.ndarray:
        return np.array([j.upper for j in self.joints])

    @property
    def max_velocity(self) -> np.ndarray:
        """Speed limits [rad/s]; ModelError naming the first joint without one."""
        return self._limits("max_velocity", "max_velocity_deg_s")

    @property
    def max_acceleration(self) -> np.ndarray:
        """Acceleration limits [rad/s^2]; ModelError naming the first joint without one."""
        return self._limits("max_acceleration", "max_acceleration_deg_s2")

    @property
    def has_rate_limits(self) -> bool:
        """True if every joint has speed and acceleration limits (trajectory timing needs them)."""
        return all(
            j.max_velocity is not None and j.max_acceleration is not None for j in self.joints
        )

    def _limits(self, attr: str, key: str) -> np.ndarray:
        for j in self.joints:
            if getattr(j, attr) is None:
                raise ModelError(
                    f"joints.{j.name}.{key}: missing; arm {self.name!r} gives no "
                    f"{attr.replace('_', ' ')} limit, which trajectory timing and validation need"
                )
        return np.array([getattr(j, attr) for j in self.joints])

    @property
    def total_mass(self) -> float:
        return float(sum(b.mass for b in self.bodies))

    def body(self, name: str) -> Body:
        for b in self.bodies:
            if b.name == name:
                return b
        raise ModelError(f"unknown body {name!r} (known: {', '.join(b.name for b in self.bodies)})")

    def bodies_with_role(self, role: str) -> tuple[Body, ...]:
        return tuple(b for b in self.bodies if b.role == role)

    def replace(self, **changes: Any) -> Arm:
        """A copy with fields changed (validated again)."""
        kwargs = {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.init}
        kwargs.update(changes)
        return Arm(**kwargs)

    def with_body(self, body: Body) -> Arm:
        """A copy with ``body`` replacing the body of the same name, or added."""
        bodies = [b for b in self.bodies if b.name != body.name]
        idx = next((i for i, b in enumerate(self.bodies) if b.name == body.name), len(bodies))
        bodies.insert(idx, body)
        return self.replace(bodies=tuple(bodies))

    def with_payload(self, mass: float, com_in_tool: Sequence[float] = (0.0, 0.0, 0.0)) -> Arm:
        """A copy with a point-mass payload [kg] at ``com_in_tool`` [m] (tool frame)."""
        last = f"link{self.n_joints}"
        com = (self.tool @ np.r_[np.asarray(com_in_tool, float), 1.0])[:3]
        return self.with_body(Body("payload", last, mass, com, np.zeros((3, 3)), role="payload"))

    def sub_arm(self, body_names: Sequence[str]) -> Arm:
        """A copy that keeps only the named bodies (for contribution studies)."""
        keep = [self.body(n) for n in body_names]
        return self.replace(bodies=tuple(keep))

    def drive_inertia_matrix(self) -> np.ndarray:
        """Reflected drive inertia in actuator coordinates: ``diag(N_k**2 J_k)`` [kg m^2]."""
        return np.diag([j.reflected_inertia for j in self.joints])

    def without_rotors(self) -> Arm:
        """A copy with no reflected drive inertia (every joint's ``rotor_inertia`` 0): the
        links alone, as the drive's output sees them; ``self`` if it has none."""
        if not any(j.rotor_inertia for j in self.joints):
            return self
        return self.replace(
            joints=tuple(dataclasses.replace(j, rotor_inertia=0.0) for j in self.joints)
        )

    # -- construction helpers ------------------------------------------------------
    def _build_nodes(self) -> tuple[_Node, ...]:
        n = self.n_joints
        nodes: list[_Node] = []
        for i, row in enumerate(self.dh):
            R_fix, p_fix = dh_fixed_transform(row.alpha, row.a, row.d)
            coeffs = np.zeros(n)
            coeffs[i] = 1.0
            nodes.append(
                _Node(
                    f"link{i + 1}",
                    i - 1,
                    np.array(R_fix, dtype=float),
                    np.array(p_fix, dtype=float),
                    coeffs,
                    row.theta_offset,
                )
            )
        if self.drive is not None:
            pending = list(self.drive.frames)
            seen_names = [fr.name for fr in pending]
            for fr in pending:
                if seen_names.count(fr.name) > 1 or fr.name in {nd.name for nd in nodes}:
                    raise ModelError(f"parallel_drive.frames.{fr.name}: name already used")
            while pending:  # parents first, whatever the order in the file
                names = [nd.name for nd in nodes]
                ready = [fr for fr in pending if fr.parent in names]
                if not ready:
                    fr = pending[0]
                    raise ModelError(
                        f"parallel_drive.frames.{fr.name}.parent: unknown frame {fr.parent!r} "
                        f"(known: {', '.join(names + [p.name for p in pending])}; a frame cannot be its own ancestor)"
                    )
                for fr in ready:
                    if fr.coefficients.shape != (n,):
                        raise ModelError(
                            f"parallel_drive.frames.{fr.name}.angle: expected {n} coefficients, "
                            f"got {fr.coefficients.shape[0]}"
                        )
                    nodes.append(
                        _Node(
                            fr.name,
                            names.index(fr.parent),
                            rpy_matrix(fr.rpy),
                            fr.xyz,
                            fr.coefficients,
                            fr.offset,
                        )
                    )
                    pending.remove(fr)
        return tuple(nodes)

    def _check_drive(self) -> None:
        drive = self.drive
        assert drive is not None
        n = self.n_joints
        P = check_shape(drive.actuator_matrix, (n, n), "parallel_drive.actuator_to_joint.matrix")
        check_shape(drive.actuator_offset, (n,), "parallel_drive.actuator_to_joint.offset_deg")
        if abs(np.linalg.det(P)) < 1e-9:
            raise ModelError(
                "parallel_drive.actuator_to_joint.matrix: must be invertible (det = 0)"
            )
        drive_names = {fr.name for fr in drive.frames}
        for fr in drive.frames:
            if fr.parent in drive_names and np.linalg.norm(fr.xyz) < 1e-6:
                raise ModelError(
                    f"parallel_drive.frames.{fr.name}.xyz_m: zero-length link "
                    f"(pivot coincides with the pivot of {fr.parent}); the parallelogram degenerates"
                )
        rng = np.random.default_rng(0)
        q = rng.uniform(self.lower, self.upper, size=(16, n))
        T = frame_transforms(self, q)
        for lc in drive.loop_closures:
            f = f"parallel_drive.loop_closures.{lc.name}"
            for side, pt in (("point_a_m", lc.point_a), ("point_b_m", lc.point_b)):
                if np.linalg.norm(pt) < 1e-6:
                    raise ModelError(f"{f}.{side}: zero-length link; the parallelogram degenerates")
            ia, ib = self.frame_index(lc.frame_a), self.frame_index(lc.frame_b)
            pa = T[:, ia, :3, :3] @ lc.point_a + T[:, ia, :3, 3]
            pb = T[:, ib, :3, :3] @ lc.point_b + T[:, ib, :3, 3]
            gap = float(np.max(np.linalg.norm(pa - pb, axis=1)))
            if gap > 1e-9:
                raise ModelError(
                    f"{f}: the loop does not close (points {gap * 1e3:.3g} mm apart at some q); "
                    "check the link lengths (a parallelogram needs equal opposite sides)"
                )


# --- YAML -----------------------------------------------------------------------


def _deg(x: Any, field: str) -> float:
    return math.radians(check_finite(x, field))


def _vec(x: Any, n: int, field: str) -> np.ndarray:
    return check_shape(x, (n,), field)


def _rpy_deg(x: Any, field: str) -> np.ndarray:
    return np.radians(_vec(x, 3, field))


def _transform(d: Any, field: str) -> np.ndarray:
    check_keys(d, field, required=(), optional=("xyz_m", "rpy_deg"))
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(_rpy_deg(d.get("rpy_deg", [0, 0, 0]), f"{field}.rpy_deg"))
    T[:3, 3] = _vec(d.get("xyz_m", [0, 0, 0]), 3, f"{field}.xyz_m")
    return T


def _body(name: str, d: Any, frames: set[str]) -> Body:
    f = f"bodies.{name}"
    check_keys(
        d,
        f,
        required=("frame", "mass_kg", "com_m", "inertia_kgm2"),
        optional=("axes_rpy_deg", "role", "source"),
    )
    frame = str(d["frame"])
    inertia = check_shape(d["inertia_kgm2"], (3, 3), f"{f}.inertia_kgm2")
    if "axes_rpy_deg" in d:
        # The tensor is written in axes rotated by R relative to the frame: I_frame = R I R^T.
        R = rpy_matrix(_rpy_deg(d["axes_rpy_deg"], f"{f}.axes_rpy_deg"))
        inertia = R @ inertia @ R.T
    return Body(
        name=name,
        frame=frame,
        mass=d["mass_kg"],
        com=d["com_m"],
        inertia=inertia,
        role=str(d.get("role", "")),
        source=str(d.get("source", "")),
    )


def _joint(name: str, d: Any) -> Joint:
    f = f"joints.{name}"
    check_keys(
        d,
        f,
        required=("lower_deg", "upper_deg"),
        optional=(
            "max_velocity_deg_s",
            "max_acceleration_deg_s2",
            "gear_ratio",
            "rotor_inertia_kgm2",
            "source",
        ),
    )

    def optional_deg(key: str) -> float | None:
        return None if d.get(key) is None else _deg(d[key], f"{f}.{key}")

    return Joint(
        name=name,
        lower=_deg(d["lower_deg"], f"{f}.lower_deg"),
        upper=_deg(d["upper_deg"], f"{f}.upper_deg"),
        max_velocity=optional_deg("max_velocity_deg_s"),
        max_acceleration=optional_deg("max_acceleration_deg_s2"),
        gear_ratio=check_finite(d.get("gear_ratio", 1.0), f"{f}.gear_ratio"),
        rotor_inertia=check_finite(d.get("rotor_inertia_kgm2", 0.0), f"{f}.rotor_inertia_kgm2"),
    )


def _drive(d: Any, n: int) -> ParallelDrive:
    f = "parallel_drive"
    check_keys(
        d, f, required=("name", "frames", "actuator_to_joint"), optional=("loop_closures", "notes")
    )
    frames_d = d["frames"]
    if not isinstance(frames_d, Mapping):
        raise ModelError(f"{f}.frames: expected a mapping of frame name -> definition")
    frames = []
    for name, fd in frames_d.items():
        ff = f"{f}.frames.{name}"
        check_keys(fd, ff, required=("parent", "angle"), optional=("xyz_m", "rpy_deg"))
        ang = check_keys(
            fd["angle"], f"{ff}.angle", required=("coefficients",), optional=("offset_deg",)
        )
        frames.append(
            DriveFrame(
                name=str(name),
                parent=str(fd["parent"]),
                xyz=_vec(fd.get("xyz_m", [0, 0, 0]), 3, f"{ff}.xyz_m"),
                rpy=_rpy_deg(fd.get("rpy_deg", [0, 0, 0]), f"{ff}.rpy_deg"),
                coefficients=_vec(ang["coefficients"], n, f"{ff}.angle.coefficients"),
                offset=_deg(ang.get("offset_deg", 0.0), f"{ff}.angle.offset_deg"),
            )
        )
    closures = []
    for name, cd in (d.get("loop_closures") or {}).items():
        cf = f"{f}.loop_closures.{name}"
        check_keys(cd, cf, required=("frame_a", "point_a_m", "frame_b", "point_b_m"))
        closures.append(
            LoopClosure(
                name=str(name),
                frame_a=str(cd["frame_a"]),
                point_a=_vec(cd["point_a_m"], 3, f"{cf}.point_a_m"),
                frame_b=str(cd["frame_b"]),
                point_b=_vec(cd["point_b_m"], 3, f"{cf}.point_b_m"),
            )
        )
    a2j = check_keys(
        d["actuator_to_joint"],
        f"{f}.actuator_to_joint",
        required=("matrix",),
        optional=("offset_deg",),
    )
    P = check_shape(a2j["matrix"], (n, n), f"{f}.actuator_to_joint.matrix")
    c = np.radians(_vec(a2j.get("offset_deg", [0.0] * n), n, f"{f}.actuator_to_joint.offset_deg"))
    return ParallelDrive(
        str(d["name"]), tuple(frames), tuple(closures), frozen_array(P), frozen_array(c)
    )


def arm_from_dict(data: Mapping[str, Any]) -> Arm:
    """Build an :class:`Arm` from the YAML structure documented in ``docs/arm-format.md``.

    Raises
    ------
    ModelError
        Naming the field, for unknown keys, wrong shapes and unphysical values.
    """
    check_keys(
        data,
        "arm",
        required=("name", "dh", "joints", "bodies"),
        optional=("tool", "parallel_drive", "gravity_m_s2", "notes", "description"),
    )
    dh_rows = data["dh"]
    if not isinstance(dh_rows, Sequence) or isinstance(dh_rows, str):
        raise ModelError("dh: expected a list of rows")
    dh = []
    for i, row in enumerate(dh_rows):
        f = f"dh[{i}]"
        check_keys(row, f, required=("alpha_deg", "a_m", "d_m"), optional=("theta_offset_deg",))
        dh.append(
            DHRow(
                alpha=_deg(row["alpha_deg"], f"{f}.alpha_deg"),
                a=check_finite(row["a_m"], f"{f}.a_m"),
                d=check_finite(row["d_m"], f"{f}.d_m"),
                theta_offset=_deg(row.get("theta_offset_deg", 0.0), f"{f}.theta_offset_deg"),
            )
        )
    joints_d = data["joints"]
    if not isinstance(joints_d, Mapping):
        raise ModelError("joints: expected a mapping of joint name -> limits")
    joints = tuple(_joint(str(k), v) for k, v in joints_d.items())
    n = len(dh)
    drive = _drive(data["parallel_drive"], n) if data.get("parallel_drive") is not None else None
    bodies_d = data["bodies"]
    if not isinstance(bodies_d, Mapping):
        raise ModelError("bodies: expected a mapping of body name -> mass properties")
    frames = {f"link{i + 1}" for i in range(n)} | (
        {fr.name for fr in drive.frames} if drive else set()
    )
    bodies = tuple(_body(str(k), v, frames) for k, v in bodies_d.items())
    tool = _transform(data.get("tool") or {}, "tool")
    notes = data.get("notes") or {}
    if not isinstance(notes, Mapping):
        raise ModelError("notes: expected a mapping of topic -> text")
    return Arm(
        name=str(data["name"]),
        dh=tuple(dh),
        joints=joints,
        bodies=bodies,
        tool=tool,
        drive=drive,
        gravity=_vec(data.get("gravity_m_s2", [0.0, 0.0, -9.81]), 3, "gravity_m_s2"),
        notes={str(k): str(v) for k, v in notes.items()},
    )


def available_presets() -> tuple[str, ...]:
    """Names of the built-in arms (``load_arm(name)``)."""
    return tuple(sorted(p.stem for p in _PRESET_DIR.glob("*.yaml")))


def load_arm(source: str | Path | Mapping[str, Any]) -> Arm:
    """Load an arm from a built-in preset name, a YAML file path or a mapping.

    ``load_arm("thesis")`` is the source's arm (docs/source.md §5) with its five-bar drive.

    Raises
    ------
    ModelError
        For an unknown preset, an unreadable file or an invalid description.
    """
    if isinstance(source, Mapping):
        return arm_from_dict(source)
    path = Path(source)
    if not path.suffix and not path.exists():
        preset = _PRESET_DIR / f"{source}.yaml"
        if not preset.exists():
            raise ModelError(
                f"arm: unknown preset {str(source)!r} (presets: {', '.join(available_presets())})"
            )
        path = preset
    try:
        text = path.read_text()
    except OSError as exc:
        raise ModelError(f"arm: cannot read {path}: {exc.strerror}") from exc
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ModelError(f"arm: {path} is not valid YAML: {exc}") from exc
    if not isinstance(data, Mapping):
        raise ModelError(f"arm: {path} must hold a mapping at the top level")
    return arm_from_dict(data)
