"""The URDF export (serial tree, mimic joints, the loop cut and documented).

See :mod:`hsarm_core.export` for the conventions."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..arm import Arm, rot_z
from ..errors import ModelError
from ._common import (
    ROOT_LINK,
    TOOL_LINK,
    TreeCoordinates,
    _angle_range,
    _check_shaped_names,
    _comment_text,
    _coordinates,
    _frame_inertial,
    _header_comments,
    _is_fixed,
    _loop_comments,
    _num,
    _nums,
    _pretty,
    _shape_text,
    _shaped_bodies,
    _single_joint,
    _urdf_frames,
    _write_atomic,
    rpy_from_matrix,
)

# --- URDF --------------------------------------------------------------------------------


def urdf_coordinates(arm: Arm) -> TreeCoordinates:
    """Joint coordinates of :func:`urdf_string` when mimic tags are ignored.

    One row per tree frame in ``arm.nodes`` order: the DH joints (identity rows) and
    the drive frames' ``c q_j + b`` (thesis: ``j3_crank = q3 + pi/2``,
    ``j3_coupler = -q3 - pi/2``).

    Returns
    -------
    TreeCoordinates
    """
    return _coordinates([f for f in _urdf_frames(arm) if not _is_fixed(f)])


def urdf_string(arm: Arm, *, effort_limits: Sequence[float] | None = None) -> str:
    """The arm as a URDF document (the serial tree, parallel-drive loops cut open).

    Parameters
    ----------
    arm : Arm
    effort_limits : sequence of float, shape (n,) [N m], optional
        Joint torque limits for the ``<limit effort>`` attribute. hsarm's arm model
        carries none (motors and gears live in the hardware catalogue), so by default
        ``effort="0"`` is written and a comment says it means "not specified".

    Returns
    -------
    str
        The URDF XML.

    Raises
    ------
    ModelError
        If a drive frame turns with several DH joints (no URDF mimic form), a frame uses
        a reserved name (``base``, ``tool``) or ``effort_limits`` has the wrong shape.
    """
    effort = _effort_limits(arm, effort_limits)
    frames = _urdf_frames(arm)
    _check_shaped_names(arm, [f.name for f in frames])
    robot = ET.Element("robot", name=arm.name)
    for text in _urdf_comments(arm, given_effort=effort_limits is not None):
        robot.append(ET.Comment(_comment_text(text)))
    ET.SubElement(robot, "link", name=ROOT_LINK)
    for fr in frames:
        _add_link(robot, arm, fr.name)
    ET.SubElement(robot, "link", name=TOOL_LINK)
    for fr in frames:
        _add_joint(robot, arm, fr, effort)
    for fr in frames:
        for b in _shaped_bodies(arm, fr.name):
            _add_shaped_body(robot, b)
    tool = ET.SubElement(robot, "joint", name=f"{TOOL_LINK}_joint", type="fixed")
    ET.SubElement(
        tool, "origin", xyz=_nums(arm.tool[:3, 3]), rpy=_nums(rpy_from_matrix(arm.tool[:3, :3]))
    )
    ET.SubElement(tool, "parent", link=f"link{arm.n_joints}")
    ET.SubElement(tool, "child", link=TOOL_LINK)
    return _pretty(robot)


def _effort_limits(arm: Arm, effort_limits: Sequence[float] | None) -> np.ndarray:
    n = arm.n_joints
    if effort_limits is None:
        return np.zeros(n)
    effort = np.asarray(effort_limits, dtype=float)
    if effort.shape != (n,) or not np.all(np.isfinite(effort)) or np.any(effort < 0):
        raise ModelError(
            f"effort_limits: expected {n} finite values >= 0 [N m], got {list(effort_limits)}"
        )
    return effort


def _urdf_comments(arm: Arm, *, given_effort: bool) -> list[str]:
    """The document's comments: the arm, gravity and conventions, the cut loops."""
    notes = (
        f"URDF has no gravity: this arm's is ({_nums(arm.gravity)}) "
        "m/s^2 in the base frame. "
        "Inertials: origin at the centre of mass, inertia about it in the link's "
        "axes. Effort limits "
        + ("from the caller [N m]." if given_effort else "0 = not specified.")
        + (
            ""
            if all(j.max_velocity is not None for j in arm.joints)
            else " Velocity limit 0 = not specified (the arm gives none)."
        )
    )
    loops = _loop_comments(
        arm,
        "URDF cannot express a closed loop, so this joint is cut: the tree below is open and "
        "the mimic joints hold the parallelogram (each drive frame's angle is a constant "
        "linear function of one DH angle, which keeps the loop closed exactly).",
    )
    return [*_header_comments(arm, "URDF"), notes, *loops]


