"""Running a move: :func:`simulate_move` (one run) and :func:`simulate_batch` (n noise realisations)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..arm import Arm
from ..control import PIDGains
from ..dynamics import gravity_torques, mass_matrix
from ..errors import ModelError
from ..hardware import apply_hardware, laws
from ..kinematics import forward_kinematics
from ..trajectory import Trajectory
from .config import (
    DriveTrain,
    SimulationConfig,
    default_gains,
    nominal_configuration,
    required_substeps,
)
from .plant import INPUT, PARAM, SIGNAL, STATE, compiled_plant, measured_angle
from .result import SimulationResult

__all__ = ["run_seeds", "simulate_batch", "simulate_move"]


@dataclass(frozen=True, slots=True, eq=False)
class _Plan:
    """Everything a run needs, picklable (no hardware objects): what a worker receives."""

    arm: Arm  # plant arm: payload and hardware applied
    dt: DriveTrain
    cfg: SimulationConfig
    t: np.ndarray
    q_des: np.ndarray
    qd_des: np.ndarray
    qdd_des: np.ndarray
    inputs: np.ndarray  # (m, n_input) in actuator coordinates
    gains: tuple[np.ndarray, np.ndarray, np.ndarray]
    alpha: np.ndarray
    damping: np.ndarray
    tool_des: np.ndarray  # (m, 4, 4): the commanded tool pose at each sample


def _broadcast_gains(gains: PIDGains, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if not isinstance(gains, PIDGains):
        raise ModelError(f"gains: expected PIDGains, got {type(gains).__name__}")
    if gains.n_joints not in (1, n):
        raise ModelError(f"gains: expected {n} joints (or scalars), got {gains.n_joints}")
    if not gains.is_stable():
        bad = (np.flatnonzero(~gains.joint_stable()) + 1).tolist()
        raise ModelError(
            f"gains: the unit-mass loop is unstable for joints {bad} (Routh-Hurwitz, (3.2.9)-(3.2.12))"
        )
    return tuple(np.broadcast_to(g, (n,)).astype(float) for g in (gains.kp, gains.kv, gains.ki))  # type: ignore[return-value]


def _plan(
    arm: Arm,
    hardware: Sequence[Any],
    trajectory: Trajectory,
    gains: PIDGains | None,
    cfg: SimulationConfig,
    alpha: Any,
    disturbance: Any,
) -> _Plan:
    if not isinstance(trajectory, Trajectory):
        raise ModelError(
            f"trajectory: expected a hsarm_core.trajectory.Trajectory, got {type(trajectory).__name__}"
        )
    hw = tuple(hardware)
    n = arm.n_joints
    if len(hw) != n:
        raise ModelError(f"hardware: expected {n} JointHardware (one per joint), got {len(hw)}")
    if trajectory.n_joints != n:
        raise ModelError(f"trajectory: expected {n} joints, got {trajectory.n_joints}")
    dt = DriveTrain.from_hardware(hw)
    base = arm.with_payload(cfg.payload_kg) if cfg.payload_kg > 0 else arm
    plant_arm = apply_hardware(base, hw)
    Ts = cfg.servo_period
    steps = math.ceil((trajectory.duration + cfg.hold_time) / Ts - 1e-9)
    t = Ts * np.arange(steps + 1, dtype=float)
    q_des, qd_des, qdd_des = trajectory.evaluate(t)
    q0 = q_des[0]
    q_nom = nominal_configuration(plant_arm)
    M_nom, M0 = mass_matrix(
        plant_arm, np.stack([q_nom, q0]), coordinates="actuator", include_drive_inertia=False
    )
    JL = np.diag(M0).copy()
    if not cfg.rigid:
        need = required_substeps(plant_arm, dt, Ts, link_inertia=JL)
        if need > cfg.substeps:
            w = Ts / cfg.substeps
            raise ModelError(
                f"config.substeps: {cfg.substeps} steps of {w * 1e3:.3g} ms do not resolve the "
                f"fastest drive mode of this arm; need at least {need} per {Ts * 1e3:g} ms servo period"
            )
    Pinv = np.linalg.inv(plant_arm.actuator_matrix)
    phi_d = (q_des - plant_arm.actuator_offset) @ Pinv.T
    phid_d = qd_des @ Pinv.T
    phidd_d = qdd_des @ Pinv.T
    m = t.size
    if disturbance is None:
        dist = np.zeros((m, n))
    else:
        d = np.asarray(disturbance, dtype=float)
        if d.shape == (n,):
            dist = np.broadcast_to(d, (m, n)).copy()
        elif d.shape == (m, n):
            dist = d.copy()
        else:
            raise ModelError(
                f"disturbance: expected shape ({n},) or ({m}, {n}) [N m], got {d.shape}"
            )
    # the up/down counter is read every period and extended in software: fine while the
    # motor turns less than half the counter's range per period
    half_range = 2.0 ** (dt.counter_bits - 1) * dt.sensor_resolution
    w_max = np.max(np.abs(phid_d), axis=0) * dt.ratio * 2.0
    if np.any(w_max * Ts >= half_range):
        j = int(np.argmax(w_max * Ts / half_range)) + 1
        raise ModelError(
            f"hardware[{j - 1}].sensor: the counter wraps within one servo period at this speed"
        )
    if gains is None:
        gains = default_gains(plant_arm, dt, Ts)
    kp, kv, ki = _broadcast_gains(gains, n)
    Jr = dt.reflected_inertia
    if alpha is None:
        alpha = np.diag(M_nom) + Jr
    alpha = np.asarray(alpha, dtype=float)
    if alpha.shape != (n,) or np.any(~np.isfinite(alpha)) or np.any(alpha <= 0):
        raise ModelError(f"alpha: expected {n} inertias > 0 [kg m^2], got {alpha.tolist()}")
    damping = 2.0 * cfg.drive_damping_ratio * np.sqrt(dt.stiffness[0] * JL * Jr / (JL + Jr))
    inputs = np.zeros((m, INPUT.size(n)))
    for name, arr in (("phi_d", phi_d), ("phid_d", phid_d), ("phidd_d", phidd_d), ("dist", dist)):
        inputs[:, INPUT.slice(name, n)] = arr
    return _Plan(
        plant_arm,
        dt,
        cfg,
        t,
        q_des,
        qd_des,
        qdd_des,
        inputs,
        (kp, kv, ki),
        alpha,
        damping,
        forward_kinematics(plant_arm, q_des),
    )


def _quantize(plan: _Plan, psi: np.ndarray, params: dict[str, np.ndarray]) -> np.ndarray:
    """The sensor reading at ``psi`` (output side, no noise): the controller's formula in NumPy."""
    params = {**params, "quantize": float(plan.cfg.quantization)}
    return np.array(
        measured_angle(psi, 0.0, params, plan.dt, plan.cfg, plan.dt.ratio, plan.arm.n_joints),
        dtype=float,
    )


