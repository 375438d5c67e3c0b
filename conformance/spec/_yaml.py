"""Reading one spec file with the safe loader only, plus a check for repeated mapping keys.

The spec files are data from a repository, so no YAML tag may construct Python objects: only the safe
loader is used (what ``yaml.safe_load`` uses; its libyaml build ``CSafeLoader`` where PyYAML has one,
which has the same safe constructor and reads the 5,000 lines of specs/ twenty times faster).
PyYAML keeps the last of two equal keys without a word, which hides typos such as a second
``errors:`` line; the composed node tree (no object is constructed while composing) shows them.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from conformance.spec._problems import Problem

_SAFE_LOADER: type[yaml.SafeLoader] | type[yaml.CSafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@dataclass(frozen=True)
class YamlFile:
    """One file as read: its data (None when unreadable), the problems found, and its text's digest."""

    data: Any
    problems: tuple[Problem, ...]
    digest: str | None = None


def read_yaml(path: Path, display: str) -> YamlFile:
    """Load ``path``; ``display`` names the file in problems."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return YamlFile(None, (Problem(display, "-", "file-missing", f"no such file: {path}"),))
    except (OSError, UnicodeDecodeError) as exc:
        return YamlFile(None, (Problem(display, "-", "file-missing", f"cannot read {path}: {exc}"),))
    try:
        root = yaml.compose(text, Loader=_SAFE_LOADER)
        data = yaml.load(text, Loader=_SAFE_LOADER)  # a safe loader: plain data only
    except yaml.YAMLError as exc:
        return YamlFile(None, (Problem(display, "-", "yaml-syntax", _describe_yaml_error(exc)),))
    problems = tuple(
        Problem(display, entry, "duplicate-key", message) for entry, message in _repeated_keys(root)
    )
    return YamlFile(data, problems, hashlib.sha256(text.encode("utf-8")).hexdigest())


def _describe_yaml_error(exc: yaml.YAMLError) -> str:
    # One line: "line L column C: what" (PyYAML's own text spans several lines with a code excerpt).
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    context = getattr(exc, "context", None)
    where = f"line {mark.line + 1} column {mark.column + 1}: " if mark is not None else ""
    what = f"{problem} ({context})" if context else str(problem)
    return f"{where}{what}"


def _repeated_keys(root: yaml.Node | None) -> list[tuple[str, str]]:
    found: list[tuple[int, str, str]] = []
    if root is None:
        return []
    stack: list[tuple[yaml.Node, str]] = [(root, "-")]
    while stack:
        node, entry = stack.pop()
        if isinstance(node, yaml.MappingNode):
            entry = _entry_label(node) or entry
            seen: set[str] = set()
            for key_node, value_node in node.value:
                key = str(key_node.value)
                if key in seen:
                    line = key_node.start_mark.line + 1
                    found.append((line, entry, f"line {line}: key {key!r} repeated in one mapping"))
                seen.add(key)
                stack.append((value_node, entry))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((child, entry) for child in node.value)
    return [(entry, message) for _, entry, message in sorted(found)]


def _entry_label(node: yaml.MappingNode) -> str | None:
    # The id of the entry a repeated key is in, so the problem line names it like every other rule
    # (the same preference as the schema problems: id, then name, then code).
    scalars = {
        str(key_node.value): str(value_node.value)
        for key_node, value_node in node.value
        if isinstance(value_node, yaml.ScalarNode)
    }
    return next((scalars[key] for key in ("id", "name", "code") if key in scalars), None)
