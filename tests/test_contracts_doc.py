"""docs/contracts.md says what exists: every name it documents imports, with the parameters it shows.

The doc's API blocks (the fenced blocks without a language, under a heading that names the modules)
list constructors and functions as ``Name(param, …)``, classes as ``Name: member, …`` or ``Name:``
followed by ``.member`` lines, methods as ``Name.method(…)`` and bare names; its prose names
``package.name`` and ``Name(param, …)`` in backquotes. Each of them is looked up here, so that a renamed
function or a dropped parameter fails this test instead of leaving the doc to drift.
"""

from __future__ import annotations

import builtins
import dataclasses
import enum
import importlib
import inspect
import re
import types
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

DOC = Path(__file__).resolve().parents[1] / "docs" / "contracts.md"
PACKAGES = (
    "app", "cli", "pytest_plugin", "capture", "reporting", "suite", "emulator", "transcripts", "engine",
    "checks", "transport", "spec", "transcript", "protocol",
)  # fmt: skip
_IDENTIFIER = re.compile(r"[A-Za-z_]\w*")
_DOTTED = re.compile(rf"(?:conformance\.)?(?:{'|'.join(PACKAGES)})(?:\.\w+)+")
_MEMBER = re.compile(r"(?<![\w)\]])\.([A-Za-z_]\w*)")


def _module(name: str) -> types.ModuleType:
    return importlib.import_module(name if name.startswith("conformance") else f"conformance.{name}")


def _resolve_dotted(dotted: str) -> object:
    """``conformance.spec.lint_main``, ``checks._requirements``, ``engine.MONITOR_PORT_GOAL`` …"""
    parts = dotted.removeprefix("conformance.").split(".")
    for cut in range(len(parts), 0, -1):
        try:
            found: object = _module(".".join(parts[:cut]))
        except ModuleNotFoundError:
            continue
        for attribute in parts[cut:]:
            assert hasattr(found, attribute), f"{dotted}: {found!r} has no {attribute!r}"
            found = getattr(found, attribute)
        return found
    raise AssertionError(f"{dotted}: no such module")


def _lookup(name: str, modules: list[types.ModuleType]) -> object:
    """``name`` in the section's modules first, then in any package of conformance."""
    for module in [*modules, *(_module(package) for package in PACKAGES)]:
        if hasattr(module, name):
            return getattr(module, name)
    raise AssertionError(f"{name} is documented but no module of conformance defines it")


def _split_top(text: str, separators: str = ",;") -> list[str]:
    """``text`` split at the ``separators`` that stand outside brackets and quotes."""
    parts: list[str] = []
    current: list[str] = []
    depth, quote = 0, ""
    for char in text:
        if quote:
            quote = "" if char == quote else quote
        elif char in "'\"":
            quote = char
        elif char in "([{":
            depth += 1
        elif char in ")]}":
            depth -= 1
        elif char in separators and depth == 0:
            parts.append("".join(current).strip())
            current = []
            continue
        current.append(char)
    parts.append("".join(current).strip())
    return [part for part in parts if part]


def _call_parts(statement: str) -> tuple[str, str | None]:
    """``Name(a, b) -> X`` gives (``Name``, ``a, b``); ``Name`` alone gives (``Name``, None)."""
    head = re.match(r"[\w.]+", statement)
    assert head is not None, statement
    rest = statement[head.end() :]
    if not rest.startswith("("):
        return head.group(0), None
    depth = 0
    for index, char in enumerate(rest):
        depth += char == "("
        depth -= char == ")"
        if depth == 0:
            return head.group(0), rest[1:index]
    raise AssertionError(f"unbalanced parentheses: {statement}")


def _has_member(owner: object, name: str) -> bool:
    if hasattr(owner, name):
        return True
    if isinstance(owner, type):
        if dataclasses.is_dataclass(owner) and name in {f.name for f in dataclasses.fields(owner)}:
            return True
        try:
            source = inspect.getsource(owner)
        except (OSError, TypeError):
            return False
        return re.search(rf"\bself\.{name}\b|^\s+{name}\s*:", source, re.MULTILINE) is not None
    return False


