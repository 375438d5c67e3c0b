"""Reading a report.json back (``report --html``, ``diff``, ``baseline update``): one clear line for a
file that is missing, not JSON or not a report, never a traceback."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import jsonschema
from jsonschema.exceptions import best_match

from conformance.reporting._json import report_schema


class ReportFileError(ValueError):
    """The file is not a readable report.json; the message is one line for stderr."""


def load_report(path: Path) -> dict[str, Any]:
    """The report.json document at ``path`` (a directory means its report.json), schema-checked."""
    if path.is_dir():
        path = path / "report.json"
    try:
        data: Any = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ReportFileError(f"report not found: {path}") from None
    except (OSError, UnicodeDecodeError) as error:
        raise ReportFileError(f"cannot read report {path}: {error}") from None
    except json.JSONDecodeError as error:
        raise ReportFileError(f"report {path} is not JSON: {error.msg} (line {error.lineno})") from None
    if not isinstance(data, dict):
        raise ReportFileError(f"report {path} is not a meca-conformance report.json (not a JSON object)")
    problem = best_match(jsonschema.Draft202012Validator(report_schema()).iter_errors(data))
    if problem is not None:
        where = "/".join(str(part) for part in problem.absolute_path) or "the top level"
        raise ReportFileError(
            f"report {path} is not a meca-conformance report.json: {where}: {problem.message}"
        )
    return data
