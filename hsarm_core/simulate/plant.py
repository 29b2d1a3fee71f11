"""The plant and controller of one servo period, built symbolically with CasADi and compiled.

One servo period of the closed loop is a CasADi function ``(x_k, u_k, p) -> (x_{k+1}, y_k)``:

* ``x`` the state (link angles and rates ``phi, phid`` in actuator coordinates, the motor
  side ``psi = theta_m / N`` and its rate, the last accelerations for the predictor, the PID
  integral, the last measured angle, the energy integrals and the torque of each drive's
  hysteresis element), see :data:`STATE`;
* ``u`` the trajectory sample of the period (``phi_d, phid_d, phidd_d`` in actuator
  coordinates), an external link torque and the sensors' reading noise, see :data:`INPUT`;
* ``p`` the run's parameters (gains, the constant inertia ``alpha``, drive damping,
  friction factors, sensor grid offset, the error sources' homing offset, sensor error
  and hysteresis constants, the servo period, the drive temperature), see :data:`PARAM`;
* ``y`` the signals of the period (measured angle and rate, commands, D/A volts,
  saturation flags, period means of current, drive and friction torque), see
  :data:`SIGNAL`.

**Error sources** (:mod:`hsarm_core.simulate.sources`, off by default: their terms are
not built then). The hysteresis element's torque ``h`` adds to the spring torque, its
stick stiffness to the linearised slope; it is advanced by the stop operator
(:func:`laws.hysteresis_torque_update <hsarm_core.hardware.laws.hysteresis_torque_update>`)
over each step's deflection change and its work counts with the damping's (rigid drives
have none). The efficiency-map loss replaces the friction law joint by joint; the sensor
error, noise and homing offset enter :func:`measured_angle`.

The controller runs once at the start of the period (sensors read, PID (3.2.8), D/A
written: a zero-order hold); the plant then advances ``substeps`` integration steps.

**Integrator.** A linearly implicit midpoint rule, second order, one evaluation of the
arm's mass matrix ``M(phi)`` and bias ``b(phi, phid)`` (``hsarm_core.dynamics``, the same
code the rest of the package uses) per step. With the midpoint prediction
``phi_m = phi_n + h/2 phid_n``, ``phid_m = phid_n + h/2 a_(n-1/2)`` (last step's
acceleration), and the drive torque linearised about the predicted deflection
``delta_m``:

    tau_d = T(delta_m) + k(delta_m) h/4 (ddelta_(n+1) - ddelta_n) + c (ddelta_n + ddelta_(n+1))/2

which is the spring torque at the true midpoint ``(delta_n + delta_(n+1))/2`` to the step's
order (exactly, within one linear piece of the three-slope curve) and the damping at the
midpoint rate, the link and motor equations

    M(phi_m) (phid_(n+1) - phid_n) / h = tau_d + tau_dist - b(phi_m, phid_m)
    J_r (psid_(n+1) - psid_n) / h     = N tau_m - tau_f - tau_d

are linear in the new rates: the motor rate is eliminated joint by joint (``J_r`` is
diagonal) and one 6x6 symmetric system is solved (LDL^T,
:func:`hsarm_core.casadi_tools.spd_solve`). Positions advance with the
midpoint rates. The stiffness term is implicit, so the drive modes do not limit the
step's stability; the step resolves them (see ``SimulationConfig.substeps``). The energy
integrals use the same midpoint forces, so the discrete energy balance closes to the
scheme's second order (and exactly for the drive spring within one slope).
"""

from __future__ import annotations

import hashlib
import pickle
import warnings
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from ..arm import Arm
from ..casadi_tools import jit_function, spd_solve
from ..dynamics import bias_forces, gravity_torques, mass_matrix
from ..errors import SolverError
from ..hardware import laws
from ..hardware.drive import EFFICIENCY_REFERENCE_SPEED, EFFICIENCY_REFERENCE_TEMPERATURE_C
from .config import DriveTrain, SimulationConfig

