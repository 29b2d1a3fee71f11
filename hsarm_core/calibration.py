"""Kinematic calibration and manufacturing tolerances of an arm's geometry.

The source built its arm, then calibrated its link lengths and its home position (the
joint zero offsets) before measuring accuracy (docs/source.md §6). This module does that on
simulated data, as the calibration literature prescribes ([mooring1991]: modelling,
measurement, identification, validation):

1. **Model**: the named parameter vector of :mod:`hsarm_core.kinematic_parameters` (DH
   rows, tool point, measurement frame) with its exact identification Jacobian
   ``J = d p_meas / d theta`` (analytic; checked against finite differences in the tests).
2. **Identifiability** (:func:`identifiability`): the columns of ``J`` over the
   measurement configurations are scaled to unit length (so lengths and angles compare)
   and decomposed, ``J_s = U S V^T``. The numerical rank counts the singular values above
   ``rtol * s_max``. The parameters are taken in the order given and each is kept if it
   adds a direction (the smallest singular value of the kept columns stays above the
   threshold): a maximal identifiable subset, the order saying which of two redundant
   parameters to keep. Each one left out gets its **null direction**, the combination
   of kept parameters that does exactly what it does (a base offset the measurement
   frame absorbs, ``d`` of two parallel joints, ...); it stays at its nominal value. The
   condition number ``s_max / s_min`` of the scaled Jacobian of that subset says how much the
   measurement noise is amplified in the estimate ([mooring1991]; the observability
   indices of [hollerbach1996] are built from the same singular values). That ``d`` of two
   parallel joints cannot be told apart is the classic defect of DH calibration
   [hayati1983].
3. **Identification** (:func:`calibrate`): nonlinear least squares
   ``min sum_j |p_meas_j - p(theta; q_j)|^2`` over the identifiable subset,
   Levenberg-Marquardt (:func:`scipy.optimize.least_squares`, ``method="lm"``) with the
   analytic Jacobian; the standard errors from ``sigma^2 (J^T J)^-1``.
4. **Validation**: AP before and after calibration on a separate set of configurations:
   the mean distance between the measured tool position and the position the model
   predicts, before with the nominal arm (in the measurement frame registered from the
   identification data), after with the identified one. (Each validation configuration
   is measured once, so this is the ISO 9283 AP with one attained pose per pose,
   averaged over the poses.)

Manufacturing tolerances (:class:`ToleranceClass`, :func:`sample_built_arms`,
:func:`tolerance_monte_carlo`): every DH length and the tool point scatter within a
length tolerance, every zero offset (and optionally twist) within an angle tolerance,
normal (the tolerance is ``sigmas`` standard deviations) or uniform (the tolerance is the
half-width). The Monte Carlo evaluates K built arms at once (batched over the parameter
vectors) at the commanded joint angles of the ISO 9283 poses: the position error of an
uncalibrated built arm driven by the nominal model is ``p_built(q) - p_nominal(q)``. An
arm with a five-bar drive also has the lengths of its closed loop toleranced (crank,
coupler and the forearm's lever, :class:`FiveBarLoop`, tolerance ``linkage``): a built
loop that is no longer a parallelogram turns the forearm for a given crank angle by the
closed-form angle of :meth:`FiveBarLoop.joint_error`, added to that joint's commanded angle.

Units: SI inside (m, rad); mm and deg only in :meth:`to_dict` and the ``from_mm_deg``
constructor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from scipy.optimize import least_squares

from .arm import Arm
from .errors import ModelError
from .kinematic_parameters import (
    BASE_NAMES,
    TOOL_NAMES,
    KinematicParameters,
    arm_from_parameters,
    identification_jacobian,
    kinematic_parameters,
    tool_positions,
)

__all__ = [
    "CalibrationResult",
    "FiveBarLoop",
    "Identifiability",
    "ToleranceClass",
    "ToleranceMonteCarlo",
    "ValidationErrors",
    "as_built_arm",
    "calibrate",
    "calibration_names",
    "five_bar_loop",
    "identifiability",
    "measure_positions",
    "random_configurations",
    "sample_built_arms",
    "sample_loop_lengths",
    "tolerance_monte_carlo",
]

Distribution = Literal["normal", "uniform"]
_DISTRIBUTIONS = ("normal", "uniform")


def _field_unit(model: KinematicParameters, name: str) -> tuple[str, float]:
    """Unit suffix and factor for reporting one parameter (mm or deg)."""
    return ("deg", math.degrees(1.0)) if model.is_angle(name) else ("mm", 1e3)


def calibration_names(
    model: KinematicParameters,
    *,
    lengths: bool = True,
    offsets: bool = True,
    twists: bool = False,
    tool: bool = True,
    base: bool = True,
) -> tuple[str, ...]:
    """The parameters to calibrate: what the source calibrated, plus the frames.

    Default: the measurement frame (six base parameters) first, then the tool point,
    then every DH length (``a``, ``d``) and joint zero offset (the link lengths and the
    home position of the source). :func:`identifiability` keeps what the data can see,
    in this order: where a DH parameter only repeats a base one, the base one is kept.

    Parameters
    ----------
    model : KinematicParameters
    lengths, offsets, twists : bool
        Every ``dh[i].a`` and ``dh[i].d``; every ``dh[i].theta_offset``; every
        ``dh[i].alpha``.
    tool, base : bool
        ``tool.x/y/z``; the six ``base.*`` parameters.

    Returns
    -------
    tuple of str
    """
    kinds = [
        k
        for k, on in (("alpha", twists), ("a", lengths), ("d", lengths), ("theta_offset", offsets))
        if on
    ]
    names = list(BASE_NAMES) if base else []
    if tool:
        names += list(TOOL_NAMES)
    names += list(model.names_of(kinds)) if kinds else []
    if not names:
        raise ModelError("calibration_names: nothing selected")
    return tuple(names)


def random_configurations(
    arm: Arm, count: int, seed: int | None = 0, *, margin: float = 0.05
) -> np.ndarray:
    """Seeded configurations uniform inside the joint limits, shape (count, n) [rad].

    Parameters
    ----------
    arm : Arm
    count : int
    seed : int or None
    margin : float
        Fraction of each joint range kept free at both ends (0 <= margin < 0.5).

    Returns
    -------
    ndarray, shape (count, n) [rad]
    """
    if int(count) != count or count < 1:
        raise ModelError(f"count: expected an integer >= 1, got {count!r}")
    if not 0.0 <= margin < 0.5:
        raise ModelError(f"margin: expected 0 <= margin < 0.5, got {margin!r}")
    lo, hi = arm.lower, arm.upper
    span = hi - lo
    rng = np.random.default_rng(seed)
    return rng.uniform(lo + margin * span, hi - margin * span, size=(int(count), arm.n_joints))


def measure_positions(
    model: KinematicParameters, values: Any, q: Any, noise: float = 0.0, seed: int | None = 0
) -> np.ndarray:
    """Simulated external measurements of the tool position, shape (M, 3) [m].

    ``p = p(values; q) + e``, ``e`` normal with standard deviation ``noise`` [m] per axis
    (a laser tracker's or CMM's measurement noise), seeded.

    Parameters
    ----------
    model : KinematicParameters
    values : ndarray, shape (P,)
        The parameters of the arm measured (the truth of a simulation).
    q : ndarray, shape (M, n) [rad]
    noise : float [m]
        Standard deviation per axis, >= 0.
    seed : int or None

    Returns
    -------
    ndarray, shape (M, 3) [m]
    """
    noise = float(noise)
    if not np.isfinite(noise) or noise < 0:
        raise ModelError(f"noise: must be >= 0 [m], got {noise!r}")
    p = tool_positions(model, values, q)
    if noise > 0:
        p = p + np.random.default_rng(seed).normal(0.0, noise, size=p.shape)
    return p


# --- identifiability --------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Identifiability:
    """Which parameters a set of measurement configurations can identify.

    Attributes
    ----------
    names : tuple of str
        The parameters asked about.
    singular_values : ndarray, shape (k,)
        Of the column-scaled identification Jacobian, descending.
    rank : int
        Singular values above ``rtol * s_max``.
    condition_number : float
        ``s_max / s_min`` of all ``k`` columns (``inf`` when rank-deficient).
    identifiable : tuple of str
        A maximal identifiable subset (QR with column pivoting), in ``names`` order.
    unidentifiable : tuple of str
        The rest (kept at their nominal values by :func:`calibrate`).
    null_directions : tuple of dict
        One per unidentifiable parameter ``u``: the change of parameters that leaves every
        measurement unchanged to first order, ``{u: 1, other: weight, ...}`` (SI units
        per SI unit of ``u``; weights below 1e-3 left out). ``{u: 1}`` alone means that
        ``u`` does not move the tool point at all.
    subset_condition_number : float
        ``s_max / s_min`` of the scaled Jacobian of the identifiable subset (finite).
    column_norms : ndarray, shape (k,)
        The scale of each column [m per m or m per rad].
    rtol : float
    """

    names: tuple[str, ...]
    singular_values: np.ndarray
    rank: int
    condition_number: float
    identifiable: tuple[str, ...]
    unidentifiable: tuple[str, ...]
    null_directions: tuple[dict[str, float], ...]
    subset_condition_number: float
    column_norms: np.ndarray
    rtol: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "rank": self.rank,
            "parameters": len(self.names),
            "condition_number": self.subset_condition_number,
            "condition_number_all": self.condition_number,
            "identifiable": list(self.identifiable),
            "unidentifiable": list(self.unidentifiable),
            "null_directions": [dict(d) for d in self.null_directions],
        }


def _scaled_svd(J: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    norms = np.linalg.norm(J, axis=0)
    scale = np.where(norms > 0.0, norms, 1.0)
    Js = J / scale
    s = np.linalg.svd(Js, compute_uv=False)
    return Js, s, norms


def _condition(s: np.ndarray) -> float:
    return float(s[0] / s[-1]) if s.size and s[-1] > 0 else math.inf


def identifiability(
    model: KinematicParameters,
    q: Any,
    names: Any = None,
    *,
    values: Any = None,
    rtol: float = 1e-8,
) -> Identifiability:
    """Rank, condition number and null directions of the identification Jacobian.

    See the module notes. A parameter whose column is zero (it does not move the tool
    point at all) is unidentifiable outright.

    Parameters
    ----------
    model : KinematicParameters
    q : ndarray, shape (M, n) [rad]
        The measurement configurations.
    names : sequence of str, optional
        Default :func:`calibration_names`.
    values : ndarray, shape (P,), optional
        Where to linearise; default the nominal values.
    rtol : float
        Relative threshold on the singular values.

    Returns
    -------
    Identifiability

    Examples
    --------
    >>> import hsarm_core as hc
    >>> model = kinematic_parameters(hc.load_arm("thesis"))
    >>> q = random_configurations(model.arm, 40)
    >>> ident = identifiability(model, q, ["dh[0].d", "base.z", "dh[2].a"])
    >>> ident.rank, ident.unidentifiable, ident.null_directions
    (2, ('base.z',), ({'base.z': 1.0, 'dh[0].d': -1.0},))
    """
    names = calibration_names(model) if names is None else tuple(names)
    v = model.nominal if values is None else model.check_values(values)
    rtol = float(rtol)
    if not 0.0 < rtol < 1.0:
        raise ModelError(f"rtol: expected 0 < rtol < 1, got {rtol!r}")
    J = identification_jacobian(model, v, q, names)
    if J.shape[0] < J.shape[1]:
        raise ModelError(
            f"q: {J.shape[0] // 3} configurations give {J.shape[0]} equations for "
            f"{J.shape[1]} parameters; measure at least {math.ceil(J.shape[1] / 3)}"
        )
    Js, s, norms = _scaled_svd(J)
    alive = norms > rtol * norms.max() if norms.size and norms.max() > 0 else norms > 0
    if not alive.all():  # a column of rounding noise, scaled to unit length, is no direction
        Js = np.where(alive, Js, 0.0)
        s = np.linalg.svd(Js, compute_uv=False)
    s_max = s[0] if s.size else 0.0
    rank = int(np.sum(s > rtol * s_max))
    chosen: list[int] = []
    for k in np.flatnonzero(alive):  # greedy, in the order given: keep what adds a direction
        trial = [*chosen, int(k)]
        if np.linalg.svd(Js[:, trial], compute_uv=False)[-1] > rtol * s_max:
            chosen = trial
    ident = tuple(names[i] for i in chosen)
    unident = tuple(nm for i, nm in enumerate(names) if i not in chosen)
    null = []
    for i, nm in enumerate(names):
        if i in chosen:
            continue
        direction = {nm: 1.0}
        if alive[i] and chosen:  # the identifiable combination that does what nm does
            w, *_ = np.linalg.lstsq(J[:, chosen], J[:, i], rcond=None)
            direction.update(
                {
                    names[j]: float(round(-x, 6))
                    for j, x in zip(chosen, w, strict=True)
                    if abs(x) >= 1e-3
                }
            )
        null.append(direction)
    s_sub = np.linalg.svd(Js[:, chosen], compute_uv=False) if chosen else np.zeros(0)
    return Identifiability(
        names=names,
        singular_values=s,
        rank=rank,
        condition_number=_condition(s) if rank == len(names) else math.inf,
        identifiable=ident,
        unidentifiable=unident,
        null_directions=tuple(null),
        subset_condition_number=_condition(s_sub),
        column_norms=norms,
        rtol=rtol,
    )


# --- identification ---------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class ValidationErrors:
    """Position errors of a model on a validation set [m].

    Attributes
    ----------
    mean : float
        Mean distance between measured and predicted position (the AP of the module notes).
    max, rms : float
    """

    mean: float
    max: float
    rms: float

    @classmethod
    def of(cls, measured: np.ndarray, predicted: np.ndarray) -> ValidationErrors:
        e = np.linalg.norm(measured - predicted, axis=-1)
        return cls(float(e.mean()), float(e.max()), float(np.sqrt(np.mean(e**2))))


@dataclass(frozen=True, slots=True)
class CalibrationResult:
    """The outcome of :func:`calibrate`.

    Attributes
    ----------
    success : bool
        The least-squares solver converged.
    message : str
        The solver's reason.
    values : ndarray, shape (P,)
        The identified parameter vector (unidentifiable ones at their initial values).
    nominal : ndarray, shape (P,)
    estimated : tuple of str
        The parameters estimated (the identifiable subset).
    errors : dict of str to float
        Identified minus nominal value of each estimated parameter [m or rad].
    standard_errors : dict of str to float
        ``sqrt(diag(sigma^2 (J^T J)^-1))`` [m or rad], ``sigma`` from the residuals.
    residual_rms : float [m]
        RMS of the position residuals per axis at the solution.
    evaluations : int
        Residual evaluations of the solver.
    identifiability : Identifiability
    condition_number : float
        Of the scaled Jacobian of the estimated parameters.
    before, after : ValidationErrors or None
        On the validation set, when one was given.
    """

    success: bool
    message: str
    values: np.ndarray
    nominal: np.ndarray
    estimated: tuple[str, ...]
    errors: dict[str, float]
    standard_errors: dict[str, float]
    residual_rms: float
    evaluations: int
    identifiability: Identifiability
    condition_number: float
    before: ValidationErrors | None
    after: ValidationErrors | None
    model: KinematicParameters

    def to_dict(self) -> dict[str, Any]:
        """Plain numbers for JSON: lengths in mm, angles in deg (unit in every key)."""
        ident = {}
        for nm, e in self.errors.items():
            unit, k = _field_unit(self.model, nm)
            ident[f"{nm}_{unit}"] = k * e
        out: dict[str, Any] = {
            "success": self.success,
            "message": self.message,
            "AP_before_mm": None if self.before is None else 1e3 * self.before.mean,
            "AP_after_mm": None if self.after is None else 1e3 * self.after.mean,
            "identified": ident,
            "condition_number": self.condition_number,
            "unidentifiable": list(self.identifiability.unidentifiable),
            "residual_rms_mm": 1e3 * self.residual_rms,
        }
        if self.before is not None and self.after is not None:
            out["max_error_before_mm"] = 1e3 * self.before.max
            out["max_error_after_mm"] = 1e3 * self.after.max
        return out


def _solve(
    model: KinematicParameters,
    q: np.ndarray,
    measured: np.ndarray,
    x0: np.ndarray,
    idx: np.ndarray,
    tol: float,
) -> tuple[np.ndarray, Any]:
    names = [model.names[i] for i in idx]

    def full(x: np.ndarray) -> np.ndarray:
        v = x0.copy()
        v[idx] = x
        return v

    def residual(x: np.ndarray) -> np.ndarray:
        return (tool_positions(model, full(x), q) - measured).ravel()

    def jac(x: np.ndarray) -> np.ndarray:
        return identification_jacobian(model, full(x), q, names)

    res = least_squares(
        residual, x0[idx], jac=jac, method="lm", x_scale="jac", xtol=tol, ftol=tol, gtol=tol
    )
    return full(res.x), res


def _check_measured(measured: Any, M: int, field: str) -> np.ndarray:
    p = np.asarray(measured, dtype=float)
    if p.shape != (M, 3) or not np.all(np.isfinite(p)):
        raise ModelError(f"{field}: expected finite positions of shape ({M}, 3) [m], got {p.shape}")
    return p


def calibrate(
    model: KinematicParameters,
    q: Any,
    measured: Any,
    names: Any = None,
    *,
    initial: Any = None,
    validation: tuple[Any, Any] | None = None,
    rtol: float = 1e-8,
    tol: float = 1e-12,
) -> CalibrationResult:
    """Identify the geometric errors of a built arm from measured tool positions.

    See the module notes for the four steps. The parameters outside the identifiable
    subset of :func:`identifiability` are held at ``initial``.

    Parameters
    ----------
    model : KinematicParameters
        The nominal arm's parameters.
    q : ndarray, shape (M, n) [rad]
        The commanded (read) joint angles of the measurements.
    measured : ndarray, shape (M, 3) [m]
        The measured tool positions, in the measurement frame.
    names : sequence of str, optional
        The parameters to calibrate; default :func:`calibration_names`.
    initial : ndarray, shape (P,), optional
        Start (and the values of the parameters not estimated); default nominal.
    validation : (q_val, measured_val), optional
        A separate set, ``(M', n)`` [rad] and ``(M', 3)`` [m], for AP before and after.
    rtol : float
        Threshold of :func:`identifiability`.
    tol : float
        ``xtol = ftol = gtol`` of the solver.

    Returns
    -------
    CalibrationResult
        ``success`` False (with the solver's message) if the solver did not converge.
    """
    names = calibration_names(model) if names is None else tuple(names)
    qq = np.asarray(q, dtype=float)
    if qq.ndim != 2 or qq.shape[1] != model.n_joints:
        raise ModelError(f"q: expected shape (M, {model.n_joints}) [rad], got {qq.shape}")
    p = _check_measured(measured, qq.shape[0], "measured")
    x0 = model.nominal.copy() if initial is None else model.check_values(initial, "initial").copy()
    if x0.ndim != 1:
        raise ModelError(f"initial: expected shape ({model.size},), got {x0.shape}")
    ident = identifiability(model, qq, names, values=x0, rtol=rtol)
    idx = model.indices(ident.identifiable)
    values, res = _solve(model, qq, p, x0, idx, tol)
    J = identification_jacobian(model, values, qq, ident.identifiable)
    r = res.fun
    dof = max(r.size - idx.size, 1)
    sigma2 = float(r @ r) / dof
    cov = sigma2 * np.linalg.pinv(J.T @ J)
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    _, s, _ = _scaled_svd(J)
    before = after = None
    if validation is not None:
        qv = np.asarray(validation[0], dtype=float)
        if qv.ndim != 2 or qv.shape[1] != model.n_joints:
            raise ModelError(
                f"validation: expected q of shape (M, {model.n_joints}) [rad], got {qv.shape}"
            )
        pv = _check_measured(validation[1], qv.shape[0], "validation")
        base_idx = np.array([i for i in idx if model.names[i] in BASE_NAMES], dtype=int)
        registered = x0
        if base_idx.size:  # the measurement frame, registered with the arm at nominal
            registered, _ = _solve(model, qq, p, x0, base_idx, tol)
        before = ValidationErrors.of(pv, tool_positions(model, registered, qv))
        after = ValidationErrors.of(pv, tool_positions(model, values, qv))
    return CalibrationResult(
        success=bool(res.success),
        message=str(res.message),
        values=values,
        nominal=model.nominal.copy(),
        estimated=ident.identifiable,
        errors={
            nm: float(values[i] - model.nominal[i])
            for nm, i in zip(ident.identifiable, idx, strict=True)
        },
        standard_errors={nm: float(x) for nm, x in zip(ident.identifiable, std, strict=True)},
        residual_rms=float(np.sqrt(np.mean(r**2))),
        evaluations=int(res.nfev),
        identifiability=ident,
        condition_number=_condition(s),
        before=before,
        after=after,
        model=model,
    )


# --- manufacturing tolerances -----------------------------------------------------------


@dataclass(frozen=True, slots=True)
class ToleranceClass:
    """Manufacturing tolerances of an arm's geometry.

    Attributes
    ----------
    length : float [m]
        Tolerance ``+-`` of every DH length (``a``, ``d``) and of the tool point.
    offset : float [rad]
        Tolerance ``+-`` of every joint zero offset (the home position).
    twist : float [rad]
        Tolerance ``+-`` of every twist (0: twists exact).
    distribution : {"normal", "uniform"}
        Normal: the tolerance is ``sigmas`` standard deviations; uniform: the half-width.
    sigmas : float
        Standard deviations per tolerance of the normal distribution (3: the tolerance
        holds 99.7 % of the parts).
    linkage : float [m] or None
        Tolerance ``+-`` of the lengths of a five-bar drive's closed loop (crank, coupler
        and the forearm's lever, :class:`FiveBarLoop`); None: ``length``.
    """

    length: float
    offset: float
    twist: float = 0.0
    distribution: Distribution = "normal"
    sigmas: float = 3.0
    linkage: float | None = None

    def __post_init__(self) -> None:
        if self.linkage is None:
            object.__setattr__(self, "linkage", float(self.length))
        for nm in ("length", "offset", "twist", "linkage"):
            x = float(getattr(self, nm))
            if not np.isfinite(x) or x < 0:
                raise ModelError(f"tolerance.{nm}: must be >= 0, got {getattr(self, nm)!r}")
            object.__setattr__(self, nm, x)
        if self.distribution not in _DISTRIBUTIONS:
            raise ModelError(
                f"tolerance.distribution: expected one of {', '.join(_DISTRIBUTIONS)}, got {self.distribution!r}"
            )
        if not float(self.sigmas) > 0:
            raise ModelError(f"tolerance.sigmas: must be > 0, got {self.sigmas!r}")

    @classmethod
    def from_mm_deg(
        cls,
        length_mm: float,
        offset_deg: float,
        twist_deg: float = 0.0,
        distribution: Distribution = "normal",
        sigmas: float = 3.0,
    ) -> ToleranceClass:
        """A tolerance class from millimetres and degrees (the units of a drawing)."""
        return cls(
            1e-3 * float(length_mm),
            math.radians(offset_deg),
            math.radians(twist_deg),
            distribution,
            sigmas,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "length_mm": 1e3 * self.length,
            "offset_deg": math.degrees(self.offset),
            "twist_deg": math.degrees(self.twist),
            "distribution": self.distribution,
            "sigmas": self.sigmas,
            "linkage_length_mm": 1e3 * float(self.linkage),  # type: ignore[arg-type]
        }


def _tolerance_vector(model: KinematicParameters, tol: ToleranceClass) -> np.ndarray:
    t = np.zeros(model.size)
    for i in range(model.n_joints):
        t[4 * i] = tol.twist
        t[4 * i + 1] = t[4 * i + 2] = tol.length
        t[4 * i + 3] = tol.offset
    t[model.indices(TOOL_NAMES)] = tol.length
    return t


def sample_built_arms(
    model: KinematicParameters, tolerance: ToleranceClass, count: int, seed: int | None = 0
) -> np.ndarray:
    """Parameter vectors of ``count`` built arms, shape (count, P) (seeded).

    Every DH length and tool coordinate, zero offset and (with a twist tolerance) twist
    scatters independently about its nominal value; the base parameters stay 0.
    """
    if int(count) != count or count < 1:
        raise ModelError(f"count: expected an integer >= 1, got {count!r}")
    t = _tolerance_vector(model, tolerance)
    rng = np.random.default_rng(seed)
    if tolerance.distribution == "normal":
        dev = rng.standard_normal((int(count), model.size)) * (t / tolerance.sigmas)
    else:
        dev = rng.uniform(-1.0, 1.0, (int(count), model.size)) * t
    return model.nominal + dev


@dataclass(frozen=True, slots=True)
class FiveBarLoop:
    """The closed loop of a five-bar drive, read from the arm: a planar four-bar.

    The upper arm (ground, length ``g`` = the DH ``a`` of the joint whose link carries the
    lever) from the shoulder O to the elbow E; the crank (length ``a``) pivoted at O and
    driven by its motor; the coupler (length ``b``) from the crank's end A to the lever's
    end B; the forearm's lever (length ``c``) from E. All four axes are parallel to the
    upper arm's z axis. Nominally a parallelogram (``a = c``, ``b = g``): the lever stays
    parallel to the crank, which is what the arm's linear actuator map assumes
    (``theta3 = phi3 - phi2 + const``). Built lengths that break the parallelogram turn
    the lever, and with it the forearm, by :meth:`joint_error` for a given crank angle.

    Attributes
    ----------
    joint : int
        Index of the DH joint the loop's error turns (the lever's link).
    crank, coupler, lever : float [m]
        Nominal ``a``, ``b``, ``c``.
    ground_parameter : str
        Name of ``g`` in :func:`~hsarm_core.kinematic_parameters.kinematic_parameters`.
    """

    joint: int
    crank: float
    coupler: float
    lever: float
    ground_parameter: str
    _frames: tuple[int, int, int] = (0, 0, 0)  # crank parent, coupler frame, lever link
    _point_b: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def geometry(self, arm: Arm, q: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """At nominal joint angles ``q`` (M, n): in the upper arm's plane (its frame's x,
        y), the unit directions of the crank (O to A), of the upper arm (O to E) and of
        the lever (E to B), each shape (M, 2)."""
        from .kinematics import frame_transforms

        T = frame_transforms(arm, np.atleast_2d(np.asarray(q, dtype=float)))
        i2, ic, il = self._frames
        R2, o = T[:, i2, :3, :3], T[:, i2, :3, 3]
        pA = T[:, ic, :3, 3]
        pE = T[:, il, :3, 3]
        pB = pE + np.einsum("mij,j->mi", T[:, il, :3, :3], np.asarray(self._point_b))

        def local(v: np.ndarray) -> np.ndarray:
            w = np.einsum("mji,mj->mi", R2, v)[:, :2]  # R2^T v, in-plane part
            return w / np.linalg.norm(w, axis=1, keepdims=True)

        return local(pA - o), local(pE - o), local(pB - pE)

    def joint_error(
        self,
        directions: tuple[np.ndarray, np.ndarray, np.ndarray],
        crank: Any,
        coupler: Any,
        lever: Any,
        ground: Any,
    ) -> np.ndarray:
        """The lever's (the joint's) angle error for built lengths, closed form [rad].

        ``directions`` from :meth:`geometry` (M poses); the lengths [m], shape (K,) or
        scalars. With ``A = a u_crank``, ``E = g u_arm`` the loop closes where
        ``|E + c u(psi) - A| = b``: for ``D = E - A = |D| u(delta)``,
        ``cos(psi - delta) = (b^2 - |D|^2 - c^2) / (2 c |D|)``, the branch nearest the
        nominal lever direction. Returns ``psi - psi_nominal``, shape (K, M).
        """
        uc, ua, ul = directions
        a, b, c, g = (
            np.atleast_1d(np.asarray(x, dtype=float))[:, None]
            for x in (crank, coupler, lever, ground)
        )
        D = g[..., None] * ua[None] - a[..., None] * uc[None]  # (K, M, 2)
        dn = np.linalg.norm(D, axis=2)
        delta = np.arctan2(D[..., 1], D[..., 0])
        cos = (b**2 - dn**2 - c**2) / (2.0 * c * dn)
        if np.any(np.abs(cos) > 1.0):
            raise ModelError("five-bar loop: the built lengths do not close the loop")
        psi0 = np.arctan2(ul[:, 1], ul[:, 0])[None]
        half = np.arccos(cos)
        err = [np.angle(np.exp(1j * (delta + sgn * half - psi0))) for sgn in (1.0, -1.0)]
        return np.where(np.abs(err[0]) <= np.abs(err[1]), err[0], err[1])


def five_bar_loop(arm: Arm) -> FiveBarLoop | None:
    """The :class:`FiveBarLoop` of an arm whose drive has one loop closure between a
    coupler (a drive frame on a drive frame on a DH link) and a DH link; None otherwise
    (a serial arm; a six-bar's two loops are not toleranced)."""
    d = arm.drive
    if d is None or len(d.loop_closures) != 1:
        return None
    lc = d.loop_closures[0]
    frames = {f.name: f for f in d.frames}
    dh_names = [f"link{i + 1}" for i in range(arm.n_joints)]
    coupler = frames.get(lc.frame_a)
    crank = frames.get(coupler.parent) if coupler is not None else None
    if crank is None or crank.parent not in dh_names or lc.frame_b not in dh_names:
        return None
    j = dh_names.index(lc.frame_b)
    if dh_names.index(crank.parent) != j - 1:
        return None
    return FiveBarLoop(
        joint=j,
        crank=float(np.linalg.norm(coupler.xyz)),
        coupler=float(np.linalg.norm(lc.point_a)),
        lever=float(np.linalg.norm(lc.point_b)),
        ground_parameter=f"dh[{j}].a",
        _frames=(
            arm.frame_index(crank.parent),
            arm.frame_index(coupler.name),
            arm.frame_index(lc.frame_b),
        ),
        _point_b=tuple(float(x) for x in lc.point_b),  # type: ignore[arg-type]
    )


def sample_loop_lengths(
    loop: FiveBarLoop, tolerance: ToleranceClass, count: int, seed: int | None = 0
) -> np.ndarray:
    """Built crank, coupler and lever lengths of ``count`` arms, shape (count, 3) [m]
    (seeded; a stream of its own, so the DH parameters of :func:`sample_built_arms`
    with the same seed are the same with or without the loop)."""
    t = float(tolerance.linkage)  # type: ignore[arg-type]
    rng = np.random.default_rng(None if seed is None else [int(seed), 1])
    if tolerance.distribution == "normal":
        dev = rng.standard_normal((int(count), 3)) * (t / tolerance.sigmas)
    else:
        dev = rng.uniform(-1.0, 1.0, (int(count), 3)) * t
    return np.array([loop.crank, loop.coupler, loop.lever]) + dev


def as_built_arm(arm: Arm, tolerance: ToleranceClass, seed: int | None = 0) -> Arm:
    """One "as-built" :class:`Arm` drawn from a tolerance class (seeded).

    The first arm :func:`sample_built_arms` draws with the same seed, so it is the first
    arm of :func:`tolerance_monte_carlo` with that seed.

    See :func:`hsarm_core.kinematic_parameters.arm_from_parameters` for what happens to
    a parallel drive. The errors of a five-bar's closed loop, which a DH chain cannot
    carry, are not in it: :func:`tolerance_monte_carlo` adds the loop's joint error
    (:meth:`FiveBarLoop.joint_error`) to the commanded angles.
    """
    model = kinematic_parameters(arm)
    return arm_from_parameters(model, sample_built_arms(model, tolerance, 1, seed)[0])


@dataclass(frozen=True, slots=True)
class ToleranceMonteCarlo:
    """Position errors of K built arms at M commanded configurations.

    Attributes
    ----------
    tolerance : ToleranceClass
    seed : int or None
    q : ndarray, shape (M, n) [rad]
        The commanded joint angles (e.g. the ISO 9283 poses of the nominal arm).
    errors : ndarray, shape (K, M, 3) [m]
        ``p_built(q) - p_nominal(q)``.
    ap : ndarray, shape (K, M) [m]
        ``|errors|``: the AP of each built arm at each pose (no random error).
    worst : ndarray, shape (K,) [m]
        Worst-pose AP of each built arm.
    loop : bool
        Whether the lengths of a five-bar drive's closed loop were toleranced too
        (:class:`FiveBarLoop`).
    """

    tolerance: ToleranceClass
    seed: int | None
    q: np.ndarray
    errors: np.ndarray
    ap: np.ndarray
    worst: np.ndarray
    loop: bool = False

    @property
    def count(self) -> int:
        return int(self.errors.shape[0])

    def percentile(self, p: float) -> float:
        """The ``p``-th percentile of the worst-pose AP over the built arms [m]."""
        return float(np.percentile(self.worst, p))

    def to_dict(self) -> dict[str, Any]:
        return {
            "arms": self.count,
            "poses": int(self.q.shape[0]),
            "seed": self.seed,
            "tolerance": self.tolerance.to_dict(),
            "AP_median_mm": 1e3 * self.percentile(50),
            "AP_p95_mm": 1e3 * self.percentile(95),
            "AP_max_mm": 1e3 * float(self.worst.max()),
            "AP_mean_per_pose_mm": (1e3 * self.ap.mean(axis=0)).tolist(),
            "five_bar_loop_toleranced": self.loop,
        }


def tolerance_monte_carlo(
    arm: Arm,
    tolerance: ToleranceClass,
    q: Any,
    count: int = 10_000,
    seed: int | None = 0,
    *,
    block: int = 20_000,
) -> ToleranceMonteCarlo:
    """AP of ``count`` built arms of a tolerance class at the commanded configurations.

    One batched evaluation of :func:`hsarm_core.kinematic_parameters.tool_positions` per
    block of ``block`` arms: K parameter vectors against the M configurations.

    Parameters
    ----------
    arm : Arm
        The nominal arm.
    tolerance : ToleranceClass
    q : ndarray, shape (M, n) [rad]
        Commanded joint angles, e.g. the ISO 9283 poses
        (:func:`hsarm_core.iso9283.cube_configurations`).
    count : int
    seed : int or None
    block : int
        Arms per batched evaluation (bounds the memory).

    Returns
    -------
    ToleranceMonteCarlo

    Examples
    --------
    >>> import hsarm_core as hc
    >>> arm = hc.load_arm("thesis")
    >>> mc = tolerance_monte_carlo(arm, ToleranceClass.from_mm_deg(0.05, 0.01), random_configurations(arm, 5), 200)
    >>> mc.ap.shape, bool(0.0 < mc.percentile(50) < 1e-3)
    ((200, 5), True)
    """
    model = kinematic_parameters(arm)
    qq = np.asarray(q, dtype=float)
    if qq.ndim != 2 or qq.shape[1] != arm.n_joints:
        raise ModelError(f"q: expected shape (M, {arm.n_joints}) [rad], got {qq.shape}")
    if int(block) != block or block < 1:
        raise ModelError(f"block: expected an integer >= 1, got {block!r}")
    values = sample_built_arms(model, tolerance, count, seed)
    nominal = tool_positions(model, model.nominal, qq)
    loop = five_bar_loop(arm)
    dq = None
    if loop is not None:
        lengths = sample_loop_lengths(loop, tolerance, values.shape[0], seed)
        g = values[:, model.index(loop.ground_parameter)]
        dq = loop.joint_error(loop.geometry(arm, qq), *lengths.T, g)  # (K, M)
    errors = np.empty((values.shape[0], qq.shape[0], 3))
    for s in range(0, values.shape[0], int(block)):
        rows = slice(s, min(s + int(block), values.shape[0]))
        if dq is None:
            errors[rows] = tool_positions(model, values[rows], qq) - nominal
        else:
            q_built = np.repeat(qq[None], rows.stop - rows.start, axis=0)
            q_built[..., loop.joint] += dq[rows]  # type: ignore[union-attr]
            errors[rows] = tool_positions(model, values[rows], q_built) - nominal
    ap = np.linalg.norm(errors, axis=2)
    return ToleranceMonteCarlo(tolerance, seed, qq, errors, ap, ap.max(axis=1), loop is not None)
