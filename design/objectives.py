"""Design objectives and constraints over a workspace sample (docs/source.md §2).

Every objective is a named function of an :class:`Evaluation` (a mechanism, its
parameters and a workspace sample). The same lines run

* with NumPy, parameters as floats and the workspace as ``(N,)`` arrays, and
* with CasADi, parameters as MX (or SX) symbols and the workspace as constant
  ``DM`` columns: every workspace quantity is then one vectorised expression
  (elementwise ops, ``ca.sum1``, ``ca.mmax``), which keeps the NLP graph small.

Objectives (``OBJECTIVES``; sense, unit):

* ``decoupling_max``, ``decoupling_mean`` (min, -): ``|H12| / sqrt(H11 H22)`` (2.2.4);
* ``invariance`` (min, -): spread (max - min) of H11, H22 and H12 over the workspace,
  relative to the mean diagonal (2.2.3; 0 = configuration-invariant);
* ``isotropy_min``, ``isotropy_mean`` (max, -): minor/major axis ratio of the
  Cartesian inertia ellipse ``C = J^-T H J^-1`` in the arm plane (2.4.2)-(2.4.3);
* ``mean_power`` (min, W/N^2): mean of A (2.3.3), (2.5.4)-(2.5.9);
* ``moving_mass`` (min, kg): links, counterweights and carried tip mass;
* ``reflected_inertia`` (min, kg m^2): ``sum_i mean(H_ii) / N_i^2 + J_rotor,i`` over
  the two actuators, the inertia the motors see.

Each has a *smooth* form the optimiser minimises (decoupling: the squared ratio;
isotropy: the anisotropy ``((l_max - l_min)/(l_max + l_min))^2`` of
:func:`hsarm_core.measures.anisotropy_2x2`, minimised to maximise isotropy) and,
where the two are related by a monotone map point by point, the map of a bound
(``decoupling_max <= e`` iff ``max ratio^2 <= e^2``).

Constraint specifications (frozen dataclasses) produce named
:class:`ConstraintEntry` objects, each with a reported value, a bound, a sense and
the solver terms (``g <= 0`` and ``h = 0``).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, Literal, get_args

import casadi as ca
import numpy as np

from hsarm_core import backend as B
from hsarm_core import measures as ms
from hsarm_core.errors import ModelError

from .mechanisms import InertiaEntries, Mechanism, _is_sym
from .whole_arm import WholeArmModel, stacked_entries

__all__ = [
    "CONSTRAINT_KINDS",
    "OBJECTIVES",
    "ConstraintEntry",
    "ConstraintSpec",
    "CounterweightLimit",
    "Decoupling",
    "Evaluation",
    "ForearmComForward",
    "LengthClosure",
    "NaturalFrequencyLimit",
    "ObjectiveSpec",
    "ParameterBounds",
    "Reach",
    "Workspace",
    "constraint_from_dict",
    "evaluate_objectives",
    "whole_arm_measures",
]

Sense = Literal["min", "max"]


def _frozen(a: Any, field_name: str) -> np.ndarray:
    arr = np.array(a, dtype=float).ravel()
    if arr.size == 0 or not np.all(np.isfinite(arr)):
        raise ModelError(f"workspace.{field_name}: expected finite angles [rad], got {a!r}")
    arr.setflags(write=False)
    return arr


# --- workspace -------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Workspace:
    """A sample of configurations, mechanism-independent (docs/source.md §3 convention).

    Attributes
    ----------
    theta1 : ndarray, shape (N,) [rad]
        Base rotation.
    theta2 : ndarray, shape (N,) [rad]
        Absolute upper-arm angle from the horizontal.
    elbow : ndarray, shape (N,) [rad]
        Forearm direction minus upper-arm direction
        (:meth:`design.mechanisms.Mechanism.theta3` maps it to the drive's theta3).
    """

    theta1: np.ndarray
    theta2: np.ndarray
    elbow: np.ndarray

    def __post_init__(self) -> None:
        arrays = [_frozen(getattr(self, n), n) for n in ("theta1", "theta2", "elbow")]
        n = max(a.size for a in arrays)
        for name, a in zip(("theta1", "theta2", "elbow"), arrays, strict=True):
            if a.size not in (1, n):
                raise ModelError(f"workspace.{name}: expected {n} angles (or 1), got {a.size}")
            out = np.broadcast_to(a, (n,)).copy()
            out.setflags(write=False)
            object.__setattr__(self, name, out)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Workspace):
            return NotImplemented
        return all(
            np.array_equal(getattr(self, n), getattr(other, n))
            for n in ("theta1", "theta2", "elbow")
        )

    def __hash__(self) -> int:
        return hash(tuple(getattr(self, n).tobytes() for n in ("theta1", "theta2", "elbow")))

    @property
    def n_points(self) -> int:
        return int(self.theta2.size)

    def angles(self, mechanism: Mechanism) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(theta1, theta2, theta3)`` [rad] in the drive's absolute angles."""
        return self.theta1, self.theta2, np.asarray(mechanism.theta3(self.theta2, self.elbow))

    @classmethod
    def grid(
        cls,
        theta2: Sequence[float],
        elbow: Sequence[float],
        theta1: Sequence[float] = (0.0,),
    ) -> Workspace:
        """The full product of the given angle values [rad] (theta1 slowest)."""
        t1, t2, el = np.meshgrid(
            np.asarray(theta1, float), np.asarray(theta2, float), np.asarray(elbow, float),
            indexing="ij",
        )  # fmt: skip
        return cls(t1.ravel(), t2.ravel(), el.ravel())

    @classmethod
    def from_ranges(
        cls,
        theta2_range: tuple[float, float],
        elbow_range: tuple[float, float],
        n_theta2: int = 40,
        n_elbow: int = 40,
        theta1: Sequence[float] = (0.0,),
    ) -> Workspace:
        """An evenly spaced ``n_theta2 x n_elbow`` grid over two ranges [rad]."""
        for name, n in (("n_theta2", n_theta2), ("n_elbow", n_elbow)):
            if int(n) < 1:
                raise ModelError(f"workspace.{name}: must be >= 1, got {n}")
        return cls.grid(
            np.linspace(*theta2_range, int(n_theta2)),
            np.linspace(*elbow_range, int(n_elbow)),
            theta1,
        )

    @classmethod
    def from_dh(cls, theta1: Any, theta2: Any, theta3_dh: Any) -> Workspace:
        """From the thesis arm's DH angles [rad]: ``elbow = theta3_DH - pi/2``."""
        return cls(theta1, theta2, Mechanism.elbow_from_dh(np.asarray(theta3_dh, dtype=float)))

    @classmethod
    def from_arm(
        cls, arm: Any, n_theta2: int = 40, n_elbow: int = 40, n_theta1: int = 1
    ) -> Workspace:
        """A grid over the arm's joint limits (joints 1-3, DH convention of the thesis arm).

        ``theta2`` is DH theta2 (the absolute upper-arm angle), ``elbow = theta3_DH - pi/2``
        (:meth:`Mechanism.elbow_from_dh`); with ``n_theta1 = 1`` theta1 = 0 (no objective
        depends on it).
        """
        lo, hi = arm.lower, arm.upper
        el = (Mechanism.elbow_from_dh(lo[2]), Mechanism.elbow_from_dh(hi[2]))
        t1 = np.linspace(lo[0], hi[0], n_theta1) if n_theta1 > 1 else (0.0,)
        return cls.from_ranges((lo[1], hi[1]), el, n_theta2, n_elbow, t1)

    @classmethod
    def from_tip_points(
        cls, points: Any, l2: float, lf: float, *, elbow_sign: float = -1.0
    ) -> Workspace:
        """Configurations that put the tip of an arm ``(l2, lf)`` on given points.

        Planar two-link inverse kinematics: ``|p|^2 = l2^2 + lf^2 + 2 l2 lf cos(elbow)``.

        Parameters
        ----------
        points : array_like, shape (M, 3) [m] (base frame) or (M, 2) (planar ``(r, z)``)
        l2, lf : float [m]
            Upper-arm and forearm lengths.
        elbow_sign : {-1, +1}
            Branch: -1 puts the elbow above the line shoulder-tip (thesis arm, elbow
            angles in (-pi, 0)).

        Raises
        ------
        ModelError
            For a point out of reach, naming its index and distance.
        """
        p = np.atleast_2d(np.asarray(points, dtype=float))
        if p.ndim != 2 or p.shape[1] not in (2, 3):
            raise ModelError(f"points: expected shape (M, 3) or (M, 2) [m], got {p.shape}")
        if p.shape[1] == 3:
            t1, r, z = np.arctan2(p[:, 1], p[:, 0]), np.hypot(p[:, 0], p[:, 1]), p[:, 2]
        else:
            t1, r, z = np.zeros(len(p)), p[:, 0], p[:, 1]
        d2 = r**2 + z**2
        c = (d2 - l2**2 - lf**2) / (2 * l2 * lf)
        bad = np.flatnonzero(np.abs(c) > 1 + 1e-12)
        if bad.size:
            i = int(bad[0])
            raise ModelError(
                f"points[{i}]: distance {math.sqrt(d2[i]):.4g} m from the shoulder is outside the "
                f"reach [{abs(l2 - lf):.4g}, {l2 + lf:.4g}] m of l2 = {l2:g}, lf = {lf:g}"
            )
        el = float(np.sign(elbow_sign) or -1.0) * np.arccos(np.clip(c, -1, 1))
        t2 = np.arctan2(z, r) - np.arctan2(lf * np.sin(el), l2 + lf * np.cos(el))
        return cls(t1, t2, el)


# --- reductions over the workspace (NumPy or CasADi) ------------------------------------


def _max(x: Any) -> Any:
    if B.is_casadi(x):
        return x if x.numel() == 1 else ca.mmax(x)
    return float(np.max(x))


def _min(x: Any) -> Any:
    if B.is_casadi(x):
        return x if x.numel() == 1 else ca.mmin(x)
    return float(np.min(x))


def _mean(x: Any) -> Any:
    if B.is_casadi(x):
        return x if x.numel() == 1 else ca.sum1(x) / x.numel()
    return float(np.mean(x))


def _abs(x: Any) -> Any:
    return ca.fabs(x) if B.is_casadi(x) else np.abs(x)


# --- the evaluation context -------------------------------------------------------------


class Evaluation:
    """A mechanism, its parameters and a workspace: the input of every objective.

    Parameters
    ----------
    mechanism : Mechanism
    params : mapping of str to float or CasADi scalar
    workspace : Workspace
    motor_constants : sequence of 3 float [N m/sqrt(W)], optional
        Needed by ``mean_power`` (2.3.1).
    gear_ratios : sequence of 3 float, optional
        ``N`` per actuator (default 1) for ``reflected_inertia``.
    rotor_inertias : sequence of 3 float [kg m^2], optional
        Motor-side inertia per actuator (default 0).
    whole_arm : WholeArmModel, optional
        Needed by the ``whole_arm_*`` objectives (:attr:`whole_arm_views`).
    members : sequence of design.link_members.MemberLink, optional
        The links given as members (their sections: the natural-frequency constraint's
        link springs); their sizes are in :attr:`design_parameters`.
    arm_frequency : design.arm_frequency.ArmFrequencyModel, optional
        Needed by the all-joint natural-frequency constraint.

    Quantities are computed once and cached (``H``, ``cartesian``, ``power``).
    """

    def __init__(
        self,
        mechanism: Mechanism,
        params: Mapping[str, Any],
        workspace: Workspace,
        *,
        motor_constants: Sequence[float] | None = None,
        gear_ratios: Sequence[float] | None = None,
        rotor_inertias: Sequence[float] | None = None,
        whole_arm: WholeArmModel | None = None,
        members: Sequence[Any] = (),
        arm_frequency: Any = None,
    ):
        self.mechanism = mechanism
        self.whole_arm = whole_arm
        self.arm_frequency = arm_frequency
        self.members = tuple(members)
        self.design_parameters: dict[str, Any] = dict(params)
        self.params = mechanism.resolve(params)
        self.workspace = workspace
        self.symbolic = any(_is_sym(v) for v in self.params.values())
        t1, t2, t3 = workspace.angles(mechanism)
        conv = ca.DM if self.symbolic else (lambda a: a)
        self.theta1, self.theta2, self.theta3 = conv(t1), conv(t2), conv(t3)
        self.motor_constants = (
            None if motor_constants is None else np.asarray(motor_constants, float)
        )
        self.gear_ratios = np.ones(3) if gear_ratios is None else np.asarray(gear_ratios, float)
        self.rotor_inertias = (
            np.zeros(3) if rotor_inertias is None else np.asarray(rotor_inertias, float)
        )

    @functools.cached_property
    def coefficients(self) -> Any:
        return self.mechanism.inertia_coefficients(self.params)

    @functools.cached_property
    def H(self) -> Any:
        """Entries of H in actuator coordinates over the workspace (2.5.1)-(2.5.3)."""
        return self.mechanism.inertia_entries(self.params, self.theta2, self.theta3)

    @functools.cached_property
    def cartesian(self) -> tuple[Any, Any, Any]:
        """``adj(J)^T H adj(J) = det(J)^2 C`` entries (a, b, c): C up to a positive scale.

        ``C = J^-T H J^-1`` (2.4.2); isotropy and anisotropy are scale-free, so the
        adjugate form avoids the division by ``det(J)^2``.
        """
        J = self.mechanism.planar_jacobian_entries(self.params, self.theta2, self.theta3)
        adj = ((J[1][1], -J[0][1]), (-J[1][0], J[0][0]))
        H = ((self.H.h11, self.H.h12), (self.H.h12, self.H.h22))
        C = B.mat_mul(B.transpose(adj), B.mat_mul(H, adj))
        return C[0][0], C[0][1], C[1][1]

    @functools.cached_property
    def power(self) -> Any:
        if self.motor_constants is None:
            raise ModelError(
                "motor_constants: mean_power needs the three motor constants [N m/sqrt(W)]"
            )
        return self.mechanism.mean_power_dissipation(
            self.params, self.motor_constants, self.theta1, self.theta2, self.theta3
        )

    def ratio_squared(self) -> Any:
        """``H12^2 / (H11 H22)`` per point."""
        H = self.H
        return B.mul(H.h12, H.h12) / (H.h11 * H.h22)

    @functools.cached_property
    def whole_arm_views(self) -> tuple[WholeArmView, ...]:
        """One :class:`WholeArmView` per payload sample of :attr:`whole_arm`."""
        if self.whole_arm is None:
            raise ModelError(
                "whole_arm: the whole-arm objectives need a whole-arm model "
                "(DesignProblem.whole_arm, design.whole_arm.whole_arm_model)"
            )
        return tuple(WholeArmView(self, i) for i in range(len(self.whole_arm.payloads_kg)))


class WholeArmView(Evaluation):
    """An :class:`Evaluation` whose H is the whole arm's at one payload (design.whole_arm).

    The workspace is repeated once per wrist sample, so every objective of the source's
    view (decoupling, invariance, isotropy) runs unchanged on the whole arm's H.
    """

    def __init__(self, base: Evaluation, payload_index: int):
        model = base.whole_arm
        assert model is not None
        k = model.n_wrist
        ws = base.workspace
        tiled = Workspace(np.tile(ws.theta1, k), np.tile(ws.theta2, k), np.tile(ws.elbow, k))
        super().__init__(
            base.mechanism, base.params, tiled, motor_constants=base.motor_constants,
            gear_ratios=base.gear_ratios, rotor_inertias=base.rotor_inertias,
        )  # fmt: skip
        self.base = base
        self.payload_index = payload_index
        self.payload_kg = model.payloads_kg[payload_index]

    @functools.cached_property
    def H(self) -> InertiaEntries:
        """Whole-arm H (actuator coordinates, rotors included) at every point and wrist sample."""
        b = self.base
        assert b.whole_arm is not None
        return stacked_entries(
            b.whole_arm, b.mechanism, b.params, b.theta2, b.theta3, self.payload_index
        )


# --- objectives -------------------------------------------------------------------------


def decoupling_max(ev: Evaluation) -> Any:
    """Worst case over the workspace of ``|H12| / sqrt(H11 H22)`` (2.2.4); 0 = decoupled."""
    return _max(B.sqrt(ev.ratio_squared()))


def decoupling_mean(ev: Evaluation) -> Any:
    """Mean over the workspace of ``|H12| / sqrt(H11 H22)`` (2.2.4)."""
    H = ev.H
    return _mean(_abs(H.h12) / B.sqrt(H.h11 * H.h22))


def _invariance_terms(ev: Evaluation, spread: Callable[[Any], Any]) -> list[Any]:
    H = ev.H
    m11, m22 = _mean(H.h11), _mean(H.h22)
    return [spread(H.h11) / m11, spread(H.h22) / m22, spread(H.h12) / B.sqrt(m11 * m22)]


def invariance(ev: Evaluation) -> Any:
    """Largest relative spread ``(max - min) / mean`` of H11, H22, H12 (2.2.3); 0 = invariant.

    H12's spread is taken relative to ``sqrt(mean H11 mean H22)``.
    """
    terms = _invariance_terms(ev, lambda x: _max(x) - _min(x))
    if ev.symbolic:
        return ca.mmax(ca.vertcat(*terms))
    return float(max(terms))


def _invariance_smooth(ev: Evaluation) -> Any:
    terms = _invariance_terms(ev, lambda x: B.sqrt(_mean((x - _mean(x)) ** 2) + 1e-24))
    return B.total([t * t for t in terms])


def isotropy_points(ev: Evaluation) -> Any:
    """Minor/major axis ratio ``sqrt(l_min / l_max)`` of the Cartesian ellipse per point."""
    return ms.isotropy_2x2(*ev.cartesian)


def isotropy_min(ev: Evaluation) -> Any:
    """Worst case of the inertia ellipse's axis ratio (2.4.3); 1 = circle."""
    return _min(isotropy_points(ev))


def isotropy_mean(ev: Evaluation) -> Any:
    """Mean of the inertia ellipse's axis ratio over the workspace (2.4.3)."""
    return _mean(isotropy_points(ev))


def anisotropy_points(ev: Evaluation) -> Any:
    """Smooth anisotropy of the Cartesian ellipse per point (0 = circle)."""
    return ms.anisotropy_2x2(*ev.cartesian)


def mean_power(ev: Evaluation) -> Any:
    """Mean over the workspace of the mean power dissipation ratio A (2.3.3) [W/N^2]."""
    return _mean(ev.power)


def moving_mass(ev: Evaluation) -> Any:
    """Mass of the drive's links, counterweights and tip mass [kg]."""
    return ev.mechanism.moving_mass(ev.params)


def reflected_inertia(ev: Evaluation) -> Any:
    """``mean(H11)/N2^2 + mean(H22)/N3^2 + J_rotor,2 + J_rotor,3`` [kg m^2], motor side."""
    N, Jr = ev.gear_ratios, ev.rotor_inertias
    return B.total(
        [
            B.mul(1.0 / N[1] ** 2, _mean(ev.H.h11)),
            B.mul(1.0 / N[2] ** 2, _mean(ev.H.h22)),
            float(Jr[1] + Jr[2]),
        ]
    )


def _worst(values: Sequence[Any], reduce: Callable[[Any], Any]) -> Any:
    if any(B.is_casadi(v) for v in values):
        return reduce(ca.vertcat(*values))
    return float(reduce(np.asarray(values, float)))


def whole_arm_decoupling_max(ev: Evaluation) -> Any:
    """Worst ``|H12|/sqrt(H11 H22)`` of the whole arm over workspace, wrist and payloads (2.2.4)."""
    return _worst([decoupling_max(v) for v in ev.whole_arm_views], _max)


def _whole_arm_ratio2_max(ev: Evaluation) -> Any:
    return _worst([_max(v.ratio_squared()) for v in ev.whole_arm_views], _max)


def whole_arm_decoupling_mean(ev: Evaluation) -> Any:
    """Mean of the whole arm's ``|H12|/sqrt(H11 H22)`` over workspace, wrist and payloads."""
    return _worst([decoupling_mean(v) for v in ev.whole_arm_views], _mean)


def whole_arm_invariance(ev: Evaluation) -> Any:
    """Worst over the payloads of the whole arm's :func:`invariance` (2.2.3)."""
    return _worst([invariance(v) for v in ev.whole_arm_views], _max)


def whole_arm_isotropy_min(ev: Evaluation) -> Any:
    """Worst axis ratio of the whole arm's Cartesian inertia ellipse (2.4.3)."""
    return _worst([isotropy_min(v) for v in ev.whole_arm_views], _min)


def whole_arm_reflected_inertia(ev: Evaluation) -> Any:
    """``mean(H11)/N2^2 + mean(H22)/N3^2`` of the whole arm [kg m^2], motor side, worst payload.

    The whole arm's H already holds ``N^2 J_rotor``, so this is the motor-side inertia.
    """
    N = ev.gear_ratios
    return _worst(
        [
            B.add(B.mul(1.0 / N[1] ** 2, _mean(v.H.h11)), B.mul(1.0 / N[2] ** 2, _mean(v.H.h22)))
            for v in ev.whole_arm_views
        ],
        _max,
    )


def whole_arm_measures(ev: Evaluation) -> dict[str, list[float]]:
    """Per payload sample: the whole arm's worst decoupling, invariance and worst isotropy.

    Returns
    -------
    dict
        ``{"payload_kg", "decoupling_max", "invariance", "isotropy_min"}``, one entry per
        payload of ``ev.whole_arm`` (the first at the range's minimum); each worst over
        the workspace and the wrist samples ((2.2.3), (2.2.4), (2.4.3) on the whole arm).
    """
    views = ev.whole_arm_views
    return {
        "payload_kg": [float(v.payload_kg) for v in views],
        "decoupling_max": [float(decoupling_max(v)) for v in views],
        "invariance": [float(invariance(v)) for v in views],
        "isotropy_min": [float(isotropy_min(v)) for v in views],
    }


def _aniso_bound(rho: float) -> float:
    r2 = rho * rho
    return ((1 - r2) / (1 + r2)) ** 2


@dataclass(frozen=True, slots=True)
class ObjectiveSpec:
    """A named objective: what it is, its reported value, smooth minimised form and bound map.

    The one declaration of an objective's facts (sense, unit, label, equation); they
    travel into ``summary.json`` under ``metadata.objectives`` (:meth:`metadata`).

    Attributes
    ----------
    name : str
    sense : {'min', 'max'}
        Whether a larger reported value is worse (min) or better (max).
    unit : str
        SI unit of the reported value (``'-'``: dimensionless).
    label : str
        A short description for tables and plots.
    equation : str
        Where it is defined: the source's equation numbers (``'(2.2.4)'``) or a sentence.
    value : callable
        ``Evaluation -> scalar``, the reported value.
    smooth : callable
        ``Evaluation -> scalar``, the form the optimiser **minimises** (for ``max``
        objectives a decreasing function of the value, e.g. the anisotropy).
    bound : callable or None
        Maps a bound on the value to the equivalent bound on ``smooth``
        (``value <= e`` / ``value >= e`` iff ``smooth <= bound(e)``), when one exists.
    view : {'source', 'whole_arm'}
        ``'source'``: the drive links alone (2.5.1)-(2.5.3); ``'whole_arm'``: the
        complete arm of :mod:`design.whole_arm` (needs ``Evaluation.whole_arm``).
    """

    name: str
    sense: Sense
    unit: str
    label: str
    equation: str
    value: Callable[[Evaluation], Any]
    smooth: Callable[[Evaluation], Any]
    bound: Callable[[float], float] | None = None
    view: Literal["source", "whole_arm"] = "source"

    def metadata(self) -> dict[str, str]:
        """``{"sense", "unit", "label", "equation", "view"}`` (the ``metadata.objectives`` entry)."""
        return {"sense": self.sense, "unit": self.unit, "label": self.label,
                "equation": self.equation, "view": self.view}  # fmt: skip


OBJECTIVES: dict[str, ObjectiveSpec] = {
    s.name: s
    for s in (
        ObjectiveSpec("decoupling_max", "min", "-", "max |H12|/√(H11 H22)",
                      "(2.2.4), (2.5.1)-(2.5.3)", decoupling_max,
                      lambda ev: _max(ev.ratio_squared()), lambda e: e * e),
        ObjectiveSpec("decoupling_mean", "min", "-", "mean |H12|/√(H11 H22)", "(2.2.4)",
                      decoupling_mean, lambda ev: _mean(ev.ratio_squared())),
        ObjectiveSpec("invariance", "min", "-", "variation of H over the workspace", "(2.2.3)",
                      invariance, _invariance_smooth),
        ObjectiveSpec("isotropy_min", "max", "-", "min minor/major axis of xᵀCx = 1", "(2.4.3)",
                      isotropy_min, lambda ev: _max(anisotropy_points(ev)), _aniso_bound),
        ObjectiveSpec("isotropy_mean", "max", "-", "mean minor/major axis", "(2.4.3)",
                      isotropy_mean, lambda ev: _mean(anisotropy_points(ev))),
        ObjectiveSpec("mean_power", "min", "W/N^2", "mean power ratio A",
                      "(2.3.3), (2.5.4)-(2.5.9)", mean_power, mean_power, lambda e: e),
        ObjectiveSpec("moving_mass", "min", "kg", "moving mass",
                      "sum of the moving bodies", moving_mass, moving_mass, lambda e: e),
        ObjectiveSpec("reflected_inertia", "min", "kg m^2", "reflected drive inertia",
                      "sum of mean(H_ii) / N_i^2 + J_rotor,i", reflected_inertia,
                      reflected_inertia, lambda e: e),
        ObjectiveSpec("whole_arm_decoupling_max", "min", "-", "whole arm: max |H12|/√(H11 H22)",
                      "(2.2.4) on the whole arm, docs/output.md", whole_arm_decoupling_max,
                      _whole_arm_ratio2_max, lambda e: e * e, "whole_arm"),
        ObjectiveSpec("whole_arm_decoupling_mean", "min", "-", "whole arm: mean |H12|/√(H11 H22)",
                      "(2.2.4) on the whole arm", whole_arm_decoupling_mean,
                      lambda ev: _worst([_mean(v.ratio_squared()) for v in ev.whole_arm_views], _mean),
                      None, "whole_arm"),
        ObjectiveSpec("whole_arm_invariance", "min", "-", "whole arm: variation of H",
                      "(2.2.3) on the whole arm", whole_arm_invariance,
                      lambda ev: B.total([_invariance_smooth(v) for v in ev.whole_arm_views]),
                      None, "whole_arm"),
        ObjectiveSpec("whole_arm_isotropy_min", "max", "-", "whole arm: min minor/major axis",
                      "(2.4.3) on the whole arm", whole_arm_isotropy_min,
                      lambda ev: _worst([_max(anisotropy_points(v)) for v in ev.whole_arm_views], _max),
                      _aniso_bound, "whole_arm"),
        ObjectiveSpec("whole_arm_reflected_inertia", "min", "kg m^2",
                      "whole arm: motor-side inertia", "mean(H_ii) / N_i^2 of the whole arm",
                      whole_arm_reflected_inertia, whole_arm_reflected_inertia, lambda e: e,
                      "whole_arm"),
    )
}  # fmt: skip


def objective_spec(name: str) -> ObjectiveSpec:
    """The :class:`ObjectiveSpec` of a name, or a ModelError listing the known names."""
    try:
        return OBJECTIVES[name]
    except KeyError:
        raise ModelError(
            f"objective: unknown name {name!r} (known: {', '.join(OBJECTIVES)})"
        ) from None


def evaluate_objectives(
    mechanism: Mechanism,
    params: Mapping[str, float],
    workspace: Workspace,
    *,
    motor_constants: Sequence[float] | None = None,
    gear_ratios: Sequence[float] | None = None,
    rotor_inertias: Sequence[float] | None = None,
    whole_arm: WholeArmModel | None = None,
    names: Sequence[str] | None = None,
) -> dict[str, float]:
    """Every (or the named) objective's reported value with NumPy."""
    ev = Evaluation(
        mechanism, params, workspace, motor_constants=motor_constants,
        gear_ratios=gear_ratios, rotor_inertias=rotor_inertias, whole_arm=whole_arm,
    )  # fmt: skip
    if names is None:  # every objective the inputs allow
        names = [
            n
            for n, spec in OBJECTIVES.items()
            if (n != "mean_power" or motor_constants is not None)
            and (spec.view == "source" or whole_arm is not None)
        ]
    return {n: float(objective_spec(n).value(ev)) for n in names}


# --- constraints ------------------------------------------------------------------------

Relation = Literal["<=", ">=", "=="]


@dataclass(frozen=True)
class ConstraintEntry:
    """One named constraint value: ``value <relation> bound`` and its solver terms.

    Attributes
    ----------
    name : str
        ``<spec>`` or ``<spec>.<part>``.
    label : str
        What ``value`` is, for messages (``|H12|/sqrt(H11 H22)``).
    value, bound : scalar
    relation : {'<=', '>=', '=='}
    unit : str
    le : tuple of scalar
        Solver terms ``g <= 0`` (scaled to O(1)).
    eq : tuple of scalar
        Solver terms ``h = 0``.
    """

    name: str
    label: str
    value: Any
    bound: float
    relation: Relation
    unit: str = ""
    le: tuple[Any, ...] = ()
    eq: tuple[Any, ...] = ()


@dataclass(frozen=True)
class ConstraintSpec:
    """Base of the constraint specifications a study can set (each named)."""

    kind: ClassVar[str] = ""

    @property
    def name(self) -> str:
        return self.kind

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        raise NotImplementedError  # pragma: no cover - abstract

    def parameter_bounds(self, mechanism: Mechanism) -> dict[str, tuple[float, float]]:
        """Bounds on single parameters this constraint implies (applied as variable bounds)."""
        return {}

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind}
        for k, v in self.__dict__.items():
            out[k] = v.tolist() if isinstance(v, np.ndarray) else v
        return out


