"""Sections 3-7 of the report: the workspace maps (decoupling), the inertia ellipses, the
power maps, the Pareto fronts and the chosen design's drawing (1-2: :mod:`.sections_study`).

Each function reads the output folder (:class:`reports.data.OutputFolder`), adds blocks
to one section of the :class:`reports.doc.Doc` and cites, in every caption, the file and
key or column it shows.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd
from markupsafe import Markup

from . import figures as F
from .data import DESIGN_COLUMNS, WORKSPACE_COLUMNS, OutputFolder
from .doc import Cell, Doc, Section, html, ident
from .units import Metadata, convert, fmt

__all__ = [
    "decoupling_section",
    "design_section",
    "ellipse_section",
    "mechanism_order",
    "pareto_section",
    "power_section",
]

STAGE_LABEL = {"initial": "initial design", "optimised": "optimised design"}


def _stage_label(entry: Mapping[str, Any], stage: str) -> str:
    """``optimised design``, or for a mechanism whose solve failed, what the stage really is."""
    if stage == "optimised" and not entry.get("success"):
        return "final iterate (solve failed)"
    return STAGE_LABEL.get(stage, stage)


def mechanism_order(out: OutputFolder) -> list[str]:
    """Mechanisms best first (``selection.ranking``), then any others in summary order."""
    mechs = list(out.summary["mechanisms"])
    ranking = (out.summary.get("selection") or {}).get("ranking") or []
    first = [m for m in ranking if m in mechs]
    return first + [m for m in mechs if m not in first]


def _stages(df: pd.DataFrame) -> list[str]:
    present = [str(s) for s in pd.unique(df["stage"])]
    known = [s for s in F.STAGE_ORDER if s in present]
    return known + [s for s in present if s not in known]


def _objective(entry: Mapping[str, Any], stage: str, name: str) -> Any:
    """A mechanism's objective value at a stage (``initial`` or the final design)."""
    if stage == "initial":
        return ((entry.get("initial") or {}).get("objectives") or {}).get(name)
    return (entry.get("objectives") or {}).get(name)


def _agrees(a: Any, b: Any) -> bool | None:
    if a is None or b is None:
        return None
    try:
        a, b = float(a), float(b)
    except (TypeError, ValueError):
        return None
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-12)


def _scaled(v: Any, factor: float) -> Any:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return float(v) * factor
    return v


def _agree_cell(ok: bool | None) -> Cell:
    if ok is None:
        return Cell("–")
    return Cell("agrees", "pass") if ok else Cell("differs", "fail")


# --- 3, 4, 5 -------------------------------------------------------------------------------


def _workspace(out: OutputFolder, m: str) -> pd.DataFrame | None:
    name = f"workspace_{m}.csv"
    if not out.has_table(name):
        return None
    return out.table(name, WORKSPACE_COLUMNS)


def decoupling_section(doc: Doc, out: OutputFolder) -> None:
    sec = doc.section("decoupling", "Decoupling maps")
    sec.p(
        "The decoupling ratio |H12|/√(H11 H22) of the 2×2 inertia matrix of joints 2 and 3 in "
        "actuator coordinates (0: decoupled, [thesis] (2.2.4); H from (2.5.1)-(2.5.3)) at every "
        "point of the workspace sample, before and after optimisation."
    )
    rows = []
    for m in mechanism_order(out):
        df = _workspace(out, m)
        if df is None:
            sec.note(f"{m}: no tables/workspace_{m}.csv in the output folder: no map.")
            continue
        entry = out.summary["mechanisms"][m]
        panels = []
        for stage in _stages(df):
            d = df[df["stage"] == stage]
            panels.append(
                (
                    f"{m}, {_stage_label(entry, stage)}: max {fmt(float(d['decoupling'].max()))}",
                    d,
                )
            )
            rec = _objective(entry, stage, "decoupling_max")
            rows.append(
                (
                    m,
                    stage,
                    len(d),
                    float(d["decoupling"].max()),
                    float(d["decoupling"].mean()),
                    rec,
                    _agree_cell(_agrees(rec, float(d["decoupling"].max()))),
                )
            )
        fig = F.workspace_map_figure(
            panels, "decoupling", "decoupling |H12|/√(H11 H22) [–]", cmap="viridis"
        )
        sec.add(
            doc.figure(
                fig,
                html(
                    "Decoupling of {m} over θ2 × θ3 (worst over θ1 where several), one colour bar per "
                    "panel. From tables/workspace_{m}.csv, column decoupling = |H12|/√(H11 H22), "
                    "[thesis] (2.2.4); the worst value is summary.json mechanisms.{m}.objectives.decoupling_max "
                    "= {v} (initial: {v0}).",
                    m=m,
                    v=fmt(_objective(entry, "optimised", "decoupling_max")),
                    v0=fmt(_objective(entry, "initial", "decoupling_max")),
                ),
                alt=f"decoupling map of {m}",
            )
        )
    if rows:
        sec.add(
            doc.table(
                [
                    ("mechanism", None),
                    ("stage", None),
                    ("points", "count"),
                    ("max (table)", "–"),
                    ("mean (table)", "–"),
                    ("decoupling_max (summary)", "–"),
                    ("check", None),
                ],
                rows,
                "Decoupling over the workspace: maximum and mean of column decoupling of "
                "tables/workspace_&lt;mechanism&gt;.csv per stage, beside summary.json "
                "mechanisms.&lt;name&gt;[.initial].objectives.decoupling_max.",
            )
        )


