"""Batches with one error source on, or all: the building block of the error budget.

:data:`SOURCES` lists each error source of the simulation (:mod:`hsarm_core.simulate.
sources`, plus the knobs :class:`~hsarm_core.simulate.SimulationConfig` always had) with
its nominal parameters and where they come from; :func:`source_batch` runs a repeated
move with exactly one source on (the others off, :func:`all_off`), with every source on
(``'all'``) or with none (``None``), and returns the attained end positions, both as an
external instrument sees the tool (the true link angles through the arm's kinematics) and
as the source's own method saw it (its motor-side sensors through the forward kinematics,
docs/source.md §6.1). :func:`hsarm_core.iso9283.pose_statistics` turns them into AP and RP
(:meth:`SourceBatch.statistics`).

Two kinds of source:

* **random** ones draw a new realisation every run (friction variation, start offset,
  hysteresis start state, sensor noise): alone, they give RP > 0;
* **systematic** ones are the same in every run of one robot (quantisation, the
  efficiency map, the sensors' accuracy class, the homing offset): alone, the runs are identical (RP = 0)
  and they move AP only; with the random ones they also change RP.

With every source off the simulation is deterministic: identical end positions, RP = 0.

**Servo settling.** With ``settle_band`` the pose is read at the ISO 9283 stabilisation
instant (the moment from which the tool stays within the band of its final position,
:func:`hsarm_core.iso9283.pose_stabilisation`) instead of at the end of the fixed hold;
the settling time after the end of the commanded motion is reported per run. The hold
(``config.hold_time``) must be long enough for the tool to settle.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from ..control import PIDGains
from ..errors import ModelError
from ..iso9283 import (
    ISO_PATH_CYCLES,
    PoseStabilisation,
    PoseStatistics,
    pose_stabilisation,
    pose_statistics,
)
from ..kinematics import forward_kinematics
from .config import SimulationConfig
from .sources import ErrorSources

if TYPE_CHECKING:  # the runs load on first use (scipy.interpolate): SOURCES stays light
    from ..trajectory import Trajectory
    from .result import SimulationResult

__all__ = [
    "SOURCES",
    "SOURCE_NAMES",
    "SYSTEMATIC_CYCLES",
    "AttainedPose",
    "EndReading",
    "ErrorSource",
    "SourceBatch",
    "accuracy_runs",
    "all_off",
    "error_budget_batches",
    "source_batch",
    "source_config",
]


def _friction_variation(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(friction_variation=min(0.1 * s, 0.95))


def _start_offset(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(start_offset_counts=2.0 * s)


def _quantization(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(quantization=True)


def _hysteresis(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(errors=cfg.errors.replace(hysteresis=True, hysteresis_scale=float(s)))


def _efficiency_map(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(errors=cfg.errors.replace(drive_loss="efficiency"))


def _sensor_accuracy(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(
        errors=cfg.errors.replace(resolver_error_arcmin=8.0 * s, encoder_error_counts=0.5 * s)
    )


def _sensor_noise(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(errors=cfg.errors.replace(sensor_noise_counts=0.5 * s))


def _homing(cfg: SimulationConfig, s: float) -> SimulationConfig:
    return cfg.replace(errors=cfg.errors.replace(homing_repeatability=3e-5 * s))


@dataclass(frozen=True, slots=True)
class ErrorSource:
    """One error source of the budget: how to switch it on, its nominal parameters, their origin.

    Attributes
    ----------
    name : str
    kind : {'random', 'systematic'}
        Random sources draw per run (RP > 0 alone); systematic ones are the robot's
        (AP only alone).
    description : str
    parameters : dict
        The nominal parameters, unit in the key (what ``scale = 1`` sets).
    reference : str
        Where the values come from; ``estimate:`` where they are estimates.
    scalable : bool
        Whether ``scale`` multiplies the parameters (False: an on/off model).
    apply : callable
        ``apply(config, scale) -> config`` with the source on.
    """

    name: str
    kind: Literal["random", "systematic"]
    description: str
    parameters: dict[str, Any]
    reference: str
    scalable: bool
    apply: Callable[[SimulationConfig, float], SimulationConfig]


#: The error sources of the simulation, in the order of the budget table.
SOURCES: tuple[ErrorSource, ...] = (
    ErrorSource(
        "friction_variation",
        "random",
        "drive friction scaled per run and joint by a factor uniform in [1 - v, 1 + v]",
        {"friction_variation": 0.1},
        "estimate: +/-10 % run-to-run change of the drive losses (grease temperature, "
        "wear) [hsarm-estimates]",
        True,
        _friction_variation,
    ),
    ErrorSource(
        "start_offset",
        "random",
        "start position offset per run and joint, uniform within +/-s sensor counts (the "
        "previous cycle's settling error)",
        {"start_offset_counts": 2.0},
        "estimate: the end-of-move error of the previous cycle, a few counts",
        True,
        _start_offset,
    ),
    ErrorSource(
        "quantization",
        "systematic",
        "resolver / encoder counts and 12-bit D/A codes",
        {"resolver_counts_per_rev": 16384, "encoder_counts_per_rev": 4000, "dac_bits": 12},
        "[thesis], docs/source.md §7 (the x4 encoder decoding is an estimate)",
        False,
        _quantization,
    ),
    ErrorSource(
        "hysteresis",
        "random",
        "harmonic-drive hysteresis and lost motion: one Maxwell-slip element per drive "
        "(slip torque T(theta_h / 2), stick range = lost motion), its start state uniform "
        "in [-H, H] per run (unknown load history)",
        {"hysteresis_loss_arcmin": "catalogue", "lost_motion_arcmin": "catalogue"},
        "[hd-csf-catalogue] fields hysteresis_loss_arcmin, lost_motion_arcmin (about "
        "1 arcmin: estimate, [hsarm-estimates]); model [tjahjowidodo2013]",
        True,
        _hysteresis,
    ),
    ErrorSource(
        "efficiency_map",
        "systematic",
        "the drive loss from the catalogue efficiency map (speed, torque, 25 C) instead "
        "of the no-load + load-loss friction law",
        {"drive_temperature_c": 25.0},
        "[hd-csf-catalogue] torque factor, [metzger2015] rated efficiency (estimate for "
        "the CSF); speed and temperature slopes are estimates",
        False,
        _efficiency_map,
    ),
    ErrorSource(
        "sensor_accuracy",
        "systematic",
        "accuracy class of the motor-shaft sensors: a periodic reading error, resolvers "
        "2 cycles per revolution, encoders one per line, phase per robot",
        {"resolver_error_arcmin": 8.0, "encoder_error_counts": 0.5},
        "estimate: brushless-servo resolvers are sold in classes of about +/-4 to "
        "+/-10 arcmin; an encoder's line-division error about half a count",
        True,
        _sensor_accuracy,
    ),
    ErrorSource(
        "sensor_noise",
        "random",
        "white Gaussian reading noise per servo period",
        {"sensor_noise_counts": 0.5},
        "estimate: the source saw amplifier noise on its counter signals "
        "(docs/source.md §6.5) but gives no size",
        True,
        _sensor_noise,
    ),
    ErrorSource(
        "homing",
        "systematic",
        "joint zero offset of the one homing on limit micro-switches before the test "
        "(the same in every run of one robot), N(0, sigma^2)",
        {"homing_repeatability_rad": 3e-5},
        "estimate: a precision micro-switch repeats to about 1-2 um of plunger travel, "
        "on a cam of about 50 mm radius at the joint (docs/source.md §6.5: the switches' "
        "repeatability limits the calibration)",
        True,
        _homing,
    ),
)
#: The names of :data:`SOURCES`.
SOURCE_NAMES: tuple[str, ...] = tuple(s.name for s in SOURCES)
_BY_NAME = {s.name: s for s in SOURCES}


def all_off(config: SimulationConfig | None = None) -> SimulationConfig:
    """``config`` with every error source off: no quantisation, friction variation, start
    offset, calibration error or :class:`ErrorSources` (the drive model itself, friction
    and saturation included, stays as configured)."""
    cfg = SimulationConfig() if config is None else config
    return cfg.replace(
        quantization=False,
        friction_variation=0.0,
        start_offset_counts=0.0,
        link_length_error=0.0,
        errors=ErrorSources(),
    )


def source_config(
    source: str | None, config: SimulationConfig | None = None, *, scale: float = 1.0
) -> SimulationConfig:
    """The configuration with exactly one source on (``'all'``: every one; ``None``: none).

    Parameters
    ----------
    source : str or None
        A name of :data:`SOURCE_NAMES`, ``'all'`` or ``None``.
    config : SimulationConfig, optional
        The base (its sources are switched off first, :func:`all_off`).
    scale : float
        Factor on the source's nominal parameters (> 0; see :attr:`ErrorSource.scalable`).
    """
    if not (isinstance(scale, int | float) and scale > 0):
        raise ModelError(f"scale: must be > 0, got {scale!r}")
    cfg = all_off(config)
    if source is None:
        return cfg
    if source == "all":
        for s in SOURCES:
            cfg = s.apply(cfg, scale)
        return cfg
    if source not in _BY_NAME:
        raise ModelError(
            f"source: expected one of {', '.join(map(repr, SOURCE_NAMES))}, 'all' or None, "
            f"got {source!r}"
        )
    return _BY_NAME[source].apply(cfg, scale)


@dataclass(frozen=True, slots=True)
class AttainedPose:
    """The pose of one run where it was read.

    Attributes
    ----------
    position : ndarray, shape (3,) [m]
        The tool as an external instrument sees it (true link angles).
    sensor_position : ndarray, shape (3,) [m]
        The tool as the source's method saw it: the forward kinematics of the measured
        (motor-side) angles.
    read_time : float [s]
    settling_time : float [s]
        Time from the end of the commanded motion to the reading (NaN at a fixed hold).
    stabilisation_time : float [s]
        ISO 9283 position stabilisation time (NaN at a fixed hold).
    stabilisation : PoseStabilisation or None
        The whole ISO 9283 stabilisation record, overshoot included (None at a fixed hold).
    unsettled_sensor_position : ndarray, shape (3,) [m] or None
        The sensor-based position at the end of the commanded motion (what a reading
        without waiting would see; :attr:`EndReading.unsettled`).
    """

    position: np.ndarray
    sensor_position: np.ndarray
    read_time: float
    settling_time: float
    stabilisation_time: float
    stabilisation: PoseStabilisation | None = None
    unsettled_sensor_position: np.ndarray | None = None


@dataclass(frozen=True, slots=True)
class EndReading:
    """Reads the pose of a run (a picklable ``reduce`` for :func:`simulate_batch`).

    ``band=None``: at the last sample (the end of the fixed hold); else at the ISO 9283
    stabilisation instant for this band [m] (module notes). ``unsettled``: also the
    sensor-based position at the end of the commanded motion.
    """

    band: float | None = None
    unsettled: bool = False

    def __call__(self, res: SimulationResult) -> AttainedPose:
        end_of_motion = res.duration - res.config.hold_time
        tool = (
            res.tool_pose[:, :3, 3]
            if res.tool_pose is not None
            else forward_kinematics(res.kinematic_arm, res.q)[:, :3, 3]
        )
        if self.band is None:
            k = -1
            settle = stab = float("nan")
            st = None
        else:
            after = np.flatnonzero(res.t >= end_of_motion - 1e-12)
            k0 = int(after[0]) if after.size else 0
            p = tool[k0:]
            d = res.tool_des_end - p[0]
            st = pose_stabilisation(
                res.t[k0:], p, self.band, approach_direction=d if np.any(d) else None
            )
            k = k0 + int(np.searchsorted(res.t[k0:], st.settle_time - 1e-12))
            k = min(k, res.t.size - 1)
            settle = float(res.t[k] - end_of_motion)
            stab = st.stabilisation_time
        pos = tool[k].copy()
        if self.unsettled:
            k1 = int(np.searchsorted(res.t, end_of_motion - 1e-12))
            k1 = min(k1, res.t.size - 1)
            sp = forward_kinematics(res.arm, res.q_meas[[k, k1]])[:, :3, 3]
            spos, unsettled = sp[0], sp[1]
        else:
            spos, unsettled = forward_kinematics(res.arm, res.q_meas[k])[:3, 3], None
        return AttainedPose(pos, spos, float(res.t[k]), settle, stab, st, unsettled)


@dataclass(frozen=True, slots=True)
class SourceBatch:
    """The attained end positions of a repeated move with one source on (or all, or none).

    Attributes
    ----------
    source : str or None
    scale : float
    commanded : ndarray, shape (3,) [m]
        The commanded end position (nominal kinematics).
    positions : ndarray, shape (runs, 3) [m]
        External measurement (:attr:`AttainedPose.position`).
    sensor_positions : ndarray, shape (runs, 3) [m]
        The source's sensor-based measurement.
    settling_times : ndarray, shape (runs,) [s]
        NaN at a fixed hold.
    config : SimulationConfig
    """

    source: str | None
    scale: float
    commanded: np.ndarray
    positions: np.ndarray
    sensor_positions: np.ndarray
    settling_times: np.ndarray
    config: SimulationConfig

    def statistics(self) -> PoseStatistics:
        """ISO 9283 AP and RP of the external measurement."""
        return pose_statistics(self.positions, self.commanded)

    def sensor_statistics(self) -> PoseStatistics:
        """AP and RP as the source's own sensors saw them."""
        return pose_statistics(self.sensor_positions, self.commanded)


