"""The drive-train laws, each written once over the scalar backend.

Every function takes scalars of :mod:`hsarm_core.backend`: a Python float, a NumPy array
(any shape, broadcast elementwise) or a CasADi ``SX``/``MX`` expression, for the
arguments and the constants alike. The hardware models (:class:`~hsarm_core.hardware.
ServoMotor`, :class:`~hsarm_core.hardware.HarmonicDrive`,
:class:`~hsarm_core.hardware.JointHardware`), the simulation's drive-train arrays
(:class:`~hsarm_core.simulate.DriveTrain`) and the symbolic plant
(:mod:`hsarm_core.simulate.plant`) all call these functions, so a law is changed, or a
new one (hysteresis, an efficiency map, a torque-speed envelope) added, in one place.
Callers reach them as ``laws.<name>`` (module attribute), so a test may replace one.

SI units throughout: rad, rad/s, N m, N m/rad, A, V, ohm, W.

* **Three-slope torsional stiffness** of a harmonic drive (the makers' catalogue
  convention, [hd-csf-catalogue]): output torque ``T`` against output
  deflection ``theta`` with slopes ``K1, K2, K3`` and break torques ``T1 < T2``, odd in
  ``T`` — :func:`spring_deflection`, :func:`spring_torque`, :func:`spring_stiffness`,
  :func:`spring_slope`, :func:`spring_energy`, :func:`spring_break_deflections`.
* **Motor**: ``tau = Kt i`` (:func:`motor_torque`, :func:`motor_current`), the copper loss
  ``P = R_eff i^2`` (:func:`copper_loss`, (2.3.1) with ``k = Kt / sqrt(R_eff)``) and
  the terminal voltage ``V = R_v i + L_v di/dt + Ke w`` (:func:`terminal_voltage`, and
  :func:`current_at_voltage`, the same law solved for the current).
* **Drive losses**: the no-load running torque plus a load-dependent loss with a smooth
  sign (:func:`drive_friction_torque`), its load coefficient calibrated on the rated
  efficiency (:func:`load_loss_from_rated_efficiency`), and the catalogue efficiency
  ``eta(n, T, theta)`` (:func:`rated_efficiency_at`, :func:`efficiency_torque_factor`),
  and the input torque that passes an output torque through a gear of efficiency ``eta``
  (:func:`geared_input_torque`).
* **Command chain**: the output torque the D/A span and the amplifier's peak current allow
  (:func:`commanded_torque_limit`).
* **Sensor**: the counts of an incremental sensor and the angle they read
  (:func:`sensor_counts`, :func:`sensor_reading`), and its accuracy class as a periodic
  reading error (:func:`sensor_periodic_error`).
* **Drive hysteresis**: one Maxwell-slip (elasto-plastic) element in parallel with the
  spring, [tjahjowidodo2013] (:func:`hysteresis_parameters`,
  :func:`hysteresis_torque_update`, :func:`hysteresis_cycle_energy`), and the efficiency
  map as a drive loss (:func:`efficiency_loss_torque`).
"""

from __future__ import annotations

from collections.abc import Sequence

from ..backend import Scalar, fabs, floor, fmax, fmin, interp, sign, sin, tanh, where

__all__ = [
    "commanded_torque_limit",
    "copper_loss",
    "current_at_voltage",
    "drive_friction_torque",
    "efficiency_loss_torque",
    "efficiency_torque_factor",
    "geared_input_torque",
    "hysteresis_cycle_energy",
    "hysteresis_parameters",
    "hysteresis_torque_update",
    "load_loss_from_rated_efficiency",
    "motor_current",
    "motor_torque",
    "rated_efficiency_at",
    "sensor_counts",
    "sensor_periodic_error",
    "sensor_reading",
    "spring_break_deflections",
    "spring_deflection",
    "spring_energy",
    "spring_slope",
    "spring_stiffness",
    "spring_torque",
    "terminal_voltage",
]


# --------------------------------------------------------------------------- the spring


