"""The designed arm in 3-D: its bodies at the reference and the worst-decoupling pose.

Reads ``tables/arm_geometry.json`` (docs/output.md; written by the run from the exported
arm: hsarm_core.geometry) and nothing else. The PDF and the HTML both get a rendered
figure (Matplotlib 3-D, equal axes) and a table of the bodies; the HTML also gets a view
the reader can turn (``static/arm_view.js``, a canvas projection of the same bodies, drawn
with depth sorting), inline with its data, shown only when JavaScript runs: without it the
figure stands alone, and the PDF copy leaves the view out (``reports.build.print_html``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from markupsafe import Markup
from matplotlib.figure import Figure

from .data import OutputFolder, ReportInputError
from .doc import Doc, html

__all__ = ["ARM_GEOMETRY", "arm_view_figure", "arm_view_section", "load_arm_geometry"]

ARM_GEOMETRY = "arm_geometry.json"
_JS = Path(__file__).parent / "static" / "arm_view.js"

#: Face colours by what a body is (RGB 0-1): tubes, mounted parts, counterweights, lumped.
COLOURS = {
    "tube": (0.62, 0.68, 0.76),
    "part": (0.86, 0.47, 0.20),
    "counterweight": (0.30, 0.30, 0.34),
    "bar": (0.12, 0.47, 0.71),
    "point": (0.55, 0.55, 0.60),
}


def load_arm_geometry(out: OutputFolder) -> dict[str, Any] | None:
    """``tables/arm_geometry.json`` checked for what the section reads (None when absent)."""
    p = out.table_path(ARM_GEOMETRY)
    if not p.is_file():
        return None
    try:
        g = json.loads(p.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ReportInputError(f"tables/{ARM_GEOMETRY}: not readable JSON ({exc})") from None
    if not isinstance(g, Mapping):
        raise ReportInputError(f"tables/{ARM_GEOMETRY}: expected a JSON object")
    for key in ("poses", "bodies", "skeleton", "tool"):
        if key not in g:
            raise ReportInputError(f"tables/{ARM_GEOMETRY}: missing key {key!r}")
    names = [p.get("name") for p in g["poses"] if isinstance(p, Mapping)]
    for b in g["bodies"]:
        for key in ("name", "kind", "dimensions", "mass_kg", "placement"):
            if key not in b:
                raise ReportInputError(f"tables/{ARM_GEOMETRY}: bodies[]: missing key {key!r}")
        missing = [n for n in names if n not in b["placement"]]
        if missing:
            raise ReportInputError(
                f"tables/{ARM_GEOMETRY}: body {b['name']!r} has no placement at pose {missing[0]!r}"
            )
    return dict(g)


def colour_of(body: Mapping[str, Any]) -> tuple[float, float, float]:
    """The drawing colour of a body (see :data:`COLOURS`)."""
    kind = body["kind"]
    if body.get("role") == "counterweight":
        return COLOURS["counterweight"]
    if kind.endswith("_tube"):
        return COLOURS["tube"]
    if kind in ("bar", "point"):
        return COLOURS[kind]
    return COLOURS["part"]


# --- the solids as faces (world coordinates) ---------------------------------------------


def _cylinder_faces(c: np.ndarray, R: np.ndarray, r: float, L: float, n: int = 14) -> list:
    """Side quads and two end caps of a cylinder along R's z (R rows: the solid's axes)."""
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    ring = np.outer(np.cos(t), R[0]) * r + np.outer(np.sin(t), R[1]) * r
    lo, hi = c - 0.5 * L * R[2] + ring, c + 0.5 * L * R[2] + ring
    faces = [[lo[i], lo[(i + 1) % n], hi[(i + 1) % n], hi[i]] for i in range(n)]
    return [*faces, list(lo), list(hi[::-1])]


def _bore_faces(c: np.ndarray, R: np.ndarray, ri: float, L: float, n: int = 14) -> list:
    """A tube's bore as a disc a hair outside each end cap (drawn darker)."""
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    ring = np.outer(np.cos(t), R[0]) * ri + np.outer(np.sin(t), R[1]) * ri
    return [list(c + s * (0.5 * L + 1e-4) * R[2] + ring) for s in (-1.0, 1.0)]


