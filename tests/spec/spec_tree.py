"""A spec directory copied to a temporary place, to break one thing in it and see the linter say so.

Tests change the parsed YAML (``doc``) or a file's text; ``assert_rejected`` writes the changes back and
proves that the linter reports the expected file, entry and rule, in process or through the real CLI.
"""

from __future__ import annotations

import copy
import io
import os
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from conformance.spec import Problem, inspect_specs, lint_main

REPO_ROOT = Path(__file__).resolve().parents[2]
REPO_SPECS = REPO_ROOT / "specs"
BASELINE = REPO_ROOT / "fixtures" / "broken-specs" / "baseline"
SPEC_FILES = (
    "codes.yaml",
    "commands.yaml",
    "safety.yaml",
    "protocol.yaml",
    "errata.yaml",
    "states.yaml",
    "robots/mcs500.yaml",
)

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
_PARSED: dict[Path, Any] = {}  # parsed once per session and file; every tree gets a deep copy


def missing_files(directory: Path) -> list[str]:
    return [name for name in SPEC_FILES if not (directory / name).is_file()]


def repository_skip_reason() -> str | None:
    """Why the repository's specs cannot be used yet (other engineers may still be writing them)."""
    missing = missing_files(REPO_SPECS)
    if missing:
        return "the repository's specs are not all written yet: " + ", ".join(f"specs/{m}" for m in missing)
    return None


def _parsed(path: Path) -> Any:
    if path not in _PARSED:
        _PARSED[path] = yaml.load(path.read_text(encoding="utf-8"), Loader=_LOADER)
    return copy.deepcopy(_PARSED[path])


def dump(document: Any) -> str:
    return str(
        yaml.dump(document, Dumper=_DUMPER, allow_unicode=True, sort_keys=False, default_flow_style=False)
    )


class SpecTree:
    """A copy of ``source`` under ``root``; ``cli`` makes assert_rejected run ``python -m conformance``."""

    def __init__(self, source: Path, root: Path, *, cli: bool = False) -> None:
        shutil.copytree(source, root, ignore=shutil.ignore_patterns("schema"))
        self.source = source
        self.root = root
        self.cli = cli
        self._docs: dict[str, Any] = {}

    # ----------------------------------------------------------------- changing the tree
    def doc(self, name: str) -> Any:
        """The parsed YAML of ``name``, written back by assert_rejected."""
        if name not in self._docs:
            self._docs[name] = _parsed(self.source / name)
        return self._docs[name]

    def entries(self, name: str, key: str) -> list[dict[str, Any]]:
        entries: list[dict[str, Any]] = self.doc(name)[key]
        return entries

    def first(
        self, name: str, key: str, where: Callable[[dict[str, Any]], Any] = lambda entry: True
    ) -> dict[str, Any]:
        for entry in self.entries(name, key):
            if where(entry):
                return entry
        raise AssertionError(f"no entry of {name} {key} fits this test")

    def text(self, name: str) -> str:
        """The file as YAML text, with the changes made so far (block style, one key a line)."""
        return dump(self.doc(name))

    def set_text(self, name: str, text: str) -> None:
        self._docs.pop(name, None)
        (self.root / name).write_text(text, encoding="utf-8")

    def remove(self, name: str) -> None:
        self._docs.pop(name, None)
        (self.root / name).unlink()

    def flush(self) -> None:
        for name, document in self._docs.items():
            (self.root / name).write_text(dump(document), encoding="utf-8")
        self._docs.clear()

    # ----------------------------------------------------------------- judging it
    def problems(self) -> tuple[Problem, ...]:
        self.flush()
        return inspect_specs(self.root).problems

    def assert_rejected(self, file: str, entry: str, rule: str) -> Problem:
        """The linter exits 1 and prints ``DIR/FILE: ENTRY: RULE: message``; returns that problem.

        In process it runs ``lint_main``; with ``cli`` it runs ``python -m conformance spec lint``.
        """
        self.flush()
        if self.cli:
            result = subprocess.run(
                [sys.executable, "-m", "conformance", "spec", "lint", "--specs", str(self.root)],
                capture_output=True,
                text=True,
                cwd=REPO_ROOT,
                env={**os.environ, "PYTHONPATH": str(REPO_ROOT)},
                timeout=120,
                check=False,
            )
            assert "Traceback" not in result.stderr, result.stderr
            code, output = result.returncode, result.stdout
        else:
            out = io.StringIO()
            code, output = lint_main(self.root, out=out), out.getvalue()
        assert code == 1, output
        line_start = f"{os.path.join(self.root, file)}: {entry}: {rule}: "
        for line in output.splitlines():
            if line.startswith(line_start):
                return Problem(file, entry, rule, line.removeprefix(line_start))
        raise AssertionError(f"expected a line starting {line_start!r}; the linter printed:\n{output}")
