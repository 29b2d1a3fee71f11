"""The whole-arm section: the designed arm with its wrist, payload and rotors, beside the
source's view of the drive links alone, and its stiffness (summary.json
``mechanisms.<name>.whole_arm`` and ``.stiffness``, docs/output.md): the tip deflection by
source (``tables/stiffness_breakdown.csv``), the six-bar against the five-bar at equal
mass (``findings.six_bar_vs_five_bar_equal_mass``) and the front of the worst whole-arm
decoupling against the moving mass with its reference designs (``pareto[].references``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from . import figures_whole_arm as FW
from .data import OutputFolder
from .doc import Doc, html
from .sections_design import mechanism_order
from .units import fmt

__all__ = ["whole_arm_section"]


def _binding(st: Mapping[str, Any]) -> str:
    """The two joints with the largest share of the first mode's strain energy."""
    share = st.get("first_mode_energy_share")
    if not isinstance(share, list) or not share:
        return ""
    order = sorted(range(len(share)), key=lambda j: -share[j])[:2]
    return ", ".join(f"joint {j + 1} ({share[j]:.2f})" for j in order if share[j] >= 0.01)


def whole_arm_section(doc: Doc, out: OutputFolder) -> None:
    """Decoupling, invariance and isotropy of the whole arm per payload next to the source's
    view ((2.2.3), (2.2.4), (2.4.3), docs/source.md §2), the stiffness block, and the cost
    of whole-arm decoupling when the study reports it."""
    s = out.summary
    sec = doc.section("whole_arm", "The whole arm")
    rows: list[list[Any]] = []
    for m in mechanism_order(out):
        e = s["mechanisms"][m]
        wa = e.get("whole_arm")
        if not isinstance(wa, Mapping):
            continue
        src = (e.get("objectives") or {}).get("decoupling_max")
        st = e.get("stiffness") or {}
        fc = ((e.get("constraints") or {}).get("natural_frequency") or {}).get("value")
        for i, p in enumerate(wa.get("payload_kg") or []):
            rows.append([
                m if i == 0 else "", p, src if i == 0 else None, wa["decoupling_max"][i],
                wa["invariance"][i], wa["isotropy_min"][i],
                st.get("tip_deflection_mm") if i == 0 else None,
                st.get("first_natural_frequency_hz") if i == 0 else None,
                fc if i == 0 else None,
                _binding(st) if i == 0 else "",
            ])  # fmt: skip
    if not rows:
        sec.note("summary.json has no whole-arm measures (mechanisms.<name>.whole_arm).")
        return
    sec.add(
        doc.table(
            [
                ("mechanism", None),
                ("payload", "kg"),
                ("source: max |H12|/√(H11 H22)", "-"),
                ("whole arm: max |H12|/√(H11 H22)", "-"),
                ("whole arm: invariance", "-"),
                ("whole arm: min isotropy", "-"),
                ("tip deflection", "mm"),
                ("first natural frequency", "Hz"),
                ("constraint's frequency", "Hz"),
                ("first mode's joints (energy share)", None),
            ],
            rows,
            "The optimum of each mechanism in the source's view (the drive links alone, "
            "(2.5.1)-(2.5.3), docs/source.md §3; summary.json mechanisms.<name>.objectives) "
            "and on the whole arm (wrist bodies, tool, payload, reflected rotor inertia; "
            "worst over the workspace and the wrist samples; mechanisms.<name>.whole_arm). "
            "Stiffness at the largest payload, worst over the workspace and the wrist samples "
            "(mechanisms.<name>.stiffness, hsarm_core.stiffness): the tip deflection with the "
            "harmonic drives by their three-slope curves (the deflection under the static "
            "torque); the first natural frequency of all six joints with every drive at its "
            "softest slope K1 (a lower bound of the tangent frequency at any load, and smooth "
            "in the design); links given as members as Euler-Bernoulli beams and coupler paths "
            "(levers' bending, coupler stretch) in series with the drives, links given lumped "
            "rigid. The constraint's frequency is the optimiser's (mechanisms.<name>."
            "constraints.natural_frequency): with the study's natural_frequency_modes 'all' "
            "(the default) the same figure, computed from the design variables "
            "(design.arm_frequency); with 'without_base' the same model with joint 1 (the "
            "base) rigid, which misses the base mode; with 'joints_2_3' the joints 2-3 drive "
            "alone (base and wrist locked), which misses the base and wrist modes (the "
            "requirement table below gives the all-mode verdict). The joints of the first "
            "mode: the two largest shares of its strain energy (stiffness.first_mode_energy_share), "
            "the drives whose compliance sets it. Left out: the reflected rotor inertia (the "
            "servo-held rotor is beyond the spring), out-of-plane bending and torsion of the "
            "links, bearing compliance, gravity's geometric stiffness. A design that failed "
            "(success false) is shown at the solver's last point.",
        )
    )
    _requirement(doc, sec, out)
    _breakdown(doc, sec, out)
    _equal_mass(doc, sec, s)
    cost = (s.get("findings") or {}).get("whole_arm_decoupling_cost")
    if isinstance(cost, Mapping):
        labels = {"whole_arm": "whole-arm decoupling", "source": "source's view decoupled",
                  "none": "no decoupling"}  # fmt: skip
        crow = [
            [labels[k], "yes" if cost[k].get("success") else "no", cost[k].get("moving_mass_kg"),
             cost[k].get("whole_arm_reflected_inertia_kgm2"),
             cost[k].get("whole_arm_decoupling_max"), cost[k].get("decoupling_max")]
            for k in labels if isinstance(cost.get(k), Mapping)
        ]  # fmt: skip
        sec.add(
            doc.table(
                [
                    ("design", None),
                    ("success", None),
                    ("moving mass", "kg"),
                    ("motor-side inertia (whole arm)", "kg m^2"),
                    ("whole arm: max |H12|/√(H11 H22)", "-"),
                    ("source: max |H12|/√(H11 H22)", "-"),
                ],
                crow,
                f"What whole-arm decoupling costs: the {cost.get('mechanism')} designed three "
                "ways (summary.json findings.whole_arm_decoupling_cost).",
            )
        )
    _fronts(doc, sec, out)


