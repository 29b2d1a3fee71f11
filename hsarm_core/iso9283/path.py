"""Path accuracy and path repeatability (ISO 9283:1998, 8.2, 8.3) [iso9283]."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ModelError
from .pose import _points, length_factor

__all__ = [
    "PathStatistics",
    "corresponding_orientations",
    "corresponding_points",
    "corresponding_samples",
    "linear_test_path",
    "path_statistics",
]


def linear_test_path(test_positions: Any, points: int = 101) -> np.ndarray:
    """The straight test path on the cube's diagonal plane, P2 to P4 (ISO 9283:1998, 6.8).

    The standard's linear path lies on the diagonal plane of the test cube
    [iso9283]; this project reads it as the diagonal of that plane from P2 through P1 to
    P4 (80 % of the cube's space diagonal), sampled at ``points`` equally spaced
    commanded points (the points at which :func:`path_statistics` compares).

    Parameters
    ----------
    test_positions : ndarray, shape (5, 3) [m]
        P1 ... P5 (:func:`cube_test_positions`).
    points : int
        Number of commanded points (>= 2).

    Returns
    -------
    ndarray, shape (points, 3) [m]
    """
    P = np.asarray(test_positions, dtype=float)
    if P.shape != (5, 3) or not np.all(np.isfinite(P)):
        raise ModelError(f"test_positions: expected shape (5, 3) [m], got {P.shape}")
    if int(points) != points or points < 2:
        raise ModelError(f"points: expected an integer >= 2, got {points!r}")
    s = np.linspace(0.0, 1.0, int(points))[:, None]
    return P[1] + s * (P[3] - P[1])


def _tangents(c: np.ndarray) -> np.ndarray:
    d = np.gradient(c, axis=0)
    n = np.linalg.norm(d, axis=1, keepdims=True)
    if np.any(n == 0.0):
        raise ModelError("commanded: consecutive commanded points must differ")
    return d / n


def corresponding_points(attained: Any, commanded: Any) -> np.ndarray:
    """Points of an attained path corresponding to the commanded points (ISO 9283:1998, 8.2).

    :func:`corresponding_samples` without where they lie on the attained polyline.
    """
    return corresponding_samples(attained, commanded)[0]


def corresponding_samples(
    attained: Any, commanded: Any
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points of an attained path corresponding to the commanded points (ISO 9283:1998, 8.2).

    The standard compares a commanded and an attained path in planes normal to the
    commanded path [iso9283]: the point of attained path corresponding to commanded point
    ``c_i`` is where the attained path crosses the plane through ``c_i`` normal to the
    commanded path's tangent there. The attained path is a polyline through its samples;
    where it crosses a plane more than once, the crossing nearest ``c_i`` is taken.

    Parameters
    ----------
    attained : ndarray, shape (k, 3) [m]
        Samples of one attained path, in order (any number, any spacing).
    commanded : ndarray, shape (m, 3) [m]
        The commanded points (e.g. :func:`linear_test_path`).

    Returns
    -------
    points : ndarray, shape (m, 3) [m]
    segment : ndarray of int, shape (m,)
        The attained path's segment ``k`` (between samples ``k`` and ``k + 1``) of each
        crossing.
    fraction : ndarray, shape (m,)
        Where on the segment, 0 at sample ``k``, 1 at ``k + 1`` (what
        :func:`corresponding_orientations` interpolates with).

    Raises
    ------
    ModelError
        If the attained path does not cross the normal plane of some commanded point.
    """
    a = _points(attained, "attained")
    c = _points(commanded, "commanded")
    tan = _tangents(c)
    s = np.einsum("mkj,mj->mk", a[None, :, :] - c[:, None, :], tan)  # (m, k) signed distances
    s0, s1 = s[:, :-1], s[:, 1:]
    cross = (s0 * s1 <= 0.0) & ~((s0 == 0.0) & (s1 == 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(cross, s0 / (s0 - s1), 0.0)
    f = np.nan_to_num(f)
    pts = a[None, :-1, :] + f[..., None] * (a[None, 1:, :] - a[None, :-1, :])  # (m, k-1, 3)
    gap = np.where(cross, np.linalg.norm(pts - c[:, None, :], axis=2), np.inf)
    best = np.argmin(gap, axis=1)
    missing = np.flatnonzero(~np.isfinite(gap[np.arange(c.shape[0]), best]))
    if missing.size:
        raise ModelError(
            f"attained: the path does not cross the plane normal to the commanded path at "
            f"commanded point {int(missing[0])} (of {c.shape[0]})"
        )
    rows = np.arange(c.shape[0])
    return pts[rows, best], best, f[rows, best]


def corresponding_orientations(rotations: Any, segment: Any, fraction: Any) -> np.ndarray:
    """The attained orientations at the corresponding points (ISO 9283:1998, 8.2).

    The orientation of the attained path where it crosses a commanded point's normal
    plane: between the samples ``k`` and ``k + 1`` of the crossing
    (:func:`corresponding_samples`), ``R_k exp(f log(R_k^T R_(k+1)))``, the rotation
    interpolated at constant rate about one axis (spherical linear interpolation).

    Parameters
    ----------
    rotations : ndarray, shape (k, 3, 3) or (k, 4, 4)
        The attained orientations at the samples of the path.
    segment : ndarray of int, shape (m,)
    fraction : ndarray, shape (m,)

    Returns
    -------
    ndarray, shape (m, 3, 3)
    """
    from scipy.spatial.transform import Rotation  # local: scipy.spatial is slow to import

    R = np.asarray(rotations, dtype=float)
    if R.ndim != 3 or R.shape[1:] not in ((3, 3), (4, 4)):
        raise ModelError(f"rotations: expected shape (k, 3, 3) or (k, 4, 4), got {R.shape}")
    R = R[:, :3, :3]
    k = np.asarray(segment, dtype=int)
    f = np.asarray(fraction, dtype=float)
    if k.shape != f.shape or k.ndim != 1 or np.any(k < 0) or np.any(k + 1 >= R.shape[0]):
        raise ModelError("segment, fraction: expected matching (m,) arrays of path segments")
    r0 = Rotation.from_matrix(R[k])
    step = (r0.inv() * Rotation.from_matrix(R[k + 1])).as_rotvec()
    return (r0 * Rotation.from_rotvec(f[:, None] * step)).as_matrix()


@dataclass(frozen=True, slots=True)
class PathStatistics:
    """ISO 9283 path accuracy and path repeatability (ISO 9283:1998, 8.2, 8.3).

    Attributes
    ----------
    n : int
        Number of attained paths.
    commanded : ndarray, shape (m, 3) [m]
    barycentre : ndarray, shape (m, 3) [m]
        ``x_bar_i``: the barycentre of the n corresponding points at each commanded point.
    deviation : ndarray, shape (m,) [m]
        ``|x_bar_i - c_i|``.
    mean_distance, std_distance : ndarray, shape (m,) [m]
        ``l_bar_i`` and ``S_l_i`` of the distances ``l_ij = |x_ij - x_bar_i|``.
    repeatability_per_point : ndarray, shape (m,) [m]
        ``RT_i = l_bar_i + 3 S_l_i``.
    accuracy : float [m]
        ``AT_p = max_i |x_bar_i - c_i|``.
    repeatability : float [m]
        ``RT_p = max_i RT_i``.
    accuracy_index, repeatability_index : int
        The commanded points where the maxima occur.
    orientation_accuracy : ndarray, shape (3,) [rad] or None
        ``(AT_a, AT_b, AT_c)``: per angle, ``max_i |a_bar_i - a_ci|`` (when orientations
        were given; the angles as in :func:`~hsarm_core.iso9283.orientation_deviations`).
    orientation_repeatability : ndarray, shape (3,) [rad] or None
        ``(RT_a, RT_b, RT_c)``: per angle, ``max_i 3 S_a_i``.
    """

    n: int
    commanded: np.ndarray
    barycentre: np.ndarray
    deviation: np.ndarray
    mean_distance: np.ndarray
    std_distance: np.ndarray
    repeatability_per_point: np.ndarray
    accuracy: float
    repeatability: float
    accuracy_index: int
    repeatability_index: int
    orientation_accuracy: np.ndarray | None = None
    orientation_repeatability: np.ndarray | None = None

    def to_dict(self, unit: str = "mm") -> dict[str, Any]:
        """Plain numbers for JSON, lengths in ``'mm'`` or ``'m'``."""
        k = length_factor(unit)
        out: dict[str, Any] = {
            "n": self.n,
            "points": int(self.commanded.shape[0]),
            f"AT_{unit}": k * self.accuracy,
            f"RT_{unit}": k * self.repeatability,
            f"AT_at_{unit}": (k * self.commanded[self.accuracy_index]).tolist(),
            f"RT_at_{unit}": (k * self.commanded[self.repeatability_index]).tolist(),
        }
        if self.orientation_accuracy is not None:
            out["AT_abc_rad"] = self.orientation_accuracy.tolist()
            out["RT_abc_rad"] = self.orientation_repeatability.tolist()  # type: ignore[union-attr]
        return out


def path_statistics(
    attained: Any,
    commanded: Any,
    *,
    attained_orientations: Any = None,
    commanded_orientations: Any = None,
) -> PathStatistics:
    """Path accuracy ``AT_p`` and repeatability ``RT_p`` (ISO 9283:1998, 8.2, 8.3).

    For ``n`` attained paths sampled at points corresponding to the ``m`` commanded
    points ``c_i`` (:func:`corresponding_points`), ``x_ij`` the point of path ``j`` at
    ``c_i`` [iso9283]:

    * ``x_bar_i = (1/n) sum_j x_ij``, the barycentre path;
    * ``AT_p = max_i |x_bar_i - c_i|``;
    * ``l_ij = |x_ij - x_bar_i|``, ``l_bar_i = (1/n) sum_j l_ij``,
      ``S_l_i = sqrt(sum_j (l_ij - l_bar_i)^2 / (n - 1))``;
    * ``RT_p = max_i (l_bar_i + 3 S_l_i)``;
    * with orientations, per angle ``a`` (``b``, ``c``) of the deviation of the attained
      from the commanded orientation (:func:`~hsarm_core.iso9283.orientation_deviations`),
      ``AT_a = max_i |a_bar_i - a_ci|`` and ``RT_a = max_i 3 S_a_i``,
      ``S_a_i = sqrt(sum_j (a_ij - a_bar_i)^2 / (n - 1))``.

    Parameters
    ----------
    attained : ndarray, shape (n, m, 3) [m]
        n >= 2 attained paths at the corresponding points.
    commanded : ndarray, shape (m, 3) [m]
    attained_orientations : ndarray, shape (n, m, 3, 3), optional
        The attained orientations at the corresponding points
        (:func:`corresponding_orientations`).
    commanded_orientations : ndarray, shape (m, 3, 3) or (3, 3), optional
        The commanded orientation at each commanded point (or one for all); needed with
        ``attained_orientations``.

    Returns
    -------
    PathStatistics

    Examples
    --------
    >>> c = [[0.0, 0, 0], [1.0, 0, 0]]
    >>> paths = [[[0.0, 0, 0], [1.0, 1, 0]], [[0.0, 0, 0], [1.0, 3, 0]]]
    >>> st = path_statistics(paths, c)  # at c_2: x_bar = (1, 2, 0), l = 1, 1
    >>> st.accuracy, st.repeatability
    (2.0, 1.0)
    """
    X = np.asarray(attained, dtype=float)
    c = _points(commanded, "commanded")
    if X.ndim != 3 or X.shape[0] < 2 or X.shape[1:] != c.shape:
        raise ModelError(
            f"attained: expected shape (n, {c.shape[0]}, 3) with n >= 2 paths [m], got {X.shape}"
        )
    if not np.all(np.isfinite(X)):
        raise ModelError("attained: must be finite")
    n = X.shape[0]
    bar = X.mean(axis=0)
    dev = np.linalg.norm(bar - c, axis=1)
    lij = np.linalg.norm(X - bar[None], axis=2)  # (n, m)
    lbar = lij.mean(axis=0)
    s = np.sqrt(np.sum((lij - lbar) ** 2, axis=0) / (n - 1))
    rt = lbar + 3.0 * s
    ia, ir = int(np.argmax(dev)), int(np.argmax(rt))
    oa = orp = None
    if attained_orientations is not None:
        oa, orp = _orientation_statistics(attained_orientations, commanded_orientations, n, c)
    return PathStatistics(
        n=n,
        commanded=c,
        barycentre=bar,
        deviation=dev,
        mean_distance=lbar,
        std_distance=s,
        repeatability_per_point=rt,
        accuracy=float(dev[ia]),
        repeatability=float(rt[ir]),
        accuracy_index=ia,
        repeatability_index=ir,
        orientation_accuracy=oa,
        orientation_repeatability=orp,
    )


def _orientation_statistics(
    attained: Any, commanded: Any, n: int, c: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``(AT_a, AT_b, AT_c)`` and ``(RT_a, RT_b, RT_c)`` [rad] (:func:`path_statistics`)."""
    from .pose import orientation_deviations

    m = c.shape[0]
    Ra = np.asarray(attained, dtype=float)
    if Ra.shape != (n, m, 3, 3) or not np.all(np.isfinite(Ra)):
        raise ModelError(
            f"attained_orientations: expected shape ({n}, {m}, 3, 3), finite, got {Ra.shape}"
        )
    if commanded is None:
        raise ModelError("commanded_orientations: needed with attained_orientations")
    Rc = np.asarray(commanded, dtype=float)
    if Rc.shape == (3, 3):
        Rc = np.broadcast_to(Rc, (m, 3, 3))
    if Rc.shape != (m, 3, 3):
        raise ModelError(
            f"commanded_orientations: expected shape ({m}, 3, 3) or (3, 3), got {Rc.shape}"
        )
    dev = np.stack([orientation_deviations(Ra[:, i], Rc[i]) for i in range(m)], axis=1)
    bar = dev.mean(axis=0)  # (m, 3)
    s = dev.std(axis=0, ddof=1)
    return np.max(np.abs(bar), axis=0), np.max(3.0 * s, axis=0)
