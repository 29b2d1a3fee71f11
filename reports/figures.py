"""Matplotlib figures of the report (Agg canvases, no pyplot state), embedded as PNG data URIs.

Every function takes plain data (DataFrames already read from the output folder, in SI)
and returns a :class:`matplotlib.figure.Figure` on its own Agg canvas; axes carry their
units (mm, deg, rpm as the labels say). :func:`to_data_uri` renders a figure.
The report's look is :func:`style`, a context manager around figure creation and
rendering: importing this module changes no global Matplotlib state (backend, rcParams).
"""

from __future__ import annotations

import base64
import contextlib
import io
import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import matplotlib
import matplotlib.colors
import matplotlib.lines
import matplotlib.ticker
import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import EllipseCollection
from matplotlib.figure import Figure

from hsarm_core.measures import inertia_ellipsoid

from .units import convert

__all__ = [
    "Limit",
    "accuracy_figure",
    "design_figure",
    "ellipse_figure",
    "envelope_figure",
    "error_figure",
    "pareto_figure",
    "png_data_uri",
    "png_size",
    "style",
    "to_data_uri",
    "to_png",
    "trajectories_figure",
    "trajectory_figure",
    "workspace_map_figure",
]

DPI = 130
WIDTH_IN = 6.6  # text width of A4 with the report's margins
STAGE_ORDER = ("initial", "optimised")
MOVES_COLOURS = {"theta2": "#1f77b4", "theta3": "#d62728"}
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2")
#: Colours of measured or simulated points drawn over limit lines (red, orange, green):
#: none of them is a limit's colour.
DATA_COLOURS = ("#1f77b4", "#9467bd", "#17becf", "#8c564b", "#e377c2", "#7f7f7f")


def _mm(x: Any) -> Any:
    """Metres (as recorded) in millimetres (as plotted)."""
    return convert(x, "m", "mm")


def _deg(x: Any) -> Any:
    """Radians (as recorded) in degrees (as plotted)."""
    return convert(x, "rad", "deg")


_RC = {
    "font.family": "DejaVu Sans",
    "font.size": 7.5,
    "axes.titlesize": 8,
    "axes.labelsize": 7.5,
    "legend.fontsize": 6.5,
    "xtick.labelsize": 6.5,
    "ytick.labelsize": 6.5,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "savefig.dpi": DPI,
}


def _figure(height_in: float, width_in: float = WIDTH_IN, *, constrained: bool = True) -> Figure:
    """A new figure; ``constrained=False`` for the many-panel grids, laid out by hand
    (constrained layout costs a tenth of a second per panel there)."""
    fig = Figure(figsize=(width_in, height_in), layout="constrained" if constrained else None)
    FigureCanvasAgg(fig)
    return fig


@contextlib.contextmanager
def style() -> Iterator[None]:
    """The report's Matplotlib settings (fonts, sizes, grid), for figures made inside."""
    with matplotlib.rc_context(_RC):
        yield


def _panel_width(n: int) -> float:
    """Figure width for ``n`` side-by-side panels: half the text width per panel, at most all."""
    return min(WIDTH_IN, 0.2 * WIDTH_IN + 0.4 * WIDTH_IN * n)


def _row_of_panels(
    fig: Figure,
    n: int,
    *,
    colorbars: int,
    left: float = 0.52,
    right: float = 0.1,
    bottom: float = 0.4,
    top: float = 0.24,
    gap: float = 0.6,
    cb_width: float = 0.1,
    cb_pad: float = 0.07,
    cb_labels: float = 0.62,
) -> tuple[list[Any], list[Any]]:
    """``n`` axes side by side with fixed margins [in] (no layout engine: it costs a tenth of a
    second per panel); ``colorbars`` = ``n`` gives each panel a colour bar at its right, 1 one
    shared bar at the far right, 0 none. Returns ``(axes, colour-bar axes)``."""
    w, h = fig.get_size_inches()
    per_cb = cb_pad + cb_width + cb_labels
    cb_total = per_cb * (n if colorbars == n and n > 1 else colorbars)
    ax_w = (w - left - right - (n - 1) * gap - cb_total) / n
    ax_h = h - bottom - top
    axes, caxes = [], []
    x = left
    for i in range(n):
        axes.append(fig.add_axes((x / w, bottom / h, ax_w / w, ax_h / h)))
        x += ax_w
        if colorbars == n or (colorbars == 1 and i == n - 1):
            caxes.append(fig.add_axes(((x + cb_pad) / w, bottom / h, cb_width / w, ax_h / h)))
            x += per_cb
        x += gap
    return axes, caxes


