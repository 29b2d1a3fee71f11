"""The document model the template renders: sections of blocks, numbered figures and tables.

Text that is not ours (names and sentences from the output folder) is escaped: blocks hold
:class:`markupsafe.Markup` built with :func:`html`, which escapes its arguments, and the
Jinja2 environment autoescapes everything else.
"""

from __future__ import annotations

import html as _html
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from markupsafe import Markup, escape

from .units import fmt

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "Cell",
    "Doc",
    "Section",
    "column_widths",
    "figure_token",
    "fill_figures",
    "html",
    "ident",
    "is_identifier",
]

#: A token that is a name of the program (``hd_csf_25_100``, ``Solve_Succeeded``,
#: ``iso9283.AP_mm``, ``design:start:five_bar``): no spaces, and an underscore, dot or colon
#: joining word characters. Such a token is never broken inside a word; it may break after
#: an underscore, dot or colon (``<wbr>``).
_IDENTIFIER = re.compile(r"^(?=.*[_:])[A-Za-z0-9][A-Za-z0-9_.:\-]*$")
#: Rows of a table the PDF shows; the HTML shows every row (WeasyPrint's layout time grows
#: with the text, and a long table is better read on screen or from its CSV).
PRINT_MAX_ROWS = 24
#: What a figure's ``src`` holds until its image is rendered (:func:`fill_figures`).
_FIGURE_TOKEN = "hsarm-figure-{}"
_FIGURE_SRC = re.compile(r'src="hsarm-figure-(\d+)"')
#: The empty cell: nothing, or the en dash that stands for "no value".
_EMPTY = ("", "–")


def figure_token(number: int) -> str:
    """The stand-in for figure ``number``'s image in the template's output."""
    return _FIGURE_TOKEN.format(number)


def fill_figures(text: str, sources: Mapping[int, str]) -> str:
    """``text`` (the template's output) with figure n's ``src`` set to ``sources[n]`` (a
    data URI for report.html, a file URL for the PDF's layout)."""
    return _FIGURE_SRC.sub(lambda m: f'src="{sources[int(m.group(1))]}"', text)


def is_identifier(text: str) -> bool:
    """Whether ``text`` is one program name (see :data:`_IDENTIFIER`)."""
    return bool(_IDENTIFIER.match(text))


def _breakable(text: str) -> Markup:
    """``text`` escaped, with a break opportunity after each ``_``, ``.`` and ``:``."""
    return Markup(re.sub(r"([_.:])(?=.)", r"\1<wbr>", str(escape(text))))


def ident(name: str) -> Markup:
    """A parameter or variable name (``l2``, ``I2``, ``m_tip``) in the report's identifier
    font (monospaced: ``l`` and ``I`` differ), never broken inside."""
    return Markup('<code class="id">{}</code>').format(_breakable(name))


def html(template: str, *args: Any, **kwargs: Any) -> Markup:
    """``Markup(template).format(...)``: the template is trusted, the arguments are escaped."""
    return Markup(template).format(*args, **kwargs)


def _trusted(text: str | Markup) -> Markup:
    """Captions are our own text: a plain string is taken as trusted markup. Captions that
    carry data from the output folder must be built with :func:`html`."""
    return text if isinstance(text, Markup) else Markup(text)


@dataclass(frozen=True, slots=True)
class Cell:
    """A table cell: text (already formatted) and an optional CSS class."""

    text: str | Markup
    cls: str = ""


@dataclass
class Section:
    """A numbered section with a stable id (its anchor) and title."""

    id: str
    number: int
    title: str
    blocks: list[dict[str, Any]] = field(default_factory=list)

    @property
    def heading(self) -> str:
        return f"{self.number} {self.title}"

    def p(self, text: str | Markup) -> None:
        self.blocks.append({"kind": "p", "html": text})

    def note(self, text: str | Markup) -> None:
        """A one-line statement that data are absent (instead of a figure or table)."""
        self.blocks.append({"kind": "note", "html": text})

    def warning(self, text: str | Markup) -> None:
        self.blocks.append({"kind": "warning", "html": text})

    def h3(self, text: str) -> None:
        self.blocks.append({"kind": "h3", "text": text})

    def items(self, items: Iterable[str | Markup]) -> None:
        self.blocks.append({"kind": "list", "items": list(items)})

    def add(self, block: dict[str, Any]) -> None:
        self.blocks.append(block)