__all__ = ["INPUT", "PARAM", "SIGNAL", "STATE", "CompiledPlant", "Layout", "compiled_plant"]


@dataclass(frozen=True, slots=True)
class Layout:
    """Named blocks of ``n`` rows in a stacked vector (``blocks[k]`` at rows ``k n .. (k+1) n``).

    ``scalars`` follow the blocks, one row each.
    """

    blocks: tuple[str, ...]
    scalars: tuple[str, ...] = ()

    def size(self, n: int) -> int:
        return len(self.blocks) * n + len(self.scalars)

    def slice(self, name: str, n: int) -> slice:
        if name in self.blocks:
            k = self.blocks.index(name)
            return slice(k * n, (k + 1) * n)
        k = len(self.blocks) * n + self.scalars.index(name)
        return slice(k, k + 1)

    def split(self, v: Any, n: int) -> dict[str, Any]:
        """The blocks of a CasADi column ``v`` (or the columns of an ``(m, size)`` array)."""
        if isinstance(v, np.ndarray):
            return {name: v[..., self.slice(name, n)] for name in self.blocks + self.scalars}
        return {name: v[self.slice(name, n)] for name in self.blocks + self.scalars}

    def join(self, parts: dict[str, Any]) -> Any:
        return ca.vertcat(*[parts[name] for name in self.blocks + self.scalars])


#: State after each servo period (all in actuator coordinates, output side).
STATE = Layout(
    (
        "phi",  # link angle [rad]
        "phid",  # link rate [rad/s]
        "psi",  # motor angle / N [rad]
        "psid",  # motor rate / N [rad/s]
        "aphi",  # last link acceleration (predictor) [rad/s^2]
        "apsi",  # last motor acceleration / N [rad/s^2]
        "integral",  # PID integral of e [rad s]
        "meas_prev",  # last measured angle (output side) [rad]
        "w_in",  # work of the motor torques [J]
        "w_fric",  # work against the drive friction [J]
        "w_damp",  # energy dissipated by drive damping [J]
        "e_cu",  # copper loss energy [J]
        "w_dist",  # work of the external link torques [J]
        "hyst",  # torque of the drive's hysteresis element [N m]
    )
)
#: Inputs of each servo period.
INPUT = Layout(("phi_d", "phid_d", "phidd_d", "dist", "sensor_noise"))
#: Parameters of a run (constant over the move).
PARAM = Layout(
    (
        "kp",
        "kv",
        "ki",
        "alpha",
        "damping",
        "friction_scale",
        "sensor_offset",
        "zero_offset",  # homing offset of the joint zero (output side) [rad]
        "sensor_error_amp",  # accuracy-class amplitude at the motor shaft [rad]
        "sensor_error_phase",  # its phase [rad]
        "hyst_slip",  # slip torque H of the hysteresis element [N m]
        "hyst_stiffness",  # its stick stiffness k_h [N m/rad]
    ),
    (
        "servo_period",
        "drive_temperature",
        "quantize",  # 1: the sensors count and the D/A quantises (ErrorSources.superset)
        "efficiency_loss",  # 1: the efficiency map is the drive loss (ErrorSources.superset)
    ),
)
#: Signals of each servo period.
SIGNAL = Layout(
    (
        "meas",  # measured angle at the sample (output side) [rad]
        "vmeas",  # rate the controller used [rad/s]
        "u_req",  # controller output before saturation [N m, output side]
        "u",  # controller output after saturation [N m]
        "dac_v",  # D/A output [V]
        "dac_sat",  # 1 where the D/A request was outside its span
        "current",  # period-mean motor current [A]
        "tau_d",  # period-mean drive output torque [N m]
        "limited",  # fraction of the period the amplifier limited the current
        "tau_f",  # period-mean drive friction torque (output-referred) [N m]
    )
)
_SUB = Layout(
    (
        "phi",
        "phid",
        "psi",
        "psid",
        "aphi",
        "apsi",
        "w_in",
        "w_fric",
        "w_damp",
        "e_cu",
        "w_dist",
        "hyst",
        "acc_i",
        "acc_taud",
        "acc_lim",
        "acc_tauf",
    )
)