def png_size(fig: Figure, dpi: int = DPI) -> tuple[int, int]:
    """``(width, height)`` [px] of the PNG :func:`to_png` makes of ``fig`` (Agg's canvas:
    the figure's size at ``dpi``, truncated as Agg does), known before it is drawn; sets
    the figure's dpi."""
    fig.set_dpi(dpi)
    w, h = fig.bbox.size
    return int(w), int(h)


def to_png(fig: Figure, dpi: int = DPI) -> bytes:
    """PNG of ``fig``, of :func:`png_size` pixels.

    The figure is left as it is (``fig.clear()`` would cost a third as much as the drawing:
    it rebuilds every axis' ticks); drop the reference to free it. The PNG is RGB,
    without the alpha channel Matplotlib writes (the page is white): the PDF embeds it as
    one image, with no soft mask to split off and compress, and it is compressed lightly
    (zlib level 1), since WeasyPrint compresses it again for the PDF.
    """
    from PIL import Image

    fig.set_dpi(dpi)
    fig.set_facecolor("white")
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    rgb = Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3])
    buf = io.BytesIO()
    rgb.save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


def png_data_uri(png: bytes) -> str:
    """``data:image/png;base64,...`` of PNG bytes."""
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def to_data_uri(fig: Figure, dpi: int = DPI) -> str:
    """PNG of ``fig`` (:func:`to_png`) as a ``data:image/png;base64,...`` URI."""
    return png_data_uri(to_png(fig, dpi))


# --- workspace maps -------------------------------------------------------------------------


def _edges(v: np.ndarray) -> np.ndarray:
    """Cell edges around sorted centres ``v`` (at least two)."""
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def regular_grid(df: pd.DataFrame, column: str) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """``(theta2, theta3, values)`` when the rows fill a theta2 x theta3 grid [rad].

    Several theta1 values collapse to their maximum (the worst case over the base angle).
    None when the sample is not a full grid of at least 2 x 2.
    """
    t2 = np.unique(df["theta2_rad"].to_numpy())
    t3 = np.unique(df["theta3_dh_rad"].to_numpy())
    if t2.size < 2 or t3.size < 2:
        return None
    piv = df.pivot_table(index="theta2_rad", columns="theta3_dh_rad", values=column, aggfunc="max")
    if piv.shape != (t2.size, t3.size) or piv.isna().to_numpy().any():
        return None
    return piv.index.to_numpy(), piv.columns.to_numpy(), piv.to_numpy()


def workspace_map_figure(
    panels: Sequence[tuple[str, pd.DataFrame]],
    column: str,
    label: str,
    *,
    factor: float = 1.0,
    cmap: str = "viridis",
) -> Figure:
    """One heat map per panel of ``column`` over theta2 x theta3 (DH), else over (r, z).

    Each panel has its own colour bar (labelled ``label``) so a nearly decoupled design's
    small values remain readable next to the initial design's.
    """
    n = max(1, len(panels))
    fig = _figure(2.5, _panel_width(n), constrained=False)
    axes, caxes = _row_of_panels(fig, n, colorbars=n)
    for ax, cax, (title, df) in zip(axes, caxes, panels, strict=False):
        grid = regular_grid(df, column)
        if grid is not None:
            t2, t3, vals = grid
            m = ax.pcolormesh(
                _edges(_deg(t3)), _edges(_deg(t2)), vals * factor, cmap=cmap, shading="flat"
            )
            ax.set_xlabel("θ3 (DH, relative) [deg]")
            ax.set_ylabel("θ2 [deg]")
            ax.grid(False)
        else:
            m = ax.scatter(
                _mm(df["tip_r_m"]), _mm(df["tip_z_m"]), c=df[column] * factor, cmap=cmap, s=14
            )
            ax.set_xlabel("tip r [mm]")
            ax.set_ylabel("tip z [mm]")
            ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(title)
        _colorbar(fig, m, cax, label)
    return fig