@dataclass(frozen=True)
class Reach(ConstraintSpec):
    """The tip must reach given points or an annulus about the shoulder.

    ``|T2| - |T3|| + margin <= |p| <= |T2| + |T3| - margin`` for every point, with
    ``T2 u(theta2) + T3 u(theta3)`` the tip chain (``|T2| = l2``, ``|T3| = lf``).

    Parameters
    ----------
    points_m : array_like, shape (M, 3) or (M, 2) [m], optional
        (stored as a tuple of tuples, so the specification is hashable)
        Points in the base frame (shoulder at the origin) or planar ``(r, z)``.
    radius_min_m, radius_max_m : float [m], optional
        The annulus to cover (instead of, or with, points).
    margin_m : float [m]
    """

    kind: ClassVar[str] = "reach"
    points_m: Any = None
    radius_min_m: float | None = None
    radius_max_m: float | None = None
    margin_m: float = 0.0

    def __post_init__(self) -> None:
        radii = []
        if self.points_m is not None:
            p = np.atleast_2d(np.asarray(self.points_m, dtype=float))
            if p.ndim != 2 or p.shape[1] not in (2, 3) or not np.all(np.isfinite(p)):
                raise ModelError(
                    f"reach.points_m: expected shape (M, 3) or (M, 2) [m], got {p.shape}"
                )
            object.__setattr__(self, "points_m", tuple(tuple(float(v) for v in r) for r in p))
            radii.append(np.linalg.norm(p, axis=1))
        for key in ("radius_min_m", "radius_max_m"):
            v = getattr(self, key)
            if v is not None:
                if not (math.isfinite(v) and v >= 0):
                    raise ModelError(f"reach.{key}: must be >= 0 [m], got {v!r}")
                radii.append(np.array([float(v)]))
        if not radii:
            raise ModelError("reach: give points_m or radius_min_m/radius_max_m")
        if not (math.isfinite(self.margin_m) and self.margin_m >= 0):
            raise ModelError(f"reach.margin_m: must be >= 0 [m], got {self.margin_m!r}")

    def radii(self) -> tuple[float, float]:
        """``(min |p|, max |p|)`` over the points and the annulus [m]."""
        vals = []
        if self.points_m is not None:
            vals.append(np.linalg.norm(np.asarray(self.points_m), axis=1))
        vals += [np.array([v]) for v in (self.radius_min_m, self.radius_max_m) if v is not None]
        r = np.concatenate(vals)
        return float(r.min()), float(r.max())

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        T2, T3 = ev.mechanism.tip_coefficients(ev.params)
        a, b = _abs(T2), _abs(T3)
        pmin, pmax = self.radii()
        mg = self.margin_m
        outer = a + b - mg - pmax
        inner_a, inner_b = pmin - (a - b) - mg, pmin - (b - a) - mg
        inner = -_abs(a - b) - mg + pmin
        return [
            ConstraintEntry("reach.outer", "outer clearance l2 + lf - margin - max|p|", outer,
                            0.0, ">=", "m", le=(-outer,)),
            ConstraintEntry("reach.inner", "inner clearance min|p| - |l2 - lf| - margin", inner,
                            0.0, ">=", "m", le=(-inner_a, -inner_b)),
        ]  # fmt: skip


