"""The ``hsarm`` command.

Subcommands::

    hsarm run [STUDY] [--out DIR] [--resume] [--executor SPEC] [--quiet] [--json]
    hsarm validate STUDY...        check study files without running them
    hsarm report DIR               rebuild report.html / report.pdf from recorded results
    hsarm export DIR --urdf/--mjcf write the chosen design's URDF / MJCF again
    hsarm catalog [NAME]           list the hardware catalogue, or show one part
    hsarm schema [--out FILE]      the JSON Schema of study files

Each subcommand imports what it needs when it runs, so ``hsarm --help`` loads no
physics and ``hsarm validate`` no solver, data-frame or report stack.

Exit codes: 0 completed (whatever the verdict of the validation), 2 bad input (one
line per problem on stderr, nothing written), 1 internal error (one line plus the
path of a log file holding the traceback).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["main", "verdict_lines"]

EXIT_OK, EXIT_INTERNAL, EXIT_BAD_INPUT = 0, 1, 2
#: Most problem lines printed for one bad input; the rest are counted.
MAX_PROBLEM_LINES = 20


def _print_problems(problems: Sequence[str]) -> None:
    """The problems of a bad input on stderr: at most :data:`MAX_PROBLEM_LINES` lines."""
    for line in problems[:MAX_PROBLEM_LINES]:
        print(line, file=sys.stderr)
    if len(problems) > MAX_PROBLEM_LINES:
        print(f"... and {len(problems) - MAX_PROBLEM_LINES} more", file=sys.stderr)


def _bundled_study() -> Path:
    """``studies/thesis.yaml`` of the source checkout (hsarm is installed editable)."""
    from hsarm_core.errors import StudyConfigError

    here = Path(__file__).resolve().parent.parent / "studies" / "thesis.yaml"
    if not here.exists():
        raise StudyConfigError(
            f"no STUDY given and the bundled study {here} is missing (install hsarm from its source checkout with pip install -e .)"
        )
    return here


def _verdict(name: str, validation: dict[str, Any] | None) -> str:
    """One line per hardware set: ``study hardware: 65/68 checks pass (3 fail: ...)``."""
    if not validation:
        return f"{name}: not validated"
    checks = validation.get("checks", [])
    failed = [c for c in checks if not c.get("passed")]
    line = f"{name}: {len(checks) - len(failed)}/{len(checks)} checks pass"
    if failed:
        names = [f"{c['name']} joint {c['joint']}" if c.get("joint") else c["name"] for c in failed]
        shown = ", ".join(names[:6]) + (
            f", ... and {len(names) - 6} more" if len(names) > 6 else ""
        )
        line += f" ({len(failed)} fail: {shown})"
    return line


def _fmt(x: Any) -> str:
    return f"{x:.3g}" if isinstance(x, (int, float)) else "-"


def verdict_lines(summary: dict[str, Any]) -> list[str]:
    """The last lines of a run: the selection and each hardware set's validation verdict."""
    selected = summary.get("selected")
    lines = [f"selected: {selected}"]
    if (summary.get("selection") or {}).get("feasible") is False:
        lines[0] += (
            f" (no mechanism met the study's constraints: {selected} is the best-ranked of "
            "the failed designs; summary.json selection.reasons says why each failed)"
        )
    cd = summary.get("codesign")
    if isinstance(cd, dict) and isinstance(cd.get("codesign"), dict):
        seq, co = cd.get("sequential") or {}, cd["codesign"]
        line = (
            "co-design: sustained cycle {} s against the sequential design's {} s (gain {})".format(
                _fmt(co.get("sustained_cycle_time_s")),
                _fmt(seq.get("sustained_cycle_time_s")),
                _fmt(cd.get("gain")),
            )
        )
        if seq.get("passed") is False:
            line += "; the sequential design fails {} check(s) on the cycle".format(
                len([c for c in seq.get("checks") or [] if not c.get("passed")])
            )
        for key, ref in (cd.get("references") or {}).items():
            if isinstance(ref, dict) and ref.get("gain") is not None:
                line += f"; against {key}: gain {_fmt(ref['gain'])}"
        lines.append(line)
    if summary.get("validation") is not None or summary.get("hardware_alternatives"):
        lines.append(_verdict("study hardware", summary.get("validation")))
        for alt, data in (summary.get("hardware_alternatives") or {}).items():
            lines.append(_verdict(alt, data.get("validation")))
    return lines