class Doc:
    """Numbers figures and tables in order of appearance and renders figures once."""

    def __init__(self) -> None:
        self.sections: list[Section] = []
        self.n_figures = 0
        self.n_tables = 0
        self._pending: list[tuple[Figure, dict[str, Any]]] = []
        self._figures: list[dict[str, Any]] = []

    def section(self, id: str, title: str) -> Section:
        s = Section(id=id, number=len(self.sections) + 1, title=title)
        self.sections.append(s)
        return s

    def figure(self, fig: Figure, caption: str | Markup, *, alt: str) -> dict[str, Any]:
        """A numbered figure block; the figure is rendered to a PNG later, with all the
        others (:meth:`render_figures`); until then the block's ``uri`` is a stand-in
        (:func:`figure_token`) that :func:`fill_figures` replaces.

        ``caption`` is trusted text or :class:`Markup` (see :func:`html`).
        """
        self.n_figures += 1
        width_in = float(fig.get_size_inches()[0])
        block = {
            "kind": "figure",
            "id": f"fig-{self.n_figures}",
            "number": self.n_figures,
            "width_in": round(width_in, 2),
            "uri": figure_token(self.n_figures),
            "caption": _trusted(caption),
            "alt": alt,
        }
        self._pending.append((fig, block))
        self._figures.append(block)
        return block

    def take_figures(self) -> list[tuple[Figure, dict[str, Any]]]:
        """The figures not rendered yet with their blocks, in order; the document forgets
        them (the caller renders them and sets each block's ``uri``)."""
        pending, self._pending = self._pending, []
        return pending

    def render_figures(self) -> None:
        """Render every figure made so far to its PNG data URI, once, for HTML and PDF alike
        (:func:`reports.render.render_pngs`: in two processes when there are many), into
        each block's ``uri``."""
        from .render import render_pngs

        pending = self.take_figures()
        for (_, block), uri in zip(pending, render_pngs([f for f, _ in pending]), strict=True):
            block["uri"] = uri

    def figure_sources(self) -> dict[int, str]:
        """``{figure number: its block's uri}`` of every figure (for :func:`fill_figures`)."""
        return {b["number"]: b["uri"] for b in self._figures}

    def table(
        self,
        columns: Sequence[tuple[str, str | None]],
        rows: Iterable[Sequence[Any]],
        caption: str | Markup,
        *,
        row_classes: Sequence[str] | None = None,
        compact: bool = False,
        numeric: Sequence[bool] | None = None,
        css_class: str = "",
    ) -> dict[str, Any]:
        """A numbered table block.

        ``columns`` are ``(name, unit)``; a unit of None marks a text column (names,
        verdicts), shown without brackets. Cells that are not :class:`Cell` or text are
        formatted by :func:`reports.units.fmt`; a text cell that is a program name
        (:func:`is_identifier`) may break only after its ``_``, ``.`` or ``:``. A column
        empty in every row (nothing or an en dash) is dropped and the caption says so.
        Column widths are computed here (:func:`column_widths`) so that the PDF lays the
        table out once (``table-layout: fixed``). ``caption`` is trusted text or
        :class:`Markup` (see :func:`html`).
        """
        self.n_tables += 1
        body = []
        for r in rows:
            cells = []
            for v in r:
                if isinstance(v, Cell):
                    cells.append(v)
                elif isinstance(v, Markup):
                    cells.append(Cell(v))
                elif isinstance(v, str):
                    cells.append(Cell(_breakable(v), "id") if is_identifier(v) else Cell(escape(v)))

                else:
                    cells.append(Cell(fmt(v), "num"))
            body.append(cells)
        head = [
            {"name": n, "unit": u, "num": (numeric[i] if numeric else u is not None)}
            for i, (n, u) in enumerate(columns)
        ]
        empty = [
            i
            for i in range(len(head))
            if body and all(i >= len(r) or _plain(r[i].text).strip() in _EMPTY for r in body)
        ]
        if empty and len(empty) < len(head):
            names = ", ".join(f"“{head[i]['name']}”" for i in empty)
            caption = Markup("{} {}").format(
                _trusted(caption),
                Markup("(Column {} omitted: empty in every row.)").format(names)
                if len(empty) == 1
                else Markup("(Columns {} omitted: empty in every row.)").format(names),
            )
            keep = [i for i in range(len(head)) if i not in empty]
            head = [head[i] for i in keep]
            body = [[r[i] for i in keep if i < len(r)] for r in body]
        for i, c in enumerate(head):  # a unit never wraps ("kg m²")
            if c["name"] == "unit":
                for r in body:
                    if i < len(r) and not r[i].cls:
                        r[i] = Cell(r[i].text, "nowrap")
        classes = list(row_classes) if row_classes else [""] * len(body)
        printed = sum(1 for c in classes if "screen-only" not in c)
        if printed > PRINT_MAX_ROWS:  # a long table: the PDF shows its head and says so
            seen = 0
            for i, c in enumerate(classes):
                if "screen-only" not in c:
                    seen += 1
                    if seen > PRINT_MAX_ROWS:
                        classes[i] = f"{c} screen-only".strip()
            caption = Markup(
                '{}<span class="print-only"> This PDF shows the first {} of its {} '
                "rows; report.html shows them all.</span>"
            ).format(_trusted(caption), PRINT_MAX_ROWS, printed)
        widths, share = column_widths(head, body, compact=compact)
        return {
            "kind": "table",
            "id": f"tab-{self.n_tables}",
            "number": self.n_tables,
            "columns": head,
            "rows": body,
            "row_classes": classes,
            "caption": _trusted(caption),
            "compact": compact,
            "css_class": css_class,
            "widths": widths,
            "table_width": share,
        }


