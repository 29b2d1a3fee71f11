"""The MJCF export (the loop closed by a connect equality, armature on actuator hinges).

See :mod:`hsarm_core.export` for the conventions."""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..arm import Arm, rot_z
from ..errors import ModelError
from ._common import (
    ROOT_LINK,
    TOOL_LINK,
    Actuators,
    TreeCoordinates,
    _check_shaped_names,
    _comment_text,
    _coordinates,
    _Frame,
    _frame_inertial,
    _frames,
    _header_comments,
    _is_fixed,
    _linear_text,
    _loop_comments,
    _num,
    _nums,
    _pretty,
    _quat,
    _shape_text,
    _shaped_bodies,
    _write_atomic,
)

# --- MJCF ---------------------------------------------------------------------------------


def _is_coaxial_pivot(fr: _Frame) -> bool:
    """True if the frame's fixed pose is a rotation about, and a shift along, the parent's z."""
    R, p = fr.R_fix, fr.p_fix
    return bool(
        abs(R[2, 2] - 1.0) < 1e-12
        and np.all(np.abs(R[2, :2]) < 1e-12)
        and np.all(np.abs(R[:2, 2]) < 1e-12)
        and np.all(np.abs(p[:2]) < 1e-12)
    )


def _actuator_rows(arm: Arm) -> np.ndarray:
    """Rows r_k with ``phi_k = r_k . q + const`` (the rows of P^-1), shape (n, n)."""
    return np.linalg.inv(arm.actuator_matrix)


def _mjcf_frames(arm: Arm) -> tuple[list[_Frame], list[str | None]]:
    """The tree re-attached so actuator angles are hinge angles, and each actuator's hinge.

    A drive frame that pivots coaxially on its parent is lifted to the grandparent
    (angles add) while that makes its angle an actuator angle ``r_k . q``; returns the
    frames (parents before children) and, per actuator k, the name of the hinge whose
    angle is phi_k, or None when no hinge measures it.
    """
    frames = _frames(arm)
    rows = _actuator_rows(arm)
    by_name = {f.name: f for f in frames}

    def matches(coeffs: np.ndarray) -> int | None:
        for k, r in enumerate(rows):
            if np.allclose(coeffs, r, atol=1e-12, rtol=0.0):
                return k
        return None

    for i, fr in enumerate(frames):
        if fr.dh_index >= 0 or matches(fr.coefficients) is not None:
            continue
        cur = fr
        while cur.parent != ROOT_LINK and _is_coaxial_pivot(cur):
            par = by_name[cur.parent]
            cur = _Frame(
                cur.name,
                par.parent,
                par.R_fix @ cur.R_fix,
                par.p_fix + par.R_fix @ cur.p_fix,
                par.coefficients + cur.coefficients,
                par.offset + cur.offset,
                cur.joint,
                -1,
            )
            if matches(cur.coefficients) is not None:
                frames[i] = cur
                by_name[cur.name] = cur
                break
    hinge: list[str | None] = [None] * arm.n_joints
    for fr in frames:  # DH hinges first (they come first), so a DH joint wins a tie
        k = matches(fr.coefficients)
        if k is not None and hinge[k] is None:
            hinge[k] = fr.joint
    # a motor with reflected inertia whose actuator angle no hinge measures: a rotor hinge
    # on the base turning with phi_k, held to the arm by a fixed-tendon equality
    used = {f.name for f in frames} | {f.joint for f in frames}
    c = arm.actuator_offset
    for k, j in enumerate(arm.joints):
        if hinge[k] is None and j.reflected_inertia > 0.0:
            name = f"{ROTOR_PREFIX}{k + 1}"
            if name in used or f"{name}_joint" in used:
                raise ModelError(
                    f"frame {name}: the name is taken; the MJCF rotor of motor {k + 1} needs it"
                )
            frames.append(
                _Frame(name, ROOT_LINK, np.eye(3), np.zeros(3), rows[k].copy(),
                       float(-rows[k] @ c), f"{name}_joint", -1)
            )  # fmt: skip
            hinge[k] = f"{name}_joint"
    # parents before children: a lifted frame's new parent precedes it already
    return frames, hinge


