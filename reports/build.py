"""Build ``report.html`` and ``report.pdf`` of a study from its output folder alone.

``build_report(out_dir)`` reads the folder (:mod:`reports.data`), makes the figures
(:mod:`reports.figures`, Matplotlib Agg, PNG data URIs), fills one Jinja2 template
(autoescaped) and writes the HTML and, through WeasyPrint with the print stylesheet
(A4, page numbers, captions, no page breaks inside table rows and figures), the PDF. Both
files are written atomically (temporary file + rename). The HTML is self-contained: its
only references are ``data:`` URIs and in-page anchors; WeasyPrint is given a URL fetcher
that refuses anything else.
"""

from __future__ import annotations

import contextlib
import re
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from hsarm_core.io import atomic_write_bytes, atomic_write_text

from .data import OutputFolder, ReportInputError, load_output
from .doc import Doc
from .doc import html as markup
from .figures import style as figure_style
from .sections_codesign import codesign_section
from .sections_design import (
    decoupling_section,
    design_section,
    ellipse_section,
    pareto_section,
    power_section,
)
from .sections_references import references_section
from .sections_results import appendix_section, diagnostics_section, findings_section
from .sections_study import comparison_section, study_section
from .sections_validation import source_result, validation_section
from .sections_whole_arm import whole_arm_section
from .units import fmt, unicode_units

__all__ = ["SECTIONS", "build_report", "render_html"]

_HERE = Path(__file__).parent

#: The numbered sections in order: (anchor id, title). Headings read "<n> <title>".
SECTIONS: tuple[tuple[str, str], ...] = (
    ("study", "The study and its inputs"),
    ("comparison", "Comparison of the mechanisms"),
    ("whole_arm", "The whole arm"),
    ("decoupling", "Decoupling maps"),
    ("ellipses", "Inertia ellipses across the workspace"),
    ("power", "Power dissipation"),
    ("pareto", "Pareto fronts"),
    ("design", "The chosen design"),
    ("codesign", "Drive-train co-design"),
    ("validation", "Validation"),
    ("diagnostics", "Solver diagnostics"),
    ("findings", "Findings beyond the source"),
    ("provenance", "Provenance"),
    ("references", "References"),
)

_BUILDERS: tuple[Callable[..., None], ...] = (
    study_section,
    comparison_section,
    whole_arm_section,
    decoupling_section,
    ellipse_section,
    power_section,
    pareto_section,
    design_section,
    codesign_section,
    validation_section,
    diagnostics_section,
    findings_section,
)


#: Where the thesis gives the inertia matrix H of each of the source's mechanisms.
_H_EQUATION = {"two_link": "(2.5.1)", "five_bar": "(2.5.2)", "six_bar": "(2.5.3)"}


def _environment() -> Environment:
    return Environment(
        loader=FileSystemLoader(str(_HERE / "templates")),
        autoescape=True,
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )


def _key_results(out: OutputFolder) -> list[Markup]:
    s = out.summary
    items = []
    m = s.get("selected")
    if m is not None:
        e = s["mechanisms"][m]
        o = e.get("objectives") or {}
        n = None
        name = f"workspace_{m}.csv"
        if out.has_table(name):
            df = out.table(name, ("stage",))
            stage = "optimised" if (df["stage"] == "optimised").any() else "initial"
            n = int((df["stage"] == stage).sum())
        items.append(markup("Selected mechanism: <b>{}</b> (summary.json selected).", m))
        if "decoupling_max" in o:
            items.append(
                markup(
                    "Its decoupling: <b>{}</b> (summary.json mechanisms.{}.objectives.decoupling_max, "
                    "max over {} workspace points of |H12|/√(H11 H22), [thesis] (2.2.4), {}).",
                    fmt(o["decoupling_max"]),
                    m,
                    n if n is not None else "the",
                    _H_EQUATION.get(m, "(2.5.1)-(2.5.3)"),
                )
            )
        if "isotropy_min" in o:
            items.append(
                markup(
                    "Its worst isotropy (minor/major axis of xᵀCx = 1): <b>{}</b> "
                    "(objectives.isotropy_min, [thesis] (2.4.3)).",
                    fmt(o["isotropy_min"]),
                )
            )
        if "moving_mass" in o:
            items.append(
                markup(
                    "Its moving mass: <b>{} kg</b> (objectives.moving_mass).", fmt(o["moving_mass"])
                )
            )
    else:
        items.append(Markup("No mechanism was selected (summary.json selected is null)."))
    val = s.get("validation")
    if val is None:
        items.append(Markup("Validation: not run (summary.json validation is null)."))
    else:
        src = source_result(val)
        items.append(
            markup(
                "Validation: <b>{}</b>; accuracy {} mm, repeatability {} mm (summary.json "
                "validation); the source: {} mm / {} mm ({}).",
                "passed" if val.get("passed") else "FAILED",
                fmt(val.get("accuracy_mm")),
                fmt(val.get("repeatability_mm")),
                fmt(src["accuracy_mm"]),
                fmt(src["repeatability_mm"]),
                src["where"],
            )
        )
    return items


