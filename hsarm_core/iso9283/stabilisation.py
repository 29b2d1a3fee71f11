"""Position stabilisation time and overshoot (ISO 9283:1998, 7.4, 7.5) [iso9283]."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ModelError
from .pose import _point, _points, length_factor

__all__ = ["PoseStabilisation", "pose_stabilisation"]


@dataclass(frozen=True, slots=True)
class PoseStabilisation:
    """Position stabilisation time and overshoot of one approach (ISO 9283:1998, 7.4, 7.5).

    Attributes
    ----------
    stabilisation_time : float [s]
        ``settle_time - entry_time``.
    overshoot : float [m]
        Largest excursion beyond the final position along the approach direction after
        the first entry into the band (0 if none).
    entry_time : float [s]
        First instant within ``band`` of the final position.
    settle_time : float [s]
        The instant from which the position stays within the band.
    band : float [m]
    final : ndarray, shape (3,) [m]
        The final attained position the band is centred on.
    approach_direction : ndarray, shape (3,)
        Unit vector of the direction of travel into the pose.
    """

    stabilisation_time: float
    overshoot: float
    entry_time: float
    settle_time: float
    band: float
    final: np.ndarray
    approach_direction: np.ndarray

    def to_dict(self, unit: str = "mm") -> dict[str, Any]:
        """Plain numbers for JSON, lengths in ``'mm'`` or ``'m'``, times in s."""
        k = length_factor(unit)
        return {
            "stabilisation_time_s": self.stabilisation_time,
            f"overshoot_{unit}": k * self.overshoot,
            "entry_time_s": self.entry_time,
            "settle_time_s": self.settle_time,
            f"band_{unit}": k * self.band,
        }


def _inside_intervals(p: np.ndarray, centre: np.ndarray, band: float) -> np.ndarray:
    """Per segment of the polyline ``p``, the parameter interval inside the ball, shape (m-1, 2).

    Segment ``i`` is ``p_i + f (p_(i+1) - p_i)``, ``0 <= f <= 1``; the ball (convex) cuts it
    in one interval ``[lo, hi]``; ``lo > hi`` marks a segment that misses the ball.
    """
    d0 = p[:-1] - centre
    v = p[1:] - p[:-1]
    A = np.einsum("ij,ij->i", v, v)
    B = np.einsum("ij,ij->i", d0, v)
    C = np.einsum("ij,ij->i", d0, d0) - band**2
    disc = B**2 - A * C
    out = np.empty((p.shape[0] - 1, 2))
    out[:] = (1.0, 0.0)  # empty
    still = A == 0.0
    out[still & (C <= 0.0)] = (0.0, 1.0)
    moving = ~still & (disc >= 0.0)
    root = np.sqrt(np.where(moving, disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        f1 = np.where(moving, (-B - root) / np.where(moving, A, 1.0), 1.0)
        f2 = np.where(moving, (-B + root) / np.where(moving, A, 1.0), 0.0)
    lo, hi = np.maximum(f1, 0.0), np.minimum(f2, 1.0)
    out[moving] = np.stack([lo, hi], axis=1)[moving]
    return out


def pose_stabilisation(
    t: Any,
    positions: Any,
    band: float,
    *,
    final: Any = None,
    approach_direction: Any = None,
) -> PoseStabilisation:
    """Position stabilisation time and overshoot from a time series (ISO 9283:1998, 7.4, 7.5).

    With ``d(t) = |p(t) - p_f|`` the distance from the final attained position ``p_f``
    [iso9283]:

    * the stabilisation time is the time from the first instant ``d <= band`` (first
      entry into the band) until the instant from which ``d <= band`` holds for good;
    * the overshoot is the largest excursion beyond the final position after the first
      entry, measured along the approach direction ``u``:
      ``OV = max(0, max_{t >= t_entry} (p(t) - p_f) . u)``.

    Between samples the path is taken as straight (a polyline), so a pass through the
    band between two samples counts; the crossing instants are where the polyline cuts
    the sphere ``d = band``. The overshoot is the largest value at the samples (sample
    finely enough to catch the peak).

    Parameters
    ----------
    t : ndarray, shape (m,) [s]
        Strictly increasing sample times.
    positions : ndarray, shape (m, 3) [m]
        Attained positions at ``t``.
    band : float [m]
        Half-width of the band about the final position (the limit the manufacturer
        states), > 0.
    final : ndarray, shape (3,) [m], optional
        The final attained position; default the last sample.
    approach_direction : ndarray, shape (3,), optional
        Direction of travel into the pose; default from the first sample to ``final``.

    Returns
    -------
    PoseStabilisation

    Raises
    ------
    ModelError
        For bad shapes, a non-increasing time axis, or a series that ends outside the
        band (it has not stabilised: record longer).

    Examples
    --------
    >>> t = [0.0, 1.0, 2.0, 3.0, 4.0]
    >>> x = [[-2.0, 0, 0], [0.5, 0, 0], [-0.25, 0, 0], [0.05, 0, 0], [0.0, 0, 0]]
    >>> r = pose_stabilisation(t, x, band=0.1, final=[0.0, 0.0, 0.0])
    >>> round(r.entry_time, 4), round(r.settle_time, 4), r.overshoot
    (0.76, 2.5, 0.5)
    """
    tt = np.asarray(t, dtype=float)
    if tt.ndim != 1 or tt.size < 2 or not np.all(np.isfinite(tt)):
        raise ModelError(f"t: expected shape (m,) with m >= 2 finite times [s], got {tt.shape}")
    if np.any(np.diff(tt) <= 0):
        raise ModelError("t: sample times must be strictly increasing")
    p = _points(positions, "positions")
    if p.shape[0] != tt.size:
        raise ModelError(f"positions: expected shape ({tt.size}, 3) to match t, got {p.shape}")
    band = float(band)
    if not np.isfinite(band) or band <= 0:
        raise ModelError(f"band: must be > 0 [m], got {band!r}")
    pf = p[-1] if final is None else _point(final, "final")
    if approach_direction is None:
        u = pf - p[0]
        if np.linalg.norm(u) == 0.0:
            raise ModelError("approach_direction: the series starts at the final position; give it")
    else:
        u = _point(approach_direction, "approach_direction")
        if np.linalg.norm(u) == 0.0:
            raise ModelError("approach_direction: must not be the zero vector")
    u = u / np.linalg.norm(u)
    end = float(np.linalg.norm(p[-1] - pf))
    if end > band:
        raise ModelError(
            f"positions: the series ends {end:.3g} m from the final position, outside "
            f"the band of {band:.3g} m (not stabilised; record longer)"
        )
    iv = _inside_intervals(p, pf, band)
    hit = np.flatnonzero(iv[:, 0] <= iv[:, 1])
    i0 = int(hit[0])  # exists: the last segment ends inside
    dt = np.diff(tt)
    entry = float(tt[i0] + iv[i0, 0] * dt[i0])
    whole = (iv[:, 0] <= 0.0) & (iv[:, 1] >= 1.0)
    partial = np.flatnonzero(~whole)
    if partial.size == 0 or partial[-1] < i0:
        settle = entry
    else:
        j = int(partial[-1])  # its end is inside, so it is inside on [lo, 1]
        settle = float(tt[j] + iv[j, 0] * dt[j])
    entry_point = p[i0] + iv[i0, 0] * (p[i0 + 1] - p[i0])
    beyond = (np.vstack([entry_point, p[i0 + 1 :]]) - pf) @ u
    return PoseStabilisation(
        stabilisation_time=settle - entry,
        overshoot=max(0.0, float(beyond.max())),
        entry_time=entry,
        settle_time=settle,
        band=band,
        final=pf,
        approach_direction=u,
    )