ROTOR_PREFIX = "rotor"
"""Name of the rotor hinge body of motor k: ``rotor<k>`` (joint ``rotor<k>_joint``)."""


def _is_rotor(fr: _Frame) -> bool:
    return fr.parent == ROOT_LINK and fr.dh_index < 0 and fr.name.startswith(ROTOR_PREFIX)


def mjcf_coordinates(arm: Arm) -> TreeCoordinates:
    """Joint coordinates of :func:`mjcf_string` (MuJoCo's qpos order), ``q_tree = G q + g0``.

    For the thesis arm: ``j1 .. j6`` (the DH angles), ``crank_joint = q2 + q3 + pi/2``
    (the absolute crank angle phi3 that motor 3 turns) and
    ``coupler_joint = -q3 - pi/2``.

    Returns
    -------
    TreeCoordinates
    """
    frames, _ = _mjcf_frames(arm)
    return _coordinates([f for f in _depth_first(frames) if not _is_fixed(f)])


def _depth_first(frames: list[_Frame]) -> list[_Frame]:
    """Frames in the order MuJoCo numbers their hinges (depth first, children in order)."""
    children: dict[str, list[_Frame]] = {}
    for f in frames:
        children.setdefault(f.parent, []).append(f)
    out: list[_Frame] = []

    def visit(name: str) -> None:
        for c in children.get(name, []):
            out.append(c)
            visit(c.name)

    visit(ROOT_LINK)
    return out


def _check_drive_frames_held(
    arm: Arm, frames: list[_Frame], children: dict[str, list[_Frame]]
) -> None:
    """Every drive hinge must be held by a loop closure in its subtree, else it is free."""
    closure_frames = (
        {f for lc in arm.drive.loop_closures for f in (lc.frame_a, lc.frame_b)}
        if arm.drive is not None
        else set()
    )

    def subtree(name: str) -> set[str]:
        out = {name}
        for c in children.get(name, []):
            out |= subtree(c.name)
        return out

    for fr in frames:
        if _is_rotor(fr):  # held by its tendon equality
            continue
        if fr.dh_index < 0 and not _is_fixed(fr) and not subtree(fr.name) & closure_frames:
            raise ModelError(
                f"parallel_drive.frames.{fr.name}: no loop closure holds this frame, so its "
                "MuJoCo hinge would turn freely; add the loop closure of its drive"
            )


