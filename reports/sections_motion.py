"""The motion section: the standard pick-and-place cycle of the chosen design, timed
time-optimally under its hardware's envelope, and its thermally sustainable rate
(summary.json ``motion`` and ``tables/motion_cycle.csv``, docs/output.md).

Built from the output folder only; absent (no section) when the summary has no
``motion`` block.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from . import figures as F
from .data import OutputFolder
from .doc import Doc, html
from .units import fmt

__all__ = [
    "motion_section",
    "path_speed_figure",
    "tool_path_figure",
    "winding_figure",
]

#: Colour of each limit family in the path-speed figure (the active limit marked with it).
_LIMIT_COLOURS = {
    "velocity": "#7f7f7f",
    "acceleration": "#bcbd22",
    "torque": "#8c564b",
    "motor_speed": "#1f77b4",
    "drive_input_speed": "#17becf",
    "motor_current": "#d62728",
    "drive_torque": "#ff7f0e",
    "voltage": "#9467bd",
}


def _colour(name: str) -> str:
    return _LIMIT_COLOURS.get(name, "#2ca02c")


def tool_path_figure(df: pd.DataFrame, direction: Sequence[float]) -> Figure:
    """The tool point's path from above (x, y) and from the side (along ``direction``,
    z) [mm], one line over the whole cycle, the pick point marked."""
    fig = F._figure(2.4)
    top, side = fig.subplots(1, 2)
    x, y, z = (F._mm(df[f"tool_{a}_m"].to_numpy()) for a in "xyz")
    d = np.asarray(direction, dtype=float)[:2]
    d = d / (np.linalg.norm(d) or 1.0)
    along = (x - x[0]) * d[0] + (y - y[0]) * d[1]
    top.plot(x, y, "-", color=F.PALETTE[0], lw=1.0)
    top.plot(x[:1], y[:1], "o", color="0.2", ms=3, label="pick point")
    top.set_xlabel("x [mm]")
    top.set_ylabel("y [mm]")
    top.set_title("from above")
    top.set_aspect("equal", adjustable="datalim")
    top.legend(loc="best")
    side.plot(along, z, "-", color=F.PALETTE[0], lw=1.0)
    side.plot(along[:1], z[:1], "o", color="0.2", ms=3)
    side.set_xlabel("along the cycle's direction [mm]")
    side.set_ylabel("z [mm]")
    side.set_title("from the side")
    side.set_aspect("equal", adjustable="datalim")
    return fig


def joint_speed_figure(df: pd.DataFrame, limits: Mapping[str, Sequence[float]]) -> Figure:
    """Each actuator's speed against time [deg/s] with its speed limits (± lines)."""
    n = sum(1 for c in df.columns if c.startswith("phid") and c.endswith("_rad_s"))
    labels = {
        "motor_speed": "motor max speed / N",
        "drive_input_speed": "gear max input speed / N",
        "table": "Table 6.1 (joint speed)",
    }
    styles = {"motor_speed": "-", "drive_input_speed": "--", "table": ":"}
    fig = F._figure(1.55 * math.ceil(n / 3) + 0.55, constrained=False)
    axes = F._joint_axes(fig, n, legend_rows=1)
    t = df["t_s"].to_numpy()
    for j, ax in enumerate(axes, start=1):
        w = F._deg(df[f"phid{j}_rad_s"].to_numpy())
        ax.plot(t, w, "-", color=F.DATA_COLOURS[0], lw=0.9, label="actuator speed")
        for name, values in limits.items():
            if j - 1 < len(values) and values[j - 1] is not None:
                v = float(F._deg(values[j - 1]))
                for sign in (1, -1):
                    ax.axhline(
                        sign * v,
                        ls=styles.get(name, "-"),
                        color="#d62728",
                        lw=0.9,
                        label=labels.get(name, name) if sign > 0 else None,
                    )
        ax.set_title(f"joint {j}", pad=2)
        ax.set_xlabel("t [s]", labelpad=1)
        ax.set_ylabel("speed [deg/s]")
    handles, names = axes[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncols=min(4, len(names)), frameon=False)
    return fig


def _family(label: str) -> str:
    return str(label).split()[0] if isinstance(label, str) and label else ""


