"""Links as structural members: tube sections, mounted parts, counterweights, one rigid body.

A :class:`Member` is a straight prismatic tube of a :mod:`~hsarm_core.materials` material,
its axis along the member frame's x axis from ``x = 0`` (the joint) to ``x = length``,
the section centred on the axis, with parts mounted on it (:class:`MountedPart`: a motor,
a gear, a bearing, by their mass, at stated positions) and counterweights
(:class:`Counterweight`: mass and position within stated limits, usually behind the
joint, ``x < 0``). Its mass, centre of mass and inertia tensor about the centre of mass
follow from the sizes by the closed forms below and the **parallel-axis theorem**
(Huygens-Steiner), and replace the lumped mass and offset of a link.

Every formula is written once over the scalar backend (:mod:`hsarm_core.backend`): a size
may be a float, a NumPy array (a batch of designs) or a CasADi SX/MX symbol (a decision
variable), so the optimiser gets exact derivatives. Checks of the sizes run on numbers
only (float or NumPy); a symbol is the optimiser's to bound.

Axes: x along the member, y and z the section's axes. A rectangular tube's ``width`` is
along y and its ``height`` along z. ``second_moment_y`` is ``I_y = int z^2 dA``, the
bending stiffness ``E I_y`` against a load along z (bending about y).

Examples
--------
>>> from hsarm_core.members import Member, RoundTube
>>> m = Member(0.30, RoundTube(0.050, 0.003), "aluminium_6061_t6")
>>> round(m.tube_mass, 4)  # rho pi (Ro^2 - Ri^2) L
0.3588
>>> [round(float(x), 6) for x in m.mass_properties().com]
[0.15, 0.0, 0.0]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import backend as B
from .arm import Body
from .errors import ModelError
from .materials import Material, material
from .shapes import Shape, axis_frame, cylinder_of_mass

__all__ = [
    "COUNTERWEIGHT_MATERIAL",
    "PART_DRAWING_DENSITY",
    "Counterweight",
    "MassProperties",
    "Member",
    "MountedPart",
    "RectangularTube",
    "RoundTube",
    "Section",
    "combine",
    "mounted_part",
    "point_mass",
]

Scalar = B.Scalar

PART_DRAWING_DENSITY = 4000.0
"""kg/m^3: the density a mounted part is drawn at (estimate: a motor or a gear unit is
steel, copper and aluminium with air inside; 4000 kg/m^3 gives a 1.1 kg motor a 71 mm
cylinder). Drawing only: the part's mass is the catalogue's, its inertia the study's."""

COUNTERWEIGHT_MATERIAL = "steel_s235"
"""The material a counterweight is drawn in (a solid cylinder of its mass)."""


# --- checks on numbers (symbols pass) ------------------------------------------------------


def _numeric(x: Any) -> np.ndarray | None:
    """``x`` as a float array if it is a number or a NumPy array, None for a CasADi symbol."""
    if B.is_casadi(x):
        return None
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ModelError(f"expected a number, got {x!r}") from exc


def _fmt(a: np.ndarray) -> str:
    return f"{float(a):g}" if a.ndim == 0 else str(np.round(a, 9).tolist())


def _check_positive(x: Any, field: str, *, allow_zero: bool = False) -> Any:
    a = _numeric(x)
    if a is None:
        return x
    if not np.all(np.isfinite(a)):
        raise ModelError(f"{field}: must be finite, got {_fmt(a)}")
    bad = a < 0 if allow_zero else a <= 0
    if np.any(bad):
        raise ModelError(f"{field}: must be {'>= 0' if allow_zero else '> 0'}, got {_fmt(a)}")
    return float(a) if a.ndim == 0 else x


def _check_at_most(x: Any, limit: Any, field: str, what: str, *, strict: bool = False) -> None:
    a, b = _numeric(x), _numeric(limit)
    if a is None or b is None:
        return
    bad = a >= b if strict else a > b
    if np.any(bad):
        rel = "<" if strict else "<="
        raise ModelError(f"{field}: must be {rel} {what} = {_fmt(b)}, got {_fmt(a)}")