def _box_faces(c: np.ndarray, R: np.ndarray, size: Sequence[float]) -> list:
    h = [0.5 * s * R[k] for k, s in enumerate(size)]
    corners = {
        (i, j, k): c + i * h[0] + j * h[1] + k * h[2]
        for i in (-1, 1)
        for j in (-1, 1)
        for k in (-1, 1)
    }
    faces = []
    for axis in range(3):
        for s in (-1, 1):
            quad = []
            for a, b in ((-1, -1), (-1, 1), (1, 1), (1, -1)):
                key = [0, 0, 0]
                key[axis], key[(axis + 1) % 3], key[(axis + 2) % 3] = s, a, b
                quad.append(corners[tuple(key)])
            faces.append(quad)
    return faces


def body_faces(body: Mapping[str, Any], pose: str) -> list:
    """The faces of a body's solid at a pose (tubes and cylinders, boxes); bars and points
    are drawn as lines and markers instead (empty list)."""
    pl = body["placement"][pose]
    c, R = np.asarray(pl["origin"], float), np.asarray(pl["axes"], float)
    d = body["dimensions"]
    kind = body["kind"]
    if kind == "round_tube":
        return _cylinder_faces(c, R, 0.5 * d["outer_diameter_m"], d["length_m"])
    if kind == "round_tube_bore":
        return _bore_faces(c, R, 0.5 * d["outer_diameter_m"] - d["wall_m"], d["length_m"])
    if kind == "cylinder":
        return _cylinder_faces(c, R, 0.5 * d["diameter_m"], d["length_m"])
    if kind == "rectangular_tube":
        return _box_faces(c, R, (d["width_m"], d["height_m"], d["length_m"]))
    return []


def _shade(faces: list, rgb: tuple[float, float, float]) -> list:
    light = np.array([0.4, -0.5, 0.77])
    light /= np.linalg.norm(light)
    out = []
    for f in faces:
        p = np.asarray(f)
        n = np.cross(p[1] - p[0], p[2] - p[0]) if len(p) >= 3 else np.zeros(3)
        nn = np.linalg.norm(n)
        k = 0.45 + 0.55 * abs(float(n @ light) / nn) if nn > 0 else 0.7
        out.append(tuple(min(1.0, k * v) for v in rgb))
    return out


def _bar_ends(body: Mapping[str, Any], pose: str) -> tuple[np.ndarray, np.ndarray]:
    pl = body["placement"][pose]
    c, R = np.asarray(pl["origin"], float), np.asarray(pl["axes"], float)
    h = 0.5 * body["dimensions"]["length_m"] * R[2]
    return c - h, c + h