@dataclass(frozen=True)
class LengthClosure(ConstraintSpec):
    """The mechanism's loop closures: equal lengths (parallelogram coupler ``l4 = l2``)."""

    kind: ClassVar[str] = "closure"

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        out = []
        for a, b in ev.mechanism.closures:
            d = ev.params[a] - ev.params[b]
            out.append(
                ConstraintEntry(f"closure.{a}_{b}", f"{a} - {b}", d, 0.0, "==", "m", eq=(d,))
            )
        return out


@dataclass(frozen=True)
class ForearmComForward(ConstraintSpec):
    """The forearm's centre of mass lies forward of the elbow: ``g_f >= min_offset_m``.

    The source's assumption (docs/source.md §3(a)): the forearm carries the wrist, so its
    own centre of mass cannot sit at or behind the elbow; a counterweight is separate.
    """

    kind: ClassVar[str] = "forearm_com_forward"
    min_offset_m: float = 0.0

    def _param(self, mechanism: Mechanism) -> str:
        return mechanism.forearm_link.offset

    def parameter_bounds(self, mechanism: Mechanism) -> dict[str, tuple[float, float]]:
        return {self._param(mechanism): (float(self.min_offset_m), math.inf)}

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        name = self._param(ev.mechanism)
        g = ev.params[name]
        return [
            ConstraintEntry(self.kind, f"{name} (forearm centre-of-mass offset)", g,
                            float(self.min_offset_m), ">=", "m", le=(self.min_offset_m - g,))
        ]  # fmt: skip


