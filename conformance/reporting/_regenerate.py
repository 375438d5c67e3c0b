"""``meca-conformance report REPORT --html OUT``: rebuild report.html from a report.json alone (an
archived report, or one written before the page existed)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TextIO

from conformance.reporting._json import REPORT_HTML, write_report_html
from conformance.reporting._read import ReportFileError, load_report

PROG = "meca-conformance"


def report_main(args: argparse.Namespace, err: TextIO | None = None) -> int:
    """Write the page of ``args.report`` to ``args.html`` (default: report.html beside it); 0, or 2 with
    one line on stderr."""
    stderr = err if err is not None else sys.stderr
    source = Path(args.report)
    try:
        document = load_report(source)
    except ReportFileError as error:
        stderr.write(f"{PROG}: error: {error}\n")
        return 2
    directory = source if source.is_dir() else source.parent
    out = Path(args.html) if args.html is not None else directory / REPORT_HTML
    try:
        write_report_html(document, out)
    except OSError as error:
        stderr.write(f"{PROG}: error: cannot write {out}: {error.strerror or error}\n")
        return 2
    return 0