def _vec3(x: Any, field: str) -> B.Vec:
    if B.is_casadi(x):
        if x.numel() != 3:
            raise ModelError(f"{field}: expected 3 entries, got shape {x.shape}")
        return tuple(x[i] for i in range(3))
    if not isinstance(x, (list, tuple, np.ndarray)) or len(x) != 3:
        raise ModelError(f"{field}: expected 3 entries, got {x!r}")
    return tuple(float(v) if _numeric(v) is not None and np.ndim(v) == 0 else v for v in x)


def _mat3(x: Any, field: str) -> B.Mat:
    if x is None:
        return ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    if B.is_casadi(x):
        if x.shape != (3, 3):
            raise ModelError(f"{field}: expected shape (3, 3), got {x.shape}")
        return tuple(tuple(x[i, j] for j in range(3)) for i in range(3))
    arr = np.asarray(x, dtype=float)
    if arr.shape != (3, 3):
        raise ModelError(f"{field}: expected shape (3, 3), got {arr.shape}")
    if not np.allclose(arr, arr.T):
        raise ModelError(f"{field}: must be symmetric, got {arr.tolist()}")
    return tuple(tuple(float(v) for v in row) for row in arr)


# --- sections --------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class RoundTube:
    """A circular tube (a solid bar when ``wall = outer_diameter / 2``).

    Parameters
    ----------
    outer_diameter : float [m]
    wall : float [m]
        Wall thickness, ``0 < wall <= outer_diameter / 2``.

    Notes
    -----
    With ``Ro = D/2``, ``Ri = Ro - t`` [timoshenko-gere] (appendix of section properties):
    ``A = pi (Ro^2 - Ri^2)``, ``I_y = I_z = pi (Ro^4 - Ri^4) / 4``, and the torsion
    constant is the polar moment ``J = pi (Ro^4 - Ri^4) / 2``, exact (Saint-Venant) for a
    circular annulus of any wall thickness.

    Examples
    --------
    >>> t = RoundTube(0.040, 0.002)
    >>> round(t.area * 1e6, 3), round(t.second_moment_y * 1e12)  # mm^2, mm^4
    (238.761, 43216)
    """

    outer_diameter: Scalar
    wall: Scalar

    def __post_init__(self) -> None:
        d = _check_positive(self.outer_diameter, "section.outer_diameter_m")
        t = _check_positive(self.wall, "section.wall_m")
        _check_at_most(self.wall, self.outer_diameter * 0.5, "section.wall_m", "outer_diameter/2")
        object.__setattr__(self, "outer_diameter", d)
        object.__setattr__(self, "wall", t)

    @property
    def outer_radius(self) -> Scalar:
        """``Ro = D / 2`` [m]."""
        return self.outer_diameter * 0.5

    @property
    def inner_radius(self) -> Scalar:
        """``Ri = Ro - t`` [m]."""
        return self.outer_diameter * 0.5 - self.wall

    @property
    def area(self) -> Scalar:
        """``A = pi (Ro^2 - Ri^2)`` [m^2]."""
        ro, ri = self.outer_radius, self.inner_radius
        return math.pi * (ro * ro - ri * ri)

    @property
    def second_moment_y(self) -> Scalar:
        """``I_y = pi (Ro^4 - Ri^4) / 4`` [m^4]."""
        ro2, ri2 = self.outer_radius**2, self.inner_radius**2
        return math.pi * (ro2 * ro2 - ri2 * ri2) / 4.0

    @property
    def second_moment_z(self) -> Scalar:
        """``I_z = I_y`` [m^4] (axisymmetric)."""
        return self.second_moment_y

    @property
    def torsion_constant(self) -> Scalar:
        """``J = pi (Ro^4 - Ri^4) / 2`` [m^4], exact for the annulus."""
        return 2.0 * self.second_moment_y