def _zero_params(n: int) -> dict[str, np.ndarray]:
    """The per-run parameters of the error sources with every source off."""
    z = np.zeros(n)
    return {
        "sensor_offset": z,
        "zero_offset": z,
        "sensor_error_amp": z,
        "sensor_error_phase": z,
        "hyst_slip": z,
        "hyst_stiffness": z,
    }


def _initial_state(
    plan: _Plan,
    start_offset: np.ndarray,
    sensor_offset: np.ndarray | dict[str, np.ndarray],
    hysteresis_torque: np.ndarray | None = None,
) -> np.ndarray:
    """Rest, optionally in static equilibrium with the controller holding the load.

    ``sensor_offset``: the sensor grid offset, or the dict of the error sources' run
    parameters (:data:`PARAM` blocks); ``hysteresis_torque``: the hysteresis element's
    torque at the start (the drive's spring then carries the rest of the load). Every
    per-run argument may carry a leading axis of runs, shape (R, n): the states of R
    runs in one vectorised pass, shape (R, n_state) (what :func:`simulate_batch` does).
    """
    arm, dt, cfg = plan.arm, plan.dt, plan.cfg
    n = arm.n_joints
    if isinstance(sensor_offset, dict):
        params = sensor_offset
    else:
        params = {**_zero_params(n), "sensor_offset": np.asarray(sensor_offset, float)}
    h0 = np.zeros(n) if hysteresis_torque is None else np.asarray(hysteresis_torque, float)
    P, c = arm.actuator_matrix, arm.actuator_offset
    kp, _, ki = plan.gains
    phi_d0 = plan.inputs[0, INPUT.slice("phi_d", n)]
    psi = phi_d0 + np.asarray(start_offset, dtype=float)
    if cfg.errors.homing_repeatability > 0:
        psi = psi + params["zero_offset"]
    integral = np.zeros(n)
    phi = psi.copy()
    if cfg.initial_equilibrium:
        # gravity at the undeflected pose, then once more at the deflected one (the
        # deflection, ~1e-4 rad, changes gravity by a relative ~1e-4)
        tau_g = gravity_torques(arm, psi @ P.T + c, coordinates="actuator")
        if not cfg.rigid:
            phi = psi - dt.deflection(tau_g - h0)
            tau_g = gravity_torques(arm, phi @ P.T + c, coordinates="actuator")
        meas = _quantize(plan, psi, params)
        e = phi_d0 - meas
        q_meas = meas @ P.T + c
        if cfg.control_law == "computed_torque":
            beta = gravity_torques(arm, q_meas, coordinates="actuator")
            Mq = mass_matrix(arm, q_meas, coordinates="actuator")
            f = np.linalg.solve(Mq, (tau_g - beta)[..., None])[..., 0]
        else:
            beta = (
                gravity_torques(arm, q_meas, coordinates="actuator")
                if cfg.control_law == "pid_gravity"
                else 0.0
            )
            f = (tau_g - beta) / plan.alpha
        with_i = ki > 0
        integral = np.where(with_i, (f - kp * e) / np.where(with_i, ki, 1.0), 0.0)
        if not np.all(with_i):  # PD joints hold the load with the error f / kp (3.2.7)
            psi = np.where(with_i, psi, phi_d0 - f / kp + start_offset)
            phi = psi if cfg.rigid else psi - dt.deflection(tau_g - h0)
    meas_prev = _quantize(plan, psi, params)
    x0 = np.zeros((*np.shape(psi)[:-1], STATE.size(n)))
    for name, v in (
        ("phi", phi),
        ("psi", psi),
        ("integral", integral),
        ("meas_prev", meas_prev),
        ("hyst", h0),
    ):
        x0[..., STATE.slice(name, n)] = v
    return x0


