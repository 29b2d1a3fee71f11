"""Section: accuracy and repeatability by ISO 9283 (pose test per pose, the source's own
measurement beside the external one, the error budget, the kinematic calibration).

Everything shown comes from ``summary.json`` ``validation`` (``iso9283``, ``error_budget``,
``source_method``, ``calibration``, ``comparison``), written by the application's
``iso9283`` accuracy method (``hsarm_core.validate.accuracy``); the positions read at every
visit are in ``tables/iso9283.csv``, the path test's points in ``tables/iso9283_path.csv``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib.ticker
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .data import OutputFolder
from .doc import Doc, Section, html
from .figures import PALETTE, WIDTH_IN
from .sections_validation import source_result
from .units import fmt

__all__ = ["accuracy_section", "budget_figure"]


def accuracy_section(doc: Doc, out: OutputFolder) -> None:
    """The ``iso9283`` accuracy method's results, or one line saying it did not run."""
    sec = doc.section("accuracy", "Accuracy and repeatability (ISO 9283)")
    val = out.summary.get("validation")
    iso = val.get("iso9283") if isinstance(val, Mapping) else None
    if not isinstance(iso, Mapping) or "poses" not in iso:
        sec.note(
            "The ISO 9283 pose test did not run for this study (summary.json "
            "validation.iso9283 has no poses: validation.accuracy.method is not iso9283); "
            "the accuracy and repeatability of the Validation section repeat each move's end "
            "point instead."
        )
        return
    assert isinstance(val, Mapping)
    src = source_result(val)
    sec.p(
        html(
            "How it was computed: the largest test cube of the working space about {} m "
            "(side {} mm), its poses P1–P5 on one inverse-kinematics branch, {} cycles "
            "visiting them in order, every pose reached by the same minimum-time move from "
            "its predecessor (one approach direction), {} kg payload; each visit is one "
            "closed-loop simulation with its own draw of the random error sources ({}). The "
            "pose is read at the ISO 9283 stabilisation instant for a {} mm band; AP is the "
            "distance of the barycentre of the positions read from the command, RP the mean "
            "plus three standard deviations of their distances from the barycentre (ISO "
            "9283 7.2.1, 7.2.2 [iso9283]); accuracy_mm and repeatability_mm are the worst "
            "pose over the speeds. What it leaves out: link deflection, thermal growth, "
            "and the link-length errors of a built arm (the nominal kinematics is the "
            "robot's; the calibration below treats those errors apart).",
            _coords(iso.get("cube_centre_m")),
            _mm(iso.get("cube_side_m")),
            iso.get("cycles", "–"),
            fmt((val.get("settings") or {}).get("payload_kg")),
            ", ".join(iso.get("error_sources") or []) or "none: a deterministic run",
            fmt(iso.get("settle_band_mm")),
        )
    )
    _pose_table(doc, sec, iso)
    _like_with_like(doc, sec, val, iso, src)
    _budget(doc, sec, val, src)
    _calibration(doc, sec, val.get("calibration"))


def _coords(v: Any) -> str:
    if isinstance(v, Sequence) and len(v) == 3:
        return "(" + ", ".join(fmt(float(x)) for x in v) + ")"
    return "–"


def _mm(v: Any) -> str:
    return fmt(1e3 * float(v)) if isinstance(v, (int, float)) else "–"


