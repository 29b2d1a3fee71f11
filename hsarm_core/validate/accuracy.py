"""Accuracy and repeatability as ISO 9283 prescribes, the error budget, kinematic calibration.

The ``iso9283`` accuracy method of :func:`hsarm_core.validate.validate_design`
(:class:`AccuracyTest` says how):

* **pose test** (ISO 9283:1998, 6.8-7.5 [iso9283]): the largest test cube about a centre
  (:func:`hsarm_core.iso9283.largest_workspace_cube`), its poses P1 ... P5 on one IK
  branch (:func:`hsarm_core.iso9283.cube_configurations`), ``cycles`` cycles visiting them
  in order. Every pose is always reached by the same move, the minimum-time cubic from its
  predecessor (:func:`hsarm_core.validate.make_move`), so from one direction; each measured
  visit is one closed-loop run of that move at the rated payload (the ``cycles`` visits of
  a pose are a :func:`hsarm_core.simulate.simulate_batch` of ``cycles`` runs, each with
  its own draw of the random error sources; the start offset stands for the previous
  cycle's settling error). The pose is read at the ISO 9283 stabilisation instant for the
  band ``settle_band`` (:class:`hsarm_core.simulate.budget.EndReading`), whose
  stabilisation time and overshoot are recorded. At every speed fraction of ``speeds``
  (100 % and 50 %). AP and RP per pose (:func:`hsarm_core.iso9283.pose_test_result`),
  both as an external instrument sees the tool and as the source's own motor-side
  sensors saw it (docs/source.md §6.1: the **source method**);
* **error budget**: the same pose test at the first speed, once per error source alone
  and once with all on (:func:`hsarm_core.simulate.budget.source_config`,
  :data:`~hsarm_core.simulate.budget.SOURCES` with their parameters and references):
  a random source alone with ``budget_cycles`` cycles; a systematic one alone with two
  (alone it is deterministic: every cycle identical, RP = 0 exactly, AP from any one);
  the ``all`` row is the pose test itself (``cycles`` cycles) when it runs every source.
  Every run of the method goes through one compiled plant
  (:attr:`~hsarm_core.simulate.ErrorSources.superset`);
* **kinematic calibration** (:mod:`hsarm_core.calibration`): one arm built to a
  tolerance class (:func:`~hsarm_core.calibration.sample_built_arms`) measured at
  ``calibration_poses`` random configurations with measurement noise, identified by
  :func:`~hsarm_core.calibration.calibrate`, AP before and after on as many other
  configurations; beside it the AP distribution of :data:`BUILT_ARMS` uncalibrated arms
  of the class at the test poses (:func:`~hsarm_core.calibration.tolerance_monte_carlo`).

Units: SI inside; mm in :meth:`AccuracyResult.to_dict`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..arm import Arm
from ..control import PIDGains
from ..errors import ModelError
from ..iso9283 import (
    ISO_PATH_CYCLES,
    PathStatistics,
    PoseStatistics,
    PoseTestResult,
    corresponding_orientations,
    corresponding_samples,
    cube_configurations,
    largest_workspace_cube,
    linear_test_path,
    path_statistics,
    pose_statistics,
    pose_test_result,
    pose_test_sequence,
)
from ..kinematics import forward_kinematics
from ..simulate import SimulationConfig, SimulationResult, simulate_batch
from ..simulate.budget import (
    SOURCE_NAMES,
    SOURCES,
    SYSTEMATIC_CYCLES,
    EndReading,
    accuracy_runs,
    all_off,
)
from .moves import make_move
from .reference import SOURCE_ACCURACY_MM, SOURCE_REPEATABILITY_MM, SOURCE_TEST_POINT

__all__ = [
    "AccuracyResult",
    "AccuracyTest",
    "CalibrationTest",
    "accuracy_runs",
    "iso9283_accuracy",
]


@dataclass(frozen=True, slots=True)
class CalibrationTest:
    """The simulated calibration of one built arm (module notes).

    Attributes
    ----------
    length_tolerance : float [m]
        +- tolerance of every DH length and the tool point (3 sigma, normal).
    offset_tolerance : float [rad]
        +- tolerance of every joint zero offset (the home position).
    measurement_noise : float [m]
        Standard deviation per axis of the external measurement.
    poses : int
        Identification configurations (as many again for the validation).
    """

    length_tolerance: float = 1e-4
    offset_tolerance: float = math.radians(0.05)
    measurement_noise: float = 1e-5
    poses: int = 30

    def __post_init__(self) -> None:
        for nm in ("length_tolerance", "offset_tolerance", "measurement_noise"):
            v = getattr(self, nm)
            if not (isinstance(v, int | float) and math.isfinite(v) and v >= 0):
                raise ModelError(f"calibration.{nm}: must be >= 0, got {v!r}")
        if isinstance(self.poses, bool) or not isinstance(self.poses, int) or self.poses < 10:
            raise ModelError(f"calibration.poses: expected an integer >= 10, got {self.poses!r}")


@dataclass(frozen=True, slots=True)
class AccuracyTest:
    """How the ``iso9283`` accuracy method tests a design (module notes).

    Attributes
    ----------
    sources : tuple of str
        The error sources on in the pose test (names of
        :data:`~hsarm_core.simulate.budget.SOURCE_NAMES`; empty: every source off, a
        deterministic run, RP = 0).
    cycles : int
        Cycles of the pose test (ISO 9283: 30).
    speeds : tuple of float
        Fractions of the rated speed (ISO 9283: 1.0 and 0.5).
    centre : ndarray, shape (3,) [m] or None
        Centre of the test cube; default the source's test point
        (:data:`~hsarm_core.validate.SOURCE_TEST_POINT`).
    settle_band : float [m]
        Band of the ISO 9283 stabilisation criterion at which the pose is read.
    budget_cycles : int or None
        Cycles per source of the error budget (None: no budget).
    calibration : CalibrationTest or None
    """

    sources: tuple[str, ...] = SOURCE_NAMES
    cycles: int = 30
    speeds: tuple[float, ...] = (1.0, 0.5)
    centre: Any = None
    settle_band: float = 1e-5
    budget_cycles: int | None = 10
    calibration: CalibrationTest | None = field(default_factory=CalibrationTest)

    def __post_init__(self) -> None:
        bad = [s for s in self.sources if s not in SOURCE_NAMES]
        if bad:
            raise ModelError(
                f"accuracy.error_sources: expected names of {', '.join(SOURCE_NAMES)}, "
                f"got {bad[0]!r}"
            )
        for nm in ("cycles", "budget_cycles"):
            v = getattr(self, nm)
            if v is None and nm == "budget_cycles":
                continue
            if isinstance(v, bool) or not isinstance(v, int) or v < 2:
                raise ModelError(f"accuracy.{nm}: expected an integer >= 2, got {v!r}")
        if not self.speeds or not all(0.0 < float(f) <= 1.0 for f in self.speeds):
            raise ModelError(f"accuracy.speeds: expected fractions 0 < f <= 1, got {self.speeds!r}")
        if not (math.isfinite(self.settle_band) and self.settle_band > 0):
            raise ModelError(f"accuracy.settle_band: must be > 0 [m], got {self.settle_band!r}")
        c = SOURCE_TEST_POINT if self.centre is None else self.centre
        c = np.asarray(c, dtype=float)
        if c.shape != (3,) or not np.all(np.isfinite(c)):
            raise ModelError(
                f"accuracy.centre: expected 3 finite coordinates [m], got {self.centre!r}"
            )
        object.__setattr__(self, "centre", c)
        object.__setattr__(self, "speeds", tuple(float(f) for f in self.speeds))
        object.__setattr__(self, "sources", tuple(self.sources))

    @property
    def closed_loop_runs(self) -> int:
        """The closed-loop runs :func:`iso9283_accuracy` simulates (module notes)."""
        return accuracy_runs(self.cycles, len(self.speeds), self.budget_cycles, self.sources)


@dataclass(frozen=True, slots=True)
class _Reading:
    """The pose read after stabilisation, and the sensor reading at the end of the commanded
    motion (what a reading without waiting would see); picklable for workers."""

    band: float

    def __call__(self, res: SimulationResult) -> tuple[Any, np.ndarray]:
        """The pose after stabilisation and the sensor-based positions at
        :data:`READING_DELAYS` after the end of the commanded motion, shape (D, 3)."""
        pose = EndReading(self.band)(res)
        end = res.duration - res.config.hold_time
        k = np.searchsorted(res.t, end + np.asarray(READING_DELAYS) - 1e-12)
        k = np.minimum(k, res.t.size - 1)
        return pose, forward_kinematics(res.arm, res.q_meas[k])[:, :3, 3]


#: Delays after the end of the commanded motion [s] at which the sensor-based position is
#: also read (the source's reading instant is not known, docs/source.md §6.1): the
#: source method's figures as a function of when it read (:meth:`AccuracyResult.
#: reading_delays`). Delays beyond the hold read at its end.
READING_DELAYS: tuple[float, ...] = (0.0, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2)


@dataclass(frozen=True, slots=True, eq=False)
class _PoseTest:
    """One pose test at one speed: external and sensor-based results.

    ``attained`` and ``sensor_attained`` [m], shape (cycles, 5, 3): the positions read,
    by an external instrument and through the motor-side sensors; ``sensor_delayed``
    [m], shape (D, cycles, 5, 3): through the sensors at :data:`READING_DELAYS`.
    """

    speed: float
    external: PoseTestResult
    sensor: tuple[PoseStatistics, ...]
    sensor_unsettled: tuple[PoseStatistics, ...]
    attained: np.ndarray
    sensor_attained: np.ndarray
    sensor_delayed: np.ndarray | None = None


@dataclass(frozen=True, slots=True, eq=False)
class AccuracyResult:
    """The ``iso9283`` accuracy method's results (module notes; :meth:`to_dict`).

    ``path_points`` [m], shape (cycles, m, 3): the attained paths' points corresponding to
    the commanded points of the path test (:meth:`path_frame`).
    """

    test: AccuracyTest
    side: float
    tests: tuple[_PoseTest, ...]
    budget: tuple[dict[str, Any], ...]
    calibration: dict[str, Any] | None
    path_points: np.ndarray
    test_hold_time: float | None = None

    @property
    def accuracy(self) -> float:
        """Worst-pose AP over the speeds, external measurement [m]."""
        return max(t.external.accuracy for t in self.tests)

    @property
    def repeatability(self) -> float:
        """Worst-pose RP over the speeds, external measurement [m]."""
        return max(t.external.repeatability for t in self.tests)

    @property
    def sensor_accuracy(self) -> float:
        """Worst-pose AP over the speeds as the source's sensors saw it [m]."""
        return max(s.accuracy for t in self.tests for s in t.sensor)

    @property
    def sensor_repeatability(self) -> float:
        return max(s.repeatability for t in self.tests for s in t.sensor)

    def attained_frame(self) -> Any:
        """The positions read in the pose tests, one row per visit [m] (a pandas DataFrame:
        speed_fraction, cycle, pose, commanded, external and sensor-based x, y, z)."""
        import pandas as pd  # here: pandas is slow to import

        rows = []
        for t in self.tests:
            for c in range(t.attained.shape[0]):
                for i, nm in enumerate(t.external.names):
                    cmd, ext, sen = (
                        t.external.commanded[i],
                        t.attained[c, i],
                        t.sensor_attained[c, i],
                    )
                    rows.append((t.speed, c + 1, nm, *cmd, *ext, *sen))
        cols = ["speed_fraction", "cycle", "pose"]
        for pre in ("commanded", "external", "sensor"):
            cols += [f"{pre}_{a}_m" for a in "xyz"]
        return pd.DataFrame(rows, columns=cols)

    def path_frame(self) -> Any:
        """The path test's corresponding points, one row per cycle and commanded point [m]
        (a pandas DataFrame: cycle, point, commanded and attained x, y, z)."""
        import pandas as pd  # here: pandas is slow to import

        c = self.tests[0].external.path.commanded  # type: ignore[union-attr]
        rows = [
            (j + 1, i, *c[i], *self.path_points[j, i])
            for j in range(self.path_points.shape[0])
            for i in range(c.shape[0])
        ]
        cols = ["cycle", "point"]
        cols += [f"commanded_{a}_m" for a in "xyz"] + [f"attained_{a}_m" for a in "xyz"]
        return pd.DataFrame(rows, columns=cols)

    def reading_delays(self) -> list[dict[str, float]]:
        """The source method's worst-pose AP and RP over the speeds when the sensors are
        read a fixed delay after the end of the commanded motion (:data:`READING_DELAYS`,
        the ones within the hold) [mm]."""
        out = []
        hold = self.test_hold_time
        for d, delay in enumerate(READING_DELAYS):
            if hold is not None and delay > hold:
                continue
            ap = rp = 0.0
            for t in self.tests:
                if t.sensor_delayed is None:
                    return []
                cmd = t.external.commanded
                for i in range(cmd.shape[0]):
                    st = pose_statistics(t.sensor_delayed[d, :, i], cmd[i])
                    ap, rp = max(ap, st.accuracy), max(rp, st.repeatability)
            out.append({"delay_s": delay, "AP_mm": 1e3 * ap, "RP_mm": 1e3 * rp})
        return out

    def comparison_note(self) -> str:
        """The source method's figures against the source's measurement, in words, with
        what the model leaves out where they differ by more than a factor 2."""
        ap, rp = 1e3 * self.sensor_accuracy, 1e3 * self.sensor_repeatability
        parts = [
            f"source method (motor-side sensors, pose read after stabilisation): AP {ap:.3g} mm "
            f"vs the source's {SOURCE_ACCURACY_MM} mm (x{ap / SOURCE_ACCURACY_MM:.2g}), "
            f"RP {rp:.3g} mm vs {SOURCE_REPEATABILITY_MM} mm (x{rp / SOURCE_REPEATABILITY_MM:.2g})"
        ]
        unsettled_ap = 1e3 * max(s.accuracy for t in self.tests for s in t.sensor_unsettled)
        unsettled_rp = 1e3 * max(s.repeatability for t in self.tests for s in t.sensor_unsettled)
        if not 0.5 <= ap / SOURCE_ACCURACY_MM <= 2.0:
            parts.append(
                f"AP not explained within a factor 2: read at the end of the commanded motion "
                f"(without waiting to settle) the sensors would show AP {unsettled_ap:.3g} mm; "
                "not modelled: the source's reading instant and its calibration residual of "
                "link lengths and home position (limited by its homing switches), link "
                "deflection and thermal growth"
            )
        sweep = self.reading_delays()
        if sweep:

            def within(key: str, ref: float) -> str:
                ok = [f"{1e3 * r['delay_s']:g}" for r in sweep if 0.5 <= r[key] / ref <= 2.0]
                return f"read at {', '.join(ok)} ms" if ok else "at none of the delays tried"

            parts.append(
                "read through the sensors a fixed delay after the end of the commanded "
                f"motion (0 to {1e3 * sweep[-1]['delay_s']:g} ms), RP falls within a factor 2 "
                f"of the source's {SOURCE_REPEATABILITY_MM} mm {within('RP_mm', SOURCE_REPEATABILITY_MM)}, "
                f"AP within a factor 2 of {SOURCE_ACCURACY_MM} mm "
                f"{within('AP_mm', SOURCE_ACCURACY_MM)} (validation.source_method.reading_delay); "
                "homing offsets and the sensors' accuracy class are invisible to a "
                "measurement through the same sensors, so they cannot account for it"
            )
        if not 0.5 <= rp / SOURCE_REPEATABILITY_MM <= 2.0:
            parts.append(
                f"RP not explained within a factor 2: read at the end of the commanded motion "
                f"the sensors would show RP {unsettled_rp:.3g} mm; not modelled: electrical "
                "noise on the counters beyond the nominal reading noise, stick-slip friction "
                "at rest, the source's reading instant"
            )
        return "; ".join(parts)

    def to_dict(self) -> dict[str, Any]:
        """``iso9283``, ``error_budget``, ``source_method`` and ``calibration`` records
        (docs/output.md)."""
        first = self.tests[0]
        iso = first.external.to_dict()
        speeds = []
        for t in self.tests:
            d = t.external.to_dict()
            speeds.append({"speed_fraction": t.speed, **d})
        iso.update(
            AP_mm=1e3 * self.accuracy,
            RP_mm=1e3 * self.repeatability,
            speed_fraction=first.speed,
            speeds=speeds,
            cube_side_m=self.side,
            cube_centre_m=self.test.centre.tolist(),
            settle_band_mm=1e3 * self.test.settle_band,
            error_sources=list(self.test.sources),
        )
        return {
            "iso9283": iso,
            "error_budget": [dict(r) for r in self.budget],
            "source_method": {
                "AP_mm": 1e3 * self.sensor_accuracy,
                "RP_mm": 1e3 * self.sensor_repeatability,
                "source_AP_mm": SOURCE_ACCURACY_MM,
                "source_RP_mm": SOURCE_REPEATABILITY_MM,
                "reading_delay": self.reading_delays(),
                "note": self.comparison_note(),
            },
            "calibration": self.calibration,
        }


