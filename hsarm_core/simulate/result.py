"""The result of one simulated move: arrays per servo period, a DataFrame, the energy balance.

Row ``k`` of every array belongs to the servo sample ``t_k = k T_s``: angles, rates and
energy integrals are the values **at** ``t_k``; commands, D/A volts and saturation flags
are what the controller computed at ``t_k`` and held over ``[t_k, t_k + T_s)``; currents,
motor torques, drive torques, friction torques and copper losses are **means over that
period** (the current can change inside a period when the supply voltage limits it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..arm import Arm
from ..dynamics import mass_matrix, potential_energy
from .config import DriveTrain, SimulationConfig

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["COLUMNS", "EnergyBalance", "SimulationResult"]

#: Columns of :meth:`SimulationResult.to_frame` (``{k}`` = joint 1..n) and their meaning.
COLUMNS: dict[str, str] = {
    "t_s": "time of the servo sample t_k [s]",
    "q{k}_des_rad": "desired DH joint angle (the trajectory) [rad]",
    "q{k}_rad": "actual DH joint angle of the link (after the drive's deflection) [rad]",
    "e{k}_rad": "tracking error q_des - q of the link [rad]",
    "q{k}_meas_rad": "DH joint angle the controller measured (motor-side sensor / N, quantised) [rad]",
    "qd{k}_des_rad_s": "desired DH joint rate [rad/s]",
    "qd{k}_rad_s": "actual DH joint rate of the link [rad/s]",
    "u{k}_Nm": "controller output after saturation, torque at the drive output (actuator k) [N m]",
    "tau_m{k}_Nm": "motor torque Kt i, mean over the servo period [N m]",
    "i{k}_A": "motor current (rms phase current for a sinusoidal motor), period mean [A]",
    "v{k}_V": "motor terminal voltage R_v i + Ke w (rms line-to-line for a sinusoidal motor) [V]",
    "w_m{k}_rad_s": "motor shaft speed at the sample [rad/s]",
    "p_cu{k}_W": "copper loss, mean over the servo period [W]",
    "tau_d{k}_Nm": "harmonic-drive output torque (spring + damping), period mean [N m]",
    "tau_f{k}_Nm": "drive friction torque referred to the output, period mean [N m]",
    "defl{k}_rad": "drive deflection psi - phi at the output (motor angle / N - link angle) [rad]",
    "dac{k}_V": "D/A output voltage (quantised, saturated) [V]",
    "sat{k}": "True where the D/A request was outside its +/- span (the D/A clipped)",
    "lim{k}": "fraction of the period the amplifier limited the current (peak current or supply voltage)",
    "tool_err_mm": "distance between the attained and the commanded tool position [mm]",
    "tool_rot_err_rad": "angle of the rotation between attained and commanded tool orientation [rad]",
}


@dataclass(frozen=True, slots=True)
class EnergyBalance:
    """Energy bookkeeping of a simulated move; every array has shape (m,) [J].

    ``residual = (T + V + E_s)(t) - (T + V + E_s)(0) + W_friction + W_damping - W_in - W_dist``
    is zero for the exact solution; the simulation's integrator makes it small (second
    order in the step).

    Attributes
    ----------
    t : ndarray [s]
    kinetic : ndarray
        ``T = 1/2 phid^T M(phi) phid + 1/2 sum J_r psid^2`` (links + motor sides).
    potential : ndarray
        Gravity ``V(q)`` (:func:`hsarm_core.potential_energy`).
    spring : ndarray
        Elastic energy ``E_s`` of the drives (three-slope curve).
    work_in : ndarray
        Work of the motor torques on the rotors, ``integral Kt i w_m dt``.
    friction : ndarray
        Work against drive friction (>= 0 up to the predictor's error).
    damping : ndarray
        Energy dissipated by the drives' structural damping (>= 0).
    disturbance : ndarray
        Work of the external link torques.
    copper : ndarray
        Copper loss ``integral R_eff i^2 dt``; the electrical input is ``work_in + copper``.
    residual : ndarray
    scale : float [J]
        ``max(max |W_in|, max (T + E_s), max |V - V(0)|, max |W_dist|)``.
    relative_error : float
        ``max |residual| / scale``.
    """

    t: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    spring: np.ndarray
    work_in: np.ndarray
    friction: np.ndarray
    damping: np.ndarray
    disturbance: np.ndarray
    copper: np.ndarray
    residual: np.ndarray
    scale: float
    relative_error: float


@dataclass(frozen=True, slots=True, eq=False)
class SimulationResult:
    """One simulated move (see the module notes for what each row means).

    Attributes
    ----------
    t : ndarray, shape (m,) [s]
    q_des, qd_des, qdd_des : ndarray, shape (m, n) [rad, rad/s, rad/s^2]
        The trajectory in DH joint coordinates.
    q, qd : ndarray, shape (m, n) [rad, rad/s]
        Actual DH angles and rates of the links.
    phi, phid : ndarray, shape (m, n)
        Link angles and rates in actuator coordinates (``q = P phi + c``).
    psi, psid : ndarray, shape (m, n)
        Motor side: motor angle and rate divided by N (actuator coordinates).
    phi_meas : ndarray, shape (m, n) [rad]
        What the controller measured (actuator coordinates, output side).
    q_meas : ndarray, shape (m, n) [rad]
        The same in DH coordinates.
    u_req, u : ndarray, shape (m, n) [N m]
        Controller output before and after saturation (output side).
    dac_v : ndarray, shape (m, n) [V]
    dac_sat : ndarray of bool, shape (m, n)
    current, motor_torque, motor_speed, voltage, copper_loss : ndarray, shape (m, n)
        [A], [N m], [rad/s], [V], [W] (period means except the speed, see module notes).
    drive_torque, deflection, friction_torque : ndarray, shape (m, n)
        [N m], [rad], [N m] at the drive output.
    limited : ndarray, shape (m, n)
        Fraction of each period the amplifier limited the current.
    work_in, friction_work, damping_work, copper_energy, disturbance_work : ndarray, shape (m, n) [J]
        Energy integrals per joint from 0 to t_k.
    tool_error_mm : ndarray, shape (m,) [mm]
    tool_rotation_error : ndarray, shape (m,) [rad]
    initial_state, final_state : ndarray, shape (n_state,)
        Plant and controller state at t_0 and after the last period, in the layout of
        :data:`hsarm_core.simulate.plant.STATE`.
    backend : str
        ``'jit'`` or ``'vm'``: what ran; ``backend_note`` says more.
    backend_note : str
    config : SimulationConfig
    arm : Arm
        The simulated arm (payload and hardware applied).
    kinematic_arm : Arm
        The arm whose forward kinematics gave the attained tool pose (the calibration-
        perturbed one when ``config.link_length_error > 0``, else ``arm``).
    drive_train : DriveTrain
    seed : int
    tool_pose : ndarray, shape (m, 4, 4), optional
        The attained tool pose at each sample (``kinematic_arm``'s forward kinematics of
        ``q``), kept so that readings of the pose need not compute it again.
    commanded_tool_pose : ndarray, shape (m, 4, 4), optional
        The commanded tool pose at each sample (``arm``'s forward kinematics of ``q_des``).
    """

    t: np.ndarray
    q_des: np.ndarray
    qd_des: np.ndarray
    qdd_des: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    phi: np.ndarray
    phid: np.ndarray
    psi: np.ndarray
    psid: np.ndarray
    phi_meas: np.ndarray
    q_meas: np.ndarray
    u_req: np.ndarray
    u: np.ndarray
    dac_v: np.ndarray
    dac_sat: np.ndarray
    current: np.ndarray
    motor_torque: np.ndarray
    motor_speed: np.ndarray
    voltage: np.ndarray
    copper_loss: np.ndarray
    drive_torque: np.ndarray
    deflection: np.ndarray
    friction_torque: np.ndarray
    limited: np.ndarray
    work_in: np.ndarray
    friction_work: np.ndarray
    damping_work: np.ndarray
    copper_energy: np.ndarray
    disturbance_work: np.ndarray
    tool_error_mm: np.ndarray
    tool_rotation_error: np.ndarray
    initial_state: np.ndarray
    final_state: np.ndarray
    backend: str
    backend_note: str
    config: SimulationConfig
    arm: Arm
    kinematic_arm: Arm
    drive_train: DriveTrain
    seed: int
    tool_pose: np.ndarray | None = None
    commanded_tool_pose: np.ndarray | None = None

    @property
    def n_joints(self) -> int:
        return int(self.q.shape[1])

    @property
    def servo_period(self) -> float:
        return self.config.servo_period

    @property
    def duration(self) -> float:
        """Simulated time ``t_(m-1) + T_s`` [s]."""
        return float(self.t[-1] + self.config.servo_period)

    def saturation_time(self) -> np.ndarray:
        """Time the D/A clipped, per joint [s], shape (n,)."""
        return self.dac_sat.sum(axis=0) * self.config.servo_period

    @property
    def tool_des_end(self) -> np.ndarray:
        """The commanded tool position at the end of the move [m], shape (3,)."""
        if self.commanded_tool_pose is not None:
            return self.commanded_tool_pose[-1, :3, 3].copy()
        from ..kinematics import forward_kinematics

        return forward_kinematics(self.arm, self.q_des[-1])[:3, 3]

    def final_tool_pose(self) -> np.ndarray:
        """Attained tool pose at the last sample, shape (4, 4) (``kinematic_arm``'s FK)."""
        if self.tool_pose is not None:
            return self.tool_pose[-1].copy()
        from ..kinematics import forward_kinematics

        return forward_kinematics(self.kinematic_arm, self.q[-1])

    def to_frame(self) -> pd.DataFrame:
        """One row per servo period; columns and units in :data:`COLUMNS`."""
        n = self.n_joints
        data: dict[str, np.ndarray] = {"t_s": self.t}
        per_joint = (
            ("q{k}_des_rad", self.q_des),
            ("q{k}_rad", self.q),
            ("e{k}_rad", self.q_des - self.q),
            ("q{k}_meas_rad", self.q_meas),
            ("qd{k}_des_rad_s", self.qd_des),
            ("qd{k}_rad_s", self.qd),
            ("u{k}_Nm", self.u),
            ("tau_m{k}_Nm", self.motor_torque),
            ("i{k}_A", self.current),
            ("v{k}_V", self.voltage),
            ("w_m{k}_rad_s", self.motor_speed),
            ("p_cu{k}_W", self.copper_loss),
            ("tau_d{k}_Nm", self.drive_torque),
            ("tau_f{k}_Nm", self.friction_torque),
            ("defl{k}_rad", self.deflection),
            ("dac{k}_V", self.dac_v),
            ("sat{k}", self.dac_sat),
            ("lim{k}", self.limited),
        )
        for pattern, arr in per_joint:
            for j in range(n):
                data[pattern.format(k=j + 1)] = arr[:, j]
        data["tool_err_mm"] = self.tool_error_mm
        data["tool_rot_err_rad"] = self.tool_rotation_error
        import pandas as pd  # here: pandas is slow to import

        return pd.DataFrame(data)

    def energy_balance(self) -> EnergyBalance:
        """Kinetic, potential and elastic energy against the energy integrals (see :class:`EnergyBalance`)."""
        arm, dt = self.arm, self.drive_train
        M = mass_matrix(arm, self.q, coordinates="actuator", include_drive_inertia=False)
        T_link = 0.5 * np.einsum("ki,kij,kj->k", self.phid, M, self.phid)
        T_motor = 0.5 * (self.psid**2 * dt.reflected_inertia).sum(axis=1)
        kinetic = T_link + T_motor
        potential = np.asarray(potential_energy(arm, self.q), dtype=float).reshape(-1)
        if self.config.rigid:
            spring = np.zeros_like(kinetic)
        else:
            spring = dt.spring_energy(self.psi - self.phi).sum(axis=1)
        w_in = self.work_in.sum(axis=1)
        fr = self.friction_work.sum(axis=1)
        dm = self.damping_work.sum(axis=1)
        wd = self.disturbance_work.sum(axis=1)
        stored = kinetic + potential + spring
        residual = stored - stored[0] + fr + dm - w_in - wd
        scale = float(
            max(
                np.max(np.abs(w_in)),
                np.max(kinetic + spring),
                np.max(np.abs(potential - potential[0])),
                np.max(np.abs(wd)),
                1e-300,
            )
        )
        return EnergyBalance(
            t=self.t,
            kinetic=kinetic,
            potential=potential,
            spring=spring,
            work_in=w_in,
            friction=fr,
            damping=dm,
            disturbance=wd,
            copper=self.copper_energy.sum(axis=1),
            residual=residual,
            scale=scale,
            relative_error=float(np.max(np.abs(residual)) / scale),
        )