def path_speed_figure(df: pd.DataFrame) -> Figure:
    """``s_dot`` against ``s`` for each leg, over each limit's largest ``s_dot`` (thin
    lines), the profile coloured by the limit active on it."""
    legs = [leg for leg in dict.fromkeys(df["leg"]) if leg != "dwell"]
    curves = [c for c in df.columns if c.startswith("sd_max_") and c.endswith("_1_s")]
    n = max(1, len(legs))
    families = {_family(a) for a in df.loc[df["leg"] != "dwell", "active"]}
    legend_rows = math.ceil((len(curves) + len(families)) / 3) + 1  # + the axis label
    fig = F._figure(2.3 * math.ceil(n / 2) + 0.3 + 0.16 * legend_rows, constrained=False)
    axes = F._joint_axes(fig, n, legend_rows=legend_rows, max_cols=2)
    seen: dict[str, Any] = {}
    for ax, leg in zip(axes, legs, strict=False):
        d = df[df["leg"] == leg].sort_values("s")
        s, sd = d["s"].to_numpy(), d["sd_1_s"].to_numpy()
        top = float(np.nanmax(sd)) if sd.size else 1.0
        for c in curves:
            name = c[len("sd_max_") : -len("_1_s")]
            v = d[c].to_numpy(dtype=float)
            finite = np.isfinite(v)
            if not finite.any():
                continue
            (line,) = ax.plot(s[finite], v[finite], "-", lw=0.8, color=_colour(name), alpha=0.6)
            seen.setdefault(f"{name} (its largest ṡ)", line)
        fam = np.array([_family(a) for a in d["active"]])
        ax.plot(s, sd, "-", color="0.15", lw=0.6)
        for name in dict.fromkeys(fam):
            mask = fam == name
            pts = ax.scatter(s[mask], sd[mask], s=2.0, color=_colour(name), zorder=3)
            seen.setdefault(f"active: {name}", pts)
        ax.set_ylim(0, 1.6 * top)
        ax.set_title(f"leg {leg}", pad=2)
        ax.set_xlabel("s [-]")
        ax.set_ylabel("ṡ [1/s]")
    if seen:
        fig.legend(
            list(seen.values()), list(seen), loc="lower center", ncols=3, frameon=False,
            markerscale=3,
        )  # fmt: skip
    return fig


def winding_figure(trace: Mapping[str, Any], limit_c: Sequence[float], peak_c: Sequence[float]):
    """Winding temperature [deg C] of each joint over the repeated cycle, its limit dashed
    and the periodic steady state's peak (with the ripple inside a cycle) marked."""
    fig = F._figure(2.5)
    ax = fig.subplots()
    t = np.asarray(trace["t_s"], dtype=float)
    for j, temps in enumerate(trace["winding_c"]):
        colour = F.PALETTE[j % len(F.PALETTE)]
        ax.plot(t, temps, "-", lw=1.0, color=colour, label=f"joint {j + 1}")
        if j < len(peak_c) and peak_c[j] is not None:
            ax.plot([t[-1]], [peak_c[j]], "o", ms=3, color=colour)
    lims = sorted({round(float(v), 6) for v in limit_c if v is not None})
    for k, v in enumerate(lims):
        ax.axhline(v, ls="--", color="#d62728", lw=1.0, label="winding limit" if k == 0 else None)
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.set_xlabel("time from cold [s]")
    ax.set_ylabel("winding temperature [°C]")
    ax.legend(loc="center left", ncols=2)
    return fig


def _limit_text(shares: Mapping[str, float], top: int = 4) -> str:
    items = sorted(shares.items(), key=lambda kv: -float(kv[1]))[:top]
    return ", ".join(f"{k} {100 * float(v):.0f} %" for k, v in items)


