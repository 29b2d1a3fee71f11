"""Harmonic drives: ratings, three-slope torsional stiffness, efficiency, friction.

The makers' catalogue conventions ([hd-csf-catalogue]):

The laws themselves are written once in :mod:`hsarm_core.hardware.laws`; the methods here
apply them to one drive's numbers.

* **Torsional stiffness**, output torque ``T`` against output deflection ``theta``
  (input locked), three slopes with break torques ``T1 < T2``::

      theta = T / K1                                   |T| <= T1
      theta = T1/K1 + (T - T1)/K2                      T1 < |T| <= T2
      theta = T1/K1 + (T2 - T1)/K2 + (T - T2)/K3       |T| > T2

  odd in ``T``. Hysteresis loss and lost motion are kept as separate numbers; the
  curve above is the mean loading curve.
* **Efficiency**: the rated-condition efficiency (rated output torque, 2000 rpm input,
  25 C) corrected linearly for input speed and temperature, times the torque factor
  of the makers' compensation table (``T / T_rated -> factor``), interpolated
  linearly, 0 at zero torque and 1 at and above rated torque. The speed and
  temperature slopes are estimates of the shape of the makers' curves (each catalogue
  entry says so); the table is the catalogue's ([hd-csf-catalogue]).
* **Ratings** that a validation needs: rated, average-torque limit, repeated peak and
  momentary peak (output, N m); maximum and average input speed (e.g. 240 deg/s at
  the joint x 100 = 4000 rpm is above the CSF-25's 3500 rpm average limit: fine as a
  peak, not sustained).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from itertools import pairwise
from typing import Any, ClassVar

import numpy as np

from ..errors import CatalogError, ModelError
from ..units import convert
from . import laws
from ._schema import (
    Quantity,
    check_order,
    estimated,
    init_part,
    parse_entry,
)

__all__ = [
    "EFFICIENCY_REFERENCE_SPEED",
    "EFFICIENCY_REFERENCE_TEMPERATURE_C",
    "HarmonicDrive",
    "harmonic_drive_from_dict",
]

#: Input speed [rad/s] and temperature [deg C] of the rated efficiency (catalogue convention).
EFFICIENCY_REFERENCE_SPEED = 2000.0 * math.tau / 60.0  # 2000 rpm
EFFICIENCY_REFERENCE_TEMPERATURE_C = 25.0
#: Where the linear temperature correction is documented as valid [deg C].
EFFICIENCY_TEMPERATURE_RANGE_C = (-10.0, 40.0)
#: Speed rounding the friction's sign change [rad/s] (:meth:`HarmonicDrive.friction_torque`).
FRICTION_SMOOTHING_SPEED = 10.0


@dataclass(frozen=True, slots=True)
class HarmonicDrive:
    """A harmonic (strain-wave) gear, SI units, torques at the output unless stated.

    Parameters
    ----------
    name : str
    ratio : float
        Reduction ``N`` (input speed / output speed), > 1.
    wave_generator_inertia : float [kg m^2]
        Referred to the input (wave-generator) side.
    rated_torque, average_torque_limit, repeated_peak_torque, momentary_peak_torque : float [N m]
        Rated torque (at 2000 rpm input), limit for the average torque of a cycle, limit
        for repeated peaks (acceleration/deceleration), limit for momentary (emergency)
        peaks; in this order they may not decrease.
    max_input_speed, average_input_speed_limit : float [rad/s]
    stiffness_k1, stiffness_k2, stiffness_k3 : float [N m/rad]
    break_torque_t1, break_torque_t2 : float [N m]
    hysteresis_loss, lost_motion : float [rad]
    rated_efficiency : float
        Efficiency (0-1) at rated torque, 2000 rpm input, 25 C.
    efficiency_speed_slope : float [1/(rad/s)]
        Change of the rated efficiency per rad/s of input speed above 2000 rpm (< 0).
    efficiency_temperature_slope : float [1/K]
        Change of the rated efficiency per kelvin above 25 C.
    efficiency_torque_factor : tuple of (float, float)
        ``(T / T_rated, factor)`` pairs, increasing, ending at ``(1, 1)``.
    no_load_running_torque : float [N m]
        Referred to the **input**, at 2000 rpm input.
    starting_torque, backdriving_torque : float or None [N m]
        At the input and at the output respectively.
    mass : float or None [kg]
    series, description, notes : str
    joint_classes : tuple of str
    sources : mapping of str to str
    origin : str

    Examples
    --------
    >>> hd = HarmonicDrive(
    ...     "demo", 100.0, 4e-5, 67.0, 108.0, 157.0, 284.0, 586.0, 366.0,
    ...     3.1e4, 5.0e4, 5.7e4, 14.0, 48.0, 2.9e-4, 2.9e-4, 0.67, -4.8e-4, 0.004,
    ...     ((0.5, 0.9), (1.0, 1.0)), 0.2)
    >>> float(hd.deflection(14.0)) == 14.0 / 3.1e4
    True
    """

    name: str
    ratio: float
    wave_generator_inertia: float
    rated_torque: float
    average_torque_limit: float
    repeated_peak_torque: float
    momentary_peak_torque: float
    max_input_speed: float
    average_input_speed_limit: float
    stiffness_k1: float
    stiffness_k2: float
    stiffness_k3: float
    break_torque_t1: float
    break_torque_t2: float
    hysteresis_loss: float
    lost_motion: float
    rated_efficiency: float
    efficiency_speed_slope: float
    efficiency_temperature_slope: float
    efficiency_torque_factor: tuple[tuple[float, float], ...]
    no_load_running_torque: float
    starting_torque: float | None = None
    backdriving_torque: float | None = None
    mass: float | None = None
    series: str = ""
    description: str = ""
    notes: str = ""
    joint_classes: tuple[str, ...] = ()
    sources: Mapping[str, str] = field(default_factory=dict, compare=False, repr=False)
    origin: str = field(default="", compare=False, repr=False)

    SCHEMA: ClassVar[tuple[Quantity, ...]] = (
        Quantity("ratio", "ratio"),
        Quantity("wave_generator_inertia", "wave_generator_inertia_kgcm2", unit="kg cm^2"),
        Quantity("rated_torque", "rated_torque_Nm", unit="N m"),
        Quantity("average_torque_limit", "average_torque_limit_Nm", unit="N m"),
        Quantity("repeated_peak_torque", "repeated_peak_torque_Nm", unit="N m"),
        Quantity("momentary_peak_torque", "momentary_peak_torque_Nm", unit="N m"),
        Quantity("max_input_speed", "max_input_speed_rpm", unit="rpm"),
        Quantity("average_input_speed_limit", "average_input_speed_limit_rpm", unit="rpm"),
        Quantity("stiffness_k1", "stiffness_K1_Nm_per_rad", unit="N m/rad"),
        Quantity("stiffness_k2", "stiffness_K2_Nm_per_rad", unit="N m/rad"),
        Quantity("stiffness_k3", "stiffness_K3_Nm_per_rad", unit="N m/rad"),
        Quantity("break_torque_t1", "break_torque_T1_Nm", unit="N m"),
        Quantity("break_torque_t2", "break_torque_T2_Nm", unit="N m"),
        Quantity("hysteresis_loss", "hysteresis_loss_arcmin", unit="arcmin", sign="nonnegative"),
        Quantity("lost_motion", "lost_motion_arcmin", unit="arcmin", sign="nonnegative"),
        Quantity("rated_efficiency", "rated_efficiency_percent", unit="%"),
        Quantity(
            "efficiency_speed_slope",
            "efficiency_speed_slope_percent_per_krpm",
            unit="%/krpm",
            sign="any",
        ),
        Quantity(
            "efficiency_temperature_slope",
            "efficiency_temperature_slope_percent_per_K",
            unit="%/K",
            sign="any",
        ),
        Quantity(
            "efficiency_torque_factor",
            "efficiency_torque_factor",
            kind="table",
            unit="[T/T_rated, factor]",
        ),
        Quantity("no_load_running_torque", "no_load_running_torque_Nm", unit="N m"),
        Quantity("starting_torque", "starting_torque_Nm", required=False, unit="N m"),
        Quantity("backdriving_torque", "backdriving_torque_Nm", required=False, unit="N m"),
        Quantity("mass", "mass_kg", required=False, unit="kg"),
    )
    TEXT: ClassVar[dict[str, bool]] = {
        "series": False,
        "description": False,
        "notes": False,
        "joint_classes": False,
    }

    def __post_init__(self) -> None:
        where = init_part(self, "harmonic drive")
        if not self.ratio > 1.0:
            raise CatalogError(f"{where}.ratio: must be > 1 (a reduction), got {self.ratio:g}")
        if self.rated_efficiency > 1.0:
            raise CatalogError(
                f"{where}.rated_efficiency_percent: must be <= 100, got "
                f"{100 * self.rated_efficiency:g}"
            )
        check_order(self, self.SCHEMA, "rated_torque", "average_torque_limit")
        check_order(self, self.SCHEMA, "average_torque_limit", "repeated_peak_torque")
        check_order(self, self.SCHEMA, "repeated_peak_torque", "momentary_peak_torque")
        check_order(self, self.SCHEMA, "average_input_speed_limit", "max_input_speed")
        check_order(self, self.SCHEMA, "break_torque_t1", "break_torque_t2", strict=True)
        table = tuple((float(x), float(y)) for x, y in self.efficiency_torque_factor)
        f = f"{where}.efficiency_torque_factor"
        xs = [x for x, _ in table]
        ys = [y for _, y in table]
        if not table or any(b <= a for a, b in pairwise(xs)) or xs[0] <= 0:
            raise CatalogError(f"{f}: T/T_rated must be > 0 and strictly increasing, got {xs}")
        if xs[-1] != 1.0 or ys[-1] != 1.0:
            raise CatalogError(
                f"{f}: must end at [1.0, 1.0] (the factor is 1 at rated torque), got {list(table[-1])}"
            )
        if any(not 0.0 < y <= 1.0 for y in ys) or any(b < a for a, b in pairwise(ys)):
            raise CatalogError(f"{f}: factors must lie in (0, 1] and not decrease, got {ys}")
        object.__setattr__(self, "efficiency_torque_factor", table)

    # -- derived ------------------------------------------------------------------------
    @property
    def estimated_fields(self) -> tuple[str, ...]:
        """Attributes whose value is an engineering estimate."""
        return estimated(self.sources)

    @property
    def spring_constants(self) -> tuple[float, float, float, float, float]:
        """``(K1, K2, K3, T1, T2)`` [N m/rad, N m]: the three-slope curve's constants in the
        order the spring laws of :mod:`hsarm_core.hardware.laws` take them."""
        return (
            self.stiffness_k1,
            self.stiffness_k2,
            self.stiffness_k3,
            self.break_torque_t1,
            self.break_torque_t2,
        )

    @property
    def load_loss(self) -> float:
        """``mu`` of the load-dependent friction loss, calibrated on the rated efficiency.

        :func:`laws.load_loss_from_rated_efficiency
        <hsarm_core.hardware.laws.load_loss_from_rated_efficiency>`:
        ``1 + mu = 1 / eta_r - N T_nl / T_r``, clamped at ``mu >= 0``.
        """
        return float(
            laws.load_loss_from_rated_efficiency(
                self.rated_efficiency, self.ratio, self.no_load_running_torque, self.rated_torque
            )
        )

    # -- stiffness ---------------------------------------------------------------------
    def deflection(self, torque: Any) -> np.ndarray:
        """Output deflection of the three-slope curve (module docstring) [rad].

        :func:`laws.spring_deflection <hsarm_core.hardware.laws.spring_deflection>`.

        Parameters
        ----------
        torque : float or ndarray, any shape [N m] (output)

        Returns
        -------
        theta : ndarray, same shape [rad], odd in ``torque``
        """
        return laws.spring_deflection(np.asarray(torque, dtype=float), *self.spring_constants)

    def torque_from_deflection(self, angle: Any) -> np.ndarray:
        """Output torque for an output deflection: the exact inverse of :meth:`deflection` [N m].

        :func:`laws.spring_torque <hsarm_core.hardware.laws.spring_torque>`.

        Parameters
        ----------
        angle : float or ndarray, any shape [rad]
        """
        return laws.spring_torque(np.asarray(angle, dtype=float), *self.spring_constants)

    def stiffness(self, torque: Any) -> np.ndarray:
        """Local slope ``dT/dtheta`` of the curve at ``torque`` [N m/rad]: K1, K2 or K3.

        :func:`laws.spring_stiffness <hsarm_core.hardware.laws.spring_stiffness>`.
        """
        return laws.spring_stiffness(np.asarray(torque, dtype=float), *self.spring_constants)

    # -- losses ------------------------------------------------------------------------
    def torque_factor(self, output_torque: Any) -> np.ndarray:
        """Compensation factor of the efficiency for ``|T| / T_rated`` (0 at 0, 1 from rated).

        :func:`laws.efficiency_torque_factor <hsarm_core.hardware.laws.efficiency_torque_factor>`.
        """
        return laws.efficiency_torque_factor(
            np.asarray(output_torque, dtype=float), self.rated_torque, self.efficiency_torque_factor
        )

    def efficiency(
        self, input_speed: Any, output_torque: Any, temperature_c: Any = 25.0
    ) -> np.ndarray:
        """Forward efficiency ``eta(n, T, theta)``, broadcast over the arguments.

        ``eta = [eta_r + s_n (|n| - 2000 rpm) + s_theta (theta - 25 C)] * f(|T| / T_rated)``

        with ``eta_r`` the rated efficiency, ``s_n``, ``s_theta`` the entry's speed and
        temperature slopes (:func:`laws.rated_efficiency_at
        <hsarm_core.hardware.laws.rated_efficiency_at>`) and ``f`` the interpolated
        torque-factor table (:meth:`torque_factor`). The temperature correction is
        documented for -10..40 C.

        Parameters
        ----------
        input_speed : float or ndarray [rad/s] (wave generator; sign ignored)
        output_torque : float or ndarray [N m] (sign ignored)
        temperature_c : float or ndarray [deg C]

        Returns
        -------
        eta : ndarray, broadcast shape, in [0, 1]

        Raises
        ------
        ModelError
            For a temperature outside -10..40 C, or where the linear correction would
            leave (0, 1] (far outside the drive's speed range).
        """
        n = np.abs(np.asarray(input_speed, dtype=float))
        temp = np.asarray(temperature_c, dtype=float)
        lo, hi = EFFICIENCY_TEMPERATURE_RANGE_C
        if np.any(temp < lo) or np.any(temp > hi):
            raise ModelError(
                f"{self.name}.efficiency: temperature_c must lie in {lo:g}..{hi:g} C (where the "
                f"linear correction is documented), got {temp.min():g}..{temp.max():g}"
            )
        eta_r = laws.rated_efficiency_at(
            n,
            temp,
            self.rated_efficiency,
            self.efficiency_speed_slope,
            self.efficiency_temperature_slope,
            EFFICIENCY_REFERENCE_SPEED,
            EFFICIENCY_REFERENCE_TEMPERATURE_C,
        )
        if np.any(eta_r <= 0.0) or np.any(eta_r > 1.0):
            raise ModelError(
                f"{self.name}.efficiency: the speed/temperature correction leaves (0, 1] "
                f"(input speed up to {convert(n.max(), 'rad/s', 'rpm'):.0f} rpm, max input speed "
                f"{convert(self.max_input_speed, 'rad/s', 'rpm'):.0f} rpm)"
            )
        return eta_r * self.torque_factor(output_torque)

    def friction_torque(
        self,
        input_speed: Any,
        output_torque: Any = 0.0,
        smoothing_speed: float = FRICTION_SMOOTHING_SPEED,
    ) -> np.ndarray:
        """Drive friction at the input with a smooth sign, for simulation [N m].

        :func:`laws.drive_friction_torque <hsarm_core.hardware.laws.drive_friction_torque>`,
        ``T_f = (T_nl + mu |T_out| / N) tanh(w / w_s)``: ``T_nl`` is the catalogue's
        no-load running torque (referred to the input, at 2000 rpm), used at every speed,
        ``mu`` the :attr:`load_loss`; ``w_s`` rounds the sign change (10 rad/s ~ 95 rpm at
        the wave generator, ~1 rpm at the output). With no output torque (the default),
        the no-load running torque alone.

        Parameters
        ----------
        input_speed : float or ndarray [rad/s]
        output_torque : float or ndarray [N m]
            Transmitted torque at the output (sign ignored).
        smoothing_speed : float [rad/s], > 0
        """
        if not smoothing_speed > 0:
            raise ValueError(f"smoothing_speed: must be > 0, got {smoothing_speed!r}")
        return laws.drive_friction_torque(
            np.asarray(input_speed, dtype=float),
            np.asarray(output_torque, dtype=float),
            self.ratio,
            self.no_load_running_torque,
            self.load_loss,
            smoothing_speed,
        )

    def input_speed(self, output_speed: Any) -> np.ndarray:
        """Wave-generator speed ``N w_out`` [rad/s]."""
        return self.ratio * np.asarray(output_speed, dtype=float)


def harmonic_drive_from_dict(
    name: str, data: Mapping[str, Any], *, section: str = "harmonic_drives"
) -> HarmonicDrive:
    """A :class:`HarmonicDrive` from a catalogue mapping (YAML units in the keys).

    Raises
    ------
    CatalogError
        Naming ``<section>.<name>.<key>``.
    """
    origin = f"{section}.{name}"
    kwargs, sources = parse_entry(data, origin, HarmonicDrive.SCHEMA, text=HarmonicDrive.TEXT)
    return HarmonicDrive(name=name, sources=sources, origin=origin, **kwargs)