_MODES = {
    "all": "every joint flexible (the all-mode figure itself)",
    "without_base": "joints 2-6 flexible, joint 1 (the base) held rigid: the design bound "
    "excludes the base mode",
    "joints_2_3": "the joints 2-3 drive alone (base and wrist locked): the design bound "
    "excludes the base and wrist modes",
}


def _requirement(doc: Doc, sec: Any, out: OutputFolder) -> None:
    """The study's frequency bound beside the all-mode verdict (stiffness.requirement)."""
    rows: list[list[Any]] = []
    modes = set()
    for m in mechanism_order(out):
        st = out.summary["mechanisms"][m].get("stiffness") or {}
        r = st.get("requirement")
        if not isinstance(r, Mapping):
            continue
        modes.add(r.get("modes"))
        rows.append([
            m, r.get("modes"), r.get("min_hz"), r.get("design_bound_hz"),
            r.get("all_modes_first_hz"), "yes" if r.get("all_modes_met") else "no",
            r.get("binding_joint"), r.get("base_k1_nm_per_rad"),
            r.get("base_k1_needed_nm_per_rad"),
        ])  # fmt: skip
    if not rows:
        return
    how = "; ".join(f"'{k}': {_MODES[k]}" for k in sorted(modes) if k in _MODES)
    missed = [r for r in rows if r[5] == "no"]
    verdict = (
        f"The all-mode first frequency misses {rows[0][2]:g} Hz for "
        + ", ".join(f"{r[0]} ({fmt(r[4])} Hz, binding joint {r[6]})" for r in missed)
        + ": these designs meet the study's bound only because it leaves those modes out."
        if missed
        else "Every design meets the bound on all modes."
    )
    sec.add(
        doc.table(
            [
                ("mechanism", None),
                ("modes bounded", None),
                ("bound", "Hz"),
                ("design-bound frequency", "Hz"),
                ("all-mode first frequency", "Hz"),
                ("all modes met", None),
                ("binding joint", None),
                ("base drive K1", "N m/rad"),
                ("base K1 needed", "N m/rad"),
            ],
            rows,
            f"The natural-frequency requirement (summary.json mechanisms.<name>.stiffness."
            f"requirement): the study's constraints.natural_frequency_modes ({how}). "
            f"{verdict} The design-bound frequency is the bounded modes' first frequency of "
            "the designed arm (hsarm_core.stiffness.first_natural_frequency, the excluded "
            "joints rigid); the all-mode one is the first natural frequency column above "
            "(every joint flexible), the binding joint the one with the largest share of its "
            "strain energy. The base K1 needed is the joint-1 drive stiffness at which that "
            "mode reaches the bound by Rayleigh's quotient with its shape held, K1 ((f_min / "
            "f_all)^2 - (1 - s1)) / s1, s1 the base's energy share (K1 (f_min / f_all)^2 when "
            "the base carries the mode): what the base mode needs. Left out: with the design "
            "unchanged the exact figure is higher, since freeing joint 1 lowers every "
            "frequency and the other modes sit on the bound, so that drive needs a new design "
            "with modes 'all'.",
        )
    )