def motion_section(doc: Doc, out: OutputFolder) -> None:
    """The standard cycle's path, joint speeds, path-speed profile, winding temperature and
    the cycle times, when the summary has a ``motion`` block; nothing otherwise."""
    m = out.summary.get("motion")
    if not isinstance(m, Mapping):
        return
    sec = doc.section("motion", "Time-optimal motion: the standard cycle")
    cyc = m.get("cycle") or {}
    if m.get("error"):
        sec.note(html("The standard cycle could not be timed: {}", m["error"]))
        return
    table = m.get("table")
    where = html("tables/{}", table) if table else html("the summary")
    sec.p(
        html(
            "The standard pick-and-place cycle [adept-cycle] of the chosen design: from the pick "
            "point [{}] m, 25 mm up, 305 mm across along [{}], 25 mm down and back, carrying "
            "{} kg, {}. Each leg is timed time-optimally (reachability analysis, [pham2018]) "
            "under the hardware's envelope: motor current through the gear's efficiency, "
            "amplifier voltage against the back EMF, gear torque, shaft speeds, friction{}; "
            "every limit is checked at 20 times the grid density ({} grid points per leg). "
            "It leaves out the servo loop (the cycle is not simulated here), the links' "
            "flexibility and the thermal coupling between motors.",
            ", ".join(f"{v:g}" for v in cyc.get("start_m", [])),
            ", ".join(f"{v:g}" for v in cyc.get("direction", [])),
            fmt(cyc.get("payload_kg")),
            cyc.get("path_note", ""),
            "; and Table 6.1's joint speed and acceleration limits"
            if cyc.get("joint_limits") == "table"
            else "",
            cyc.get("n_grid", "–"),
        )
    )
    df = out.table(str(table), ("t_s", "tool_x_m", "tool_y_m", "tool_z_m")) if table else None
    if df is not None:
        sec.add(
            doc.figure(
                tool_path_figure(df, cyc.get("direction", (1.0, 0.0, 0.0))),
                html(
                    "The tool point's path over the cycle, from above and from the side: "
                    "forward kinematics of the timed joint angles, from {} (tool_x_m, "
                    "tool_y_m, tool_z_m, every 1 ms). The corner arcs are the path as "
                    "planned; the servo's tracking error is not in it.",
                    where,
                ),
                alt="tool path of the standard cycle from above and from the side",
            )
        )
        limits = m.get("speed_limits_rad_s") or {}
        if any(c.startswith("phid") for c in df.columns) and limits:
            sec.add(
                doc.figure(
                    joint_speed_figure(df, limits),
                    html(
                        "Each actuator's speed against time (from {}, phid&lt;j&gt;_rad_s, "
                        "the motor shaft's speed over the gear ratio) with its limits "
                        "(summary.json motion.speed_limits_rad_s: the motor's maximum speed "
                        "and the gear's maximum input speed over the ratio). Table 6.1's "
                        "limits, when applied, bound the DH joint speeds (qd&lt;j&gt;_rad_s), "
                        "equal to these except for coupled wrist joints.",
                        where,
                    ),
                    alt="actuator speeds against time with their limits",
                )
            )
        if {"leg", "s", "sd_1_s", "active"} <= set(df.columns):
            sec.add(
                doc.figure(
                    path_speed_figure(df),
                    html(
                        "The path speed ṡ against the path parameter s of each leg (dots, "
                        "coloured by the limit with the least slack there) over each limit's "
                        "largest ṡ at that s alone (thin lines: the maximum-velocity curves "
                        "[pham2018], at the grid points, interpolated; a back-EMF or "
                        "efficiency term linearised, no higher than the speed limits' cap). "
                        "From {} (s, sd_1_s, active, sd_max_&lt;limit&gt;_1_s). Where the "
                        "profile lies below every curve an acceleration or torque limit "
                        "binds: it bounds ṡ's rate of change, not ṡ.",
                        where,
                    ),
                    alt="path speed against path parameter with the limit curves",
                )
            )
    thermal = m.get("thermal") or {}
    trace = m.get("thermal_trace")
    if isinstance(trace, Mapping) and trace.get("winding_c"):
        ambient = float(trace.get("ambient_c", cyc.get("ambient_c", 40.0)))
        allowed = thermal.get("allowed_rise_K") or []
        rises = thermal.get("winding_temperature_rise_K") or []
        sec.add(
            doc.figure(
                winding_figure(
                    trace,
                    [ambient + float(a) for a in allowed],
                    [ambient + float(r) for r in rises],
                ),
                html(
                    "Winding temperature of each motor with the cycle repeated from cold "
                    "({} cycle, period {} s, ambient {} °C): each cycle's mean copper loss "
                    "through the motor's thermal network (catalogue resistances and time "
                    "constants; summary.json motion.thermal_trace). Dots: the peak of the "
                    "periodic steady state with the ripple inside a cycle "
                    "(motion.thermal.winding_temperature_rise_K); dashed: the winding limit. "
                    "It leaves out the copper resistance's rise with temperature and the "
                    "motors' heating of each other.",
                    trace.get("cycle", ""),
                    fmt(trace.get("period_s")),
                    fmt(ambient),
                ),
                alt="winding temperatures over repeated cycles",
            )
        )
    sustained_limits = [
        str(e.get("constraint") or e.get("note") or "")
        for e in m.get("limiting") or []
        if isinstance(e, Mapping) and e.get("phase") == "sustained"
    ]
    rows = [
        ["cycle time (time-optimal)", m.get("cycle_time_s"), "s",
         "moves + dwells (motion.cycle_time_s)"],
        ["cycles per minute", m.get("cycles_per_minute"), "1/min", "60 / cycle time"],
        ["sustained cycle time", m.get("sustained_cycle_time_s"), "s",
         "+ the least extra dwell the motors sustain indefinitely (RMS torque, winding "
         "temperature)"],
        ["sustained cycles per minute", m.get("sustained_cycles_per_minute"), "1/min",
         "60 / sustained cycle time"],
        ["limits while moving", _limit_text(m.get("limit_shares") or {}), None,
         "share of the moving time each limit is active (motion.limit_shares)"],
        ["limits of the sustained rate", ", ".join(sustained_limits) or "–", None,
         "motion.limiting, phase sustained"],
    ]  # fmt: skip
    sec.add(
        doc.table(
            [("quantity", None), ("value", None), ("unit", None), ("how", None)],
            [[r[0], r[1] if isinstance(r[1], str) else fmt(r[1]), r[2] or "", r[3]] for r in rows],
            html(
                "The standard cycle's times and what limits them (summary.json motion). "
                "The cycle time is the time-optimal moves' on the grid (within about 1 % "
                "of the converged value at 100 grid points; converged: {}); the sustained "
                "rate is thermal only (no fatigue or lubrication limit of the gears).",
                "yes" if m.get("converged") else "no",
            ),
        )
    )