#: Chunk lengths of the compiled mapaccum over servo periods (a move of m periods runs as
#: a greedy sum of these, so no chunk is padded and no mapaccum is built per move).
CHUNKS: tuple[int, ...] = (256, 64, 16, 4, 1)


def _dm(a: Any) -> ca.DM:
    return ca.DM(np.asarray(a, dtype=float))


def spring_sx(delta: Any, dt: DriveTrain) -> tuple[Any, Any]:
    """Three-slope torque and local slope at the deflection ``delta`` (CasADi, exact curve).

    :func:`laws.spring_torque <hsarm_core.hardware.laws.spring_torque>` and
    :func:`laws.spring_slope <hsarm_core.hardware.laws.spring_slope>` on the drive train's
    constants (``if_else`` pieces); the slope is K1, K2 or K3 of the piece.
    """
    constants = tuple(_dm(c) for c in dt.spring_constants)
    return laws.spring_torque(delta, *constants), laws.spring_slope(delta, *constants)


def measured_angle(
    psi: Any,
    noise: Any,
    params: dict[str, Any],
    dt: DriveTrain,
    cfg: SimulationConfig,
    N: Any,
    n: int,
) -> Any:
    """What the controller reads for the motor angle ``N psi`` (output side) [rad].

    The shaft angle plus the accuracy-class error (:func:`laws.sensor_periodic_error
    <hsarm_core.hardware.laws.sensor_periodic_error>`) and the reading noise, counted by
    the sensor (:func:`laws.sensor_reading <hsarm_core.hardware.laws.sensor_reading>`)
    when ``quantization`` is on, divided by ``N``, minus the homing offset of the joint
    zero. CasADi or NumPy (``params`` the :data:`PARAM` blocks, ``noise`` [rad at the
    motor]); the terms of sources that are off are not built.
    """
    errors = cfg.errors
    angle = N * psi
    if errors.superset:  # every term built, the parameters select (ErrorSources.superset)
        numeric = isinstance(psi, np.ndarray)
        cyc = np.asarray(dt.sensor_error_cycles) if numeric else _dm(dt.sensor_error_cycles)
        res = dt.sensor_resolution if numeric else _dm(dt.sensor_resolution)
        angle = angle + laws.sensor_periodic_error(
            angle, params["sensor_error_amp"], cyc, params["sensor_error_phase"]
        )
        angle = angle + noise
        counted = laws.sensor_reading(angle, res, params["sensor_offset"]) / N
        on = params["quantize"]
        meas = (
            np.where(np.asarray(on) > 0.5, counted, angle / N)
            if numeric
            else ca.if_else(on > 0.5, counted, angle / N)
        )
        return meas - params["zero_offset"]
    if errors.sensor_error:
        angle = angle + laws.sensor_periodic_error(
            angle,
            params["sensor_error_amp"],
            np.asarray(dt.sensor_error_cycles)
            if isinstance(psi, np.ndarray)
            else _dm(dt.sensor_error_cycles),
            params["sensor_error_phase"],
        )
    if errors.sensor_noise_counts > 0:
        angle = angle + noise
    if cfg.quantization:
        res = dt.sensor_resolution if isinstance(psi, np.ndarray) else _dm(dt.sensor_resolution)
        meas = laws.sensor_reading(angle, res, params["sensor_offset"]) / N
    elif errors.sensor_error or errors.sensor_noise_counts > 0:
        meas = angle / N
    else:
        meas = psi
    if errors.homing_repeatability > 0:
        meas = meas - params["zero_offset"]
    return meas


