"""The time-optimal trajectory: a path and its time scaling ``s(t)``.

TOPP-RA's constant-acceleration parametriser [pham2018]_: on segment i the path
acceleration ``u_i`` is constant, so ``x = s_dot^2`` is linear in ``s``, the segment
takes ``2 (s_{i+1} - s_i) / (s_dot_i + s_dot_{i+1})`` and
``s(t) = s_i + s_dot_i tau + u_i tau^2 / 2`` with ``tau = t - t_i``. The joint motion
follows from the path: ``q_dot = q' s_dot``, ``q_ddot = q' s_ddot + q'' s_dot^2``.

:meth:`TimeOptimalTrajectory.to_trajectory` writes it as a
:class:`hsarm_core.Trajectory` (the piecewise polynomial the simulation and the
validation take): a path that is piecewise cubic in ``s`` (a ``CubicSpline``, a
``JointLine``) composed with the quadratic ``s(t)`` of a segment is a polynomial of
degree 6 in ``t`` between the grid times and the times the knots are passed, so the
conversion is exact there.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..arm import Arm
from ..errors import ModelError
from ..trajectory import Trajectory, TrajectoryPoint, TrajectorySample
from ..validators import check_positive
from .path import PathFunction, sample_path

__all__ = [
    "TRAJECTORY_DEGREE",
    "TimeOptimalTrajectory",
    "merged_times",
    "path_knots",
    "piecewise_trajectory",
]

#: Degree of the polynomial pieces of :meth:`TimeOptimalTrajectory.to_trajectory`: a
#: cubic in ``s`` composed with the quadratic ``s(t)``.
TRAJECTORY_DEGREE = 6
#: Knot times closer than this fraction of the duration are merged (a piece that short
#: would be ill-conditioned; the path is smooth across it).
KNOT_GAP = 1e-6


@dataclass(frozen=True, slots=True, eq=False)
class TimeOptimalTrajectory:
    """The fastest traversal of a path within its limits, and how it was found.

    Attributes
    ----------
    arm : Arm
        The arm the path is for (maps actuator paths to joint coordinates).
    path : callable ``path(s, nu=0)``
    coordinates : {'joint', 'actuator'}
        The coordinates of ``path`` (and of the velocity, acceleration, torque bounds).
    grid : ndarray, shape (N + 1,)
        The path parameters ``s_i`` of the grid, 0 to 1.
    sd : ndarray, shape (N + 1,) [1/s]
        ``s_dot`` at the grid points.
    sdd : ndarray, shape (N,) [1/s^2]
        ``s_ddot``, constant on each segment.
    times : ndarray, shape (N + 1,) [s]
        When the grid points are passed.
    active : tuple of str, length N
        The limit with the least slack on each segment, e.g. ``"torque j2"``,
        ``"voltage j1"``, ``"velocity j4"``.
    converged : bool
        True if every limit holds at the check points between the grid points (to
        :data:`~hsarm_core.motion.time_optimal.BOUND_TOLERANCE`) and the back-EMF
        linearisation settled; False says the result may overstep a limit.
    max_ratio : float
        Largest ``|value| / limit`` over every limit and check point.
    rounds : int
        Solves it took (tightening between grid points, re-linearising).
    """

    arm: Arm
    path: PathFunction
    coordinates: str
    grid: np.ndarray
    sd: np.ndarray
    sdd: np.ndarray
    times: np.ndarray
    active: tuple[str, ...]
    converged: bool
    max_ratio: float
    rounds: int

    @property
    def duration(self) -> float:
        """Length of the move [s]."""
        return float(self.times[-1])

    @property
    def n_joints(self) -> int:
        return self.arm.n_joints

    def active_spans(self) -> tuple[tuple[float, float, str], ...]:
        """``(s_start, s_end, limit)`` for each run of segments with the same active limit."""
        spans: list[tuple[float, float, str]] = []
        start = 0
        for i in range(1, len(self.active) + 1):
            if i == len(self.active) or self.active[i] != self.active[start]:
                spans.append((float(self.grid[start]), float(self.grid[i]), self.active[start]))
                start = i
        return tuple(spans)

    def parameter(self, t: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``s, s_dot, s_ddot`` at the times ``t`` (clamped to [0, duration]), shape (m,)."""
        tt = np.asarray(t, dtype=float).reshape(-1)
        tc = np.clip(tt, 0.0, self.duration)
        k = np.searchsorted(self.times, tc, side="right") - 1
        np.clip(k, 0, self.sdd.size - 1, out=k)
        tau = tc - self.times[k]
        sdd = self.sdd[k]
        sd = np.maximum(self.sd[k] + sdd * tau, 0.0)
        s = np.clip(self.grid[k] + self.sd[k] * tau + 0.5 * sdd * tau**2, 0.0, 1.0)
        outside = (tt < 0.0) | (tt > self.duration)
        return s, np.where(outside, 0.0, sd), np.where(outside, 0.0, sdd)

    def evaluate(self, t: Any) -> TrajectoryPoint:
        """Joint positions, velocities and accelerations at the times ``t``.

        Parameters
        ----------
        t : float or ndarray, shape (m,) [s]

        Returns
        -------
        TrajectoryPoint
            ``q, qd, qdd`` in DH joint coordinates [rad, rad/s, rad/s^2], shape (n,) for a
            scalar ``t``, (m, n) for an array. Outside [0, duration] the arm rests at the
            path's ends, as :meth:`hsarm_core.Trajectory.evaluate`.
        """
        t_arr = np.asarray(t, dtype=float)
        if t_arr.ndim > 1:
            raise ModelError(f"t: expected a scalar or shape (m,), got shape {t_arr.shape}")
        if not np.all(np.isfinite(t_arr)):
            raise ModelError(f"t: must be finite, got {t!r}")
        s, sd, sdd = self.parameter(t_arr)
        p = sample_path(self.arm, self.path, s, self.coordinates)
        qd = p.dq * sd[:, None]
        qdd = p.dq * sdd[:, None] + p.ddq * (sd**2)[:, None]
        if t_arr.ndim == 0:
            return TrajectoryPoint(p.q[0], qd[0], qdd[0])
        return TrajectoryPoint(p.q, qd, qdd)

    def sample(self, dt: float) -> TrajectorySample:
        """Sample on the grid ``t_k = k dt``, ``k = 0 .. ceil(duration / dt)`` (as
        :meth:`hsarm_core.Trajectory.sample`)."""
        dt = check_positive(dt, "dt")
        steps = int(np.ceil(self.duration / dt - 1e-9)) if self.duration > 0 else 0
        t = dt * np.arange(steps + 1, dtype=float)
        p = self.evaluate(t)
        return TrajectorySample(t, p.q, p.qd, p.qdd)

    def knot_times(self) -> np.ndarray:
        """The grid times and the times the path's own knots are passed (sorted), [s].

        The knots are the breaks ``x`` of a piecewise-polynomial path (a SciPy
        ``CubicSpline`` or ``PPoly``); a path without them adds none.
        """
        knots = path_knots(self.path)
        k = np.clip(np.searchsorted(self.grid, knots, side="right") - 1, 0, self.sdd.size - 1)
        ds = knots - self.grid[k]
        sd, u = self.sd[k], self.sdd[k]
        # s_i + sd tau + u tau^2 / 2 = knot, in the form that does not cancel
        root = np.sqrt(np.maximum(sd**2 + 2.0 * u * ds, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            tau = np.where(sd + root > 0, 2.0 * ds / (sd + root), 0.0)
        return merged_times(np.concatenate([self.times, self.times[k] + tau]), self.duration)

    def to_trajectory(self, profile: str = "time_optimal") -> Trajectory:
        """The same motion as a :class:`hsarm_core.Trajectory` (piecewise polynomial in t).

        Between :meth:`knot_times` the joint angles are a polynomial of degree
        :data:`TRAJECTORY_DEGREE` in ``t`` for a path that is piecewise cubic in ``s``
        (see the module notes): each piece is the interpolant at 7 Chebyshev-Lobatto
        times, exact up to rounding. A path of higher degree is approximated to the same
        order.

        Returns
        -------
        Trajectory
            Of duration :attr:`duration`; ``profile`` labels it.

        Examples
        --------
        >>> import numpy as np, hsarm_core as hc
        >>> from hsarm_core.motion import time_optimal_move
        >>> arm = hc.load_arm("thesis")
        >>> tr = time_optimal_move(arm, np.zeros(6), np.radians([60, 30, 0, 0, 0, 0]),
        ...                        velocity=arm.max_velocity, acceleration=arm.max_acceleration)
        >>> pp = tr.to_trajectory()
        >>> t = np.linspace(0.0, tr.duration, 50)
        >>> bool(np.allclose(pp.evaluate(t).qd, tr.evaluate(t).qd, atol=1e-9))
        True
        """
        return piecewise_trajectory(
            lambda t: self.evaluate(t).q, self.knot_times(), TRAJECTORY_DEGREE, profile
        )


def merged_times(t: np.ndarray, duration: float) -> np.ndarray:
    """The times ``t`` in [0, duration], sorted, those closer than ``KNOT_GAP x
    duration`` merged (a piece that short would be ill-conditioned), the last one
    ``duration``: the breaks of a piecewise-polynomial motion."""
    t = np.unique(np.clip(t, 0.0, duration))
    t = t[np.concatenate([[True], np.diff(t) > KNOT_GAP * duration])]
    t[-1] = duration
    return t


def path_knots(path: PathFunction) -> np.ndarray:
    """The inner breaks ``x`` of a piecewise-polynomial path (a SciPy ``CubicSpline`` or
    ``PPoly``) in (0, 1); none for a path without them."""
    knots = np.asarray(getattr(path, "x", ()), dtype=float).reshape(-1)
    return knots[(knots > 0.0) & (knots < 1.0)]


def piecewise_trajectory(positions: Any, t: np.ndarray, degree: int, profile: str) -> Trajectory:
    """A :class:`hsarm_core.Trajectory` whose piece between each pair of the times ``t``
    is the polynomial of ``degree`` interpolating ``positions(times)`` (shape (m, n)) at
    ``degree + 1`` Chebyshev-Lobatto times: exact up to rounding for a motion that is
    such a polynomial there."""
    h = np.diff(t)
    D = int(degree)
    nodes = 0.5 * (1.0 - np.cos(np.pi * np.arange(D + 1) / D))  # on [0, 1]
    times = (t[:-1, None] + h[:, None] * nodes[None, :]).reshape(-1)
    times[-1] = t[-1]
    q = np.asarray(positions(np.minimum(times, t[-1]))).reshape(h.size, D + 1, -1)
    vander = np.vander(nodes, D + 1, increasing=True)
    coef = np.linalg.solve(vander, q.transpose(1, 0, 2).reshape(D + 1, -1))
    coef = coef.reshape(D + 1, h.size, -1).transpose(1, 0, 2)
    scale = h[:, None] ** -np.arange(D + 1, dtype=float)[None, :]
    return Trajectory(t, coef * scale[:, :, None], profile)