def render_html(out: OutputFolder) -> tuple[str, dict[str, Any]]:
    """The report as one self-contained HTML string, and build statistics."""
    t0 = time.perf_counter()
    doc = Doc()
    key_results = _key_results(out)
    with figure_style():
        for build in _BUILDERS:
            build(doc, out)
        appendix_section(doc, out, {"builder": "reports.build_report"})
        references_section(doc, key_results)
        doc.render_figures()
    t_fig = time.perf_counter() - t0
    st = out.summary["study"]
    title = None
    if out.study and isinstance(out.study.get("report"), dict):
        title = out.study["report"].get("title")
    title = title or f"Design study {st['name']}"
    env = _environment()
    css = (_HERE / "static" / "report.css").read_text(encoding="utf-8")
    text = env.get_template("report.html.j2").render(
        title=title,
        study=st,
        folder=str(out.path),
        key_results=key_results,
        sections=doc.sections,
        css=Markup(css),
    )
    text = unicode_units(text)
    stats = {"figures": doc.n_figures, "tables": doc.n_tables, "content_s": t_fig}
    return text, stats


def _url_fetcher() -> Any:
    """A WeasyPrint URL fetcher for ``data:`` URIs only (the report is self-contained)."""
    try:
        from weasyprint.urls import URLFetcher
    except ImportError:  # pragma: no cover - WeasyPrint < 70
        from weasyprint import default_url_fetcher

        def fetch(url: str, *args: Any, **kwargs: Any) -> Any:
            if not url.startswith("data:"):
                raise ReportInputError(f"report: refusing to fetch {url!r} (not self-contained)")
            return default_url_fetcher(url, *args, **kwargs)

        return fetch
    return URLFetcher(allowed_protocols={"data"}, fail_on_errors=True)


#: A table row the print stylesheet hides (``display: none``): a long table's rows beyond
#: the PDF's first rows, the validation checks that pass with large margins.
_SCREEN_ONLY_ROW = re.compile(r'<tr class="(?:[^"]* )?screen-only(?: [^"]*)?">.*?</tr>\s*', re.S)


def print_html(text: str) -> str:
    """``text`` without the table rows the PDF does not show (``tr.screen-only``).

    The print stylesheet hides them anyway; WeasyPrint would still parse them and compute
    the style of each of their cells (about a quarter of the PDF's layout time for the
    thesis study). The rows hold no nested table (``templates/report.html.j2``).
    """
    return _SCREEN_ONLY_ROW.sub("", text)


def render_pdf(text: str) -> bytes:
    """The PDF of the report HTML (WeasyPrint, print stylesheet; hidden rows left out)."""
    from weasyprint import HTML

    return HTML(string=print_html(text), url_fetcher=_url_fetcher(), base_url=None).write_pdf()


def build_report(out_dir: str | Path, *, html: bool = True, pdf: bool = True) -> list[Path]:
    """Write ``report.html`` and/or ``report.pdf`` into a study's output folder.

    With two cores the PDF is made in a process forked first (:class:`reports.render.
    PdfWorker`: WeasyPrint's import and font loading overlap the figures), the figures in
    two processes (:func:`reports.render.render_pngs`).

    Reads only the folder (``summary.json``, ``tables/*.csv``, ``cases.sqlite``,
    ``study.yaml``); recomputes no design.

    Parameters
    ----------
    out_dir : path
        The output folder of ``hsarm run`` (docs/output.md).
    html, pdf : bool
        Which files to write.

    Returns
    -------
    list of Path
        The files written, HTML first.

    Raises
    ------
    ReportInputError (a ValueError)
        One line naming the missing or malformed file and key, e.g.
        ``summary.json: missing key 'mechanisms'``.
    """
    from .render import PdfWorker

    css = (_HERE / "static" / "report.css").read_text(encoding="utf-8")
    with PdfWorker(css) if pdf else contextlib.nullcontext() as worker:
        out = load_output(out_dir)
        text, _ = render_html(out)
        written = []
        target = out.path / "report.pdf"
        if pdf and worker.active:
            worker.submit(text, target)  # laid out there while the HTML is written here
        if html:
            written.append(atomic_write_text(out.path / "report.html", text))
        if pdf:
            if worker.active:
                worker.result()
            else:
                atomic_write_bytes(target, render_pdf(text))
            written.append(target)
    return written