def _pose_table(doc: Doc, sec: Section, iso: Mapping[str, Any]) -> None:
    speeds = iso.get("speeds") or [{"speed_fraction": iso.get("speed_fraction"), **iso}]
    rows = []
    for s in speeds:
        f = s.get("speed_fraction")
        label = f"{100 * f:.0f} %" if isinstance(f, (int, float)) else "–"
        for p in s.get("poses") or []:
            rows.append(
                (
                    label,
                    str(p.get("name", "–")),
                    p.get("AP_mm"),
                    p.get("RP_mm"),
                    _ms(p.get("stabilisation_time_s")),
                    _ms(p.get("stabilisation_time_max_s")),
                    p.get("overshoot_mm"),
                    p.get("overshoot_max_mm"),
                )
            )
        rows.append((label, "worst pose", s.get("AP_mm"), s.get("RP_mm"), None, None, None, None))
    sec.add(
        doc.table(
            [
                ("speed", None),
                ("pose", None),
                ("AP", "mm"),
                ("RP", "mm"),
                ("stabilisation time, mean", "ms"),
                ("max", "ms"),
                ("overshoot, mean", "mm"),
                ("max", "mm"),
            ],
            rows,
            "ISO 9283 pose accuracy AP and repeatability RP of each pose at each speed, with "
            "the position stabilisation time (ISO 9283 7.4: from the tool's first entry "
            "into the band about its final position until it stays in it; a slow creep "
            "into the band gives a short time however long after the end of the commanded "
            "motion it comes) and the overshoot (7.5: the largest excursion beyond the "
            "final position along the approach direction after that entry), mean and "
            "largest over the cycles. From summary.json validation.iso9283.speeds; the positions read are "
            "in tables/iso9283.csv.",
            compact=True,
        )
    )
    at, rt = iso.get("AT_mm"), iso.get("RT_mm")
    if isinstance(at, (int, float)):
        abc = iso.get("AT_abc_rad"), iso.get("RT_abc_rad")
        orient = (
            html(
                " Orientation (the small rotation from the commanded to the attained tool "
                "orientation about the base x, y, z axes, interpolated at the crossing): "
                "AT_a, AT_b, AT_c = {} mrad, RT_a, RT_b, RT_c = {} mrad.",
                ", ".join(fmt(1e3 * float(v)) for v in abc[0]),
                ", ".join(fmt(1e3 * float(v)) for v in abc[1]),
            )
            if all(isinstance(x, Sequence) and len(x) == 3 for x in abc)
            else html(" The orientation components were not recorded.")
        )
        sec.p(
            html(
                "Path accuracy AT {} mm and path repeatability RT {} mm (ISO 9283 8.2, 8.3) "
                "on the straight line P2–P4 at {} speed, 10 cycles, from the attained paths' "
                "points in the planes normal to the line at the commanded points (tables/"
                "iso9283_path.csv).{}",
                fmt(at),
                fmt(rt),
                f"{100 * float(iso.get('speed_fraction') or 1.0):.0f} %",
                orient,
            )
        )


def _ms(v: Any) -> float | None:
    return 1e3 * float(v) if isinstance(v, (int, float)) and math.isfinite(v) else None