#: Independent random streams of the sources, ``default_rng([seed, stream])``.
_STREAM_HOMING, _STREAM_HYSTERESIS, _STREAM_NOISE, _STREAM_SENSOR_PHASE = 1, 2, 3, 4


def _source_parameters(
    plan: _Plan, seed: int, calibration_seed: int
) -> tuple[dict[str, np.ndarray], np.ndarray, np.ndarray | None]:
    """The run's parameters of the error sources, their start state and the reading noise.

    Returns the :data:`PARAM` blocks of the sources (``sensor_offset`` included), the
    hysteresis element's start torque and the noise per servo period [rad at the motor]
    (``None`` without noise). Each source draws from its own seeded stream (module
    :mod:`hsarm_core.simulate.sources`).
    """
    dt, cfg = plan.dt, plan.cfg
    err = cfg.errors
    n = dt.n_joints
    params = _zero_params(n)
    h0 = np.zeros(n)
    noise = None
    if err.homing_repeatability > 0:
        # one homing per robot (the arm homes once before a test, not before each
        # visit): drawn from the robot's calibration seed, like the sensor phase
        rng = np.random.default_rng([int(calibration_seed), _STREAM_HOMING])
        params["zero_offset"] = err.homing_repeatability * rng.standard_normal(n)
    if err.hysteresis and not cfg.rigid:
        s = err.hysteresis_scale
        H, kh = laws.hysteresis_parameters(
            s * dt.hysteresis_loss, s * dt.lost_motion, *dt.spring_constants
        )
        params["hyst_slip"], params["hyst_stiffness"] = np.asarray(H), np.asarray(kh)
        rng = np.random.default_rng([int(seed), _STREAM_HYSTERESIS])
        h0 = H * (2.0 * rng.random(n) - 1.0)
    if err.sensor_error:
        amp = np.where(
            dt.sensor_is_resolver > 0.5,
            math.radians(err.resolver_error_arcmin / 60.0),
            err.encoder_error_counts * dt.sensor_resolution,
        )
        rng = np.random.default_rng([int(calibration_seed), _STREAM_SENSOR_PHASE])
        params["sensor_error_amp"] = amp
        params["sensor_error_phase"] = 2.0 * math.pi * rng.random(n)
    if err.sensor_noise_counts > 0:
        rng = np.random.default_rng([int(seed), _STREAM_NOISE])
        m = plan.inputs.shape[0]
        noise = err.sensor_noise_counts * dt.sensor_resolution * rng.standard_normal((m, n))
    return params, h0, noise