def _breakdown(doc: Doc, sec: Any, out: OutputFolder) -> None:
    """The tip deflection split by source: a stacked-bar figure and its numbers."""
    name = "stiffness_breakdown.csv"
    if not out.has_table(name):
        sec.note("The run wrote no tables/stiffness_breakdown.csv (no tip deflection by source).")
        return
    df = out.table(name, ("mechanism", "source", "kind", "actuator", "magnitude_mm",
                          "along_total_mm", "theta2_deg", "theta3_deg", "payload_kg"))  # fmt: skip
    rigid = "; ".join(
        f"{m}: {r}" for m, r in df.groupby("mechanism", sort=False)["rigid"].first().items()
        if "rigid" in str(r)
    ) if "rigid" in df else ""  # fmt: skip
    sec.add(
        doc.figure(
            FW.deflection_breakdown_figure(df),
            html(
                "Where the static tip deflection of each optimum comes from, at its worst "
                "workspace configuration under gravity and the {p} kg payload "
                "(tables/{t}, hsarm.arm_measures.stiffness_breakdown over "
                "hsarm_core.stiffness.static_deflections): each harmonic drive's torsion (its "
                "three-slope curve at the torque it holds), each link's bending "
                "(Euler-Bernoulli, the rotational spring 3EI/L at the actuator that carries it) "
                "and each parallel drive's coupler paths (the crank's and the forearm's levers "
                "bending, the coupler stretching; the six-bar's two paths in parallel). A bar's "
                "parts are each source's tool displacement projected on the total's direction, "
                "so they add up to the total (the tick). Left out: out-of-plane bending, torsion "
                "of the members, shear, pin bearings and housings. {rigid}",
                p=fmt(float(df["payload_kg"].iloc[0])),
                t=name,
                rigid=f"Rigid: {rigid}." if rigid else "Every link of every design is compliant.",
            ),
            alt="tip deflection by source",
        )
    )
    parts = df[df["kind"] != "total"]
    mechs = list(dict.fromkeys(df["mechanism"]))
    keys = list(dict.fromkeys(zip(parts["kind"], parts["actuator"], strict=True)))
    rows = []
    for kind, act in keys:
        sel = parts[(parts["kind"] == kind) & (parts["actuator"] == act)]
        vals = {m: sel[sel["mechanism"] == m]["along_total_mm"].sum() for m in mechs}
        if all(abs(v) < 1e-9 for v in vals.values()):
            continue
        names = "; ".join(dict.fromkeys(str(x) for x in sel["source"]))
        rows.append([FW.source_label(str(kind), int(act)), names, *[vals[m] for m in mechs]])
    tot = df[df["kind"] == "total"].set_index("mechanism")
    rows.append(["total |dx|", "", *[tot["magnitude_mm"].get(m) for m in mechs]])
    rows.append(["worst θ2 / θ3 (DH)", "deg",
                 *[f"{fmt(tot['theta2_deg'].get(m))} / {fmt(tot['theta3_deg'].get(m))}"
                   for m in mechs]])  # fmt: skip
    sec.add(
        doc.table(
            [("source", None), ("members", None), *[(m, "mm") for m in mechs]],
            rows,
            html(
                "The parts of the figure above (tables/{t}, column along_total_mm; sources with "
                "no part in any mechanism left out).",
                t=name,
            ),
            compact=True,
        )
    )


