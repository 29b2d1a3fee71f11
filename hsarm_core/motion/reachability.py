"""Reachability analysis of a discretised path: the time-optimal ``x = s_dot^2`` profile.

Pham & Pham's TOPP-RA [pham2018]_ on a grid ``0 = s_0 < ... < s_N = 1`` with the path
acceleration ``u_i`` constant on segment i, so ``x_{i+1} = x_i + 2 (s_{i+1} - s_i) u_i``
(exact for that ``u``). Segment i's constraints are rows ``alpha u_i + beta x_i <=
gamma`` (the limits at ``s_i`` and, written in ``(u_i, x_i)``, at ``s_{i+1}``).

1. The **controllable sets** ``K_i = [lo_i, hi_i]``: the ``x_i`` from which some
   admissible ``u_i`` reaches ``K_{i+1}``, backwards from ``K_N = {x_end}``. Each row
   bounds ``u`` from above or below by a line in ``x`` (or bounds ``x`` alone), so the
   per-step two-variable LP of [pham2018]_ is solved in closed form by eliminating
   ``u`` (Fourier-Motzkin): ``x`` is admissible iff every lower bound of ``u`` lies
   below every upper bound, ``x + 2 d u_lo(x) <= hi_{i+1}`` for every lower bound and
   ``x + 2 d u_hi(x) >= lo_{i+1}`` for every upper bound - each a bound on ``x``. The
   first condition, pairwise O(m^2) in the rows, is found by walking the concave
   ``min upper - max lower`` from the ends of the x-only bounds (:func:`_walk`, O(m)
   per step, a few steps; the same interval, ``tests/test_reachability.py``).
2. The **greedy forward pass**: from ``x_0``, ``u_i`` is the largest admissible value
   that stays in ``K_{i+1}``; this is time-optimal for the discretised problem
   ([pham2018]_, Theorem 1).

Both passes are one loop over the segments and their rows, compiled by Numba
(``cache=True``: compiled once per machine; the first call in a process loads it).
:func:`_u_bounds` and :func:`_admissible` are the same elimination vectorised with
NumPy, for the maximum-velocity curves (:meth:`PreparedPath.limit_curves`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = ["Reachability", "Unreachable", "solve_reachability"]

#: Relative slack by which a point may sit outside a set and count as inside.
_TOL = 1e-9


class Unreachable(Exception):
    """Raised inside the solver; :func:`hsarm_core.time_optimal` turns it into a ModelError."""

    def __init__(self, index: int, what: str):
        self.index = index
        self.what = what
        super().__init__(what)


@dataclass(frozen=True, slots=True)
class Reachability:
    """The solution of :func:`solve_reachability`.

    Attributes
    ----------
    x : ndarray, shape (N + 1,) [1/s^2]
        ``s_dot^2`` at the grid points.
    u : ndarray, shape (N,) [1/s^2]
        ``s_ddot`` on each segment.
    controllable : ndarray, shape (N + 1, 2)
        ``K_i = [lo_i, hi_i]``.
    """

    x: np.ndarray
    u: np.ndarray
    controllable: np.ndarray


def _compact(mask: np.ndarray, p: np.ndarray, q: np.ndarray, pad: float) -> tuple[np.ndarray, ...]:
    """The columns where ``mask`` holds moved to the front of each row, padded."""
    width = max(int(mask.sum(axis=1).max()), 1)
    order = np.argsort(~mask, axis=1, kind="stable")[:, :width]
    keep = np.take_along_axis(mask, order, axis=1)
    p_c = np.where(keep, np.take_along_axis(p, order, axis=1), 0.0)
    q_c = np.where(keep, np.take_along_axis(q, order, axis=1), pad)
    return p_c, q_c


def _u_bounds(alpha: np.ndarray, beta: np.ndarray, gamma: np.ndarray) -> tuple[np.ndarray, ...]:
    """Split rows into ``u <= p x + q`` (upper), ``u >= p x + q`` (lower) and x-only bounds.

    Returns ``(p_up, q_up, p_lo, q_lo, x_lo, x_hi)``; absent bounds are padded with
    ``q = +inf`` (upper) or ``-inf`` (lower); the upper and lower arrays hold only as
    many columns as the most bounds of their kind on one segment.
    """
    scale = np.abs(beta) + np.abs(gamma) + np.abs(alpha)
    has_u = np.abs(alpha) > 1e-14 * scale
    a = np.where(has_u, alpha, 1.0)
    p, q = -beta / a, gamma / a
    up, lo = has_u & (alpha > 0), has_u & (alpha < 0)
    p_up, q_up = _compact(up, p, q, np.inf)
    p_lo, q_lo = _compact(lo, p, q, -np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        xb = gamma / np.where(beta != 0, beta, 1.0)
    x_only = ~has_u
    x_hi = np.min(np.where(x_only & (beta > 0), xb, np.inf), axis=1)
    x_lo = np.max(np.where(x_only & (beta < 0), xb, 0.0), axis=1)
    broken = np.any(x_only & (beta == 0) & (gamma < 0), axis=1)
    x_hi = np.where(broken, -np.inf, x_hi)
    return p_up, q_up, p_lo, q_lo, x_lo, x_hi


def _envelope_lines(
    p: np.ndarray, q: np.ndarray, xa: np.ndarray, xb: np.ndarray, sign: float, pad: float
) -> tuple[np.ndarray, np.ndarray]:
    """Drop the lines that never form the envelope (``sign`` +1: the minimum, -1: the
    maximum) on ``[xa, xb]``: those beyond the line extreme at ``xa`` or at ``xb`` at
    both ends. The envelope on the interval is unchanged."""
    with np.errstate(invalid="ignore"):
        va, vb = sign * (p * xa[:, None] + q), sign * (p * xb[:, None] + q)
    cols = np.arange(p.shape[1])
    drop = ~np.isfinite(va)
    for ref in (np.argmin(va, axis=1), np.argmin(vb, axis=1)):
        ra = np.take_along_axis(va, ref[:, None], axis=1)
        rb = np.take_along_axis(vb, ref[:, None], axis=1)
        drop |= (va >= ra) & (vb >= rb) & (cols != ref[:, None])
    return _compact(~drop, p, q, pad)


def _admissible(p_up, q_up, p_lo, q_lo, x_lo, x_hi) -> tuple[np.ndarray, np.ndarray]:
    """The x with a nonempty u-interval: every lower line below every upper line.

    Only on ``[x_lo, x_hi]`` does it matter, so where that is bounded, the lines that
    are not part of the envelopes there are dropped first (fewer pairs, same set).
    """
    finite = np.isfinite(x_hi)
    if np.all(finite):
        p_up, q_up = _envelope_lines(p_up, q_up, x_lo, x_hi, 1.0, np.inf)
        p_lo, q_lo = _envelope_lines(p_lo, q_lo, x_lo, x_hi, -1.0, -np.inf)
    d = p_lo[:, :, None] - p_up[:, None, :]
    with np.errstate(invalid="ignore"):
        e = q_up[:, None, :] - q_lo[:, :, None]  # +inf where either side is padding
    with np.errstate(divide="ignore", invalid="ignore"):
        t = e / d
    hi = np.min(np.where(d > 0, t, np.inf), axis=(1, 2))
    lo = np.max(np.where(d < 0, t, -np.inf), axis=(1, 2))
    never = np.any((d == 0) & (e < 0), axis=(1, 2))
    return np.maximum(lo, x_lo), np.where(never, -np.inf, np.minimum(hi, x_hi))


def solve_reachability(
    alpha: np.ndarray,
    beta: np.ndarray,
    gamma: np.ndarray,
    delta: np.ndarray,
    x_start: float,
    x_end: float,
    x_end_cap: float,
) -> Reachability:
    """The time-optimal ``x`` profile for segment rows ``alpha u + beta x <= gamma``.

    Parameters
    ----------
    alpha, beta, gamma : ndarray, shape (N, m)
        Rows of each segment in ``(u_i, x_i)``.
    delta : ndarray, shape (N,)
        Segment lengths ``s_{i+1} - s_i`` (> 0).
    x_start, x_end : float [1/s^2]
        ``s_dot^2`` at the two ends.
    x_end_cap : float [1/s^2]
        Largest ``x_end`` the last grid point's x-only rows admit.

    Raises
    ------
    Unreachable
        With the first segment (from the end) whose set is empty, or index -1 if
        ``x_start`` lies outside ``K_0``.
    """
    N = delta.size
    if x_end > x_end_cap * (1 + _TOL) + _TOL:
        raise Unreachable(N, f"the end speed needs s_dot^2 = {x_end:.6g} > {x_end_cap:.6g}")
    x, K, status = _kernel(
        np.ascontiguousarray(alpha, dtype=float),
        np.ascontiguousarray(beta, dtype=float),
        np.ascontiguousarray(gamma, dtype=float),
        np.ascontiguousarray(delta, dtype=float),
        float(x_start),
        float(x_end),
        _TOL,
    )
    if status >= 0:
        raise Unreachable(int(status), "no admissible s_dot^2: the limits cannot all hold here")
    if status == -1:
        lo0, hi0 = K[0]
        raise Unreachable(
            -1, f"s_dot(0)^2 = {x_start:.6g} is outside the reachable [{lo0:.6g}, {hi0:.6g}]"
        )
    u = np.diff(x) / (2.0 * delta)
    return Reachability(x, u, K)


@njit(cache=True, nogil=True)
def _walk(P, Q, kind, x, stop, side):  # pragma: no cover - compiled
    """The end of ``{x: min_up(x) >= max_lo(x)}`` nearest ``x``, walking from ``x``
    towards ``stop`` (``side`` -1: down from the top, +1: up from the bottom).

    ``f(x) = min_k (P_k x + Q_k) - max_l (P_l x + Q_l)`` (upper lines k, lower lines l)
    is concave, so the set is an interval. At a point where ``f < 0`` the extreme
    pair's difference ``g(x) = e - d x`` (``d = P_l - P_k``, ``e = Q_k - Q_l``) is
    negative, and ``f <= g`` everywhere: if ``g`` grows towards ``stop`` the set lies
    beyond its root ``e / d``, where the walk moves; if not, the set holds no point
    between ``x`` and ``stop`` (returned: a value past ``stop``). Each step passes one
    pair's root, so the walk ends after at most as many steps as pairs (a few in
    practice) with the pairwise elimination's bound, in O(m) per step instead of
    O(m^2).
    """
    m = P.size
    for _ in range(m * m + 1):
        k_best, up = -1, np.inf
        l_best, lo = -1, -np.inf
        for j in range(m):
            if kind[j] == 1:
                v = P[j] * x + Q[j]
                if v < up:
                    k_best, up = j, v
            elif kind[j] == -1:
                v = P[j] * x + Q[j]
                if v > lo:
                    l_best, lo = j, v
        if k_best < 0 or l_best < 0 or up >= lo:
            return x
        d = P[l_best] - P[k_best]
        e = Q[k_best] - Q[l_best]
        if side * d >= 0.0:  # g falls (or stays) towards stop: no point on the way
            return stop + side * (1.0 + abs(stop))
        x_new = e / d
        if side * (x_new - x) <= 0.0:  # rounding: the pair's root is here
            return x
        x = x_new
        if side * (x - stop) > 0.0:
            return x
    return x


@njit(cache=True, nogil=True)
def _cap(lo_x, hi_x, c, r):  # pragma: no cover - compiled
    """``[lo_x, hi_x]`` with the row ``c x <= r`` added (``hi_x = -inf``: none left)."""
    if c > 0:
        hi_x = min(hi_x, r / c)
    elif c < 0:
        lo_x = max(lo_x, r / c)
    elif r < 0:
        hi_x = -np.inf
    return lo_x, hi_x


@njit(cache=True, nogil=True)
def _pairs(P, Q, kind, lo_x, hi_x):  # pragma: no cover - compiled
    """The same set by pairwise elimination (each lower line below each upper line),
    for a segment with no finite bound on ``x`` to walk from."""
    m = P.size
    for l in range(m):
        if kind[l] != -1:
            continue
        for k in range(m):
            if kind[k] != 1:
                continue
            # lower line l below upper line k: (P_l - P_k) x <= Q_k - Q_l
            lo_x, hi_x = _cap(lo_x, hi_x, P[l] - P[k], Q[k] - Q[l])
    return lo_x, hi_x


@njit(cache=True, nogil=True)
def _kernel(alpha, beta, gamma, delta, x_start, x_end, tol):  # pragma: no cover - compiled
    """Backward controllable sets and greedy forward pass (see :func:`solve_reachability`).

    Returns ``(x, K, status)``: ``status`` -2 on success, ``i >= 0`` the first segment
    (from the end) whose set is empty, -1 if ``x_start`` lies outside ``K_0``.
    """
    N, m = alpha.shape
    K = np.empty((N + 1, 2))
    x = np.empty(N + 1)
    # per segment: the u-lines (p x + q; upper for alpha > 0, lower for alpha < 0)
    P = np.empty((N, m))
    Q = np.empty((N, m))
    kind = np.zeros((N, m), np.int8)  # 1 upper, -1 lower, 0 none
    a_lo = np.zeros(N)
    a_hi = np.full(N, np.inf)
    for i in range(N):
        lo_x, hi_x = 0.0, np.inf
        for j in range(m):
            a, b, g = alpha[i, j], beta[i, j], gamma[i, j]
            if abs(a) > 1e-14 * (abs(a) + abs(b) + abs(g)):
                P[i, j] = -b / a
                Q[i, j] = g / a
                kind[i, j] = 1 if a > 0 else -1
            else:  # a row in x alone: b x <= g
                lo_x, hi_x = _cap(lo_x, hi_x, b, g)
        # x with a nonempty u-interval: every lower line below every upper line
        if np.isfinite(hi_x):
            if hi_x >= lo_x:
                hi_x = _walk(P[i], Q[i], kind[i], hi_x, lo_x, -1.0)
            if hi_x >= lo_x:
                lo_x = _walk(P[i], Q[i], kind[i], lo_x, hi_x, 1.0)
        else:
            lo_x, hi_x = _pairs(P[i], Q[i], kind[i], lo_x, hi_x)
        a_lo[i], a_hi[i] = lo_x, hi_x
    K[N, 0] = x_end
    K[N, 1] = x_end
    lo, hi = x_end, x_end
    for i in range(N - 1, -1, -1):
        two_d = 2.0 * delta[i]
        ub, lb = a_hi[i], a_lo[i]
        for j in range(m):
            c = kind[i, j]
            if c == 0:
                continue
            c = 1 if c > 0 else -1
            D = 1.0 + two_d * P[i, j]
            r = two_d * Q[i, j]
            if c == -1:  # x + 2d u_lo(x) <= hi
                if D > 0:
                    ub = min(ub, (hi - r) / D)
                elif D < 0:
                    lb = max(lb, (hi - r) / D)
                elif hi - r < 0:
                    ub = -np.inf
            else:  # x + 2d u_hi(x) >= lo
                if D > 0:
                    lb = max(lb, (lo - r) / D)
                elif D < 0:
                    ub = min(ub, (lo - r) / D)
                elif lo - r > 0:
                    ub = -np.inf
        if not ub >= lb - tol * (1.0 + abs(ub)):
            return x, K, i
        lo = max(lb, 0.0)
        hi = max(ub, lb, 0.0)
        K[i, 0] = lo
        K[i, 1] = hi
    if not (K[0, 0] - tol * (1.0 + K[0, 0]) <= x_start <= K[0, 1] * (1.0 + tol) + tol):
        return x, K, -1
    x[0] = x_start
    xi = x_start
    for i in range(N):
        two_d = 2.0 * delta[i]
        lo, hi = K[i + 1, 0], K[i + 1, 1]
        ui = (hi - xi) / two_d
        for j in range(m):
            if kind[i, j] > 0:
                t = P[i, j] * xi + Q[i, j]
                if t < ui:
                    ui = t
        xi = min(max(xi + two_d * ui, lo), hi)
        x[i + 1] = xi
    return x, K, -2