def _like_with_like(
    doc: Doc, sec: Section, val: Mapping[str, Any], iso: Mapping[str, Any], src: Mapping
) -> None:
    method = val.get("source_method") or {}
    s_ap, s_rp = src.get("accuracy_mm"), src.get("repeatability_mm")

    def ratio(a: Any, b: Any) -> float | None:
        ok = isinstance(a, (int, float)) and isinstance(b, (int, float)) and b
        return float(a) / float(b) if ok else None

    rows = [
        (
            "ISO 9283 external (the tool as an instrument sees it)",
            iso.get("AP_mm"),
            iso.get("RP_mm"),
            ratio(iso.get("AP_mm"), s_ap),
            ratio(iso.get("RP_mm"), s_rp),
            "summary.json validation.iso9283",
        ),
        (
            "the source's method (motor-side sensors through the forward kinematics)",
            method.get("AP_mm"),
            method.get("RP_mm"),
            ratio(method.get("AP_mm"), s_ap),
            ratio(method.get("RP_mm"), s_rp),
            "summary.json validation.source_method",
        ),
        (str(src.get("robot", "source")), s_ap, s_rp, None, None, str(src.get("where", ""))),
    ]
    sec.add(
        doc.table(
            [
                ("measurement", None),
                ("AP", "mm"),
                ("RP", "mm"),
                ("AP / source's", None),
                ("RP / source's", None),
                ("from", None),
            ],
            rows,
            "The two simulated measurements of the same visits, all error sources on, worst "
            "pose over the speeds, beside the source's measured result.",
            numeric=[False, True, True, True, True, False],
        )
    )
    sec.p(
        "How they differ: the external measurement is the tool position of the true link "
        "angles (after drive deflection, hysteresis and lost motion, with the homing "
        "offsets) through the nominal kinematics. The source's method, as it measured "
        "(docs/source.md §6.1), is the forward kinematics of what its own motor-side "
        "resolvers and encoders read at the same instant: it sees the servo's end-of-move "
        "error, the counts, the sensors' accuracy class and noise, but nothing between "
        "the motor shafts and the tool (drive deflection, hysteresis, lost motion, link "
        "deflection) and not the homing offset (its zero is the reference). The source's "
        "1.325 / 0.070 mm are held against the second row; commercial robots' data sheets "
        "(external instruments) against the first."
    )
    sweep = [r for r in method.get("reading_delay") or [] if isinstance(r, Mapping)]
    if sweep:
        sec.add(
            doc.table(
                [("delay after the end of the commanded motion", "ms"), ("AP", "mm"), ("RP", "mm")],
                [(1e3 * float(r["delay_s"]), r.get("AP_mm"), r.get("RP_mm")) for r in sweep],
                html(
                    "The source's method read at a fixed delay after the end of the commanded "
                    "motion instead of after stabilisation (the source does not say when it "
                    "read, docs/source.md §6.1): the same visits, worst pose over the speeds, "
                    "against the source's {} / {} mm. From summary.json "
                    "validation.source_method.reading_delay. A diagnostic of the reading "
                    "instant, not a fit: no input changes.",
                    fmt(s_ap),
                    fmt(s_rp),
                ),
                compact=True,
            )
        )
        both = [
            r for r in sweep if _ratio_ok(r.get("AP_mm"), s_ap) and _ratio_ok(r.get("RP_mm"), s_rp)
        ]
        sec.p(
            html(
                "Finding: of the modelled sources only the reading instant moves the source "
                "method's figures towards the source's result; homing offsets and the "
                "sensors' accuracy class are invisible to a measurement through the same "
                "sensors, and quantisation and noise are a few counts. {}",
                html(
                    "Read {} ms after the end of the motion, AP and RP both lie within a "
                    "factor 2 of the source's; the neighbouring delays differ by up to an "
                    "order of magnitude (the settling transient), so this shows how much "
                    "the reading instant matters, not when the source read.",
                    ", ".join(f"{1e3 * float(r['delay_s']):g}" for r in both),
                )
                if both
                else "At none of the delays tried are AP and RP both within a factor 2 of "
                "the source's: the reading instant alone does not explain its result.",
            )
        )
    note = method.get("note")
    if note:
        sec.p(
            html(
                "Against the source's result: {} (summary.json validation.source_method.note).",
                note,
            )
        )


def _ratio_ok(v: Any, ref: Any) -> bool:
    ok = isinstance(v, (int, float)) and isinstance(ref, (int, float)) and ref > 0
    return bool(ok and 0.5 <= float(v) / float(ref) <= 2.0)


def _origin(reference: str) -> str:
    r = reference.strip().lower()
    if r.startswith("estimate"):
        return "estimate"
    return "partly estimate" if "estimate" in r else "sourced"


def _params(p: Any) -> str:
    if not isinstance(p, Mapping) or not p:
        return "–"
    return ", ".join(f"{k} = {v}" for k, v in p.items())


