"""Pose accuracy and pose repeatability after ISO 9283 (ISO 9283:1998, 7.2) [iso9283].

A robot is sent ``n`` times (30 in the standard) to the same commanded pose; the attained
positions ``p_j`` are measured. Then

* barycentre ``p_bar = (1/n) sum p_j``;
* pose accuracy ``AP = |p_bar - p_c|`` (and per axis ``AP_x = x_bar - x_c``, ...);
* ``l_j = |p_j - p_bar|``, ``l_bar = (1/n) sum l_j``,
  ``S_l = sqrt(sum (l_j - l_bar)^2 / (n - 1))``;
* pose repeatability ``RP = l_bar + 3 S_l`` (the radius of a sphere about the barycentre);
* orientation: for each angle ``a`` (``b``, ``c``) of the attained orientations,
  ``AP_a = a_bar - a_c`` and the repeatability ``+/- 3 S_a``,
  ``S_a = sqrt(sum (a_j - a_bar)^2 / (n - 1))``.

The orientation angles here are the components of the rotation vector of
``R_j R_c^T``, the small rotation from the commanded to the attained orientation about the
base frame's x, y and z axes; for the deviations of a pose test (micro- to milliradians)
they equal the differences of the standard's angles about those axes to second order.

Units: positions in metres, angles in radians (convert to mm at the edge).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ModelError

__all__ = [
    "PoseStatistics",
    "barycentre",
    "distance_statistics",
    "orientation_deviations",
    "pose_accuracy",
    "pose_repeatability",
    "pose_statistics",
]


def _points(points: Any, field: str = "points") -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape[0] < 2:
        raise ModelError(f"{field}: expected shape (n, 3) with n >= 2 [m], got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ModelError(f"{field}: must be finite")
    return p


def _point(point: Any, field: str) -> np.ndarray:
    p = np.asarray(point, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ModelError(f"{field}: expected 3 finite numbers [m], got {np.shape(point)}")
    return p


def barycentre(points: Any) -> np.ndarray:
    """``p_bar = (1/n) sum p_j`` of the attained positions [m], shape (3,).

    Parameters
    ----------
    points : ndarray, shape (n, 3) [m]
    """
    return _points(points).mean(axis=0)


def pose_accuracy(points: Any, commanded: Any) -> float:
    """ISO 9283 pose accuracy ``AP = |p_bar - p_c|`` [m].

    Parameters
    ----------
    points : ndarray, shape (n, 3) [m]
        Attained positions.
    commanded : ndarray, shape (3,) [m]

    Examples
    --------
    >>> pose_accuracy([[0, 0, 0], [2, 0, 0]], [1, 0, 1])  # barycentre (1, 0, 0)
    1.0
    """
    return float(np.linalg.norm(barycentre(points) - _point(commanded, "commanded")))


def distance_statistics(points: Any) -> tuple[np.ndarray, float, float]:
    """``(l_j, l_bar, S_l)``: distances to the barycentre [m], their mean and sample deviation."""
    p = _points(points)
    lj = np.linalg.norm(p - p.mean(axis=0), axis=1)
    lbar = float(lj.mean())
    s = float(np.sqrt(np.sum((lj - lbar) ** 2) / (lj.size - 1)))
    return lj, lbar, s


def pose_repeatability(points: Any) -> float:
    """ISO 9283 pose repeatability ``RP = l_bar + 3 S_l`` [m].

    Examples
    --------
    >>> pose_repeatability([[0, 0, 0], [1, 0, 0], [5, 0, 0]])  # l = 2, 1, 3: 2 + 3 x 1
    5.0
    """
    _, lbar, s = distance_statistics(points)
    return lbar + 3.0 * s


def orientation_deviations(attained: Any, commanded: Any) -> np.ndarray:
    """Small rotations from the commanded to each attained orientation [rad], shape (n, 3).

    The rotation vector of ``R_j R_c^T`` (about the base frame's x, y, z axes), see the
    module notes.

    Parameters
    ----------
    attained : ndarray, shape (n, 3, 3) or (n, 4, 4)
    commanded : ndarray, shape (3, 3) or (4, 4)
    """
    Ra = np.asarray(attained, dtype=float)
    Rc = np.asarray(commanded, dtype=float)
    if Ra.ndim != 3 or Ra.shape[1:] not in ((3, 3), (4, 4)):
        raise ModelError(f"attained: expected shape (n, 3, 3) or (n, 4, 4), got {Ra.shape}")
    if Rc.shape not in ((3, 3), (4, 4)):
        raise ModelError(f"commanded: expected shape (3, 3) or (4, 4), got {Rc.shape}")
    Ra, Rc = Ra[:, :3, :3], Rc[:3, :3]
    from scipy.spatial.transform import Rotation  # local: scipy.spatial costs 0.5 s at import

    return Rotation.from_matrix(Ra @ Rc.T).as_rotvec()


@dataclass(frozen=True, slots=True)
class PoseStatistics:
    """ISO 9283 pose accuracy and repeatability of one commanded pose.

    Attributes
    ----------
    n : int
        Number of attained poses.
    commanded : ndarray, shape (3,) [m]
    barycentre : ndarray, shape (3,) [m]
    accuracy : float [m]
        ``AP = |p_bar - p_c|``.
    accuracy_xyz : ndarray, shape (3,) [m]
        ``(AP_x, AP_y, AP_z) = p_bar - p_c``.
    distances : ndarray, shape (n,) [m]
        ``l_j``.
    mean_distance, std_distance : float [m]
        ``l_bar`` and ``S_l``.
    repeatability : float [m]
        ``RP = l_bar + 3 S_l``.
    orientation_accuracy : ndarray, shape (3,) [rad] or None
        ``(AP_a, AP_b, AP_c)``, when orientations were given.
    orientation_repeatability : ndarray, shape (3,) [rad] or None
        ``(3 S_a, 3 S_b, 3 S_c)``: the repeatability is ``+/-`` these.
    """

    n: int
    commanded: np.ndarray
    barycentre: np.ndarray
    accuracy: float
    accuracy_xyz: np.ndarray
    distances: np.ndarray
    mean_distance: float
    std_distance: float
    repeatability: float
    orientation_accuracy: np.ndarray | None = None
    orientation_repeatability: np.ndarray | None = None

    def to_dict(self, unit: str = "mm") -> dict[str, Any]:
        """Plain numbers for JSON, lengths in ``'mm'`` or ``'m'``, angles in rad."""
        k = length_factor(unit)
        out: dict[str, Any] = {
            "n": self.n,
            f"commanded_{unit}": (k * self.commanded).tolist(),
            f"barycentre_{unit}": (k * self.barycentre).tolist(),
            f"AP_{unit}": k * self.accuracy,
            f"AP_xyz_{unit}": (k * self.accuracy_xyz).tolist(),
            f"l_bar_{unit}": k * self.mean_distance,
            f"S_l_{unit}": k * self.std_distance,
            f"RP_{unit}": k * self.repeatability,
        }
        if self.orientation_accuracy is not None:
            out["AP_abc_rad"] = self.orientation_accuracy.tolist()
            out["RP_abc_rad"] = self.orientation_repeatability.tolist()  # type: ignore[union-attr]
        return out


def length_factor(unit: str) -> float:
    """Metres to ``unit`` for the ``to_dict`` of the ISO 9283 results: ``'mm'`` or ``'m'``."""
    if unit not in ("mm", "m"):
        raise ModelError(f"unit: expected 'mm' or 'm', got {unit!r}")
    return 1e3 if unit == "mm" else 1.0


def pose_statistics(attained: Any, commanded: Any) -> PoseStatistics:
    """ISO 9283 accuracy and repeatability from attained poses or positions.

    Parameters
    ----------
    attained : ndarray, shape (n, 3) [m] or (n, 4, 4)
        Attained positions, or homogeneous poses (then the orientation statistics too).
    commanded : ndarray, shape (3,) [m] or (4, 4)
        The commanded position or pose (a pose is needed for orientation statistics).

    Returns
    -------
    PoseStatistics
    """
    A = np.asarray(attained, dtype=float)
    C = np.asarray(commanded, dtype=float)
    poses = A.ndim == 3
    if poses:
        if A.shape[1:] != (4, 4):
            raise ModelError(f"attained: expected shape (n, 3) or (n, 4, 4), got {A.shape}")
        if C.shape != (4, 4):
            raise ModelError(
                f"commanded: expected a (4, 4) pose with attained poses, got {C.shape}"
            )
        pts, pc = A[:, :3, 3], C[:3, 3]
    else:
        pts, pc = A, (C[:3, 3] if C.shape == (4, 4) else C)
    pts = _points(pts, "attained")
    pc = _point(pc, "commanded")
    bar = pts.mean(axis=0)
    lj, lbar, s = distance_statistics(pts)
    oa = orp = None
    if poses:
        dev = orientation_deviations(A, C)
        oa = dev.mean(axis=0)
        orp = 3.0 * dev.std(axis=0, ddof=1)
    return PoseStatistics(
        n=int(pts.shape[0]),
        commanded=pc,
        barycentre=bar,
        accuracy=float(np.linalg.norm(bar - pc)),
        accuracy_xyz=bar - pc,
        distances=lj,
        mean_distance=lbar,
        std_distance=s,
        repeatability=lbar + 3.0 * s,
        orientation_accuracy=oa,
        orientation_repeatability=orp,
    )