def _add_link(robot: ET.Element, arm: Arm, name: str) -> None:
    """A ``<link>`` with the inertial of the frame's bodies that have no shape."""
    link = ET.SubElement(robot, "link", name=name)
    m, c, inertia, notes = _frame_inertial(arm, name, own=True)
    for text in notes:
        link.append(ET.Comment(_comment_text(text)))
    if not notes:
        return
    _add_inertial(link, m, c, inertia)


def _add_shaped_body(robot: ET.Element, b: Any) -> None:
    """A body with a shape: its own link (inertial, visual, collision), fixed to its frame."""
    link = ET.SubElement(robot, "link", name=b.name)
    link.append(ET.Comment(_comment_text(_shape_text(b))))
    if b.mass > 0 or np.any(b.inertia):
        _add_inertial(link, b.mass, b.com, b.inertia)
    kind, size = b.shape.primitive()
    xyz, rpy = _nums(b.shape.origin), _nums(rpy_from_matrix(b.shape.axes))
    for tag in ("visual", "collision"):
        el = ET.SubElement(link, tag)
        ET.SubElement(el, "origin", xyz=xyz, rpy=rpy)
        geom = ET.SubElement(el, "geometry")
        if kind == "cylinder":
            ET.SubElement(geom, "cylinder", radius=_num(size[0]), length=_num(size[1]))
        elif kind == "box":
            ET.SubElement(geom, "box", size=_nums(size))
        else:
            ET.SubElement(geom, "sphere", radius=_num(size[0]))
    joint = ET.SubElement(robot, "joint", name=f"{b.name}_fixed", type="fixed")
    ET.SubElement(joint, "origin", xyz="0 0 0", rpy="0 0 0")
    ET.SubElement(joint, "parent", link=b.frame)
    ET.SubElement(joint, "child", link=b.name)


def _add_inertial(link: ET.Element, m: float, c: np.ndarray, inertia: np.ndarray) -> None:
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "origin", xyz=_nums(c), rpy="0 0 0")
    ET.SubElement(inertial, "mass", value=_num(m))
    ET.SubElement(
        inertial,
        "inertia",
        ixx=_num(inertia[0, 0]),
        ixy=_num(inertia[0, 1]),
        ixz=_num(inertia[0, 2]),
        iyy=_num(inertia[1, 1]),
        iyz=_num(inertia[1, 2]),
        izz=_num(inertia[2, 2]),
    )


def _add_joint(robot: ET.Element, arm: Arm, fr: Any, effort: np.ndarray) -> None:
    """The ``<joint>`` into a frame: revolute (DH), mimic (drive frame) or fixed."""
    single = None if fr.dh_index >= 0 else _single_joint(fr)
    fixed = fr.dh_index < 0 and single is None
    joint = ET.SubElement(robot, "joint", name=fr.joint, type="fixed" if fixed else "revolute")
    R = fr.R_fix @ rot_z(fr.offset) if fixed else fr.R_fix
    ET.SubElement(joint, "origin", xyz=_nums(fr.p_fix), rpy=_nums(rpy_from_matrix(R)))
    ET.SubElement(joint, "parent", link=fr.parent)
    ET.SubElement(joint, "child", link=fr.name)
    if fixed:
        joint.append(ET.Comment(_comment_text("drive frame with a constant angle")))
        return
    ET.SubElement(joint, "axis", xyz="0 0 1")
    if fr.dh_index >= 0:
        j = arm.joints[fr.dh_index]
        lo, hi, vel, eff = j.lower, j.upper, j.max_velocity or 0.0, effort[fr.dh_index]
    else:
        assert single is not None
        k, mult = single
        lo, hi = _angle_range(arm, fr.coefficients, fr.offset)
        vel = abs(mult) * (arm.joints[k].max_velocity or 0.0)
        eff = 0.0
        ET.SubElement(
            joint, "mimic", joint=arm.joints[k].name, multiplier=_num(mult), offset=_num(fr.offset)
        )
    ET.SubElement(
        joint, "limit", lower=_num(lo), upper=_num(hi), velocity=_num(vel), effort=_num(eff)
    )


def export_urdf(
    arm: Arm, path: str | os.PathLike[str], *, effort_limits: Sequence[float] | None = None
) -> Path:
    """Write :func:`urdf_string` to ``path`` atomically (temporary file, then rename).

    Parameters
    ----------
    arm : Arm
    path : str or PathLike
        The ``.urdf`` file; its directory must exist. An existing file is replaced only
        once the new one is completely written.
    effort_limits : sequence of float, shape (n,) [N m], optional
        See :func:`urdf_string`.

    Returns
    -------
    Path
        The written path.

    Raises
    ------
    ExportError
        If the file cannot be written (missing directory, no permission, ...).
    """
    return _write_atomic(urdf_string(arm, effort_limits=effort_limits), path)