def _sources_config(base: SimulationConfig, names: Sequence[str]) -> SimulationConfig:
    """``base`` with exactly the sources ``names`` on, on the one compiled plant that
    serves every combination (:attr:`~hsarm_core.simulate.ErrorSources.superset`)."""
    cfg = all_off(base)
    for s in SOURCES:
        if s.name in names:
            cfg = s.apply(cfg, 1.0)
    return cfg.replace(errors=cfg.errors.replace(superset=True))


def _pose_test(
    arm: Arm,
    hw: tuple[Any, ...],
    q: np.ndarray,
    positions: np.ndarray,
    orientation: np.ndarray,
    cfg: SimulationConfig,
    gains: PIDGains | None,
    *,
    speed: float,
    cycles: int,
    band: float,
    seed: int,
    map_fn: Callable[..., Iterable[Any]],
) -> _PoseTest:
    """``cycles`` cycles P1 ... P5 at one speed (module notes)."""
    seq = pose_test_sequence(positions, cycles, orientation=orientation)
    k = q.shape[0]
    attained = np.empty((cycles, k, 3))
    sensed = np.empty((cycles, k, 3))
    delayed = np.empty((len(READING_DELAYS), cycles, k, 3))
    stab: dict[int, list[Any]] = {}
    sensor, unsettled = [], []
    for i in range(k):
        move = make_move(arm, f"P{i + 1}", q[i - 1], q[i], speed_fraction=speed)
        reads = simulate_batch(
            arm,
            hw,
            move.trajectory,
            gains,
            cfg.replace(seed=seed + i),
            runs=cycles,
            map_fn=map_fn,
            reduce=_Reading(band),
        )
        attained[:, i] = [r[0].position for r in reads]
        stab[i] = [r[0].stabilisation for r in reads if r[0].stabilisation is not None]
        sensed[:, i] = [r[0].sensor_position for r in reads]
        sensor.append(pose_statistics(sensed[:, i], positions[i]))
        delayed[:, :, i] = np.stack([r[1] for r in reads], axis=1)
        unsettled.append(pose_statistics(delayed[0, :, i], positions[i]))
    ext = pose_test_result(seq, attained.reshape(-1, 3), stabilisation=stab)
    return _PoseTest(speed, ext, tuple(sensor), tuple(unsettled), attained, sensed, delayed)