def _budget(doc: Doc, sec: Section, val: Mapping[str, Any], src: Mapping[str, Any]) -> None:
    rows = [r for r in val.get("error_budget") or [] if isinstance(r, Mapping)]
    if not rows:
        sec.note(
            "No error budget (summary.json validation.error_budget is empty: "
            "validation.accuracy.budget_cycles is null or the sources are off)."
        )
        return
    table = []
    for r in rows:
        ref = str(r.get("reference") or "")
        table.append(
            (
                str(r.get("source", "–")),
                str(r.get("kind", "–")),
                _params(r.get("parameters")),
                "–" if r.get("source") == "all" else _origin(ref),
                ref,
                r.get("cycles"),
                r.get("AP_mm"),
                r.get("RP_mm"),
                r.get("sensor_AP_mm"),
                r.get("sensor_RP_mm"),
            )
        )
    speed = rows[0].get("speed_fraction")
    sec.add(
        doc.table(
            [
                ("source", None),
                ("kind", None),
                ("parameters", None),
                ("origin", None),
                ("reference", None),
                ("cycles", None),
                ("AP", "mm"),
                ("RP", "mm"),
                ("sensor AP", "mm"),
                ("sensor RP", "mm"),
            ],
            table,
            html(
                "Error budget: the pose test at {} speed with each error source alone (the "
                "others off) and with all of them (“all”), worst pose; AP and RP as the "
                "external instrument sees the tool, sensor AP and RP as the source's method "
                "saw it. From summary.json validation.error_budget.",
                f"{100 * float(speed):.0f} %" if isinstance(speed, (int, float)) else "the first",
            ),
            numeric=[False, False, False, False, False, True, True, True, True, True],
        )
    )
    sec.p(
        "How it was computed: a random source draws anew in every run (alone it gives RP "
        "> 0) and runs with the budget's cycles; a systematic one is the same in every run "
        "of one robot, so alone the simulation is deterministic: two cycles, identical, "
        "RP = 0 exactly, and its AP is the effect on the mean. The “all” row is the pose "
        "test itself. The AP of every row contains what no source is needed for (the "
        "harmonic drives' sag under gravity, the servo's residual), so the AP of a source "
        "alone is not its share; the sources do not add, not even in quadrature, since "
        "they interact (e.g. lost motion is crossed only when the servo error reverses). "
        "What it leaves out: link deflection, thermal growth, stick-slip at rest, and "
        "electrical noise beyond the stated reading noise. Parameters marked estimate "
        "are not from a data sheet (the reference says where the value comes from)."
    )
    refs = [(str(src.get("robot", "source")), src.get("accuracy_mm"), src.get("repeatability_mm"))]
    for c in val.get("comparison") or []:
        if not isinstance(c, Mapping):
            continue
        robot = str(c.get("robot", ""))
        if robot.lower().startswith("this design") or robot == refs[0][0]:
            continue
        refs.append((robot, c.get("accuracy_mm"), c.get("repeatability_mm")))
    bars = [
        (str(r.get("source")), _num(r.get("AP_mm")), _num(r.get("RP_mm")), r.get("source") == "all")
        for r in rows
    ]
    sec.add(
        doc.figure(
            budget_figure(bars, refs),
            html(
                "Error budget: AP and RP of each source alone and of all together [mm], "
                "logarithmic axes (a systematic source alone has RP = 0, marked so). Dashed: "
                "the source's measured {} / {} mm; dotted: the commercial robots' "
                "repeatability from summary.json validation.comparison (recalled values, "
                "estimates). Values of the table above.",
                fmt(src.get("accuracy_mm")),
                fmt(src.get("repeatability_mm")),
            ),
            alt="error budget bars of accuracy and repeatability per source",
        )
    )


def _num(v: Any) -> float | None:
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def budget_figure(
    bars: Sequence[tuple[str, float | None, float | None, bool]],
    refs: Sequence[tuple[str, Any, Any]],
) -> Figure:
    """Horizontal bars of AP and RP [mm] per source on log axes, with reference lines.

    ``bars``: ``(source, AP_mm, RP_mm, is_all)``; ``refs``: ``(robot, accuracy_mm,
    repeatability_mm)``, the first the source's measurement (dashed), the others
    commercial robots (dotted, labelled).
    """
    fig = Figure(figsize=(WIDTH_IN, 0.26 * len(bars) + 1.2), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 2, sharey=True)
    y = np.arange(len(bars))
    for ax, idx, title in ((axes[0], 1, "AP [mm]"), (axes[1], 2, "RP [mm]")):
        vals = [b[idx] for b in bars if b[idx] is not None and b[idx] > 0]
        lines = [
            (k, float(r[idx]))
            for k, r in enumerate(refs)
            if isinstance(r[idx], (int, float)) and r[idx] > 0
        ]
        every = vals + [v for _, v in lines]
        lo = 10.0 ** math.floor(math.log10(min(every) / 3.0)) if every else 1e-3
        hi = max(every) * 4.0 if every else 1.0
        ax.set_xscale("log")
        ax.set_xlim(lo, hi)
        ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, numticks=8))
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        for k, b in enumerate(bars):
            v = b[idx]
            if v is None or not v > 0:
                ax.text(lo * 1.15, k, "0 (systematic)" if v == 0 else "–", va="center", fontsize=6)
                continue
            ax.barh(k, v - lo, left=lo, height=0.6, color=PALETTE[1] if b[3] else PALETTE[0])
            ax.text(v, k, f" {v:.2g}", va="center", fontsize=6)
        seen: set[float] = set()
        for k, v in lines:
            if k == 0:
                ax.axvline(v, color=PALETTE[3], ls="--", lw=1.0)
                ax.text(v, -0.9, " source", color=PALETTE[3], fontsize=6, va="bottom")
            elif v not in seen:
                seen.add(v)
                ax.axvline(v, color="0.45", ls=":", lw=0.8)
                names = [r[0] for r in refs[1:] if _num(r[idx]) == v]
                label = names[0] if len(names) == 1 else f"{len(names)} robots"
                ax.text(
                    v,
                    len(bars) + 2.1,
                    f"{label} ",
                    color="0.35",
                    fontsize=5,
                    rotation=90,
                    va="bottom",
                )
        ax.set_xlabel(title)
    axes[0].set_yticks(y, [b[0] for b in bars])
    axes[0].set_ylim(len(bars) + 2.2, -1.2)
    return fig


