"""Design problems and results: data only, no solver state (STYLE idiom 4).

A :class:`DesignProblem` declares the mechanism, the decision variables with bounds
and units, the fixed parameters, the workspace sample, the motor constants, the
objectives (a weighted sum of scaled objectives), epsilon bounds on objectives and
the constraint specifications of :mod:`design.objectives`. It is frozen and
picklable, so it can be shipped to worker processes and Dask workers; solvers in
:mod:`design.solvers` read it and return a :class:`DesignResult`.

The scalar objective the solvers minimise is

    F(x) = sum_i  w_i * smooth_i(x) / scale_i

with ``smooth_i`` the smooth, minimised form of objective i
(:class:`design.objectives.ObjectiveSpec`): minimised objectives enter as
themselves (decoupling as its square); maximised ones (isotropy) through a
decreasing function of them (the anisotropy), so minimising F maximises them.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import pickle
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from hsarm_core.errors import ModelError

from .link_members import MemberLink
from .mechanisms import Mechanism, ParameterInfo, get_mechanism
from .objectives import (
    OBJECTIVES,
    ConstraintEntry,
    ConstraintSpec,
    Decoupling,
    Evaluation,
    Workspace,
    objective_spec,
)
from .whole_arm import WholeArmModel

__all__ = [
    "DesignProblem",
    "DesignResult",
    "Objective",
    "StartResult",
    "Variable",
    "entry_violation",
]

Unit = Literal["m", "kg", "kg m^2"]
FEASIBILITY_TOL = 1e-6
"""Largest constraint violation (in the entries' own units, O(1)-scaled) counted as feasible."""


@dataclass(frozen=True, slots=True)
class Variable:
    """A decision variable: a mechanism parameter with bounds (SI units).

    Parameters
    ----------
    name : str
        A mechanism parameter name (``g4``, ``m5``, ``mc3``, ...).
    lower, upper : float
        Bounds in SI units (``lower < upper``).
    initial : float, optional
        Starting value (default: the middle of the bounds).
    unit : {'m', 'kg', 'kg m^2'}
        Must match the parameter's unit (checked against the mechanism).
    """

    name: str
    lower: float
    upper: float
    initial: float | None = None
    unit: Unit = "m"

    def __post_init__(self) -> None:
        f = f"variables.{self.name}"
        lo, hi = float(self.lower), float(self.upper)
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise ModelError(f"{f}: bounds must be finite, got [{self.lower}, {self.upper}]")
        if not lo < hi:
            raise ModelError(f"{f}: lower {lo:g} must be < upper {hi:g} (fix it instead)")
        object.__setattr__(self, "lower", lo)
        object.__setattr__(self, "upper", hi)
        if self.initial is not None:
            x0 = float(self.initial)
            if not lo <= x0 <= hi:
                raise ModelError(f"{f}.initial: {x0:g} outside the bounds [{lo:g}, {hi:g}]")
            object.__setattr__(self, "initial", x0)

    @property
    def start(self) -> float:
        return self.initial if self.initial is not None else 0.5 * (self.lower + self.upper)


@dataclass(frozen=True, slots=True)
class Objective:
    """A term ``weight * smooth(objective) / scale`` of the weighted objective."""

    name: str
    weight: float = 1.0
    scale: float = 1.0

    def __post_init__(self) -> None:
        objective_spec(self.name)
        if not (math.isfinite(self.weight) and self.weight >= 0):
            raise ModelError(f"objectives.{self.name}.weight: must be >= 0, got {self.weight!r}")
        if not (math.isfinite(self.scale) and self.scale > 0):
            raise ModelError(f"objectives.{self.name}.scale: must be > 0, got {self.scale!r}")


def _vector3(x: Any, name: str, *, positive: bool) -> np.ndarray | None:
    if x is None:
        return None
    arr = np.array(x, dtype=float).ravel()
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ModelError(f"{name}: expected 3 finite values (joints 1-3), got {x!r}")
    if np.any(arr <= 0) if positive else np.any(arr < 0):
        raise ModelError(f"{name}: must be {'> 0' if positive else '>= 0'}, got {arr.tolist()}")
    arr.setflags(write=False)
    return arr


def entry_violation(value: float, bound: float, relation: str) -> float:
    """How far ``value relation bound`` is violated (0 if satisfied)."""
    if relation == "<=":
        return max(0.0, value - bound)
    if relation == ">=":
        return max(0.0, bound - value)
    return abs(value - bound)


@dataclass(frozen=True, eq=False)
class DesignProblem:
    """An optimisation-based design problem for one drive mechanism.

    Attributes
    ----------
    mechanism : Mechanism or str
        A mechanism or a built-in name.
    variables : tuple of Variable
    fixed : mapping of str to float
        Every other required parameter (SI units).
    workspace : Workspace
    motor_constants : ndarray, shape (3,) [N m/sqrt(W)]
        (2.3.1) of the motors of joints 1-3, referred to the actuator coordinates.
    objectives : tuple of Objective
        Weighted sum (module docstring); isotropy is maximised, the rest minimised.
    epsilon : mapping of str to float
        Epsilon-constraints on reported objective values: ``value <= e`` for minimised
        objectives, ``value >= e`` for maximised ones.
    constraints : tuple of ConstraintSpec
    gear_ratios : ndarray, shape (3,), optional
    rotor_inertias : ndarray, shape (3,) [kg m^2], optional
        Motor-side inertia (rotor + wave generator) for ``reflected_inertia``.
    payload_kg, wrist_mass_kg : float [kg]
        Carried at the forearm's tip as one point mass ``m_tip`` (shifts the forearm's
        mass, first moment and inertia, and so the decoupling condition).
    gyration_radii : mapping of link id to float [m]
        Links whose inertia is ``I = m rho^2`` (scales with the mass) instead of a
        parameter of its own.
    name : str
    members : tuple of MemberLink
        Links given as members (:mod:`design.link_members`): their ``m``, ``g`` and ``I``
        follow from the section sizes (parameters ``<size>_<link id>`` [m], fixed or
        variables) and the material; a wall thicker than half the section is a
        constraint (``member_<id>.wall``).
    whole_arm : WholeArmModel, optional
        The carried bodies, payload samples and rotors of the whole-arm view
        (:mod:`design.whole_arm`); needed by ``whole_arm_*`` objectives and a
        ``Decoupling(view='whole_arm')`` constraint.
    arm_frequency : design.arm_frequency.ArmFrequencyModel, optional
        The complete arm's mass matrix as a linear map of the drive bodies' inertial
        parameters and the drives' K1: needed by a ``NaturalFrequencyLimit(modes='all')``.
    """

    mechanism: Mechanism
    variables: tuple[Variable, ...]
    fixed: Mapping[str, float]
    workspace: Workspace
    motor_constants: np.ndarray
    objectives: tuple[Objective, ...] = ()
    epsilon: Mapping[str, float] = field(default_factory=dict)
    constraints: tuple[ConstraintSpec, ...] = ()
    gear_ratios: np.ndarray | None = None
    rotor_inertias: np.ndarray | None = None
    payload_kg: float = 0.0
    wrist_mass_kg: float = 0.0
    gyration_radii: Mapping[str, float] = field(default_factory=dict)
    name: str = ""
    whole_arm: WholeArmModel | None = None
    members: tuple[MemberLink, ...] = ()
    arm_frequency: Any = None

    def __post_init__(self) -> None:
        mech = self.mechanism
        if isinstance(mech, str):
            mech = get_mechanism(mech)
            object.__setattr__(self, "mechanism", mech)
        if not isinstance(mech, Mechanism):
            raise ModelError(
                f"mechanism: expected a Mechanism or a name, got {type(mech).__name__}"
            )
        if not isinstance(self.workspace, Workspace):
            raise ModelError(
                f"workspace: expected a Workspace, got {type(self.workspace).__name__}"
            )
        object.__setattr__(self, "variables", tuple(self.variables))
        object.__setattr__(self, "objectives", tuple(self.objectives))
        object.__setattr__(self, "constraints", tuple(self.constraints))
        object.__setattr__(self, "members", tuple(self.members))
        known, names, sizes, derived_by_member = self._check_names(mech)
        fixed = self._checked_fixed(mech, known, names)
        radii = self._checked_radii(mech, fixed, names)
        derived = {mech.link(lid).inertia for lid in radii} | derived_by_member
        missing = [
            n
            for n in [*mech.parameter_names, *sorted(sizes)]
            if n not in fixed and n not in names and n not in derived
        ]
        if missing:
            raise ModelError(
                f"fixed: missing parameter {missing[0]!r} of {mech.name} (neither fixed nor a variable)"
            )
        self._check_vectors_and_masses()
        eps = self._checked_epsilon()
        self._check_constraints(mech, known)
        self._check_objectives(eps)

    def _check_names(self, mech: Mechanism) -> tuple[set[str], list[str], set[str], set[str]]:
        """The known parameter names, the variables' names, the member sizes and the
        parameters members derive; every variable a known parameter in its unit."""
        derived_by_member: set[str] = set()
        for ml in self.members:
            if not isinstance(ml, MemberLink):
                raise ModelError(f"members: expected MemberLink, got {type(ml).__name__}")
            lk = mech.link(ml.link)
            derived_by_member |= {lk.mass, lk.offset, lk.inertia}
        sizes = set(self.size_parameter_names)
        known = set(mech.parameter_names) | set(mech.optional_parameter_names)
        names = [v.name for v in self.variables]
        for n in [*names, *dict(self.fixed)]:
            if n in derived_by_member:
                raise ModelError(
                    f"{'variables' if n in names else 'fixed'}.{n}: follows from the link's member "
                    "(members); give its section sizes instead"
                )
        known |= sizes
        for v in self.variables:
            if v.name not in known or v.name == "m_tip":
                raise ModelError(
                    f"variables.{v.name}: not a parameter of {mech.name} (known: {', '.join(sorted(known - {'m_tip'}))})"
                )
            unit = "m" if v.name in sizes else mech.parameter_unit(v.name)
            if v.unit != unit:
                raise ModelError(f"variables.{v.name}.unit: expected {unit!r}, got {v.unit!r}")
        if len(set(names)) != len(names):
            raise ModelError(f"variables: names must be unique, got {names}")
        return known, names, sizes, derived_by_member

    def _checked_fixed(
        self, mech: Mechanism, known: set[str], names: list[str]
    ) -> dict[str, float]:
        """The fixed parameters as finite floats (stored), each a parameter of the mechanism."""
        fixed = {}
        for k, v in dict(self.fixed).items():
            if k not in known or k == "m_tip":
                raise ModelError(
                    f"fixed.{k}: not a parameter of {mech.name} (use payload_kg/wrist_mass_kg for the tip mass)"
                    if k == "m_tip"
                    else f"fixed.{k}: not a parameter of {mech.name}"
                )
            if k in names:
                raise ModelError(f"fixed.{k}: also declared as a variable")
            try:
                x = float(v)
            except (TypeError, ValueError):
                raise ModelError(f"fixed.{k}: expected a number, got {v!r}") from None
            if not math.isfinite(x):
                raise ModelError(f"fixed.{k}: must be finite, got {v!r}")
            fixed[k] = x
        object.__setattr__(self, "fixed", fixed)
        return fixed

    def _checked_radii(
        self, mech: Mechanism, fixed: Mapping[str, float], names: list[str]
    ) -> dict[str, float]:
        """The gyration radii (stored) of links whose inertia scales with their mass."""
        radii = {}
        for lid, rho in dict(self.gyration_radii).items():
            lk = mech.link(str(lid))
            if lk.inertia in fixed or lk.inertia in names:
                raise ModelError(f"gyration_radii.{lid}: {lk.inertia} is also fixed or a variable")
            if not (math.isfinite(float(rho)) and float(rho) >= 0):
                raise ModelError(f"gyration_radii.{lid}: must be >= 0 [m], got {rho!r}")
            radii[str(lid)] = float(rho)
        object.__setattr__(self, "gyration_radii", radii)
        return radii

    def _check_vectors_and_masses(self) -> None:
        """Motor constants, gear ratios, rotor inertias, payload and wrist mass."""
        k = _vector3(self.motor_constants, "motor_constants", positive=True)
        object.__setattr__(self, "motor_constants", k)
        object.__setattr__(
            self, "gear_ratios", _vector3(self.gear_ratios, "gear_ratios", positive=True)
        )
        object.__setattr__(
            self, "rotor_inertias", _vector3(self.rotor_inertias, "rotor_inertias", positive=False)
        )
        for key in ("payload_kg", "wrist_mass_kg"):
            x = float(getattr(self, key))
            if not (math.isfinite(x) and x >= 0):
                raise ModelError(f"{key}: must be >= 0 [kg], got {x!r}")
            object.__setattr__(self, key, x)

    def _checked_epsilon(self) -> dict[str, float]:
        """The epsilon bounds (stored), each on a known objective and finite."""
        eps = {}
        for n, e in dict(self.epsilon).items():
            objective_spec(n)
            if not math.isfinite(float(e)):
                raise ModelError(f"epsilon.{n}: must be finite, got {e!r}")
            eps[n] = float(e)
        object.__setattr__(self, "epsilon", eps)
        return eps

    def _check_constraints(self, mech: Mechanism, known: set[str]) -> None:
        """Constraint specs, unique by name, naming known parameters only."""
        seen = set()
        for c in self.constraints:
            if not isinstance(c, ConstraintSpec):
                raise ModelError(
                    f"constraints: expected ConstraintSpec objects, got {type(c).__name__}"
                )
            if c.name in seen:
                raise ModelError(f"constraints: duplicate constraint {c.name!r}")
            seen.add(c.name)
            for p in c.parameter_bounds(mech):
                if p not in known:
                    raise ModelError(f"constraints.{c.name}: unknown parameter {p!r}")

    def _check_objectives(self, eps: Mapping[str, float]) -> None:
        """Unique objectives; a whole-arm objective or constraint needs the whole-arm model."""
        on = [o.name for o in self.objectives]
        if len(set(on)) != len(on):
            raise ModelError(f"objectives: names must be unique, got {on}")
        if self.whole_arm is None:
            needs = [n for n in [*on, *eps] if OBJECTIVES[n].view == "whole_arm"]
            needs += [
                "constraints.decoupling (view whole_arm)"
                for c in self.constraints
                if isinstance(c, Decoupling) and c.view == "whole_arm"
            ]
            if needs:
                raise ModelError(f"{needs[0]}: needs a whole-arm model (whole_arm)")
        elif not isinstance(self.whole_arm, WholeArmModel):
            raise ModelError(
                f"whole_arm: expected a WholeArmModel, got {type(self.whole_arm).__name__}"
            )

    # -- parameters -----------------------------------------------------------------------
    @property
    def variable_names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.variables)

    @property
    def size_parameter_names(self) -> tuple[str, ...]:
        """The section-size parameters of the member links [m] (not the mechanism's)."""
        return tuple(n for ml in self.members for n in ml.size_parameters.values())

    def mechanism_parameters(self, params: Mapping[str, Any]) -> dict[str, Any]:
        """``params`` without the member sizes: what the mechanism and the hand-off take."""
        sizes = set(self.size_parameter_names)
        return {k: v for k, v in params.items() if k not in sizes}

    @property
    def tip_mass(self) -> float:
        """``m_tip = payload_kg + wrist_mass_kg`` [kg], carried at the forearm's tip."""
        return self.payload_kg + self.wrist_mass_kg

    def parameters(self, x: Mapping[str, Any] | Sequence[Any] | np.ndarray) -> dict[str, Any]:
        """Every mechanism parameter from variable values (a mapping or a vector in order).

        Works with floats and CasADi symbols alike; derived inertias ``I = m rho^2``
        and the tip mass are filled in.
        """
        if isinstance(x, Mapping):
            unknown = sorted(set(x) - set(self.variable_names) - set(self.fixed))
            if unknown:
                raise ModelError(f"parameters: {unknown[0]!r} is neither a variable nor fixed")
            missing = [n for n in self.variable_names if n not in x]
            if missing:
                raise ModelError(f"parameters: missing value of variable {missing[0]!r}")
            values = {n: x[n] for n in self.variable_names}
        else:
            if len(x) != len(self.variables):
                raise ModelError(f"parameters: expected {len(self.variables)} values, got {len(x)}")
            values = {v.name: x[i] for i, v in enumerate(self.variables)}
        p: dict[str, Any] = dict(self.fixed)
        p.update(values)
        for lid, rho in self.gyration_radii.items():
            lk = self.mechanism.link(lid)
            p[lk.inertia] = p[lk.mass] * (rho * rho)
        for ml in self.members:
            p.update(ml.link_parameters(self.mechanism, p))
        p["m_tip"] = self.tip_mass
        return p

    def effective_bounds(self) -> tuple[np.ndarray, np.ndarray, dict[str, str]]:
        """Variable bounds tightened by single-parameter constraints.

        Returns ``(lower, upper, origin)`` with ``origin[name]`` naming the constraint
        that set a bound (``"forearm_com_forward"``) or ``"bounds"``.
        """
        lo = np.array([v.lower for v in self.variables])
        hi = np.array([v.upper for v in self.variables])
        origin = {}
        idx = {n: i for i, n in enumerate(self.variable_names)}
        for c in self.constraints:
            for p, (a, b) in c.parameter_bounds(self.mechanism).items():
                if p not in idx:
                    continue
                i = idx[p]
                if a > lo[i]:
                    lo[i], origin[f"{p}.lower"] = a, c.name
                if b < hi[i]:
                    hi[i], origin[f"{p}.upper"] = b, c.name
        return lo, hi, origin

    def bound_conflicts(self) -> list[str]:
        """Reasons why the bounds alone admit no point (empty if they do)."""
        out = []
        lo, hi, origin = self.effective_bounds()
        for i, v in enumerate(self.variables):
            if lo[i] > hi[i]:
                unit = v.unit
                out.append(
                    f"{origin.get(v.name + '.lower', 'bounds')} infeasible: requires {v.name} >= "
                    f"{lo[i]:.4g} {unit} but {origin.get(v.name + '.upper', 'its upper bound')} "
                    f"caps it at {hi[i]:.4g} {unit}"
                )
        for c in self.constraints:
            for p, (a, b) in c.parameter_bounds(self.mechanism).items():
                if p in self.fixed and not a - 1e-12 <= self.fixed[p] <= b + 1e-12:
                    out.append(
                        f"{c.name} infeasible: fixed {p} = {self.fixed[p]:.4g} "
                        f"{self.mechanism.parameter_unit(p)} is outside [{a:.4g}, {b:.4g}]"
                    )
        return out

    # -- evaluation ------------------------------------------------------------------------
    def evaluation(self, params: Mapping[str, Any]) -> Evaluation:
        """The :class:`Evaluation` of full parameters (NumPy floats or CasADi symbols).

        ``ev.design_parameters`` keeps the full parameters (member sizes included).
        """
        ev = Evaluation(
            self.mechanism,
            self.mechanism_parameters(params),
            self.workspace,
            motor_constants=self.motor_constants,
            gear_ratios=self.gear_ratios,
            rotor_inertias=self.rotor_inertias,
            whole_arm=self.whole_arm,
            members=self.members,
            arm_frequency=self.arm_frequency,
        )
        ev.design_parameters = dict(params)
        return ev

    def objective_terms(self, ev: Evaluation) -> Any:
        """The weighted objective ``F = sum w smooth / scale`` (module docstring)."""
        total: Any = 0.0
        for o in self.objectives:
            if o.weight == 0.0:
                continue
            total = total + (o.weight / o.scale) * objective_spec(o.name).smooth(ev)
        return total

    def epsilon_entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        """The epsilon-constraints as entries (smooth form where an exact map exists)."""
        out = []
        for n, e in self.epsilon.items():
            spec = objective_spec(n)
            value = spec.value(ev)
            rel = "<=" if spec.sense == "min" else ">="
            if spec.bound is not None:
                sb = spec.bound(e)
                scale = max(abs(sb), 1e-12)
                le = ((spec.smooth(ev) - sb) / scale,)
            else:
                scale = max(abs(e), 1e-12)
                le = (((value - e) if rel == "<=" else (e - value)) / scale,)
            out.append(ConstraintEntry(f"epsilon.{n}", n, value, e, rel, spec.unit, le=le))
        return out

    def member_entries(self, params: Mapping[str, Any]) -> list[ConstraintEntry]:
        """``member_<id>.wall``: a tube's wall at most half its section (scaled by 1 mm)."""
        out = []
        for ml in self.members:
            for label, margin in ml.wall_margins(params):
                le = (margin / 1e-3,)
                out.append(ConstraintEntry(f"member_{ml.link}.wall", label, margin, 0.0, "<=", "m", le=le))  # fmt: skip
        return out

    def constraint_entries(self, ev: Evaluation) -> list[ConstraintEntry]:
        """Every constraint entry: the specifications', then the epsilon-constraints.
        With member links, their walls' entries (:meth:`member_entries`) come last.
        """
        out = [e for c in self.constraints for e in c.entries(ev)]
        out += self.epsilon_entries(ev)
        if self.members:
            out += self.member_entries(ev.design_parameters)
        return out

    def evaluate(self, params: Mapping[str, float] | Sequence[float]) -> dict[str, Any]:
        """Every objective and constraint value with NumPy (used to record cases).

        Parameters
        ----------
        params : mapping or sequence
            Variable values (a mapping may also repeat fixed values, which are ignored).

        Returns
        -------
        dict
            ``parameters`` (every parameter, SI), ``objectives`` (every objective of
            :data:`design.objectives.OBJECTIVES`, reported form), ``objective`` (the
            weighted F), ``constraints`` (name -> ``{value, bound, relation,
            violation}``, including ``bounds.<var>``), ``max_violation`` and ``feasible``.
        """
        if isinstance(params, Mapping):
            params = {k: v for k, v in params.items() if k in self.variable_names}
        p = {k: float(v) for k, v in self.parameters(params).items()}
        ev = self.evaluation(p)
        objectives = {
            n: float(spec.value(ev))
            for n, spec in OBJECTIVES.items()
            if spec.view == "source" or self.whole_arm is not None
        }
        constraints = {}
        for e in self.constraint_entries(ev):
            value = float(e.value)
            constraints[e.name] = {
                "value": value,
                "bound": float(e.bound),
                "relation": e.relation,
                "violation": entry_violation(value, float(e.bound), e.relation),
            }
        lo, hi, _ = self.effective_bounds()
        for i, v in enumerate(self.variables):
            x = p[v.name]
            viol = max(0.0, lo[i] - x, x - hi[i])
            constraints[f"bounds.{v.name}"] = {
                "value": x, "bound": [float(lo[i]), float(hi[i])],
                "relation": "in", "violation": float(viol),
            }  # fmt: skip
        max_violation = max((c["violation"] for c in constraints.values()), default=0.0)
        return {
            "parameters": p,
            "objectives": objectives,
            "objective": float(self.objective_terms(ev)),
            "constraints": constraints,
            "max_violation": float(max_violation),
            "feasible": bool(max_violation <= FEASIBILITY_TOL),
        }

    # -- identity ------------------------------------------------------------------------
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, DesignProblem):
            return NotImplemented
        return self.fingerprint() == other.fingerprint()

    def __hash__(self) -> int:
        return hash(self.fingerprint())

    def fingerprint(self) -> str:
        """A content hash (SHA-256 of the pickle), stable across processes."""
        return hashlib.sha256(pickle.dumps(self, protocol=4)).hexdigest()

    def replace(self, **changes: Any) -> DesignProblem:
        """A copy with fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def metadata(self) -> dict[str, dict[str, dict[str, str]]]:
        """What the problem's numbers are, for the results they travel with.

        Returns
        -------
        dict
            ``{"parameters": {name: {"quantity", "unit"}}, "objectives": {name: {"sense",
            "unit", "label", "equation"}}}`` for every parameter of the mechanism (from its
            link specs) and every objective (:data:`design.objectives.OBJECTIVES`).
        """
        sizes = {n: ParameterInfo(n, "length").to_dict() for n in self.size_parameter_names}
        return {
            "parameters": {
                **{n: info.to_dict() for n, info in self.mechanism.parameter_infos.items()},
                **sizes,
            },
            "objectives": {n: spec.metadata() for n, spec in OBJECTIVES.items()},
        }


# --- results --------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class StartResult:
    """One start of a multi-start solve (what a worker returns).

    Attributes
    ----------
    index : int
    x0, x : tuple of float
        Start and end point, variables in problem order (SI units).
    status : str
        IPOPT's return status.
    converged : bool
        IPOPT's own success flag.
    objective : float
        F at ``x``.
    max_violation : float
    iterations : int
    wall_time_s : float
    """

    index: int
    x0: tuple[float, ...]
    x: tuple[float, ...]
    status: str
    converged: bool
    objective: float
    max_violation: float
    iterations: int
    wall_time_s: float

    @property
    def feasible(self) -> bool:
        return self.max_violation <= FEASIBILITY_TOL

    def to_dict(self) -> dict[str, Any]:
        return {
            f.name: (list(v) if isinstance(v := getattr(self, f.name), tuple) else v)
            for f in dataclasses.fields(self)
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> StartResult:
        kw = dict(d)
        kw["x0"], kw["x"] = tuple(kw["x0"]), tuple(kw["x"])
        return cls(**kw)


@dataclass(frozen=True)
class DesignResult:
    """The outcome of optimising one mechanism. Never a silent failure: read ``success``.

    Attributes
    ----------
    mechanism : str
    success : bool
        Converged to a point that satisfies every constraint.
    status : str
        The solver's return status (IPOPT's, or cvxpy's for Clarabel).
    reason : str
        A sentence: why it failed, naming the violated constraint ('' on success).
    iterations : int
    parameters : dict
        Every mechanism parameter at the returned point (SI).
    objectives : dict
        Every objective's reported value there.
    constraints : dict
        name -> ``{value, bound, relation, violation}``.
    solver : {'ipopt', 'clarabel'}
    wall_time_s : float
    starts : tuple of StartResult
    message : str
        Notes (seeds used, SOCP assumptions, ...).
    objective : float
        The weighted objective F (for the SOCP: the SOCP's own objective).
    parts_count : int
    stats : dict
        Extra solver statistics (duality gap, ...).
    """

    mechanism: str
    success: bool
    status: str
    reason: str
    iterations: int
    parameters: dict[str, float]
    objectives: dict[str, float]
    constraints: dict[str, dict[str, Any]]
    solver: str
    wall_time_s: float
    starts: tuple[StartResult, ...] = ()
    message: str = ""
    objective: float = math.nan
    parts_count: int = 0
    stats: dict[str, Any] = field(default_factory=dict)

    @property
    def max_violation(self) -> float:
        return max((c["violation"] for c in self.constraints.values()), default=0.0)

    def violated(self, tol: float = FEASIBILITY_TOL) -> list[str]:
        """Names of the constraints violated by more than ``tol``."""
        return [n for n, c in self.constraints.items() if c["violation"] > tol]

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-serialisable data (floats, strings, lists, dicts)."""
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            out[f.name] = [s.to_dict() for s in v] if f.name == "starts" else _plain(v)
        return out

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> DesignResult:
        """Inverse of :meth:`to_dict`."""
        kw = dict(d)
        kw["starts"] = tuple(StartResult.from_dict(s) for s in kw.get("starts", ()))
        for key in ("parameters", "objectives", "constraints", "objective", "wall_time_s"):
            if key in kw:
                kw[key] = _unplain(kw[key])
        unknown = set(kw) - {f.name for f in dataclasses.fields(cls)}
        if unknown:
            raise ModelError(f"DesignResult: unknown key {sorted(unknown)[0]!r}")
        return cls(**kw)


def _plain(v: Any) -> Any:
    if isinstance(v, Mapping):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating, np.integer, np.bool_)):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None  # JSON has no NaN/inf; from_dict reads None back as NaN
    return v


def _unplain(v: Any) -> Any:
    if isinstance(v, Mapping):
        return {k: _unplain(x) for k, x in v.items()}
    return math.nan if v is None else v
