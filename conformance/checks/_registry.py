"""The registry of named checks: name → pure predicate, its docstring's first paragraph is the property.

Like schemathesis' ``checks.py`` (``not_a_server_error``, ``status_code_conformance``), every check is a
plain function whose name says the property it verifies. Users pick checks by name or glob
(``--checks 'payload_*,-no_blanks_on_monitoring_port'``); the suite asks :func:`check_enabled` before it
applies one.
"""

from __future__ import annotations

import fnmatch
import inspect
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, TypeVar

from conformance.checks._findings import Finding

CheckFunction = Callable[..., list[Finding]]
_F = TypeVar("_F", bound=Callable[..., Any])


@dataclass(frozen=True)
class Check:
    """One registered check: its name, the function, and the property it verifies (from the docstring)."""

    name: str
    function: CheckFunction
    property: str

    def __call__(self, *args: Any, **kwargs: Any) -> list[Finding]:
        return self.function(*args, **kwargs)


_CHECKS: dict[str, Check] = {}


def check(function: _F) -> _F:
    """Register ``function`` under its own name; its docstring must state the property it verifies."""
    doc = inspect.getdoc(function)
    if not doc:
        raise TypeError(f"check {function.__name__} needs a docstring stating its property")
    name = function.__name__
    if name in _CHECKS and _CHECKS[name].function is not function:
        raise ValueError(f"a check named {name!r} is already registered")
    summary = " ".join(doc.split("\n\n", 1)[0].split())
    _CHECKS[name] = Check(name, function, summary)
    return function


def registered_checks() -> Mapping[str, Check]:
    """Every registered check by name (read-only view)."""
    return MappingProxyType(_CHECKS)


def select_checks(expression: str | Iterable[str] | None) -> frozenset[str]:
    """The names a selection expression picks.

    ``None``, ``""`` or ``"all"`` pick every check. Otherwise a comma-separated list (or an iterable) of
    names or globs; an item starting with ``-`` or ``not `` removes what it matches. A list made only of
    removals starts from every check. Unknown names raise ``KeyError`` (a usage error, not a silent no-op).
    """
    if expression is None:
        return frozenset(_CHECKS)
    items = (
        [item.strip() for item in expression.split(",")] if isinstance(expression, str) else list(expression)
    )
    items = [item for item in items if item]
    if not items or items == ["all"]:
        return frozenset(_CHECKS)
    includes = [item for item in items if not _is_exclusion(item)]
    excludes = [_strip_exclusion(item) for item in items if _is_exclusion(item)]
    selected: set[str] = set(_CHECKS) if not includes or "all" in includes else set()
    for pattern in includes:
        if pattern == "all":
            continue
        selected |= _matching(pattern)
    for pattern in excludes:
        selected -= _matching(pattern)
    return frozenset(selected)


def check_enabled(name: str, selection: frozenset[str] | None) -> bool:
    """True when ``name`` is in ``selection`` (``None`` means every check)."""
    if name not in _CHECKS:
        raise KeyError(f"unknown check {name!r}")
    return selection is None or name in selection


def _is_exclusion(item: str) -> bool:
    return item.startswith("-") or item.startswith("not ")


def _strip_exclusion(item: str) -> str:
    return item[1:].strip() if item.startswith("-") else item[4:].strip()


def _matching(pattern: str) -> set[str]:
    found = {name for name in _CHECKS if fnmatch.fnmatchcase(name, pattern)}
    if not found:
        raise KeyError(f"no check matches {pattern!r}; known checks: {', '.join(sorted(_CHECKS))}")
    return found