@dataclass(frozen=True, slots=True)
class _PathReading:
    """The attained tool poses from the start to the end of the hold (picklable)."""

    def __call__(self, res: SimulationResult) -> np.ndarray:
        if res.tool_pose is not None:
            return res.tool_pose.copy()
        return forward_kinematics(res.kinematic_arm, res.q)


#: Commanded points of the path test on the line P2 - P4.
_PATH_POINTS = 21


def _path_test(
    arm: Arm,
    hw: tuple[Any, ...],
    cube: Any,
    cfg: SimulationConfig,
    gains: PIDGains | None,
    *,
    speed: float,
    seed: int,
    map_fn: Callable[..., Iterable[Any]],
) -> tuple[PathStatistics, np.ndarray]:
    """ISO 9283 path accuracy and repeatability on the straight line P2 - P4 (8.2, 8.3).

    The line (:func:`hsarm_core.iso9283.linear_test_path`) at :data:`_PATH_POINTS`
    commanded points, each a via point of a joint-space cubic spline (the cube's IK
    branch) retimed to ``speed`` of the joint limits; :data:`~hsarm_core.iso9283.
    ISO_PATH_CYCLES` runs; the attained path's points corresponding to the commanded
    ones (:func:`hsarm_core.iso9283.corresponding_samples`), the two end points left out
    (the start offset may put the tool beyond the first normal plane), and the attained
    orientations there (:func:`~hsarm_core.iso9283.corresponding_orientations`) against
    the cube's commanded orientation for ``AT_a`` ... ``RT_c``. Returns the statistics
    and the corresponding points, shape (cycles, m, 3) [m].
    """
    from ..ik import inverse_kinematics_batch
    from ..trajectory import spline, time_scale

    c = linear_test_path(cube.positions, _PATH_POINTS)
    T = np.tile(np.eye(4), (c.shape[0], 1, 1))
    T[:, :3, :3] = cube.orientation
    T[:, :3, 3] = c
    sol = inverse_kinematics_batch(arm, T, within_limits=True)
    if not sol.valid[:, cube.branch].all():
        raise ModelError("accuracy: the path test line P2 - P4 leaves the cube's IK branch")
    q = sol.q[:, cube.branch]
    traj = spline(q, np.linspace(0.0, 1.0, c.shape[0]))
    traj = time_scale(traj, speed * arm.max_velocity, speed * arm.max_acceleration)
    paths = simulate_batch(
        arm,
        hw,
        traj,
        gains,
        cfg.replace(seed=seed),
        runs=ISO_PATH_CYCLES,
        map_fn=map_fn,
        reduce=_PathReading(),
    )
    inner = c[1:-1]
    found = [corresponding_samples(p[:, :3, 3], inner) for p in paths]
    points = np.array([f[0] for f in found])
    rot = np.array(
        [corresponding_orientations(p, f[1], f[2]) for p, f in zip(paths, found, strict=True)]
    )
    stats = path_statistics(
        points,
        inner,
        attained_orientations=rot,
        commanded_orientations=cube.orientation,
    )
    return stats, points


