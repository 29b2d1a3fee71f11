"""The figures of one ISO 9283 test, per pose and overall, in the form a summary records."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ModelError
from .path import PathStatistics
from .pose import PoseStatistics, pose_statistics
from .sequence import PoseSequence
from .stabilisation import PoseStabilisation

__all__ = ["PoseTestResult", "pose_test_result"]


@dataclass(frozen=True, slots=True)
class PoseTestResult:
    """ISO 9283 pose (and optionally path) characteristics of one test.

    Attributes
    ----------
    names : tuple of str
        ``("P1", ..., "P5")``.
    commanded : ndarray, shape (k, 3) [m]
    statistics : tuple of PoseStatistics
        One per pose, over its measured visits (:func:`pose_statistics`).
    stabilisation : tuple of tuple of PoseStabilisation, or None
        Per pose, the approaches whose transients were recorded.
    path : PathStatistics or None
    cycles : int
    """

    names: tuple[str, ...]
    commanded: np.ndarray
    statistics: tuple[PoseStatistics, ...]
    stabilisation: tuple[tuple[PoseStabilisation, ...], ...] | None
    path: PathStatistics | None
    cycles: int

    @property
    def accuracy(self) -> float:
        """The worst pose's AP [m]."""
        return max(s.accuracy for s in self.statistics)

    @property
    def repeatability(self) -> float:
        """The worst pose's RP [m]."""
        return max(s.repeatability for s in self.statistics)

    def to_dict(self) -> dict[str, Any]:
        """The ``validation.iso9283`` record of ``summary.json`` (mm, s; unit in every key).

        Per pose: ``name``, ``position_m``, ``AP_mm``, ``RP_mm`` and, when transients were
        recorded, the mean over the recorded approaches of ``stabilisation_time_s`` and
        ``overshoot_mm`` (their maxima beside them); overall: the worst pose's ``AP_mm`` and
        ``RP_mm``, ``AT_mm`` and ``RT_mm`` (None without a path test) and ``cycles``;
        with the path test's orientations ``AT_abc_rad`` and ``RT_abc_rad``.
        """
        poses = []
        for i, (nm, st) in enumerate(zip(self.names, self.statistics, strict=True)):
            row: dict[str, Any] = {
                "name": nm,
                "position_m": self.commanded[i].tolist(),
                "AP_mm": 1e3 * st.accuracy,
                "RP_mm": 1e3 * st.repeatability,
                "stabilisation_time_s": None,
                "overshoot_mm": None,
            }
            if self.stabilisation is not None and self.stabilisation[i]:
                ts = [s.stabilisation_time for s in self.stabilisation[i]]
                ov = [1e3 * s.overshoot for s in self.stabilisation[i]]
                row.update(
                    stabilisation_time_s=float(np.mean(ts)),
                    overshoot_mm=float(np.mean(ov)),
                    stabilisation_time_max_s=float(np.max(ts)),
                    overshoot_max_mm=float(np.max(ov)),
                )
            if st.orientation_accuracy is not None:
                row["AP_abc_rad"] = st.orientation_accuracy.tolist()
                row["RP_abc_rad"] = st.orientation_repeatability.tolist()  # type: ignore[union-attr]
            poses.append(row)
        out = {
            "poses": poses,
            "AP_mm": 1e3 * self.accuracy,
            "RP_mm": 1e3 * self.repeatability,
            "AT_mm": None if self.path is None else 1e3 * self.path.accuracy,
            "RT_mm": None if self.path is None else 1e3 * self.path.repeatability,
            "cycles": self.cycles,
        }
        if self.path is not None and self.path.orientation_accuracy is not None:
            out["AT_abc_rad"] = self.path.orientation_accuracy.tolist()
            out["RT_abc_rad"] = self.path.orientation_repeatability.tolist()  # type: ignore[union-attr]
        return out


def pose_test_result(
    sequence: PoseSequence,
    attained: Any,
    *,
    stabilisation: Mapping[int, Sequence[PoseStabilisation]] | None = None,
    path: PathStatistics | None = None,
) -> PoseTestResult:
    """Collect the ISO 9283 figures of a pose test run through ``sequence``.

    Parameters
    ----------
    sequence : PoseSequence
        What was commanded (:func:`pose_test_sequence`).
    attained : ndarray, shape (R, 3) [m] or (R, 4, 4)
        The attained positions (or poses, for the orientation figures) of the measured
        rows, in sequence order (R = ``sequence.measured.sum()``), or of every row
        (R = ``len(sequence)``; the unmeasured ones are ignored).
    stabilisation : mapping of pose index to PoseStabilisation sequence, optional
        Transients recorded for some approaches (:func:`pose_stabilisation`).
    path : PathStatistics, optional
        The path test's result (:func:`path_statistics`).

    Returns
    -------
    PoseTestResult
    """
    A = np.asarray(attained, dtype=float)
    n_meas, n_all = int(sequence.measured.sum()), len(sequence)
    if (
        A.ndim not in (2, 3)
        or A.shape[0] not in (n_meas, n_all)
        or A.shape[1:] not in ((3,), (4, 4))
    ):
        raise ModelError(
            f"attained: expected shape ({n_meas}, 3) or ({n_meas}, 4, 4) (the measured rows), "
            f"or {n_all} rows (every row), got {A.shape}"
        )
    if A.shape[0] == n_all and n_all != n_meas:
        A = A[sequence.measured]
    meas_rows = np.flatnonzero(sequence.measured)
    k = len(sequence.names)
    stats = []
    commanded = np.empty((k, 3))
    for i in range(k):
        sel = np.flatnonzero(sequence.pose_index[meas_rows] == i)
        cmd = sequence.poses[meas_rows[sel[0]]]
        commanded[i] = cmd[:3, 3]
        stats.append(pose_statistics(A[sel], cmd if A.ndim == 3 else cmd[:3, 3]))
    stab = None
    if stabilisation is not None:
        for key in stabilisation:
            if not 0 <= int(key) < k:
                raise ModelError(f"stabilisation: pose index expected in 0 .. {k - 1}, got {key!r}")
        stab = tuple(tuple(stabilisation.get(i, ())) for i in range(k))
    return PoseTestResult(sequence.names, commanded, tuple(stats), stab, path, sequence.cycles)
