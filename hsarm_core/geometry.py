"""The arm's bodies placed in the world at named poses: what a 3-D drawing of the arm needs.

:func:`arm_geometry` runs the forward kinematics of the tree (:func:`hsarm_core.
kinematics.frame_transforms`) at each pose and places every body of the arm:

* a body with a :class:`~hsarm_core.shapes.Shape` (a member's tube, a mounted part, a
  counterweight) by its shape: kind, sizes, centre and axes in the world;
* a lumped body (no shape: the thesis arm's links, mass and offset as free numbers) as a
  **bar** along its link: from the frame's origin (or the farthest point behind it) to
  the farthest point the link carries on the line through its centre of mass (a child
  frame's pivot, a loop-closure pin, the tool point), no section (kind ``bar``);
* a lumped body with no such line (the turret, the wrist body at the wrist centre) as a
  **point** at its centre of mass, drawn as a sphere of its mass at
  :data:`POINT_DRAWING_DENSITY` (an estimate: the arm model gives it no shape).

Besides the bodies: the arm's skeleton per pose (segments between the frames' origins,
the loop-closure pins, the tool point, and from a pivot to a counterweight on it: the
counterweight's arm, massless in the model) and the tool point. Everything is plain lists
and floats, ready for JSON (``tables/arm_geometry.json``, docs/output.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .kinematics import frame_transforms

if TYPE_CHECKING:
    from .arm import Arm, Body

__all__ = ["POINT_DRAWING_DENSITY", "arm_geometry", "body_outline"]

POINT_DRAWING_DENSITY = 2700.0
"""kg/m^3: a shapeless body without a link line is drawn as a sphere of its mass at this
density (aluminium's; an estimate for drawing only)."""

_ON_LINE = 1e-6  # m: a point this close to a link's line is on it


def body_outline(arm: Arm, body: Body) -> dict[str, Any]:
    """How a body is drawn, in its frame: ``{"kind", "dimensions", "origin", "axes", "note"}``.

    See the module docstring; ``dimensions`` are in metres (``<size>_m``), ``origin``
    (3,) and ``axes`` (3, 3) place the drawn solid in the body's frame (its long axis is
    the third column).
    """
    from .shapes import axis_frame

    if body.shape is not None:
        sh = body.shape
        return {
            "kind": sh.kind,
            "dimensions": {f"{k}_m": v for k, v in sh.dimensions.items()},
            "origin": np.asarray(sh.origin),
            "axes": np.asarray(sh.axes),
            "note": sh.note,
        }
    c = np.asarray(body.com, dtype=float)
    if np.linalg.norm(c) > _ON_LINE:
        u = c / np.linalg.norm(c)
        ts = [0.0]
        for p in _carried_points(arm, body.frame):
            t = float(p @ u)
            if np.linalg.norm(p - t * u) < _ON_LINE and abs(t) > _ON_LINE:
                ts.append(t)
        if len(ts) > 1 and max(ts) > 0:
            a, b = min(ts), max(ts)
            return {
                "kind": "bar",
                "dimensions": {"length_m": b - a},
                "origin": 0.5 * (a + b) * u,
                "axes": axis_frame(u),
                "note": "a lumped link (mass, centre of mass and inertia, no section): "
                "drawn as a bar along it",
            }
    D = (
        (6.0 * body.mass / (math.pi * POINT_DRAWING_DENSITY)) ** (1.0 / 3.0)
        if body.mass > 0
        else 0.0
    )
    return {
        "kind": "point",
        "dimensions": {"diameter_m": D},
        "origin": c,
        "axes": np.eye(3),
        "note": f"no shape in the arm model: drawn as a sphere of its mass at "
        f"{POINT_DRAWING_DENSITY:g} kg/m^3 (estimate)",
    }


def _carried_points(arm: Arm, frame: str) -> list[np.ndarray]:
    """Points a frame carries, in its coordinates: its children's pivots, loop-closure pins,
    the tool point on the last frame."""
    k = arm.frame_index(frame)
    pts = [np.asarray(nd.p_fix, dtype=float) for nd in arm.nodes if nd.parent == k]
    if arm.drive is not None:
        for lc in arm.drive.loop_closures:
            if lc.frame_a == frame:
                pts.append(np.asarray(lc.point_a, dtype=float))
            if lc.frame_b == frame:
                pts.append(np.asarray(lc.point_b, dtype=float))
    if frame == f"link{arm.n_joints}":
        pts.append(np.asarray(arm.tool[:3, 3], dtype=float))
    return pts


def _r(x: Any, digits: int = 6) -> Any:
    """Rounded to ``digits`` decimals (micrometres for lengths): plain floats and lists."""
    a = np.asarray(x, dtype=float)
    return [_r(v, digits) for v in a] if a.ndim else round(float(a), digits) + 0.0


def arm_geometry(
    arm: Arm, poses: Mapping[str, Sequence[float]], *, digits: int = 6
) -> dict[str, Any]:
    """Every body of ``arm`` placed at each named pose (module docstring).

    Parameters
    ----------
    arm : Arm
    poses : mapping of str to sequence of n floats
        Pose name -> DH joint angles q [rad].
    digits : int
        Decimals kept (6: micrometres, micro-kilograms).

    Returns
    -------
    dict
        ``{"poses": [names], "bodies": [...], "skeleton": {pose: [[p, q], ...]},
        "tool": {pose: [x, y, z]}, "lumped": [names]}`` (``lumped``: the bodies without
        a shape, drawn as bars or points); each body
        ``{"name", "frame", "role", "kind", "dimensions", "mass_kg", "note",
        "placement": {pose: {"origin": [3], "axes": [[3] x 3], "com": [3]}}}`` in the
        base frame [m] (``axes``: rows are the drawn solid's x, y, z axes).
    """
    names = list(poses)
    T = {n: frame_transforms(arm, np.asarray(poses[n], dtype=float)) for n in names}
    bodies = []
    for b in arm.bodies:
        if b.mass <= 0 and not np.any(b.inertia) and b.shape is None:
            continue
        out = body_outline(arm, b)
        k = arm.frame_index(b.frame)
        place = {}
        for n in names:
            R, p = T[n][k][:3, :3], T[n][k][:3, 3]
            place[n] = {
                "origin": _r(p + R @ out["origin"], digits),
                "axes": _r((R @ out["axes"]).T, digits),
                "com": _r(p + R @ np.asarray(b.com), digits),
            }
        bodies.append(
            {
                "name": b.name,
                "frame": b.frame,
                "role": b.role,
                "kind": out["kind"],
                "dimensions": {k2: _r(v, digits) for k2, v in out["dimensions"].items()},
                "mass_kg": _r(b.mass, digits),
                "note": out["note"],
                "placement": place,
            }
        )
    return {
        "poses": names,
        "bodies": bodies,
        "skeleton": {n: _skeleton(arm, T[n], digits) for n in names},
        "tool": {n: _r((T[n][arm.n_joints - 1] @ arm.tool)[:3, 3], digits) for n in names},
        "lumped": [b["name"] for b in bodies if b["kind"] in ("bar", "point")],
    }


def _skeleton(arm: Arm, T: np.ndarray, digits: int) -> list[list[list[float]]]:
    """Segments: each frame's origin to its children's, to its loop-closure pins, to the tool."""
    segs = []
    for k, nd in enumerate(arm.nodes):
        if nd.parent >= 0:
            a, b = T[nd.parent][:3, 3], T[k][:3, 3]
            if np.linalg.norm(b - a) > _ON_LINE:
                segs.append([_r(a, digits), _r(b, digits)])
    if arm.drive is not None:
        for lc in arm.drive.loop_closures:
            for frame, point in ((lc.frame_a, lc.point_a), (lc.frame_b, lc.point_b)):
                Tk = T[arm.frame_index(frame)]
                a, b = Tk[:3, 3], Tk[:3, :3] @ np.asarray(point) + Tk[:3, 3]
                if np.linalg.norm(b - a) > _ON_LINE:
                    segs.append([_r(a, digits), _r(b, digits)])
    for b in arm.bodies:  # a counterweight's arm (massless in the model) from its pivot
        if b.role == "counterweight" and b.mass > 0:
            Tk = T[arm.frame_index(b.frame)]
            a, c = Tk[:3, 3], Tk[:3, :3] @ np.asarray(b.com) + Tk[:3, 3]
            if np.linalg.norm(c - a) > _ON_LINE:
                segs.append([_r(a, digits), _r(c, digits)])
    last = T[arm.n_joints - 1]
    tool = (last @ arm.tool)[:3, 3]
    if np.linalg.norm(tool - last[:3, 3]) > _ON_LINE:
        segs.append([_r(last[:3, 3], digits), _r(tool, digits)])
    return segs