def _colorbar(fig: Figure, mappable: Any, cax: Any, label: str) -> None:
    """A colour bar whose power of ten, if any, is written in its label (``[×1e-11]``), not
    as offset text above the bar, where it runs into the panel's title."""
    lo, hi = mappable.get_clim()
    big = max(abs(lo), abs(hi))
    exp = math.floor(math.log10(big)) if big > 0 and math.isfinite(big) else 0
    if abs(exp) >= 3:
        mappable.set_norm(matplotlib.colors.Normalize(lo / 10.0**exp, hi / 10.0**exp))
        mappable.set_array(np.asarray(mappable.get_array()) / 10.0**exp)
        head, sep, unit = label.rpartition(" [")
        unit = unit.rstrip("]") if sep else ""
        power = f"×1e{exp}" if unit in ("", "–", "-") else f"×1e{exp} {unit}"
        label = f"{head} [{power}]" if sep else f"{label} [{power}]"
    cb = fig.colorbar(mappable, cax=cax, label=label)
    cb.ax.yaxis.get_offset_text().set_visible(False)
    cb.locator = matplotlib.ticker.MaxNLocator(5)
    cb.update_ticks()


# --- inertia ellipses -----------------------------------------------------------------------


def _plane_rows(df: pd.DataFrame) -> pd.DataFrame:
    """The rows at one base angle theta1 (the one nearest zero): one arm plane."""
    t1 = df["theta1_rad"].to_numpy()
    pick = t1[np.argmin(np.abs(t1))]
    return df[np.isclose(t1, pick)]


def ellipse_scale(panels: Sequence[pd.DataFrame]) -> tuple[float, float]:
    """``(mm per unit semi-axis, largest semi-axis)``: one factor for all panels.

    The largest semi-axis over every panel becomes 0.45 times the median distance between
    neighbouring points, so ellipses do not overlap and sizes compare across panels.
    """
    big, spacing = 0.0, []
    for df in panels:
        d = _plane_rows(df)
        C = _c_matrices(d)
        big = max(big, float(inertia_ellipsoid(C).semi_axes[:, 0].max()))
        p = _mm(np.column_stack([d["tip_r_m"], d["tip_z_m"]]))
        if len(p) > 1:
            dist = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=-1)
            np.fill_diagonal(dist, np.inf)
            spacing.append(float(np.median(dist.min(axis=1))))
    sp = float(np.median(spacing)) if spacing else 50.0
    return (0.45 * sp / big if big > 0 else 1.0), big


def _c_matrices(df: pd.DataFrame) -> np.ndarray:
    C = np.empty((len(df), 2, 2))
    C[:, 0, 0] = df["C11_kg"]
    C[:, 0, 1] = C[:, 1, 0] = df["C12_kg"]
    C[:, 1, 1] = df["C22_kg"]
    return C


