"""Validating one loaded spec file against its JSON Schema (draft 2020-12, the ``jsonschema`` library).

The schemas are the suite's own (``specs/schema/`` of the installed package or the checkout), not the
copy inside the directory being linted: the model builder was written against these, so a spec
directory with an older or edited schema still gets judged by the rules this code relies on.
"""

from __future__ import annotations

import functools
import json
from collections import OrderedDict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import jsonschema
import referencing.exceptions
from jsonschema.exceptions import ValidationError, best_match

from conformance.spec._problems import Problem

# Which schema judges which file; every robots/<model>.yaml uses robot.schema.json.
SCHEMA_OF_FILE = {
    "codes.yaml": "codes.schema.json",
    "commands.yaml": "commands.schema.json",
    "safety.yaml": "safety.schema.json",
    "protocol.yaml": "protocol.schema.json",
    "errata.yaml": "errata.schema.json",
    "states.yaml": "states.schema.json",
}
ROBOT_SCHEMA = "robot.schema.json"

# Lists whose items are entries: a problem in one is reported against the entry's id.
_ENTRY_LISTS = ("codes", "commands", "sequences", "rules", "errata", "chapter_commands")


@functools.cache
def _validator(schema_path: Path) -> jsonschema.Draft202012Validator:
    schema = json.loads(schema_path.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


# Validation of the 5,000 lines of specs/ takes about a second; a file whose text has not changed gets
# the verdict it got before (tests lint many copies of specs/ that differ in one file).
_VERDICTS: OrderedDict[tuple[str, str, str], list[Problem]] = OrderedDict()
_VERDICTS_KEPT = 64


def validate_document(
    document: Any, schema_path: Path, display: str, text_digest: str | None = None
) -> list[Problem]:
    """Every schema violation of ``document`` (the YAML of file ``display``), one problem each.

    ``text_digest`` identifies the file's text; with it, an unchanged file is not validated again.
    """
    if text_digest is None:
        return _validate(document, schema_path, display)
    key = (str(schema_path), display, text_digest)
    if key in _VERDICTS:
        _VERDICTS.move_to_end(key)
        return list(_VERDICTS[key])
    verdict = _validate(document, schema_path, display)
    _VERDICTS[key] = verdict
    while len(_VERDICTS) > _VERDICTS_KEPT:
        _VERDICTS.popitem(last=False)
    return list(verdict)


def _validate(document: Any, schema_path: Path, display: str) -> list[Problem]:
    try:
        validator = _validator(schema_path)
    except FileNotFoundError:
        return [Problem(display, "-", "file-missing", f"no JSON Schema {schema_path}")]
    except (OSError, ValueError, jsonschema.SchemaError) as exc:
        first_line = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        return [Problem(display, "-", "schema", f"unusable JSON Schema {schema_path.name}: {first_line}")]
    problems: list[Problem] = []
    try:
        errors = sorted(validator.iter_errors(document), key=lambda error: [str(part) for part in error.path])
    except referencing.exceptions.Unresolvable as exc:
        # A $ref to a definition the schema lacks: the schema is broken, not the data.
        return [
            Problem(display, "-", "schema", f"unusable JSON Schema {schema_path.name}: unresolvable {exc}")
        ]
    for error in errors:
        entry, where = _locate(document, list(error.absolute_path))
        message = _describe(error)
        problems.append(Problem(display, entry, "schema", f"{where}: {message}" if where else message))
    return problems


def _describe(error: ValidationError) -> str:
    # oneOf/anyOf failures say only "is not valid under any of the given schemas"; the closest
    # sub-error names the actual mistake (a misspelt key, a wrong type).
    if error.context:
        deepest = best_match(error.context)
        if deepest is not None:
            inner = ".".join(str(part) for part in deepest.relative_path)
            return f"{inner}: {_short(deepest.message)}" if inner else _short(deepest.message)
    return _short(error.message)


def _short(message: str) -> str:
    # jsonschema quotes the whole offending instance; a 30-line entry makes an unreadable line.
    return message if len(message) <= 300 else message[:297] + "..."


def _locate(document: Any, path: Sequence[object]) -> tuple[str, str]:
    """(entry, path inside the entry) for a JSON path such as ['codes', 12, 'payload', 'types', 1]."""
    if len(path) >= 2 and path[0] in _ENTRY_LISTS and isinstance(path[1], int):
        items = document.get(str(path[0])) if isinstance(document, dict) else None
        item = items[path[1]] if isinstance(items, list) and path[1] < len(items) else None
        entry = entry_label(item, f"{path[0]}[{path[1]}]")
        return entry, _dotted(path[2:])
    if len(path) >= 2 and isinstance(path[0], str) and isinstance(path[1], str):
        # robot profiles and protocol.yaml sections: joints.theta1, ports.control …
        return f"{path[0]}.{path[1]}", _dotted(path[2:])
    if path:
        return str(path[0]), _dotted(path[1:])
    return "-", ""


def entry_label(item: object, fallback: str) -> str:
    """How problems name an entry: its id, else its name or code, else its position."""
    if isinstance(item, dict):
        for key in ("id", "name", "code"):
            value = item.get(key)
            if isinstance(value, str | int) and not isinstance(value, bool):
                return str(value)
    if isinstance(item, str):
        return item
    return fallback


def _dotted(parts: Sequence[object]) -> str:
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text
