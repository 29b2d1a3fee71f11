"""The drawn shape of a body: what the exports' visual/collision geometry and the 3-D view show.

A :class:`Shape` is geometry only: the body's mass, centre of mass and inertia stay on
:class:`hsarm_core.arm.Body` and are what the dynamics use. Every shape has its own
axes: it is centred at ``origin`` (in the body's frame) and its long axis is its local
**z** (the axis of a URDF/MJCF cylinder), the columns of ``axes`` being its x, y, z in
the frame.

Kinds and their sizes [m] (``Shape.dimensions``):

* ``round_tube``: ``outer_diameter``, ``wall``, ``length`` (a member's tube,
  :mod:`hsarm_core.members`); the exports write a cylinder of the outer size;
* ``rectangular_tube``: ``width`` (along x), ``height`` (along y), ``wall``,
  ``length``; the exports write a box of the outer size;
* ``cylinder``: ``diameter``, ``length`` (a solid cylinder);
* ``sphere``: ``diameter``.

``note`` says where the size comes from when it is not the body's own (a mounted part
drawn as a cylinder of an estimated density, a counterweight drawn as a steel cylinder of
its mass while the dynamics hold it as a point mass).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import ModelError
from .validators import check_shape, frozen_array

__all__ = ["SHAPE_SIZES", "Shape", "axis_frame", "cylinder_of_mass"]

SHAPE_SIZES: dict[str, tuple[str, ...]] = {
    "round_tube": ("outer_diameter", "wall", "length"),
    "rectangular_tube": ("width", "height", "wall", "length"),
    "cylinder": ("diameter", "length"),
    "sphere": ("diameter",),
}
"""The sizes of each shape kind, in the order of :attr:`Shape.size` (all [m])."""


@dataclass(frozen=True, slots=True)
class Shape:
    """A body's drawn geometry (module docstring).

    Parameters
    ----------
    kind : {'round_tube', 'rectangular_tube', 'cylinder', 'sphere'}
    size : tuple of float [m]
        In the order of ``SHAPE_SIZES[kind]``.
    origin : ndarray, shape (3,) [m]
        Centre of the shape in the body's frame.
    axes : ndarray, shape (3, 3)
        Rotation whose columns are the shape's x, y, z (z: the long axis) in the frame.
    note : str
        Where the size comes from, if it is not the body's own.
    """

    kind: str
    size: tuple[float, ...]
    origin: np.ndarray
    axes: np.ndarray
    note: str = ""

    def __post_init__(self) -> None:
        f = "shape"
        if self.kind not in SHAPE_SIZES:
            raise ModelError(
                f"{f}.kind: expected one of {', '.join(SHAPE_SIZES)}, got {self.kind!r}"
            )
        names = SHAPE_SIZES[self.kind]
        size = tuple(float(s) for s in self.size)
        if len(size) != len(names):
            raise ModelError(f"{f}.size: {self.kind} needs {', '.join(names)}, got {size}")
        for n, s in zip(names, size, strict=True):
            if not (math.isfinite(s) and s > 0):
                raise ModelError(f"{f}.{n}_m: must be finite and > 0, got {s:g}")
        d = dict(zip(names, size, strict=True))
        if "wall" in d:
            outer = min(v for k, v in d.items() if k in ("outer_diameter", "width", "height"))
            if d["wall"] > 0.5 * outer:
                raise ModelError(f"{f}.wall_m: must be <= {0.5 * outer:g}, got {d['wall']:g}")
        object.__setattr__(self, "size", size)
        object.__setattr__(
            self, "origin", frozen_array(check_shape(self.origin, (3,), f"{f}.origin_m"))
        )
        R = check_shape(self.axes, (3, 3), f"{f}.axes")
        if not np.allclose(R.T @ R, np.eye(3), atol=1e-9) or np.linalg.det(R) < 0:
            raise ModelError(f"{f}.axes: must be a rotation matrix")
        object.__setattr__(self, "axes", frozen_array(R))

    @property
    def dimensions(self) -> dict[str, float]:
        """``{size name: value}`` [m], e.g. ``{"outer_diameter": 0.05, "wall": 0.003, ...}``."""
        return dict(zip(SHAPE_SIZES[self.kind], self.size, strict=True))

    def primitive(self) -> tuple[str, tuple[float, ...]]:
        """The solid the exports write: ``('cylinder', (radius, length))``,
        ``('box', (x, y, z))`` or ``('sphere', (radius,))`` [m] (a tube by its outer size)."""
        d = self.dimensions
        if self.kind == "round_tube":
            return "cylinder", (0.5 * d["outer_diameter"], d["length"])
        if self.kind == "rectangular_tube":
            return "box", (d["width"], d["height"], d["length"])
        if self.kind == "cylinder":
            return "cylinder", (0.5 * d["diameter"], d["length"])
        return "sphere", (0.5 * d["diameter"],)

    def transformed(self, rotation: Any = None, origin: Any = (0.0, 0.0, 0.0)) -> Shape:
        """The shape in a parent frame where its frame sits at ``origin`` with ``rotation``."""
        R = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
        o = np.asarray(origin, dtype=float)
        return Shape(self.kind, self.size, o + R @ self.origin, R @ self.axes, self.note)


def axis_frame(axis: Any) -> np.ndarray:
    """A rotation whose z column is the unit vector ``axis`` (x, y completed right-handed)."""
    z = np.asarray(axis, dtype=float)
    z = z / np.linalg.norm(z)
    helper = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def cylinder_of_mass(mass: float, density: float, origin: Any, axis: Any, note: str) -> Shape:
    """A solid cylinder of length = diameter holding ``mass`` [kg] at ``density`` [kg/m^3].

    ``V = pi D^3 / 4 = m / rho`` gives ``D = (4 m / (pi rho))^(1/3)``; ``axis`` is the
    cylinder's axis in the frame, ``origin`` its centre.
    """
    if not (mass > 0 and density > 0):
        raise ModelError(
            f"shape: mass and density must be > 0, got {mass:g} kg, {density:g} kg/m^3"
        )
    D = (4.0 * mass / (math.pi * density)) ** (1.0 / 3.0)
    return Shape("cylinder", (D, D), np.asarray(origin, dtype=float), axis_frame(axis), note)