def ellipse_figure(panels: Sequence[tuple[str, pd.DataFrame]], scale: float) -> Figure:
    """Cartesian inertia ellipses ``x^T C x = 1`` ([thesis] (2.4.3)) at each tip position.

    ``scale`` [mm per unit semi-axis] is common to all panels (:func:`ellipse_scale`);
    colour is the isotropy (minor / major axis).
    """
    n = max(1, len(panels))
    fig = _figure(3.0, _panel_width(n), constrained=False)
    axes, caxes = _row_of_panels(fig, n, colorbars=1)
    coll = None
    for ax, (title, df) in zip(axes, panels, strict=False):
        d = _plane_rows(df)
        ell = inertia_ellipsoid(_c_matrices(d))
        major = ell.axes[:, :, 0]
        ang = _deg(np.arctan2(major[:, 1], major[:, 0]))
        xy = _mm(np.column_stack([d["tip_r_m"], d["tip_z_m"]]))
        coll = EllipseCollection(
            2 * scale * ell.semi_axes[:, 0],
            2 * scale * ell.semi_axes[:, -1],
            ang,
            units="xy",
            offsets=xy,
            offset_transform=ax.transData,
            cmap="plasma",
            edgecolors="black",
            linewidths=0.3,
        )
        coll.set_array(ell.isotropy)
        coll.set_clim(0.0, 1.0)
        ax.add_collection(coll)
        ax.plot(xy[:, 0], xy[:, 1], ".", color="black", ms=1.2)
        ax.plot([0], [0], marker="^", color="black", ms=5)
        # each ellipse's own half-extent along x and y, so that none is cut by the frame
        a, b = scale * ell.semi_axes[:, 0], scale * ell.semi_axes[:, -1]
        phi = np.radians(ang)
        hx = np.hypot(a * np.cos(phi), b * np.sin(phi))
        hy = np.hypot(a * np.sin(phi), b * np.cos(phi))
        margin = 0.04 * float(np.ptp(xy[:, 0]) + np.ptp(xy[:, 1])) / 2
        x0, x1 = min((xy[:, 0] - hx).min(), 0.0), (xy[:, 0] + hx).max()
        y0, y1 = min((xy[:, 1] - hy).min(), 0.0), max((xy[:, 1] + hy).max(), 0.0)
        ax.set_xlim(x0 - margin, x1 + margin)
        ax.set_ylim(y0 - margin, y1 + margin)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("tip r [mm]")
        ax.set_ylabel("tip z [mm]")
        ax.set_title(title)
    if coll is not None:
        _colorbar(fig, coll, caxes[0], "isotropy (minor/major) [–]")
    return fig


# --- Pareto fronts --------------------------------------------------------------------------


def dominated(df: pd.DataFrame) -> pd.Series:
    """The ``dominated`` column, or the negation of ``non_dominated``; else all False."""
    if "dominated" in df:
        return df["dominated"].astype(bool)
    if "non_dominated" in df:
        return ~df["non_dominated"].astype(bool)
    return pd.Series(False, index=df.index)


def pareto_figure(
    df: pd.DataFrame,
    x: str,
    y: str,
    *,
    xlabel: str,
    ylabel: str,
    xfactor: float = 1.0,
    yfactor: float = 1.0,
    chosen: tuple[float, float] | None = None,
) -> Figure:
    """Points of a front: non-dominated (line), dominated (grey), failed (crosses)."""
    fig = _figure(2.8, 4.6)
    ax = fig.subplots()
    ok = df["success"].astype(bool) if "success" in df else pd.Series(True, index=df.index)
    dom = dominated(df)
    front = df[ok & ~dom].sort_values(x)
    single = front_is_a_point(front, x, y)
    ax.plot(
        front[x] * xfactor,
        front[y] * yfactor,
        "o" if single else "o-",
        color=PALETTE[0],
        ms=6 if single else 4,
        label="front (one point)" if single else "front",
    )
    if (ok & dom).any():
        d = df[ok & dom]
        ax.plot(d[x] * xfactor, d[y] * yfactor, "o", color="0.6", ms=3.5, label="dominated")
    if (~ok).any():
        d = df[~ok]
        ax.plot(d[x] * xfactor, d[y] * yfactor, "x", color=PALETTE[3], ms=5, label="failed")
    if chosen is not None:
        ax.plot(
            chosen[0] * xfactor,
            chosen[1] * yfactor,
            "*",
            color=PALETTE[1],
            ms=10,
            label="chosen design",
        )
    if single:  # a point: axes of ±5 % around it, not a zoom into rounding noise
        for col, f, set_lim in ((x, xfactor, ax.set_xlim), (y, yfactor, ax.set_ylim)):
            c = float(front[col].iloc[0]) * f
            half = 0.05 * abs(c) or 1.0
            set_lim(c - half, c + half)
        ax.ticklabel_format(useOffset=False)
    for col, set_scale in ((y, ax.set_yscale), (x, ax.set_xscale)):
        v = df.loc[ok, col]
        if not single and len(v) and (v > 0).all() and v.max() / v.min() > 50:
            set_scale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend()
    return fig


