"""A time-optimal motion made jerk-limited: through moving-average (FIR) filters.

The time-optimal ``s(t)`` of :func:`~hsarm_core.motion.time_optimal` is bang-bang: its
``s_ddot`` jumps between the limits, so the motor torque the plan asks for steps. A
drive train that is not rigid (the harmonic drive's torsional spring between the rotor
and the link) answers a torque step by ringing at its natural frequency, and the spring
torque then overshoots the plan's, by up to the step itself. The path's own geometry
steps the joint accelerations too, at speed, where its curvature steps (a corner's arc
meeting a line).

The remedy here is the FIR filter of Biagiotti & Melchiorri [biagiotti2012]_, a moving
average over a window ``T``:

    x~(t) = (1/T) integral_{t - T}^{t} x(tau) dtau,

at rest before the start and after the end, of either

* **each joint's motion** ``q(t)`` (``space='joint'``, the default; as a servo drive's
  position-command filter): every joint acceleration is an average of the plan's over
  the window, the path's geometric steps included; the tool leaves its path by a
  little where it turns (:meth:`SmoothedTrajectory.path_deviation`); several windows
  cascade (``cascade``), each adding its own zero; computed exactly
  (:func:`moving_average`, polynomial arithmetic); or
* **the time law** ``s(t)`` (``space='path'``): ``q(t) = p(s~(t))``, the tool keeps to
  its path and only the timing changes; the geometric steps stay.

Either way

* **one order smoother**: ``x~_dot = (x(t) - x(t - T)) / T``,
  ``x~_ddot = (x_dot(t) - x_dot(t - T)) / T`` (continuous) and the jerk is bounded by
  ``2 max|x_ddot| / T``;
* **the move lasts ``T`` longer**, rest to rest;
* **the filter's gain** ``|sin(pi f T) / (pi f T)|`` is zero at ``f = 1/T, 2/T, ...``: with
  ``T`` the period of a drive's natural mode, the command holds nothing at that
  frequency and the mode is not excited by the motion's switches (the FIR filter's
  input-shaping property, [biagiotti2012]_; the idea of input shaping, [singer1990]_).

The averaged motion is not time-optimal, and averaging a limit-riding profile can
overstep a limit that depends on the state nonlinearly (the speed-dependent terms, the
back EMF). :func:`smooth_time_law` therefore checks the smoothed motion against every
limit at ``CHECK_DENSITY`` points per piece and, where it oversteps, runs the plan the
least factor ``k`` slower before filtering (bisection): the window stays ``T`` in real
time, so its zero stays on the drive's frequency.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..arm import Arm
from ..dynamics import joint_to_actuator
from ..errors import ModelError
from ..hardware import JointHardware
from ..trajectory import Trajectory, TrajectoryPoint, TrajectorySample
from ..validators import check_positive
from .constraints import State
from .path import PathFunction, PathSamples, sample_path
from .result import TimeOptimalTrajectory, merged_times, path_knots, piecewise_trajectory
from .time_optimal import BOUND_TOLERANCE, CHECK_DENSITY, _constraints, _link_dynamics

__all__ = [
    "SLOWDOWN_RTOL",
    "SMOOTHED_DEGREE",
    "SMOOTHING_SPACES",
    "SmoothedTrajectory",
    "averaged_law",
    "drive_mode_frequencies",
    "drive_mode_window",
    "drive_mode_windows",
    "law_integral",
    "link_side_inertia",
    "moving_average",
    "plan_law",
    "smooth_time_law",
    "smoothing_windows",
    "two_mass_frequencies",
]

#: What :class:`SmoothedTrajectory` may average: the time law or the joints' motion.
SMOOTHING_SPACES: tuple[str, ...] = ("path", "joint")
#: Degree of :meth:`SmoothedTrajectory.to_trajectory`'s pieces: a cubic path composed
#: with the cubic ``s~(t)``.
SMOOTHED_DEGREE = 9
#: Relative tolerance of the least slow-down factor's bisection.
SLOWDOWN_RTOL = 1e-3
#: Largest slow-down tried before the smoothed motion is declared impossible.
MAX_SLOWDOWN = 16.0
#: Bisection steps of the knot-passing times.
_KNOT_BISECTIONS = 60


@dataclass(frozen=True, slots=True, eq=False)
class SmoothedTrajectory:
    """A time-optimal trajectory run ``slowdown`` times slower, then its joint motion
    (or its time law) averaged over ``window`` seconds (see the module notes).

    Attributes
    ----------
    base : TimeOptimalTrajectory
        The time-optimal plan.
    window : float [s]
        The moving average's length ``T`` (0: no filter).
    slowdown : float
        ``k >= 1``: the plan's time law ``s(t / k)`` is the one filtered.
    max_ratio : float
        Largest ``|value| / limit`` of the smoothed motion over its check points (NaN if
        it was not checked).
    space : {'joint', 'path'}
        What is averaged. ``'path'``: the time law ``s(t)``, the motion ``p(s~(t))``
        on the path (see the module notes). ``'joint'`` (the default): each joint's
        motion ``q(t)`` (as a servo drive's position-command filter does): every joint
        acceleration is
        then an average of the plan's over the window, including the steps the path's
        own geometry makes at speed (a curvature step where a line meets an arc), which
        the time law cannot smooth; the tool leaves the path by a little where it turns
        (:meth:`path_deviation`).
    cascade : tuple of float [s]
        With ``space='joint'``, further moving averages after the first (each puts its
        own zero in the motion's spectrum, at ``1 / T_k``; the move lasts their sum
        longer too).
    """

    base: TimeOptimalTrajectory
    window: float
    slowdown: float = 1.0
    max_ratio: float = math.nan
    space: str = "joint"
    cascade: tuple[float, ...] = ()
    _integral: np.ndarray = field(init=False, repr=False)
    _filtered: Trajectory | None = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.base, TimeOptimalTrajectory):
            raise ModelError(
                f"base: expected a TimeOptimalTrajectory, got {type(self.base).__name__}"
            )
        check_positive(self.window, "window", allow_zero=True)
        if not (math.isfinite(self.slowdown) and self.slowdown >= 1.0):
            raise ModelError(f"slowdown: expected a finite factor >= 1, got {self.slowdown!r}")
        if self.space not in SMOOTHING_SPACES:
            choices = ", ".join(repr(x) for x in SMOOTHING_SPACES)
            raise ModelError(f"space: expected one of {choices}, got {self.space!r}")
        cascade = tuple(check_positive(float(w), "cascade") for w in self.cascade)
        if cascade and self.space != "joint":
            raise ModelError("cascade: further averages need space='joint'")
        object.__setattr__(self, "cascade", cascade)
        b, k = self.base, self.slowdown
        integral = law_integral(b.grid, b.sd / k, b.sdd / k**2, k * b.times)
        object.__setattr__(self, "_integral", integral)
        filtered = None
        if self.space == "joint":
            filtered = b.to_trajectory()
            if k != 1.0:
                filtered = filtered.retimed(k * filtered.duration)
            for w in (self.window, *cascade):
                filtered = moving_average(filtered, w)
        object.__setattr__(self, "_filtered", filtered)

    @property
    def arm(self) -> Arm:
        return self.base.arm

    @property
    def path(self) -> PathFunction:
        return self.base.path

    @property
    def coordinates(self) -> str:
        return self.base.coordinates

    @property
    def n_joints(self) -> int:
        return self.base.n_joints

    @property
    def duration(self) -> float:
        """``k D + T`` [s]: the plan's duration run ``k`` times slower, plus the window
        (and the cascade's)."""
        return float(self.slowdown * self.base.duration + self.window + sum(self.cascade))

    def _law(self, t: np.ndarray) -> tuple[np.ndarray, ...]:
        """The slowed plan's ``S = integral s``, ``s``, ``s_dot``, ``s_ddot`` at ``t``."""
        b, k = self.base, self.slowdown
        return plan_law(b.grid, b.sd / k, b.sdd / k**2, k * b.times, self._integral, t)

    def parameter(self, t: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``s~, s~_dot, s~_ddot`` at the times ``t`` (clamped to [0, duration]), shape (m,):
        the averaged time law (with ``space='joint'``, where along the path the motion
        is, the joints' own motion being near, not on, ``p(s~)``)."""
        tt = np.clip(np.asarray(t, dtype=float).reshape(-1), 0.0, self.duration)
        return averaged_law(self._law, tt, self.window)

    def jerk(self, t: Any) -> np.ndarray:
        """``s~'''`` at the times ``t`` [1/s^3], shape (m,): ``(s_ddot(t) - s_ddot(t - T))
        / T``, a step function (the plan's ``s_ddot`` is constant on each segment)."""
        tt = np.clip(np.asarray(t, dtype=float).reshape(-1), 0.0, self.duration)
        if self.window == 0.0:
            raise ModelError("jerk: unbounded without a window (the plan's s_ddot steps)")
        if self.space != "path":
            raise ModelError("jerk: of the time law, averaged only with space='path'")
        return (self._law(tt)[3] - self._law(tt - self.window)[3]) / self.window

    def evaluate(self, t: Any) -> TrajectoryPoint:
        """Joint positions, velocities and accelerations at the times ``t`` (as
        :meth:`TimeOptimalTrajectory.evaluate`)."""
        t_arr = np.asarray(t, dtype=float)
        if t_arr.ndim > 1:
            raise ModelError(f"t: expected a scalar or shape (m,), got shape {t_arr.shape}")
        if not np.all(np.isfinite(t_arr)):
            raise ModelError(f"t: must be finite, got {t!r}")
        if self.space == "joint":
            q, qd, qdd = self._joint_motion(np.clip(t_arr.reshape(-1), 0.0, self.duration))
        else:
            s, sd, sdd = self.parameter(t_arr)
            p = sample_path(self.arm, self.path, s, self.coordinates)
            q = p.q
            qd = p.dq * sd[:, None]
            qdd = p.dq * sdd[:, None] + p.ddq * (sd**2)[:, None]
        if t_arr.ndim == 0:
            return TrajectoryPoint(q[0], qd[0], qdd[0])
        return TrajectoryPoint(q, qd, qdd)

    def _joint_motion(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The plan's joint motion through the moving averages (:func:`moving_average`)."""
        assert self._filtered is not None
        return tuple(np.asarray(a) for a in self._filtered.evaluate(t))  # type: ignore[return-value]

    def path_deviation(self, samples: int = 2001) -> float:
        """Largest distance [m] of the averaged motion's tool point (at ``samples`` times)
        from the plan's tool path (a polyline through ``10 samples`` points of it, the
        nearest point on its segments); 0 for ``space='path'``."""
        if self.space == "path":
            return 0.0
        from scipy.spatial import cKDTree

        from ..kinematics import forward_kinematics

        s = np.linspace(0.0, 1.0, 10 * samples)
        path_q = sample_path(self.arm, self.path, s, self.coordinates).q
        ref = forward_kinematics(self.arm, path_q)[:, :3, 3]
        t = np.linspace(0.0, self.duration, samples)
        got = forward_kinematics(self.arm, self.evaluate(t).q)[:, :3, 3]
        i = cKDTree(ref).query(got)[1]
        best = np.full(got.shape[0], np.inf)
        for lo in (np.maximum(i - 1, 0), np.minimum(i, ref.shape[0] - 2)):
            a, b = ref[lo], ref[lo + 1]
            ab = b - a
            w = np.clip(np.einsum("ij,ij->i", got - a, ab) / np.einsum("ij,ij->i", ab, ab), 0, 1)
            best = np.minimum(best, np.linalg.norm(got - a - w[:, None] * ab, axis=1))
        return float(best.max())

    def sample(self, dt: float) -> TrajectorySample:
        """Sample on the grid ``t_k = k dt`` (as :meth:`hsarm_core.Trajectory.sample`)."""
        dt = check_positive(dt, "dt")
        steps = int(np.ceil(self.duration / dt - 1e-9)) if self.duration > 0 else 0
        t = dt * np.arange(steps + 1, dtype=float)
        p = self.evaluate(t)
        return TrajectorySample(t, p.q, p.qd, p.qdd)

    def _passing(self, values: np.ndarray) -> np.ndarray:
        """The times ``s~`` passes ``values`` in (0, 1) (bisection: ``s~`` is increasing)."""
        lo = np.zeros(values.size)
        hi = np.full(values.size, self.duration)
        for _ in range(_KNOT_BISECTIONS):
            mid = 0.5 * (lo + hi)
            below = self.parameter(mid)[0] < values
            lo = np.where(below, mid, lo)
            hi = np.where(below, hi, mid)
        return 0.5 * (lo + hi)

    def knot_times(self) -> np.ndarray:
        """Where the motion changes polynomial piece [s]: for ``space='path'`` the slowed
        plan's grid times, the same ``T`` later, and the times the path's knots are
        passed; for ``'joint'`` the breaks of the plan's piecewise polynomial and the
        same ``T`` later."""
        if self.space == "joint":
            assert self._filtered is not None
            return np.asarray(self._filtered.breaks).copy()
        grid_t = self.slowdown * self.base.times
        t = np.concatenate([grid_t, grid_t + self.window, self._passing(path_knots(self.path))])
        return merged_times(t, self.duration)

    def to_trajectory(self, profile: str = "time_optimal_smoothed") -> Trajectory:
        """The same motion as a :class:`hsarm_core.Trajectory`: between
        :meth:`knot_times` a cubic path composed with the cubic ``s~(t)`` is a
        polynomial of degree :data:`SMOOTHED_DEGREE`, interpolated at Chebyshev-Lobatto
        times (exact up to rounding)."""
        if self.space == "joint":
            assert self._filtered is not None
            f = self._filtered
            return Trajectory(f.breaks, f.coefficients, profile)
        return piecewise_trajectory(
            lambda t: self.evaluate(t).q, self.knot_times(), SMOOTHED_DEGREE, profile
        )

    def check_times(self) -> np.ndarray:
        """``CHECK_DENSITY`` points on each piece between :meth:`knot_times`, ends
        included [s]."""
        t = self.knot_times()
        frac = np.arange(CHECK_DENSITY) / CHECK_DENSITY
        inner = (t[:-1, None] + np.diff(t)[:, None] * frac[None, :]).reshape(-1)
        return np.append(inner, t[-1])


def moving_average(traj: Trajectory, window: float) -> Trajectory:
    """``traj`` (a piecewise polynomial, at rest before and after) averaged over the last
    ``window`` seconds: ``q~(t) = (Q(t) - Q(t - T)) / T`` with ``Q`` its antiderivative.

    Exact (polynomial arithmetic, no sampling): on each piece between the breaks and the
    same breaks ``T`` later both ``Q(t)`` and ``Q(t - T)`` are single polynomials (of one
    degree more), re-expanded about the piece's start; before the start ``Q = q_0 t``,
    after the end ``Q = Q(D) + q_end (t - D)``. The result lasts ``T`` longer.
    ``window = 0``: ``traj``.
    """
    T = check_positive(window, "window", allow_zero=True)
    if T == 0.0:
        return traj
    c = np.asarray(traj.coefficients)  # (K, d + 1, n), ascending powers of t - break
    b = np.asarray(traj.breaks)
    K, d1, n = c.shape
    D = float(b[-1])
    h = np.diff(b)
    # Q piece by piece (degree d + 1), each constant the integral up to its start
    anti = np.zeros((K + 2, d1 + 1, n))
    anti[1:-1, 1:] = c / np.arange(1, d1 + 1)[None, :, None]
    ends = np.einsum("kmj,km->kj", anti[1:-1], h[:, None] ** np.arange(d1 + 1)[None, :])
    anti[1:-1, 0] = np.concatenate([np.zeros((1, n)), np.cumsum(ends, axis=0)[:-1]])
    anti[0, 1] = traj.q_start  # t < 0: Q = q_0 t (origin 0)
    anti[-1, 0] = np.sum(ends, axis=0)  # t > D: Q(D) + q_end (t - D) (origin D)
    anti[-1, 1] = traj.q_end
    origins = np.concatenate([[0.0], b[:-1], [D]])

    def piece(x: np.ndarray) -> np.ndarray:  # which piece of Q holds the times x
        return np.where(x < 0.0, 0, np.where(x >= D, K + 1, np.searchsorted(b, x, "right")))

    t = merged_times(np.concatenate([b, b + T]), D + T)
    a, mid = t[:-1], 0.5 * (t[:-1] + t[1:])
    powers = np.arange(d1 + 1)
    binom = np.array([[math.comb(m, k) for m in powers] for k in powers], dtype=float)

    def about(idx: np.ndarray, shift: np.ndarray) -> np.ndarray:
        # A(u + s) = sum_k u^k sum_{m >= k} A_m C(m, k) s^(m - k), per output piece
        e = powers[None, :] - powers[:, None]  # m - k
        S = binom[None] * np.where(e >= 0, shift[:, None, None] ** np.maximum(e, 0), 0.0)
        return np.einsum("pkm,pmj->pkj", S, anti[idx])

    i1, i0 = piece(mid), piece(mid - T)
    coef = (about(i1, a - origins[i1]) - about(i0, a - T - origins[i0])) / T
    return Trajectory(t, coef, traj.profile)


def law_integral(
    grid: np.ndarray, sd: np.ndarray, sdd: np.ndarray, times: np.ndarray
) -> np.ndarray:
    """``S_i = integral_0^{t_i} s dt`` at the grid times of a time law that is quadratic
    on each segment (``s = s_i + sd_i tau + sdd_i tau^2 / 2``), shape (N + 1,)."""
    h = np.diff(times)
    piece = grid[:-1] * h + 0.5 * sd[:-1] * h**2 + sdd * h**3 / 6.0
    return np.concatenate([[0.0], np.cumsum(piece)])


def plan_law(
    grid: np.ndarray,
    sd: np.ndarray,
    sdd: np.ndarray,
    times: np.ndarray,
    integral: np.ndarray,
    t: np.ndarray,
) -> tuple[np.ndarray, ...]:
    """``S = integral s``, ``s``, ``s_dot``, ``s_ddot`` of a rest-to-rest time law at the
    times ``t``: quadratic on each segment (``sd``, ``sdd``, ``times`` at the ``grid``
    points, :func:`law_integral`'s ``integral``), ``s = 0`` at rest before the start and
    1 after the end."""
    D = float(times[-1])
    tc = np.clip(t, 0.0, D)
    i = np.clip(np.searchsorted(times, tc, side="right") - 1, 0, sdd.size - 1)
    tau = tc - times[i]
    u = sdd[i]
    moving = (t >= 0.0) & (t <= D)
    v = np.where(moving, np.maximum(sd[i] + u * tau, 0.0), 0.0)
    s = np.clip(grid[i] + sd[i] * tau + 0.5 * u * tau**2, 0.0, 1.0)
    S = integral[i] + grid[i] * tau + 0.5 * sd[i] * tau**2 + u * tau**3 / 6.0
    return S + np.maximum(t - D, 0.0), s, v, np.where(moving, u, 0.0)


def averaged_law(law: Any, t: np.ndarray, window: float) -> tuple[np.ndarray, ...]:
    """``s~, s~_dot, s~_ddot`` at ``t`` of the time law ``law(t) -> (S, s, s_dot,
    s_ddot)`` (:func:`plan_law`) averaged over ``window`` seconds: ``(S(t) - S(t - T)) /
    T``, ``(s(t) - s(t - T)) / T``, ``(s_dot(t) - s_dot(t - T)) / T``; the law itself
    for ``window = 0``."""
    _, s1, sd1, sdd1 = law1 = law(t)
    if window == 0.0:
        return s1, sd1, sdd1
    S0, s0, sd0, _ = law(t - window)
    s = np.clip((law1[0] - S0) / window, 0.0, 1.0)
    return s, np.maximum((s1 - s0) / window, 0.0), (sd1 - sd0) / window


def limit_ratios(
    traj: SmoothedTrajectory,
    built: tuple[list[Any], np.ndarray],
    times: np.ndarray | None = None,
) -> np.ndarray:
    """``|value| / limit`` of every limit of ``built`` (:func:`_constraints`' result) at
    ``times`` (default: :meth:`SmoothedTrajectory.check_times`), shape (m, rows): the
    torque by the links' inverse dynamics plus the reflected drive inertia, as
    :func:`~hsarm_core.motion.time_optimal` checks its plans."""
    constraints, D = built
    t = traj.check_times() if times is None else times
    if traj.space == "joint":
        # the motion as a path in time: p(t) with s_dot = 1, s_ddot = 0
        arm = traj.arm
        q, qd, qdd = traj._joint_motion(t)
        Pi_T = joint_to_actuator(arm, np.eye(arm.n_joints)) - joint_to_actuator(
            arm, np.zeros(arm.n_joints)
        )
        phid, phidd = qd @ Pi_T, qdd @ Pi_T
        if traj.coordinates == "joint":
            own = (q, qd, qdd)
        else:
            own = (joint_to_actuator(arm, q), phid, phidd)
        p = PathSamples(t, *own, q, qd, qdd, phid, phidd)
        sd, sdd = np.ones(t.size), np.zeros(t.size)
    else:
        s, sd, sdd = traj.parameter(t)
        p = sample_path(traj.arm, traj.path, s, traj.coordinates)
    x = sd**2
    tau = None
    if any(c.needs_torque for c in constraints):
        a, b, c = _link_dynamics(traj.arm, "numpy")(p.q, p.dq, p.ddq)
        qdd = p.dq * sdd[:, None] + p.ddq * x[:, None]
        tau = a * sdd[:, None] + b * x[:, None] + c + qdd @ D.T
    state = State(p, sdd, x, tau, traj.arm.actuator_matrix)
    return np.concatenate([c.ratio(state) for c in constraints], axis=1)


def smooth_time_law(
    traj: TimeOptimalTrajectory,
    window: float,
    *,
    velocity: Any = None,
    acceleration: Any = None,
    torque: Any = None,
    hardware: Sequence[JointHardware] | None = None,
    space: str = "joint",
    cascade: Sequence[float] = (),
) -> SmoothedTrajectory:
    """``traj``'s time law (or joint motion) averaged over ``window`` seconds, run the
    least factor slower that keeps every limit (see the module notes).

    Parameters
    ----------
    traj : TimeOptimalTrajectory
        The plan (:func:`~hsarm_core.motion.time_optimal`).
    window : float [s]
        The moving average's length (e.g. ``1 / f`` of the drive mode to leave
        unexcited, :func:`drive_mode_frequencies`); 0 returns the plan as it is.
    velocity, acceleration, torque, hardware
        The limits the plan was made under (as :func:`~hsarm_core.motion.time_optimal`);
        the smoothed motion is checked against them.
    space : {'joint', 'path'}
        Average each joint's motion (the default) or the time law (the path kept)
        (:class:`SmoothedTrajectory`).
    cascade : sequence of float [s]
        Further moving averages of the joint motion (``space='joint'``).

    Returns
    -------
    SmoothedTrajectory
        With the least ``slowdown`` (to :data:`SLOWDOWN_RTOL`) whose motion keeps every
        limit to :data:`~hsarm_core.motion.time_optimal.BOUND_TOLERANCE` at its check
        points (1 if the averaged plan already does), and its ``max_ratio``.

    Raises
    ------
    ModelError
        A negative window, no limits, or a motion no slow-down up to ``MAX_SLOWDOWN``
        brings within its limits (a limit the resting arm already breaks).

    Examples
    --------
    One joint under a constant acceleration bound: the average of a bang-bang law keeps
    it, so the move just lasts the window longer.

    >>> import numpy as np, hsarm_core as hc
    >>> from hsarm_core.motion import JointLine, smooth_time_law
    >>> arm = hc.load_arm("thesis")
    >>> line = JointLine(np.zeros(6), np.array([1.0, 0, 0, 0, 0, 0]))
    >>> tr = hc.time_optimal(arm, line, velocity=100.0, acceleration=4.0, n_grid=51)
    >>> sm = smooth_time_law(tr, 0.05, velocity=100.0, acceleration=4.0)
    >>> round(sm.duration, 6), sm.slowdown
    (1.05, 1.0)
    """
    window = check_positive(window, "window", allow_zero=True)
    built = _constraints(
        traj.arm,
        velocity,
        acceleration,
        torque,
        hardware,
        traj.coordinates,  # type: ignore[arg-type]
    )

    def at(k: float) -> SmoothedTrajectory:
        trial = SmoothedTrajectory(traj, window, k, space=space, cascade=tuple(cascade))
        worst = float(np.max(limit_ratios(trial, built)))
        return dataclasses.replace(trial, max_ratio=worst)

    best = at(1.0)
    if best.max_ratio <= 1.0 + BOUND_TOLERANCE:
        return best
    lo, hi = 1.0, 1.0
    while True:
        hi = min(2.0 * hi, MAX_SLOWDOWN)
        high = at(hi)
        if high.max_ratio <= 1.0 + BOUND_TOLERANCE:
            break
        if hi >= MAX_SLOWDOWN:
            raise ModelError(
                f"window: the smoothed motion oversteps its limits (ratio {high.max_ratio:.4g}) "
                f"even {MAX_SLOWDOWN:g} x slower"
            )
        lo = hi
    while hi - lo > SLOWDOWN_RTOL * lo:
        mid = 0.5 * (lo + hi)
        trial = at(mid)
        if trial.max_ratio <= 1.0 + BOUND_TOLERANCE:
            hi, high = mid, trial
        else:
            lo = mid
    return high


def two_mass_frequencies(link_inertia: Any, hardware: Sequence[JointHardware]) -> np.ndarray:
    """Each joint's drive mode [Hz]: the rotor (reflected, ``N^2 J``) against the link
    side ``J_l`` through the drive's softest slope ``K1``,
    ``f = sqrt(K1 (1/J_r + 1/J_l)) / 2 pi`` (a two-mass oscillator, the other joints
    held); ``inf`` for a joint without rotor inertia."""
    J_l = np.asarray(link_inertia, dtype=float)
    J_r = np.array([h.reflected_inertia for h in hardware])
    K = np.array([h.drive.stiffness_k1 for h in hardware])
    with np.errstate(divide="ignore"):
        return np.sqrt(K * (1.0 / J_r + 1.0 / J_l)) / (2.0 * np.pi)


def link_side_inertia(arm: Arm, q: Any) -> np.ndarray:
    """The diagonal of the mass matrix without the rotors at ``q``, actuator coordinates
    [kg m^2], shape (n,): what each drive's output turns with the other joints held."""
    from ..dynamics import mass_matrix

    bare = arm.without_rotors()
    P = np.asarray(arm.actuator_matrix, dtype=float)
    return np.diag(P.T @ mass_matrix(bare, np.asarray(q, dtype=float)) @ P).copy()


def drive_mode_frequencies(arm: Arm, hardware: Sequence[JointHardware], q: Any) -> np.ndarray:
    """Each joint's drive mode at ``q`` [Hz] (:func:`two_mass_frequencies` with
    :func:`link_side_inertia`).

    Parameters
    ----------
    arm : Arm
        The arm as it moves (with its payload).
    hardware : sequence of JointHardware
    q : ndarray, shape (n,) [rad]

    Returns
    -------
    ndarray, shape (n,) [Hz]
    """
    return two_mass_frequencies(link_side_inertia(arm, q), hardware)


#: How many of the lowest drive modes ``'drive_mode'`` smoothing of the joint motion puts
#: a zero on, one moving average each (cascaded; the time law takes one). Two: on the
#: co-designed five-bar (drive modes 32.5, 35.2, 43.5 Hz on joints 3, 2, 1) one average
#: at 1/32.5 Hz leaves 8 % of the 35 Hz mode and 21 % of the 43 Hz one, and its drives
#: rang in closed loop past their repeated peak torque (117/116/187 against
#: 107/107/178 N m); two, at the two lowest, leave at most 4 % of any mode above and
#: every drive passed (77/83/150 N m).
DRIVE_MODE_STAGES = 2


def drive_mode_windows(frequencies: Any, stages: int | None = None) -> tuple[float, ...]:
    """The moving averages that leave the lowest drive modes unexcited: ``1 / f`` of the
    ``stages`` (default :data:`DRIVE_MODE_STAGES`) lowest finite frequencies, longest
    first [s] (empty if none is finite)."""
    f = np.asarray(frequencies, dtype=float)
    f = np.sort(f[np.isfinite(f) & (f > 0)])
    k = DRIVE_MODE_STAGES if stages is None else int(stages)
    return tuple(float(1.0 / x) for x in f[:k])


def smoothing_windows(
    smoothing: Any,
    arm: Arm,
    hardware: Sequence[JointHardware] | None,
    q: Any,
    space: str = "joint",
) -> tuple[float, ...]:
    """The moving averages [s] a ``smoothing`` setting names, empty for none: a window
    (0: none) or a sequence of them; ``'drive_mode'``: :func:`drive_mode_windows` of
    ``arm``'s drive modes with ``hardware`` at ``q`` (:func:`drive_mode_frequencies`;
    one window for ``space='path'``).

    Raises
    ------
    ModelError
        Another string, ``'drive_mode'`` without hardware, a negative window.
    """
    if isinstance(smoothing, str):
        if smoothing != "drive_mode":
            raise ModelError(
                f"smoothing: expected a window in seconds or 'drive_mode', got {smoothing!r}"
            )
        if hardware is None:
            raise ModelError("smoothing: 'drive_mode' needs the hardware (its drives' modes)")
        return drive_mode_windows(
            drive_mode_frequencies(arm, hardware, q), None if space == "joint" else 1
        )
    if np.ndim(smoothing) == 0:
        w = check_positive(smoothing, "smoothing", allow_zero=True)
        return (w,) if w > 0 else ()
    return tuple(check_positive(float(w), "smoothing") for w in smoothing)


def drive_mode_window(frequencies: Any) -> float:
    """The moving-average window that leaves the lowest drive mode unexcited: ``1 /
    min f`` [s] (0 if no mode is finite)."""
    w = drive_mode_windows(frequencies, 1)
    return w[0] if w else 0.0