def spring_break_deflections(
    k1: Scalar, k2: Scalar, t1: Scalar, t2: Scalar
) -> tuple[Scalar, Scalar]:
    """Deflections at the break torques of the three-slope curve [rad].

    ``theta1 = T1 / K1``, ``theta2 = theta1 + (T2 - T1) / K2``.

    Parameters
    ----------
    k1, k2 : scalar [N m/rad]
        Slopes of the first two pieces.
    t1, t2 : scalar [N m]
        Break torques, ``0 < T1 < T2``.

    Returns
    -------
    theta1, theta2 : scalar [rad]

    Examples
    --------
    >>> [round(th, 12) for th in spring_break_deflections(3.1e4, 5.0e4, 14.0, 48.0)]  # CSF-25
    [0.000451612903, 0.001131612903]
    """
    th1 = t1 / k1
    return th1, th1 + (t2 - t1) / k2


def spring_deflection(
    torque: Scalar, k1: Scalar, k2: Scalar, k3: Scalar, t1: Scalar, t2: Scalar
) -> Scalar:
    """Output deflection of a harmonic drive under an output torque [rad].

    The catalogue's three-slope curve ([hd-csf-catalogue]), odd in ``T``::

        theta = T / K1                                   |T| <= T1
        theta = T1/K1 + (|T| - T1)/K2                    T1 < |T| <= T2
        theta = T1/K1 + (T2 - T1)/K2 + (|T| - T2)/K3     |T| > T2

    Parameters
    ----------
    torque : scalar [N m]
        At the output, input locked.
    k1, k2, k3 : scalar [N m/rad]
    t1, t2 : scalar [N m]

    Returns
    -------
    theta : scalar [rad], like ``torque``

    Examples
    --------
    >>> round(float(spring_deflection(30.0, 3.1e4, 5.0e4, 5.7e4, 14.0, 48.0)), 12)  # 14/K1 + 16/K2
    0.000771612903
    """
    th1, th2 = spring_break_deflections(k1, k2, t1, t2)
    a = fabs(torque)
    theta = where(a <= t1, a / k1, where(a <= t2, th1 + (a - t1) / k2, th2 + (a - t2) / k3))
    return sign(torque) * theta


def spring_torque(
    deflection: Scalar, k1: Scalar, k2: Scalar, k3: Scalar, t1: Scalar, t2: Scalar
) -> Scalar:
    """Output torque of a harmonic drive at an output deflection [N m].

    The exact inverse of :func:`spring_deflection`::

        T = K1 |theta|                         |theta| <= theta1
        T = T1 + K2 (|theta| - theta1)         theta1 < |theta| <= theta2
        T = T2 + K3 (|theta| - theta2)         |theta| > theta2

    times ``sign(theta)``, with the break deflections of :func:`spring_break_deflections`.

    Parameters
    ----------
    deflection : scalar [rad]
        Output deflection (motor angle / N minus link angle, input side locked).
    k1, k2, k3 : scalar [N m/rad]
    t1, t2 : scalar [N m]

    Returns
    -------
    T : scalar [N m], like ``deflection``

    Examples
    --------
    >>> round(float(spring_torque(14 / 3.1e4 + 16 / 5.0e4, 3.1e4, 5.0e4, 5.7e4, 14.0, 48.0)), 9)
    30.0
    """
    th1, th2 = spring_break_deflections(k1, k2, t1, t2)
    a = fabs(deflection)
    t = where(a <= th1, k1 * a, where(a <= th2, t1 + k2 * (a - th1), t2 + k3 * (a - th2)))
    return sign(deflection) * t


def spring_slope(
    deflection: Scalar, k1: Scalar, k2: Scalar, k3: Scalar, t1: Scalar, t2: Scalar
) -> Scalar:
    """Local slope ``dT/dtheta`` of the three-slope curve at a deflection [N m/rad].

    ``K1``, ``K2`` or ``K3`` of the piece ``|theta|`` lies on (the left piece at a break).

    Parameters
    ----------
    deflection : scalar [rad]
    k1, k2, k3 : scalar [N m/rad]
    t1, t2 : scalar [N m]

    Examples
    --------
    >>> float(spring_slope(-1e-3, 3.1e4, 5.0e4, 5.7e4, 14.0, 48.0))
    50000.0
    """
    th1, th2 = spring_break_deflections(k1, k2, t1, t2)
    a = fabs(deflection)
    return where(a <= th1, k1, where(a <= th2, k2, k3))