def _cmd_run(args: argparse.Namespace) -> int:
    from .api import run_study

    study = Path(args.study) if args.study else _bundled_study()
    results = run_study(
        study,
        out=args.out,
        resume=args.resume,
        executor=args.executor,
        quiet=args.quiet or args.json,
        report=not args.no_report,
    )
    if args.json:
        print(json.dumps({**results.summary, "output_dir": str(results.out)}, indent=2))
    elif not args.quiet:
        for line in verdict_lines(results.summary):
            print(line)
        print(f"results in {results.out}")
    return EXIT_OK


def _cmd_validate(args: argparse.Namespace) -> int:
    from hsarm_core.errors import StudyConfigError

    from .resolve import prepare_study  # what runner.check_study does, without the runner

    bad = 0
    for path in args.studies:
        try:
            prepare_study(Path(path))
        except StudyConfigError as exc:
            bad += 1
            _print_problems(exc.problems)
            continue
        if not args.quiet:
            print(f"{path}: ok")
    return EXIT_BAD_INPUT if bad else EXIT_OK


def _cmd_report(args: argparse.Namespace) -> int:
    from reports import build_report

    out = build_report(Path(args.dir), html=not args.no_html, pdf=not args.no_pdf)
    if not args.quiet:
        for p in out:
            print(p)
    return EXIT_OK


def _cmd_export(args: argparse.Namespace) -> int:
    from hsarm_core.errors import StudyConfigError

    from .api import load_results

    if not (args.urdf or args.mjcf):
        raise StudyConfigError("export: give --urdf and/or --mjcf")
    for p in load_results(args.dir).export(urdf=args.urdf, mjcf=args.mjcf):
        if not args.quiet:
            print(p)
    return EXIT_OK


def _cmd_catalog(args: argparse.Namespace) -> int:
    from hsarm_core.errors import StudyConfigError
    from hsarm_core.hardware import load_catalog
    from hsarm_core.hardware.catalog import PART_KINDS

    catalog = load_catalog(args.file) if args.file else load_catalog()
    if args.name:
        rows = [r for r in catalog.records() if r.part == args.name]
        if not rows:
            known = sorted({r.part for r in catalog.records()})
            raise StudyConfigError(
                f"catalog: unknown part {args.name!r} (known: {', '.join(known)})"
            )
        print(f"{args.name} ({rows[0].kind})")
        width = max(len(r.key) for r in rows)
        for r in rows:
            flag = " [estimate]" if r.estimate else ""
            print(
                f"  {r.key:<{width}}  {r.value}  {r.unit}{flag}\n  {'':<{width}}  source: {r.source}"
            )
        return EXIT_OK
    for kind in PART_KINDS:
        names = catalog.names(kind)
        if names:
            print(f"{kind}:")
            for name in names:
                print(f"  {name}")
    return EXIT_OK