def ellipse_section(doc: Doc, out: OutputFolder) -> None:
    sec = doc.section("ellipses", "Inertia ellipses across the workspace")
    sec.p(
        "At every tip (wrist-centre) position (r, z) of the workspace sample, the Cartesian inertia "
        "ellipse xᵀ C x = 1 with C = J⁻ᵀ H J⁻¹ ([thesis] (2.4.2), (2.4.3)), as in the source's "
        "Figures 2.2 and 4.6: a good design has near-circles that change little over the workspace."
    )
    data = {}
    for m in mechanism_order(out):
        df = _workspace(out, m)
        if df is None:
            sec.note(f"{m}: no tables/workspace_{m}.csv in the output folder: no ellipses.")
            continue
        data[m] = df
    if not data:
        return
    scale, big = F.ellipse_scale([d[d["stage"] == s] for d in data.values() for s in _stages(d)])
    rows = []
    for m, df in data.items():
        entry = out.summary["mechanisms"][m]
        panels = []
        for stage in _stages(df):
            d = df[df["stage"] == stage]
            panels.append((f"{m}, {_stage_label(entry, stage)}", d))
            rec = _objective(entry, stage, "isotropy_min")
            rows.append(
                (
                    m,
                    stage,
                    float(d["isotropy"].min()),
                    float(d["isotropy"].mean()),
                    rec,
                    _agree_cell(_agrees(rec, float(d["isotropy"].min()))),
                )
            )
        fig = F.ellipse_figure(panels, scale)
        sec.add(
            doc.figure(
                fig,
                html(
                    "Inertia ellipses of {m} (plane θ1 nearest 0). C from columns C11_kg, C12_kg, "
                    "C22_kg of tables/workspace_{m}.csv; all ellipses of this section drawn with one "
                    "common scale ({s} mm per unit semi-axis: the largest semi-axis, {b} m/s per √J, "
                    "is 0.45 × the median point spacing) so sizes compare across points, stages and "
                    "mechanisms; colour: isotropy (minor/major axis, column isotropy).",
                    m=m,
                    s=fmt(scale),
                    b=fmt(big),
                ),
                alt=f"inertia ellipses of {m}",
            )
        )
    sec.add(
        doc.table(
            [
                ("mechanism", None),
                ("stage", None),
                ("min isotropy (table)", "–"),
                ("mean isotropy (table)", "–"),
                ("isotropy_min (summary)", "–"),
                ("check", None),
            ],
            rows,
            "Isotropy (minor/major semi-axis of xᵀCx = 1): column isotropy of "
            "tables/workspace_&lt;mechanism&gt;.csv, beside summary.json objectives.isotropy_min.",
        )
    )


def power_section(doc: Doc, out: OutputFolder) -> None:
    sec = doc.section("power", "Power dissipation")
    sec.p(
        "The mean power dissipation ratio A = trace(L)/n, L = J diag(1/k²) Jᵀ ([thesis] (2.3.3)): the "
        "mean copper loss in the motors per unit squared tip force over all force directions "
        "(lower is better), with k the motor constants referred to the joints."
    )
    data = {}
    rows = []
    for m in mechanism_order(out):
        df = _workspace(out, m)
        if df is None:
            sec.note(f"{m}: no tables/workspace_{m}.csv in the output folder: no power map.")
            continue
        data[m] = df
    same = _equal_maps(data, "power_A_W_per_N2")
    for m, df in data.items():
        rows += _power_map(doc, sec, out, m, df, data, same)
    if rows:
        sec.add(
            doc.table(
                [
                    ("mechanism", None),
                    ("stage", None),
                    ("mean A", "W/N²"),
                    ("min A", "W/N²"),
                    ("max A", "W/N²"),
                    ("mean_power (summary)", "W/N²"),
                    ("check", None),
                ],
                rows,
                "A over the workspace: column power_A_W_per_N2 of tables/workspace_&lt;mechanism&gt;.csv, "
                "beside summary.json objectives.mean_power.",
            )
        )
    diff = _power_difference(data)
    if diff is not None:
        sec.p(
            html(
                "At the same joint angles (the same tip positions) A of the mechanisms differs by at "
                "most {} (relative, over {} matched points of the initial stage, {}): the source finds "
                "that power dissipation does not discriminate between the drives ([thesis], docs/source.md §3).",
                fmt(diff[0]),
                diff[1],
                ", ".join(data),
            )
        )