@dataclass(frozen=True)
class CounterweightLimit(ConstraintSpec):
    """Limits of a counterweight on link ``link``: ``mc <= max_mass_kg``, ``rc <= max_distance_m``."""

    kind: ClassVar[str] = "counterweight"
    link: str = ""
    max_mass_kg: float = 0.0
    max_distance_m: float = 0.0

    @property
    def name(self) -> str:
        return f"counterweight_{self.link}"

    def parameter_bounds(self, mechanism: Mechanism) -> dict[str, tuple[float, float]]:
        lk = mechanism.link(self.link)
        return {
            lk.counterweight_mass: (0.0, float(self.max_mass_kg)),
            lk.counterweight_distance: (0.0, float(self.max_distance_m)),
        }

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        lk = ev.mechanism.link(self.link)
        mc, rc = ev.params[lk.counterweight_mass], ev.params[lk.counterweight_distance]
        return [
            ConstraintEntry(f"{self.name}.mass", lk.counterweight_mass, mc, float(self.max_mass_kg),
                            "<=", "kg", le=(mc - self.max_mass_kg,)),
            ConstraintEntry(f"{self.name}.distance", lk.counterweight_distance, rc,
                            float(self.max_distance_m), "<=", "m", le=(rc - self.max_distance_m,)),
        ]  # fmt: skip