def spring_stiffness(
    torque: Scalar, k1: Scalar, k2: Scalar, k3: Scalar, t1: Scalar, t2: Scalar
) -> Scalar:
    """Local slope ``dT/dtheta`` of the three-slope curve at an output torque [N m/rad].

    ``K1`` for ``|T| <= T1``, ``K2`` for ``T1 < |T| <= T2``, ``K3`` above.

    Parameters
    ----------
    torque : scalar [N m]
    k1, k2, k3 : scalar [N m/rad]
    t1, t2 : scalar [N m]

    Examples
    --------
    >>> float(spring_stiffness(60.0, 3.1e4, 5.0e4, 5.7e4, 14.0, 48.0))
    57000.0
    """
    a = fabs(torque)
    return where(a <= t1, k1, where(a <= t2, k2, k3))


def spring_energy(
    deflection: Scalar, k1: Scalar, k2: Scalar, k3: Scalar, t1: Scalar, t2: Scalar
) -> Scalar:
    """Elastic energy ``E = integral_0^|theta| T(x) dx`` of the three-slope spring [J].

    Piece by piece, with ``theta1, theta2`` of :func:`spring_break_deflections`::

        E = K1 a^2 / 2                                        a <= theta1
        E = E1 + T1 (a - theta1) + K2 (a - theta1)^2 / 2      theta1 < a <= theta2
        E = E2 + T2 (a - theta2) + K3 (a - theta2)^2 / 2      a > theta2

    with ``a = |theta|``, ``E1 = K1 theta1^2 / 2`` and ``E2`` the second line at ``theta2``.

    Parameters
    ----------
    deflection : scalar [rad]
    k1, k2, k3 : scalar [N m/rad]
    t1, t2 : scalar [N m]

    Examples
    --------
    >>> float(spring_energy(-2e-4, 3.1e4, 5.0e4, 5.7e4, 14.0, 48.0))  # K1 a^2 / 2
    0.00062
    """
    th1, th2 = spring_break_deflections(k1, k2, t1, t2)
    a = fabs(deflection)
    e1 = 0.5 * k1 * th1**2
    e2 = e1 + t1 * (th2 - th1) + 0.5 * k2 * (th2 - th1) ** 2
    return where(
        a <= th1,
        0.5 * k1 * a**2,
        where(
            a <= th2,
            e1 + t1 * (a - th1) + 0.5 * k2 * (a - th1) ** 2,
            e2 + t2 * (a - th2) + 0.5 * k3 * (a - th2) ** 2,
        ),
    )


# --------------------------------------------------------------------------- the motor


def motor_torque(current: Scalar, torque_constant: Scalar) -> Scalar:
    """Motor torque ``tau = Kt i`` [N m] (magnetic saturation ignored).

    Parameters
    ----------
    current : scalar [A]
        rms phase current for a sinusoidal three-phase motor.
    torque_constant : scalar [N m/A]

    Examples
    --------
    >>> motor_torque(2.0, 0.06)
    0.12
    """
    return torque_constant * current


def motor_current(torque: Scalar, torque_constant: Scalar) -> Scalar:
    """Motor current ``i = tau / Kt`` [A], the inverse of :func:`motor_torque`.

    Examples
    --------
    >>> motor_current(0.12, 0.06)
    2.0
    """
    return torque / torque_constant


