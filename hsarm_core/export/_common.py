"""Shared parts of the URDF and MJCF exports: number formatting, the tree as the files see it,
the coordinate maps, inertials and provenance comments (see :mod:`hsarm_core.export`)."""

from __future__ import annotations

import dataclasses
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from scipy.spatial.transform import Rotation

from ..arm import Arm, rot_z
from ..errors import ExportError, ModelError
from ..io import atomic_write_text

ROOT_LINK = "base"
TOOL_LINK = "tool"
Actuators = Literal["joint", "actuator", "none"]


# --- small helpers --------------------------------------------------------------------


def _num(x: float) -> str:
    """A float as the shortest string that reads back exactly (tiny noise snapped to 0)."""
    x = float(x)
    if abs(x) < 1e-15:
        return "0"
    r = repr(x)
    return r[:-2] if r.endswith(".0") else r


def _nums(xs: Sequence[float]) -> str:
    return " ".join(_num(x) for x in xs)


def _linear_text(coefficients: Sequence[float], offset: float) -> str:
    """``a . q + b`` as text, e.g. ``q2 + q3 + 1.5707963267948966``."""
    text = ""
    for i, a in enumerate(coefficients):
        if a == 0.0:
            continue
        mag = "" if abs(a) == 1.0 else f"{_num(abs(a))} "
        sign = "-" if a < 0 else "+"
        text += f" {sign} {mag}q{i + 1}" if text else f"{'-' if a < 0 else ''}{mag}q{i + 1}"
    if offset != 0.0 or not text:
        sign = "-" if offset < 0 else "+"
        text += f" {sign} {_num(abs(offset))}" if text else _num(offset)
    return text


def _comment_text(text: str) -> str:
    """Text made safe for an XML comment (no ``--``, no trailing ``-``)."""
    text = " ".join(str(text).split())
    while "--" in text:
        text = text.replace("--", "- -")
    return f" {text} "


def rpy_from_matrix(R: np.ndarray) -> np.ndarray:
    """Roll-pitch-yaw angles [rad] of a rotation, URDF convention ``R = Rz(y) Ry(p) Rx(r)``.

    The inverse of :func:`hsarm_core.arm.rpy_matrix`; at pitch = +-90 deg (gimbal lock)
    the roll is set to 0.

    Parameters
    ----------
    R : ndarray, shape (3, 3)

    Returns
    -------
    rpy : ndarray, shape (3,) [rad]
    """
    R = np.asarray(R, dtype=float)
    cp = math.hypot(R[0, 0], R[1, 0])
    p = math.atan2(-R[2, 0], cp)
    if cp < 1e-12:
        return np.array([0.0, p, math.atan2(-R[0, 1], R[1, 1])])
    return np.array([math.atan2(R[2, 1], R[2, 2]), p, math.atan2(R[1, 0], R[0, 0])])


