"""reports: report.html and report.pdf built from an output folder alone.

The output folder comes from ``tests/fixtures/make_output.py`` (real computations with
hsarm_core and SciPy) until ``hsarm.runner.run_study`` writes real ones.
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import re
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pandas as pd
import pypdfium2 as pdfium
import pytest
from fixtures.make_output import STUDY_YAML, make_output_folder
from pypdf import PdfReader

from reports import SECTIONS, ReportInputError, build_report, fmt, load_output, render_html
from reports.sections_validation import drive_limits, motor_limits

# --- shared folders (built once per test session, also under pytest-xdist) -------------------


def _shared(tmp_path_factory: pytest.TempPathFactory, name: str, **kwargs) -> Path:
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent  # shared by the workers of this session
    folder = base / f"report_{name}"
    with open(base / f"report_{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (folder / "report.pdf").is_file():
            if folder.exists():
                shutil.rmtree(folder)
            make_output_folder(folder, **kwargs)
            build_report(folder)
    return folder


@pytest.fixture(scope="session")
def full(tmp_path_factory) -> Path:
    """An output folder with Pareto front, findings and validation, and its report."""
    return _shared(tmp_path_factory, "full")


@pytest.fixture(scope="session")
def bare(tmp_path_factory) -> Path:
    """A folder without validation and without Pareto fronts, and its report."""
    return _shared(tmp_path_factory, "bare", validation=False, pareto=False)


@pytest.fixture
def copy_of(tmp_path):
    def make(folder: Path) -> Path:
        dst = tmp_path / "out"
        shutil.copytree(folder, dst, ignore=shutil.ignore_patterns("report.*"))
        return dst

    return make


def _shown(summary: dict) -> list[tuple[str, str]]:
    """The sections a report of ``summary`` has: every one but the motion section, which
    only a summary with a ``motion`` block gets."""
    return [sec for sec in SECTIONS if sec[0] != "motion" or summary.get("motion")]


def _summary(folder: Path) -> dict:
    return json.loads((folder / "summary.json").read_text())


def _pdf_text(path: Path) -> list[str]:
    return [" ".join((p.extract_text() or "").split()) for p in PdfReader(path).pages]


# --- the PDF ------------------------------------------------------------------------------------


def test_pdf_has_the_section_headings_in_order(full):
    pages = _pdf_text(full / "report.pdf")
    text = " ".join(pages)
    assert len(pages) >= 10
    pos = -1
    for n, (_, title) in enumerate(_shown(_summary(full)), start=1):
        heading = f"{n} {title}"
        # the contents list on page 1 names every heading; the body has it again later
        body = " ".join(pages[1:])
        assert heading in body, heading
        at = text.find(heading, pos + 1)
        assert at > pos, f"{heading!r} out of order"
        pos = at
    assert "Key results" in pages[0] and "Contents" in pages[0]


def test_pdf_shows_the_numbers_of_the_summary(full):
    s = _summary(full)
    text = " ".join(_pdf_text(full / "report.pdf"))
    sel = s["selected"]
    obj = s["mechanisms"][sel]["objectives"]
    assert f"Selected mechanism: {sel}" in text
    n = len(pd.read_csv(full / "tables" / f"workspace_{sel}.csv").query("stage == 'optimised'"))
    assert f"Its decoupling: {fmt(obj['decoupling_max'])}" in text
    assert f"max over {n} workspace points" in text
    assert f"mechanisms.{sel}.objectives.decoupling_max" in text
    for key in ("isotropy_min", "mean_power"):
        assert fmt(obj[key]) in text, key
    init = s["mechanisms"][sel]["initial"]["objectives"]["decoupling_max"]
    assert fmt(init) in text
    val = s["validation"]
    assert fmt(val["accuracy_mm"]) in text and fmt(val["repeatability_mm"]) in text
    assert ("Validation passed" if val["passed"] else "Validation FAILED") in text
    n_fail = sum(not c["passed"] for c in val["checks"])
    assert text.count("FAIL ") + text.count("FAIL\n") >= n_fail
    m4 = s["mechanisms"][sel]["parameters"]["m4"]
    assert fmt(m4) in text  # a parameter (kg, shown as recorded)
    g4_mm = s["mechanisms"][sel]["parameters"]["g4"] * 1e3
    assert fmt(g4_mm) in text  # a length, converted to mm
    finding = s["findings"]["balanced_two_link"]
    assert fmt(finding["counterweight_mass_kg"]) in text
    assert "1.325" in text and "0.07" in text  # the source's accuracy / repeatability


def test_pdf_page_one_and_a_figure_page_are_not_blank(full, tmp_path):
    pages = _pdf_text(full / "report.pdf")
    fig_page = next(i for i, t in enumerate(pages) if "Figure 1." in t)
    doc = pdfium.PdfDocument(str(full / "report.pdf"))
    shown = {}
    for i in (0, fig_page):
        img = doc[i].render(scale=1.2).to_pil().convert("RGB")
        out = tmp_path / f"report_page{i + 1}.png"
        img.save(out)  # for a human to look at: pytest's tmp dir
        shown[i] = np.asarray(img).astype(float)
    doc.close()
    for i, a in shown.items():
        ink = (a.min(axis=2) < 200).mean()
        assert ink > 0.01, f"page {i + 1}: only {ink:.2%} of the pixels are not white"
    a = shown[fig_page]
    sat = a.max(axis=2) - a.min(axis=2)
    assert (sat > 60).mean() > 0.02, "the figure page has almost no coloured pixels"
    h = a.shape[0]
    band = a[int(0.15 * h) : int(0.55 * h)]  # the first figure sits below the heading
    assert band.std(axis=(0, 1)).max() > 30, "no colour variance where the figure is"


# --- the HTML -----------------------------------------------------------------------------------


class _Refs(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.refs: list[tuple[str, str, str]] = []
        self.ids: set[str] = set()
        self.tags: set[str] = set()
        self.scripts: list[tuple[str | None, bool]] = []

    def handle_starttag(self, tag, attrs):
        self.tags.add(tag)
        if tag == "script":
            a = dict(attrs)
            self.scripts.append((a.get("type"), "src" in a))
        for k, v in attrs:
            if k == "id" and v:
                self.ids.add(v)
            if k in ("src", "href", "srcset", "data", "poster", "action") and v is not None:
                self.refs.append((tag, k, v))


def test_html_has_no_broken_references(full):
    text = (full / "report.html").read_text(encoding="utf-8")
    p = _Refs()
    p.feed(text)
    assert "link" not in p.tags and "iframe" not in p.tags
    # the one script is the arm view's, inline (no src), with its inline data
    assert p.scripts == [("application/json", False), (None, False)], p.scripts
    known = {"html", "head", "meta", "title", "style", "body", "header", "main", "nav", "section"}
    known |= {"script"}
    known |= {"h1", "h2", "h3", "p", "b", "code", "span", "div", "ul", "ol", "li", "a", "figure"}
    known |= {"img", "figcaption", "table", "thead", "tbody", "tr", "th", "td"}
    known |= {"colgroup", "col", "wbr"}  # computed column widths; breaks after "_" of a name
    assert p.tags <= known, f"unexpected tags (unescaped text?): {sorted(p.tags - known)}"
    imgs = [v for t, k, v in p.refs if t == "img"]
    assert len(imgs) >= 10
    for tag, attr, v in p.refs:
        if v.startswith("data:"):
            head, _, payload = v.partition(",")
            assert head == "data:image/png;base64", head
            assert base64.b64decode(payload)[:8] == b"\x89PNG\r\n\x1a\n"
        elif v.startswith("#"):
            assert v[1:] in p.ids, f"<{tag} {attr}={v!r}>: no element with that id"
        else:
            assert v.startswith(("http://", "https://")), (
                f"<{tag} {attr}={v!r}>: not self-contained"
            )
    for sid, _ in _shown(_summary(full)):
        assert sid in p.ids
    assert "url(" not in text.split("</style>")[0].split("<style>")[1]  # no external CSS resources


def test_html_escapes_text_from_the_output_folder(bare, copy_of):
    folder = copy_of(bare)
    s = _summary(folder)
    s["study"]["description"] = "<script>alert('x')</script> & more"
    (folder / "summary.json").write_text(json.dumps(s))
    (path,) = build_report(folder, pdf=False)
    text = path.read_text()
    assert "<script>" not in text
    assert "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; more" in text


# --- the contract: what is read, what is written -----------------------------------------------


def test_build_report_writes_the_files_asked_for_atomically(bare, copy_of):
    folder = copy_of(bare)
    assert build_report(folder, html=True, pdf=False) == [folder / "report.html"]
    assert not (folder / "report.pdf").exists()
    assert build_report(folder, html=False, pdf=True) == [folder / "report.pdf"]
    assert (folder / "report.pdf").read_bytes()[:5] == b"%PDF-"
    assert not list(folder.glob(".report.*")), "a temporary file was left behind"


def test_numbers_come_from_the_folder_and_disagreements_show(bare, copy_of):
    folder = copy_of(bare)
    s = _summary(folder)
    sel = s["selected"]
    s["mechanisms"][sel]["objectives"]["decoupling_max"] = 0.123456
    (folder / "summary.json").write_text(json.dumps(s))
    text, stats = render_html(load_output(folder))
    assert "0.1235" in text  # the summary's value is what is shown ...
    assert ">differs<" in text  # ... and its disagreement with the table is flagged
    assert stats["figures"] >= 6  # the equal power maps are one figure


def _unit_cells(text: str, name: str) -> list[str]:
    """The unit cell of every table row that starts with the parameter ``name``."""
    cell = rf'<td>(?:<code class="id">)?{name}(?:</code>)?</td>'
    return re.findall(rf"<tr>\s*{cell}\s*<td[^>]*>(.*?)</td>", text)


def test_parameter_units_come_from_the_summary_metadata(bare, copy_of):
    """A parameter declared an inertia is shown in kg m², whatever its first letter."""
    folder = copy_of(bare)
    s = _summary(folder)
    assert s["metadata"]["parameters"]["m4"] == {"quantity": "mass", "unit": "kg"}
    text, _ = render_html(load_output(folder))
    assert _unit_cells(text, "m4") == ["kg"]
    s["metadata"]["parameters"]["m4"] = {"quantity": "inertia", "unit": "kg m^2"}
    (folder / "summary.json").write_text(json.dumps(s))
    text, _ = render_html(load_output(folder))
    assert _unit_cells(text, "m4") == ["kg m²"]


def test_reports_never_imports_design(bare):
    code = (
        "import sys; from reports import load_output, render_html; "
        f"render_html(load_output({str(bare)!r})); "
        "bad = sorted(m for m in sys.modules if m == 'design' or m.startswith('design.')); "
        "assert not bad, bad"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd="/")
    assert r.returncode == 0, r.stderr


def test_absent_data_is_said_in_one_line(bare):
    text = (bare / "report.html").read_text(encoding="utf-8")
    s = _summary(bare)
    assert s["validation"] is None and s["pareto"] == []
    assert "Validation was not run for this study (summary.json validation is null)." in text
    assert "The study computed no Pareto fronts (summary.json pareto is empty)." in text
    pages = " ".join(_pdf_text(bare / "report.pdf"))
    assert "Validation: not run" in pages
    for n, (_, title) in enumerate(_shown(s), start=1):
        assert f"{n} {title}" in pages


def test_missing_cases_database_is_said(bare, copy_of):
    folder = copy_of(bare)
    (folder / "cases.sqlite").unlink()
    text, _ = render_html(load_output(folder))
    assert "No cases.sqlite in the output folder" in text


# --- errors: one line naming the file and key ---------------------------------------------------


def _one_line(exc: pytest.ExceptionInfo) -> str:
    msg = str(exc.value)
    assert "\n" not in msg
    assert isinstance(exc.value, ValueError)
    return msg


def test_missing_summary_names_the_file(full, copy_of):
    folder = copy_of(full)
    (folder / "summary.json").unlink()
    with pytest.raises(ReportInputError) as exc:
        build_report(folder)
    assert _one_line(exc).startswith("summary.json: file missing")
    assert not (folder / "report.html").exists()


def test_malformed_summary_names_the_file_and_position(full, copy_of):
    folder = copy_of(full)
    (folder / "summary.json").write_text('{"study": {"name": "x"},\n "selected": }')
    with pytest.raises(
        ReportInputError, match=r"^summary\.json: not valid JSON \(line 2 column"
    ) as exc:
        build_report(folder)
    _one_line(exc)


@pytest.mark.parametrize(
    ("path", "message"),
    [
        (("mechanisms",), "summary.json: missing key 'mechanisms'"),
        (("study", "name"), "summary.json: missing key 'study.name'"),
        (
            ("mechanisms", "five_bar", "objectives"),
            "summary.json: missing key 'mechanisms.five_bar.objectives'",
        ),
        (("validation", "checks"), "summary.json: missing key 'validation.checks'"),
    ],
)
def test_summary_without_a_key_names_the_key(full, copy_of, path, message):
    folder = copy_of(full)
    s = _summary(folder)
    d = s
    for k in path[:-1]:
        d = d[k]
    del d[path[-1]]
    (folder / "summary.json").write_text(json.dumps(s))
    with pytest.raises(ReportInputError) as exc:
        build_report(folder, pdf=False)
    assert _one_line(exc) == message


def test_table_without_a_column_names_the_table_and_column(full, copy_of):
    folder = copy_of(full)
    p = folder / "tables" / "workspace_five_bar.csv"
    pd.read_csv(p).drop(columns=["C12_kg"]).to_csv(p, index=False)
    with pytest.raises(ReportInputError) as exc:
        build_report(folder, pdf=False)
    msg = _one_line(exc)
    assert msg.startswith("tables/workspace_five_bar.csv: missing column 'C12_kg'")


def test_a_table_the_summary_names_must_exist(full, copy_of):
    folder = copy_of(full)
    name = _summary(folder)["validation"]["traces"]["fast"]
    (folder / "tables" / name).unlink()
    with pytest.raises(ReportInputError) as exc:
        build_report(folder, pdf=False)
    assert _one_line(exc).startswith(f"tables/{name}: file missing")


def test_missing_folder():
    with pytest.raises(ReportInputError, match="output folder not found"):
        build_report("/nonexistent/hsarm/run")


# --- helpers ------------------------------------------------------------------------------------


def test_fmt():
    assert [fmt(v) for v in (0.05412345, 1e4, 123456.0, 2.6e-16, None, True, 7, float("nan"))] == [
        "0.05412", "10000", "123500", "2.6e-16", "–", "yes", "7", "n/a",
    ]  # fmt: skip


def test_envelope_limits_come_from_the_checks():
    checks = [
        {"name": "motor_peak_torque", "joint": 2, "value": 1, "limit": 4.06, "unit": "N m", "passed": True},
        {"name": "motor_continuous_torque", "joint": 2, "value": 1, "limit": 0.96, "unit": "N m", "passed": True},
        {"name": "motor_max_speed", "joint": 2, "value": 1, "limit": 1047.0, "unit": "rad/s", "passed": True},
        {"name": "drive_momentary_peak_torque", "joint": 2, "value": 1, "limit": 284, "unit": "N m", "passed": True},
        {"name": "drive_repeated_peak_torque", "joint": 2, "value": 1, "limit": 157, "unit": "N m", "passed": True},
        {"name": "drive_max_input_speed", "joint": 2, "value": 1, "limit": 586.4, "unit": "rad/s", "passed": True},
        {"name": "drive_average_input_speed", "joint": 2, "value": 1, "limit": 366.5, "unit": "rad/s", "passed": True},
        {"name": "motor_peak_torque", "joint": 3, "value": 1, "limit": 9.0, "unit": "N m", "passed": True},
    ]  # fmt: skip
    m = {lim.label: (lim.value, lim.kind) for lim in motor_limits(checks, 2)}
    assert m == {
        "peak torque": (4.06, "torque"),
        "continuous torque": (0.96, "torque"),
        "max speed": (1047.0, "speed"),
    }
    d = {lim.label: (lim.value, lim.kind) for lim in drive_limits(checks, 2)}
    assert d == {
        "momentary peak torque": (284.0, "torque"),
        "repeated peak torque": (157.0, "torque"),
        "max input speed": (586.4, "speed"),
        "average input speed limit": (366.5, "speed"),
    }


def test_the_fixture_study_is_a_valid_study_file():
    study = pytest.importorskip("hsarm.study")
    res = study.parse_study(STUDY_YAML, "fixture")
    spec = res[0] if isinstance(res, tuple) else res  # (spec, lines) in newer versions
    assert set(spec.mechanisms) == {"five_bar", "two_link"}


def test_a_minimal_summary_still_gives_every_section(tmp_path):
    """Only the required keys: every section is there, absent data said in one line each."""
    summary = {
        "study": {"name": "tiny"},
        "selected": "a",
        "selection": {},
        "mechanisms": {"a": {"success": True, "objectives": {"decoupling_max": 0.1}}},
    }
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    (path,) = build_report(tmp_path, pdf=False)
    text = path.read_text()
    for n, (sid, title) in enumerate(_shown(summary), start=1):
        assert f'id="{sid}"' in text and f"{n} {title}" in text
    assert 'id="motion"' not in text  # no motion block: no motion section, no error
    notes = [line for line in text.splitlines() if 'class="note"' in line]
    assert len(notes) >= 8
    assert all(line.strip().endswith("</p>") for line in notes)  # one line each
    assert "no tables/workspace_a.csv in the output folder" in text
    assert "study.yaml is missing from the output folder" in text


# --- one test per class of layout defect (issue 9) ----------------------------------------------


def _identifiers(summary: dict) -> set[str]:
    """Program names the report prints in its tables: mechanisms, parts, statuses, moves,
    checks, table files (those that :func:`reports.doc.is_identifier` recognises)."""
    from reports.doc import is_identifier

    names: set[str] = set(summary["mechanisms"])
    for e in summary["mechanisms"].values():
        names.add(str(e.get("status", "")))
    for h in summary.get("hardware") or []:
        for k in ("motor", "harmonic_drive", "sensor", "amplifier", "dac"):
            v = h.get(k)
            names.add(str(v.get("name")) if isinstance(v, dict) else str(v))
    val = summary.get("validation") or {}
    names |= {str(c.get("name")) for c in val.get("checks") or []}
    names |= {str(m.get("name")) for m in val.get("per_move") or []}
    names |= set(summary.get("tables") or {})
    return {n for n in names if is_identifier(n) and len(n) > 3}


def _page_lines(path: Path) -> list[str]:
    doc = pdfium.PdfDocument(str(path))
    try:
        return [doc[i].get_textpage().get_text_bounded() for i in range(len(doc))]
    finally:
        doc.close()


def test_no_word_is_broken_inside_a_token(full):
    """(a) A program name from summary.json that wraps in the PDF wraps only after one of its
    ``_ . :`` (never "hd_csf_25_10/0" or "test_poin/t"), and every such table cell carries the
    class whose CSS forbids breaking inside a word."""
    names = _identifiers(_summary(full))
    assert {"five_bar", "Solve_Succeeded"} & names
    broken = []
    for page, text in enumerate(_page_lines(full / "report.pdf"), start=1):
        for name in names:
            pattern = "(-?\\s*\\n\\s*)?".join(re.escape(ch) for ch in name)
            for m in re.finditer(pattern, text):
                for g in re.finditer(r"-?\s*\n\s*", m.group(0)):
                    before = m.group(0)[: g.start()]
                    if before and before[-1] not in "_.:":
                        broken.append(f"page {page}: {m.group(0)!r}")
    assert not broken, broken
    text = (full / "report.html").read_text(encoding="utf-8")
    css = text.split("<style>")[1].split("</style>")[0]
    assert "anywhere" not in css and "break-all" not in css
    assert re.search(r"table\.data td\.id \{[^}]*overflow-wrap: normal", css)
    assert re.search(r"table\.data td \{[^}]*hyphens: none", css)
    for cell in re.findall(r"<td([^>]*)>([^<]*(?:<wbr>[^<]*)+)</td>", text):
        assert 'class="id"' in cell[0], cell


def _text_boxes(path: Path) -> list[tuple[int, str, tuple[float, float, float, float]]]:
    """``(page, text, (left, bottom, right, top))`` of every text segment of the PDF [pt]."""
    doc = pdfium.PdfDocument(str(path))
    out = []
    try:
        for i in range(len(doc)):
            tp = doc[i].get_textpage()
            for k in range(tp.count_rects()):
                box = tp.get_rect(k)
                out.append((i + 1, tp.get_text_bounded(*box).strip(), box))
    finally:
        doc.close()
    return out


def test_no_text_outside_its_box(full):
    """(b) Every piece of text lies inside the page's text width (15 mm margins, a point of
    slack) and on the page, and no two pieces of text overlap (a header running into its
    neighbour, an offset text on a title)."""
    width, height, margin = 595.28, 841.89, 15 / 25.4 * 72
    boxes = _text_boxes(full / "report.pdf")
    assert len(boxes) > 100
    for page, text, (x0, y0, x1, y1) in boxes:
        assert x0 >= margin - 1.5 and x1 <= width - margin + 1.5, (
            f"page {page}: {text!r} at x = {x0:.1f}..{x1:.1f} pt is outside the text width"
        )
        assert y0 >= 0 and y1 <= height, f"page {page}: {text!r} is off the page"
    by_page: dict[int, list] = {}
    for page, text, box in boxes:
        by_page.setdefault(page, []).append((text, box))
    for page, items in by_page.items():
        for i, (ta, a) in enumerate(items):
            for tb, b in items[i + 1 :]:
                w = min(a[2], b[2]) - max(a[0], b[0])
                h = min(a[3], b[3]) - max(a[1], b[1])
                if w > 0.5 and h > 0.5:
                    small = min((a[2] - a[0]) * (a[3] - a[1]), (b[2] - b[0]) * (b[3] - b[1]))
                    assert w * h < 0.2 * small, f"page {page}: {ta!r} overlaps {tb!r}"


def test_no_figure_text_outside_the_figure(full, monkeypatch):
    """(b) in the figures: every label, title and tick label of every figure of the report
    lies inside the figure, and no title is overlapped by another text (a colour bar's
    offset text, a neighbour's label)."""
    import matplotlib.text

    import reports.render as render

    seen = []

    def check(figs):
        for fig in figs:
            fig.canvas.draw()
            r = fig.canvas.get_renderer()
            box = fig.get_tightbbox(r)  # what is drawn: labels, titles, tick labels [in]
            w, h = fig.get_size_inches()
            assert box.x0 >= -0.01 and box.y0 >= -0.01, f"text cut at the left/bottom: {box}"
            assert box.x1 <= w + 0.01 and box.y1 <= h + 0.01, f"text cut at the right/top: {box}"
            ticks = set()
            for ax in fig.axes:
                for axis in (ax.xaxis, ax.yaxis):
                    ticks |= {id(t) for t in axis.get_ticklabels(which="both")}
            texts = [
                t
                for t in fig.findobj(matplotlib.text.Text)
                if t.get_visible() and t.get_text().strip() and id(t) not in ticks
            ]
            for ax in fig.axes:
                title = ax.title
                if not title.get_text():
                    continue
                a = title.get_window_extent(r)
                for t in texts:
                    if t is title:
                        continue
                    b = t.get_window_extent(r)
                    ov = min(a.x1, b.x1) - max(a.x0, b.x0), min(a.y1, b.y1) - max(a.y0, b.y0)
                    assert not (ov[0] > 1 and ov[1] > 1), (
                        f"{t.get_text()!r} overlaps the title {title.get_text()!r}"
                    )
            seen.append(fig)
        return ["data:image/png;base64,"] * len(figs)

    monkeypatch.setattr(render, "render_pngs", check)
    render_html(load_output(full))
    assert len(seen) >= 6


class _Tables(HTMLParser):
    """Every table of an HTML text as rows of cell texts (header row first)."""

    def __init__(self) -> None:
        super().__init__()
        self.tables: list[list[list[str]]] = []
        self._cell: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.tables.append([])
        elif tag == "tr" and self.tables:
            self.tables[-1].append([])
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self.tables[-1][-1].append("".join(self._cell).strip())
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


@pytest.mark.parametrize("which", ["full", "bare"])
def test_no_column_is_empty_throughout(which, request):
    """(c) No table has a column without a value in any row (nothing or an en dash)."""
    folder = request.getfixturevalue(which)
    p = _Tables()
    p.feed((folder / "report.html").read_text(encoding="utf-8"))
    assert p.tables
    for table in p.tables:
        head, *rows = table
        for i, name in enumerate(head):
            values = [r[i] for r in rows if i < len(r)]
            assert any(v not in ("", "–") for v in values), f"column {name!r} is empty: {head}"


def test_a_column_empty_throughout_is_dropped_and_said():
    from reports.doc import Doc

    block = Doc().table([("a", None), ("after", "per row")], [("x", ""), ("y", None)], "Cap.")
    assert [c["name"] for c in block["columns"]] == ["a"]
    assert "“after” omitted" in str(block["caption"])


def test_parameters_are_set_apart_and_units_spelt_once(full):
    """``l2`` and ``I2`` in the identifier font wherever a parameter is named; ``kg m²``,
    never ``kg m^2``."""
    text = (full / "report.html").read_text(encoding="utf-8")
    body = text.split("</style>")[1]
    assert "^2" not in body and "sqrt(" not in body
    assert re.search(r'<code class="id">I2</code>', body) or re.search(
        r'<code class="id">m4</code>', body
    )
    # a parameter's cell is never bare text in the body font
    assert not re.search(r"<td>(?:[lImg]\d+p?|m_tip)</td>", body)
    assert not re.search(r"[;:] [lI]\d = ", body)  # nor in the sentences of fixed parameters


def test_the_executor_comes_from_run_json(bare, copy_of):
    folder = copy_of(bare)
    (folder / "run.json").write_text(json.dumps({"executor": "local"}))
    s = _summary(folder)
    s["study"].pop("executor", None)
    (folder / "summary.json").write_text(json.dumps(s))
    text, _ = render_html(load_output(folder))
    assert re.search(r"<td>executor</td>\s*<td>local</td>", text)


def test_identical_maps_are_shown_once(full):
    from reports.sections_design import _equal_maps

    out = load_output(full)
    ws = {m: out.table(f"workspace_{m}.csv") for m in out.summary["mechanisms"]
          if out.has_table(f"workspace_{m}.csv")}  # fmt: skip
    one = next(iter(ws.values()))
    same = _equal_maps({"a": one, "b": one.copy()}, "power_A_W_per_N2")
    assert same is not None and same[0] == 0.0
    other = one.copy()
    other["power_A_W_per_N2"] *= 1.01
    assert _equal_maps({"a": one, "b": other}, "power_A_W_per_N2") is None


def test_the_report_s_own_unit_factors_are_pint_s():
    import hsarm_core.units as pint_units
    from reports.units import DISPLAY_FACTORS

    for (a, b), f in DISPLAY_FACTORS.items():
        assert f == pytest.approx(pint_units.factor(a, b), rel=1e-12), (a, b)


def test_figures_and_pdf_made_in_worker_processes_are_the_same(bare, copy_of, monkeypatch):
    """The forked figure worker and PDF process (used when a core is free) give what one
    process gives."""
    from matplotlib.figure import Figure

    from reports.render import render_pngs

    def figures():
        out = []
        for k in range(7):
            fig = Figure(figsize=(2, 1.5))
            fig.subplots().plot([0, 1, 2], [0, k, 2 * k])
            out.append(fig)
        return out

    monkeypatch.setenv("HSARM_REPORT_WORKERS", "1")
    one = render_pngs(figures())
    monkeypatch.setenv("HSARM_REPORT_WORKERS", "2")
    assert render_pngs(figures()) == one
    folder = copy_of(bare)
    _, pdf_path = build_report(folder)
    assert pdf_path.read_bytes()[:5] == b"%PDF-" and len(PdfReader(pdf_path).pages) >= 5
    (folder / "summary.json").write_text("{}")
    with pytest.raises(ReportInputError, match=r"summary\.json"):
        build_report(folder)


def test_the_pdf_copy_leaves_out_only_the_rows_print_hides():
    from reports.build import print_html

    text = (
        '<table><tr class="id screen-only"><td>a</td></tr>\n<tr class="pass"><td>b</td></tr>'
        '<tr class="screen-only"><td>c</td></tr></table>'
    )
    assert print_html(text) == '<table><tr class="pass"><td>b</td></tr></table>'


def test_the_motion_section_appears_with_a_motion_block(tmp_path):
    """A summary with a real ``motion`` block (the standard cycle timed by the motion
    phase's own code on the thesis arm and hardware) gets the motion section, after
    validation, with its figures and the cycle-time table; numbers from the summary."""
    from hsarm.motion import cycle_summary
    from hsarm.resolve import prepare_study
    from hsarm.study import CycleSpec, MotionSpec
    from hsarm_core import load_arm

    hardware = prepare_study(Path(__file__).parents[1] / "studies" / "thesis.yaml").hardware
    spec = MotionSpec(
        cycle=CycleSpec(start_m=(0.40, -0.1525, -0.10), direction=(0.0, 1.0, 0.0)), n_grid=30
    )
    block, trace = cycle_summary(load_arm("thesis"), hardware, spec)
    assert block["error"] is None and trace is not None
    (tmp_path / "tables").mkdir()
    trace.to_csv(tmp_path / "tables" / "motion_cycle.csv", index=False)
    summary = {
        "study": {"name": "tiny"},
        "selected": "a",
        "selection": {},
        "mechanisms": {"a": {"success": True, "objectives": {"decoupling_max": 0.1}}},
        "motion": block | {"table": "motion_cycle.csv"},
    }
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    (path,) = build_report(tmp_path, pdf=False)
    text = path.read_text()
    for n, (sid, title) in enumerate(_shown(summary), start=1):
        assert f'id="{sid}"' in text and f"{n} {title}" in text
    section = text[text.index('id="motion"') : text.index('id="diagnostics"')]
    assert section.count("<img") == 4  # tool path, speeds, path speed, winding temperature
    assert fmt(block["cycle_time_s"]) in section
    assert fmt(block["sustained_cycle_time_s"]) in section
    assert "Table 6.1" in section and "motor_current" in section


def _page_pixels(path: Path) -> list[np.ndarray]:
    doc = pdfium.PdfDocument(str(path))
    try:
        return [
            np.asarray(doc[i].render(scale=0.8).to_pil().convert("RGB")) for i in range(len(doc))
        ]
    finally:
        doc.close()


def test_the_pdf_laid_out_before_its_figures_are_drawn_is_the_one_process_pdf(
    bare, copy_of, monkeypatch
):
    """The PDF process lays the report out while the figures are drawn (stand-in images of
    their size, the figure files read when the PDF is written): its pages are pixel for
    pixel those of the PDF made in one process, with no stand-in (magenta) left, and
    report.html is the same byte for byte, also when built twice. Both PDFs are those of
    WeasyPrint's own user-agent stylesheet."""
    folder = copy_of(bare)
    monkeypatch.setenv("HSARM_REPORT_WORKERS", "1")
    build_report(folder)
    html, a = (folder / "report.html").read_bytes(), _page_pixels(folder / "report.pdf")
    monkeypatch.setenv("HSARM_REPORT_WORKERS", "2")
    build_report(folder)
    assert (folder / "report.html").read_bytes() == html
    b = _page_pixels(folder / "report.pdf")
    build_report(folder, pdf=False)
    assert (folder / "report.html").read_bytes() == html
    # the lean user-agent stylesheet (reports.build._report_html_class) changes no pixel
    from weasyprint import HTML

    from reports.build import _report_html_class, _url_fetcher, print_html

    assert _report_html_class() is not HTML  # this WeasyPrint's stylesheet is as expected
    plain = HTML(string=print_html(html.decode()), url_fetcher=_url_fetcher(), base_url=None)
    (folder / "plain.pdf").write_bytes(plain.write_pdf())
    c = _page_pixels(folder / "plain.pdf")
    assert len(c) == len(a) and all(np.array_equal(x, z) for x, z in zip(a, c, strict=True))
    assert len(a) == len(b)
    for i, (x, y) in enumerate(zip(a, b, strict=True), start=1):
        assert x.shape == y.shape and np.array_equal(x, y), f"page {i} differs"
        magenta = (x[..., 0] > 240) & (x[..., 1] < 15) & (x[..., 2] > 240)
        assert magenta.sum() < 50, f"page {i} shows a stand-in image"


def test_fonttools_drops_the_dropped_tables_first_with_the_same_subset():
    """reports.render.drop_tables_before_subsetting changes how fast fontTools subsets a
    font, not the subset: every table comes out byte for byte the same."""
    import io

    import matplotlib.font_manager
    from fontTools import subset
    from fontTools.ttLib import TTFont

    from reports.render import drop_tables_before_subsetting

    path = matplotlib.font_manager.findfont("DejaVu Sans")
    data = Path(path).read_bytes()

    def subset_tables(method) -> dict[str, bytes]:
        options = subset.Options(retain_gids=True, passthrough_tables=True, hinting=False)
        options.drop_tables += ["GSUB", "GPOS", "SVG"]
        options.recalc_timestamp = False
        sub = subset.Subsetter(options)
        sub.populate(unicodes=[ord(c) for c in "hsarm report 0.786 N m [kg m²] θ"])
        font = TTFont(io.BytesIO(data), recalcTimestamp=False)
        method(sub, font)
        out = io.BytesIO()
        font.save(out)
        saved = TTFont(io.BytesIO(out.getvalue()))
        return {t: saved.reader[t] for t in saved.reader.keys()}

    drop_tables_before_subsetting()  # once per process: a report may have been built
    faster = subset.Subsetter.subset
    assert getattr(faster, "_hsarm_drops_first", False)
    original = faster.__wrapped__
    before, after = subset_tables(original), subset_tables(faster)
    assert "GPOS" not in after and "GSUB" not in after
    assert before == after


def test_a_front_the_run_could_not_compute_is_said(full, copy_of):
    """A Pareto entry without a table (its optimum failed) is reported with its error."""
    folder = copy_of(full)
    s = _summary(folder)
    s["pareto"] = [
        {
            **s["pareto"][0],
            "table": None,
            "points": 0,
            "error": "x_to: optimum: five_bar has no optimum",
        }
    ]
    (folder / "summary.json").write_text(json.dumps(s))
    text, _ = render_html(load_output(folder))
    assert "Not computed: x_to: optimum: five_bar has no optimum." in text