@dataclass(frozen=True, slots=True)
class RectangularTube:
    """A rectangular (box) tube of uniform wall, sharp corners.

    Parameters
    ----------
    width : float [m]
        Outer size along the section's y axis.
    height : float [m]
        Outer size along the section's z axis.
    wall : float [m]
        ``0 < wall < min(width, height) / 2`` (a closed, hollow section).

    Notes
    -----
    With inner sizes ``bi = b - 2t``, ``hi = h - 2t``: ``A = b h - bi hi``,
    ``I_y = (b h^3 - bi hi^3) / 12``, ``I_z = (h b^3 - hi bi^3) / 12`` (exact for sharp
    corners) [timoshenko-gere]. The torsion constant is **Bredt-Batho**'s thin-walled
    closed-section formula on the wall's mid-line [roark2012] (table of torsion formulas):
    ``J = 4 A_m^2 t / p_m`` with ``A_m = (b - t)(h - t)`` the enclosed mid-line area and
    ``p_m = 2 (b + h - 2 t)`` its perimeter. It neglects the wall's own Saint-Venant
    torsion and the corner radii: good to a few percent for ``t / min(b, h) <= 0.1``,
    increasingly unconservative (too stiff) for thicker walls.

    Examples
    --------
    >>> r = RectangularTube(0.040, 0.060, 0.003)
    >>> round(r.area * 1e6), round(r.second_moment_y * 1e12), round(r.torsion_constant * 1e12)
    (564, 273852, 283907)
    """

    width: Scalar
    height: Scalar
    wall: Scalar

    def __post_init__(self) -> None:
        b = _check_positive(self.width, "section.width_m")
        h = _check_positive(self.height, "section.height_m")
        t = _check_positive(self.wall, "section.wall_m")
        _check_at_most(self.wall, self.width * 0.5, "section.wall_m", "width/2", strict=True)
        _check_at_most(self.wall, self.height * 0.5, "section.wall_m", "height/2", strict=True)
        object.__setattr__(self, "width", b)
        object.__setattr__(self, "height", h)
        object.__setattr__(self, "wall", t)

    @property
    def area(self) -> Scalar:
        """``A = b h - (b - 2t)(h - 2t)`` [m^2]."""
        b, h, t = self.width, self.height, self.wall
        return b * h - (b - 2.0 * t) * (h - 2.0 * t)

    @property
    def second_moment_y(self) -> Scalar:
        """``I_y = (b h^3 - bi hi^3) / 12`` [m^4] (bending about y, load along z)."""
        b, h, t = self.width, self.height, self.wall
        bi, hi = b - 2.0 * t, h - 2.0 * t
        return (b * h**3 - bi * hi**3) / 12.0

    @property
    def second_moment_z(self) -> Scalar:
        """``I_z = (h b^3 - hi bi^3) / 12`` [m^4] (bending about z, load along y)."""
        b, h, t = self.width, self.height, self.wall
        bi, hi = b - 2.0 * t, h - 2.0 * t
        return (h * b**3 - hi * bi**3) / 12.0

    @property
    def torsion_constant(self) -> Scalar:
        """Bredt-Batho ``J = 4 A_m^2 t / p_m`` [m^4] (thin-walled; see Notes)."""
        b, h, t = self.width, self.height, self.wall
        bm, hm = b - t, h - t
        return 4.0 * (bm * hm) ** 2 * t / (2.0 * (bm + hm))


Section = RoundTube | RectangularTube


# --- rigid bodies and the parallel-axis theorem ----------------------------------------------