def front_is_a_point(front: pd.DataFrame, x: str, y: str, rtol: float = 1e-6) -> bool:
    """Whether the non-dominated points of a front are one point (within ``rtol``): no
    trade-off between ``x`` and ``y`` at the values held."""
    if len(front) <= 1:
        return True
    for c in (x, y):
        v = front[c].to_numpy(dtype=float)
        if np.ptp(v) > rtol * max(float(np.abs(v).max()), 1e-300):
            return False
    return True


# --- the design drawing ---------------------------------------------------------------------


def link_label(row: Any) -> str:
    """``"4 coupler"`` from a design-table row (link id and, if there is one, its role)."""
    link = str(row.link).replace("_", " ")
    role = str(getattr(row, "role", "") or "").replace("_", " ")
    if role and role != "nan" and role not in link:
        return f"{link} {role}"
    return link


def design_com_mm(df: pd.DataFrame) -> np.ndarray:
    """Centres of mass of the design table's links [mm], shape (n, 2); NaN where unknown.

    From ``com_x_m``, ``com_y_m`` (positions) or ``com_m`` (distance along the segment from
    ``(x0, y0)``), whichever the table has.
    """
    out = np.full((len(df), 2), np.nan)
    if {"com_x_m", "com_y_m"} <= set(df.columns):
        out[:, 0] = _mm(df["com_x_m"].to_numpy(dtype=float))
        out[:, 1] = _mm(df["com_y_m"].to_numpy(dtype=float))
    elif "com_m" in df.columns:
        a = df[["x0_m", "y0_m"]].to_numpy(dtype=float)
        b = df[["x1_m", "y1_m"]].to_numpy(dtype=float)
        length = np.linalg.norm(b - a, axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            u = (b - a) / length[:, None]
        out = _mm(a + u * df["com_m"].to_numpy(dtype=float)[:, None])
    return out


def _label_spot(
    a: tuple[float, float],
    b: tuple[float, float],
    normal: tuple[float, float],
    markers: np.ndarray,
    ends: np.ndarray,
    placed: Sequence[np.ndarray],
    span: float,
) -> tuple[tuple[float, float], float]:
    """Where along a link (and on which side) its label sits: the candidate point whose
    label centre is farthest from every centre-of-mass marker, pivot and label already
    placed, so that no label hides a marker. Returns ``((x, y) on the link, side ±1)``."""
    off = 0.06 * span  # the label's offset from the link (16 pt) in data units, about
    best, best_d = ((0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])), 1.0), -1.0
    others = [m for m in (markers, ends, np.array(placed).reshape(-1, 2)) if len(m)]
    obstacles = np.concatenate(others) if others else np.zeros((0, 2))
    for t in (0.5, 0.35, 0.65, 0.25, 0.75):
        p = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        for side in (1.0, -1.0):
            c = np.array([p[0] + side * off * normal[0], p[1] + side * off * normal[1]])
            d = float(np.min(np.linalg.norm(obstacles - c, axis=1))) if len(obstacles) else 1e9
            if d > best_d + 0.02 * span:  # prefer the middle unless it is clearly worse
                best, best_d = (p, side), d
    return best