def run_parameters(
    plan: _Plan, friction_scale: np.ndarray, sources: dict[str, np.ndarray] | None = None
) -> np.ndarray:
    """The plant's parameter vector (:data:`PARAM`) of one run."""
    n = plan.arm.n_joints
    kp, kv, ki = plan.gains
    src = _zero_params(n) if sources is None else sources
    p = np.empty(PARAM.size(n))
    for name, v in (
        ("kp", kp),
        ("kv", kv),
        ("ki", ki),
        ("alpha", plan.alpha),
        ("damping", plan.damping),
        ("friction_scale", friction_scale),
        *src.items(),
        ("servo_period", plan.cfg.servo_period),
        ("drive_temperature", plan.cfg.errors.drive_temperature_c),
        ("quantize", float(plan.cfg.quantization)),
        ("efficiency_loss", float(plan.cfg.errors.drive_loss == "efficiency")),
    ):
        p[PARAM.slice(name, n)] = v
    return p


def _kinematic_arm(arm: Arm, sigma: float, seed: int) -> Arm:
    """The arm with its non-zero DH lengths and tool offset perturbed by N(0, sigma) [m].

    Kinematics only (FK of the DH chain): the drive frames and the bodies on them are left
    out, since a perturbed l2 would no longer close the parallelogram.
    """
    if sigma == 0.0:
        return arm
    rng = np.random.default_rng(seed)
    dh = []
    for row in arm.dh:
        a = row.a + (sigma * rng.standard_normal() if row.a != 0.0 else 0.0)
        d = row.d + (sigma * rng.standard_normal() if row.d != 0.0 else 0.0)
        dh.append(replace(row, a=a, d=d))
    tool = arm.tool.copy()
    nz = tool[:3, 3] != 0.0
    tool[:3, 3][nz] += sigma * rng.standard_normal(int(nz.sum()))
    dh_frames = {f"link{i + 1}" for i in range(arm.n_joints)}
    bodies = tuple(b for b in arm.bodies if b.frame in dh_frames)
    return arm.replace(dh=tuple(dh), tool=tool, drive=None, bodies=bodies)


def _rotation_angle(Ra: np.ndarray, Rb: np.ndarray) -> np.ndarray:
    tr = np.einsum("kji,kji->k", Ra, Rb)  # trace(Ra^T Rb)
    return np.arccos(np.clip(0.5 * (tr - 1.0), -1.0, 1.0))


def _draws(
    plan: _Plan, seed: int, calibration_seed: int | None
) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray], np.ndarray, np.ndarray | None]:
    """A run's random draws: friction factors, start offset, the error sources'
    parameters, the hysteresis start torque and the reading noise."""
    dt, cfg = plan.dt, plan.cfg
    n = dt.n_joints
    rng = np.random.default_rng(seed)
    u_fric = rng.random(n)
    u_start = rng.random(n)
    fric = 1.0 + cfg.friction_variation * (2.0 * u_fric - 1.0)
    start_offset = cfg.start_offset_counts * (2.0 * u_start - 1.0) * dt.joint_resolution
    cal = seed if calibration_seed is None else calibration_seed
    sources, h0, noise = _source_parameters(plan, seed, cal)
    return fric, start_offset, sources, h0, noise