def copper_loss(current: Scalar, resistance: Scalar) -> Scalar:
    """Power dissipated in the winding, ``P = R_eff i^2`` [W].

    With ``i = tau / Kt`` this is ``tau^2 / k^2``, ``k = Kt / sqrt(R_eff)`` the motor
    constant of (2.3.1).

    Parameters
    ----------
    current : scalar [A]
    resistance : scalar [ohm]
        ``R_eff``: ``R`` for the DC conventions, ``1.5 R`` (phase to phase) for a
        sinusoidal three-phase motor with rms phase current
        (:attr:`ServoMotor.copper_loss_resistance
        <hsarm_core.hardware.ServoMotor.copper_loss_resistance>`).

    Examples
    --------
    >>> copper_loss(2.0, 3.5)
    14.0
    """
    return resistance * current * current


def terminal_voltage(
    current: Scalar,
    speed: Scalar,
    resistance: Scalar,
    back_emf_constant: Scalar,
    inductance: Scalar = 0.0,
    di_dt: Scalar = 0.0,
) -> Scalar:
    """Motor terminal voltage ``V = R_v i + L_v di/dt + Ke w`` [V].

    The DC motor's voltage equation; a sinusoidal three-phase motor fits it with the rms
    line-to-line voltage, ``R_v = (sqrt(3)/2) R`` and ``L_v = (sqrt(3)/2) L`` (``R``, ``L``
    phase to phase, ``i`` rms, current on the q axis, the ``w_e L i`` quadrature drop
    neglected), see :meth:`ServoMotor.voltage <hsarm_core.hardware.ServoMotor.voltage>`.

    Parameters
    ----------
    current : scalar [A]
    speed : scalar [rad/s]
        Motor shaft.
    resistance : scalar [ohm]
        ``R_v`` (:attr:`ServoMotor.voltage_drop_resistance
        <hsarm_core.hardware.ServoMotor.voltage_drop_resistance>`).
    back_emf_constant : scalar [V s/rad]
    inductance : scalar [H]
        ``L_v``; with ``di_dt`` 0 (the default) the inductive drop vanishes.
    di_dt : scalar [A/s]

    Examples
    --------
    >>> terminal_voltage(2.0, 100.0, 3.5, 0.035)  # 3.5 * 2 + 0.035 * 100
    10.5
    """
    drop = resistance * current + inductance * di_dt
    return drop + back_emf_constant * speed


def current_at_voltage(
    voltage: Scalar, speed: Scalar, resistance: Scalar, back_emf_constant: Scalar
) -> Scalar:
    """The current a terminal voltage drives at a speed, ``i = (V - Ke w) / R_v`` [A].

    :func:`terminal_voltage` solved for the current (``di/dt = 0``): the supply-voltage
    limit of the current against the back EMF.

    Examples
    --------
    >>> current_at_voltage(10.5, 100.0, 3.5, 0.035)
    2.0
    """
    return (voltage - back_emf_constant * speed) / resistance


# --------------------------------------------------------------------------- drive losses


def drive_friction_torque(
    input_speed: Scalar,
    output_torque: Scalar,
    ratio: Scalar,
    no_load_torque: Scalar,
    load_loss: Scalar,
    smoothing_speed: Scalar,
) -> Scalar:
    """Friction torque of a harmonic drive at its input, with a smooth sign [N m].

    ``T_f = (T_nl + mu |T_out| / N) tanh(w / w_s)``: the catalogue's no-load running torque
    ``T_nl`` (referred to the input, at 2000 rpm, used at every speed) plus a Coulomb-like
    loss proportional to the transmitted torque ``T_out / N``; ``w_s`` rounds the sign
    change. Its limits: ``+/-(T_nl + mu |T_out| / N)`` for ``|w| >> w_s``, 0 at ``w = 0``.

    Parameters
    ----------
    input_speed : scalar [rad/s]
        Wave generator (motor shaft).
    output_torque : scalar [N m]
        Transmitted torque at the output (sign ignored).
    ratio : scalar
        ``N``.
    no_load_torque : scalar [N m]
        ``T_nl`` at the input.
    load_loss : scalar
        ``mu`` (:func:`load_loss_from_rated_efficiency`).
    smoothing_speed : scalar [rad/s], > 0

    Examples
    --------
    >>> round(float(drive_friction_torque(1e4, 67.0, 100.0, 0.195, 0.2, 10.0)), 12)
    0.329
    """
    magnitude = no_load_torque + load_loss * fabs(output_torque) / ratio
    return magnitude * tanh(input_speed / smoothing_speed)


