"""Stiffness of an arm: beam formulas, static tip deflection, first natural frequency.

Three layers, each using the one below:

1. **Euler-Bernoulli cantilever formulas** [timoshenko-gere], [roark2012] (table of beam
   formulas, cantilever cases), over the scalar backend (a float, a NumPy array or a
   CasADi expression): tip deflection and slope under a point load, a tip force, a tip
   moment and a uniform load (own weight), superposed (:class:`BeamDeflection` adds), and
   :func:`member_tip_deflection` for a :class:`~hsarm_core.members.Member` under its own
   weight, its mounted parts and a tip load.
2. **Static tip deflection** of an :class:`~hsarm_core.Arm` at one configuration under
   gravity and a payload (:func:`static_deflection`), or at every configuration of a
   sample at once with each drive's and each link's part (:func:`static_deflections`).
3. **Natural frequencies**: the generalised eigenproblem ``K v = w^2 M v``
   (:func:`natural_frequencies`), and the worst (lowest) first frequency over a sample
   of configurations (:func:`first_natural_frequency`); for an optimiser, the smooth
   constraint form "first frequency >= f_min" over the scalar backend
   (:func:`frequency_margins`).

The model of layers 2 and 3 (stated once, here)
-----------------------------------------------
* The arm is rigid-body dynamics (:func:`hsarm_core.mass_matrix`) with a torsional
  spring at each **actuator** coordinate ``phi`` (``q = P phi + c``; the joints of a
  serial arm), between the drive and the link: the drive's output compliance (a
  constant stiffness ``k`` [N m/rad] or a callable torque -> deflection such as the
  harmonic drive's three-slope curve ``HarmonicDrive.deflection``), **in series** with
  the equivalent rotational compliance of the link member that the actuator carries
  (:class:`LinkBeam`): ``c_j = c_drive,j + c_link,j``.
* A link's bending is lumped into that equivalent rotational compliance: a cantilever
  of length L clamped at its joint, loaded at its tip, rotates its tip point about the
  joint by ``delta / L = F L^2 / (3 E I)`` under the root moment ``F L``: the
  rotational stiffness is ``k_link = 3 E I / L`` (``factor = 3``). A uniform load (own
  weight) gives ``4 E I / L`` and a pure tip moment ``2 E I / L``: ``3`` sits between,
  and another factor can be given. Only bending in the plane the actuator moves (about
  an axis parallel to its joint axis) is counted; out-of-plane bending, torsion of the
  members, shear deformation (Timoshenko), axial stretch, bearing and joint-housing
  compliance are neglected. The root moment of a link is taken as the torque its
  actuator holds: exact for a serial chain, an approximation for a parallel drive
  (the crank-coupler path carries part of the moment).
* A parallel drive's coupler path (:class:`CouplerPath`: crank lever, pinned coupler,
  lever on the driven link) is a compliance of its actuator that depends on the
  transmission angle; the paths of one actuator are in parallel, the group in series with
  the drive and the link beams.
* Batches: every function of a sample of N configurations evaluates the gravity torques,
  the Jacobians and the mass matrices in one call each on the (N, n) array (the
  dynamics and kinematics of :mod:`hsarm_core` take NumPy (N,) columns); the
  single-configuration functions are the same code with N = 1.
* Static deflection (small, linear in the tool map): actuator torques ``tau`` from
  :func:`hsarm_core.gravity_torques` in actuator coordinates plus the payload's weight
  through the tool Jacobian (``tau_p = -P^T J_p^T m_p g``), then
  ``d phi = -(f_drive(tau) + c_link tau)`` (the link sags in the direction of the load)
  and the tool moves ``dx = J P d phi`` [m, rad], split into the drives' part and the
  links' part.
* Vibration about a configuration: ``M`` the arm's mass matrix in actuator coordinates
  (payload included; the reflected drive inertia only with
  ``include_drive_inertia=True``: with the motor held by a stiff servo loop the rotor
  sits on the far side of the spring and does not take part, the default), ``K =
  diag(1 / c_j)`` with the drive's **tangent** stiffness at the static torque (or at
  zero torque, ``drive_torque='zero'``: for the three-slope curve the softest slope
  K1). A rigid actuator (stiffness ``inf``) is a locked coordinate: its row and column
  drop out. Gravity's geometric stiffness is neglected. Solved with
  :func:`scipy.linalg.eigh`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import casadi as ca
import numpy as np
import scipy.linalg

from . import backend as B
from .arm import Arm
from .dynamics import gravity_torques, mass_matrix
from .errors import ModelError
from .kinematics import forward_kinematics, jacobian
from .members import Member

__all__ = [
    "BeamDeflection",
    "CouplerPath",
    "FirstNaturalFrequency",
    "LinkBeam",
    "NaturalFrequencies",
    "StaticDeflection",
    "StaticDeflections",
    "actuator_compliances",
    "cantilever_compliance",
    "cantilever_point_load",
    "cantilever_tip_force",
    "cantilever_tip_moment",
    "cantilever_uniform_load",
    "first_frequencies",
    "first_natural_frequency",
    "frequency_margins",
    "link_compliances",
    "member_tip_deflection",
    "natural_frequencies",
    "static_deflection",
    "static_deflections",
    "tool_deflection",
]

Scalar = B.Scalar
DriveStiffness = float | Callable[[Any], Any]
DriveTorque = Literal["static", "zero"]


# --- 1. Euler-Bernoulli cantilever -------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class BeamDeflection:
    """Tip deflection and tip slope of a cantilever (superpose with ``+``).

    Parameters
    ----------
    deflection : scalar [m]
        Transverse tip displacement, positive along the load.
    slope : scalar [rad]
        Tip rotation, positive in the sense the positive load turns it.
    """

    deflection: Scalar
    slope: Scalar

    def __add__(self, other: BeamDeflection) -> BeamDeflection:
        return BeamDeflection(
            B.add(self.deflection, other.deflection), B.add(self.slope, other.slope)
        )


def cantilever_point_load(
    force: Scalar, position: Scalar, length: Scalar, flexural_rigidity: Scalar
) -> BeamDeflection:
    """Cantilever under a transverse point load, Euler-Bernoulli [roark2012] [timoshenko-gere].

    ``delta_tip = F a^2 (3 L - a) / (6 E I)``, ``theta_tip = F a^2 / (2 E I)``.

    Parameters
    ----------
    force : scalar [N]
    position : scalar [m]
        Distance ``a`` of the load from the clamp, ``0 <= a <= L``.
    length : scalar [m]
    flexural_rigidity : scalar [N m^2]
        ``E I``.

    Examples
    --------
    >>> d = cantilever_point_load(100.0, 0.5, 1.0, 1e4)
    >>> round(d.deflection * 1e3, 4), round(d.slope * 1e3, 4)  # mm, mrad
    (1.0417, 1.25)
    """
    a2 = position * position
    return BeamDeflection(
        force * a2 * (3.0 * length - position) / (6.0 * flexural_rigidity),
        force * a2 / (2.0 * flexural_rigidity),
    )


def cantilever_tip_force(
    force: Scalar, length: Scalar, flexural_rigidity: Scalar
) -> BeamDeflection:
    """Cantilever under a tip force: ``F L^3 / (3 E I)``, ``F L^2 / (2 E I)`` (point load at L).

    Examples
    --------
    >>> d = cantilever_tip_force(100.0, 1.0, 1e4)
    >>> round(d.deflection, 6), round(d.slope, 6)
    (0.003333, 0.005)
    """
    return cantilever_point_load(force, length, length, flexural_rigidity)


def cantilever_tip_moment(
    moment: Scalar, length: Scalar, flexural_rigidity: Scalar
) -> BeamDeflection:
    """Cantilever under a tip moment: ``M L^2 / (2 E I)``, ``M L / (E I)`` [roark2012].

    Examples
    --------
    >>> d = cantilever_tip_moment(10.0, 1.0, 1e4)
    >>> round(d.deflection, 6), round(d.slope, 6)
    (0.0005, 0.001)
    """
    return BeamDeflection(
        moment * length * length / (2.0 * flexural_rigidity), moment * length / flexural_rigidity
    )


def cantilever_uniform_load(
    load_per_length: Scalar, length: Scalar, flexural_rigidity: Scalar
) -> BeamDeflection:
    """Cantilever under a uniform load (own weight): ``w L^4 / (8 E I)``, ``w L^3 / (6 E I)`` [roark2012].

    Parameters
    ----------
    load_per_length : scalar [N/m]

    Examples
    --------
    >>> d = cantilever_uniform_load(100.0, 1.0, 1e4)
    >>> round(d.deflection, 6), round(d.slope, 6)
    (0.00125, 0.001667)
    """
    L3 = length * length * length
    return BeamDeflection(
        load_per_length * L3 * length / (8.0 * flexural_rigidity),
        load_per_length * L3 / (6.0 * flexural_rigidity),
    )


def cantilever_compliance(length: Scalar, flexural_rigidity: Scalar) -> B.Mat:
    """Tip compliance matrix of a cantilever: ``(delta, theta) = C (F, M)`` [timoshenko-gere].

    ``C = [[L^3/(3EI), L^2/(2EI)], [L^2/(2EI), L/(EI)]]`` (symmetric: Maxwell-Betti).

    Returns
    -------
    C : 2 x 2 tuple of scalars [m/N, 1/N; 1/N, 1/(N m)]
    """
    c = length / flexural_rigidity
    return ((c * length * length / 3.0, c * length / 2.0), (c * length / 2.0, c))


def member_tip_deflection(
    member: Member,
    *,
    tip_force: Scalar = 0.0,
    tip_moment: Scalar = 0.0,
    gravity: Scalar = 0.0,
    axis: str = "z",
) -> BeamDeflection:
    """Tip deflection of a member as a cantilever clamped at ``x = 0`` (Euler-Bernoulli).

    Superposes the tip force, the tip moment, the tube's own weight (uniform,
    ``w = rho A g``) and the weight of each mounted part (a point load ``m g`` at its
    position). Counterweights behind the clamp (``x < 0``) do not bend the span and are
    not counted; one on the span is a point load.

    Parameters
    ----------
    member : Member
    tip_force : scalar [N]
        Transverse, along the deflection.
    tip_moment : scalar [N m]
    gravity : scalar [m/s^2]
        Transverse component of gravity, along the deflection (0: no weight).
    axis : {'y', 'z'}
        Bending axis of the section (``'z'``: deflection along y).

    Returns
    -------
    BeamDeflection
    """
    L, EI = member.length, member.bending_stiffness(axis)
    out = cantilever_tip_force(tip_force, L, EI) + cantilever_tip_moment(tip_moment, L, EI)
    if not (type(gravity) in (float, int) and gravity == 0.0):
        out = out + cantilever_uniform_load(member.mass_per_length * gravity, L, EI)
        for p in member.mounted:
            out = out + cantilever_point_load(p.mass * gravity, p.position, L, EI)
        for c in member.counterweights:
            if c.lower >= 0.0:
                out = out + cantilever_point_load(c.mass * gravity, c.position, L, EI)
    return out


# --- links as equivalent rotational springs ---------------------------------------------------


@dataclass(frozen=True, slots=True)
class LinkBeam:
    """A link member's bending as a rotational compliance at the actuator that carries it.

    Parameters
    ----------
    member : Member
    actuator : int
        Index of the actuator coordinate whose torque loads the member (0-based).
    axis : {'y', 'z'}
        Section axis parallel to the actuator's joint axis (the bending axis).
    factor : float
        ``k_link = factor E I / L`` (3: tip-loaded cantilever; module docstring).
    """

    member: Member
    actuator: int
    axis: str = "z"
    factor: float = 3.0

    def __post_init__(self) -> None:
        if self.axis not in ("y", "z"):
            raise ModelError(
                f"links.{self.member.name}.axis: expected 'y' or 'z', got {self.axis!r}"
            )
        if not (isinstance(self.actuator, int) and self.actuator >= 0):
            raise ModelError(
                f"links.{self.member.name}.actuator: expected an index >= 0, got {self.actuator!r}"
            )
        if not (math.isfinite(self.factor) and self.factor > 0):
            raise ModelError(f"links.{self.member.name}.factor: must be > 0, got {self.factor!r}")

    @property
    def stiffness(self) -> Scalar:
        """``k = factor E I / L`` [N m/rad]."""
        return self.factor * self.member.bending_stiffness(self.axis) / self.member.length

    @property
    def compliance(self) -> Scalar:
        """``1 / k = L / (factor E I)`` [rad/(N m)]."""
        return self.member.length / (self.factor * self.member.bending_stiffness(self.axis))


@dataclass(frozen=True, slots=True)
class CouplerPath:
    r"""One load path of a parallelogram drive, from its actuator to the driven link.

    The five-bar's joint-3 torque goes from the crank (a lever of length ``r`` on the
    actuator) through the coupler (a pinned two-force member, kept parallel to another
    actuator's link) to a lever of the same length on the driven link (the forearm); the
    six-bar adds a second such path (docs/source.md §3(b), §3(c)). Its rotational
    compliance at the actuator, for the torque ``tau`` the path carries::

        c = r / (3 E I_crank) + r / (3 E I_follower) + 1 / (k_ax (r sin(gamma))^2)

    the two levers as tip-loaded cantilevers (the bending part of the coupler force,
    ``tau / r``, module docstring's ``3 E I / L`` with L = r) and the coupler's stretch
    under its axial force ``F = tau / (r |sin gamma|)``, ``k_ax = E A / L``
    (:attr:`~hsarm_core.members.Member.axial_stiffness`); ``gamma = phi_actuator -
    phi_parallel_to`` the transmission angle between the crank and the coupler (absolute
    actuator angles). Paths on the same actuator are in parallel (their stiffnesses add),
    and the group is in series with the drive and the actuator's :class:`LinkBeam`\ s.
    Left out: the pin bearings' radial compliance, the coupler's buckling and bending
    under its own inertia, shear.

    Parameters
    ----------
    crank : Member
        Its section gives the actuator-side lever's ``E I``.
    coupler : Member
        Its ``E A / L`` (axial).
    follower : Member
        Its section gives the driven-side lever's ``E I``.
    lever : float [m]
        ``r``, the same on both sides (a parallelogram).
    actuator : int
        The driving actuator (0-based), whose torque the path carries.
    parallel_to : int
        The actuator whose link the coupler stays parallel to.
    axis : {'y', 'z'}
        The bending axis of the levers' sections.
    name : str
    """

    crank: Member
    coupler: Member
    follower: Member
    lever: float
    actuator: int
    parallel_to: int
    axis: str = "z"
    name: str = "coupler path"

    def __post_init__(self) -> None:
        f = f"links.{self.name}"
        if self.axis not in ("y", "z"):
            raise ModelError(f"{f}.axis: expected 'y' or 'z', got {self.axis!r}")
        for k in ("actuator", "parallel_to"):
            v = getattr(self, k)
            if not (isinstance(v, int) and v >= 0):
                raise ModelError(f"{f}.{k}: expected an index >= 0, got {v!r}")
        if self.actuator == self.parallel_to:
            raise ModelError(f"{f}.parallel_to: must differ from the actuator {self.actuator}")
        if not B.is_casadi(self.lever) and not (math.isfinite(self.lever) and self.lever > 0):
            raise ModelError(f"{f}.lever: must be > 0 m, got {self.lever!r}")

    def compliance(self, gamma: Any) -> Any:
        """``c(gamma)`` [rad/(N m)] at transmission angles ``gamma`` [rad] (class docstring).

        NumPy for numeric members (``inf`` where ``sin(gamma) = 0``); over the scalar
        backend when a section, the lever or ``gamma`` is a CasADi expression (the
        optimiser's constraint, exact derivatives in the section sizes).
        """
        ei_c = self.crank.bending_stiffness(self.axis)
        ei_f = self.follower.bending_stiffness(self.axis)
        k_ax = self.coupler.axial_stiffness
        if any(B.is_casadi(v) for v in (gamma, self.lever, ei_c, ei_f, k_ax)):
            r = self.lever
            s = B.mul(r, B.sin(gamma))
            return r / (3.0 * ei_c) + r / (3.0 * ei_f) + 1.0 / (k_ax * s * s)
        r = float(self.lever)
        bend = r / (3.0 * float(self.crank.bending_stiffness(self.axis))) + r / (
            3.0 * float(self.follower.bending_stiffness(self.axis))
        )
        arm = r * np.sin(np.asarray(gamma, dtype=float))
        with np.errstate(divide="ignore"):
            return bend + 1.0 / (float(self.coupler.axial_stiffness) * arm * arm)


Link = LinkBeam | CouplerPath


def _checked_link(lb: Any, n: int) -> str:
    """The name of a :class:`LinkBeam` or :class:`CouplerPath` whose actuators are below
    ``n``; a ``ModelError`` naming the entry otherwise."""
    if not isinstance(lb, (LinkBeam, CouplerPath)):
        raise ModelError(
            f"links: expected LinkBeam or CouplerPath entries, got {type(lb).__name__}"
        )
    name = lb.member.name if isinstance(lb, LinkBeam) else lb.name
    for k in ("actuator", "parallel_to") if isinstance(lb, CouplerPath) else ("actuator",):
        if getattr(lb, k) >= n:
            raise ModelError(
                f"links.{name}.{k}: must be < {n} (the arm's actuators), got {getattr(lb, k)}"
            )
    return name


def _link_terms(
    arm: Arm, qs: np.ndarray, links: Sequence[Link]
) -> list[tuple[str, int, np.ndarray]]:
    """``(label, actuator, compliance (N,))`` of each link beam and of each actuator's group
    of coupler paths (in parallel), in the order of ``links``."""
    n = arm.n_joints
    terms: list[tuple[str, int, np.ndarray]] = []
    groups: dict[int, list[CouplerPath]] = {}
    phi = None
    for lb in links:
        name = _checked_link(lb, n)
        if isinstance(lb, LinkBeam):
            terms.append((name, lb.actuator, np.full(qs.shape[0], float(lb.compliance))))
            continue
        if lb.actuator not in groups:
            groups[lb.actuator] = []
            terms.append(("", lb.actuator, np.empty(0)))  # placeholder, filled below
        groups[lb.actuator].append(lb)
    if groups:
        from .dynamics import joint_to_actuator

        phi = joint_to_actuator(arm, qs)
    out = []
    for label, a, c in terms:
        if label:
            out.append((label, a, c))
            continue
        paths = groups[a]
        phis = [phi[:, j] for j in range(n)]
        out.append((" || ".join(p.name for p in paths), a, _paths_compliance(paths, phis)))
    return out


def _paths_compliance(paths: Sequence[CouplerPath], phi: Sequence[Any]) -> Any:
    """Compliance of one actuator's coupler paths in parallel: ``1 / sum_p (1 / c_p)``."""
    stiff: Any = 0.0
    for p in paths:
        stiff = stiff + 1.0 / p.compliance(B.sub(phi[p.actuator], phi[p.parallel_to]))
    return 1.0 / stiff


def link_compliances(links: Sequence[Link], phi: Sequence[Any]) -> list[Any]:
    r"""Total link compliance per actuator [rad/(N m)], over the scalar backend.

    The same sum as :func:`static_deflection` and :func:`natural_frequencies` use
    (module docstring): on actuator j, every :class:`LinkBeam` of j in series, plus the
    group of j's :class:`CouplerPath`\ s in parallel. Written over the scalar backend,
    so members with CasADi section sizes give a symbolic compliance (an optimiser's
    constraint with exact derivatives).

    Parameters
    ----------
    links : sequence of LinkBeam or CouplerPath
    phi : sequence of n scalars [rad]
        Actuator angles (float, NumPy (N,) or CasADi), one per actuator; only the
        coupler paths read them (their transmission angles).

    Returns
    -------
    list of n scalars
        0 on an actuator without links.
    """
    n = len(phi)
    c: list[Any] = [0.0] * n
    groups: dict[int, list[CouplerPath]] = {}
    for lb in links:
        _checked_link(lb, n)
        if isinstance(lb, LinkBeam):
            c[lb.actuator] = B.add(c[lb.actuator], lb.compliance)
        else:
            groups.setdefault(lb.actuator, []).append(lb)
    for a, paths in groups.items():
        c[a] = B.add(c[a], _paths_compliance(paths, phi))
    return c


def _link_compliance(n: int, terms: list[tuple[str, int, np.ndarray]], N: int) -> np.ndarray:
    """Total link compliance per actuator, shape (N, n)."""
    c = np.zeros((N, n))
    for _, a, ct in terms:
        c[:, a] += ct
    return c


# --- drives -----------------------------------------------------------------------------------


def _drives(joint_stiffness: Any, n: int) -> list[DriveStiffness]:
    """One stiffness (float, inf or callable) per actuator."""
    if callable(joint_stiffness) or isinstance(joint_stiffness, (int, float)):
        items = [joint_stiffness] * n
    else:
        items = list(joint_stiffness)
        if len(items) != n:
            raise ModelError(
                f"joint_stiffness: expected {n} entries (one per actuator), got {len(items)}"
            )
    out: list[DriveStiffness] = []
    for j, k in enumerate(items):
        if callable(k):
            out.append(k)
            continue
        try:
            kf = float(k)
        except (TypeError, ValueError) as exc:
            raise ModelError(
                f"joint_stiffness[{j}]: expected N m/rad, inf or a callable torque -> deflection, got {k!r}"
            ) from exc
        if not kf > 0.0:
            raise ModelError(f"joint_stiffness[{j}]: must be > 0 N m/rad (inf: rigid), got {kf:g}")
        out.append(kf)
    return out


def _links(links: Sequence[LinkBeam], n: int) -> np.ndarray:
    c = np.zeros(n)
    for lb in links:
        if isinstance(lb, CouplerPath):
            raise ModelError(
                f"links.{lb.name}: a CouplerPath depends on the configuration; give the arm "
                "and q (static_deflection, natural_frequencies)"
            )
        if not isinstance(lb, LinkBeam):
            raise ModelError(f"links: expected LinkBeam entries, got {type(lb).__name__}")
        if lb.actuator >= n:
            raise ModelError(
                f"links.{lb.member.name}.actuator: must be < {n} (the arm's actuators), got {lb.actuator}"
            )
        c[lb.actuator] += float(lb.compliance)
    return c


def _drive_deflections(drive: DriveStiffness, torque: np.ndarray) -> np.ndarray:
    """Output deflection [rad] of one drive at each torque of ``torque`` (shape (N,)).

    A callable is called once on the whole array; one that does not return an array of
    the same shape (a scalar-only callable) is called per entry.
    """
    if not callable(drive):
        return np.zeros_like(torque) if math.isinf(drive) else torque / drive
    out = np.asarray(drive(torque), dtype=float)
    if out.shape != torque.shape:
        out = np.array([float(np.asarray(drive(float(t)), dtype=float)) for t in torque])
    return out


def _drive_compliances(drive: DriveStiffness, torque: np.ndarray) -> np.ndarray:
    """Tangent compliance ``d theta / d tau`` [rad/(N m)] at each torque (shape (N,)).

    A callable's by the central difference with step ``1e-6 max(1, |tau|)``.
    """
    if not callable(drive):
        return np.full(torque.shape, 0.0 if math.isinf(drive) else 1.0 / drive)
    h = 1e-6 * np.maximum(1.0, np.abs(torque))
    c = (_drive_deflections(drive, torque + h) - _drive_deflections(drive, torque - h)) / (2 * h)
    bad = ~(np.isfinite(c) & (c >= 0.0))
    if np.any(bad):
        raise ModelError(
            f"joint_stiffness: the deflection curve must rise with torque, slope {c[bad][0]:g}"
        )
    return c


def _compliance_rows(drives: list[DriveStiffness], tau: np.ndarray) -> np.ndarray:
    """Drive tangent compliances, shape (N, n), at the torques ``tau`` (N, n)."""
    return np.stack([_drive_compliances(d, tau[:, j]) for j, d in enumerate(drives)], axis=1)


def actuator_compliances(
    joint_stiffness: Any,
    n: int,
    *,
    links: Sequence[LinkBeam] = (),
    torque: Any = None,
) -> np.ndarray:
    """Total compliance per actuator, drive in series with its link [rad/(N m)].

    ``c_j = c_drive,j(tau_j) + sum of the link compliances on actuator j`` (tangent
    compliance of a callable drive at ``torque``, zero torque if None). 0 for a rigid
    actuator (drive ``inf`` and no link).
    """
    drives = _drives(joint_stiffness, n)
    tau = np.zeros(n) if torque is None else np.asarray(torque, dtype=float).reshape(n)
    return _compliance_rows(drives, tau[None])[0] + _links(links, n)


# --- 2. static deflection -----------------------------------------------------------------------


@dataclass(frozen=True)
class StaticDeflection:
    """Static tool displacement under gravity and a payload at one configuration.

    Attributes
    ----------
    q : ndarray, shape (n,) [rad]
        DH joint angles.
    torque : ndarray, shape (n,) [N m]
        Actuator torques held (gravity + payload).
    drive_deflection, link_deflection : ndarray, shape (n,) [rad]
        Actuator-coordinate rotations of the drives and of the links' equivalent springs.
    tool_displacement : ndarray, shape (3,) [m]
        Total translation of the tool point (payload point) in the base frame.
    tool_rotation : ndarray, shape (3,) [rad]
        Small rotation vector of the tool.
    from_drives, from_links : ndarray, shape (3,) [m]
        The two parts of ``tool_displacement``.
    """

    q: np.ndarray
    torque: np.ndarray
    drive_deflection: np.ndarray
    link_deflection: np.ndarray
    tool_displacement: np.ndarray
    tool_rotation: np.ndarray
    from_drives: np.ndarray
    from_links: np.ndarray

    @property
    def magnitude(self) -> float:
        """``|dx|`` [m]."""
        return float(np.linalg.norm(self.tool_displacement))


def _single_q(arm: Arm, q: Any) -> np.ndarray:
    arr = np.asarray(q, dtype=float)
    if arr.shape != (arm.n_joints,):
        raise ModelError(f"q: expected shape ({arm.n_joints},), got {arr.shape}")
    return arr


def _point_jacobian(arm: Arm, q: Any, point_in_tool: np.ndarray) -> Any:
    """Jacobian of a point fixed in the tool frame: ``J_v - [r]x J_w``, ``r = R p``.

    CasADi (6, n) for a symbolic column q; NumPy (N, 6, n) for numeric q of shape (N, n)
    (one batched kinematics call for every configuration).
    """
    if B.is_casadi(q):
        J = jacobian(arm, q)
        r = forward_kinematics(arm, q)[:3, :3] @ ca.DM(point_in_tool)
        skew = ca.vertcat(
            ca.horzcat(0.0, -r[2], r[1]), ca.horzcat(r[2], 0.0, -r[0]), ca.horzcat(-r[1], r[0], 0.0)
        )
        return ca.vertcat(J[:3, :] - skew @ J[3:, :], J[3:, :])
    J = np.asarray(jacobian(arm, q), dtype=float).reshape(-1, 6, arm.n_joints)
    R = np.asarray(forward_kinematics(arm, q), dtype=float).reshape(-1, 4, 4)[:, :3, :3]
    r = R @ point_in_tool  # (N, 3)
    zero = np.zeros(r.shape[0])
    skew = np.stack(
        [
            np.stack([zero, -r[:, 2], r[:, 1]], axis=1),
            np.stack([r[:, 2], zero, -r[:, 0]], axis=1),
            np.stack([-r[:, 1], r[:, 0], zero], axis=1),
        ],
        axis=1,
    )
    out = J.copy()
    out[:, :3] = J[:, :3] - skew @ J[:, 3:]
    return out


def _payload_com(payload_com: Any) -> np.ndarray:
    arr = np.asarray(payload_com, dtype=float)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ModelError(f"payload_com_m: expected 3 finite numbers, got {payload_com!r}")
    return arr


def _payload(payload: Any) -> float:
    payload = float(payload)
    if not (math.isfinite(payload) and payload >= 0.0):
        raise ModelError(f"payload_kg: must be >= 0, got {payload:g}")
    return payload


def _samples(arm: Arm, q_samples: Any) -> np.ndarray:
    qs = np.asarray(q_samples, dtype=float)
    if qs.ndim != 2 or qs.shape[1] != arm.n_joints or qs.shape[0] == 0:
        raise ModelError(
            f"q_samples: expected shape (N, {arm.n_joints}) with N >= 1, got {qs.shape}"
        )
    return qs


def _held_torques(arm: Arm, q: Any, payload: float, pc: np.ndarray) -> tuple[Any, Any]:
    """Actuator torques under gravity + payload, and the payload point's actuator Jacobian.

    ``tau = tau_g(q) - P^T J_p^T m_p g`` (in actuator coordinates), ``J_p P``: for a
    symbolic q CasADi expressions (n, 1) and (6, n); for numeric q of shape (N, n)
    NumPy arrays (N, n) and (N, 6, n), every configuration in one batched call of
    :func:`~hsarm_core.gravity_torques` and the kinematics.
    """
    P = arm.actuator_matrix
    tau = gravity_torques(arm, q, coordinates="actuator")
    if B.is_casadi(q):
        Jp = _point_jacobian(arm, q, pc) @ ca.DM(P)
        if payload:
            tau = tau - Jp[:3, :].T @ ca.DM(payload * arm.gravity)
        return tau, Jp
    Jp = _point_jacobian(arm, q, pc) @ P
    tau = np.asarray(tau, dtype=float).reshape(-1, arm.n_joints)
    if payload:
        tau = tau - np.einsum("nij,i->nj", Jp[:, :3], payload * np.asarray(arm.gravity, float))
    return tau, Jp


def tool_deflection(
    arm: Arm,
    q: Any,
    compliance: Sequence[Scalar],
    *,
    payload: float = 0.0,
    payload_com: Any = (0.0, 0.0, 0.0),
) -> Any:
    """Tool-point translation for linear actuator compliances, NumPy or CasADi.

    The linear case of :func:`static_deflection`, for an optimiser's constraint:
    ``dx = J_p P d phi`` with ``d phi_j = -c_j tau_j`` (module docstring).

    Parameters
    ----------
    arm : Arm
    q : ndarray, shape (n,) [rad], or casadi (n, 1)
    compliance : sequence of n scalars [rad/(N m)]
        Per actuator, drive plus link (e.g. ``1 / k + LinkBeam.compliance``); a scalar
        may be a CasADi expression of the member sizes (0: rigid).
    payload : float [kg]
    payload_com : sequence of 3 [m]

    Returns
    -------
    dx : ndarray, shape (3,) [m], or casadi (3, 1)
    """
    n = arm.n_joints
    if len(compliance) != n:
        raise ModelError(
            f"compliance: expected {n} entries (one per actuator), got {len(compliance)}"
        )
    pc = _payload_com(payload_com)
    if not B.is_casadi(q):
        tau, Jp = _held_torques(arm, _single_q(arm, q)[None], float(payload), pc)
        tau, Jp = tau[0], Jp[0]
    else:
        tau, Jp = _held_torques(arm, q, float(payload), pc)
    if B.is_casadi(q) or any(B.is_casadi(c) for c in compliance):
        tau_c = tau if B.is_casadi(tau) else ca.DM(tau)
        dphi = ca.vertcat(*[-compliance[j] * tau_c[j] for j in range(n)])
        Jv = Jp[:3, :] if B.is_casadi(Jp) else ca.DM(Jp[:3])
        return Jv @ dphi
    dphi = -np.array([float(c) for c in compliance]) * tau
    return Jp[:3] @ dphi


@dataclass(frozen=True)
class StaticDeflections:
    """Static tool displacements at N configurations, with each source's part.

    The batched :class:`StaticDeflection` (:func:`static_deflections`); the tool
    translation is split exactly (it is linear in the actuator rotations) into one part
    per drive and one per link beam: ``tool_displacement = per_drive.sum(1) +
    per_link.sum(1)``.

    Attributes
    ----------
    q : ndarray, shape (N, n) [rad]
    torque : ndarray, shape (N, n) [N m]
        Actuator torques held (gravity + payload).
    drive_deflection, link_deflection : ndarray, shape (N, n) [rad]
    tool_displacement, tool_rotation : ndarray, shape (N, 3) [m], [rad]
    per_drive : ndarray, shape (N, n, 3) [m]
        Tool translation from each actuator's drive (``J_p P e_j d phi_drive,j``).
    per_link : ndarray, shape (N, L, 3) [m]
        Tool translation from each link beam, in the order of ``links``.
    link_names : tuple of str
        The members' names of the link beams.
    """

    q: np.ndarray
    torque: np.ndarray
    drive_deflection: np.ndarray
    link_deflection: np.ndarray
    tool_displacement: np.ndarray
    tool_rotation: np.ndarray
    per_drive: np.ndarray
    per_link: np.ndarray
    link_names: tuple[str, ...] = ()

    @property
    def magnitudes(self) -> np.ndarray:
        """``|dx|`` at each configuration [m], shape (N,)."""
        return np.linalg.norm(self.tool_displacement, axis=1)

    @property
    def worst(self) -> int:
        """Index of the configuration with the largest ``|dx|``."""
        return int(np.argmax(self.magnitudes))

    def at(self, k: int) -> StaticDeflection:
        """The :class:`StaticDeflection` of configuration ``k``."""
        return StaticDeflection(
            q=self.q[k],
            torque=self.torque[k],
            drive_deflection=self.drive_deflection[k],
            link_deflection=self.link_deflection[k],
            tool_displacement=self.tool_displacement[k],
            tool_rotation=self.tool_rotation[k],
            from_drives=self.per_drive[k].sum(axis=0),
            from_links=self.per_link[k].sum(axis=0),
        )


def static_deflections(
    arm: Arm,
    q_samples: Any,
    joint_stiffness: Any,
    *,
    links: Sequence[Link] = (),
    payload: float = 0.0,
    payload_com: Any = (0.0, 0.0, 0.0),
) -> StaticDeflections:
    """:func:`static_deflection` at every configuration of ``q_samples`` at once.

    The gravity torques and the payload point's Jacobian come from one batched call
    each (:func:`~hsarm_core.gravity_torques`, :func:`~hsarm_core.jacobian` on (N, n)
    arrays), a callable drive is called once on the (N,) torques.

    Parameters
    ----------
    arm : Arm
    q_samples : ndarray, shape (N, n) [rad]
    joint_stiffness, links, payload, payload_com
        As for :func:`static_deflection`.

    Returns
    -------
    StaticDeflections
    """
    n = arm.n_joints
    qs = _samples(arm, q_samples)
    payload = _payload(payload)
    pc = _payload_com(payload_com)
    drives = _drives(joint_stiffness, n)
    terms = _link_terms(arm, qs, links)
    tau, Jp = _held_torques(arm, qs, payload, pc)
    d_drive = -np.stack([_drive_deflections(d, tau[:, j]) for j, d in enumerate(drives)], axis=1)
    per_link = np.zeros((qs.shape[0], len(terms), 6))
    for i, (_, a, ct) in enumerate(terms):
        per_link[:, i] = Jp[:, :, a] * (-ct * tau[:, a])[:, None]
    d_link = -_link_compliance(n, terms, qs.shape[0]) * tau
    per_drive = Jp * d_drive[:, None, :]  # (N, 6, n): column j is drive j's part
    total = np.einsum("nij,nj->ni", Jp, d_drive) + np.einsum("nij,nj->ni", Jp, d_link)
    return StaticDeflections(
        q=qs,
        torque=tau,
        drive_deflection=d_drive,
        link_deflection=d_link,
        tool_displacement=total[:, :3],
        tool_rotation=total[:, 3:],
        per_drive=np.transpose(per_drive[:, :3, :], (0, 2, 1)),
        per_link=per_link[:, :, :3],
        link_names=tuple(t[0] for t in terms),
    )


def static_deflection(
    arm: Arm,
    q: Any,
    joint_stiffness: Any,
    *,
    links: Sequence[Link] = (),
    payload: float = 0.0,
    payload_com: Any = (0.0, 0.0, 0.0),
) -> StaticDeflection:
    """Static tip deflection under gravity and a payload (model: module docstring).

    Parameters
    ----------
    arm : Arm
        Its bodies give the gravity load (members enter through their bodies, e.g.
        :meth:`~hsarm_core.members.Member.to_body`).
    q : ndarray, shape (n,) [rad]
        DH joint angles.
    joint_stiffness : float, or sequence of (float or callable), one per actuator
        Drive stiffness at the actuator output [N m/rad] (``math.inf``: rigid), or a
        callable output torque [N m] -> output deflection [rad] (e.g.
        ``HarmonicDrive.deflection``, the three-slope curve).
    links : sequence of LinkBeam or CouplerPath
        Link members as equivalent rotational springs in series with the drives (a
        :class:`CouplerPath` depends on the configuration; paths on one actuator are in
        parallel).
    payload : float [kg]
        Point mass at ``payload_com`` (tool frame), loading the arm through the tool
        Jacobian.
    payload_com : sequence of 3 [m]

    Returns
    -------
    StaticDeflection
        The one configuration of :func:`static_deflections`.
    """
    q = _single_q(arm, q)
    return static_deflections(
        arm, q[None], joint_stiffness, links=links, payload=payload, payload_com=payload_com
    ).at(0)


# --- 3. natural frequencies ---------------------------------------------------------------------


@dataclass(frozen=True)
class NaturalFrequencies:
    """Undamped natural frequencies of the arm about one configuration.

    Attributes
    ----------
    q : ndarray, shape (n,) [rad]
    frequencies : ndarray, shape (k,) [Hz]
        Ascending; one per flexible actuator (k = n minus the rigid ones).
    mode_shapes : ndarray, shape (n, k)
        Columns in actuator coordinates, mass-normalised (``v^T M v = 1``), zero on the
        rigid actuators.
    stiffness : ndarray, shape (n,) [N m/rad]
        Effective stiffness per actuator (drive in series with its link; inf: rigid).
    """

    q: np.ndarray
    frequencies: np.ndarray
    mode_shapes: np.ndarray
    stiffness: np.ndarray

    @property
    def first(self) -> float:
        """The lowest natural frequency [Hz]."""
        return float(self.frequencies[0])


@dataclass(frozen=True)
class FirstNaturalFrequency:
    """The worst (lowest) first natural frequency over a sample of configurations.

    Attributes
    ----------
    frequency : float [Hz]
        ``min`` over the sample.
    q : ndarray, shape (n,) [rad]
        Configuration where it occurs.
    mode_shape : ndarray, shape (n,)
        Its mode (actuator coordinates, mass-normalised).
    frequencies : ndarray, shape (N,) [Hz]
        First frequency at each sampled configuration.
    samples : ndarray, shape (N, n) [rad]
    """

    frequency: float
    q: np.ndarray
    mode_shape: np.ndarray
    frequencies: np.ndarray
    samples: np.ndarray


def natural_frequencies(
    arm: Arm,
    q: Any,
    joint_stiffness: Any,
    *,
    links: Sequence[Link] = (),
    payload: float = 0.0,
    payload_com: Any = (0.0, 0.0, 0.0),
    include_drive_inertia: bool = False,
    drive_torque: DriveTorque = "static",
) -> NaturalFrequencies:
    """Natural frequencies from ``K v = w^2 M v`` in actuator coordinates (module docstring).

    Parameters
    ----------
    arm : Arm
    q : ndarray, shape (n,) [rad]
    joint_stiffness : float, or sequence of (float or callable)
        As for :func:`static_deflection`; a callable's tangent stiffness is taken at the
        torque chosen by ``drive_torque``.
    links : sequence of LinkBeam or CouplerPath
    payload : float [kg]
        Added to the mass matrix (and to the static torque) at ``payload_com`` (tool frame).
    payload_com : sequence of 3 [m]
    include_drive_inertia : bool
        Add the reflected rotor inertia ``N^2 J`` to M (False: the motor is held by its
        servo loop, the rotor is on the far side of the spring).
    drive_torque : {'static', 'zero'}
        Torque at which a callable drive's tangent stiffness is taken: the static
        gravity + payload torque at q, or zero (softest slope of a three-slope curve).

    Returns
    -------
    NaturalFrequencies

    Raises
    ------
    ModelError
        For bad input, or a mass matrix that is singular on the flexible coordinates.
    """
    q = _single_q(arm, q)
    c, M = _vibration_setup(
        arm, q[None], joint_stiffness, links, payload, payload_com, include_drive_inertia,
        drive_torque,
    )  # fmt: skip
    c, M = c[0], M[0]
    n = arm.n_joints
    flex = _flexible(c)
    Mf = M[np.ix_(flex, flex)]
    Kf = np.diag(1.0 / c[flex])
    try:
        w2, V = scipy.linalg.eigh(Kf, Mf)
    except np.linalg.LinAlgError as exc:
        raise _singular(flex) from exc
    modes = np.zeros((n, flex.size))
    modes[flex] = V
    with np.errstate(divide="ignore"):
        stiffness = np.where(c > 0.0, 1.0 / np.where(c > 0.0, c, 1.0), math.inf)
    return NaturalFrequencies(
        q=q,
        frequencies=np.sqrt(np.maximum(w2, 0.0)) / (2.0 * math.pi),
        mode_shapes=modes,
        stiffness=stiffness,
    )


def _flexible(c: np.ndarray) -> np.ndarray:
    flex = np.flatnonzero(c > 0.0)
    if flex.size == 0:
        raise ModelError("joint_stiffness: every actuator is rigid; there is nothing to vibrate")
    return flex


def _singular(flex: np.ndarray) -> ModelError:
    return ModelError(
        "mass matrix: singular on the flexible actuators "
        f"{[int(j) for j in flex]} (a coordinate without inertia); make it rigid (inf)"
    )


def _vibration_setup(
    arm: Arm, qs: np.ndarray, joint_stiffness: Any, links: Sequence[Link], payload: Any,
    payload_com: Any, include_drive_inertia: bool, drive_torque: str,
) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Compliances (N, n) and actuator-space mass matrices (N, n, n) at configurations qs.

    One batched call each of the gravity torques (for a callable drive's tangent at the
    static torque) and of the loaded arm's mass matrix.
    """
    n = arm.n_joints
    if drive_torque not in ("static", "zero"):
        raise ModelError(f"drive_torque: expected 'static' or 'zero', got {drive_torque!r}")
    payload = _payload(payload)
    pc = _payload_com(payload_com)
    drives = _drives(joint_stiffness, n)
    c_link = _link_compliance(n, _link_terms(arm, qs, links), qs.shape[0])
    if drive_torque == "static":
        tau, _ = _held_torques(arm, qs, payload, pc)
    else:
        tau = np.zeros(qs.shape)
    c = _compliance_rows(drives, tau) + c_link
    loaded = arm.with_payload(payload, pc) if payload > 0.0 else arm
    M = np.asarray(
        mass_matrix(
            loaded, qs, coordinates="actuator", include_drive_inertia=include_drive_inertia
        ),
        dtype=float,
    ).reshape(-1, n, n)
    return c, M


def first_frequencies(c: np.ndarray, M: np.ndarray) -> np.ndarray:
    """The first natural frequency [Hz] at each of N configurations, shape (N,).

    Parameters
    ----------
    c : ndarray, shape (N, n) [rad/(N m)]
        Compliance per actuator (drive in series with its links; 0: rigid).
    M : ndarray, shape (N, n, n) [kg m^2]
        Mass matrices in the same (actuator) coordinates.

    ``K v = w^2 M v`` with ``K = diag(1 / c)`` on the flexible coordinates is, with
    ``D = diag(sqrt(c))``, the standard symmetric problem ``D M D u = mu u``,
    ``mu = 1 / w^2``: the first frequency is the largest ``mu``
    (:func:`numpy.linalg.eigvalsh` over the batch). A batched Cholesky factorisation
    checks that M is positive definite (what :func:`scipy.linalg.eigh` needs).
    Configurations whose set of flexible coordinates differs are solved one by one.
    """
    flex_rows = c > 0.0
    if not np.all(flex_rows == flex_rows[0]):
        out = np.empty(c.shape[0])
        for i in range(c.shape[0]):
            flex = _flexible(c[i])
            try:
                w2 = scipy.linalg.eigh(
                    np.diag(1.0 / c[i, flex]), M[i][np.ix_(flex, flex)], eigvals_only=True
                )
            except np.linalg.LinAlgError as exc:
                raise _singular(flex) from exc
            out[i] = math.sqrt(max(w2[0], 0.0)) / (2.0 * math.pi)
        return out
    flex = _flexible(c[0])
    Mf = M[:, flex][:, :, flex]
    try:
        np.linalg.cholesky(Mf)
    except np.linalg.LinAlgError as exc:
        raise _singular(flex) from exc
    d = np.sqrt(c[:, flex])
    mu = np.linalg.eigvalsh(d[:, :, None] * Mf * d[:, None, :])[:, -1]
    return np.sqrt(1.0 / mu) / (2.0 * math.pi)


def first_natural_frequency(
    arm: Arm, q_samples: Any, joint_stiffness: Any, **kwargs: Any
) -> FirstNaturalFrequency:
    """The worst (lowest) first natural frequency over configurations ``q_samples``.

    Every configuration at once: the gravity torques and mass matrices in one batched
    call each, the eigenvalues by :func:`numpy.linalg.eigvalsh` over the batch
    (:func:`first_frequencies`); the mode shape of the worst configuration from
    :func:`natural_frequencies` there.

    Parameters
    ----------
    arm : Arm
    q_samples : ndarray, shape (N, n) [rad]
    joint_stiffness : as for :func:`natural_frequencies`
    **kwargs
        As for :func:`natural_frequencies` (``links``, ``payload``, ``payload_com``,
        ``include_drive_inertia``, ``drive_torque``); unknown keywords raise.

    Returns
    -------
    FirstNaturalFrequency
    """
    allowed = {"links", "payload", "payload_com", "include_drive_inertia", "drive_torque"}
    unknown = sorted(set(kwargs) - allowed)
    if unknown:
        raise ModelError(
            f"first_natural_frequency: unknown keyword {unknown[0]!r} (allowed: {', '.join(sorted(allowed))})"
        )
    qs = _samples(arm, q_samples)
    opts = {
        "links": (), "payload": 0.0, "payload_com": (0.0, 0.0, 0.0),
        "include_drive_inertia": False, "drive_torque": "static", **kwargs,
    }  # fmt: skip
    c, M = _vibration_setup(
        arm, qs, joint_stiffness, opts["links"], opts["payload"], opts["payload_com"],
        opts["include_drive_inertia"], opts["drive_torque"],
    )  # fmt: skip
    firsts = first_frequencies(c, M)
    k = int(np.argmin(firsts))
    worst = natural_frequencies(arm, qs[k], joint_stiffness, **kwargs)
    return FirstNaturalFrequency(
        frequency=float(firsts[k]),
        q=qs[k],
        mode_shape=worst.mode_shapes[:, 0],
        frequencies=firsts,
        samples=qs,
    )


def frequency_margins(
    mass_matrix: Any, stiffness: Sequence[Scalar], min_frequency: float
) -> list[Scalar]:
    """Pivots of ``K - w_min^2 M``: all > 0 if and only if every natural frequency > ``f_min``.

    ``A = K - (2 pi f_min)^2 M`` with ``K = diag(stiffness)`` is factored ``A = L D L^T``
    without pivoting; by **Sylvester's law of inertia** the number of negative pivots
    ``D_kk`` equals the number of eigenvalues of ``K v = w^2 M v`` below ``w_min^2``
    (``A`` is congruent to ``M^(1/2) (M^(-1/2) K M^(-1/2) - w_min^2) M^(1/2)``). The
    pivots are rational in the entries of M and K, so ``D_kk >= 0`` are smooth
    constraints with exact CasADi derivatives, where an eigenvalue is not. Once a pivot
    is negative the later ones carry no meaning; the set is still infeasible.

    Parameters
    ----------
    mass_matrix : ndarray, shape (n, n) or (N, n, n) [kg m^2], or casadi (n, n)
        In the coordinates of the springs (actuator coordinates), rigid ones removed.
    stiffness : sequence of n scalars [N m/rad]
        Finite spring stiffness per coordinate (float, NumPy or CasADi).
    min_frequency : float [Hz]

    Returns
    -------
    list of n scalars [N m/rad]
        ``D_kk`` (shape (N,) arrays for a batch of mass matrices).

    Examples
    --------
    >>> import numpy as np
    >>> M = np.diag([1.0, 2.0])
    >>> [round(float(d), 3) for d in frequency_margins(M, [400.0, 800.0], 2.0)]  # both modes at 3.18 Hz > 2 Hz
    [242.086, 484.173]
    """
    n = len(stiffness)
    w2 = (2.0 * math.pi * float(min_frequency)) ** 2
    batched = isinstance(mass_matrix, np.ndarray) and mass_matrix.ndim == 3

    def entry(i: int, j: int) -> Any:
        m = mass_matrix[:, i, j] if batched else mass_matrix[i, j]
        a = -w2 * m
        return stiffness[i] + a if i == j else a

    return B.ldl(entry, n)[1]