@dataclass(frozen=True)
class ParameterBounds(ConstraintSpec):
    """Bounds on named parameters ``{name: (lower, upper)}`` (SI units)."""

    kind: ClassVar[str] = "parameter_bounds"
    bounds: Mapping[str, tuple[float, float]] = field(default_factory=dict)

    def parameter_bounds(self, mechanism: Mechanism) -> dict[str, tuple[float, float]]:
        for n in self.bounds:
            mechanism.parameter_unit(n)  # raises for an unknown name
        return {n: (float(lo), float(hi)) for n, (lo, hi) in self.bounds.items()}

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        out = []
        for n, (lo, hi) in self.bounds.items():
            x = ev.params[n]
            unit = ev.mechanism.parameter_unit(n)
            out.append(
                ConstraintEntry(f"bounds.{n}.lower", n, x, float(lo), ">=", unit, le=(lo - x,))
            )
            out.append(
                ConstraintEntry(f"bounds.{n}.upper", n, x, float(hi), "<=", unit, le=(x - hi,))
            )
        return out


@dataclass(frozen=True)
class Decoupling(ConstraintSpec):
    """Decoupled inertia: ``H12 = 0`` everywhere (``tol = 0``) or ``max |H12|/sqrt(H11 H22) <= tol``.

    The equality is imposed on the coefficients of H12's dependence on the
    configuration (``H12 = c0 + c1 cos(theta3 - theta2)`` in actuator coordinates),
    normalised by ``sqrt(h11 h22)``: for the source's drives ``c1 = k12`` and the
    condition is (2.5.2)'s ``m4 l3 g4 = m5 l2 g5``; a drive whose ``c0`` cannot vanish
    (a serial elbow motor) cannot be decoupled.

    ``view='whole_arm'`` bounds the whole arm's ratio instead (wrist, payload range and
    rotors, :mod:`design.whole_arm`): ``ratio^2 <= tol^2`` at every point, wrist sample
    and payload (one smooth row each), with ``tol > 0`` (a payload range cannot be
    decoupled exactly by fixed masses).
    """

    kind: ClassVar[str] = "decoupling"
    tol: float = 0.0
    view: Literal["source", "whole_arm"] = "source"

    def __post_init__(self) -> None:
        if self.view not in ("source", "whole_arm"):
            raise ModelError(
                f"decoupling.view: expected 'source' or 'whole_arm', got {self.view!r}"
            )
        if self.view == "whole_arm" and not self.tol > 0:
            raise ModelError(
                "decoupling.tol: the whole-arm view needs a tolerance > 0 (the wrist and a "
                f"payload range cannot be decoupled exactly), got {self.tol!r}"
            )

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        label = "|H12|/sqrt(H11 H22)"
        if self.view == "whole_arm":
            value = whole_arm_decoupling_max(ev)
            # one smooth row per point and payload (a max over them would be non-smooth)
            le = tuple(v.ratio_squared() / self.tol**2 - 1.0 for v in ev.whole_arm_views)
            return [ConstraintEntry(self.kind, f"whole arm: {label}", value, float(self.tol), "<=",
                                    "-", le=le)]  # fmt: skip
        value = decoupling_max(ev)
        if self.tol > 0:
            le = (_max(ev.ratio_squared()) / self.tol**2 - 1.0,)
            return [ConstraintEntry(self.kind, label, value, float(self.tol), "<=", "-", le=le)]
        co = ev.coefficients
        P = ev.mechanism.actuator_matrix
        scale = B.sqrt(co.h11 * co.h22)
        c0_11, c0_22 = float(P[0, 0] * P[0, 1]), float(P[1, 0] * P[1, 1])
        c1 = float(P[0, 0] * P[1, 1] + P[1, 0] * P[0, 1])
        eq = [B.mul(c1, co.k12) / scale]
        if c0_11 or c0_22:
            eq.append(B.add(B.mul(c0_11, co.h11), B.mul(c0_22, co.h22)) / scale)
        return [ConstraintEntry(self.kind, label, value, 0.0, "<=", "-", eq=tuple(eq))]