def load_loss_from_rated_efficiency(
    rated_efficiency: Scalar, ratio: Scalar, no_load_torque: Scalar, rated_torque: Scalar
) -> Scalar:
    """The load coefficient ``mu`` of :func:`drive_friction_torque` that meets the rated efficiency.

    At the rated point (rated output torque ``T_r``, speed well above ``w_s``) the output
    power over the input power is ``(T_r / N) / (T_r (1 + mu) / N + T_nl) = eta_r``, so
    ``1 + mu = 1 / eta_r - N T_nl / T_r``; clamped at ``mu >= 0`` (a drive whose no-load
    torque alone explains its losses).

    Parameters
    ----------
    rated_efficiency : scalar
        ``eta_r`` (0-1).
    ratio : scalar
    no_load_torque : scalar [N m]
        At the input.
    rated_torque : scalar [N m]
        At the output.

    Examples
    --------
    >>> round(float(load_loss_from_rated_efficiency(0.5, 100.0, 0.5, 100.0)), 12)
    0.5
    """
    return fmax(1.0 / rated_efficiency - ratio * no_load_torque / rated_torque - 1.0, 0.0)


def rated_efficiency_at(
    input_speed: Scalar,
    temperature_c: Scalar,
    rated_efficiency: Scalar,
    speed_slope: Scalar,
    temperature_slope: Scalar,
    reference_speed: Scalar,
    reference_temperature_c: Scalar,
) -> Scalar:
    """The catalogue efficiency at rated torque, corrected for speed and temperature.

    ``eta_r + s_n (|n| - n_ref) + s_theta (theta - theta_ref)`` ([hd-csf-catalogue]:
    the makers' curves, linearised; ``n_ref = 2000 rpm``, ``theta_ref = 25 C``).

    Parameters
    ----------
    input_speed : scalar [rad/s] (sign ignored)
    temperature_c : scalar [deg C]
    rated_efficiency : scalar
    speed_slope : scalar [1/(rad/s)]
    temperature_slope : scalar [1/K]
    reference_speed : scalar [rad/s]
    reference_temperature_c : scalar [deg C]
    """
    return (
        rated_efficiency
        + speed_slope * (fabs(input_speed) - reference_speed)
        + temperature_slope * (temperature_c - reference_temperature_c)
    )


def efficiency_torque_factor(
    output_torque: Scalar, rated_torque: Scalar, table: Sequence[tuple[float, float]]
) -> Scalar:
    """The makers' efficiency compensation factor for the load, ``f(|T| / T_rated)``.

    Interpolated linearly in the table ``(T / T_rated, factor)`` ([hd-csf-catalogue]), 0 at zero torque and the table's last factor (1) from rated torque up.

    Parameters
    ----------
    output_torque : scalar [N m] (sign ignored)
    rated_torque : float [N m]
    table : sequence of (float, float)
        Increasing ``T / T_rated``, ending at ``(1, 1)``.

    Examples
    --------
    >>> float(efficiency_torque_factor(-20.0, 40.0, ((0.5, 0.9), (1.0, 1.0))))
    0.9
    """
    xs = [0.0] + [float(p[0]) for p in table]
    ys = [0.0] + [float(p[1]) for p in table]
    return interp(fabs(output_torque) / rated_torque, xs, ys)