def _equal_mass(doc: Doc, sec: Any, s: Mapping[str, Any]) -> None:
    """The six-bar against the five-bar at equal moving mass: a table and a sentence."""
    f = (s.get("findings") or {}).get("six_bar_vs_five_bar_equal_mass")
    if not isinstance(f, Mapping):
        return
    if "skipped" in f:
        sec.note(html("Six-bar against five-bar at equal mass: not computed ({}).", f["skipped"]))
        return
    five, six, r = f["five_bar"], f["six_bar"], f["ratio_six_to_five"]
    sec.h3("Is the six-bar stiffer than the five-bar at equal mass?")
    sec.p(
        html(
            "The source says the six-bar is stiffer (docs/source.md §3(e)). At equal moving mass "
            "({m} kg) the six-bar's worst tip deflection is {d}× the five-bar's and its first "
            "natural frequency {w}× (summary.json findings.six_bar_vs_five_bar_equal_mass). "
            "How: {how}",
            m=fmt(five["moving_mass_kg"]), d=fmt(r["tip_deflection"], 3),
            w=fmt(r["first_natural_frequency"], 3), how=f.get("description", ""),
        )
    )  # fmt: skip
    rows = [
        [label, e["moving_mass_kg"], e["coupler_outer_diameter_mm"], e["coupler_wall_mm"],
         e["tip_deflection_mm"], e["coupler_paths_mm"], e["first_natural_frequency_hz"]]
        for label, e in (("five-bar (the study's optimum)", five),
                         ("six-bar at equal mass", six))
    ]  # fmt: skip
    sec.add(
        doc.table(
            [
                ("design", None),
                ("moving mass", "kg"),
                ("coupler outer diameter", "mm"),
                ("coupler wall (each)", "mm"),
                ("tip deflection", "mm"),
                ("of which coupler paths", "mm"),
                ("first natural frequency", "Hz"),
            ],
            rows,
            html(
                "The five-bar and the six-bar at equal moving mass, payload {p} kg "
                "(summary.json findings.six_bar_vs_five_bar_equal_mass).",
                p=fmt(f.get("payload_kg")),
            ),
        )
    )


_REF_LABELS = {
    "whole_arm": "the study's design (whole-arm decoupling)",
    "source": "source's view decoupled",
    "none": "no decoupling",
}


def _fronts(doc: Doc, sec: Any, out: OutputFolder) -> None:
    """Each front with reference designs: the front, the study's design and the references."""
    for p in out.summary.get("pareto") or []:
        refs = p.get("references")
        if not isinstance(refs, Mapping) or not p.get("table"):
            continue
        x, y, m = str(p["x"]), str(p["y"]), str(p["mechanism"])
        df = out.table(str(p["table"]), (x, y))
        xi, yi = out.metadata.objective(x), out.metadata.objective(y)
        fig = FW.decoupling_front_figure(
            df, x, y, refs, _REF_LABELS, xlabel=f"{x} [{xi.unit}]", ylabel=f"{y} [{yi.unit}]"
        )
        held = p.get("held") or {}
        sec.add(
            doc.figure(
                fig,
                html(
                    "What whole-arm decoupling costs in moving mass: the {m}'s front of {y} "
                    "({yl}) against {x} ({xl}), each point the best {y} at a bound on {x} "
                    "(epsilon-constraint, tables/{t}; {held}; the study's decoupling bound "
                    "{bound}), with the study's design, the same problem decoupled in the "
                    "source's view (the drive links alone, (2.5.1)-(2.5.3)) and with no "
                    "decoupling (summary.json pareto[].references, the designs of "
                    "hsarm.arm_measures.decoupling_cost).",
                    m=m, x=x, y=y, xl=xi.label, yl=yi.label, t=p["table"],
                    held="the other objectives free" if not held
                    else "the other objectives held at the optimum's values",
                    bound="left out" if p.get("decoupling_bound") == "none" else "kept",
                ),
                alt=f"decoupling front of {m}",
            )
        )  # fmt: skip