#: Built arms of the tolerance Monte Carlo beside the calibration.
BUILT_ARMS = 10_000


def _calibration(arm: Arm, test: CalibrationTest, seed: int, q_poses: np.ndarray) -> dict[str, Any]:
    """One built arm measured, identified and validated (module notes), and the AP
    distribution of :data:`BUILT_ARMS` uncalibrated built arms at the test poses."""
    from ..calibration import (
        ToleranceClass,
        calibrate,
        measure_positions,
        random_configurations,
        sample_built_arms,
        tolerance_monte_carlo,
    )
    from ..kinematic_parameters import kinematic_parameters

    model = kinematic_parameters(arm)
    tol = ToleranceClass(test.length_tolerance, test.offset_tolerance)
    built = sample_built_arms(model, tol, 1, seed)[0]
    q_id = random_configurations(arm, test.poses, seed + 1)
    q_val = random_configurations(arm, test.poses, seed + 2)
    noise = test.measurement_noise
    p_id = measure_positions(model, built, q_id, noise, seed + 3)
    p_val = measure_positions(model, built, q_val, noise, seed + 4)
    res = calibrate(model, q_id, p_id, validation=(q_val, p_val))
    out = res.to_dict()
    planted = {}
    for nm in res.estimated:
        unit = "deg" if model.is_angle(nm) else "mm"
        k = math.degrees(1.0) if unit == "deg" else 1e3
        planted[f"{nm}_{unit}"] = k * float(built[model.index(nm)] - model.nominal[model.index(nm)])
    out.update(
        planted=planted,
        tolerance=tol.to_dict(),
        measurement_noise_mm=1e3 * noise,
        poses=test.poses,
        built_arms=tolerance_monte_carlo(arm, tol, q_poses, BUILT_ARMS, seed).to_dict(),
    )
    return out


