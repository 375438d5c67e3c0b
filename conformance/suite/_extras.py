"""Keys of ``specs/commands.yaml`` beyond the typed model (``example``, ``disruptive``, ``open`` …).

commands.yaml documents extension keys in its header (one valid ``example`` invocation, ``disruptive``
commands never sent casually, ``open`` entries whose checks are informational, ``replies_by_arg``,
``accepts_arity``, argument ``also_accepts`` / ``may_accept``). The typed model keeps the contract keys;
this module reads the extensions from the same file, preferring an attribute of the model when the spec
loader provides one.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

if TYPE_CHECKING:
    from conformance.spec import CommandSpec, SpecSet


@functools.lru_cache(maxsize=8)
def _raw_commands(path: str) -> Mapping[str, Mapping[str, Any]]:
    file = Path(path) / "commands.yaml"
    if not file.is_file():
        return {}
    with file.open(encoding="utf-8") as stream:
        data = yaml.safe_load(stream) or {}
    entries = data.get("commands", []) if isinstance(data, Mapping) else []
    return {str(entry["name"]): entry for entry in entries if isinstance(entry, Mapping) and "name" in entry}


def command_extra(specs: SpecSet, command: CommandSpec, key: str, default: Any = None) -> Any:
    """The extension ``key`` of ``command``: the model's attribute when it has one, else the YAML's."""
    value = getattr(command, key, None)
    if value is not None:
        return value
    if specs.specs_dir is None:
        return default
    entry = _raw_commands(str(specs.specs_dir)).get(command.name, {})
    return entry.get(key, default)


def arg_extra(specs: SpecSet, command: CommandSpec, index: int, key: str, default: Any = None) -> Any:
    """The extension ``key`` of the ``index``-th argument of ``command`` (e.g. ``also_accepts``)."""
    arg = command.args[index]
    value = getattr(arg, key, None)
    if value is not None:
        return value
    if specs.specs_dir is None:
        return default
    entry = _raw_commands(str(specs.specs_dir)).get(command.name, {})
    raw_args = entry.get("args") or []
    if index < len(raw_args) and isinstance(raw_args[index], Mapping):
        return raw_args[index].get(key, default)
    return default


def is_disruptive(specs: SpecSet, command: CommandSpec) -> bool:
    """True for commands that close or disable the TCP/IP link (never sent by the suite)."""
    return bool(command_extra(specs, command, "disruptive", False))


def is_open(specs: SpecSet, command: CommandSpec) -> bool:
    """True when the manual does not say how an MCS500 behaves: every finding on it is a note."""
    return bool(command_extra(specs, command, "open", False))


def open_keys(specs: SpecSet, command: CommandSpec) -> frozenset[str]:
    """Keys of the entry whose content the manual does not fully state (checks on them are notes)."""
    return frozenset(str(key) for key in command_extra(specs, command, "open_keys", ()) or ())