def _calibration(doc: Doc, sec: Section, cal: Any) -> None:
    if not isinstance(cal, Mapping):
        sec.note("No kinematic calibration (summary.json validation.calibration is null).")
        return
    tol = cal.get("tolerance") or {}
    mc = cal.get("built_arms") or {}
    rows = [
        (
            "AP before calibration",
            cal.get("AP_before_mm"),
            "mean over the validation configurations",
        ),
        ("AP after calibration", cal.get("AP_after_mm"), "same configurations, identified model"),
        ("largest error before", cal.get("max_error_before_mm"), ""),
        ("largest error after", cal.get("max_error_after_mm"), ""),
        ("residual rms of the fit", cal.get("residual_rms_mm"), "against the measurement noise"),
        ("measurement noise (per axis)", cal.get("measurement_noise_mm"), "stated"),
        ("built arms: AP median", mc.get("AP_median_mm"), f"{mc.get('arms', '–')} arms"),
        ("built arms: AP 95th percentile", mc.get("AP_p95_mm"), "uncalibrated, ISO poses"),
        ("built arms: AP largest", mc.get("AP_max_mm"), ""),
    ]
    sec.add(
        doc.table(
            [("quantity", None), ("value", "mm"), ("note", None)],
            rows,
            html(
                "Kinematic calibration of one arm built to the tolerance class (lengths ± {} "
                "mm, joint offsets ± {}°, {} sigma, {}), measured at {} configurations with "
                "noise, identified by least squares; and the AP of {} uncalibrated arms of "
                "the class at the ISO poses (tolerance Monte Carlo). From summary.json "
                "validation.calibration.",
                fmt(tol.get("length_mm")),
                fmt(tol.get("offset_deg")),
                fmt(tol.get("sigmas")),
                tol.get("distribution", "–"),
                cal.get("poses", "–"),
                mc.get("arms", "–"),
            ),
            numeric=[False, True, False],
        )
    )
    unid = cal.get("unidentifiable") or []
    sec.p(
        html(
            "The identification Jacobian's condition number is {} (columns scaled); not "
            "identifiable from tool positions (fixed at nominal): {}. The built arms of the "
            "Monte Carlo {}. What the calibration leaves out: the closed loop's errors (a "
            "DH model cannot carry them: the calibrated arm is built with an exact loop), "
            "link deflection, and the homing repeatability, which moves the zero at every "
            "start and so cannot be calibrated away.",
            fmt(cal.get("condition_number")),
            ", ".join(map(str, unid)) or "none",
            html(
                "also have the five-bar's crank, coupler and forearm-lever lengths "
                "toleranced (± {} mm): a built loop that is no longer a parallelogram turns "
                "the forearm for a given crank angle (closed form of the four-bar)",
                fmt(tol.get("linkage_length_mm")),
            )
            if mc.get("five_bar_loop_toleranced")
            else "have the DH lengths and offsets toleranced only (no five-bar loop)",
        )
    )