def _execute(
    plan: _Plan, seed: int, calibration_seed: int | None, x0: np.ndarray | None = None
) -> SimulationResult:
    """One run; ``x0`` its initial state if already computed (:func:`simulate_batch`
    computes the runs' states in one vectorised pass)."""
    arm, dt, cfg = plan.arm, plan.dt, plan.cfg
    n = arm.n_joints
    fric, start_offset, sources, h0, noise = _draws(plan, seed, calibration_seed)
    if x0 is None:
        x0 = _initial_state(plan, start_offset, sources, h0)
    p = run_parameters(plan, fric, sources)
    inputs = plan.inputs
    if noise is not None:
        inputs = inputs.copy()
        inputs[:, INPUT.slice("sensor_noise", n)] = noise
    plant = compiled_plant(arm, dt, cfg)
    X, Y = plant.run(x0, inputs, p)
    S = np.vstack([x0[None], X[:-1]])  # state at each sample t_k
    st, sg = STATE.split(S, n), SIGNAL.split(Y, n)
    P, c = arm.actuator_matrix, arm.actuator_offset
    q = st["phi"] @ P.T + c
    qd = st["phid"] @ P.T
    current = sg["current"]
    motor_speed = dt.ratio * st["psid"]
    e_cu_next = X[:, STATE.slice("e_cu", n)]
    copper = (e_cu_next - st["e_cu"]) / cfg.servo_period
    kin = _kinematic_arm(
        arm, cfg.link_length_error, seed if calibration_seed is None else calibration_seed
    )
    T_act = forward_kinematics(kin, q)
    T_des = plan.tool_des
    tool_err = 1e3 * np.linalg.norm(T_act[:, :3, 3] - T_des[:, :3, 3], axis=1)
    rot_err = _rotation_angle(T_des[:, :3, :3], T_act[:, :3, :3])
    return SimulationResult(
        t=plan.t,
        q_des=plan.q_des,
        qd_des=plan.qd_des,
        qdd_des=plan.qdd_des,
        q=q,
        qd=qd,
        phi=st["phi"],
        phid=st["phid"],
        psi=st["psi"],
        psid=st["psid"],
        phi_meas=sg["meas"],
        q_meas=sg["meas"] @ P.T + c,
        u_req=sg["u_req"],
        u=sg["u"],
        dac_v=sg["dac_v"],
        dac_sat=sg["dac_sat"] > 0.5,
        current=current,
        motor_torque=laws.motor_torque(current, dt.torque_constant),
        motor_speed=motor_speed,
        voltage=dt.voltage(current, motor_speed),
        copper_loss=copper,
        drive_torque=sg["tau_d"],
        deflection=st["psi"] - st["phi"],
        friction_torque=sg["tau_f"],
        limited=sg["limited"],
        work_in=st["w_in"],
        friction_work=st["w_fric"],
        damping_work=st["w_damp"],
        copper_energy=st["e_cu"],
        disturbance_work=st["w_dist"],
        tool_error_mm=tool_err,
        tool_rotation_error=rot_err,
        initial_state=x0,
        final_state=X[-1].copy(),
        backend=plant.backend,
        backend_note=plant.backend_note,
        config=cfg if cfg.seed == seed else cfg.replace(seed=int(seed)),
        arm=arm,
        kinematic_arm=kin,
        drive_train=dt,
        seed=int(seed),
        tool_pose=T_act,
        commanded_tool_pose=T_des,
    )