class _Builder:
    """Builds the symbolic functions of one plant (arm + drive train + structural config)."""

    def __init__(self, arm: Arm, dt: DriveTrain, cfg: SimulationConfig):
        self.arm, self.dt, self.cfg = arm, dt, cfg
        self.n = arm.n_joints
        self.P = _dm(arm.actuator_matrix)
        self.c = _dm(arm.actuator_offset)
        self.N = _dm(dt.ratio)
        self.Jr = _dm(dt.reflected_inertia)

    def q_of(self, phi: Any) -> Any:
        return self.P @ phi + self.c

    def limits(self, i_cmd: Any, w_motor: Any) -> tuple[Any, Any]:
        """Current after the amplifier's peak and supply-voltage limits; 1 where limited."""
        dt = self.dt
        if not self.cfg.saturation:
            return i_cmd, ca.DM.zeros(self.n)
        ipk = _dm(dt.amp_peak_current)
        Rv, Ke, Vm = (
            _dm(dt.voltage_drop_resistance),
            _dm(dt.back_emf_constant),
            _dm(dt.amp_max_voltage),
        )
        hi = ca.fmin(ipk, laws.current_at_voltage(Vm, w_motor, Rv, Ke))
        lo = ca.fmax(-ipk, laws.current_at_voltage(-Vm, w_motor, Rv, Ke))
        i = ca.fmin(ca.fmax(i_cmd, lo), hi)
        return i, ca.if_else(ca.fabs(i - i_cmd) > 0, 1.0, 0.0)

    def friction(
        self,
        motor_rate_out: Any,
        tau_d: Any,
        scale: Any,
        temperature: Any,
        efficiency_on: Any = 0.0,
    ) -> Any:
        """Drive friction referred to the output: ``N s (T_nl + mu |tau_d| / N) tanh(N psid / w_s)``.

        ``N s`` times :func:`laws.drive_friction_torque
        <hsarm_core.hardware.laws.drive_friction_torque>` at the input; with
        ``errors.drive_loss == 'efficiency'``, ``N s`` times the efficiency map's loss
        :func:`laws.efficiency_loss_torque
        <hsarm_core.hardware.laws.efficiency_loss_torque>` at the drive temperature.
        """
        if not self.cfg.friction:
            return ca.DM.zeros(self.n)
        dt = self.dt
        superset = self.cfg.errors.superset
        if superset or self.cfg.errors.drive_loss == "efficiency":
            rows = []
            for j in range(self.n):
                w_in = float(dt.ratio[j]) * motor_rate_out[j]
                eta = laws.rated_efficiency_at(
                    w_in,
                    temperature,
                    float(dt.rated_efficiency[j]),
                    float(dt.efficiency_speed_slope[j]),
                    float(dt.efficiency_temperature_slope[j]),
                    EFFICIENCY_REFERENCE_SPEED,
                    EFFICIENCY_REFERENCE_TEMPERATURE_C,
                )
                rows.append(
                    laws.efficiency_loss_torque(
                        w_in,
                        tau_d[j],
                        float(dt.ratio[j]),
                        float(dt.rated_torque[j]),
                        ca.fmin(ca.fmax(eta, 0.05), 1.0),
                        [tuple(r) for r in dt.efficiency_table[j]],
                        float(dt.friction_smoothing[j]),
                    )
                )
            eff = self.N * scale * ca.vertcat(*rows)
            if not superset:
                return eff
        at_input = laws.drive_friction_torque(
            self.N * motor_rate_out,
            tau_d,
            self.N,
            _dm(dt.no_load_torque),
            _dm(dt.load_loss),
            _dm(dt.friction_smoothing),
        )
        fric = self.N * scale * at_input
        if superset:
            return ca.if_else(efficiency_on > 0.5, eff, fric)
        return fric

    # -- one integration step ---------------------------------------------------------
    def substep(self) -> ca.Function:
        n, cfg, dt = self.n, self.cfg, self.dt
        z = ca.SX.sym("z", _SUB.size(n))
        i_cmd = ca.SX.sym("i_cmd", n)
        dist = ca.SX.sym("dist", n)
        p = ca.SX.sym("p", PARAM.size(n))
        Z, Pp = _SUB.split(z, n), PARAM.split(p, n)
        h = Pp["servo_period"] / cfg.substeps
        phi, phid, psi, psid = Z["phi"], Z["phid"], Z["psi"], Z["psid"]
        phi_m = phi + 0.5 * h * phid
        phid_m = phid + 0.5 * h * Z["aphi"]
        q_m, qd_m = self.q_of(phi_m), self.P @ phid_m
        M = mass_matrix(self.arm, q_m, coordinates="actuator", include_drive_inertia=False)
        b = bias_forces(self.arm, q_m, qd_m, coordinates="actuator")
        Kt, N, Jr = _dm(dt.torque_constant), self.N, self.Jr
        R_cu = _dm(dt.copper_resistance)
        out = dict(Z)
        if cfg.rigid:
            w_pred = N * phid_m
            i, lim = self.limits(i_cmd, w_pred)
            tau_m = N * laws.motor_torque(i, Kt)  # motor torque referred to the output
            tau_tr0 = tau_m - Jr * Z["aphi"]
            tau_f = self.friction(
                phid_m,
                tau_tr0,
                Pp["friction_scale"],
                Pp["drive_temperature"],
                Pp["efficiency_loss"],
            )
            rhs = tau_m - tau_f + dist - b
            dphid = spd_solve(M / h + ca.diag(Jr / h), rhs)
            phid1 = phid + dphid
            phi1 = phi + 0.5 * h * (phid + phid1)
            dphi = phi1 - phi
            tau_d = tau_m - tau_f - Jr * dphid / h
            out.update(phi=phi1, phid=phid1, psi=phi1, psid=phid1, aphi=dphid / h, apsi=dphid / h)
            dpsi, w_damp_inc = dphi, ca.DM.zeros(n)
        else:
            psi_m = psi + 0.5 * h * psid
            psid_m = psid + 0.5 * h * Z["apsi"]
            c = Pp["damping"]
            tau_s, k = spring_sx(psi_m - phi_m, dt)
            hyst = cfg.errors.hysteresis or cfg.errors.superset
            if hyst:
                # the hysteresis element at the predicted midpoint, its stick stiffness in
                # the linearised slope (laws.hysteresis_torque_update)
                kh, H = Pp["hyst_stiffness"], Pp["hyst_slip"]
                h_m = laws.hysteresis_torque_update(Z["hyst"], (psi_m - phi_m) - (psi - phi), kh, H)
                tau_s = tau_s + h_m
                k = k + ca.if_else(ca.fabs(h_m) < H, kh, 0.0)
            ddel = psid - phid
            g = 0.25 * k * h + 0.5 * c
            tau_d0 = tau_s + c * ddel
            i, lim = self.limits(i_cmd, N * psid_m)
            tau_m = N * laws.motor_torque(i, Kt)  # motor torque referred to the output
            tau_f = self.friction(
                psid_m, tau_d0, Pp["friction_scale"], Pp["drive_temperature"], Pp["efficiency_loss"]
            )
            r = tau_m - tau_f - tau_d0
            den = Jr / h + g
            A = M / h + ca.diag(g * (Jr / h) / den)
            dphid = spd_solve(A, tau_d0 + dist - b + g * r / den)
            dpsid = (r + g * dphid) / den
            phid1, psid1 = phid + dphid, psid + dpsid
            phi1 = phi + 0.5 * h * (phid + phid1)
            psi1 = psi + 0.5 * h * (psid + psid1)
            dphi, dpsi = phi1 - phi, psi1 - psi
            tau_d = tau_d0 + g * (dpsid - dphid)
            ddel_mid = 0.5 * ((psid + psid1) - (phid + phid1))
            w_damp_inc = c * ddel_mid * (dpsi - dphi)
            if hyst:
                h1 = laws.hysteresis_torque_update(Z["hyst"], dpsi - dphi, kh, H)
                w_damp_inc = w_damp_inc + 0.5 * (Z["hyst"] + h1) * (dpsi - dphi)
                out.update(hyst=h1)
            out.update(phi=phi1, phid=phid1, psi=psi1, psid=psid1, aphi=dphid / h, apsi=dpsid / h)
        out.update(
            w_in=Z["w_in"] + tau_m * dpsi,
            w_fric=Z["w_fric"] + tau_f * dpsi,
            w_damp=Z["w_damp"] + w_damp_inc,
            e_cu=Z["e_cu"] + laws.copper_loss(i, R_cu) * h,
            w_dist=Z["w_dist"] + dist * dphi,
            acc_i=Z["acc_i"] + i,
            acc_taud=Z["acc_taud"] + tau_d,
            acc_lim=Z["acc_lim"] + lim,
            acc_tauf=Z["acc_tauf"] + tau_f,
        )
        return ca.Function("hsarm_substep", [z, i_cmd, dist, p], [ca.cse(_SUB.join(out))])

    # -- the controller ---------------------------------------------------------------
    def controller(self) -> ca.Function:
        n, cfg, dt, arm = self.n, self.cfg, self.dt, self.arm
        x = ca.SX.sym("x", STATE.size(n))
        u_in = ca.SX.sym("u", INPUT.size(n))
        p = ca.SX.sym("p", PARAM.size(n))
        X, U, Pp = STATE.split(x, n), INPUT.split(u_in, n), PARAM.split(p, n)
        Ts = Pp["servo_period"]
        N = self.N
        meas = measured_angle(X["psi"], U["sensor_noise"], Pp, dt, cfg, N, n)
        vmeas = (
            (meas - X["meas_prev"]) / Ts
            if cfg.velocity_estimate == "backward_difference"
            else X["psid"]
        )
        e = U["phi_d"] - meas
        f = (
            U["phidd_d"]
            + Pp["kv"] * (U["phid_d"] - vmeas)
            + Pp["kp"] * e
            + Pp["ki"] * X["integral"]
        )
        q_meas = self.q_of(meas)
        if cfg.control_law == "computed_torque":
            Mfull = mass_matrix(arm, q_meas, coordinates="actuator", include_drive_inertia=True)
            u_req = Mfull @ f + bias_forces(arm, q_meas, self.P @ vmeas, coordinates="actuator")
        else:
            u_req = Pp["alpha"] * f
            if cfg.control_law == "pid_gravity":
                u_req = u_req + gravity_torques(arm, q_meas, coordinates="actuator")
        Kt, g_amp = _dm(dt.torque_constant), _dm(dt.amp_gain)
        volts_per_torque = 1.0 / (N * Kt * g_amp)
        v_raw = u_req * volts_per_torque
        vmin, vmax, step = _dm(dt.dac_min), _dm(dt.dac_max_output), _dm(dt.dac_step)
        dac_sat = laws.dac_saturated(v_raw, vmin, vmax, step)
        if cfg.saturation:
            ulim = _dm(dt.output_torque_limit)
            u = ca.fmin(ca.fmax(u_req, -ulim), ulim)
            hold = (u_req > ulim) * (e > 0) + (u_req < -ulim) * (e < 0)
            integral = X["integral"] + Ts * ca.if_else(hold, 0.0, e)
        else:
            u = u_req
            integral = X["integral"] + Ts * e
        v = u * volts_per_torque
        if cfg.errors.superset:
            v_q = vmin + laws.dac_code(v, vmin, step, _dm(dt.dac_codes)) * step
            v_c = ca.fmin(ca.fmax(v, vmin), vmax) if cfg.saturation else v
            v = ca.if_else(Pp["quantize"] > 0.5, v_q, v_c)
        elif cfg.quantization:
            code = laws.dac_code(v, vmin, step, _dm(dt.dac_codes))
            v = vmin + code * step
        elif cfg.saturation:
            v = ca.fmin(ca.fmax(v, vmin), vmax)
        i_cmd = g_amp * v
        outs = [i_cmd, integral, meas, vmeas, u_req, u, v, dac_sat]
        return ca.Function("hsarm_controller", [x, u_in, p], [ca.cse(ca.vertcat(*outs))])

    def servo_step(self) -> ca.Function:
        """``(x_k, u_k, p) -> (x_{k+1}, y_k)`` as an MX function over the SX pieces."""
        n, S = self.n, self.cfg.substeps
        ctrl, sub = self.controller(), self.substep()
        x = ca.MX.sym("x", STATE.size(n))
        u_in = ca.MX.sym("u", INPUT.size(n))
        p = ca.MX.sym("p", PARAM.size(n))
        co = ctrl(x, u_in, p)
        i_cmd, integral, meas, vmeas, u_req, u, v, dac_sat = ca.vertsplit(co, n)
        X, U = STATE.split(x, n), INPUT.split(u_in, n)
        zeros = ca.MX.zeros(n)
        z0 = _SUB.join(
            {
                **{k: X[k] for k in _SUB.blocks if k in X},
                **dict.fromkeys(("acc_i", "acc_taud", "acc_lim", "acc_tauf"), zeros),
            }
        )
        fold = sub.fold(S)
        zS = fold(z0, ca.repmat(i_cmd, 1, S), ca.repmat(U["dist"], 1, S), ca.repmat(p, 1, S))
        Z = _SUB.split(zS, n)
        x1 = STATE.join(
            {**{k: Z[k] for k in STATE.blocks if k in Z}, "integral": integral, "meas_prev": meas}
        )
        y = SIGNAL.join(
            {
                "meas": meas,
                "vmeas": vmeas,
                "u_req": u_req,
                "u": u,
                "dac_v": v,
                "dac_sat": dac_sat,
                "current": Z["acc_i"] / S,
                "tau_d": Z["acc_taud"] / S,
                "limited": Z["acc_lim"] / S,
                "tau_f": Z["acc_tauf"] / S,
            }
        )
        return ca.Function(
            "hsarm_servo_step", [x, u_in, p], [x1, y], ["x", "u", "p"], ["x_next", "y"]
        )


