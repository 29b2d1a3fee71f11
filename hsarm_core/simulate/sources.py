"""Error sources of the closed-loop simulation: each a model with stated parameters, switchable.

:class:`ErrorSources` is held by :class:`~hsarm_core.simulate.SimulationConfig` (field
``errors``); every source is off by default, so a configuration that does not ask for one
runs exactly the plant it ran before. The sources that already were fields of the
configuration stay there (``quantization``, ``friction_variation``,
``start_offset_counts``, ``link_length_error``). Each law is in
:mod:`hsarm_core.hardware.laws`; the random draws are seeded (run seed or calibration
seed, one independent stream per source, so switching one source on does not change the
draws of another).

The sources (model; parameters; where the value comes from):

* **Harmonic-drive hysteresis and lost motion** (``hysteresis``): one Maxwell-slip
  element in parallel with the three-slope spring, [tjahjowidodo2013]
  (:func:`~hsarm_core.hardware.laws.hysteresis_parameters`); a state per joint (the
  element's torque) integrated by the plant. Slip torque ``H = T(theta_h / 2)`` from the
  catalogue's hysteresis loss ``theta_h``, stick range ``2 r`` = the catalogue's lost
  motion (``hysteresis_loss_arcmin``, ``lost_motion_arcmin`` of
  ``harmonic_drives.yaml``: about 1 arcmin each, estimates, [hsarm-estimates]);
  ``hysteresis_scale`` multiplies both. The element's state at the start of a run is the
  unknown load history before it: uniform in ``[-H, H]``, drawn per run (an estimate).
* **Efficiency map as the drive loss** (``drive_loss='efficiency'``): the loss torque
  ``(T_rated / N)(g(x) / eta_r(n, theta) - x)``
  (:func:`~hsarm_core.hardware.laws.efficiency_loss_torque`) of the catalogue's rated
  efficiency corrected for speed and temperature and its torque factor
  ([hd-csf-catalogue], [metzger2015]; the speed and temperature slopes are estimates),
  at the drive temperature ``drive_temperature_c``, instead of the no-load + load-loss
  friction law (``'friction'``, today's). ``friction_variation`` scales either.
* **Sensor accuracy class** (``resolver_error_arcmin``, ``encoder_error_counts``): a
  periodic reading error ``A sin(c theta_m + phase)`` at the motor shaft
  (:func:`~hsarm_core.hardware.laws.sensor_periodic_error`): resolvers ``c = 2`` per
  revolution, amplitude in arcmin at the motor (brushless-servo resolvers are sold in
  classes of about +/-4 to +/-10 arcmin: the nominal 8 arcmin is an estimate);
  encoders ``c`` = lines per revolution, amplitude in counts (the nominal 0.5 count is
  an estimate of a line-division error). The phase is a property of the sensor, drawn
  from the calibration seed: the same in every run of one robot, so alone this source
  moves AP, not RP.
* **Sensor noise** (``sensor_noise_counts``): white Gaussian noise of this standard
  deviation in counts added to each reading, drawn per servo period from the run seed.
  The source saw electrical noise from the amplifiers on its counter signals
  (docs/source.md §6.5); its size is not given: the nominal 0.5 count is an estimate.
* **Homing repeatability** (``homing_repeatability`` [rad] at the joint): the source
  homes on limit micro-switches (docs/source.md §6.5, §7) whose repeatability "limits the
  calibration"; a joint zero offset drawn from N(0, sigma^2) is added to what the
  controller measures. The arm homes once before a test, not before each visit: the
  offset is drawn from the calibration seed (one robot, one homing), the same in every
  run of one robot, so alone it moves AP, not RP. Nominal 3e-5 rad (an estimate: a precision micro-switch repeats
  to about 1-2 um of plunger travel, on a cam of some 50 mm radius at the joint).

The reading of the pose (**servo settling**) is not a plant model: :mod:`hsarm_core.
simulate.budget` reads the pose at the ISO 9283 stabilisation instant
(:func:`hsarm_core.iso9283.pose_stabilisation`) instead of at the end of a fixed hold,
and reports the settling time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Literal

from ..errors import ModelError

__all__ = ["DRIVE_LOSSES", "ErrorSources"]

DriveLoss = Literal["friction", "efficiency"]
#: The drive-loss laws of the plant.
DRIVE_LOSSES: tuple[str, ...] = ("friction", "efficiency")


@dataclass(frozen=True, slots=True)
class ErrorSources:
    """The switchable error sources of the plant (all off by default; module notes).

    Parameters
    ----------
    hysteresis : bool
        Harmonic-drive hysteresis and lost motion (one Maxwell-slip element per drive).
    hysteresis_scale : float
        Factor on the catalogue's hysteresis loss and lost motion (> 0; 1 = catalogue).
    drive_loss : {'friction', 'efficiency'}
        The drive-loss law when ``SimulationConfig.friction`` is on: the no-load +
        load-dependent friction (today's) or the efficiency map.
    drive_temperature_c : float [deg C]
        Temperature of the efficiency map (-10..40 C, where its correction is valid).
    resolver_error_arcmin : float [arcmin]
        +/- accuracy class of the resolvers at the motor shaft (0: none).
    encoder_error_counts : float [counts]
        +/- accuracy class of the incremental encoders (0: none).
    sensor_noise_counts : float [counts]
        Standard deviation of the white reading noise (0: none).
    homing_repeatability : float [rad]
        Standard deviation of the per-run joint zero offset at the joint (0: none).
    superset : bool
        Build every source's term into the compiled plant, the run-time parameters
        selecting them (zero amplitudes, and flags for the quantisation and the
        efficiency map): one compiled plant serves every combination of sources (the
        error budget runs each source alone and all together on it). The results are
        those of the plant built for exactly the sources on, to rounding (a term that is
        off adds an exact zero; without quantisation the reading is ``(N psi) / N``
        instead of ``psi``).
    """

    hysteresis: bool = False
    hysteresis_scale: float = 1.0
    drive_loss: DriveLoss = "friction"
    drive_temperature_c: float = 25.0
    resolver_error_arcmin: float = 0.0
    encoder_error_counts: float = 0.0
    sensor_noise_counts: float = 0.0
    homing_repeatability: float = 0.0
    superset: bool = False

    def __post_init__(self) -> None:
        for nm in ("hysteresis", "superset"):
            if not isinstance(getattr(self, nm), bool):
                raise ModelError(f"errors.{nm}: expected a bool, got {getattr(self, nm)!r}")
        if not isinstance(self.hysteresis, bool):
            raise ModelError(f"errors.hysteresis: expected a bool, got {self.hysteresis!r}")
        if self.drive_loss not in DRIVE_LOSSES:
            raise ModelError(
                f"errors.drive_loss: expected one of {', '.join(map(repr, DRIVE_LOSSES))}, "
                f"got {self.drive_loss!r}"
            )
        for f in fields(self):
            if f.name in ("hysteresis", "drive_loss", "superset"):
                continue
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ModelError(f"errors.{f.name}: expected a finite number, got {v!r}")
            if f.name != "drive_temperature_c" and v < 0:
                raise ModelError(f"errors.{f.name}: must be >= 0, got {v!r}")
        if not self.hysteresis_scale > 0:
            raise ModelError(f"errors.hysteresis_scale: must be > 0, got {self.hysteresis_scale!r}")
        if not -10.0 <= self.drive_temperature_c <= 40.0:
            raise ModelError(
                "errors.drive_temperature_c: must lie in -10..40 C (where the efficiency "
                f"map's correction is documented), got {self.drive_temperature_c!r}"
            )

    @property
    def sensor_error(self) -> bool:
        """True if an accuracy class is on."""
        return self.resolver_error_arcmin > 0 or self.encoder_error_counts > 0

    def replace(self, **changes: Any) -> ErrorSources:
        """A copy with fields changed (validated again); unknown names raise ModelError."""
        names = {f.name for f in fields(self)}
        unknown = sorted(set(changes) - names)
        if unknown:
            raise ModelError(
                f"errors: unknown field {unknown[0]!r} (fields: {', '.join(sorted(names))})"
            )
        kwargs = {f.name: getattr(self, f.name) for f in fields(self)}
        kwargs.update(changes)
        return ErrorSources(**kwargs)

    def structure_key(self) -> tuple[Any, ...]:
        """What changes the compiled plant: which terms exist (values are run-time inputs)."""
        if self.superset:
            return ("superset",)
        return (
            self.hysteresis,
            self.drive_loss,
            self.sensor_error,
            self.sensor_noise_counts > 0,
            self.homing_repeatability > 0,
        )