def arm_view_figure(geo: Mapping[str, Any]) -> Figure:
    """One 3-D panel per pose (equal axes, metres): solids shaded, lumped links as bars with
    their mass, the skeleton (pivots, loop pins, tool) as thin lines, the tool point."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.ticker import MaxNLocator
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    poses = list(geo["poses"])
    n = len(poses)
    fig = Figure(figsize=(6.6, 3.5 if n > 1 else 4.0))
    FigureCanvasAgg(fig)
    pts = [np.asarray(p, float) for s in geo["skeleton"].values() for seg in s for p in seg]
    pts += [np.asarray(t, float) for t in geo["tool"].values()]
    for b in geo["bodies"]:
        for pl in b["placement"].values():
            pts.append(np.asarray(pl["origin"], float))
    P = np.array(pts) if pts else np.zeros((1, 3))
    mid = 0.5 * (P.min(axis=0) + P.max(axis=0))
    half = 0.5 * float(np.max(P.max(axis=0) - P.min(axis=0))) + 0.08
    for i, pose in enumerate(poses):
        name = pose["name"]
        ax = fig.add_subplot(1, n, i + 1, projection="3d")
        ax.set_proj_type("ortho")
        faces, colours = [], []
        for b in geo["bodies"]:
            f = body_faces(b, name)
            faces += f
            colours += _shade(f, colour_of(b))
            if b["kind"] == "round_tube":  # hollow: its bore at the ends
                f = body_faces({**b, "kind": "round_tube_bore"}, name)
                faces += f
                colours += [tuple(0.45 * v for v in colour_of(b))] * len(f)
        if faces:
            ax.add_collection3d(
                Poly3DCollection(faces, facecolors=colours, edgecolors="none", linewidths=0)
            )
        for seg in geo["skeleton"][name]:
            s = np.asarray(seg, float)
            ax.plot(s[:, 0], s[:, 1], s[:, 2], "-", color="0.45", lw=0.8)
        for b in geo["bodies"]:
            com = np.asarray(b["placement"][name]["com"], float)
            if b["kind"] == "bar":
                a, e = _bar_ends(b, name)
                ax.plot(*np.c_[a, e], "-", color=colour_of(b), lw=3.5, solid_capstyle="round")
                ax.text(*com, f"  {b['mass_kg']:.3g} kg", fontsize=5.5, color="0.15", zorder=10)
            elif b["kind"] == "point":
                ax.scatter(*com, s=14 + 30 * b["dimensions"]["diameter_m"] / 0.1,
                           color=colour_of(b), depthshade=False)  # fmt: skip
            elif b.get("role") == "counterweight":
                r = 0.5 * b["dimensions"].get("diameter_m", 0.0)
                ax.text(*(com + np.array([0.0, 0.0, r + 0.02])), f"{b['mass_kg']:.3g} kg", fontsize=5.5,
                        color="0.15", zorder=10, ha="center")  # fmt: skip
        tool = np.asarray(geo["tool"][name], float)
        ax.scatter(*tool, marker="x", color="black", s=14, depthshade=False)
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_zlim(mid[2] - half, mid[2] + half)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=22, azim=-62)
        ax.set_xlabel("x [m]", fontsize=6, labelpad=-8)
        ax.set_ylabel("y [m]", fontsize=6, labelpad=-8)
        ax.set_zlabel("z [m]", fontsize=6, labelpad=-8)
        ax.tick_params(labelsize=5, pad=-3)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # few ticks: the 3-D axes cost most
            axis.set_major_locator(MaxNLocator(4))
        ax.grid(False)
        title = "reference pose" if name == "reference" else "worst whole-arm decoupling"
        if pose.get("decoupling") is not None:
            title += f"\n|H12|/√(H11 H22) = {pose['decoupling']:.3g}"
            if pose.get("payload_kg") is not None:
                title += f", payload {pose['payload_kg']:.3g} kg"
        ax.set_title(title, fontsize=7, pad=0)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.9, wspace=0.02)
    return fig


# --- the section ---------------------------------------------------------------------------


def _size_text(b: Mapping[str, Any]) -> str:
    d = {k: 1e3 * v for k, v in b["dimensions"].items()}
    kind = b["kind"]
    if kind == "round_tube":
        return f"⌀{d['outer_diameter_m']:.1f} × {d['wall_m']:.2f} wall, {d['length_m']:.0f} long"
    if kind == "rectangular_tube":
        return (
            f"{d['width_m']:.1f} × {d['height_m']:.1f} × {d['wall_m']:.2f} wall, "
            f"{d['length_m']:.0f} long"
        )
    if kind == "cylinder":
        return f"⌀{d['diameter_m']:.0f} × {d['length_m']:.0f} (drawn)"
    if kind == "bar":
        return f"{d['length_m']:.0f} long, no section"
    return f"⌀{d['diameter_m']:.0f} (drawn)"


def _script_data(geo: Mapping[str, Any]) -> Markup:
    """The geometry as JSON safe inside ``<script>`` (no ``<``, ``>``, ``&`` left)."""
    text = json.dumps(geo, separators=(",", ":"), allow_nan=False)
    for ch, esc in (("<", "\\u003c"), (">", "\\u003e"), ("&", "\\u0026")):
        text = text.replace(ch, esc)
    return Markup(text)


def _pose_text(pose: Mapping[str, Any]) -> str:
    q = ", ".join(f"{v:.1f}" for v in pose.get("q_deg") or [])
    return f"{pose.get('label') or pose['name']}: q = ({q}) deg"


def arm_view_section(doc: Doc, out: OutputFolder) -> None:
    """The chosen design in 3-D at its two poses: figure, bodies table, the turnable view."""
    sec = doc.section("arm_view", "The designed arm in 3-D")
    geo = load_arm_geometry(out)
    if geo is None:
        sec.note(f"No tables/{ARM_GEOMETRY} in the output folder: the arm is not drawn.")
        return
    poses = list(geo["poses"])
    lumped = [str(n) for n in geo.get("lumped") or []]
    tubes = any(str(b["kind"]).endswith("_tube") for b in geo["bodies"])
    sec.p(
        html(
            "The chosen design ({}) as exported (arm.urdf, arm.mjcf): every body placed by "
            "the forward kinematics of the arm model at the poses below (tables/{}). Poses: {}.",
            geo.get("mechanism", out.summary.get("selected")),
            ARM_GEOMETRY,
            "; ".join(_pose_text(p) for p in poses),
        )
    )
    if tubes:
        sec.p(
            "Member tubes are drawn with their outer size (their inertia is the hollow "
            "tube's); mounted parts and counterweights are point masses in the dynamics, "
            "drawn as solid cylinders of their mass (parts at an estimated 4000 kg/m³, "
            "counterweights in S235 steel)."
        )
    if lumped:
        sec.p(
            html(
                "Bodies without a shape in the arm model ({}) are lumped (mass, centre of "
                "mass and inertia, no section): a link is drawn as a bar along it with its "
                "mass labelled, a body at a pivot as a sphere of its mass at 2700 kg/m³ "
                "(an estimate for the drawing only).",
                ", ".join(lumped),
            )
        )
    fig = arm_view_figure(geo)
    block = doc.figure(
        fig,
        html(
            "The chosen design at {}. Equal axes [m], base frame (z up); grey lines: the "
            "kinematic skeleton (pivots, loop pins, tool ×); bodies coloured by kind "
            "(tubes light grey-blue, mounted parts orange, counterweights dark grey{}).",
            " and ".join(p.get("label") or p["name"] for p in poses),
            ", lumped links blue bars, lumped bodies at pivots grey spheres" if lumped else "",
        ),
        alt="the designed arm in 3-D at its poses",
    )
    sec.add(block)
    js = _JS.read_text(encoding="utf-8")
    sec.add(
        {
            "kind": "arm_view",
            "id": "arm-view",
            "data": _script_data(geo),
            "js": Markup(js),
            "caption": html(
                "The same arm, to turn: drag to rotate, wheel to zoom, the buttons switch "
                "the pose (the view of Figure {}; it needs JavaScript and is not in the PDF).",
                block["number"],
            ),
        }
    )
    rows = [
        [b["name"], b.get("frame", ""), b["kind"], _size_text(b), b["mass_kg"]]
        for b in geo["bodies"]
    ]
    total = geo.get("total_mass_kg")
    sec.add(
        doc.table(
            [("body", None), ("frame", None), ("kind", None), ("size [mm]", None), ("mass", "kg")],
            rows,
            html(
                "The bodies drawn (tables/{}), total {} kg. Sizes of tubes are the design's; "
                "“(drawn)” marks a size chosen for the drawing only (the body is a point "
                "mass in the dynamics, or the arm model gives it no shape).",
                ARM_GEOMETRY,
                f"{total:.4g}" if isinstance(total, (int, float)) else "–",
            ),
        )
    )