# --------------------------------------------------------------------------- compiling


def _compile(f: ca.Function, backend: str, name: str) -> tuple[ca.Function, str, str]:
    """JIT-compile ``f`` (``backend`` 'jit' or 'auto'), or keep it in the VM; returns (f, ran, note)."""
    if backend == "vm":
        return f, "vm", "CasADi virtual machine (requested)"
    try:
        ins = f.mx_in()
        g = jit_function(name, ins, f.call(ins), f.name_in(), f.name_out())
        return g, "jit", "CasADi JIT (C code compiled with the shell compiler, -O2)"
    except Exception as exc:  # CasADi raises RuntimeError for any compiler failure
        if backend == "jit":
            raise SolverError(
                f"config.backend: 'jit' requested but the C compiler failed ({exc}); "
                "use backend='vm' or 'auto'"
            ) from exc
        warnings.warn(
            f"hsarm.simulate: JIT compilation failed ({str(exc).splitlines()[0]}); "
            "running the CasADi virtual machine (slower)",
            RuntimeWarning,
            stacklevel=3,
        )
        return f, "vm", f"CasADi virtual machine (JIT failed: {str(exc).splitlines()[0]})"


class CompiledPlant:
    """A compiled servo-period function and its mapaccum chunks, run through buffers.

    Use :func:`compiled_plant` (cached) rather than the constructor.
    """

    def __init__(self, arm: Arm, dt: DriveTrain, cfg: SimulationConfig):
        self.n = arm.n_joints
        b = _Builder(arm, dt, cfg)
        step = b.servo_step()
        self.step, self.backend, self.backend_note = _compile(step, cfg.backend, "hsarm_servo")
        self._chunks: dict[int, tuple[Any, Any]] = {}
        n = self.n
        self.sizes = (STATE.size(n), INPUT.size(n), PARAM.size(n), SIGNAL.size(n))

    def _chunk(self, m: int) -> tuple[Any, Any]:
        if m not in self._chunks:
            ns, nu, npar, _ = self.sizes
            F = self.step.mapaccum("hsarm_chunk", m, [0], [0])
            x0, U, p = ca.MX.sym("x0", ns), ca.MX.sym("U", nu, m), ca.MX.sym("p", npar)
            G = ca.Function("hsarm_chunk_p", [x0, U, p], F(x0, U, ca.repmat(p, 1, m)))
            buf, trigger = G.buffer()
            self._chunks[m] = (G, (buf, trigger))
        return self._chunks[m]

    def run(
        self, x0: np.ndarray, inputs: np.ndarray, params: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Advance ``m = len(inputs)`` servo periods.

        Parameters
        ----------
        x0 : ndarray, shape (n_state,)
        inputs : ndarray, shape (m, n_input)
        params : ndarray, shape (n_param,)

        Returns
        -------
        X : ndarray, shape (m, n_state)
            State after each period (``X[k]`` at ``t_(k+1)``).
        Y : ndarray, shape (m, n_signal)
            Signals of each period.
        """
        ns, nu, npar, ny = self.sizes
        U = np.ascontiguousarray(inputs, dtype=float)
        p = np.ascontiguousarray(params, dtype=float)
        m = U.shape[0]
        if U.shape != (m, nu) or p.shape != (npar,) or np.shape(x0) != (ns,):
            raise ValueError(
                f"run: expected x0 ({ns},), inputs (m, {nu}), params ({npar},); got "
                f"{np.shape(x0)}, {U.shape}, {p.shape}"
            )
        X = np.empty((m, ns))
        Y = np.empty((m, ny))
        xk = np.ascontiguousarray(x0, dtype=float).copy()
        k = 0
        for size in CHUNKS:
            while m - k >= size:
                _, (buf, trigger) = self._chunk(size)
                buf.set_arg(0, memoryview(xk))
                buf.set_arg(1, memoryview(U[k : k + size]))
                buf.set_arg(2, memoryview(p))
                buf.set_res(0, memoryview(X[k : k + size]))
                buf.set_res(1, memoryview(Y[k : k + size]))
                trigger()
                xk = X[k + size - 1].copy()
                k += size
        return X, Y


_CACHE: OrderedDict[bytes, CompiledPlant] = OrderedDict()
_CACHE_SIZE = 16


def _plant_key(arm: Arm, dt: DriveTrain, cfg: SimulationConfig) -> bytes:
    h = hashlib.sha256()
    h.update(pickle.dumps(_arm_signature(arm)))
    h.update(dt.key())
    h.update(repr((*cfg.structure_key(), cfg.backend)).encode())
    return h.digest()


def _arm_signature(arm: Arm) -> tuple[Any, ...]:
    """Every number of the arm the dynamics read (not its notes)."""
    return (
        tuple((r.alpha, r.a, r.d, r.theta_offset) for r in arm.dh),
        tuple((j.gear_ratio, j.rotor_inertia) for j in arm.joints),
        tuple((b.frame, b.mass, b.com.tobytes(), b.inertia.tobytes()) for b in arm.bodies),
        arm.tool.tobytes(),
        arm.gravity.tobytes(),
        arm.actuator_matrix.tobytes(),
        arm.actuator_offset.tobytes(),
        tuple(
            (
                nd.name,
                nd.parent,
                nd.R_fix.tobytes(),
                nd.p_fix.tobytes(),
                nd.coefficients.tobytes(),
                nd.offset,
            )
            for nd in arm.nodes
        ),
    )


def compiled_plant(arm: Arm, dt: DriveTrain, cfg: SimulationConfig) -> CompiledPlant:
    """The compiled plant for an arm (hardware applied), drive train and configuration.

    Cached per process on the numbers that enter the symbolic functions
    (:meth:`SimulationConfig.structure_key`, the arm's dynamics, the drive train), so a
    repeatability batch or several moves of one design compile once.
    """
    key = _plant_key(arm, dt, cfg)
    plant = _CACHE.get(key)
    if plant is None:
        plant = CompiledPlant(arm, dt, cfg)
        _CACHE[key] = plant
        while len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    else:
        _CACHE.move_to_end(key)
    return plant