@dataclass(frozen=True, slots=True)
class MassProperties:
    """Mass, centre of mass and inertia about the centre of mass, as scalar expressions.

    Parameters
    ----------
    mass : scalar [kg]
    com : tuple of 3 scalars [m]
        Centre of mass in the member frame (x along the member).
    inertia : tuple of 3 rows of 3 scalars [kg m^2]
        Inertia tensor about the centre of mass, in the member frame's axes.
    """

    mass: Scalar
    com: B.Vec
    inertia: B.Mat

    def about_origin(self) -> B.Mat:
        """Inertia about the frame origin: ``I_o = I_c + m (|c|^2 1 - c c^T)`` (parallel axis)."""
        return _shift(self.inertia, self.mass, self.com)

    def transformed(self, rotation: Any = None, origin: Any = (0.0, 0.0, 0.0)) -> MassProperties:
        """The body in a parent frame where the member frame sits at ``origin`` with ``rotation``.

        ``c' = origin + R c``, ``I' = R I R^T`` (the inertia stays about the centre of mass).

        Parameters
        ----------
        rotation : ndarray, shape (3, 3) or None
            Member axes in the parent frame (constant); None for the identity.
        origin : sequence of 3 [m]
        """
        o = _vec3(origin, "origin")
        if rotation is None:
            return MassProperties(self.mass, B.vadd(o, self.com), self.inertia)
        R = B.const_mat(np.asarray(rotation, dtype=float))
        com = B.vadd(o, B.mat_vec(R, self.com))
        inertia = B.mat_mul(B.mat_mul(R, self.inertia), B.transpose(R))
        return MassProperties(self.mass, com, inertia)

    def numeric(self) -> tuple[float, np.ndarray, np.ndarray]:
        """``(mass, com (3,), inertia (3, 3))`` as floats (numbers only, not a batch)."""
        try:
            m = float(np.asarray(self.mass, dtype=float))
            c = np.array([float(np.asarray(x, dtype=float)) for x in self.com])
            inertia = np.array(
                [[float(np.asarray(x, dtype=float)) for x in r] for r in self.inertia]
            )
        except (TypeError, ValueError) as exc:
            raise ModelError(
                "mass properties: numeric() needs numbers, not symbols or batches"
            ) from exc
        return m, c, inertia

    def to_body(
        self,
        name: str,
        frame: str,
        *,
        rotation: Any = None,
        origin: Any = (0.0, 0.0, 0.0),
        role: str = "",
        source: str = "",
    ) -> Body:
        """An :class:`hsarm_core.Body` on an arm frame (numbers only).

        ``rotation`` and ``origin`` place the member frame in the arm frame (see
        :meth:`transformed`): e.g. a forearm along ``-y3`` has ``rotation = Rz(-90 deg)``.
        """
        m, c, inertia = self.transformed(rotation, origin).numeric()
        return Body(name, frame, m, c, 0.5 * (inertia + inertia.T), role=role, source=source)


def _shift(inertia: B.Mat, m: Scalar, d: B.Vec) -> B.Mat:
    """``I + m (|d|^2 1 - d d^T)``: the parallel-axis theorem for an offset ``d``."""
    d2 = B.dot(d, d)
    return tuple(
        tuple(
            B.add(inertia[i][j], B.mul(m, B.sub(d2 if i == j else 0.0, B.mul(d[i], d[j]))))
            for j in range(3)
        )
        for i in range(3)
    )


def point_mass(mass: Scalar, position: Any) -> MassProperties:
    """A point mass [kg] at ``position`` (3 entries) [m]: zero inertia about its centre."""
    return MassProperties(mass, _vec3(position, "position"), _mat3(None, "inertia"))


def combine(parts: Sequence[MassProperties]) -> MassProperties:
    """One rigid body from several, by the **parallel-axis theorem** [timoshenko-gere].

    ``m = sum m_i``, ``c = sum m_i c_i / m``,
    ``I_c = sum_i [I_i + m_i (|d_i|^2 1 - d_i d_i^T)]`` with ``d_i = c_i - c``.

    Raises
    ------
    ModelError
        For no parts, or a total mass that is zero (numbers only).
    """
    if not parts:
        raise ModelError("combine: needs at least one body")
    m = B.total([p.mass for p in parts])
    mn = _numeric(m)
    if mn is not None and np.any(mn <= 0.0):
        raise ModelError(f"combine: total mass must be > 0, got {_fmt(mn)}")
    moments = [B.total([B.mul(p.mass, p.com[k]) for p in parts]) for k in range(3)]
    c = tuple(0.0 if B._is_zero(h) else h / m for h in moments)
    inertia: B.Mat = _mat3(None, "inertia")
    for p in parts:
        Ii = _shift(p.inertia, p.mass, B.vsub(p.com, c))
        inertia = tuple(tuple(B.add(inertia[i][j], Ii[i][j]) for j in range(3)) for i in range(3))
    return MassProperties(m, c, inertia)


