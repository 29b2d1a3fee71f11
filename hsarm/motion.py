"""The study's ``motion`` section: the standard cycle of the chosen design, timed
time-optimally under its hardware's envelope, and its thermally sustainable rate.

:func:`cycle_summary` is the work of the runner's ``motion`` phase: plain data for
``summary.json`` (``motion``, docs/output.md) and the cycle's trace for
``tables/motion_cycle.csv``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

import hsarm_core as hc
from hsarm_core.errors import HardwareLimitExceeded, ModelError

from .study import MotionSpec

__all__ = [
    "MOTION_METADATA",
    "THERMAL_TRACE_POINTS",
    "THERMAL_TRACE_TAUS",
    "TRACE_PERIOD",
    "cycle_summary",
]

#: Sample period of the cycle's trace and its thermal check [s].
TRACE_PERIOD = 1e-3

#: What the numbers of ``motion`` are (summary.json's ``metadata.motion``).
MOTION_METADATA: dict[str, dict[str, str]] = {
    "cycle_time_s": {
        "unit": "s",
        "label": "the cycle's period: its time-optimal moves (each smoothed over "
        "smoothing_window_s if motion.smoothing is set) + dwells",
    },
    "smoothing_window_s": {
        "unit": "s",
        "label": "what the moving averages each leg runs through add to it, the sum of "
        "smoothing_windows_s (each average's length, in order; 0 and empty: none); a leg's "
        "plan_duration_s is its time-optimal plan's, smoothed_slowdown the factor the plan "
        "is run slower by so the smoothed motion keeps every limit",
    },
    "sustained_cycle_time_s": {
        "unit": "s",
        "label": "the shortest period the motors sustain indefinitely (RMS torque, winding "
        "temperature): the cycle + the least extra dwell at the pick point",
    },
    "sustained_dwell_s": {"unit": "s", "label": "the extra dwell of the sustained cycle"},
    "cycles_per_minute": {"unit": "1/min", "label": "60 / cycle_time_s"},
    "sustained_cycles_per_minute": {"unit": "1/min", "label": "60 / sustained_cycle_time_s"},
    "limiting": {
        "unit": "-",
        "label": "phase 'move': the limit with the least slack over a stretch of a leg "
        "(from_mm, to_mm along the tool path, time_s spent there); phase 'sustained': what "
        "limits the sustained rate",
    },
    "limit_shares": {"unit": "-", "label": "fraction of the moving time each limit is active"},
    "speed_limits_rad_s": {
        "unit": "rad/s",
        "label": "per joint, actuator speed: the motor's and the gear's maximum input speed "
        "over the ratio (and Table 6.1's joint speeds with joint_limits: table)",
    },
    "thermal_trace": {
        "unit": "s, deg C",
        "label": "winding temperature over the cycle repeated from ambient (the per-cycle "
        "mean copper loss through each motor's thermal network)",
    },
}


def _cycle_note(radius_mm: float) -> str:
    if radius_mm > 0:
        return (
            f"tool-space straight segments with the corners blended by {radius_mm:g} mm "
            "arcs (the usual benchmark allows blended corners); each way one rest-to-rest "
            "time-optimal motion"
        )
    return (
        "tool-space straight segments with sharp corners: six rest-to-rest time-optimal "
        "lines (a sharp corner forces a stop)"
    )


def _thermal(cycle: Any) -> dict[str, Any]:
    return {
        "period_s": cycle.period,
        "dwell_s": cycle.dwell,
        "rms_torque_Nm": cycle.rms_torque.tolist(),
        "continuous_torque_Nm": cycle.continuous_torque.tolist(),
        "winding_temperature_rise_K": cycle.temperature_rise.tolist(),
        "allowed_rise_K": cycle.allowed_rise.tolist(),
        "sustainable": cycle.sustainable,
    }


def _timed(arm: hc.Arm, hardware: tuple[Any, ...], spec: MotionSpec) -> dict[str, Any]:
    """The cycle timed on ``arm`` with ``hardware``: the numbers of the ``motion`` block."""
    from hsarm_core.motion import prepare_standard_cycle, sustained_cycle, thermal_cycle

    c = spec.cycle
    assert c is not None
    limits = (
        {"velocity": arm.max_velocity, "acceleration": arm.max_acceleration}
        if spec.joint_limits == "table"
        else {}
    )
    prep = prepare_standard_cycle(
        arm,
        c.start_m,
        c.direction,
        payload_kg=c.payload_kg,
        corner_radius=1e-3 * c.corner_radius_mm,
        n_grid=spec.n_grid,
        corner_blend=c.corner_blend,
    )
    timing = prep.time(
        hardware=hardware,
        dwell=c.dwell_s,
        smoothing=spec.smoothing,
        smoothing_space=spec.smoothing_space,
        **limits,
    )
    limiting: list[dict[str, Any]] = [
        {
            "phase": "move",
            "leg": leg,
            "from_mm": 1e3 * a,
            "to_mm": 1e3 * b,
            "time_s": time,
            "constraint": limit,
        }
        for leg, a, b, time, limit in timing.active_spans()
    ]
    out: dict[str, Any] = {
        "cycle_time_s": timing.cycle_time,
        "cycles_per_minute": 60.0 / timing.cycle_time,
        "converged": timing.converged,
        "legs": [
            {
                "name": name,
                "length_mm": 1e3 * poly.length,
                "duration_s": move.duration,
                "converged": leg.converged,
                "max_ratio": leg.max_ratio,
                **(
                    {
                        "plan_duration_s": leg.duration,
                        "smoothed_slowdown": move.slowdown,
                        "smoothed_max_ratio": move.max_ratio,
                        "path_deviation_mm": 1e3 * move.path_deviation(),
                    }
                    if move is not leg
                    else {}
                ),
            }
            for name, poly, leg, move in zip(
                timing.leg_names, timing.polylines, timing.legs, timing.moves
            )
        ],
        "smoothing_window_s": timing.smoothing_window,
        "smoothing_windows_s": list(timing.smoothing_windows),
        "limit_shares": timing.limit_shares(),
    }
    try:
        sustained = sustained_cycle(
            timing.arm, timing.trajectory, hardware, dt=TRACE_PERIOD, ambient_c=c.ambient_c
        )
    except HardwareLimitExceeded as exc:
        flat_out = thermal_cycle(
            timing.arm, timing.trajectory, hardware, dt=TRACE_PERIOD, ambient_c=c.ambient_c
        )
        out |= {
            "sustained_cycle_time_s": None,
            "sustained_dwell_s": None,
            "sustained_cycles_per_minute": None,
            "thermal": _thermal(flat_out),
        }
        limiting.append({"phase": "sustained", "constraint": None, "note": str(exc)})
    else:
        out |= {
            "sustained_cycle_time_s": sustained.period,
            "sustained_dwell_s": sustained.dwell,
            "sustained_cycles_per_minute": 60.0 / sustained.period,
            "thermal": _thermal(sustained),
        }
        for name in sustained.limiting:
            note = "fails at once" if sustained.dwell == 0 and not sustained.sustainable else ""
            limiting.append({"phase": "sustained", "constraint": name, "note": note})
    out["limiting"] = limiting
    out["speed_limits_rad_s"] = {
        "motor_speed": [h.motor.max_speed / h.ratio for h in hardware],
        "drive_input_speed": [h.drive.max_input_speed / h.ratio for h in hardware],
        **({"table": arm.max_velocity.tolist()} if limits else {}),
    }
    extra = out["sustained_dwell_s"] or 0.0
    out["thermal_trace"] = _thermal_trace(timing, hardware, extra, c.ambient_c)
    out["_timing"] = timing
    out["_curves"] = [leg.limit_curves(hardware=hardware, **limits) for leg in prep.legs]
    return out


#: Points of the winding-temperature trace over repeated cycles (summary.json).
THERMAL_TRACE_POINTS = 200
#: The trace runs this many of the motors' longest thermal time constants.
THERMAL_TRACE_TAUS = 4.0


def _thermal_trace(
    timing: Any, hardware: tuple[Any, ...], extra_dwell: float, ambient_c: float
) -> dict[str, Any]:
    """Winding temperature over the cycle repeated from cold (ambient), per joint.

    Each cycle's copper loss is held at its mean over the cycle (the thermal time
    constants are far longer than a cycle), run through each motor's own thermal network
    (:meth:`ServoMotor.winding_temperature_rise`); the peak of the periodic steady state
    with the ripple inside a cycle is the ``thermal`` block's.
    """
    from hsarm_core.motion import motor_torque_trace

    move, hold = motor_torque_trace(timing.arm, timing.trajectory, hardware, TRACE_PERIOD)
    n_move, n_dwell = move.shape[0], round(extra_dwell / TRACE_PERIOD)
    period = (n_move + n_dwell) * TRACE_PERIOD
    taus = [h.motor.thermal_time_constant for h in hardware]
    taus += [h.motor.thermal_time_constant_winding or 0.0 for h in hardware]
    n_cycles = max(1, int(np.ceil(THERMAL_TRACE_TAUS * max(taus) / period)))
    k = np.unique(np.linspace(0, n_cycles - 1, THERMAL_TRACE_POINTS).round().astype(int))
    winding = []
    for j, h in enumerate(hardware):
        m = h.motor
        p_mean = (np.sum(m.copper_loss(move[:, j])) + n_dwell * m.copper_loss(hold[j])) / (
            n_move + n_dwell
        )
        rise = m.winding_temperature_rise(np.full(n_cycles, float(p_mean)), period)
        winding.append((ambient_c + rise[k]).tolist())
    return {
        "period_s": period,
        "cycle": "sustained" if n_dwell else "as timed",
        "t_s": ((k + 1) * period).tolist(),
        "winding_c": winding,
        "ambient_c": ambient_c,
        "note": "per-cycle mean copper loss held over each cycle, from ambient",
    }


def _trace(
    timing: Any, hardware: tuple[Any, ...], curves: list[dict[str, np.ndarray]]
) -> pd.DataFrame:
    """The cycle sampled every :data:`TRACE_PERIOD`: joints, actuator speeds, tool point,
    motor torques, and along each leg the path parameter ``s``, ``s_dot``, the active
    limit and each limit's largest ``s_dot`` there (``sd_max_<limit>``)."""
    from hsarm_core.motion import motor_torque_trace

    traj = timing.trajectory
    arm = timing.arm
    tau_m, _ = motor_torque_trace(arm, traj, hardware, TRACE_PERIOD)
    t = TRACE_PERIOD * np.arange(tau_m.shape[0])
    q, qd, _ = traj.evaluate(t)
    phid = hc.joint_to_actuator(arm, qd) - hc.joint_to_actuator(arm, np.zeros(arm.n_joints))
    tool = hc.forward_kinematics(arm, q)[:, :3, 3]
    cols: dict[str, Any] = {"t_s": t}
    for k, axis in enumerate("xyz"):
        cols[f"tool_{axis}_m"] = tool[:, k]
    for j in range(q.shape[1]):
        cols[f"q{j + 1}_rad"] = q[:, j]
        cols[f"qd{j + 1}_rad_s"] = qd[:, j]
        cols[f"phid{j + 1}_rad_s"] = phid[:, j]
        cols[f"tau_m{j + 1}_Nm"] = tau_m[:, j]
    leg_col = np.full(t.size, "dwell", dtype=object)
    s_col, sd_col = np.full(t.size, np.nan), np.full(t.size, np.nan)
    active = np.full(t.size, "", dtype=object)
    names = sorted({name for c in curves for name in c})
    sd_max = {name: np.full(t.size, np.nan) for name in names}
    t0, half = 0.0, len(timing.legs) // 2
    legs = zip(timing.leg_names, timing.legs, timing.moves, curves)
    for k, (name, leg, move, curve) in enumerate(legs):
        sel = (t >= t0) & (t <= t0 + move.duration)
        s, sd, _ = move.parameter(t[sel] - t0)
        leg_col[sel], s_col[sel], sd_col[sel] = name, s, sd
        seg = np.clip(np.searchsorted(leg.grid, s, side="right") - 1, 0, len(leg.active) - 1)
        active[sel] = np.asarray(leg.active, dtype=object)[seg]
        for limit, values in curve.items():
            sd_max[limit][sel] = np.interp(s, leg.grid, values)
        t0 += move.duration + (timing.dwell if k + 1 in (half, len(timing.legs)) else 0.0)
    cols |= {"leg": leg_col, "s": s_col, "sd_1_s": sd_col, "active": active}
    for limit in names:
        cols[f"sd_max_{limit}_1_s"] = sd_max[limit]
    return pd.DataFrame(cols)