def _resolving(
    arm: Arm, hw: tuple[Any, ...], cfg: SimulationConfig, q: np.ndarray
) -> SimulationConfig:
    """``cfg`` with the integration step refined if the drive modes at the test poses need
    it (as :func:`~hsarm_core.validate.validate_design` does at the moves' starts)."""
    if cfg.rigid:
        return cfg
    from ..hardware import apply_hardware
    from ..simulate import DriveTrain, required_substeps

    dt = DriveTrain.from_hardware(hw)
    plant = apply_hardware(arm.with_payload(cfg.payload_kg) if cfg.payload_kg > 0 else arm, hw)
    need = max(required_substeps(plant, dt, cfg.servo_period, qi) for qi in q)
    return cfg.replace(substeps=need) if need > cfg.substeps else cfg


def iso9283_accuracy(
    arm: Arm,
    hardware: Sequence[Any],
    test: AccuracyTest,
    *,
    config: SimulationConfig,
    gains: PIDGains | None = None,
    seed: int = 0,
    map_fn: Callable[..., Iterable[Any]] = map,
) -> AccuracyResult:
    """The ISO 9283 pose test at every speed, the error budget and the calibration.

    Parameters
    ----------
    arm : Arm
        The design (without payload: ``config.payload_kg`` is the rated payload).
    hardware : sequence of JointHardware
    test : AccuracyTest
    config : SimulationConfig
        Hold time, payload, servo period, control law, substeps; its error sources are
        replaced by ``test.sources``.
    gains : PIDGains, optional
    seed : int
        Seed of the random sources (per pose and speed derived from it) and of the built
        arm of the calibration.
    map_fn : callable
        ``map``-like executor for the runs.

    Returns
    -------
    AccuracyResult
    """
    hw = tuple(hardware)
    cube = largest_workspace_cube(arm, test.centre)
    q = cube_configurations(arm, cube)
    base = _resolving(arm, hw, config, q).replace(calibration_seed=int(seed))

    def run(cfg: SimulationConfig, speed: float, cycles: int, s: int) -> _PoseTest:
        return _pose_test(
            arm,
            hw,
            q,
            cube.positions,
            cube.orientation,
            cfg,
            gains,
            speed=speed,
            cycles=cycles,
            band=test.settle_band,
            seed=s,
            map_fn=map_fn,
        )

    main_cfg = _sources_config(base, test.sources)
    tests = tuple(
        run(main_cfg, f, test.cycles, int(seed) * 1000 + 10 * j) for j, f in enumerate(test.speeds)
    )
    path, path_points = _path_test(
        arm,
        hw,
        cube,
        main_cfg,
        gains,
        speed=test.speeds[0],
        seed=int(seed) * 1000 + 900,
        map_fn=map_fn,
    )
    first = tests[0]
    tests = (
        _PoseTest(
            first.speed,
            replace(first.external, path=path),
            first.sensor,
            first.sensor_unsettled,
            first.attained,
            first.sensor_attained,
            first.sensor_delayed,
        ),
        *tests[1:],
    )
    budget: list[dict[str, Any]] = []
    if test.budget_cycles is not None:
        for j, src in enumerate((*SOURCES, None)):
            if src is None and set(test.sources) == set(SOURCE_NAMES):
                t, cycles = tests[0], test.cycles  # 'all': the pose test itself
            else:
                names = SOURCE_NAMES if src is None else (src.name,)
                # a systematic source alone is deterministic (every run identical, RP = 0
                # exactly): two cycles show it; the random ones need the budget's cycles
                systematic = src is not None and src.kind == "systematic"
                cycles = SYSTEMATIC_CYCLES if systematic else test.budget_cycles
                t = run(
                    _sources_config(base, names),
                    test.speeds[0],
                    cycles,
                    int(seed) * 1000 + 500 + 10 * j,
                )
            budget.append(
                {
                    "source": "all" if src is None else src.name,
                    "kind": "all" if src is None else src.kind,
                    "AP_mm": 1e3 * t.external.accuracy,
                    "RP_mm": 1e3 * t.external.repeatability,
                    "sensor_AP_mm": 1e3 * max(s.accuracy for s in t.sensor),
                    "sensor_RP_mm": 1e3 * max(s.repeatability for s in t.sensor),
                    "parameters": {} if src is None else dict(src.parameters),
                    "reference": "every source above at its nominal parameters"
                    if src is None
                    else src.reference,
                    "cycles": cycles,
                    "speed_fraction": test.speeds[0],
                }
            )
    cal = None if test.calibration is None else _calibration(arm, test.calibration, int(seed), q)
    return AccuracyResult(
        test, cube.side, tests, tuple(budget), cal, path_points, float(base.hold_time)
    )