class _Entries2:
    """A 2x2 symmetric matrix of entries, indexable ``[i, j]`` (for frequency_margins)."""

    def __init__(self, H: InertiaEntries):
        self.rows = ((H.h11, H.h12), (H.h12, H.h22))

    def __getitem__(self, ij: tuple[int, int]) -> Any:
        return self.rows[ij[0]][ij[1]]


def _first_frequency_2x2(H: InertiaEntries, k: Sequence[Any]) -> Any:
    """Lowest root of ``det(K - w^2 H) = 0`` as a frequency [Hz], per point (closed form).

    ``a w^4 + b w^2 + c = 0`` with ``a = det H``, ``b = -(k1 H22 + k2 H11)``,
    ``c = k1 k2``; the lower root in the cancellation-free form
    ``w^2 = 2 c / (-b + sqrt(b^2 - 4 a c))``. ``k`` floats or (per point) arrays /
    CasADi columns.
    """
    a = H.h11 * H.h22 - B.mul(H.h12, H.h12)
    b = -(B.mul(k[0], H.h22) + B.mul(k[1], H.h11))
    c = B.mul(k[0], k[1])
    lam = 2.0 * c / (-b + B.sqrt(b * b - 4.0 * a * c))
    return B.sqrt(lam) / (2.0 * math.pi)