def cycle_summary(
    arm: hc.Arm,
    hardware: tuple[Any, ...],
    spec: MotionSpec,
    alternatives: dict[str, tuple[Any, ...]] | None = None,
) -> tuple[dict[str, Any], pd.DataFrame | None]:
    """The ``motion`` block of summary.json and the cycle's trace (None on an error).

    Parameters
    ----------
    arm : hsarm_core.Arm
        The chosen design, without hardware or payload.
    hardware : tuple of JointHardware
    spec : MotionSpec
        With a ``cycle``.
    alternatives : dict of str to tuple of JointHardware, optional
        Other hardware sets: the cycle timed with each as well.
    """
    c = spec.cycle
    assert c is not None
    block: dict[str, Any] = {
        "cycle": {
            "kind": c.kind,
            "start_m": list(c.start_m),
            "direction": list(c.direction),
            "payload_kg": c.payload_kg,
            "dwell_s": c.dwell_s,
            "corner_radius_mm": c.corner_radius_mm,
            "corner_blend": c.corner_blend,
            "path": "rounded" if c.corner_radius_mm > 0 else "sharp",
            "path_note": _cycle_note(c.corner_radius_mm),
            "tool_orientation": "tool z pointing down, tool x along base x",
            "joint_limits": spec.joint_limits,
            "n_grid": spec.n_grid,
            "smoothing": spec.smoothing,
            "smoothing_space": spec.smoothing_space,
            "ambient_c": c.ambient_c,
        },
        "error": None,
    }
    try:
        timed = _timed(arm, hardware, spec)
    except ModelError as exc:
        return block | {"error": str(exc)}, None
    timing = timed.pop("_timing")
    curves = timed.pop("_curves")
    block["cycle"]["corners_m"] = timing.corners.tolist()
    block |= timed
    others: dict[str, Any] = {}
    for name, hw in (alternatives or {}).items():
        try:
            alt = _timed(arm, hw, spec)
        except ModelError as exc:
            others[name] = {"error": str(exc)}
            continue
        alt.pop("_timing")
        alt.pop("_curves")
        others[name] = {"error": None} | alt
    block["hardware_alternatives"] = others
    return block, _trace(timing, hardware, curves)
