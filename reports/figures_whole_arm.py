"""Figures of the whole-arm section: the tip deflection by source, the decoupling front.

Plain data in (DataFrames read from the output folder, SI), a Matplotlib
:class:`~matplotlib.figure.Figure` on its own Agg canvas out, as in :mod:`reports.figures`
(whose look, :func:`reports.figures.style`, the report applies around every section).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .figures import PALETTE, WIDTH_IN, dominated

__all__ = ["decoupling_front_figure", "deflection_breakdown_figure", "source_label"]

_DRIVE_COLOURS = ("#08306b", "#2171b5", "#6baed6", "#9ecae1", "#c6dbef", "#deebf7")
_LINK_COLOURS = {1: "#238b45", 2: "#74c476"}
_PATH_COLOUR = "#fd8d3c"


def _new(height_in: float, width_in: float = WIDTH_IN) -> Figure:
    fig = Figure(figsize=(width_in, height_in), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def source_label(kind: str, actuator: int) -> str:
    """The legend label of one source of ``tables/stiffness_breakdown.csv``."""
    if kind == "drive torsion":
        return f"joint {actuator} drive torsion"
    if kind == "link bending":
        return f"link bending (joint {actuator} load)"
    return f"coupler path(s) (joint {actuator})"


def _colour(kind: str, actuator: int) -> str:
    if kind == "drive torsion":
        return _DRIVE_COLOURS[(actuator - 1) % len(_DRIVE_COLOURS)]
    if kind == "link bending":
        return _LINK_COLOURS.get(actuator - 1, "#005a32")
    return _PATH_COLOUR


def deflection_breakdown_figure(df: pd.DataFrame) -> Figure:
    """Stacked bars, one per mechanism: each source's part of the tip deflection [mm].

    ``df`` is ``tables/stiffness_breakdown.csv``; a source's bar length is its
    ``along_total_mm`` (its projection on the total deflection's direction), so the
    parts of a bar add up to the total (the black tick); a part against the total is
    drawn to the left of zero.
    """
    mechs = list(dict.fromkeys(df["mechanism"]))
    fig = _new(1.4 + 0.42 * len(mechs))
    ax = fig.subplots()
    seen: set[str] = set()
    for i, m in enumerate(mechs):
        rows = df[(df["mechanism"] == m) & (df["kind"] != "total")]
        pos = neg = 0.0
        for r in rows.itertuples():
            v = float(r.along_total_mm)
            if abs(v) < 1e-9:
                continue
            label = source_label(str(r.kind), int(r.actuator))
            left = pos if v > 0 else neg + v
            ax.barh(i, abs(v), left=left, height=0.6, color=_colour(str(r.kind), int(r.actuator)),
                    edgecolor="white", linewidth=0.5,
                    label=None if label in seen else label)  # fmt: skip
            seen.add(label)
            if v > 0:
                pos += v
            else:
                neg += v
        total = df[(df["mechanism"] == m) & (df["kind"] == "total")]["magnitude_mm"]
        if len(total):
            ax.plot([float(total.iloc[0])] * 2, [i - 0.38, i + 0.38], color="black", lw=1.2)
    ax.set_yticks(range(len(mechs)), [m.replace("_", " ") for m in mechs])
    ax.invert_yaxis()
    ax.set_xlabel("part of the static tip deflection [mm] (the tick: the total)")
    fig.legend(loc="outside lower center", ncols=3)
    return fig


def decoupling_front_figure(
    front: pd.DataFrame,
    x: str,
    y: str,
    references: Mapping[str, Mapping[str, float]],
    labels: Mapping[str, str],
    *,
    xlabel: str,
    ylabel: str,
) -> Figure:
    """The front (successful, non-dominated points, a line) with the reference designs."""
    fig = _new(3.0, 4.6)
    ax = fig.subplots()
    ok = front["success"].astype(bool) if "success" in front else np.ones(len(front), bool)
    pts = front[ok & ~dominated(front)].sort_values(x)
    ax.plot(pts[x], pts[y], "o-", color=PALETTE[0], ms=4, label="front")
    markers = {"whole_arm": ("*", PALETTE[1], 11), "source": ("s", PALETTE[3], 6),
               "none": ("^", PALETTE[2], 6)}  # fmt: skip
    for key, ref in references.items():
        if x in ref and y in ref:
            mk, col, ms = markers.get(key, ("D", PALETTE[4], 5))
            ax.plot(ref[x], ref[y], mk, color=col, ms=ms, label=labels.get(key, key),
                    linestyle="none")  # fmt: skip
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend()
    return fig