def _check_enum_member(owner: type[enum.Enum], text: str) -> None:
    known = {m.name.lower() for m in owner} | {str(m.value) for m in owner}
    assert text.lower() in known or text in known, f"{owner.__name__} has no member {text!r}"


def _check_params(documented: str, target: object, params: str) -> None:
    """Each documented parameter is a parameter of ``target`` (or, for a class, one of its bases)."""
    try:
        signature = inspect.signature(target)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return
    accepted = signature.parameters
    takes_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in accepted.values())
    for param in _split_top(params, ","):
        if param in ("...", "*") or param.startswith("**"):
            continue
        name_match = _IDENTIFIER.match(param.lstrip("*"))
        assert name_match is not None, f"{documented}: cannot read the parameter {param!r}"
        name = name_match.group(0)
        nested = param.lstrip("*")[name_match.end() :].startswith("(")
        if nested or (isinstance(target, type) and name[0].isupper()):
            continue  # Name(Base) says a base class; Name(Other(…)) an argument built from another name
        if param.startswith("*"):
            assert any(p.kind is inspect.Parameter.VAR_POSITIONAL for p in accepted.values()), documented
            continue
        assert takes_any or name in accepted, (
            f"docs/contracts.md shows {documented} with a parameter {name!r}; "
            f"the code has ({', '.join(accepted)})"
        )


def _check_bases(documented: str, target: object, params: str, modules: list[types.ModuleType]) -> None:
    for param in _split_top(params, ","):
        if re.fullmatch(r"[A-Z]\w*", param) and isinstance(target, type):
            base = getattr(builtins, param, None) or _lookup(param, modules)
            assert isinstance(base, type) and issubclass(target, base), f"{documented}: not a {param}"


def _check_statement(statement: str, modules: list[types.ModuleType]) -> object | None:
    """Check one top-level statement of an API block; give the class that later ``.member`` lines are of."""
    if re.fullmatch(r"[A-Za-z_]\w*(\s*,\s*[A-Za-z_]\w*)+", statement):  # a bare list of names
        for name in _split_top(statement, ","):
            _lookup(name, modules)
        return None
    label = re.match(r"([A-Z]\w*):(?!:)\s*(.*)$", statement, re.DOTALL)
    if label is not None:  # Name: member, member …
        owner = _lookup(label.group(1), modules)
        members = label.group(2)
        if isinstance(owner, type) and issubclass(owner, enum.Enum):
            for text in _split_top(members, ",|"):
                _check_enum_member(owner, text.strip())
            return owner
        _check_members(label.group(1), owner, members)
        return owner
    head, params = _call_parts(statement)
    if _DOTTED.fullmatch(head):
        target = _resolve_dotted(head)
    elif "." in head:  # Class.method(…)
        owner_name, _, method = head.partition(".")
        owner = _lookup(owner_name, modules)
        assert _has_member(owner, method), f"{owner_name} has no {method!r}"
        target = getattr(owner, method, None)  # None: a dataclass field without a class-level default
        if params is not None:
            assert target is not None, f"{owner_name}.{method} is a field, not a method"
            _check_params(statement, target, params)
        rest = statement[statement.index(")") + 1 :] if params is not None else ""
        _check_members(owner_name, owner, rest)
        return owner
    else:
        target = _lookup(head, modules)
    if params is not None:
        _check_params(statement, target, params)
        _check_bases(statement, target, params, modules)
    return target if isinstance(target, type) else None


def _check_members(owner_name: str, owner: object, text: str) -> None:
    """``.name`` mentions (or, after ``Name:``, plain field names) are members of ``owner``."""
    dotted = _MEMBER.findall(text)
    if dotted:
        names = dotted
    else:
        names = [m.group(0) for part in _split_top(text) if (m := _IDENTIFIER.match(part))]
    for name in names:
        assert _has_member(owner, name), f"docs/contracts.md: {owner_name} has no member {name!r}"
    for call in re.finditer(r"(?<![\w)\]])\.([A-Za-z_]\w*)\(", text):
        _, params = _call_parts(text[call.start() + 1 :])
        method = getattr(owner, call.group(1), None)
        if params is not None and callable(method):
            _check_params(f"{owner_name}.{call.group(1)}({params})", method, params)