# --- parts on a member -----------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class MountedPart:
    """A part carried by a member: a point mass or a small body with its own inertia.

    Parameters
    ----------
    name : str
    mass : float [kg]
    position : float [m]
        Centre of mass along the member axis, ``0 <= position <= length`` (checked by
        :class:`Member`).
    offset : tuple of 2 floats [m]
        Lateral offset ``(y, z)`` of the centre of mass from the axis.
    inertia : ndarray, shape (3, 3) or None [kg m^2]
        About the part's own centre of mass, in member axes; None for a point mass.
    source : str
        Where the mass comes from (a catalogue part, an estimate).
    """

    name: str
    mass: Scalar
    position: Scalar
    offset: tuple[Scalar, Scalar] = (0.0, 0.0)
    inertia: Any = None
    source: str = ""

    def __post_init__(self) -> None:
        f = f"mounted.{self.name}"
        object.__setattr__(self, "mass", _check_positive(self.mass, f"{f}.mass_kg"))
        if len(self.offset) != 2:
            raise ModelError(f"{f}.offset_m: expected (y, z), got {self.offset!r}")
        object.__setattr__(self, "inertia", _mat3(self.inertia, f"{f}.inertia_kgm2"))

    def mass_properties(self) -> MassProperties:
        com = (self.position, self.offset[0], self.offset[1])
        return MassProperties(self.mass, com, self.inertia)


def mounted_part(
    part: Any, position: Scalar, *, name: str | None = None, **kwargs: Any
) -> MountedPart:
    """A :class:`MountedPart` from a catalogue part (motor, harmonic drive, ...) by its mass.

    ``part`` needs a ``mass`` [kg] (the catalogue's ``mass_kg``); its ``name`` names the
    part unless ``name`` is given. Extra keywords go to :class:`MountedPart`.
    """
    label = name or str(getattr(part, "name", "part"))
    mass = getattr(part, "mass", None)
    if mass is None:
        raise ModelError(f"mounted.{label}.mass_kg: the part has no mass in the catalogue")
    source = kwargs.pop("source", f"catalogue part {getattr(part, 'name', label)} (mass_kg)")
    return MountedPart(label, mass, position, source=source, **kwargs)


@dataclass(frozen=True, slots=True)
class Counterweight:
    """A counterweight: an explicit body whose mass and position are bounded design values.

    Parameters
    ----------
    mass : float [kg]
        ``>= 0`` (0: the counterweight is not used).
    position : float [m]
        Along the member axis, within ``[lower, upper]`` (usually behind the joint, < 0).
    lower, upper : float [m]
        Limits of the position (the space the counterweight may occupy).
    max_mass : float or None [kg]
        Upper limit of the mass, if any.
    inertia : ndarray, shape (3, 3) or None [kg m^2]
        About its own centre of mass, member axes; None for a point mass.
    name : str
    """

    mass: Scalar
    position: Scalar
    lower: float
    upper: float
    max_mass: float | None = None
    inertia: Any = None
    name: str = "counterweight"

    def __post_init__(self) -> None:
        f = f"counterweights.{self.name}"
        object.__setattr__(
            self, "mass", _check_positive(self.mass, f"{f}.mass_kg", allow_zero=True)
        )
        lo, up = float(self.lower), float(self.upper)
        if not (math.isfinite(lo) and math.isfinite(up) and lo <= up):
            raise ModelError(f"{f}.lower_m: must be <= upper_m = {up:g}, got {lo:g}")
        pos = _numeric(self.position)
        if pos is not None and (np.any(pos < lo) or np.any(pos > up)):
            raise ModelError(f"{f}.position_m: must be within [{lo:g}, {up:g}], got {_fmt(pos)}")
        if self.max_mass is not None:
            _check_at_most(self.mass, float(self.max_mass), f"{f}.mass_kg", "max_mass_kg")
        object.__setattr__(self, "inertia", _mat3(self.inertia, f"{f}.inertia_kgm2"))

    def mass_properties(self) -> MassProperties:
        return MassProperties(self.mass, (self.position, 0.0, 0.0), self.inertia)