#: Which joints are flexible in the natural-frequency bound: every joint, all but the
#: base (joint 1 held rigid), or joints 2-3 alone (the study key
#: ``constraints.natural_frequency_modes``, hsarm/study.py, lists the same).
FrequencyModes = Literal["all", "without_base", "joints_2_3"]
FREQUENCY_MODES: tuple[str, ...] = get_args(FrequencyModes)


@dataclass(frozen=True)
class NaturalFrequencyLimit(ConstraintSpec):
    """First natural frequency of the arm ``>= min_frequency_hz``.

    ``modes='all'`` (the default): **every joint** flexible, the summary's figure
    (``mechanisms.<name>.stiffness.first_natural_frequency_hz``). ``K v = w^2 M v`` with
    M the complete arm's mass matrix in actuator coordinates (drive links, wrist
    bodies, tool and the largest payload; rotors beyond the springs) and
    ``K = diag(1 / c_j)``, each drive at its softest slope K1 in series with the link
    members it carries, at every workspace point and wrist sample; the model,
    :class:`design.arm_frequency.ArmFrequencyModel` (``Evaluation.arm_frequency``,
    ``DesignProblem.arm_frequency``), holds the drives' K1 (``stiffness_nm_per_rad`` is
    left empty) and says why the constraint is the pivots of ``K - w_min^2 M`` and why
    K1 and the largest payload. The value equals
    :func:`hsarm_core.stiffness.first_natural_frequency` of the designed arm
    (``drive_torque='zero'``, the summary's call) to rounding (tested to 1e-9).

    ``modes='without_base'``: the same model with **joint 1 held rigid** (its row and
    column of M and K removed, the eigenproblem of joints 2..n): the base's mode is set
    by the turret and the base drive, which no design variable of the drive links
    moves, so a study whose base drive caps the all-joint figure bounds the rest. The
    value equals ``first_natural_frequency`` of the designed arm with joint 1 rigid
    (tested); the summary keeps the all-joint figure and says whether it meets the
    bound (``stiffness.requirement``, docs/output.md).

    ``modes='joints_2_3'``: the modes of the joints 2-3 drive alone, base and wrist
    locked. ``K v = w^2 H v`` with H the joints 2-3 inertia in actuator coordinates
    (the whole arm's, :mod:`design.whole_arm`, at every point, wrist sample and payload
    sample, when the evaluation has a whole-arm model, else the drive links'
    (2.5.1)-(2.5.3); the reflected rotor inertia left out) and ``K = diag(1 / c2, 1 /
    c3)``, ``c_j = 1 / k_j + c_link,j`` (:func:`hsarm_core.stiffness.link_compliances`
    of :func:`design.link_members.member_springs`: the upper arm's and the forearm's
    ``3 E I / L`` and a parallel drive's coupler paths), ``k = stiffness_nm_per_rad``
    (two values: K1 of joints 2 and 3). It equals ``first_natural_frequency`` of the
    designed arm with joints 1 and 4-6 rigid (tested to 1e-9); it does not see the base
    and wrist modes, which can set the arm's first frequency. The 2 x 2 value in closed
    form. A link **given lumped** (no section) is rigid in both, as in the summary.
    Smooth form of both: the pivots of ``K - w_min^2 M`` (:func:`hsarm_core.stiffness.frequency_margins`,
    Sylvester's law of inertia) ``>= 0`` at every point, each scaled by its drive's k.
    """

    kind: ClassVar[str] = "natural_frequency"
    min_frequency_hz: float = 0.0
    stiffness_nm_per_rad: tuple[float, ...] = ()
    modes: FrequencyModes = "all"

    def __post_init__(self) -> None:
        if not (math.isfinite(self.min_frequency_hz) and self.min_frequency_hz > 0):
            raise ModelError(
                f"natural_frequency.min_frequency_hz: must be > 0, got {self.min_frequency_hz!r}"
            )
        if self.modes not in FREQUENCY_MODES:
            choices = ", ".join(repr(m) for m in FREQUENCY_MODES)
            raise ModelError(
                f"natural_frequency.modes: expected one of {choices}, got {self.modes!r}"
            )
        k = tuple(float(v) for v in self.stiffness_nm_per_rad)
        if self.modes != "joints_2_3" and k:
            raise ModelError(
                f"natural_frequency.stiffness_nm_per_rad: modes {self.modes!r} takes the drives' K1 "
                f"from the all-joint model (ArmFrequencyModel.stiffness), got {k}"
            )
        if self.modes == "joints_2_3" and (
            len(k) != 2 or not all(math.isfinite(v) and v > 0 for v in k)
        ):
            raise ModelError(
                f"natural_frequency.stiffness_nm_per_rad: expected 2 finite values > 0, got {k}"
            )
        object.__setattr__(self, "stiffness_nm_per_rad", k)

    def stiffnesses(self, ev: Evaluation, view: Evaluation) -> list[Any]:
        """``[1 / c2, 1 / c3]`` [N m/rad] at the points of ``view`` (joints 2-3 modes)."""
        from hsarm_core.stiffness import link_compliances

        k = self.stiffness_nm_per_rad
        links = self._links(ev)
        if not links:
            return list(k)
        c = link_compliances(links, [view.theta1, view.theta2, view.theta3])
        return [1.0 / B.add(1.0 / kj, cj) for kj, cj in zip(k, c[1:3], strict=True)]

    @staticmethod
    def _links(ev: Evaluation) -> list[Any]:
        from .link_members import member_springs

        if not ev.members:
            return []
        return member_springs(ev.mechanism, ev.members, ev.design_parameters)[0]

    def entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        if self.modes != "joints_2_3":
            return self._all_entries(ev)
        from hsarm_core.stiffness import frequency_margins

        k = self.stiffness_nm_per_rad
        if ev.whole_arm is not None:  # the rotors sit beyond the springs (servo-held)
            r2, r3 = (float(x) for x in ev.whole_arm.reflected)
            views = [
                (InertiaEntries(v.H.h11 - r2, v.H.h12, v.H.h22 - r3), v) for v in ev.whole_arm_views
            ]
        else:
            views = [(ev.H, ev)]
        Ks = [self.stiffnesses(ev, v) for _, v in views]
        value = _worst([_min(_first_frequency_2x2(H, K)) for (H, _), K in zip(views, Ks)], _min)
        le = []
        for (H, _), K in zip(views, Ks, strict=True):
            D = frequency_margins(_Entries2(H), K, self.min_frequency_hz)
            le += [-d / kj for d, kj in zip(D, k, strict=True)]
        label = "first natural frequency of joints 2-3"
        return [ConstraintEntry(self.kind, label, value, float(self.min_frequency_hz), ">=",
                                "Hz", le=tuple(le))]  # fmt: skip

    @property
    def rigid_joints(self) -> tuple[int, ...]:
        """Actuators (0-based) the all-joint model holds rigid: joint 1 for
        ``'without_base'``, none for ``'all'``."""
        return (0,) if self.modes == "without_base" else ()

    def _all_entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        """The all-joint rows (:mod:`design.arm_frequency`); the value with NumPy only.

        ``'without_base'``: the same rows with joint 1 left out of the factorisation
        and of the eigen-solve (compliance 0: rigid, :func:`hsarm_core.stiffness.first_frequencies`).
        """
        from hsarm_core.stiffness import first_frequencies, frequency_margins

        model = ev.arm_frequency
        if model is None:
            raise ModelError(
                "natural_frequency: modes 'all' needs the all-joint model "
                "(DesignProblem.arm_frequency, design.arm_frequency.arm_frequency_model)"
            )
        model.check_lengths(ev.params)
        p = {**ev.params, **ev.design_parameters}
        members = {ml.link: ml.member(ev.mechanism, p) for ml in ev.members}
        pi = model.frame_parameters(ev.mechanism, ev.params, members)
        c = model.compliances(self._links(ev), ev.symbolic)
        M = model.mass_entries(pi)
        # the design-independent joints (the wrist) first: their pivots are numbers, checked
        # once (Sylvester's law holds in any symmetric order), the rest the Schur complement
        fixed = model.fixed_joints
        rigid = self.rigid_joints
        order = [*fixed, *(j for j in range(model.n_joints) if j not in fixed + rigid)]
        Mp = [[M[i][j] for j in order] for i in order]
        D = frequency_margins(_Rows(Mp), [1.0 / c[j] for j in order], self.min_frequency_hz)
        rows = [-d / model.stiffness[j] for d, j in zip(D, order, strict=True)]
        k = len(fixed)
        fmin = float(self.min_frequency_hz)
        if ev.symbolic:
            value: Any = math.nan  # reported with NumPy (DesignProblem.evaluate)
        else:
            cv = [0.0 if j in rigid else c[j] for j in range(model.n_joints)]
            value = float(np.min(first_frequencies(_columns(cv, model.n_points),
                                                   model.mass_matrices(pi))))  # fmt: skip
        label = (
            "first natural frequency of the arm (joints 2-6, joint 1 the base held rigid)"
            if rigid
            else "first natural frequency of the arm (all joints)"
        )
        out = [ConstraintEntry(self.kind, label, value, fmin, ">=", "Hz",
                               le=tuple(rows[k:]))]  # fmt: skip
        if fixed:
            cf = _columns([c[j] for j in fixed], model.n_points)
            Mf = model.mass0[:, list(fixed)][:, :, list(fixed)]
            vf = float(np.min(first_frequencies(cf, Mf)))
            names = ", ".join(str(j + 1) for j in fixed)
            out.append(ConstraintEntry(
                f"{self.kind}.fixed_joints",
                f"first natural frequency of joints {names} alone (the others locked; no "
                "design variable moves it)", vf, fmin, ">=", "Hz", le=tuple(rows[:k]),
            ))  # fmt: skip
        return out