def _transform(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


# MuJoCo's compiler refuses a moving body whose mass is below mjMINVAL (1e-15) and a
# principal moment of about that size (both measured with mujoco 4.0); these margins keep
# the export clear of its thresholds.
_MIN_MASS = 1e-12  # kg
_MIN_MOMENT = 1e-13  # kg m^2
_FLAT = 1e-9  # relative triangle margin under which MuJoCo's own eigen-solve may fail


@dataclass(frozen=True)
class _Plan:
    """What :func:`mjcf_string` writes, worked out before any XML is made."""

    arm: Arm
    frames: list[_Frame]
    hinge: list[str | None]
    children: dict[str, list[_Frame]]
    sites: dict[str, list[tuple[str, np.ndarray]]]
    inertials: dict[str, tuple[float, np.ndarray, np.ndarray, list[str]]]
    armature: dict[str, float]
    folded: dict[str, float]


def _reflected_armature(
    arm: Arm, hinge: list[str | None], actuators: Actuators
) -> dict[str, float]:
    """Reflected drive inertia per actuator hinge [kg m^2]; every motor needs its hinge."""
    armature: dict[str, float] = {}
    for k, j in enumerate(arm.joints):
        if j.reflected_inertia > 0.0 or actuators == "actuator":
            if hinge[k] is None:
                raise ModelError(
                    f"joints.{j.name}: no hinge of the MJCF tree turns with actuator angle "
                    f"phi{k + 1} = {_actuator_rows(arm)[k].tolist()} . q, so its "
                    f"{'motor' if actuators == 'actuator' else 'reflected inertia'} cannot be "
                    "placed; the parallel drive needs a frame pivoting coaxially with that motor"
                )
            if j.reflected_inertia > 0.0:
                armature[hinge[k]] = j.reflected_inertia  # type: ignore[index]
    return armature


def _fold_massless_inertia(arm: Arm, fr: _Frame, inertial: tuple) -> float:
    """The axis inertia [kg m^2] of a frame whose bodies have inertia but no mass.

    MuJoCo refuses such a body. On a hinge whose axis is fixed in the world (a frame on
    the base) the body only ever turns about that axis, so its whole contribution to the
    dynamics is ``I_zz qdd`` on its own coordinate (``w x I w`` has no z component for
    ``w`` along z): exactly a hinge armature. Anywhere else the export refuses.
    """
    m, c, inertia, _ = inertial
    names = ", ".join(b.name for b in arm.bodies if b.frame == fr.name)
    if fr.parent != ROOT_LINK or _is_fixed(fr):
        raise ModelError(
            f"frame {fr.name} (bodies {names}): mass {m:g} kg with non-zero inertia, which "
            "MuJoCo rejects for a moving body; only a body turning about a base-fixed axis "
            "can be written (as hinge armature); give it its mass"
        )
    return float(inertia[2, 2] + m * (c[0] ** 2 + c[1] ** 2))


def _plan(arm: Arm, actuators: Actuators) -> _Plan:
    frames, hinge = _mjcf_frames(arm)
    _check_shaped_names(arm, [f.name for f in frames])
    armature = _reflected_armature(arm, hinge, actuators)
    children: dict[str, list[_Frame]] = {}
    for f in frames:
        children.setdefault(f.parent, []).append(f)
    _check_drive_frames_held(arm, frames, children)
    sites: dict[str, list[tuple[str, np.ndarray]]] = {}
    if arm.drive is not None:
        for lc in arm.drive.loop_closures:
            sites.setdefault(lc.frame_a, []).append((f"{lc.name}_a", lc.point_a))
            sites.setdefault(lc.frame_b, []).append((f"{lc.name}_b", lc.point_b))
    inertials = {f.name: _frame_inertial(arm, f.name) for f in frames}
    for f in frames:
        if _is_rotor(f):
            inertials[f.name] = (
                _MIN_MASS, np.zeros(3), _MIN_MOMENT * np.eye(3),
                [f"the rotor hinge of a motor whose actuator angle no hinge of the tree measures: "
                 f"{f.joint} = {_linear_text(f.coefficients, f.offset)} (a fixed-tendon equality "
                 f"holds it there), its reflected inertia as armature; the body has MuJoCo's "
                 f"floor of {_MIN_MASS:g} kg and {_MIN_MOMENT:g} kg m^2 (a moving body needs "
                 "mass), the only inertia it adds"],
            )  # fmt: skip
    folded: dict[str, float] = {}
    for fr in frames:
        m, _, inertia, notes = inertials[fr.name]
        if m < _MIN_MASS and np.any(inertia):
            folded[fr.joint] = _fold_massless_inertia(arm, fr, inertials[fr.name])
            armature[fr.joint] = armature.get(fr.joint, 0.0) + folded[fr.joint]
            note = (
                f"its bodies' inertia about the hinge axis, {_num(folded[fr.joint])} kg m^2, "
                f"is written as armature of {fr.joint} (no mass; the axis is fixed in the world)"
            )
            inertials[fr.name] = (0.0, np.zeros(3), np.zeros((3, 3)), [*notes, note])
    return _Plan(arm, frames, hinge, children, sites, inertials, armature, folded)


def _inertial_attributes(
    arm: Arm, frame: str, m: float, c: np.ndarray, inertia: np.ndarray
) -> dict:
    """The ``<inertial>`` of a frame's bodies, or a ModelError for what MuJoCo would reject.

    ``fullinertia`` as a rule; for a nearly flat body (principal moments with
    ``A + B`` within rounding of ``C``, which MuJoCo's own eigen-solve may find violated)
    ``diaginertia`` in the principal axes, with ``C`` capped at ``A + B``.
    """
    names = ", ".join(b.name for b in arm.bodies if b.frame == frame)
    eig, V = np.linalg.eigh(inertia)
    if eig[0] < _MIN_MOMENT:
        raise ModelError(
            f"frame {frame}: the inertia of its bodies ({names}) about their centre of mass has "
            f"principal moments {np.round(eig, 12).tolist()} kg m^2; MuJoCo needs all > "
            f"{_MIN_MOMENT:g}"
        )
    margin = eig[0] + eig[1] - eig[2]
    if margin < -_FLAT * eig[2]:
        raise ModelError(
            f"frame {frame}: the principal moments {np.round(eig, 12).tolist()} kg m^2 of its "
            f"bodies ({names}) violate A + B >= C, which MuJoCo rejects"
        )
    attrs = {"pos": _nums(c), "mass": _num(m)}
    if margin >= _FLAT * eig[2]:
        attrs["fullinertia"] = _nums(
            [
                inertia[0, 0],
                inertia[1, 1],
                inertia[2, 2],
                inertia[0, 1],
                inertia[0, 2],
                inertia[1, 2],
            ]
        )
        return attrs
    if np.linalg.det(V) < 0:
        V[:, 0] = -V[:, 0]
    attrs["quat"] = _nums(_quat(V))
    attrs["diaginertia"] = _nums([eig[0], eig[1], min(eig[2], eig[0] + eig[1])])
    return attrs


def _document(arm: Arm, plan: _Plan, timestep: float) -> tuple[ET.Element, ET.Element]:
    """The ``<mujoco>`` root with its comments, compiler, option and defaults; the worldbody."""
    root = ET.Element("mujoco", model=arm.name)
    for text in _header_comments(arm, "MJCF"):
        root.append(ET.Comment(_comment_text(text)))
    coords = mjcf_coordinates(arm)
    qpos = "; ".join(
        f"{name} = {_linear_text(row, b)}"
        for name, row, b in zip(coords.joints, coords.matrix, coords.offset, strict=True)
    )
    root.append(
        ET.Comment(
            _comment_text(
                f"qpos = G q + g0: {qpos}. Drive hinges carry ref = g0 so qpos0 closes every "
                "loop; they have no range (the DH joint ranges bound them)."
            )
        )
    )
    values = "; ".join(f"{h}: {_num(v)}" for h, v in plan.armature.items())
    folded = "".join(
        f" {h} also carries {_num(v)} kg m^2 of a massless body on a base-fixed axis."
        for h, v in plan.folded.items()
    )
    root.append(
        ET.Comment(
            _comment_text(
                "armature = reflected drive inertia N^2 J_rotor [kg m^2], diagonal in actuator "
                "coordinates, so it sits on the hinge of each actuator angle (a five-bar's "
                "motor 3 on the crank, measured from the turret), never on a relative DH hinge "
                "it does not drive. "
                + (values if values else "This arm has no reflected drive inertia: no armature.")
                + folded
            )
        )
    )
    for text in _loop_comments(
        arm, "Kept closed here by the <connect> equality between the two sites of that name."
    ):
        root.append(ET.Comment(_comment_text(text)))
    ET.SubElement(root, "compiler", angle="radian", autolimits="true", inertiafromgeom="false")
    ET.SubElement(root, "option", timestep=_num(timestep), gravity=_nums(arm.gravity))
    default = ET.SubElement(root, "default")
    ET.SubElement(
        default,
        "geom",
        type="capsule",
        size="0.015",
        contype="0",
        conaffinity="0",
        group="1",
        rgba="0.6 0.6 0.7 1",
    )
    return root, ET.SubElement(root, "worldbody")


def _add_body(
    plan: _Plan,
    parent_el: ET.Element,
    fr: _Frame,
    T_acc: np.ndarray,
    inherited: list[tuple[_Frame, np.ndarray]],
) -> None:
    """Write frame ``fr`` whose fixed pose is relative to ``T_acc`` (merged massless frames)."""
    arm = plan.arm
    T_ref = T_acc @ _transform(fr.R_fix @ rot_z(fr.offset), fr.p_fix)
    m, c, inertia, notes = plan.inertials[fr.name]
    kids = plan.children.get(fr.name, [])
    if m <= 0.0 and not np.any(inertia):
        hosts = fr.name in plan.sites or fr.name == f"link{arm.n_joints}"
        if len(kids) != 1 or hosts:
            raise ModelError(
                f"frame {fr.name}: carries no mass, which MuJoCo rejects for a moving body, "
                "and cannot be merged into its child "
                + (
                    "(it holds the tool or a loop-closure site)"
                    if hosts
                    else f"(it has {len(kids)} child frames, merging needs exactly one)"
                )
                + "; give it a body"
            )
        _add_body(plan, parent_el, kids[0], T_ref, [*inherited, (fr, T_ref)])
        return
    attrs = _inertial_attributes(arm, fr.name, m, c, inertia)  # checks what moves with fr
    shaped = _shaped_bodies(arm, fr.name)
    body = ET.SubElement(
        parent_el, "body", name=fr.name, pos=_nums(T_ref[:3, 3]), quat=_nums(_quat(T_ref[:3, :3]))
    )
    if shaped:  # the frame's own inertial: its bodies without a shape
        m, c, inertia, notes = _frame_inertial(arm, fr.name, own=True)
        attrs = _point_or_body_inertial(m, c, inertia) if m > 0 else {}
    for text in notes:
        body.append(ET.Comment(_comment_text(text)))
    if attrs:
        ET.SubElement(body, "inertial", attrs)
    _add_hinges(plan, body, np.linalg.inv(T_ref), [*inherited, (fr, T_ref)])
    _add_attachments(plan, body, fr, kids)
    for b in shaped:
        _add_shaped_body(body, b)
    for kid in kids:
        _add_body(plan, body, kid, np.eye(4), [])


_RGBA = {"counterweight": "0.35 0.35 0.38 1"}
_RGBA_TUBE = "0.75 0.78 0.82 1"
_RGBA_PART = "0.85 0.45 0.2 1"


def _point_or_body_inertial(m: float, c: np.ndarray, inertia: np.ndarray) -> dict:
    """``<inertial>`` attributes of a body fixed to a moving frame (a welded child): a
    point mass (zero inertia) is allowed there; MuJoCo checks what moves with the hinge."""
    attrs = {"pos": _nums(c), "mass": _num(m)}
    eig, V = np.linalg.eigh(0.5 * (inertia + inertia.T))
    if eig[2] <= 0.0:
        attrs["diaginertia"] = "0 0 0"
        return attrs
    if np.linalg.det(V) < 0:
        V[:, 0] = -V[:, 0]
    eig = np.maximum(eig, 0.0)
    attrs["quat"] = _nums(_quat(V))
    attrs["diaginertia"] = _nums([eig[0], eig[1], min(eig[2], eig[0] + eig[1])])
    return attrs


def _add_shaped_body(parent: ET.Element, b) -> None:
    """A body with a shape as a child body without joints (welded to its frame): its own
    inertial and its geom (cylinder, box or sphere of its outer size; no contacts)."""
    el = ET.SubElement(parent, "body", name=b.name)
    el.append(ET.Comment(_comment_text(_shape_text(b))))
    if b.mass > 0 or np.any(b.inertia):
        ET.SubElement(el, "inertial", _point_or_body_inertial(b.mass, b.com, b.inertia))
    kind, size = b.shape.primitive()
    if kind == "cylinder":
        gsize = [size[0], 0.5 * size[1]]
    elif kind == "box":
        gsize = [0.5 * v for v in size]
    else:
        gsize = [size[0]]
    rgba = _RGBA.get(b.role, _RGBA_TUBE if b.shape.kind.endswith("_tube") else _RGBA_PART)
    ET.SubElement(
        el, "geom", name=f"{b.name}_geom", type=kind, size=_nums(gsize),
        pos=_nums(b.shape.origin), quat=_nums(_quat(b.shape.axes)), rgba=rgba, group="2",
    )  # fmt: skip


def _add_hinges(
    plan: _Plan, body: ET.Element, T_body_inv: np.ndarray, hinges: list[tuple[_Frame, np.ndarray]]
) -> None:
    """One ``<joint>`` per moving frame merged into ``body`` (its own last), in order."""
    for hf, T_h in hinges:
        if _is_fixed(hf):
            continue
        X = T_body_inv @ T_h  # the hinge frame in this body's frame
        attrs = {"name": hf.joint, "type": "hinge", "axis": _nums(X[:3, 2])}
        if np.any(np.abs(X[:3, 3]) > 1e-15):
            attrs["pos"] = _nums(X[:3, 3])
        if hf.dh_index >= 0:
            j = plan.arm.joints[hf.dh_index]
            attrs["range"] = _nums([j.lower, j.upper])
        elif hf.offset != 0.0:
            attrs["ref"] = _num(hf.offset)
        if hf.joint in plan.armature:
            attrs["armature"] = _num(plan.armature[hf.joint])
        ET.SubElement(body, "joint", attrs)


def _add_attachments(plan: _Plan, body: ET.Element, fr: _Frame, kids: list[_Frame]) -> None:
    """Visual segments to the child pivots, loop-closure sites and the tool site."""
    arm = plan.arm
    for kid in kids:
        if np.linalg.norm(kid.p_fix) > 1e-9:
            ET.SubElement(body, "geom", fromto=_nums([0, 0, 0, *kid.p_fix]))
    for name, point in plan.sites.get(fr.name, []):
        ET.SubElement(body, "site", name=name, pos=_nums(point), size="0.01")
        if np.linalg.norm(point) > 1e-9:
            ET.SubElement(body, "geom", fromto=_nums([0, 0, 0, *point]))
    if fr.name == f"link{arm.n_joints}":
        ET.SubElement(
            body,
            "site",
            name=TOOL_LINK,
            pos=_nums(arm.tool[:3, 3]),
            quat=_nums(_quat(arm.tool[:3, :3])),
            size="0.01",
        )
        if np.linalg.norm(arm.tool[:3, 3]) > 1e-9:
            ET.SubElement(body, "geom", fromto=_nums([0, 0, 0, *arm.tool[:3, 3]]))


def _add_equality_actuators_sensors(root: ET.Element, plan: _Plan, actuators: Actuators) -> None:
    """The loop closures' ``<connect>``, the motors and the joint and tool sensors."""
    arm = plan.arm
    rotors = [f for f in plan.frames if _is_rotor(f)]
    if rotors:
        tendon = ET.SubElement(root, "tendon")
        for f in rotors:
            t = ET.SubElement(tendon, "fixed", name=f"{f.name}_tendon")
            ET.SubElement(t, "joint", joint=f.joint, coef="1")
            for i, a in enumerate(f.coefficients):
                if a != 0.0:
                    ET.SubElement(t, "joint", joint=arm.joints[i].name, coef=_num(-a))
    if (arm.drive is not None and arm.drive.loop_closures) or rotors:
        eq = ET.SubElement(root, "equality")
        for lc in arm.drive.loop_closures if arm.drive is not None else ():
            ET.SubElement(eq, "connect", name=lc.name, site1=f"{lc.name}_a", site2=f"{lc.name}_b")
        for f in rotors:  # tendon length = its value at qpos0: the rotor angle is phi_k
            ET.SubElement(eq, "tendon", name=f"{f.name}_held", tendon1=f"{f.name}_tendon")
    dh_hinges = [j.name for j in arm.joints]
    if actuators != "none":
        act = ET.SubElement(root, "actuator")
        targets = dh_hinges if actuators == "joint" else [h for h in plan.hinge if h is not None]
        for j, h in zip(arm.joints, targets, strict=True):
            ET.SubElement(act, "motor", name=f"motor_{j.name}", joint=h, gear="1")
    sensor = ET.SubElement(root, "sensor")
    for h in dh_hinges:
        ET.SubElement(sensor, "jointpos", name=f"{h}_pos", joint=h)
    for h in dh_hinges:
        ET.SubElement(sensor, "jointvel", name=f"{h}_vel", joint=h)
    ET.SubElement(sensor, "framepos", name="tool_pos", objtype="site", objname=TOOL_LINK)
    ET.SubElement(sensor, "framequat", name="tool_quat", objtype="site", objname=TOOL_LINK)


def mjcf_string(
    arm: Arm,
    *,
    actuators: Actuators = "joint",
    timestep: float = 0.001,
) -> str:
    """The arm as a MuJoCo MJCF document, parallel-drive loops closed by equality constraints.

    Parameters
    ----------
    arm : Arm
    actuators : {'joint', 'actuator', 'none'}
        ``'joint'``: a motor (gear 1, unlimited) on each DH hinge, so ``ctrl`` is the DH
        joint torque tau [N m] of (2.2.2), docs/source.md §2.1. ``'actuator'``: a motor on the hinge of
        each actuator angle phi_k (for the five-bar, motor 3 on the crank), so ``ctrl``
        is the actuator torque ``P^T tau``. ``'none'``: no ``<actuator>`` element.
    timestep : float [s]
        MuJoCo's integration step (``<option timestep>``).

    Returns
    -------
    str
        The MJCF XML. qpos follows :func:`mjcf_coordinates`; the model's reference
        configuration ``qpos0`` is ``g0`` (q = 0), at which every loop is closed. A frame
        whose bodies have inertia but no mass (the PUMA 560's waist) on a base-fixed
        axis is written exactly, as armature on its hinge.

    Raises
    ------
    ModelError
        For every body MuJoCo would reject: a moving frame that carries no mass and cannot
        be merged into a single child; a massless frame with inertia that does not turn
        about a base-fixed axis; a principal moment below 1e-13 kg m^2 or principal
        moments violating ``A + B >= C``. Also if an actuator with reflected drive
        inertia (or a motor in ``'actuator'`` mode) has no hinge whose angle is its
        actuator angle.
    """
    if actuators not in ("joint", "actuator", "none"):
        raise ModelError(f"actuators: expected 'joint', 'actuator' or 'none', got {actuators!r}")
    if not (isinstance(timestep, (int, float)) and math.isfinite(timestep) and timestep > 0):
        raise ModelError(f"timestep: must be a finite number > 0 [s], got {timestep!r}")
    plan = _plan(arm, actuators)
    root, world = _document(arm, plan, timestep)
    for fr in plan.children.get(ROOT_LINK, []):
        _add_body(plan, world, fr, np.eye(4), [])
    _add_equality_actuators_sensors(root, plan, actuators)
    return _pretty(root)


def export_mjcf(
    arm: Arm,
    path: str | os.PathLike[str],
    *,
    actuators: Actuators = "joint",
    timestep: float = 0.001,
) -> Path:
    """Write :func:`mjcf_string` to ``path`` atomically (temporary file, then rename).

    Parameters
    ----------
    arm : Arm
    path : str or PathLike
        The ``.mjcf`` (or ``.xml``) file; its directory must exist. An existing file is
        replaced only once the new one is completely written.
    actuators, timestep
        See :func:`mjcf_string`.

    Returns
    -------
    Path
        The written path.

    Raises
    ------
    ModelError
        For an arm MuJoCo cannot load as written (see :func:`mjcf_string`); nothing is
        written then.
    ExportError
        If the file cannot be written (missing directory, no permission, ...).
    """
    return _write_atomic(mjcf_string(arm, actuators=actuators, timestep=timestep), path)