# --- the member --------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Member:
    """A link as a structural member: tube + mounted parts + counterweights.

    Parameters
    ----------
    length : float [m]
        From the joint (``x = 0``) to the member's end (``x = length``).
    section : RoundTube or RectangularTube
    material : Material or str
        A :class:`~hsarm_core.materials.Material` or a name of the bundled table.
    mounted : sequence of MountedPart
        Parts at ``0 <= position <= length``.
    counterweights : sequence of Counterweight
    name : str

    Notes
    -----
    The tube is a prismatic solid along x with centre of mass at ``(L/2, 0, 0)``; its
    inertia about the centre of mass is, exactly (end faces included),
    ``Ixx = rho L (I_y + I_z)``, ``Iyy = rho L I_y + m L^2 / 12``,
    ``Izz = rho L I_z + m L^2 / 12`` with ``m = rho A L``. For the round tube this is
    ``Ixx = m (Ro^2 + Ri^2) / 2``, ``Iyy = Izz = m (3 (Ro^2 + Ri^2) + L^2) / 12``
    [timoshenko-gere]. The parts and counterweights are added by the parallel-axis
    theorem (:func:`combine`). Joints, flanges and fasteners are not modelled unless
    they are given as mounted parts.
    """

    length: Scalar
    section: Section
    material: Material | str
    mounted: tuple[MountedPart, ...] = ()
    counterweights: tuple[Counterweight, ...] = ()
    name: str = "member"
    _mat: Material = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        f = f"members.{self.name}"
        object.__setattr__(self, "length", _check_positive(self.length, f"{f}.length_m"))
        if not isinstance(self.section, (RoundTube, RectangularTube)):
            raise ModelError(
                f"{f}.section: expected RoundTube or RectangularTube, got {type(self.section).__name__}"
            )
        try:
            mat = material(self.material)
        except ModelError as exc:
            raise ModelError(f"{f}.{exc}") from None
        object.__setattr__(self, "_mat", mat)
        object.__setattr__(self, "mounted", tuple(self.mounted))
        object.__setattr__(self, "counterweights", tuple(self.counterweights))
        for p in self.mounted:
            if not isinstance(p, MountedPart):
                raise ModelError(f"{f}.mounted: expected MountedPart, got {type(p).__name__}")
            pos = _numeric(p.position)
            if pos is None:
                continue
            ln = _numeric(self.length)
            if np.any(pos < 0.0) or (ln is not None and np.any(pos > ln)):
                lim = _fmt(ln) if ln is not None else "length"
                raise ModelError(
                    f"{f}.mounted.{p.name}.position_m: must be within the member [0, {lim}], "
                    f"got {_fmt(pos)}"
                )
        for c in self.counterweights:
            if not isinstance(c, Counterweight):
                raise ModelError(
                    f"{f}.counterweights: expected Counterweight, got {type(c).__name__}"
                )

    @property
    def mat(self) -> Material:
        """The resolved :class:`~hsarm_core.materials.Material`."""
        return self._mat

    @property
    def mass_per_length(self) -> Scalar:
        """``rho A`` [kg/m] of the tube."""
        return self._mat.density * self.section.area

    @property
    def tube_mass(self) -> Scalar:
        """``rho A L`` [kg]: the tube alone."""
        return self.mass_per_length * self.length

    def bending_stiffness(self, axis: str = "z") -> Scalar:
        """``E I`` [N m^2] for bending about the section's ``'y'`` or ``'z'`` axis."""
        if axis == "y":
            return self._mat.youngs_modulus * self.section.second_moment_y
        if axis == "z":
            return self._mat.youngs_modulus * self.section.second_moment_z
        raise ModelError(f"axis: expected 'y' or 'z', got {axis!r}")

    @property
    def axial_stiffness(self) -> Scalar:
        """``E A / L`` [N/m]: stretch of the whole member under an axial force (a coupler)."""
        return self._mat.youngs_modulus * self.section.area / self.length

    @property
    def torsional_stiffness(self) -> Scalar:
        """``G J / L`` [N m/rad]: twist of the whole member under a torque about its axis."""
        return self._mat.shear_modulus * self.section.torsion_constant / self.length

    def tube_properties(self) -> MassProperties:
        """The tube alone: mass, centre of mass ``(L/2, 0, 0)``, inertia (see the class Notes)."""
        rho, L, s = self._mat.density, self.length, self.section
        m = self.tube_mass
        axial = m * L / 12.0 * L
        Ixx = rho * L * (s.second_moment_y + s.second_moment_z)
        Iyy = rho * L * s.second_moment_y + axial
        Izz = rho * L * s.second_moment_z + axial
        inertia = ((Ixx, 0.0, 0.0), (0.0, Iyy, 0.0), (0.0, 0.0, Izz))
        return MassProperties(m, (L * 0.5, 0.0, 0.0), inertia)

    def mass_properties(self) -> MassProperties:
        """The member as one rigid body: tube + mounted parts + counterweights (parallel axis)."""
        parts = [self.tube_properties()]
        parts += [p.mass_properties() for p in self.mounted]
        parts += [c.mass_properties() for c in self.counterweights]
        return combine(parts)

    @property
    def mass(self) -> Scalar:
        """Total mass [kg]."""
        return self.mass_properties().mass

    def to_body(self, frame: str, **kwargs: Any) -> Body:
        """The member as an :class:`hsarm_core.Body` on an arm frame (see :meth:`MassProperties.to_body`)."""
        kwargs.setdefault(
            "source", f"member {self.name}: {self._mat.name} tube, hsarm_core.members"
        )
        return self.mass_properties().to_body(self.name, frame, **kwargs)

    def tube_shape(self) -> Shape:
        """The tube's :class:`~hsarm_core.shapes.Shape` in the member frame (axis along x)."""
        s, L = self.section, _float(self.length, "length")
        axes = axis_frame((1.0, 0.0, 0.0))
        if isinstance(s, RoundTube):
            size = (_float(s.outer_diameter, "outer_diameter"), _float(s.wall, "wall"), L)
            return Shape("round_tube", size, np.array([0.5 * L, 0.0, 0.0]), axes)
        # the shape's x, y are the section's y (width) and z (height)
        axes = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        size = (_float(s.width, "width"), _float(s.height, "height"), _float(s.wall, "wall"), L)
        return Shape("rectangular_tube", size, np.array([0.5 * L, 0.0, 0.0]), axes)

    def bodies(
        self,
        frame: str,
        *,
        rotation: Any = None,
        origin: Any = (0.0, 0.0, 0.0),
        role: str = "",
        prefix: str | None = None,
    ) -> tuple[Body, ...]:
        """The member as separate :class:`hsarm_core.Body` objects, each with its shape.

        The tube (``<prefix>_tube``), one body per mounted part (``<prefix>_<part>``)
        and per counterweight (``<prefix>_<name>``), placed in the arm frame by
        ``rotation`` and ``origin`` (see :meth:`MassProperties.to_body`). Together they are
        :meth:`mass_properties` (parallel-axis theorem, :func:`combine`). A mounted part or
        counterweight keeps its own inertia (zero: a point mass) and is *drawn* as a solid
        cylinder of its mass on the member axis: a part at :data:`PART_DRAWING_DENSITY`
        (an estimate), a counterweight in :data:`COUNTERWEIGHT_MATERIAL` (numbers only).
        """
        name = prefix or self.name
        R = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
        o = np.asarray(origin, dtype=float)
        src = f"member {self.name}: {self._mat.name} tube, hsarm_core.members"
        out = [
            self.tube_properties().to_body(
                f"{name}_tube", frame, rotation=R, origin=o, role=role, source=src
            )
        ]
        out[0] = _with_shape(out[0], self.tube_shape().transformed(R, o))
        axis = R @ np.array([1.0, 0.0, 0.0])
        for p in self.mounted:
            b = p.mass_properties().to_body(
                f"{name}_{p.name}", frame, rotation=R, origin=o, role=role,
                source=p.source or f"mounted part of {self.name}",
            )  # fmt: skip
            note = (
                f"drawn as a cylinder of its mass at {PART_DRAWING_DENSITY:g} kg/m^3 "
                "(estimate); its inertia is the model's"
            )
            out.append(
                _with_shape(b, cylinder_of_mass(b.mass, PART_DRAWING_DENSITY, b.com, axis, note))
            )
        steel = material(COUNTERWEIGHT_MATERIAL)
        for c in self.counterweights:
            b = c.mass_properties().to_body(
                f"{name}_{c.name}", frame, rotation=R, origin=o, role="counterweight",
                source=f"counterweight of {self.name}",
            )  # fmt: skip
            if b.mass > 0:
                note = f"drawn as a solid {steel.name} cylinder of its mass; its inertia is the model's"
                b = _with_shape(b, cylinder_of_mass(b.mass, steel.density, b.com, axis, note))
            out.append(b)
        return tuple(out)


def _float(x: Any, name: str) -> float:
    a = _numeric(x)
    if a is None or a.ndim != 0:
        raise ModelError(f"members: the {name} must be a number to draw the member, got {x!r}")
    return float(a)


def _with_shape(body: Body, shape: Shape) -> Body:
    import dataclasses

    return dataclasses.replace(body, shape=shape)