def _power_map(
    doc: Doc, sec: Section, out: OutputFolder, m: str, df: pd.DataFrame, data: Mapping, same: Any
) -> list[tuple]:
    """One mechanism's rows of the power table, and its map (only the first when every
    mechanism's maps are equal, :func:`_equal_maps`)."""
    rows = []
    entry = out.summary["mechanisms"][m]
    panels = []
    for stage in _stages(df):
        d = df[df["stage"] == stage]
        a = d["power_A_W_per_N2"]
        panels.append((f"{m}, {_stage_label(entry, stage)}: mean {fmt(float(a.mean()))} W/N²", d))
        rec = _objective(entry, stage, "mean_power")
        rows.append(
            (
                m,
                stage,
                float(a.mean()),
                float(a.min()),
                float(a.max()),
                rec,
                _agree_cell(_agrees(rec, float(a.mean()))),
            )
        )
    if same is not None and m != next(iter(data)):
        return rows
    if same is not None:
        a = df[df["stage"] == _stages(df)[0]]["power_A_W_per_N2"]
        panels = [(f"every mechanism and stage: mean {fmt(float(a.mean()))} W/N²", panels[0][1])]
    fig = F.workspace_map_figure(panels, "power_A_W_per_N2", "A [W/N²]", cmap="cividis")
    one = (
        html(
            " The maps of every mechanism and stage ({}) are this one: at the same joint "
            "angles they differ by at most {} (relative, over {} points), so one map is shown.",
            ", ".join(f"{k} {s}" for k, s in same[2]),
            fmt(same[0]),
            same[1],
        )
        if same is not None
        else ""
    )
    sec.add(
        doc.figure(
            fig,
            html(
                "Mean power ratio A of {m} over θ2 × θ3. From tables/workspace_{m}.csv, column "
                "power_A_W_per_N2, [thesis] (2.3.3); its workspace mean is summary.json "
                "mechanisms.{m}.objectives.mean_power = {v} W/N².{one}",
                m=m,
                v=fmt(_objective(entry, "optimised", "mean_power")),
                one=one,
            ),
            alt=f"power map of {m}",
        )
    )
    return rows


#: Maps that differ by no more than this (relative to the largest value) are one map.
MAP_TOLERANCE = 1e-6


def _equal_maps(
    data: Mapping[str, pd.DataFrame], column: str
) -> tuple[float, int, list[tuple[str, str]]] | None:
    """``(largest relative difference, points, [(mechanism, stage), ...])`` when the maps of
    ``column`` of every mechanism and stage agree point by point (same joint angles) within
    :data:`MAP_TOLERANCE`; None when they differ, do not share their points, or there is only
    one map."""
    keys = ["theta1_rad", "theta2_rad", "theta3_dh_rad"]
    frames, names = [], []
    for m, df in data.items():
        for stage in _stages(df):
            d = df[df["stage"] == stage][[*keys, column]].copy()
            d[keys] = d[keys].round(9)
            if d.duplicated(keys).any():
                return None
            frames.append(d.set_index(keys)[column].rename(f"{m}/{stage}"))
            names.append((m, stage))
    if len(frames) < 2:
        return None
    j = pd.concat(frames, axis=1, join="outer")
    if j.isna().to_numpy().any() or j.empty:
        return None
    v = j.to_numpy()
    scale = float(np.abs(v).max()) or 1.0
    diff = float((v.max(axis=1) - v.min(axis=1)).max()) / scale
    return (diff, len(j), names) if diff <= MAP_TOLERANCE else None


def _power_difference(data: Mapping[str, pd.DataFrame]) -> tuple[float, int] | None:
    keys = ["theta1_rad", "theta2_rad", "theta3_dh_rad"]
    frames = []
    for m, df in data.items():
        d = df[df["stage"] == "initial"][[*keys, "power_A_W_per_N2"]].copy()
        d[keys] = d[keys].round(9)
        frames.append(d.rename(columns={"power_A_W_per_N2": m}).set_index(keys))
    if len(frames) < 2:
        return None
    j = pd.concat(frames, axis=1, join="inner").dropna()
    if j.empty:
        return None
    v = j.to_numpy()
    ref = np.abs(v).max(axis=1)
    return float(((v.max(axis=1) - v.min(axis=1)) / np.where(ref > 0, ref, 1.0)).max()), len(j)


