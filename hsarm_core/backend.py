"""One array abstraction for NumPy (batched) and CasADi (symbolic).

Kinematics and dynamics in hsarm are written **once** on *scalar expressions*: a
scalar is a Python float, a NumPy array of shape ``(N,)`` (a batch of N
configurations evaluated elementwise) or a CasADi ``SX``/``MX`` expression (a
symbol, or a column of workspace points). Vectors are tuples of scalars and
matrices tuples of rows. Python's arithmetic operators work on all of them; the
few functions that differ (``sin``, ``cos``, ``sqrt``, ``atan2``; ``fabs``, ``sign``,
``floor``, ``tanh``, ``fmin``, ``fmax`` and ``where`` for the piecewise laws of
:mod:`hsarm_core.hardware.laws`) are dispatched here on the type of their argument.

Exact Python zeros and ones are kept symbolic: ``mul(0.0, x)`` is ``0.0`` without
touching ``x``. Constant matrices such as the DH twist ``Rx(90 deg)`` are therefore
sparse for free, which keeps the NumPy path fast and the CasADi graphs small (the
idea of the ``adam`` library's backends, on scalars instead of matrices).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import casadi as ca
import numpy as np

__all__ = [
    "Mat",
    "Scalar",
    "Vec",
    "add",
    "assemble",
    "atan2",
    "cos",
    "cross",
    "dot",
    "fabs",
    "floor",
    "fmax",
    "fmin",
    "interp",
    "is_casadi",
    "ldl",
    "mat_mul",
    "mat_vec",
    "mul",
    "sign",
    "sin",
    "snap",
    "sqrt",
    "sub",
    "tanh",
    "transpose",
    "where",
]

Scalar = Any
Vec = tuple[Scalar, ...]
Mat = tuple[Vec, ...]

_CASADI_TYPES = (ca.SX, ca.MX, ca.DM)


def is_casadi(x: Any) -> bool:
    """True if ``x`` is a CasADi expression (SX, MX or DM)."""
    return isinstance(x, _CASADI_TYPES)


# Exact types, not isinstance: these checks run thousands of times per evaluation, and
# ``type(x) in frozenset`` is the cheapest test that also excludes bool.
_CONST_TYPES = frozenset({float, int, np.float64})


def _is_const(x: Any) -> bool:
    return type(x) in _CONST_TYPES


def _is_zero(x: Any) -> bool:
    return type(x) in _CONST_TYPES and x == 0.0


def snap(x: float, tol: float = 1e-14) -> float:
    """Round a constant to an exact 0, +1 or -1 when within ``tol`` of it.

    ``cos(pi/2)`` is ``6e-17`` in floating point; snapping it to ``0.0`` lets the
    zero short-circuits of :func:`mul` and :func:`add` see the structure.
    """
    x = float(x)
    for target in (0.0, 1.0, -1.0):
        if abs(x - target) < tol:
            return target
    return x


def sin(x: Scalar) -> Scalar:
    if _is_const(x):
        return snap(math.sin(x))
    return ca.sin(x) if is_casadi(x) else np.sin(x)


def cos(x: Scalar) -> Scalar:
    if _is_const(x):
        return snap(math.cos(x))
    return ca.cos(x) if is_casadi(x) else np.cos(x)


def sqrt(x: Scalar) -> Scalar:
    if _is_const(x):
        return math.sqrt(x)
    return ca.sqrt(x) if is_casadi(x) else np.sqrt(x)


def atan2(y: Scalar, x: Scalar) -> Scalar:
    if is_casadi(y) or is_casadi(x):
        return ca.atan2(y, x)
    return np.arctan2(y, x)


def _any_casadi(*xs: Any) -> bool:
    return any(isinstance(x, _CASADI_TYPES) for x in xs)


def fabs(x: Scalar) -> Scalar:
    """``|x|`` elementwise."""
    return ca.fabs(x) if is_casadi(x) else np.abs(x)


def sign(x: Scalar) -> Scalar:
    """``sign(x)``: -1, 0 or +1 elementwise."""
    return ca.sign(x) if is_casadi(x) else np.sign(x)


def floor(x: Scalar) -> Scalar:
    """The largest integer (as a float) not above ``x``, elementwise."""
    return ca.floor(x) if is_casadi(x) else np.floor(x)


def tanh(x: Scalar) -> Scalar:
    return ca.tanh(x) if is_casadi(x) else np.tanh(x)


def fmin(a: Scalar, b: Scalar) -> Scalar:
    """Elementwise minimum."""
    return ca.fmin(a, b) if _any_casadi(a, b) else np.minimum(a, b)


def fmax(a: Scalar, b: Scalar) -> Scalar:
    """Elementwise maximum."""
    return ca.fmax(a, b) if _any_casadi(a, b) else np.maximum(a, b)


def where(condition: Scalar, if_true: Scalar, if_false: Scalar) -> Scalar:
    """``if_true`` where ``condition`` holds, else ``if_false``, elementwise.

    CasADi's ``if_else`` for symbolic arguments, ``numpy.where`` otherwise (both branches
    are evaluated in either case).
    """
    if _any_casadi(condition, if_true, if_false):
        return ca.if_else(condition, if_true, if_false)
    return np.where(condition, if_true, if_false)


def interp(x: Scalar, xp: Sequence[float], fp: Sequence[float]) -> Scalar:
    """Piecewise-linear interpolation in a constant table, held constant outside it.

    ``numpy.interp`` for NumPy and Python numbers; for CasADi the same pieces,
    ``fp[k] + (x - xp[k]) (fp[k+1] - fp[k]) / (xp[k+1] - xp[k])``, chosen by ``if_else``.
    ``xp`` must increase.
    """
    if not is_casadi(x):
        return np.interp(x, xp, fp)
    out = ca.if_else(x <= xp[0], fp[0], fp[-1])
    for k in range(len(xp) - 2, -1, -1):
        slope = (fp[k + 1] - fp[k]) / (xp[k + 1] - xp[k])
        piece = fp[k] + slope * (x - xp[k])
        out = ca.if_else((x > xp[k]) * (x <= xp[k + 1]), piece, out)
    return out


def mul(a: Scalar, b: Scalar) -> Scalar:
    """``a * b`` with exact constant zeros and ones short-circuited."""
    if type(a) in _CONST_TYPES:
        if a == 0.0:
            return 0.0
        if a == 1.0:
            return b
        if a == -1.0:
            return -b
    if type(b) in _CONST_TYPES:
        if b == 0.0:
            return 0.0
        if b == 1.0:
            return a
        if b == -1.0:
            return -a
    return a * b


def add(a: Scalar, b: Scalar) -> Scalar:
    """``a + b`` with exact constant zeros short-circuited."""
    if type(a) in _CONST_TYPES and a == 0.0:
        return b
    if type(b) in _CONST_TYPES and b == 0.0:
        return a
    return a + b


def sub(a: Scalar, b: Scalar) -> Scalar:
    """``a - b`` with exact constant zeros short-circuited."""
    if type(b) in _CONST_TYPES and b == 0.0:
        return a
    if type(a) in _CONST_TYPES and a == 0.0:
        return -b
    return a - b


def total(terms: Sequence[Scalar]) -> Scalar:
    """Sum of scalar terms, skipping exact zeros (``0.0`` if all are)."""
    out: Scalar = 0.0
    for t in terms:
        out = add(out, t)
    return out


def dot(a: Vec, b: Vec) -> Scalar:
    return total([mul(x, y) for x, y in zip(a, b, strict=True)])


def cross(a: Vec, b: Vec) -> Vec:
    return (
        sub(mul(a[1], b[2]), mul(a[2], b[1])),
        sub(mul(a[2], b[0]), mul(a[0], b[2])),
        sub(mul(a[0], b[1]), mul(a[1], b[0])),
    )


def vadd(a: Vec, b: Vec) -> Vec:
    return tuple(add(x, y) for x, y in zip(a, b, strict=True))


def vsub(a: Vec, b: Vec) -> Vec:
    return tuple(sub(x, y) for x, y in zip(a, b, strict=True))


def vscale(s: Scalar, a: Vec) -> Vec:
    return tuple(mul(s, x) for x in a)


def mat_mul(A: Mat, B: Mat) -> Mat:
    cols = list(zip(*B, strict=True))
    return tuple(tuple(dot(row, col) for col in cols) for row in A)


def mat_vec(A: Mat, v: Vec) -> Vec:
    return tuple(dot(row, v) for row in A)


def transpose(A: Mat) -> Mat:
    return tuple(zip(*A, strict=True))


def ldl(entry: Any, n: int) -> tuple[list[list[Any]], list[Any]]:
    """``A = L D L^T`` of a symmetric ``n x n`` matrix, without pivoting, on any scalars.

    ``entry(i, j)`` gives ``A_ij`` for ``j <= i`` (the lower triangle: floats, NumPy
    arrays of a batch, CasADi expressions). ``D_j = A_jj - sum_k L_jk^2 D_k`` and
    ``L_ij = (A_ij - sum_k L_ik L_jk D_k) / D_j`` (Featherstone 2008, section 6.5). The
    one factorisation of the symbolic SPD solve (:func:`hsarm_core.casadi_tools.spd_solve`)
    and of the natural-frequency pivots (:func:`hsarm_core.stiffness.frequency_margins`).

    Returns
    -------
    L : list of lists
        Strictly lower entries ``L[i][j]`` (``j < i``; the rest ``None``).
    D : list
        The pivots ``D_j``.
    """
    L: list[list[Any]] = [[None] * n for _ in range(n)]
    D: list[Any] = [None] * n
    for j in range(n):
        s = entry(j, j)
        for k in range(j):
            s = s - L[j][k] * L[j][k] * D[k]
        D[j] = s
        for i in range(j + 1, n):
            t = entry(i, j)
            for k in range(j):
                t = t - L[i][k] * L[j][k] * D[k]
            L[i][j] = t / s
    return L, D


def const_mat(a: np.ndarray) -> Mat:
    """A constant NumPy matrix as a tuple-of-rows of snapped Python floats."""
    a = np.asarray(a, dtype=float)
    return tuple(tuple(snap(x) for x in row) for row in a)


def assemble(rows: Sequence[Sequence[Scalar]], like: Any = None, *, out: Any = None) -> Any:
    """Stack a matrix of scalar expressions into one array.

    NumPy scalars of shape (N,) give an array of shape (N, r, c); Python floats
    give (r, c) broadcast to N when ``like`` is a batch of size N; CasADi scalars
    give a CasADi matrix of shape (r, c). ``out``: a C-contiguous (N, r, c) array to
    fill instead of a new one (NumPy batches only).
    """
    flat = [x for row in rows for x in row]
    if any(is_casadi(x) for x in flat):
        return ca.vertcat(*[ca.horzcat(*row) for row in rows])
    n_batch = None
    for x in flat:
        if isinstance(x, np.ndarray) and x.ndim == 1:
            n_batch = x.shape[0]
            break
    if n_batch is None and isinstance(like, np.ndarray) and like.ndim >= 1:
        n_batch = like.shape[0]
    r, c = len(rows), len(rows[0])
    if n_batch is None:
        return np.array([[float(x) for x in row] for row in rows])
    # Contiguous rows first, then one transposed copy: cheaper than r*c strided writes.
    stacked = np.empty((r * c, n_batch))
    for k, x in enumerate(flat):
        stacked[k] = x
    if out is None:
        out = np.empty((n_batch, r, c))
    elif out.shape != (n_batch, r, c) or not out.flags.c_contiguous:
        raise ValueError(f"out: expected a C-contiguous array of shape {(n_batch, r, c)}")
    out.reshape(n_batch, r * c)[...] = stacked.T
    return out