def design_figure(df: pd.DataFrame, title: str) -> Figure:
    """The links at their reference configuration, to scale, labelled with their lengths."""
    fig = _figure(3.6, 5.2)
    ax = fig.subplots()
    x0, y0 = _mm(df["x0_m"].to_numpy()), _mm(df["y0_m"].to_numpy())
    x1, y1 = _mm(df["x1_m"].to_numpy()), _mm(df["y1_m"].to_numpy())
    com = design_com_mm(df)
    ok = np.isfinite(com).all(axis=1)
    ends = np.concatenate([np.column_stack([x0, y0]), np.column_stack([x1, y1])])
    span = float(max(np.ptp(ends[:, 0]), np.ptp(ends[:, 1]), 1.0))
    placed: list[np.ndarray] = []
    for i, row in enumerate(df.itertuples(index=False)):
        colour = MOVES_COLOURS.get(str(row.moves_with), PALETTE[(i + 2) % len(PALETTE)])
        ax.plot(
            [x0[i], x1[i]],
            [y0[i], y1[i]],
            "-",
            color=colour,
            lw=4,
            alpha=0.8,
            solid_capstyle="round",
        )
        length = math.hypot(x1[i] - x0[i], y1[i] - y0[i])
        nx, ny = (-(y1[i] - y0[i]), x1[i] - x0[i]) if length > 0 else (0.0, 1.0)
        nn = math.hypot(nx, ny) or 1.0
        (mx, my), side = _label_spot(
            (x0[i], y0[i]), (x1[i], y1[i]), (nx / nn, ny / nn), com[ok], ends, placed, span
        )
        placed.append(
            np.array([mx + side * 0.06 * span * nx / nn, my + side * 0.06 * span * ny / nn])
        )
        ax.annotate(
            f"{link_label(row)}\n{length:.0f} mm",
            (mx, my),
            xytext=(side * 16 * nx / nn, side * 16 * ny / nn),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=6.5,
            color=colour,
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.85},
            zorder=5,
        )
    ax.plot(com[ok, 0], com[ok, 1], "o", mfc="white", mec="black", ms=5, mew=1.0, zorder=6)
    pts = np.unique(
        np.round(np.concatenate([np.column_stack([x0, y0]), np.column_stack([x1, y1])]), 6), axis=0
    )
    ax.plot(pts[:, 0], pts[:, 1], "o", color="black", ms=3)
    ax.plot([0], [0], marker="^", color="black", ms=8, label="shoulder (base)")
    ax.plot([], [], "-", color=MOVES_COLOURS["theta2"], lw=4, label="moves with θ2")
    ax.plot([], [], "-", color=MOVES_COLOURS["theta3"], lw=4, label="moves with θ3")
    ax.plot([], [], "o", mfc="white", mec="black", label="centre of mass")
    ax.set_aspect("equal", adjustable="datalim")
    ax.margins(0.15)
    ax.set_xlabel("r [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_title(title)
    ax.legend(loc="best")
    return fig


# --- validation -----------------------------------------------------------------------------


def _joint_axes(fig: Figure, n: int, *, legend_rows: int = 0, max_cols: int = 3):
    """A grid of up to ``max_cols`` panels per row with fixed margins (in inches)."""
    cols = min(max_cols, n)
    rows = math.ceil(n / cols)
    w, h = fig.get_size_inches()
    # room for tick labels of up to six characters ("−0.005") and the axis label [in]
    left, right, top, bottom = 0.72, 0.2, 0.22, 0.42 + 0.16 * legend_rows  # [in]
    gap_w, gap_h = 0.78, 0.62  # between panels [in]: tick labels, axis label, title
    ax_w = (w - left - right - (cols - 1) * gap_w) / cols
    ax_h = (h - top - bottom - (rows - 1) * gap_h) / rows
    fig.subplots_adjust(
        left=left / w,
        right=1 - right / w,
        bottom=bottom / h,
        top=1 - top / h,
        wspace=gap_w / ax_w,
        hspace=gap_h / ax_h,
    )
    axes = fig.subplots(rows, cols, squeeze=False).ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    for ax in axes[:n]:  # few ticks: tick labels are most of a panel's cost
        ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
        ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    return axes[:n]


def trajectory_figure(df: pd.DataFrame, joints: Sequence[int]) -> Figure:
    """Desired and simulated joint angles [deg] against time, one panel per joint."""
    n = len(joints)
    fig = _figure(1.35 * math.ceil(n / 3) + 0.35, constrained=False)
    for ax, j in zip(_joint_axes(fig, n), joints, strict=True):
        ax.plot(df["t_s"], _deg(df[f"q{j}_des_rad"]), "-", color="0.5", lw=2.2, label="desired")
        ax.plot(df["t_s"], _deg(df[f"q{j}_rad"]), "-", color=PALETTE[0], lw=0.9, label="simulated")
        ax.set_title(f"joint {j}", pad=2)
        ax.set_xlabel("t [s]", labelpad=1)
        ax.set_ylabel(f"q{j} [deg]")
    fig.axes[0].legend()
    return fig


def _per_move_figure(
    moves: Sequence[tuple[str, pd.DataFrame, Sequence[int]]],
    series: Callable[[pd.DataFrame, int], pd.Series],
    ylabel: str,
    desired: bool,
) -> Figure:
    """One panel per move, one line per joint of ``series(df, j)`` [rad, shown in deg]
    against time; with ``desired`` the commanded angle dashed grey under each."""
    n = max(1, len(moves))
    rows = math.ceil(n / 2)
    fig = _figure(1.75 * rows + 0.5, constrained=False)
    axes = _joint_axes(fig, n, legend_rows=1, max_cols=2)
    for ax, (name, df, joints) in zip(axes, moves, strict=False):
        for k, j in enumerate(joints):
            if desired:
                ax.plot(df["t_s"], _deg(df[f"q{j}_des_rad"]), "--", color="0.45", lw=1.6)
            ax.plot(
                df["t_s"],
                _deg(series(df, j)),
                lw=0.8,
                color=PALETTE[k % len(PALETTE)],
                label=f"joint {j}",
            )
        ax.set_title(f"move {name}", pad=2)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
    handles, labels = axes[0].get_legend_handles_labels()
    if desired:
        handles.append(matplotlib.lines.Line2D([], [], ls="--", color="0.45", lw=1.6))
        labels.append("desired")
    ncols = min(7 if desired else 6, len(labels))
    fig.legend(handles, labels, loc="lower center", ncols=ncols, frameon=False)
    return fig


def trajectories_figure(moves: Sequence[tuple[str, pd.DataFrame, Sequence[int]]]) -> Figure:
    """Desired (dashed, grey) and simulated (solid) joint angles [deg] of every joint against
    time, one panel per move (one figure for all moves: the differences are the next
    figure's tracking errors)."""
    return _per_move_figure(moves, lambda df, j: df[f"q{j}_rad"], "q [deg]", desired=True)


def _error(df: pd.DataFrame, j: int) -> pd.Series:
    return df[f"e{j}_rad"] if f"e{j}_rad" in df else df[f"q{j}_des_rad"] - df[f"q{j}_rad"]


def error_figure(moves: Sequence[tuple[str, pd.DataFrame, Sequence[int]]]) -> Figure:
    """Tracking errors ``q_des - q`` [deg] of every joint against time, one panel per move."""
    return _per_move_figure(moves, _error, "q_des − q [deg]", desired=False)


@dataclass(frozen=True, slots=True)
class Limit:
    """A limit line of an envelope: a torque [N m] (horizontal) or speed [rad/s] (vertical)."""

    label: str
    value: float
    kind: str  # "torque" or "speed"
    style: str = "-"
    colour: str = "#d62728"


def envelope_figure(
    points: Mapping[int, Sequence[tuple[str, np.ndarray, np.ndarray]]],
    limits: Mapping[int, Sequence[Limit]],
    *,
    torque_label: str,
    speed_label: str,
) -> Figure:
    """Torque-speed points of each joint (|speed| [rpm], |torque| [N m]) with limit lines.

    ``points[j]`` is a list of ``(move, speed_rad_s, torque_Nm)``; ``limits[j]`` the
    lines to draw (continuous / peak torque, maximum speeds).
    """
    joints = sorted(points)
    n = max(1, len(joints))
    moves = {m for j in joints for m, _, _ in points[j]}
    lines = {lim.label for j in joints for lim in limits.get(j, ())}
    legend_rows = math.ceil((len(moves) + len(lines)) / 4)
    fig = _figure(1.9 * math.ceil(n / 3) + 0.34 + 0.16 * legend_rows, constrained=False)
    axes = _joint_axes(fig, n, legend_rows=legend_rows)
    for ax, j in zip(axes, joints, strict=False):
        tmax, wmax = 0.0, 0.0
        for k, (move, w, tau) in enumerate(points[j]):
            w_rpm = convert(np.abs(np.asarray(w)), "rad/s", "rpm")
            t_abs = np.abs(np.asarray(tau))
            ax.plot(
                w_rpm,
                t_abs,
                ".",
                ms=1.0,
                color=DATA_COLOURS[k % len(DATA_COLOURS)],
                label=move,
                rasterized=True,
            )
            tmax, wmax = (
                max(tmax, float(t_abs.max(initial=0))),
                max(wmax, float(w_rpm.max(initial=0))),
            )
        for lim in limits.get(j, ()):
            if lim.kind == "torque":
                ax.axhline(lim.value, ls=lim.style, color=lim.colour, lw=1.0, label=lim.label)
                tmax = max(tmax, lim.value)
            else:
                v = convert(lim.value, "rad/s", "rpm")
                ax.axvline(v, ls=lim.style, color=lim.colour, lw=1.0, label=lim.label)
                wmax = max(wmax, v)
        ax.set_xlim(0, 1.08 * wmax if wmax > 0 else 1)
        ax.set_ylim(0, 1.12 * tmax if tmax > 0 else 1)
        ax.set_title(f"joint {j}")
        ax.set_xlabel(speed_label)
        ax.set_ylabel(torque_label)
    if len(axes):
        handles, labels = axes[0].get_legend_handles_labels()
        for h in handles:
            if hasattr(h, "set_markersize") and h.get_linestyle() in ("None", "none", ""):
                h.set_markersize(4)
        fig.legend(handles, labels, loc="lower center", ncols=min(4, len(labels)), frameon=False)
    return fig


def accuracy_figure(rows: Sequence[tuple[str, float | None, float | None, bool]]) -> Figure:
    """Accuracy and repeatability [mm] (log scale), this design highlighted.

    ``rows``: ``(robot, accuracy_mm, repeatability_mm, is_this_design)``.
    """
    fig = _figure(0.22 * len(rows) + 0.75, constrained=False)
    longest = max((len(r[0]) for r in rows), default=10)
    axes, _ = _row_of_panels(
        fig, 2, colorbars=0, left=0.12 + 0.052 * longest, right=0.3, gap=0.3, bottom=0.38, top=0.08
    )
    axes[1].sharey(axes[0])
    axes[1].tick_params(labelleft=False)
    names = [r[0] for r in rows]
    y = np.arange(len(rows))
    for ax, idx, title in ((axes[0], 1, "accuracy [mm]"), (axes[1], 2, "repeatability [mm]")):
        given = [float(r[idx]) for r in rows if r[idx] is not None and r[idx] > 0]
        # bars start at the power of ten below a third of the smallest value (not where the
        # log axis happens to begin) and the axis ends far enough right for the value labels
        lo = 10.0 ** math.floor(math.log10(min(given) / 3.0)) if given else 0.1
        hi = max(given) * 6.0 if given else 1.0
        ax.set_xscale("log")
        ax.set_xlim(lo, hi)
        # decades only: the labelled minor ticks of a short log axis cost more than the bars
        ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, numticks=6))
        ax.xaxis.set_minor_locator(matplotlib.ticker.LogLocator(base=10, subs=(2, 5), numticks=6))
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        for k, r in enumerate(rows):
            v = r[idx]
            if v is None or not (v > 0):
                ax.text(
                    0.02,
                    k,
                    "not given",
                    transform=ax.get_yaxis_transform(),
                    va="center",
                    fontsize=6,
                    color="0.4",
                )
                continue
            ax.barh(k, v - lo, left=lo, color=PALETTE[1] if r[3] else PALETTE[0], height=0.6)
            ax.text(v, k, f" {v:.3g}", va="center", fontsize=6)
        ax.set_xlabel(title)
    axes[0].set_yticks(y, names)
    axes[0].invert_yaxis()  # shared y: once inverts both
    return fig