def simulate_move(
    arm: Arm,
    hardware: Sequence[Any],
    trajectory: Trajectory,
    gains: PIDGains | None = None,
    config: SimulationConfig | None = None,
    *,
    alpha: Any = None,
    disturbance: Any = None,
) -> SimulationResult:
    """Simulate one move under the discrete PID through motors, drives, sensors and D/A.

    The desired trajectory (DH coordinates) is sampled every servo period and converted
    to actuator coordinates ``phi = P^-1 (q - c)``; each period the controller reads the
    motor-side sensors, runs the partitioned PID law (3.2.1), (3.2.8) with desired-
    acceleration feed-forward, anti-windup and output saturation, writes the D/A; the
    amplifier drives the motor current; the plant (:mod:`hsarm_core.simulate.plant`)
    integrates the rigid arm, the compliant harmonic drives and the motor sides.

    Parameters
    ----------
    arm : Arm
        The arm (without hardware; the payload comes from ``config.payload_kg``).
    hardware : sequence of JointHardware, length n
        Motor, harmonic drive, sensor, amplifier and D/A of each joint
        (:class:`hsarm_core.hardware.JointHardware`; a study's ``hardware:`` section).
    trajectory : Trajectory
        Desired motion in DH joint coordinates [rad].
    gains : PIDGains or None
        Unit-mass gains (3.2.8) [1/s^2, 1/s, 1/s^3]; default :func:`default_gains`.
    config : SimulationConfig or None
    alpha : ndarray, shape (n,) [kg m^2], optional
        The constant inertia of the ``'pid'`` laws; default the diagonal of the link
        inertia at :func:`nominal_configuration` plus the reflected inertia ``N^2 J``.
    disturbance : ndarray, shape (n,) or (m, n) [N m], optional
        External torque on the links in actuator coordinates, constant or per sample.

    Returns
    -------
    SimulationResult

    Raises
    ------
    ModelError
        Wrong shapes, unstable gains, or a step too coarse for the drive modes
        (``config.substeps``).
    """
    cfg = SimulationConfig() if config is None else config
    if not isinstance(cfg, SimulationConfig):
        raise ModelError(f"config: expected SimulationConfig, got {type(cfg).__name__}")
    plan = _plan(arm, hardware, trajectory, gains, cfg, alpha, disturbance)
    return _execute(plan, cfg.seed, cfg.calibration_seed)


def run_seeds(seed: int, runs: int) -> tuple[int, ...]:
    """Independent per-run seeds derived from one seed (``numpy.random.SeedSequence.spawn``)."""
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        raise ModelError(f"runs: expected an integer >= 1, got {runs!r}")
    children = np.random.SeedSequence(int(seed)).spawn(runs)
    return tuple(int(c.generate_state(1, dtype=np.uint32)[0]) for c in children)


@dataclass(frozen=True, slots=True, eq=False)
class _Task:
    plan: _Plan
    seed: int
    calibration_seed: int
    reduce: Callable[[SimulationResult], Any] | None
    x0: np.ndarray | None = None


def _run_task(task: _Task) -> Any:
    res = _execute(task.plan, task.seed, task.calibration_seed, task.x0)
    return res if task.reduce is None else task.reduce(res)


def simulate_batch(
    arm: Arm,
    hardware: Sequence[Any],
    trajectory: Trajectory,
    gains: PIDGains | None = None,
    config: SimulationConfig | None = None,
    *,
    runs: int = 30,
    map_fn: Callable[..., Iterable[Any]] = map,
    reduce: Callable[[SimulationResult], Any] | None = None,
    alpha: Any = None,
    disturbance: Any = None,
) -> list[Any]:
    """``runs`` repetitions of one move, each with its own noise realisation.

    Run ``r`` uses the seed ``run_seeds(config.seed, runs)[r]`` (friction factors, start
    offset); the calibration error, a property of the robot, is the same in every run
    (``config.calibration_seed``, default ``config.seed``). The runs go through
    ``map_fn(fn, tasks)`` (the builtin ``map``, or an executor's ``map``: local,
    process pool, Dask); the tasks are picklable and every worker compiles its plant once,
    so the results are identical whichever ran them.

    Parameters
    ----------
    reduce : callable, optional
        Applied to each :class:`SimulationResult` in the worker (picklable, e.g. a
        module-level function) so that only what is needed travels back.

    Returns
    -------
    list
        The results (or ``reduce(result)``) in run order.
    """
    cfg = SimulationConfig() if config is None else config
    plan = _plan(arm, hardware, trajectory, gains, cfg, alpha, disturbance)
    cal = cfg.seed if cfg.calibration_seed is None else cfg.calibration_seed
    seeds = run_seeds(cfg.seed, runs)
    # the initial states of all runs in one vectorised pass (the gravity torques there
    # are the costly part of a short run's set-up)
    draws = [_draws(plan, s, cal) for s in seeds]
    x0 = _initial_state(
        plan,
        np.array([d[1] for d in draws]),
        {k: np.array([d[2][k] for d in draws]) for k in draws[0][2]},
        np.array([d[3] for d in draws]),
    )
    tasks = [_Task(plan, s, cal, reduce, x0[r]) for r, s in enumerate(seeds)]
    return list(map_fn(_run_task, tasks))
