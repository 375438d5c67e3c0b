"""The registry of named checks: one signature for every verdict the suite makes.

Like schemathesis' ``checks.py`` (``not_a_server_error``, ``status_code_conformance``, each registered with
``@schemathesis.check`` and picked with ``--checks`` / ``--exclude-checks``), a check here is a pure
function turned into a :class:`Check` by :func:`check`, which states

* its ``name`` (the function's), and the ``property`` it verifies (its docstring's first paragraph);
* ``judges``: the requirement ids it can report on, as ``fnmatch`` patterns (``CMD-*``, ``PROTO-BANNER``);
* ``enforces``: the spec keys whose content it enforces (``commands.replies``, ``codes.payload@monitoring``,
  see ``_enforcement.SPEC_KEYS``), so that ``spec lint`` can tell a constraint that no check enforces.

The function keeps its own typed parameters: ``Check`` is generic over them (``ParamSpec``), so
``Driver.judge(payload_conforms, message, code)`` is type-checked against ``payload_conforms`` itself.
Users pick checks by name or glob (``--checks 'payload_*' --exclude-checks no_blanks_on_monitoring_port``).
"""

from __future__ import annotations

import fnmatch
import inspect
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Generic, ParamSpec

from conformance.checks._findings import Finding

P = ParamSpec("P")


@dataclass(frozen=True)
class Check(Generic[P]):
    """One registered check: its name, what it verifies, what it judges and enforces, and the function."""

    name: str
    function: Callable[P, list[Finding]]
    property: str
    judges: tuple[str, ...]  # requirement id patterns (fnmatch) the check's findings can name
    enforces: tuple[str, ...]  # spec keys (``key`` or ``key@scope``) whose content the check enforces

    def __call__(self, *args: P.args, **kwargs: P.kwargs) -> list[Finding]:
        return self.function(*args, **kwargs)

    def judges_requirement(self, requirement: str) -> bool:
        """True when a finding on ``requirement`` (``CMD-X/suffix`` counts as ``CMD-X``) is this check's."""
        base = requirement.split("/", 1)[0]
        return any(fnmatch.fnmatchcase(base, pattern) for pattern in self.judges)


_CHECKS: dict[str, Check[...]] = {}


def check(
    *, judges: Iterable[str], enforces: Iterable[str] = ()
) -> Callable[[Callable[P, list[Finding]]], Check[P]]:
    """Register the decorated function as a check; its docstring must state the property it verifies.

    ``judges`` must name at least one requirement pattern: a check that judges nothing cannot fail.
    """
    judged = tuple(judges)
    enforced = tuple(enforces)
    if not judged:
        raise TypeError("a check must name the requirements it judges")

    def register(function: Callable[P, list[Finding]]) -> Check[P]:
        doc = inspect.getdoc(function)
        if not doc:
            raise TypeError(f"check {function.__name__} needs a docstring stating its property")
        name = function.__name__
        if name in _CHECKS and _CHECKS[name].function is not function:
            raise ValueError(f"a check named {name!r} is already registered")
        summary = " ".join(doc.split("\n\n", 1)[0].split())
        registered = Check(name, function, summary, judged, enforced)
        _CHECKS[name] = registered
        return registered

    return register


def registered_checks() -> Mapping[str, Check[...]]:
    """Every registered check by name (read-only view)."""
    return MappingProxyType(_CHECKS)


class UnknownCheck(KeyError):
    """A selection names a check that is not registered (a usage error, not a silent no-op)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else "unknown check"


def select_checks(expression: str | Iterable[str] | None) -> frozenset[str]:
    """The names a selection expression picks.

    ``None``, ``""`` or ``"all"`` pick every check. Otherwise a comma-separated list (or an iterable) of
    names or globs; an item starting with ``-`` or ``not `` removes what it matches. A list made only of
    removals starts from every check. Unknown names raise :class:`UnknownCheck`.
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
        raise UnknownCheck(f"unknown check {name!r}")
    return selection is None or name in selection


def _is_exclusion(item: str) -> bool:
    return item.startswith("-") or item.startswith("not ")


def _strip_exclusion(item: str) -> str:
    return item[1:].strip() if item.startswith("-") else item[4:].strip()


def _matching(pattern: str) -> set[str]:
    found = {name for name in _CHECKS if fnmatch.fnmatchcase(name, pattern)}
    if not found:
        raise UnknownCheck(f"no check is named {pattern!r} (`meca-conformance checks` lists them)")
    return found