def _statements(block: list[str]) -> Iterator[tuple[bool, str]]:
    """(is a member line, text) for each statement of an API block: comments dropped, continuation
    lines (unclosed brackets, or more indented than a ``Name:`` line) joined."""
    joined: list[tuple[bool, str]] = []
    for raw in block:
        line = re.sub(r"\s+#.*$", "", raw).rstrip()
        if not line.strip() or line.strip().startswith("#"):
            continue
        stripped = line.strip()
        is_member = stripped.startswith(".")
        if joined and (_depth(joined[-1][1]) > 0 or (raw[:1].isspace() and not is_member)):
            joined[-1] = (joined[-1][0], joined[-1][1] + " " + stripped)
            continue
        joined.append((is_member, stripped))
    for is_member, text in joined:
        if is_member or re.match(r"[A-Z]\w*:(?!:)", text):  # a member list: its ";" separates members
            yield is_member, text
        else:
            for part in _split_top(text, ";"):
                yield part.startswith("."), part


def _depth(text: str) -> int:
    return sum(text.count(o) for o in "([{") - sum(text.count(c) for c in ")]}")


def _sections() -> Iterator[tuple[str, list[types.ModuleType], list[list[str]], str]]:
    """(heading, its modules, its API blocks, its prose) for each heading of the doc."""
    heading = ""
    modules: list[types.ModuleType] = []
    blocks: list[list[str]] = []
    prose: list[str] = []
    parent_modules: list[types.ModuleType] = []
    block: list[str] | None = None
    language = ""
    for line in DOC.read_text(encoding="utf-8").splitlines():
        if block is not None:
            if line.startswith("```"):
                if not language:
                    blocks.append(block)
                block = None
            else:
                block.append(line)
            continue
        if line.startswith("```"):
            block, language = [], line[3:].strip()
            continue
        if line.startswith("#"):
            yield heading, modules, blocks, "\n".join(prose)
            heading, blocks, prose = line, [], []
            named = re.findall(r"`(conformance[./][\w./]*)`", line)
            found = [_module(n.removesuffix(".py").replace("/", ".")) for n in named]
            if line.startswith("## "):
                parent_modules = found
            modules = found or parent_modules
            continue
        prose.append(line)
    yield heading, modules, blocks, "\n".join(prose)


SECTIONS = [s for s in _sections() if s[2] or "`" in s[3]]


@pytest.mark.parametrize("section", SECTIONS, ids=[s[0].lstrip("# ") or "(top)" for s in SECTIONS])
def test_every_name_the_contracts_doc_documents_imports_with_the_parameters_it_shows(
    section: tuple[str, list[types.ModuleType], list[list[str]], str],
) -> None:
    heading, modules, blocks, prose = section
    for block in blocks:
        assert modules, f"{heading}: an API block under a heading that names no module"
        owner: Any = None
        for is_member, statement in _statements(block):
            if is_member:
                assert owner is not None, f"{heading}: {statement} follows no class"
                _check_members(getattr(owner, "__name__", "?"), owner, statement)
            else:
                owner = _check_statement(statement, modules)
    for quoted in re.findall(r"`([^`]+)`", prose):
        head = quoted.split("(", 1)[0]
        if _DOTTED.fullmatch(head) and not head.endswith(".py"):
            _resolve_dotted(head)
        elif re.fullmatch(r"[A-Z]\w*\(.*\)", quoted):
            _check_statement(quoted, modules)


def test_the_doc_test_fails_on_a_parameter_that_does_not_exist() -> None:
    from conformance import checks

    with pytest.raises(AssertionError, match="parameter 'severity'"):
        _check_statement("Deviation(requirement, severity)", [checks])
    with pytest.raises(AssertionError, match="no module of conformance defines it"):
        _check_statement("NoSuchThing(x)", [checks])
    with pytest.raises(AssertionError, match="has no member 'no_such_field'"):
        _check_statement("Deviation: requirement, no_such_field", [checks])