def efficiency_loss_torque(
    input_speed: Scalar,
    output_torque: Scalar,
    ratio: Scalar,
    rated_torque: Scalar,
    rated_efficiency: Scalar,
    table: Sequence[tuple[float, float]],
    smoothing_speed: Scalar,
) -> Scalar:
    """The drive loss at the input that the efficiency map implies, with a smooth sign [N m].

    With ``eta = eta_r f(x)``, ``x = |T_out| / T_rated`` (``eta_r`` the rated efficiency at
    the speed and temperature, :func:`rated_efficiency_at`; ``f`` the torque factor,
    :func:`efficiency_torque_factor`), the input torque of a forward-driving drive is
    ``T_out / (N eta)``, so the loss is::

        T_loss = (T_rated / N) (g(x) / eta_r - x) tanh(w / w_s),   g(x) = x / f(x)

    ``f`` is linear through zero below the table's first point ``(x1, y1)``, so
    ``g = x1 / y1`` there: the loss stays finite at zero torque (the map's no-load loss,
    ``T_rated x1 / (N y1 eta_r)``). At the rated point (``x = 1``) the loss is
    ``(T_rated / N)(1 / eta_r - 1)``. The same magnitude is used when the load drives the
    motor (the catalogue gives no back-driving efficiency map).

    Parameters
    ----------
    input_speed : scalar [rad/s]
    output_torque : scalar [N m] (sign ignored)
    ratio : scalar
    rated_torque : scalar [N m]
    rated_efficiency : scalar
        ``eta_r`` at the speed and temperature (0-1).
    table : sequence of (float, float)
        The torque-factor table (as :func:`efficiency_torque_factor`).
    smoothing_speed : scalar [rad/s], > 0

    Examples
    --------
    >>> round(float(efficiency_loss_torque(1e4, 40.0, 100.0, 40.0, 0.8, ((0.5, 0.9), (1.0, 1.0)), 10.0)), 12)
    0.1
    """
    x = fabs(output_torque) / rated_torque
    x1 = float(table[0][0])
    xs = [float(p[0]) for p in table]
    ys = [float(p[1]) for p in table]
    xc = fmax(x, x1)
    g = xc / interp(xc, xs, ys)
    return (rated_torque / ratio) * (g / rated_efficiency - x) * tanh(input_speed / smoothing_speed)


def geared_input_torque(
    output_torque: Scalar, input_speed: Scalar, ratio: Scalar, efficiency: Scalar
) -> Scalar:
    """The input torque that carries ``output_torque`` through a gear of efficiency ``eta``.

    Driving (power flowing from the input to the output, ``T_out w > 0``) the input
    supplies the loss, ``T_in = T_out / (N eta)``; back-driven (the load drives,
    ``T_out w < 0``) the loss is taken from the load and the input holds only
    ``T_in = eta T_out / N`` (the same efficiency both ways: the catalogue gives no
    back-driving efficiency, [hd-csf-catalogue]); at rest (``w = 0``, no power flows)
    ``T_out / N``.

    Parameters
    ----------
    output_torque : scalar [N m]
    input_speed : scalar [rad/s]
        Its sign against the torque's says who drives.
    ratio : scalar
        ``N``.
    efficiency : scalar
        ``eta`` in (0, 1].

    Examples
    --------
    >>> [round(float(geared_input_torque(80.0, w, 100.0, 0.8)), 12) for w in (1.0, -1.0, 0.0)]
    [1.0, 0.64, 0.8]
    """
    power = output_torque * input_speed
    factor = where(power > 0.0, 1.0 / efficiency, where(power < 0.0, efficiency, 1.0))
    return factor * output_torque / ratio


# --------------------------------------------------------------------------- hysteresis


