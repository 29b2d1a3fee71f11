"""The report's processes: the PDF's, forked first, and figures rendered in two processes.

:class:`PdfWorker` is the PDF's process: forked before anything else, it imports WeasyPrint
and loads the report's fonts while this process reads the folder and builds the sections.
It is then sent the filled template with every figure's image a PNG file still to be drawn
(:func:`reports.build.lay_out_pdf`) and lays the document out while this process draws the
figures into those files; told they are written, it writes the PDF. WeasyPrint's layout
(the largest cost) and Matplotlib's Agg rendering (the next) so run side by side.

:func:`render_pngs` renders figures for the HTML alone (``build_report(pdf=False)``,
:func:`reports.build.render_html`): here and, when there are enough of them and a second
core, in one forked worker that inherits the built figures (nothing is pickled but the
PNG bytes coming back). Without ``fork`` (or with a single core, or
``HSARM_REPORT_WORKERS=1``) everything is rendered here, in order.

:func:`drop_tables_before_subsetting` spares fontTools work it throws away when
WeasyPrint subsets the fonts.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .figures import to_data_uri

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["PdfWorker", "drop_tables_before_subsetting", "render_pngs", "workers"]

#: Below this many figures a worker costs more (fork, start-up) than it saves.
MIN_FIGURES_FOR_A_WORKER = 6

_FIGURES: Sequence[Figure] = ()  # the figures a forked worker renders (inherited)


def workers() -> int:
    """Processes that build the report: 2 on a machine that can fork, has 2 or more cores
    and a core to spare (fewer runnable processes than cores over the last minute), else
    1; ``HSARM_REPORT_WORKERS`` overrides (``1``: everything in this process, in order).

    On a busy machine a second process only adds its own work (about a second of CPU
    time: the PDF process's start and warm-up, pages copied after the fork): the
    scheduler shares the cores among sessions (Linux's autogroups), not processes, so
    the report's two processes then get no more CPU time than one.
    """
    env = os.environ.get("HSARM_REPORT_WORKERS")
    if env is not None:
        try:
            return max(1, int(env))
        except ValueError:
            return 1
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    if "fork" not in multiprocessing.get_all_start_methods():
        return 1
    try:
        busy = os.getloadavg()[0]
    except OSError:  # pragma: no cover - no load average on this system
        busy = 0.0
    return 2 if (cores or 1) >= 2 and busy <= (cores or 1) - 1 else 1


def _render_one(i: int) -> str:
    return to_data_uri(_FIGURES[i])


def render_pngs(figs: Sequence[Figure]) -> list[str]:
    """PNG data URIs of ``figs``, in order (the figures are left as they are)."""
    global _FIGURES
    n = len(figs)
    if workers() < 2 or n < MIN_FIGURES_FOR_A_WORKER:
        return [to_data_uri(f) for f in figs]
    # the worker takes every second figure from the end, this process the others:
    # the costs of neighbouring figures are alike, so the halves take about as long
    theirs = list(range(n - 1, -1, -2))
    _FIGURES = figs
    ctx = multiprocessing.get_context("fork")
    try:
        with ctx.Pool(1) as pool:
            pending = pool.map_async(_render_one, theirs, chunksize=1)
            uris: list[str | None] = [None] * n
            for i in range(n):
                if i not in theirs:
                    uris[i] = to_data_uri(figs[i])
            for i, uri in zip(theirs, pending.get(), strict=True):
                uris[i] = uri
    finally:
        _FIGURES = ()
    return [u for u in uris if u is not None]


def drop_tables_before_subsetting() -> None:
    """Make fontTools delete the tables a subset drops before it reads the others (once per
    process; the subset is the same, byte for byte).

    WeasyPrint subsets each embedded font with fontTools (when HarfBuzz's subsetter is not
    installed), dropping the ``GSUB`` and ``GPOS`` tables. fontTools 4.6x's
    ``Subsetter.subset`` first decompiles ``GDEF``, ``GSUB`` and ``GPOS`` (to convert their
    layout formats) and only then drops them: for the DejaVu faces of the report that is
    about 0.15 s per face, a quarter of writing the PDF. Deleting the tables that its
    options drop (and ``kern``, which it drops when there is a ``GPOS`` and
    ``legacy_kern`` is off) before it starts saves that work and changes nothing else.
    """
    try:
        from fontTools import subset
    except ImportError:  # pragma: no cover - WeasyPrint requires fontTools
        return
    original = subset.Subsetter.subset
    if getattr(original, "_hsarm_drops_first", False):
        return

    def subset_dropping_first(self: Any, font: Any) -> Any:
        drop = {t.strip() for t in self.options.drop_tables}
        drop_kern = not self.options.legacy_kern and "GPOS" in font
        for tag in [t for t in font.keys() if t != "GlyphOrder"]:
            if tag.strip() in drop or (tag == "kern" and drop_kern):
                del font[tag]
        return original(self, font)

    subset_dropping_first._hsarm_drops_first = True  # type: ignore[attr-defined]
    subset_dropping_first.__wrapped__ = original  # type: ignore[attr-defined]
    subset.Subsetter.subset = subset_dropping_first  # type: ignore[method-assign]


def _pdf_worker(conn: Any, warm_up: str) -> None:  # pragma: no cover - runs in the child
    from .build import lay_out_pdf, render_pdf

    try:
        render_pdf(warm_up)  # WeasyPrint imported, fonts found and loaded
    except Exception:
        pass
    try:
        message = conn.recv()
        if message[0] == "pdf":
            _, text, path = message
            pdf = render_pdf(text)
        elif message[0] == "layout":
            _, text, path, figures = message
            document = lay_out_pdf(text, figures)
            go = conn.recv()
            if go[0] == "draw":
                pdf = document.write_pdf()
            elif go[0] == "pdf":
                pdf = render_pdf(go[1])
            else:
                return
        else:
            return
        from hsarm_core.io import atomic_write_bytes

        atomic_write_bytes(Path(path), pdf)
        conn.send(("ok", ""))
    except BaseException as exc:
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
    finally:
        conn.close()


class PdfWorker:
    """A forked process that writes ``report.pdf``.

    Either :meth:`submit` sends it the finished HTML, or :meth:`lay_out` sends it the HTML
    with figures still to be drawn into PNG files (:func:`reports.build.lay_out_pdf`) and
    :meth:`draw` (or :meth:`redo` with the finished HTML) follows once they are. Use as a
    context manager; :meth:`result` waits and raises :class:`reports.data.ReportInputError`
    with the child's one-line reason if it failed. When forking is not worth it
    (:func:`workers` is 1) nothing is started and :attr:`active` is False: the caller
    renders the PDF itself.
    """

    def __init__(self, css: str) -> None:
        self.active = workers() >= 2
        self._conn = self._proc = None
        if self.active:
            ctx = multiprocessing.get_context("fork")
            self._conn, child = ctx.Pipe()
            warm = f"<html><head><style>{css}</style></head><body><p>x <b>y</b> <code>z</code></p></body></html>"
            self._proc = ctx.Process(target=_pdf_worker, args=(child, warm), daemon=True)
            self._proc.start()
            child.close()

    def _send(self, message: tuple[Any, ...]) -> None:
        assert self._conn is not None
        try:
            self._conn.send(message)
        except (BrokenPipeError, OSError):
            pass  # the child has ended: :meth:`result` reads why

    def submit(self, text: str, path: Path) -> None:
        """Write the PDF of the finished report HTML ``text`` to ``path``."""
        self._send(("pdf", text, str(path)))

    def lay_out(self, text: str, path: Path, figures: dict[str, tuple[int, int]]) -> None:
        """Lay out ``text`` whose ``figures`` (``{file URL: (width, height) [px]}``) are
        still being drawn; the PDF goes to ``path`` after :meth:`draw` or :meth:`redo`."""
        self._send(("layout", text, str(path), figures))

    def draw(self) -> None:
        """The figures' files are written: draw and write the PDF laid out."""
        self._send(("draw",))

    def redo(self, text: str) -> None:
        """Forget the layout; write the PDF of the finished report HTML ``text``."""
        self._send(("pdf", text))

    def result(self) -> None:
        from .data import ReportInputError

        assert self._conn is not None and self._proc is not None
        try:
            status, message = self._conn.recv()
        except EOFError:
            status, message = "error", f"the PDF process ended (exit code {self._proc.exitcode})"
        self._proc.join()
        if status != "ok":
            raise ReportInputError(f"report.pdf: {message}")

    def __enter__(self) -> PdfWorker:
        return self

    def __exit__(self, *exc: object) -> None:
        if self._proc is not None and self._proc.is_alive():
            self._send(("quit",))
            self._proc.join(timeout=5)
            if self._proc.is_alive():
                self._proc.terminate()
                self._proc.join()