def _plain(text: str | Markup) -> str:
    """The visible text of a cell (tags removed, entities decoded)."""
    return _html.unescape(re.sub(r"<[^>]+>", "", str(text)))


#: Text width of the PDF page in characters of the table font (A4 less the margins, 180 mm,
#: at 7.4 pt with DejaVu Sans's average advance of about 0.6 em), less the cell padding.
_PAGE_CHARS = 112.0
_PAD_CHARS = 1.4
_MAX_CHARS = 70.0  # a cell longer than this wraps anyway


def _extent(text: str, *, nowrap: bool) -> tuple[float, float]:
    """``(min, max)`` width of a cell in characters: its longest unbreakable piece and its
    whole length (capped). A program name breaks only after ``_``, ``.`` or ``:``."""
    t = " ".join(text.split())
    if not t:
        return 0.0, 0.0
    whole = min(float(len(t)), _MAX_CHARS)
    if nowrap:
        return float(len(t)), float(len(t))
    pieces = re.split(r"\s+|(?<=[_.:/])", t) if is_identifier(t) else re.split(r"\s+|(?<=/)", t)
    return float(max(len(p) for p in pieces)), whole


def column_widths(
    head: Sequence[dict[str, Any]], body: Sequence[Sequence[Cell]], *, compact: bool = False
) -> tuple[list[float], float]:
    """Column widths [% of the table] and the table's width [% of the text width].

    CSS's automatic table layout done once here, on character counts (the PDF then lays
    the table out with ``table-layout: fixed``, without measuring every cell twice): each
    column gets at least its longest unbreakable word (the header's too), and the room
    that is left is shared in proportion to how much more each column would take.
    """
    n = len(head)
    lo, hi = [0.0] * n, [0.0] * n
    for i, c in enumerate(head):
        words = f"{c['name']} [{c['unit']}]" if c.get("unit") else str(c["name"])
        a, b = _extent(words, nowrap=False)
        unit_len = len(f"[{c['unit']}]") if c.get("unit") else 0
        lo[i], hi[i] = max(a * 1.1, unit_len), b * 1.1  # bold header
    for r in body:
        for i, cell in enumerate(r[:n]):
            a, b = _extent(_plain(cell.text), nowrap=cell.cls in ("num", "nowrap"))
            lo[i], hi[i] = max(lo[i], a), max(hi[i], b)
    lo = [x + _PAD_CHARS for x in lo]
    hi = [max(y + _PAD_CHARS, x) for x, y in zip(lo, hi, strict=True)]
    room = _PAGE_CHARS
    if sum(hi) <= room:
        w = hi
        total = sum(hi) if compact else room
        if not compact:  # spread the spare room like the automatic layout
            spare = room - sum(hi)
            w = [x + spare * x / sum(hi) for x in hi]
    elif sum(lo) >= room:
        w, total = lo, sum(lo)
    else:
        k = (room - sum(lo)) / (sum(hi) - sum(lo))
        w, total = [a + k * (b - a) for a, b in zip(lo, hi, strict=True)], room
    total = max(total, 1.0)
    share = min(100.0, 100.0 * total / room)
    return [round(100.0 * x / sum(w), 2) for x in w], round(max(share, 35.0), 2)