def _cmd_schema(args: argparse.Namespace) -> int:
    from hsarm_core.io import atomic_write_text

    from .study import study_json_schema

    text = json.dumps(study_json_schema(), indent=2) + "\n"
    if args.out:
        atomic_write_text(Path(args.out), text)
        if not args.quiet:
            print(args.out)
    else:
        sys.stdout.write(text)
    return EXIT_OK


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="hsarm", description="Design studies of high-speed manipulator arms."
    )
    p.add_argument("--quiet", "-q", action="store_true", help="print nothing but errors")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    r = sub.add_parser("run", help="run a study (default: the bundled thesis study)")
    r.add_argument("study", nargs="?", help="study YAML file (default: studies/thesis.yaml)")
    r.add_argument("--out", help="output folder (default: runs/<study name>)")
    r.add_argument(
        "--resume", action="store_true", help="continue an interrupted run from its cases.sqlite"
    )
    r.add_argument(
        "--executor",
        help="local | processes[:N] | dask-local[:N] | dask://HOST:PORT (default: the study's)",
    )
    r.add_argument(
        "--json", action="store_true", help="print summary.json to stdout (implies --quiet)"
    )
    r.add_argument("--no-report", action="store_true", help="skip report.html / report.pdf")
    r.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS)
    r.set_defaults(func=_cmd_run)

    v = sub.add_parser("validate", help="check study files without running them")
    v.add_argument("studies", nargs="+", metavar="STUDY")
    v.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS)
    v.set_defaults(func=_cmd_validate)

    rep = sub.add_parser(
        "report", help="rebuild the report of a finished run from its recorded results"
    )
    rep.add_argument("dir")
    rep.add_argument("--no-html", action="store_true")
    rep.add_argument("--no-pdf", action="store_true")
    rep.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS)
    rep.set_defaults(func=_cmd_report)

    e = sub.add_parser("export", help="write the chosen design of a run as URDF and/or MJCF")
    e.add_argument("dir")
    e.add_argument("--urdf", action="store_true")
    e.add_argument("--mjcf", action="store_true")
    e.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS)
    e.set_defaults(func=_cmd_export)

    c = sub.add_parser("catalog", help="list the hardware catalogue, or show one part")
    c.add_argument("name", nargs="?")
    c.add_argument(
        "--file", help="a catalogue YAML file or folder (default: the built-in catalogue)"
    )
    c.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS)
    c.set_defaults(func=_cmd_catalog)

    s = sub.add_parser("schema", help="write the JSON Schema of study files")
    s.add_argument("--out", help="file to write (default: stdout)")
    s.add_argument("--quiet", "-q", action="store_true", default=argparse.SUPPRESS)
    s.set_defaults(func=_cmd_schema)
    return p


def _log_internal_error(args: Any) -> Path:
    folder = Path(getattr(args, "out", None) or ".")
    if not folder.is_dir():
        folder = Path(".")
    log = folder / "hsarm-error.log"
    try:
        log.write_text(traceback.format_exc())
    except OSError:
        log = Path("/tmp/hsarm-error.log")
        log.write_text(traceback.format_exc())
    return log


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hsarm`` console script; returns the exit code."""
    parser = _parser()
    args = parser.parse_args(argv)
    if not getattr(args, "command", None):
        parser.print_help()
        return EXIT_BAD_INPUT
    if not hasattr(args, "quiet"):
        args.quiet = False
    from hsarm_core.errors import HsarmError, SolverError, StudyConfigError

    try:
        return int(args.func(args))
    except StudyConfigError as exc:
        _print_problems(exc.problems)
        return EXIT_BAD_INPUT
    except HsarmError as exc:
        if isinstance(exc, SolverError):  # a failure of ours, not of the input
            log = _log_internal_error(args)
            print(f"hsarm: internal error: {exc} (traceback in {log})", file=sys.stderr)
            return EXIT_INTERNAL
        print(f"hsarm: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        # heard: a further Ctrl-C while the interpreter shuts down (it takes a second
        # with CasADi and the executors loaded) must not end it with a traceback
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        print(
            "hsarm: interrupted; recorded results are kept (continue with --resume)",
            file=sys.stderr,
        )
        return 130
    except Exception as exc:
        log = _log_internal_error(args)
        print(
            f"hsarm: internal error: {type(exc).__name__}: {exc} (traceback in {log})",
            file=sys.stderr,
        )
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
