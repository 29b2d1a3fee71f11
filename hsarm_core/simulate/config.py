"""Simulation settings, the drive-train parameters the plant uses, and default servo gains.

:class:`SimulationConfig` holds every modelling choice of the closed-loop simulation (the
servo period, the integration step, which effects are on, the noise sources);
:class:`DriveTrain` collects, as plain per-joint arrays in SI units, the numbers of the
motors, harmonic drives, sensors, amplifiers and D/A converters
(:mod:`hsarm_core.hardware`) that the plant equations need, so the compiled plant and the
post-processing read one consistent set and a simulation task pickles to worker
processes.

Modelling choices stated here (and in :mod:`hsarm_core.simulate`):

* **Current loop**: instantaneous. The amplifiers run in current (torque) mode with a
  current-loop bandwidth of kilohertz, well above the 1 kHz servo rate, so the current
  follows the D/A command at once; it is clipped to the amplifier's peak current and to
  what the supply voltage can drive against the back EMF (see :meth:`DriveTrain.voltage`).
  The inductive drop ``L di/dt`` is neglected.
* **Drive losses**: the no-load running torque ``T_nl`` (input side) plus a load-dependent
  Coulomb-like loss ``mu |T_out| / N`` at the input, both with the smooth sign
  ``tanh(w / w_s)`` (:func:`hsarm_core.hardware.laws.drive_friction_torque`, as
  :meth:`HarmonicDrive.friction_torque <hsarm_core.hardware.HarmonicDrive.friction_torque>`).
  ``mu`` is calibrated so that at the catalogue's rated point (rated torque, 2000 rpm
  input) the efficiency equals the rated efficiency: ``T_r / N / (T_r (1 + mu) / N + T_nl)
  = eta_r``, i.e. ``1 + mu = 1 / eta_r - N T_nl / T_r`` (clamped at ``mu >= 0``;
  :attr:`HarmonicDrive.load_loss <hsarm_core.hardware.HarmonicDrive.load_loss>`).

The drive-train laws (spring, voltage, copper loss, friction, torque limit) are those of
:mod:`hsarm_core.hardware.laws`; :class:`DriveTrain` applies them to its per-joint arrays.
* **Error sources**: hysteresis and lost motion (a Maxwell-slip element beside the mean
  loading curve), the efficiency map as the drive loss, the sensors' accuracy class and
  noise and the homing offset are :class:`~hsarm_core.simulate.sources.ErrorSources`
  (``SimulationConfig.errors``), all off by default (:mod:`hsarm_core.simulate.sources`).
* **Structural damping** of each drive: viscous, ``c = 2 zeta sqrt(K1 J_eff)`` with the
  assumed damping ratio ``zeta = drive_damping_ratio`` (default 0.05) and ``J_eff`` the
  two-mass reduced inertia ``J_L J_r / (J_L + J_r)`` at the move's start configuration.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Sequence
from dataclasses import dataclass, field, fields
from typing import Any, Literal

import numpy as np

from ..arm import Arm
from ..control import PIDGains, bandwidth_from_sampling, gains_for_bandwidth
from ..dynamics import mass_matrix
from ..errors import ModelError
from ..hardware import laws
from ..validators import frozen_array
from .sources import ErrorSources

__all__ = [
    "CONTROL_LAWS",
    "VELOCITY_ESTIMATES",
    "DriveTrain",
    "SimulationConfig",
    "default_gains",
    "drive_mode_frequencies",
    "nominal_configuration",
    "required_substeps",
]

ControlLaw = Literal["pid", "pid_gravity", "computed_torque"]
VelocityEstimate = Literal["backward_difference", "exact"]
Backend = Literal["auto", "jit", "vm"]
#: Control laws of the servo (see :class:`SimulationConfig`).
CONTROL_LAWS: tuple[str, ...] = ("pid", "pid_gravity", "computed_torque")
#: How the controller gets the joint rate.
VELOCITY_ESTIMATES: tuple[str, ...] = ("backward_difference", "exact")
BACKENDS: tuple[str, ...] = ("auto", "jit", "vm")

#: Largest ``h omega`` (integration step times the highest drive-mode frequency) accepted:
#: at least 2 pi / 0.5 = 12.6 steps per period of the fastest drive mode.
MAX_STEP_PHASE = 0.5


@dataclass(frozen=True, slots=True)
class SimulationConfig:
    """Settings of one closed-loop simulation (SI units).

    Parameters
    ----------
    servo_period : float [s]
        Sampling period ``T_s`` of the discrete PID (3.2.8): sensors read, D/A written,
        once per period (default 1 ms).
    substeps : int
        Integration steps per servo period; the step is ``h = T_s / substeps``. The
        default 4 (h = 0.25 ms) resolves drive modes up to about 320 Hz with at least 12
        steps per period (:data:`MAX_STEP_PHASE`); the thesis arm's highest mode (joint 4,
        a light wrist on a stiff gear) is near 290 Hz, the others 34-140 Hz (1 kg payload,
        mid-range configuration).
        :func:`required_substeps` gives the number an arm needs.
    rigid : bool
        Rigid drives (motor and link one body, inertia ``M + N^2 J``) instead of the
        three-slope compliance.
    control_law : {'pid', 'pid_gravity', 'computed_torque'}
        The partitioned law (3.2.1) ``u = alpha f' + beta``: ``'pid'`` with the constant
        diagonal ``alpha`` (inertia at the motor incl. reflected inertia) and ``beta = 0``;
        ``'pid_gravity'`` adds the model's gravity torque at the measured angles;
        ``'computed_torque'`` uses ``alpha = M(q) + N^2 J`` and ``beta = C qd + tau_g`` of
        the arm's model at the measured state.
    velocity_estimate : {'backward_difference', 'exact'}
        The rate the controller uses: the backward difference of the measured angles over
        one period (what the source's PC computes from the counters), or the exact motor
        rate (an ideal tachometer, for limit tests).
    quantization : bool
        Sensor counts (resolver / encoder at the motor shaft) and D/A codes.
    saturation : bool
        Controller output limit (the torque the D/A range and the amplifier's peak current
        allow), amplifier peak current and supply-voltage (back-EMF) current limit.
    friction : bool
        Harmonic-drive no-load running torque and load-dependent loss (module notes).
    friction_variation : float
        Per run and joint, the friction is scaled by a factor drawn uniformly from
        ``[1 - v, 1 + v]`` (0 <= v < 1).
    start_offset_counts : float
        Per run and joint, the start position is offset by a uniform random number of
        sensor counts in ``[-s, s]`` (the previous cycle's settling error).
    link_length_error : float [m]
        Standard deviation of a calibration error on the arm's non-zero DH lengths and
        the tool offset: the attained tool pose is computed with the perturbed ("true")
        lengths, the commanded pose with the nominal ones. Kinematic only: millimetre
        errors change the dynamics negligibly.
    seed : int
        Seed of this run's noise realisation (friction factors, start offsets).
    calibration_seed : int or None
        Seed of the calibration error; ``None`` uses ``seed``. A repeatability batch keeps
        it fixed (one robot) while ``seed`` varies.
    drive_damping_ratio : float
        Assumed structural damping ratio of every harmonic drive (module notes).
    payload_kg : float [kg]
        Point mass at the tool frame origin (``Arm.with_payload``); 0 for none.
    hold_time : float [s]
        Time simulated after the trajectory ends (it holds its end point).
    initial_equilibrium : bool
        Start at rest in static equilibrium: drives deflected under gravity, integral
        state holding the load. Otherwise start undeflected with a zero integral.
    backend : {'auto', 'jit', 'vm'}
        ``'jit'``: compile the plant with a C compiler (error if none works); ``'vm'``:
        CasADi's virtual machine; ``'auto'``: JIT, falling back to the VM with a
        warning. The result records which ran.
    errors : ErrorSources
        The further error sources (drive hysteresis, efficiency map, sensor accuracy and
        noise, homing), all off by default (:mod:`hsarm_core.simulate.sources`).
    """

    servo_period: float = 1e-3
    substeps: int = 4
    rigid: bool = False
    control_law: ControlLaw = "pid"
    velocity_estimate: VelocityEstimate = "backward_difference"
    quantization: bool = True
    saturation: bool = True
    friction: bool = True
    friction_variation: float = 0.0
    start_offset_counts: float = 0.0
    link_length_error: float = 0.0
    seed: int = 0
    calibration_seed: int | None = None
    drive_damping_ratio: float = 0.05
    payload_kg: float = 0.0
    hold_time: float = 0.0
    initial_equilibrium: bool = True
    backend: Backend = "auto"
    errors: ErrorSources = field(default_factory=ErrorSources)

    def __post_init__(self) -> None:
        if not isinstance(self.errors, ErrorSources):
            raise ModelError(
                f"config.errors: expected ErrorSources, got {type(self.errors).__name__}"
            )

        def positive(name: str, allow_zero: bool = False) -> None:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ModelError(f"config.{name}: expected a finite number, got {v!r}")
            if v < 0 or (v == 0 and not allow_zero):
                raise ModelError(
                    f"config.{name}: must be {'>= 0' if allow_zero else '> 0'}, got {v!r}"
                )

        positive("servo_period")
        for name in ("start_offset_counts", "link_length_error", "drive_damping_ratio"):
            positive(name, allow_zero=True)
        positive("payload_kg", allow_zero=True)
        positive("hold_time", allow_zero=True)
        positive("friction_variation", allow_zero=True)
        if self.friction_variation >= 1.0:
            raise ModelError(
                f"config.friction_variation: must be < 1 (a factor in [1 - v, 1 + v] > 0), "
                f"got {self.friction_variation!r}"
            )
        if (
            isinstance(self.substeps, bool)
            or not isinstance(self.substeps, int)
            or self.substeps < 1
        ):
            raise ModelError(f"config.substeps: expected an integer >= 1, got {self.substeps!r}")
        for name, choices in (
            ("control_law", CONTROL_LAWS),
            ("velocity_estimate", VELOCITY_ESTIMATES),
            ("backend", BACKENDS),
        ):
            if getattr(self, name) not in choices:
                raise ModelError(
                    f"config.{name}: expected one of {', '.join(map(repr, choices))}, "
                    f"got {getattr(self, name)!r}"
                )
        for name in ("seed",):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | np.integer):
                raise ModelError(f"config.{name}: expected an integer, got {v!r}")
        if self.calibration_seed is not None and (
            isinstance(self.calibration_seed, bool)
            or not isinstance(self.calibration_seed, int | np.integer)
        ):
            raise ModelError(
                f"config.calibration_seed: expected an integer or None, got {self.calibration_seed!r}"
            )

    @property
    def step(self) -> float:
        """Integration step ``h = T_s / substeps`` [s]."""
        return self.servo_period / self.substeps

    def replace(self, **changes: Any) -> SimulationConfig:
        """A copy with fields changed (validated again); unknown names raise ModelError."""
        names = {f.name for f in fields(self)}
        unknown = sorted(set(changes) - names)
        if unknown:
            raise ModelError(
                f"config: unknown field {unknown[0]!r} (fields: {', '.join(sorted(names))})"
            )
        kwargs = {f.name: getattr(self, f.name) for f in fields(self)}
        kwargs.update(changes)
        return SimulationConfig(**kwargs)

    def structure_key(self) -> tuple[Any, ...]:
        """The settings that change the compiled plant (the rest are run-time inputs)."""
        return (
            self.substeps,
            self.rigid,
            self.control_law,
            self.velocity_estimate,
            "runtime" if self.errors.superset else self.quantization,
            self.saturation,
            self.friction,
            *self.errors.structure_key(),
        )


@dataclass(frozen=True, slots=True, eq=False)
class DriveTrain:
    """Per-joint drive-train numbers of the plant, SI units, shape (n,) each.

    Built from the hardware by :meth:`from_hardware`; torques ``_out`` are at the drive
    output (actuator coordinate), everything else on the motor side unless stated.

    Attributes
    ----------
    ratio : ndarray
        Gear ratio ``N``.
    motor_side_inertia : ndarray [kg m^2]
        Rotor + wave generator ``J``.
    torque_constant : ndarray [N m/A]
        ``Kt`` (per rms phase current for a sinusoidal motor).
    copper_resistance : ndarray [ohm]
        ``R_eff`` with copper loss ``R_eff i^2`` (``1.5 R`` for ``brushless_ac``).
    voltage_drop_resistance : ndarray [ohm]
        Resistance of the terminal-voltage equation ``V = R_v i + Ke w``
        (``sqrt(3)/2 R`` for ``brushless_ac``, ``R`` otherwise; as ``ServoMotor.voltage``).
    back_emf_constant : ndarray [V s/rad]
    amp_peak_current : ndarray [A]
    amp_max_voltage : ndarray [V]
    amp_gain : ndarray [A/V]
    dac_min, dac_max_output, dac_step : ndarray [V]
        Lowest output, highest output (top code) and one code step.
    dac_codes : ndarray of int
        ``2**bits``.
    sensor_resolution : ndarray [rad]
        One count at the motor shaft.
    counter_bits : ndarray of int
    stiffness : ndarray, shape (3, n) [N m/rad]
        ``K1, K2, K3`` of the three-slope curve (output side).
    break_torque : ndarray, shape (2, n) [N m]
        ``T1, T2``.
    no_load_torque : ndarray [N m]
        Input side.
    load_loss : ndarray
        ``mu`` of the load-dependent loss (module notes).
    friction_smoothing : ndarray [rad/s]
        ``w_s`` of ``tanh(w / w_s)`` at the motor.
    hysteresis_loss, lost_motion : ndarray [rad]
        The catalogue's numbers (output side), for the hysteresis element.
    rated_torque : ndarray [N m]
    rated_efficiency : ndarray
        At rated torque, 2000 rpm input, 25 C.
    efficiency_speed_slope : ndarray [1/(rad/s)]
    efficiency_temperature_slope : ndarray [1/K]
    efficiency_table : ndarray, shape (n, k, 2)
        Torque-factor tables ``(T / T_rated, factor)``, padded past ``(1, 1)`` with
        ``(1 + i, 1)`` to a common length.
    sensor_error_cycles : ndarray
        Cycles per motor revolution of the accuracy-class error: 2 for a resolver, the
        lines per revolution for an encoder.
    sensor_is_resolver : ndarray
        1.0 for a resolver, 0.0 for an incremental encoder.
    """

    ratio: np.ndarray
    motor_side_inertia: np.ndarray
    torque_constant: np.ndarray
    copper_resistance: np.ndarray
    voltage_drop_resistance: np.ndarray
    back_emf_constant: np.ndarray
    amp_peak_current: np.ndarray
    amp_max_voltage: np.ndarray
    amp_gain: np.ndarray
    dac_min: np.ndarray
    dac_max_output: np.ndarray
    dac_step: np.ndarray
    dac_codes: np.ndarray
    sensor_resolution: np.ndarray
    counter_bits: np.ndarray
    stiffness: np.ndarray
    break_torque: np.ndarray
    no_load_torque: np.ndarray
    load_loss: np.ndarray
    friction_smoothing: np.ndarray
    hysteresis_loss: np.ndarray
    lost_motion: np.ndarray
    rated_torque: np.ndarray
    rated_efficiency: np.ndarray
    efficiency_speed_slope: np.ndarray
    efficiency_temperature_slope: np.ndarray
    efficiency_table: np.ndarray
    sensor_error_cycles: np.ndarray
    sensor_is_resolver: np.ndarray

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            dtype = np.int64 if f.name in ("dac_codes", "counter_bits") else float
            object.__setattr__(self, f.name, frozen_array(v, dtype))

    @classmethod
    def from_hardware(cls, hardware: Sequence[Any], friction_smoothing: float = 10.0) -> DriveTrain:
        """Collect the plant numbers of a sequence of :class:`~hsarm_core.hardware.JointHardware`.

        Parameters
        ----------
        hardware : sequence of JointHardware, one per joint
        friction_smoothing : float [rad/s]
            ``w_s`` of the smooth friction sign at the motor (as
            ``HarmonicDrive.friction_torque``'s default).
        """
        hw = tuple(hardware)
        if not hw:
            raise ModelError("hardware: expected one JointHardware per joint, got none")
        for i, h in enumerate(hw):
            for part in ("motor", "drive", "sensor", "amplifier", "dac"):
                if not hasattr(h, part):
                    raise ModelError(
                        f"hardware[{i}]: expected a JointHardware with .{part}, got {type(h).__name__}"
                    )
        m = [h.motor for h in hw]
        d = [h.drive for h in hw]
        return cls(
            ratio=[dd.ratio for dd in d],
            motor_side_inertia=[h.motor_side_inertia for h in hw],
            torque_constant=[mm.torque_constant for mm in m],
            copper_resistance=[mm.copper_loss_resistance for mm in m],
            voltage_drop_resistance=[mm.voltage_drop_resistance for mm in m],
            back_emf_constant=[mm.back_emf_constant for mm in m],
            amp_peak_current=[h.amplifier.peak_current for h in hw],
            amp_max_voltage=[h.amplifier.max_output_voltage for h in hw],
            amp_gain=[h.amplifier.current_gain for h in hw],
            dac_min=[h.dac.min_voltage for h in hw],
            dac_max_output=[h.dac.max_output for h in hw],
            dac_step=[h.dac.step for h in hw],
            dac_codes=[2**h.dac.bits for h in hw],
            sensor_resolution=[h.sensor.resolution for h in hw],
            counter_bits=[h.sensor.counter_bits for h in hw],
            stiffness=[
                [dd.stiffness_k1 for dd in d],
                [dd.stiffness_k2 for dd in d],
                [dd.stiffness_k3 for dd in d],
            ],
            break_torque=[[dd.break_torque_t1 for dd in d], [dd.break_torque_t2 for dd in d]],
            no_load_torque=[dd.no_load_running_torque for dd in d],
            load_loss=[dd.load_loss for dd in d],
            friction_smoothing=[friction_smoothing] * len(hw),
            hysteresis_loss=[dd.hysteresis_loss for dd in d],
            lost_motion=[dd.lost_motion for dd in d],
            rated_torque=[dd.rated_torque for dd in d],
            rated_efficiency=[dd.rated_efficiency for dd in d],
            efficiency_speed_slope=[dd.efficiency_speed_slope for dd in d],
            efficiency_temperature_slope=[dd.efficiency_temperature_slope for dd in d],
            efficiency_table=_padded_tables([dd.efficiency_torque_factor for dd in d]),
            sensor_error_cycles=[
                2.0 if h.sensor.kind == "resolver" else float(h.sensor.lines_per_rev or 1)
                for h in hw
            ],
            sensor_is_resolver=[1.0 if h.sensor.kind == "resolver" else 0.0 for h in hw],
        )

    @property
    def n_joints(self) -> int:
        return int(self.ratio.size)

    @property
    def reflected_inertia(self) -> np.ndarray:
        """``J_r = N^2 J`` [kg m^2], the motor side seen at the output."""
        return self.ratio**2 * self.motor_side_inertia

    @property
    def joint_resolution(self) -> np.ndarray:
        """One sensor count at the output, ``resolution / N`` [rad]."""
        return self.sensor_resolution / self.ratio

    @property
    def spring_constants(self) -> tuple[np.ndarray, ...]:
        """``(K1, K2, K3, T1, T2)``, each shape (n,): the arguments of the spring laws
        (:mod:`hsarm_core.hardware.laws`), as ``HarmonicDrive.spring_constants``."""
        return (*self.stiffness, *self.break_torque)

    @property
    def break_deflection(self) -> np.ndarray:
        """Deflections ``theta1 = T1/K1``, ``theta2 = theta1 + (T2 - T1)/K2`` [rad], shape (2, n)."""
        K1, K2, _ = self.stiffness
        T1, T2 = self.break_torque
        return np.stack(laws.spring_break_deflections(K1, K2, T1, T2))

    @property
    def output_torque_limit(self) -> np.ndarray:
        """Largest output torque the chain can command [N m]: ``N Kt min(g V_dac, I_peak)``.

        :func:`laws.commanded_torque_limit <hsarm_core.hardware.laws.commanded_torque_limit>`
        (as ``JointHardware.output_torque_limit``), per joint: the controller's output
        saturation.
        """
        return laws.commanded_torque_limit(
            self.ratio,
            self.torque_constant,
            self.amp_gain,
            self.dac_min,
            self.dac_max_output,
            self.amp_peak_current,
        )

    def spring_torque(self, deflection: Any) -> np.ndarray:
        """Output torque of the three-slope curve at an output deflection [N m], shape (..., n).

        :func:`laws.spring_torque <hsarm_core.hardware.laws.spring_torque>` per joint
        column (as ``HarmonicDrive.torque_from_deflection``).
        """
        return laws.spring_torque(np.asarray(deflection, dtype=float), *self.spring_constants)

    def deflection(self, torque: Any) -> np.ndarray:
        """Output deflection under an output torque [rad], shape (..., n): the inverse of
        :meth:`spring_torque` (:func:`laws.spring_deflection
        <hsarm_core.hardware.laws.spring_deflection>`, as ``HarmonicDrive.deflection``)."""
        return laws.spring_deflection(np.asarray(torque, dtype=float), *self.spring_constants)

    def spring_energy(self, deflection: Any) -> np.ndarray:
        """Elastic energy ``integral_0^delta T(x) dx`` of each drive [J], shape (..., n).

        :func:`laws.spring_energy <hsarm_core.hardware.laws.spring_energy>`.
        """
        return laws.spring_energy(np.asarray(deflection, dtype=float), *self.spring_constants)

    def voltage(self, current: Any, motor_speed: Any) -> np.ndarray:
        """Terminal voltage ``V = R_v i + Ke w`` [V] (``ServoMotor.voltage`` with ``di/dt = 0``).

        :func:`laws.terminal_voltage <hsarm_core.hardware.laws.terminal_voltage>`.

        Parameters
        ----------
        current : ndarray, shape (..., n) [A]
        motor_speed : ndarray, shape (..., n) [rad/s]
        """
        return laws.terminal_voltage(
            np.asarray(current, float),
            np.asarray(motor_speed, float),
            self.voltage_drop_resistance,
            self.back_emf_constant,
        )

    def key(self) -> bytes:
        """A digest of every number, for caching compiled plants."""
        h = hashlib.sha256()
        for f in fields(self):
            h.update(f.name.encode())
            h.update(np.ascontiguousarray(getattr(self, f.name)).tobytes())
        return h.digest()


def _padded_tables(tables: Sequence[Sequence[tuple[float, float]]]) -> np.ndarray:
    """Torque-factor tables to one length, padded with ``(1 + i, 1)`` (the factor is 1 there)."""
    k = max(len(t) for t in tables)
    out = []
    for t in tables:
        rows = [tuple(map(float, r)) for r in t]
        rows += [(1.0 + i, 1.0) for i in range(1, k - len(rows) + 1)]
        out.append(rows)
    return np.array(out, dtype=float)


def nominal_configuration(arm: Arm) -> np.ndarray:
    """The middle of every joint range [rad], shape (n,): where constant gains are designed."""
    return 0.5 * (arm.lower + arm.upper)


def _link_inertia_diagonal(arm: Arm, q: np.ndarray) -> np.ndarray:
    M = mass_matrix(arm, np.asarray(q, float), coordinates="actuator", include_drive_inertia=False)
    return np.diag(M).copy()


def drive_mode_frequencies(
    arm: Arm, drive_train: DriveTrain, q: Any = None, *, link_inertia: Any = None
) -> np.ndarray:
    """Two-mass drive-mode frequency of each joint [rad/s], shape (n,).

    ``omega = sqrt(K1 (1/J_L + 1/J_r))`` with ``J_L`` the diagonal of the link inertia in
    actuator coordinates at ``q`` (default :func:`nominal_configuration`; or given as
    ``link_inertia`` [kg m^2]) and ``J_r = N^2 J`` the motor side: the highest frequency
    the integration must resolve.
    """
    if link_inertia is None:
        q = nominal_configuration(arm) if q is None else np.asarray(q, float)
        JL = _link_inertia_diagonal(arm, q)
    else:
        JL = np.asarray(link_inertia, dtype=float)
    Jr = drive_train.reflected_inertia
    return np.sqrt(drive_train.stiffness[0] * (1.0 / JL + 1.0 / Jr))


def required_substeps(
    arm: Arm,
    drive_train: DriveTrain,
    servo_period: float,
    q: Any = None,
    *,
    link_inertia: Any = None,
) -> int:
    """Smallest number of integration steps per servo period that resolves the drive modes.

    ``h omega_max <= MAX_STEP_PHASE`` (at least 12.6 steps per period of the fastest
    mode, :func:`drive_mode_frequencies`), with ``h = servo_period / substeps``.
    """
    w = float(np.max(drive_mode_frequencies(arm, drive_train, q, link_inertia=link_inertia)))
    return max(1, math.ceil(servo_period * w / MAX_STEP_PHASE))


def default_gains(
    arm: Arm,
    drive_train: DriveTrain,
    servo_period: float,
    *,
    q: Any = None,
    sampling_ratio: float = 30.0,
    integral_ratio: float = 5.0,
) -> PIDGains:
    """Critically damped PID gains of the unit-mass loop (3.2.8) for every joint.

    The natural frequency of each joint is the smaller of Craig's structural rule
    ``omega_n = omega_res / 2`` (section 9.9), with ``omega_res = sqrt(K1 / J_L)`` the
    locked-motor resonance of the link on its drive (``J_L``: diagonal of the link
    inertia in actuator coordinates at ``q``, default :func:`nominal_configuration`), and
    the sampling rule ``omega_n = (2 pi / T_s) / sampling_ratio``
    (:func:`~hsarm_core.control.bandwidth_from_sampling`); the integral pole sits
    ``integral_ratio`` times slower (:func:`~hsarm_core.control.gains_for_bandwidth`).
    """
    q = nominal_configuration(arm) if q is None else np.asarray(q, float)
    JL = _link_inertia_diagonal(arm, q)
    w_res = np.sqrt(drive_train.stiffness[0] / JL)
    w = np.minimum(0.5 * w_res, bandwidth_from_sampling(servo_period, sampling_ratio))
    return gains_for_bandwidth(w, 1.0, integral=True, integral_ratio=integral_ratio)