# --- 6 -------------------------------------------------------------------------------------


def pareto_section(doc: Doc, out: OutputFolder) -> None:
    sec = doc.section("pareto", "Pareto fronts")
    fronts = out.summary.get("pareto") or []
    if not fronts:
        sec.note("The study computed no Pareto fronts (summary.json pareto is empty).")
        return
    for p in fronts:
        m, x, y = str(p["mechanism"]), str(p["x"]), str(p["y"])
        if p.get("table") is None:  # the runner could not compute it: say why
            sec.h3(f"{m}: {y} against {x}")
            sec.note(f"Not computed: {p.get('error') or 'no points'}.")
            continue
        table = str(p["table"])
        df = out.table(table, (x, y))
        xi, yi = out.metadata.objective(x), out.metadata.objective(y)
        entry = out.summary["mechanisms"].get(m) or {}
        cx, cy = (entry.get("objectives") or {}).get(x), (entry.get("objectives") or {}).get(y)
        chosen = (float(cx), float(cy)) if cx is not None and cy is not None else None
        sec.h3(f"{m}: {_sensed(y, yi.sense)} against {_sensed(x, xi.sense)}")
        fig = F.pareto_figure(
            df,
            x,
            y,
            xlabel=f"{x} [{xi.unit}]{_better(xi.sense)}",
            ylabel=f"{y} [{yi.unit}]{_better(yi.sense)}",
            xfactor=xi.factor,
            yfactor=yi.factor,
            chosen=chosen,
        )
        ok = df["success"].astype(bool) if "success" in df else pd.Series(True, index=df.index)
        single = F.front_is_a_point(df[ok & ~F.dominated(df)], x, y)
        held = p.get("held") or {}
        held_text = (
            html(
                " Along the front the other objectives are held at the chosen design's values "
                "({}; summary.json pareto[].held), so the chosen design lies on its front.",
                "; ".join(f"{k} = {fmt(_held_value(out, k, v))}" for k, v in held.items()),
            )
            if held
            else ""
        )
        point_text = (
            html(
                " The front is one point: at the held values there is no trade-off between {} "
                "and {}.",
                x,
                y,
            )
            if single
            else ""
        )
        sec.add(
            doc.figure(
                fig,
                html(
                    "Pareto front of {m}: {y} ({yl}, {ys}) against {x} ({xl}, {xs}). Points from "
                    "tables/{t} (summary.json pareto; senses from summary.json metadata); the star "
                    "is the design of summary.json mechanisms.{m}.objectives.{held}{point}",
                    m=m,
                    x=x,
                    y=y,
                    xl=xi.label,
                    yl=yi.label,
                    xs=_SENSE_WORDS.get(xi.sense or "", "sense not recorded"),
                    ys=_SENSE_WORDS.get(yi.sense or "", "sense not recorded"),
                    t=table,
                    held=held_text,
                    point=point_text,
                ),
                alt=f"Pareto front of {m}",
            )
        )
        _pareto_table(doc, sec, df, x, y, table, out.metadata)


_SENSE_WORDS = {"min": "lower is better", "max": "higher is better"}


def _sensed(name: str, sense: str | None) -> str:
    """``max isotropy_min`` / ``min mean_power``: the objective with its recorded sense."""
    return f"{sense} {name}" if sense in ("min", "max") else name


def _better(sense: str | None) -> str:
    return {"min": " (lower is better)", "max": " (higher is better)"}.get(sense or "", "")


def _held_value(out: OutputFolder, name: str, v: Any) -> Any:
    info = out.metadata.objective(name)
    shown = _scaled(v, info.factor)
    return f"{fmt(shown)} {info.unit}" if info.unit not in ("–", "SI") else shown


_FLAGS = ("status", "success", "non_dominated", "dominated")


_POINTS_PER_TABLE = 6


