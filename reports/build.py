"""Build ``report.html`` and ``report.pdf`` of a study from its output folder alone.

``build_report(out_dir)`` reads the folder (:mod:`reports.data`), makes the figures
(:mod:`reports.figures`, Matplotlib Agg, PNG data URIs), fills one Jinja2 template
(autoescaped) and writes the HTML and, through WeasyPrint with the print stylesheet
(A4, page numbers, captions, no page breaks inside table rows and figures), the PDF. Both
files are written atomically (temporary file + rename). The HTML is self-contained: its
only references are ``data:`` URIs and in-page anchors; WeasyPrint is given a URL fetcher
that refuses anything else but, when it lays the PDF out while the figures are drawn
(:func:`build_report` on two cores), the figures' own PNG files in a temporary folder.
"""

from __future__ import annotations

import contextlib
import functools
import os
import re
import struct
import tempfile
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from markupsafe import Markup

from hsarm_core.io import atomic_write_bytes, atomic_write_text

from .data import OutputFolder, ReportInputError, load_output
from .doc import Doc, fill_figures
from .doc import html as markup
from .figures import png_data_uri, png_size, to_png
from .figures import style as figure_style
from .sections_accuracy import accuracy_section
from .sections_arm_view import arm_view_section
from .sections_codesign import codesign_section
from .sections_design import (
    decoupling_section,
    design_section,
    ellipse_section,
    pareto_section,
    power_section,
)
from .sections_motion import motion_section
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
    ("arm_view", "The designed arm in 3-D"),
    ("codesign", "Drive-train co-design"),
    ("validation", "Validation"),
    ("accuracy", "Accuracy and repeatability (ISO 9283)"),
    ("motion", "Time-optimal motion: the standard cycle"),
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
    arm_view_section,
    codesign_section,
    validation_section,
    accuracy_section,
    motion_section,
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


def _compose(out: OutputFolder) -> tuple[Doc, str, dict[str, Any]]:
    """The sections built and the template filled, the figures not rendered yet (each
    figure's ``src`` a stand-in, :func:`reports.doc.figure_token`), and build statistics."""
    t0 = time.perf_counter()
    doc = Doc()
    key_results = _key_results(out)
    with figure_style():
        for build in _BUILDERS:
            build(doc, out)
        appendix_section(doc, out, {"builder": "reports.build_report"})
        references_section(doc, key_results)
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
    stats = {
        "figures": doc.n_figures,
        "tables": doc.n_tables,
        "content_s": time.perf_counter() - t0,
    }
    return doc, text, stats


def render_html(out: OutputFolder) -> tuple[str, dict[str, Any]]:
    """The report as one self-contained HTML string, and build statistics."""
    t0 = time.perf_counter()
    doc, text, stats = _compose(out)
    with figure_style():
        doc.render_figures()
    stats["content_s"] = time.perf_counter() - t0
    return fill_figures(text, doc.figure_sources()), stats


def _url_fetcher(figures: Mapping[str, tuple[int, int]] | None = None) -> Any:
    """A WeasyPrint URL fetcher for ``data:`` URIs only (the report is self-contained) and,
    for the PDF's layout before its figures are drawn, the ``file:`` URLs of ``figures``
    (``{url: (width, height) [px]}``), each answered with a stand-in PNG of that size (see
    :func:`lay_out_pdf`); every other URL is refused."""
    try:
        from weasyprint.urls import URLFetcher, URLFetcherResponse
    except ImportError:  # pragma: no cover - WeasyPrint < 70
        from weasyprint import default_url_fetcher

        if figures:
            raise ReportInputError(
                "report: figures drawn after the layout need WeasyPrint 70"
            ) from None

        def fetch(url: str, *args: Any, **kwargs: Any) -> Any:
            if not url.startswith("data:"):
                raise ReportInputError(f"report: refusing to fetch {url!r} (not self-contained)")
            return default_url_fetcher(url, *args, **kwargs)

        return fetch
    stand_ins = dict(figures or {})

    class Fetcher(URLFetcher):
        def fetch(self, url: str, headers: Any = None) -> Any:
            if url in stand_ins:
                body = _stand_in_png(*stand_ins[url])
                return URLFetcherResponse(url, body, {"Content-Type": "image/png"})
            return super().fetch(url, headers)

    return Fetcher(allowed_protocols={"data"}, fail_on_errors=True)