def _columns(c: Sequence[Any], n: int) -> np.ndarray:
    """Numeric per-actuator values (scalars or (n,) arrays) as an (n, len(c)) array."""
    return np.stack([np.broadcast_to(np.asarray(x, float), (n,)) for x in c], 1)


class _Rows:
    """A matrix given as rows of entries, indexable ``[i, j]`` (for frequency_margins)."""

    def __init__(self, rows: list[list[Any]]):
        self.rows = rows

    def __getitem__(self, ij: tuple[int, int]) -> Any:
        return self.rows[ij[0]][ij[1]]


CONSTRAINT_KINDS: dict[str, type[ConstraintSpec]] = {
    c.kind: c
    for c in (
        Reach,
        LengthClosure,
        ForearmComForward,
        CounterweightLimit,
        ParameterBounds,
        Decoupling,
        NaturalFrequencyLimit,
    )
}
"""Constraint specification classes by ``kind`` (for building them from study data)."""


def constraint_from_dict(data: Mapping[str, Any]) -> ConstraintSpec:
    """A constraint specification from plain data ``{"kind": ..., <fields>}`` (SI keys).

    The inverse of :meth:`ConstraintSpec.to_dict`; unknown kinds or keys are errors.
    """
    import dataclasses

    if not isinstance(data, Mapping) or "kind" not in data:
        raise ModelError(f"constraint: expected a mapping with a 'kind', got {data!r}")
    kind = data["kind"]
    if kind not in CONSTRAINT_KINDS:
        raise ModelError(
            f"constraint.kind: unknown {kind!r} (known: {', '.join(CONSTRAINT_KINDS)})"
        )
    cls = CONSTRAINT_KINDS[kind]
    allowed = {f.name for f in dataclasses.fields(cls)}
    fields = {k: v for k, v in data.items() if k != "kind"}
    unknown = sorted(set(fields) - allowed)
    if unknown:
        raise ModelError(
            f"constraint.{kind}: unknown key {unknown[0]!r} (allowed: {', '.join(sorted(allowed)) or 'none'})"
        )
    if kind == "parameter_bounds" and "bounds" in fields:
        fields["bounds"] = {k: tuple(v) for k, v in dict(fields["bounds"]).items()}
    return cls(**fields)
