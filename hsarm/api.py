"""The Python API: run a study from a notebook or a script and read its results.

::

    import hsarm

    res = hsarm.run_study("studies/thesis.yaml", out="runs/thesis")
    res.summary["selected"]                  # 'five_bar'
    res.cases.groupby("kind").size()         # every recorded task (pandas)
    res.arm                                  # the chosen design as an hsarm_core.Arm
    res.report()                             # report.html and report.pdf

:func:`run_study` takes a study file or the same content as a dict and writes the
output folder exactly as ``hsarm run`` does (the command is a thin shell over this
module); :func:`load_results` reads a finished folder again without re-running it.
"""

from __future__ import annotations

import functools
import json
import sqlite3
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hsarm_core.errors import StudyConfigError

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

    import hsarm_core as hc

__all__ = ["StudyResults", "load_results", "run_study"]

SUMMARY = "summary.json"
CASES = "cases.sqlite"


@dataclass(frozen=True)
class StudyResults:
    """The results of one study run, read from its output folder (docs/output.md).

    Everything is read lazily from the folder, so a results object of a finished run is
    as good as the one :func:`run_study` returned.

    Attributes
    ----------
    out : Path
        The output folder.
    """

    out: Path

    @functools.cached_property
    def summary(self) -> dict[str, Any]:
        """``summary.json`` as a dict (SI values unless the key names a unit)."""
        return json.loads((self.out / SUMMARY).read_text())

    @property
    def selected(self) -> str:
        """The name of the chosen mechanism."""
        return str(self.summary["selected"])

    @property
    def cases(self) -> pd.DataFrame:
        """Every recorded task of ``cases.sqlite`` (one row per design start, solve,
        Pareto point and simulation run) as a pandas DataFrame."""
        import pandas as pd

        con = sqlite3.connect(f"file:{self.out / CASES}?mode=ro", uri=True)
        try:
            return pd.read_sql("select * from cases", con)
        finally:
            con.close()

    def table(self, name: str) -> pd.DataFrame:
        """One of the tables behind the report's figures, e.g. ``"comparison.csv"``."""
        import pandas as pd

        known = self.summary.get("tables", {})
        if name not in known:
            raise StudyConfigError(
                f"{self.out}: no table {name!r} (tables: {', '.join(sorted(known)) or 'none'})"
            )
        return pd.read_csv(self.out / "tables" / name)

    @functools.cached_property
    def arm(self) -> hc.Arm:
        """The chosen design as an :class:`hsarm_core.Arm` (base arm, chosen mechanism
        and its optimised parameters, joint hardware applied as in the study)."""
        from design.handoff import designed_arm

        from .resolve import prepare_study

        setup = prepare_study(self.out / "study.yaml")
        name = self.selected
        params = self.summary["mechanisms"][name]["parameters"]
        return designed_arm(setup.arm, setup.problems[name], params)

    def export(self, *, urdf: bool = True, mjcf: bool = True) -> list[Path]:
        """Write the chosen design's ``arm.urdf`` / ``arm.mjcf`` into the folder again."""
        import hsarm_core as hc

        written = []
        if urdf:
            written.append(hc.export_urdf(self.arm, self.out / "arm.urdf"))
        if mjcf:
            written.append(hc.export_mjcf(self.arm, self.out / "arm.mjcf"))
        return written

    def report(self, *, html: bool = True, pdf: bool = True) -> list[Path]:
        """Build ``report.html`` and/or ``report.pdf`` from the folder; returns the files."""
        from reports import build_report

        return list(build_report(self.out, html=html, pdf=pdf))


def load_results(out: str | Path) -> StudyResults:
    """The results of a finished run in ``out``, without re-running anything.

    Raises
    ------
    StudyConfigError
        ``out`` holds no finished run.
    """
    out = Path(out)
    if not (out / SUMMARY).is_file():
        raise StudyConfigError(f"{out}: no {SUMMARY} (not a finished hsarm run)")
    return StudyResults(out)


def _absolute_references(study: Mapping[str, Any]) -> dict[str, Any]:
    """A study's file references (``arm:``, a mechanism's ``definition:``) resolve against
    the study file's folder; a dict study has none, so relative ones are made absolute
    against the current directory."""
    cwd = Path.cwd()

    def absolute(value: Any) -> Any:
        if isinstance(value, str) and value.endswith((".yaml", ".yml")):
            return str(cwd / value)  # an absolute value stays as it is under "/"
        return value

    data = dict(study)
    if "arm" in data:
        data["arm"] = absolute(data["arm"])
    mechanisms = data.get("mechanisms")
    if isinstance(mechanisms, Mapping):
        data["mechanisms"] = {
            k: {**m, "definition": absolute(m["definition"])}
            if isinstance(m, Mapping) and "definition" in m
            else m
            for k, m in mechanisms.items()
        }
    return data


def _study_file(study: str | Path | Mapping[str, Any], tmp: Path) -> Path:
    """The study as a file: a path as it is; a dict written as YAML (its ``name`` names it)."""
    if isinstance(study, Mapping):
        import yaml

        name = str(study.get("name", "study"))
        safe = "".join(c if c.isalnum() or c in "-_" else "_" for c in name) or "study"
        path = tmp / f"{safe}.yaml"
        path.write_text(yaml.safe_dump(_absolute_references(study), sort_keys=False))
        return path
    if isinstance(study, (str, Path)):
        return Path(study)
    raise StudyConfigError(
        f"study: expected a path or a dict of the study file's content, got {type(study).__name__}"
    )


def run_study(
    study: str | Path | Mapping[str, Any],
    *,
    out: str | Path | None = None,
    resume: bool = False,
    executor: str | None = None,
    quiet: bool = True,
    report: bool = False,
) -> StudyResults:
    """Run a study and write its output folder; returns its results.

    Parameters
    ----------
    study : str, Path or dict
        A study YAML file, or its content as a dict (as ``yaml.safe_load`` reads it; it
        is written to the folder's ``study.yaml`` as YAML). Relative paths inside a
        dict study (``arm:``, a mechanism's ``definition:``) resolve against the
        current directory.
    out : str or Path, optional
        The output folder (default ``runs/<study name>``).
    resume : bool
        Continue an interrupted run in ``out`` (recorded tasks are reused).
    executor : str, optional
        ``local``, ``processes[:N]``, ``dask-local[:N]`` or ``dask://HOST:PORT``
        (default: the study's).
    quiet : bool
        No progress bars (default True: a notebook shows the result, not the bars).
    report : bool
        Also build ``report.html`` and ``report.pdf`` (default False; call
        :meth:`StudyResults.report` later).

    Raises
    ------
    StudyConfigError
        Bad study (one line per problem), an occupied folder without ``resume``.
        Nothing is written then.
    """
    from .runner import run_study as _run

    with tempfile.TemporaryDirectory(prefix="hsarm-study-") as tmp:
        path = _study_file(study, Path(tmp))
        summary = _run(
            path,
            out_dir=None if out is None else Path(out),
            resume=resume,
            executor=executor,
            quiet=quiet,
            report=report,
        )
    return StudyResults(Path(summary["output_dir"]))