def _stand_in_png(width: int, height: int) -> bytes:
    """An RGB PNG of ``width`` x ``height`` pixels, magenta (plain to see in a PDF if the
    figure ever failed to replace it)."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    Image.new("RGB", (width, height), (255, 0, 255)).save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


#: A table row the print stylesheet hides (``display: none``): a long table's rows beyond
#: the PDF's first rows, the validation checks that pass with large margins.
_SCREEN_ONLY_ROW = re.compile(r'<tr class="(?:[^"]* )?screen-only(?: [^"]*)?">.*?</tr>\s*', re.S)
#: A screen-only block between these comments (the turnable arm view with its script and
#: data, ``templates/report.html.j2``): the PDF has the static figure instead.
_SCREEN_ONLY_BLOCK = re.compile(r"<!--screen-only-->.*?<!--/screen-only-->\s*", re.S)


def print_html(text: str) -> str:
    """``text`` without the table rows and blocks the PDF does not show (``tr.screen-only``,
    the arm view between ``<!--screen-only-->`` comments).

    The print stylesheet hides them anyway; WeasyPrint would still parse them and compute
    the style of each of their cells (about a quarter of the PDF's layout time for the
    thesis study). The rows hold no nested table (``templates/report.html.j2``).
    """
    return _SCREEN_ONLY_ROW.sub("", _SCREEN_ONLY_BLOCK.sub("", text))


def lay_out_pdf(text: str, figures: Mapping[str, tuple[int, int]] | None = None) -> Any:
    """The laid-out WeasyPrint document of the report HTML (print stylesheet, hidden rows
    left out); ``write_pdf()`` of it gives the PDF.

    ``figures`` (``{file URL: (width, height) [px]}``) are images that may be drawn after
    the layout: the layout needs only their size, so each is laid out as a stand-in PNG of
    that size, and WeasyPrint reads the file itself (a local file's image data is read
    when the PDF is written) — so the file must exist now and hold the PNG, of exactly
    that size and RGB, before ``write_pdf()``.
    """
    from .render import drop_tables_before_subsetting

    drop_tables_before_subsetting()
    fetcher = _url_fetcher(figures)
    return _report_html_class()(
        string=print_html(text), url_fetcher=fetcher, base_url=None
    ).render()


#: The user-agent rules of pseudo-elements that match every element and that the report
#: never has (footnotes, notes), one rule a line in WeasyPrint's ``html5_ua.css``.
_UNUSED_UA_RULE = re.compile(r"::(?:footnote|note)-[a-z-]+ \{[^{}]*\}")


@functools.cache
def _report_html_class() -> type:
    """``weasyprint.HTML`` with its user-agent stylesheet less the rules that give every
    element pseudo-elements the report never has: ``::footnote-call``,
    ``::footnote-marker``, ``::note-call``, ``::note-marker``, ``::note-callback`` (the
    report has no footnotes) and ``::marker`` on elements other than ``li`` and
    ``summary`` (the only list items). WeasyPrint computes a style for each pseudo-element
    of each element a rule matches: those are nine in ten of the styles it computes for
    the report, a quarter of its layout time. The pages come out the same, pixel for
    pixel (``tests/test_reports.py``). ``weasyprint.HTML`` itself if its stylesheet is
    not as expected (another WeasyPrint).
    """
    from weasyprint import CSS, HTML

    try:
        import weasyprint.html as ua
    except ImportError:  # pragma: no cover
        return HTML
    text = getattr(ua, "UA", None)
    counter = getattr(ua, "UA_COUNTER_STYLE", None)
    if not isinstance(text, str) or counter is None or not hasattr(HTML, "_ua_stylesheets"):
        return HTML  # pragma: no cover - another WeasyPrint
    lean, n_rules = _UNUSED_UA_RULE.subn("", text)
    lean, n_marker = re.subn(r"(?m)^::marker \{", "li::marker, summary::marker {", lean)
    if n_rules != 5 or n_marker != 1:
        return HTML  # pragma: no cover - another WeasyPrint
    sheet = CSS(string=lean, counter_style=counter)

    class ReportHTML(HTML):
        def _ua_stylesheets(self, forms: bool = False) -> list[Any]:
            return [sheet, *super()._ua_stylesheets(forms)[1:]]

    return ReportHTML


def render_pdf(text: str) -> bytes:
    """The PDF of the report HTML (WeasyPrint, print stylesheet; hidden rows left out)."""
    return lay_out_pdf(text).write_pdf()


def build_report(out_dir: str | Path, *, html: bool = True, pdf: bool = True) -> list[Path]:
    """Write ``report.html`` and/or ``report.pdf`` into a study's output folder.

    With two cores the PDF is made in a process forked first (:class:`reports.render.
    PdfWorker`): WeasyPrint's import and font loading overlap the sections built here, and
    its layout of the report (which needs the figures' sizes, not their pixels) the
    figures drawn here; it draws the PDF once they are. On one core (or
    ``HSARM_REPORT_WORKERS=1``) all is done here, in order.

    Reads only the folder (``summary.json``, ``tables/*.csv``,
    ``tables/arm_geometry.json``, ``cases.sqlite``, ``study.yaml``); recomputes no design.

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
        written = []
        target = out.path / "report.pdf"
        if not (pdf and worker.active):
            text, _ = render_html(out)
            if html:
                written.append(atomic_write_text(out.path / "report.html", text))
            if pdf:
                atomic_write_bytes(target, render_pdf(text))
                written.append(target)
            return written
        if not _figures_after_layout():  # WeasyPrint < 70: the PDF waits for the figures
            text, _ = render_html(out)
            worker.submit(text, target)
            if html:
                written.append(atomic_write_text(out.path / "report.html", text))
            worker.result()
            written.append(target)
            return written
        doc, text, _ = _compose(out)
        with tempfile.TemporaryDirectory(prefix="hsarm-report-") as tmp:
            figures = _draw_figures_beside_the_layout(doc, text, target, Path(tmp), worker)
            text = fill_figures(text, figures)
            if html:
                written.append(atomic_write_text(out.path / "report.html", text))
            worker.result()
        written.append(target)
    return written


def _figures_after_layout() -> bool:
    """Whether WeasyPrint takes a URL fetcher's response with a file path (70 and later),
    whose image data it reads when it writes the PDF (:func:`lay_out_pdf`)."""
    try:
        from weasyprint.urls import URLFetcherResponse  # noqa: F401
    except ImportError:  # pragma: no cover - WeasyPrint < 70
        return False
    return True


def _draw_figures_beside_the_layout(
    doc: Doc, text: str, target: Path, tmp: Path, worker: Any
) -> dict[int, str]:
    """Send the PDF process the report with each figure a PNG file of ``tmp`` still to be
    drawn (it lays the document out meanwhile, :func:`lay_out_pdf`), draw the figures here
    into those files, and tell it to write the PDF. Returns the figures' data URIs.

    Should a figure come out of another size than the one laid out (it cannot, short of a
    Matplotlib change), the PDF process lays the report out again with the figures drawn.
    """
    pending = doc.take_figures()
    urls, sizes = {}, {}
    for fig, block in pending:
        path = tmp / f"figure-{block['number']}.png"
        path.touch()  # WeasyPrint reads a local image file's data only if it exists
        urls[block["number"]] = path.as_uri()
        sizes[path.as_uri()] = png_size(fig)
    worker.lay_out(fill_figures(text, urls), target, sizes)
    same_size = True
    with figure_style():
        for fig, block in pending:
            png = to_png(fig)
            same_size &= struct.unpack(">II", png[16:24]) == sizes[urls[block["number"]]]
            part = tmp / f"part-{block['number']}.png"
            part.write_bytes(png)
            os.replace(part, tmp / f"figure-{block['number']}.png")
            block["uri"] = png_data_uri(png)
    figures = doc.figure_sources()
    if same_size:
        worker.draw()
    else:  # pragma: no cover - Agg's canvas is the figure's size at its dpi
        worker.redo(fill_figures(text, figures))
    return figures