def source_batch(
    arm: Any,
    hardware: Sequence[Any],
    trajectory: Trajectory,
    source: str | None,
    *,
    config: SimulationConfig | None = None,
    gains: PIDGains | None = None,
    runs: int = 30,
    scale: float = 1.0,
    settle_band: float | None = None,
    map_fn: Callable[..., Iterable[Any]] = map,
) -> SourceBatch:
    """``runs`` repetitions of a move with exactly one source on (:func:`source_config`).

    Parameters
    ----------
    arm, hardware, trajectory, gains
        As :func:`~hsarm_core.simulate.simulate_batch`.
    source : str or None
        A name of :data:`SOURCE_NAMES`, ``'all'`` or ``None`` (every source off).
    config : SimulationConfig, optional
        The base settings (hold time, payload, seeds, drive model); its own sources are
        switched off first.
    runs : int
        Repetitions (ISO 9283: 30), each with its own seed.
    scale : float
        Factor on the source's nominal parameters.
    settle_band : float [m], optional
        Read the pose at the ISO 9283 stabilisation instant for this band (module notes).
    map_fn : callable
        ``map``-like executor.

    Returns
    -------
    SourceBatch
    """
    from .run import simulate_batch

    cfg = source_config(source, config, scale=scale)
    reads = simulate_batch(
        arm,
        hardware,
        trajectory,
        gains,
        cfg,
        runs=runs,
        map_fn=map_fn,
        reduce=EndReading(settle_band),
    )
    commanded = forward_kinematics(arm, trajectory.q_end)[:3, 3]
    return SourceBatch(
        source=source,
        scale=float(scale),
        commanded=commanded,
        positions=np.array([r.position for r in reads]),
        sensor_positions=np.array([r.sensor_position for r in reads]),
        settling_times=np.array([r.settling_time for r in reads]),
        config=cfg,
    )