def hysteresis_parameters(
    hysteresis_loss: Scalar,
    lost_motion: Scalar,
    k1: Scalar,
    k2: Scalar,
    k3: Scalar,
    t1: Scalar,
    t2: Scalar,
) -> tuple[Scalar, Scalar]:
    """Slip torque ``H`` and stick stiffness ``k_h`` of the drive's hysteresis element.

    One Maxwell-slip (elasto-plastic) element in parallel with the three-slope spring
    ([tjahjowidodo2013] model a harmonic drive's hysteresis with a bank of such elements;
    one is used here): the drive torque is ``T(delta) + h`` with ``|h| <= H`` and ``h``
    following the deflection with the stiffness ``k_h`` while it sticks
    (:func:`hysteresis_torque_update`). Its two catalogue numbers fix it:

    * **hysteresis loss** ``theta_h``: the width at zero torque of the loop of a load cycle
      0 -> +T -> 0 -> -T -> 0 ([hd-csf-catalogue] convention). On the unloading branch the
      element has slipped, ``T(delta) - H = 0``, so the width is ``2 T^-1(H)`` and
      ``H = T(theta_h / 2)`` (the spring law :func:`spring_torque`);
    * **lost motion** ``theta_lm``: taken as the stick range ``2 r`` of the element, the
      deflection after a reversal over which the drive is stiffer (``K + k_h``) before the
      element slips, so ``r = theta_lm / 2`` and ``k_h = H / r`` (a modelling choice:
      the catalogue measures its lost motion at a small torque, about 4 % of the rated
      torque, [hd-csf-catalogue]; with ``theta_h = theta_lm`` and ``theta_h / 2`` on the
      first slope, ``k_h = K1``).

    Parameters
    ----------
    hysteresis_loss, lost_motion : scalar [rad], > 0
    k1, k2, k3 : scalar [N m/rad]
    t1, t2 : scalar [N m]

    Returns
    -------
    H : scalar [N m]
    k_h : scalar [N m/rad]

    Examples
    --------
    >>> H, k = hysteresis_parameters(2.9e-4, 2.9e-4, 3.1e4, 5.0e4, 5.7e4, 14.0, 48.0)
    >>> round(float(H), 9), round(float(k), 6)  # K1 theta_h / 2; k_h = K1
    (4.495, 31000.0)
    """
    H = spring_torque(0.5 * hysteresis_loss, k1, k2, k3, t1, t2)
    return H, H / (0.5 * lost_motion)


def hysteresis_torque_update(
    torque: Scalar, deflection_change: Scalar, stiffness: Scalar, slip_torque: Scalar
) -> Scalar:
    """The hysteresis element's torque after a change of deflection [N m].

    ``h_(k+1) = clip(h_k + k_h (delta_(k+1) - delta_k), -H, H)``: the stop operator of
    the elasto-plastic element (:func:`hysteresis_parameters`), exact for a deflection
    that changes monotonically over the step.

    Parameters
    ----------
    torque : scalar [N m]
        ``h_k``, in ``[-H, H]``.
    deflection_change : scalar [rad]
    stiffness : scalar [N m/rad]
        ``k_h``.
    slip_torque : scalar [N m]
        ``H``.

    Examples
    --------
    >>> float(hysteresis_torque_update(1.0, 1e-4, 3.1e4, 4.5))  # 1 + 3.1, below H
    4.1
    >>> float(hysteresis_torque_update(4.1, 1e-4, 3.1e4, 4.5))  # slips at H
    4.5
    """
    return fmin(fmax(torque + stiffness * deflection_change, -slip_torque), slip_torque)


def hysteresis_cycle_energy(amplitude: Scalar, stiffness: Scalar, slip_torque: Scalar) -> Scalar:
    """Energy the hysteresis element dissipates in one deflection cycle ``+/-A`` [J].

    The element's loop is a parallelogram: sticking over ``2 r = 2 H / k_h`` after each
    reversal, slipping at ``+/-H`` for the rest, so its area is ``4 H (A - H / k_h)``
    when ``A > H / k_h`` (0 otherwise: it never slips). The spring's own curve encloses
    no area, so this is the area of the drive's whole loop.

    Examples
    --------
    >>> round(float(hysteresis_cycle_energy(1e-3, 3.1e4, 4.5)), 12)  # 4 x 4.5 x (1e-3 - 4.5/3.1e4)
    0.015387096774
    """
    return fmax(4.0 * slip_torque * (amplitude - slip_torque / stiffness), 0.0)


# --------------------------------------------------------------------------- command chain