def _quat(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix, w >= 0 (MuJoCo order)."""
    x, y, z, w = Rotation.from_matrix(np.asarray(R, dtype=float)).as_quat()
    q = np.array([w, x, y, z])
    return -q if w < 0 else q


def _pretty(root: ET.Element) -> str:
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _write_atomic(text: str, path: str | os.PathLike[str]) -> Path:
    """Write ``text`` to a temporary file beside ``path`` and rename it over ``path``."""
    path = Path(path)
    directory = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise ExportError(f"{path}: is a directory, expected a file path")
    if not directory.is_dir():
        raise ExportError(f"{path}: the directory {directory} does not exist or is not a directory")
    try:
        return atomic_write_text(path, text)
    except OSError as exc:
        raise ExportError(f"{path}: cannot write ({exc.strerror or exc})") from exc


# --- the tree as the exports see it ----------------------------------------------------


@dataclass(frozen=True, slots=True)
class TreeCoordinates:
    """Joint coordinates of an exported model as a constant map of the DH angles.

    ``q_tree = matrix @ q + offset`` [rad] for the file's revolute joints ``joints`` in
    this order; velocities and accelerations map by ``matrix`` alone. By virtual work
    the DH-coordinate mass matrix and torques are ``matrix.T @ M_tree @ matrix`` and
    ``matrix.T @ tau_tree``.

    Attributes
    ----------
    joints : tuple of str
        Joint names in the exported file, one per row.
    matrix : ndarray, shape (K, n)
    offset : ndarray, shape (K,) [rad]
    """

    joints: tuple[str, ...]
    matrix: np.ndarray
    offset: np.ndarray

    def tree_positions(self, q: Any) -> np.ndarray:
        """``G q + g0`` for q of shape (n,) or (N, n) [rad] -> shape (K,) or (N, K)."""
        return np.asarray(q, dtype=float) @ self.matrix.T + self.offset

    def tree_rates(self, qd: Any) -> np.ndarray:
        """``G qd`` for rates of shape (n,) or (N, n) -> shape (K,) or (N, K)."""
        return np.asarray(qd, dtype=float) @ self.matrix.T

    def reduce_matrix(self, M_tree: Any) -> np.ndarray:
        """``G^T M_tree G``, shape (n, n) or (N, n, n), for M_tree (K, K) or (N, K, K)."""
        G = self.matrix
        return np.einsum("ki,...kl,lj->...ij", G, np.asarray(M_tree, dtype=float), G)

    def reduce_forces(self, tau_tree: Any) -> np.ndarray:
        """``G^T tau_tree``, shape (n,) or (N, n), for tau_tree (K,) or (N, K) [N m]."""
        return np.asarray(tau_tree, dtype=float) @ self.matrix


@dataclass(frozen=True, slots=True)
class _Frame:
    """One exported frame: fixed pose on its parent, then Rz(coefficients . q + offset)."""

    name: str
    parent: str  # ROOT_LINK for the first DH frame
    R_fix: np.ndarray
    p_fix: np.ndarray
    coefficients: np.ndarray
    offset: float
    joint: str  # name of the joint that turns it
    dh_index: int  # DH joint index, or -1 for a drive frame


def _frames(arm: Arm) -> list[_Frame]:
    """The tree of ``arm.nodes`` with DH theta offsets folded into the fixed poses."""
    names = arm.frame_names
    reserved = {ROOT_LINK, TOOL_LINK}
    used_joints = {j.name for j in arm.joints}
    out = []
    for k, node in enumerate(arm.nodes):
        if node.name in reserved:
            raise ModelError(
                f"parallel_drive.frames.{node.name}: the name is reserved for the exported "
                f"{'root' if node.name == ROOT_LINK else 'tool'} link"
            )
        parent = ROOT_LINK if node.parent < 0 else names[node.parent]
        if k < arm.n_joints:
            R = node.R_fix @ rot_z(node.offset)
            out.append(
                _Frame(
                    node.name, parent, R, node.p_fix, node.coefficients, 0.0, arm.joints[k].name, k
                )
            )
        else:
            joint = f"{node.name}_joint"
            if joint in used_joints:
                raise ModelError(
                    f"joints.{joint}: clashes with the joint exported for drive frame {node.name!r}"
                )
            out.append(
                _Frame(
                    node.name,
                    parent,
                    node.R_fix,
                    node.p_fix,
                    node.coefficients,
                    float(node.offset),
                    joint,
                    -1,
                )
            )
    return out


def _is_fixed(fr: _Frame) -> bool:
    """A drive frame whose angle is a constant (exported as a fixed joint / welded body)."""
    return fr.dh_index < 0 and not np.any(fr.coefficients)


def _coordinates(frames: list[_Frame]) -> TreeCoordinates:
    return TreeCoordinates(
        tuple(f.joint for f in frames),
        np.array([f.coefficients for f in frames], dtype=float),
        np.array([f.offset for f in frames], dtype=float),
    )


def _frame_inertial(
    arm: Arm, frame: str, *, own: bool = False
) -> tuple[float, np.ndarray, np.ndarray, list[str]]:
    """Mass [kg], centre of mass [m] and inertia about it [kg m^2] of a frame's bodies.

    Several bodies on one frame are combined by the parallel-axis theorem. ``own=True``:
    only the bodies without a shape (those with one are written as bodies of their
    own, :func:`_shaped_bodies`); else all of them (what moves with the frame).
    """
    bodies = [
        b
        for b in arm.bodies
        if b.frame == frame
        and (b.mass > 0 or np.any(b.inertia))
        and not (own and b.shape is not None)
    ]
    notes = [
        f"body {b.name}: {b.mass:g} kg" + (f" ({b.source})" if b.source else "") for b in bodies
    ]
    if len(bodies) == 1:  # exactly the body's numbers, no rounding
        return float(bodies[0].mass), bodies[0].com.copy(), bodies[0].inertia.copy(), notes
    m = float(sum(b.mass for b in bodies))
    if m > 0:
        c = sum(b.mass * b.com for b in bodies) / m
    else:
        c = np.zeros(3)
    inertia = np.zeros((3, 3))
    for b in bodies:
        d = b.com - c
        inertia = inertia + b.inertia + b.mass * (d @ d * np.eye(3) - np.outer(d, d))
    return m, np.asarray(c, dtype=float), 0.5 * (inertia + inertia.T), notes


def _shaped_bodies(arm: Arm, frame: str) -> list[Any]:
    """The bodies on ``frame`` with a drawn shape: each is exported as a body of its own,
    fixed to the frame, with its mass, centre of mass, inertia and geometry."""
    return [b for b in arm.bodies if b.frame == frame and b.shape is not None]


def _check_shaped_names(arm: Arm, frames: Sequence[str]) -> None:
    """A shaped body's exported name must not clash with a frame or the root/tool."""
    taken = set(frames) | {ROOT_LINK, TOOL_LINK}
    for b in arm.bodies:
        if b.shape is not None and b.name in taken:
            raise ModelError(
                f"bodies.{b.name}: exported as a body of its own, its name clashes with a "
                "frame or the root/tool link; rename the body"
            )


def _shape_text(b: Any) -> str:
    """A comment on a shaped body: mass, shape and sizes, where they come from."""
    sh = b.shape
    dims = ", ".join(f"{k} {_num(v)} m" for k, v in sh.dimensions.items())
    kind, _ = sh.primitive()
    text = (
        f"body {b.name}: {_num(b.mass)} kg"
        + (f" ({b.source})" if b.source else "")
        + f"; shape {sh.kind} ({dims}), geometry: the {kind} of its outer size"
    )
    if sh.kind.endswith("_tube"):
        text += " (the inertial is the hollow tube's)"
    return text + (f"; {sh.note}" if sh.note else "")


def _single_joint(fr: _Frame) -> tuple[int, float] | None:
    """``(j, multiplier)`` if the frame's angle is ``multiplier * q_j + offset``, else None."""
    nz = np.flatnonzero(fr.coefficients)
    if nz.size == 0:
        return None
    if nz.size > 1:
        raise ModelError(
            f"parallel_drive.frames.{fr.name}.angle: URDF mimic joints follow one joint, but "
            f"this frame turns with joints {', '.join(str(i + 1) for i in nz)} "
            f"(coefficients {fr.coefficients.tolist()})"
        )
    return int(nz[0]), float(fr.coefficients[nz[0]])


def _urdf_frames(arm: Arm) -> list[_Frame]:
    """The tree with each mimic joint named ``<mimicked joint>_<frame>`` (``j3_crank``).

    Besides saying what the joint follows, the name sorts right after the mimicked
    joint's, so parsers that visit sibling joints in name order (urdfdom, and with it
    Pinocchio's ``mimic=True``) meet the mimicked joint first.
    """
    used = {j.name for j in arm.joints}
    out = []
    for fr in _frames(arm):
        single = None if fr.dh_index >= 0 else _single_joint(fr)
        if single is not None:
            name = f"{arm.joints[single[0]].name}_{fr.name}"
            if name in used:
                raise ModelError(
                    f"joints.{name}: clashes with the mimic joint exported for drive frame "
                    f"{fr.name!r}"
                )
            used.add(name)
            fr = dataclasses.replace(fr, joint=name)
        out.append(fr)
    return out


def _angle_range(arm: Arm, coefficients: np.ndarray, offset: float) -> tuple[float, float]:
    """Interval of ``a . q + b`` over the box of DH joint limits [rad]."""
    lo = offset + float(np.sum(np.minimum(coefficients * arm.lower, coefficients * arm.upper)))
    hi = offset + float(np.sum(np.maximum(coefficients * arm.lower, coefficients * arm.upper)))
    return lo, hi


def _header_comments(arm: Arm, kind: str) -> list[str]:
    from .. import __version__

    lines = [
        f"{kind} of arm {arm.name!r}, exported by hsarm {__version__}. SI units: m, kg, "
        "kg m^2, rad, rad/s. Joint variables are the DH joint angles q (Table 4.1, docs/source.md §5.1, "
        "theta3 relative), theta offsets folded into the joint origins.",
    ]
    for key, text in arm.notes.items():
        lines.append(f"note {key}: {text}")
    return lines


def _loop_comments(arm: Arm, closing: str) -> list[str]:
    if arm.drive is None:
        return []
    lines = []
    for lc in arm.drive.loop_closures:
        lines.append(
            f"Closed loop of parallel drive {arm.drive.name!r}, joint {lc.name!r}: point "
            f"({_nums(lc.point_a)}) m in {lc.frame_a} coincides with point "
            f"({_nums(lc.point_b)}) m in {lc.frame_b} at every configuration. {closing}"
        )
    return lines