def error_budget_batches(
    arm: Any,
    hardware: Sequence[Any],
    trajectory: Trajectory,
    *,
    sources: Sequence[str] = SOURCE_NAMES,
    config: SimulationConfig | None = None,
    gains: PIDGains | None = None,
    runs: int = 30,
    scale: float = 1.0,
    settle_band: float | None = None,
    map_fn: Callable[..., Iterable[Any]] = map,
) -> dict[str, SourceBatch]:
    """One :func:`source_batch` per source alone, plus ``'all'`` and ``'none'``.

    Returns
    -------
    dict of str to SourceBatch
        Keyed by source name, ``'all'`` (every source on) and ``'none'`` (every source
        off, the deterministic reference: RP = 0).
    """
    out: dict[str, SourceBatch] = {}
    for name in (*sources, "all", None):
        out["none" if name is None else name] = source_batch(
            arm,
            hardware,
            trajectory,
            name,
            config=config,
            gains=gains,
            runs=runs,
            scale=scale,
            settle_band=settle_band,
            map_fn=map_fn,
        )
    return out


#: Cycles of a systematic source alone in the error budget: alone it is deterministic, so
#: two identical cycles show RP = 0 (the random sources need the budget's cycles).
SYSTEMATIC_CYCLES = 2


def accuracy_runs(
    cycles: int, n_speeds: int, budget_cycles: int | None, sources: Sequence[str] = SOURCE_NAMES
) -> int:
    """The closed-loop runs of the ``iso9283`` accuracy method
    (:func:`hsarm_core.validate.iso9283_accuracy`): the pose tests (5 poses per cycle,
    every speed), the path test (ISO 9283: 10 cycles) and the error budget: a random
    source alone with ``budget_cycles``, a systematic one with 2, and the ``all`` row
    unless ``sources`` is every source (then it is the pose test itself). Here, light to
    import, for a study's size estimate."""
    runs = 5 * cycles * n_speeds + ISO_PATH_CYCLES
    if budget_cycles is not None:
        for src in SOURCES:
            runs += 5 * (SYSTEMATIC_CYCLES if src.kind == "systematic" else budget_cycles)
        if set(sources) != set(SOURCE_NAMES):  # else the 'all' row is the pose test
            runs += 5 * budget_cycles
    return runs