def commanded_torque_limit(
    ratio: Scalar,
    torque_constant: Scalar,
    current_gain: Scalar,
    dac_min: Scalar,
    dac_max: Scalar,
    peak_current: Scalar,
) -> Scalar:
    """Largest output torque the command chain can ask for [N m]: ``N Kt min(g V_dac, I_peak)``.

    ``V_dac = min(|V_min|, V_max)`` is the smaller magnitude of the D/A's two ends (so the
    limit is symmetric), ``g`` the amplifier's current gain in current mode and ``I_peak``
    its peak current: the controller's output saturation.

    Parameters
    ----------
    ratio : scalar
    torque_constant : scalar [N m/A]
    current_gain : scalar [A/V]
    dac_min, dac_max : scalar [V]
        Lowest output and highest output (top code) of the D/A.
    peak_current : scalar [A]

    Examples
    --------
    >>> round(float(commanded_torque_limit(100.0, 0.26, 0.6, -10.0, 9.995, 6.0)), 9)
    155.922
    """
    v = fmin(fabs(dac_min), dac_max)
    return ratio * torque_constant * fmin(current_gain * v, peak_current)


# --------------------------------------------------------------------------- sensor


def sensor_counts(angle: Scalar, resolution: Scalar, offset: Scalar = 0.0) -> Scalar:
    """Edges of an incremental sensor passed from zero, ``floor((angle - offset) / resolution)``.

    Edges sit at fixed shaft positions ``offset + k resolution``; an angle within 1e-9
    count of an edge counts as past it, so that ``k resolution`` gives ``k`` despite
    rounding. A float (integer-valued); not wrapped to the counter's range.

    Parameters
    ----------
    angle : scalar [rad]
        Motor shaft.
    resolution : scalar [rad]
        One count.
    offset : scalar [rad]
        Position of the edge grid.

    Examples
    --------
    >>> float(sensor_counts(3 * 0.001, 0.001)), float(sensor_counts(-0.0005, 0.001))
    (3.0, -1.0)
    """
    return floor((angle - offset) / resolution + 1e-9)


def sensor_reading(angle: Scalar, resolution: Scalar, offset: Scalar = 0.0) -> Scalar:
    """The angle an incremental sensor reads, ``counts resolution + offset`` [rad].

    Within one count below the truth (:func:`sensor_counts`).

    Examples
    --------
    >>> float(sensor_reading(0.00349, 0.001))
    0.003
    """
    return sensor_counts(angle, resolution, offset) * resolution + offset


def dac_code(volts: Scalar, min_voltage: Scalar, step: Scalar, n_codes: Scalar) -> Scalar:
    """The D/A converter's code for a requested voltage: the nearest step, saturated.

    ``clip(floor((V - V_min) / step + 1/2), 0, n_codes - 1)`` (a half step rounds up).

    Examples
    --------
    >>> float(dac_code(0.26, -10.0, 20.0 / 4096, 4096))
    2101.0
    """
    return fmin(fmax(floor((volts - min_voltage) / step + 0.5), 0.0), n_codes - 1)


def dac_saturated(volts: Scalar, min_voltage: Scalar, max_output: Scalar, step: Scalar) -> Scalar:
    """1 where a requested voltage lies outside the D/A output span (half a step of margin),
    else 0."""
    outside = (volts < min_voltage - 0.5 * step) + (volts > max_output + 0.5 * step)
    return where(outside, 1.0, 0.0)


def sensor_periodic_error(
    angle: Scalar, amplitude: Scalar, cycles_per_rev: Scalar, phase: Scalar
) -> Scalar:
    """Reading error of a sensor's accuracy class, ``A sin(c angle + phase)`` [rad].

    A position-dependent error repeating ``c`` times per shaft revolution: a resolver's
    error is dominated by its first harmonics per revolution (here ``c = 2``), an
    encoder's by the line-to-line division error (``c`` = lines per revolution). ``A`` is
    the class's +/- limit; the phase is a property of the sensor (seeded per robot).

    Parameters
    ----------
    angle : scalar [rad]
        Motor shaft.
    amplitude : scalar [rad]
    cycles_per_rev : scalar
    phase : scalar [rad]

    Examples
    --------
    >>> round(float(sensor_periodic_error(0.25 * 3.141592653589793, 1e-3, 2.0, 0.0)), 12)
    0.001
    """
    return amplitude * sin(cycles_per_rev * angle + phase)