def _pareto_table(
    doc: Doc, sec: Any, df: pd.DataFrame, x: str, y: str, table: str, meta: Metadata
) -> None:
    """The points of a front: the parameters that vary along it, x, y, epsilon, status.

    Wide fronts (many varying parameters) are transposed: one column per point.
    """
    eps_cols = [c for c in df.columns if c == "epsilon" or str(c).startswith("epsilon_")]
    skip = {x, y, *eps_cols, *_FLAGS, "reason", *meta.objective_names}
    varying = [
        c
        for c in df.columns
        if c not in skip
        and pd.api.types.is_numeric_dtype(df[c])
        and not pd.api.types.is_bool_dtype(df[c])
        and _varies(df[c])
    ]
    quantities: list[tuple[Any, str, list[Any]]] = []
    for c in varying:
        q = meta.parameter(c)
        quantities.append((ident(c), q.unit, [q.show(v) for v in df[c]]))
    for c in (x, y):
        info = meta.objective(c)
        quantities.append((c, info.unit, [info.factor * float(v) for v in df[c]]))
    for c in eps_cols:
        target = c.removeprefix("epsilon_") if c != "epsilon" else x
        info = meta.objective(target)
        quantities.append((f"ε ({target})", info.unit, [info.factor * float(v) for v in df[c]]))
    for c in _FLAGS:
        if c in df:
            vals = [fmt(bool(v)) if isinstance(v, (bool, np.bool_)) else str(v) for v in df[c]]
            quantities.append((c.replace("_", "-"), "", vals))
    constant = [c for c in df.columns if c not in skip and c not in varying]
    note = html(
        "Points of the front{}. From tables/{}; parameters in mm / kg; parameters constant along "
        "the front (to the four figures shown: {}) and the other objectives are omitted.",
        "" if "non_dominated" not in df and "dominated" not in df else ", with their dominance",
        table,
        Markup(", ").join(ident(str(c)) for c in constant) or "none",
    )
    if len(quantities) + 0 <= 9:
        cols = [(name, unit or None) for name, unit, _ in quantities]
        rows = [[vals[i] for _, _, vals in quantities] for i in range(len(df))]
        sec.add(doc.table(cols, rows, note))
    else:
        # transposed, at most _POINTS_PER_TABLE points per table so it fits the page width
        n = len(df)
        for start in range(0, n, _POINTS_PER_TABLE):
            stop = min(start + _POINTS_PER_TABLE, n)
            cols = [("quantity", None), ("unit", None)] + [
                (str(i + 1), "per row") for i in range(start, stop)
            ]
            rows = [[name, unit or "", *vals[start:stop]] for name, unit, vals in quantities]
            part = (
                note
                if n <= _POINTS_PER_TABLE
                else html("{} Points {} to {} of {}.", note, start + 1, stop, n)
            )
            sec.add(doc.table(cols, rows, part))


def _varies(col: pd.Series) -> bool:
    """Whether a column's values differ as the report prints them (:func:`fmt`, four
    significant figures), not only by the solver's rounding."""
    return len({fmt(float(v)) for v in col.dropna()}) > 1


# --- 7 -------------------------------------------------------------------------------------


def design_section(doc: Doc, out: OutputFolder) -> None:
    sec = doc.section("design", "The chosen design")
    m = out.summary.get("selected")
    if m is None:
        sec.note("No mechanism was selected (summary.json selected is null): no drawing.")
        return
    name = f"design_{m}.csv"
    if not out.has_table(name):
        sec.note(f"No tables/{name} in the output folder: no drawing of {m}.")
        return
    df = out.table(name, DESIGN_COLUMNS)
    fig = F.design_figure(df, f"{m} at its reference configuration")
    sec.add(
        doc.figure(
            fig,
            html(
                "The chosen design ({m}) drawn to scale (equal axes) in the arm plane; lengths pivot to "
                "pivot; open circles mark centres of mass. Segments, masses and centres of mass from "
                "tables/{t} (columns x0_m .. y1_m, mass_kg and the centre of mass).",
                m=m,
                t=name,
            ),
            alt=f"drawing of {m}",
        )
    )
    rows = []
    com = F.design_com_mm(df)
    for i, r in enumerate(df.itertuples(index=False)):
        a = convert(np.array([r.x0_m, r.y0_m]), "m", "mm")
        b = convert(np.array([r.x1_m, r.y1_m]), "m", "mm")
        length = float(np.linalg.norm(b - a))
        along = None
        if length > 0 and np.isfinite(com[i]).all():
            along = float((com[i] - a) @ (b - a) / length)
        rows.append(
            (F.link_label(r), str(r.moves_with), length, getattr(r, "mass_kg", None), along)
        )
    sec.add(
        doc.table(
            [
                ("link", None),
                ("moves with", None),
                ("length", "mm"),
                ("mass", "kg"),
                ("centre of mass along it from (x0, y0)", "mm"),
            ],
            rows,
            html("Links of the chosen design. From tables/{} (lengths from the end points).", name),
            compact=True,
        )
    )
