"""Loading a spec directory: read (safe YAML), validate (JSON Schema), build (model), cross-check.

``inspect_specs`` does all four steps and returns every problem found; ``load_specs`` is the same for
callers that want a :class:`SpecSet` or an exception. Building waits until every file parses and
validates, so that one typo gives one problem rather than a cascade of cross-check failures.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

from conformance.spec._build import (
    build_code,
    build_command,
    build_erratum,
    build_protocol,
    build_robot,
    build_sequence,
)
from conformance.spec._crosschecks import SpecParts, run_checks
from conformance.spec._location import default_specs_dir, schema_dir
from conformance.spec._model import (
    CodeSpec,
    CommandSpec,
    Erratum,
    Requirement,
    RobotProfile,
    SequenceSpec,
    SpecSet,
)
from conformance.spec._problems import Problem, SpecError
from conformance.spec._profiles import joint_problems
from conformance.spec._schema import ROBOT_SCHEMA, SCHEMA_OF_FILE, validate_document
from conformance.spec._states import build_states
from conformance.spec._yaml import read_yaml

# The model the suite is written for (interfaces.md: "MCS500 first"): SpecSet.robot is its profile.
PRIMARY_MODEL = "mcs500"
ROBOTS_DIR = "robots"

# Problems that leave a file without trustworthy data: nothing is built while any of these stands.
_BLOCKING_RULES = frozenset({"file-missing", "yaml-syntax", "schema"})


@dataclass(frozen=True)
class Inspection:
    """What loading a spec directory found: the specs (None when they could not be built) and problems."""

    specs_dir: Path
    files: tuple[str, ...]  # the YAML files read, relative to specs_dir
    problems: tuple[Problem, ...]
    specs: SpecSet | None


def inspect_specs(specs_dir: Path) -> Inspection:
    """Read, validate, build and cross-check ``specs_dir``; never raises for a problem in the data."""
    if not specs_dir.is_dir():
        problem = Problem("", "-", "file-missing", f"no such spec directory: {specs_dir}")
        return Inspection(specs_dir, (), (problem,), None)
    schemas = schema_dir()
    documents: dict[str, Any] = {}
    problems: list[Problem] = []

    def read(display: str, schema_name: str) -> None:
        loaded = read_yaml(specs_dir / display, display)
        problems.extend(loaded.problems)
        if not any(problem.rule in _BLOCKING_RULES for problem in loaded.problems):
            documents[display] = loaded.data
            problems.extend(validate_document(loaded.data, schemas / schema_name, display, loaded.digest))

    for display, schema_name in SCHEMA_OF_FILE.items():
        read(display, schema_name)
    robot_files = sorted(
        f"{ROBOTS_DIR}/{path.name}" for path in (specs_dir / ROBOTS_DIR).glob("*.yaml") if path.is_file()
    )
    primary_file = f"{ROBOTS_DIR}/{PRIMARY_MODEL}.yaml"
    if primary_file not in robot_files:
        problems.append(
            Problem(primary_file, "-", "file-missing", f"no such file: {specs_dir / primary_file}")
        )
    for display in robot_files:
        read(display, ROBOT_SCHEMA)

    if any(problem.rule in _BLOCKING_RULES for problem in problems):
        return Inspection(specs_dir, tuple(documents), tuple(problems), None)

    parts, robot_problems = _build_parts(documents, robot_files)
    problems.extend(robot_problems)
    problems.extend(run_checks(parts))
    specs = _assemble(parts, specs_dir)
    return Inspection(specs_dir, tuple(documents), tuple(problems), specs)


def load_specs(specs_dir: Path | None = None) -> SpecSet:
    """The validated, cross-checked specs of ``specs_dir`` (default: the suite's own ``specs/``).

    Raises :class:`SpecError` carrying the first problem (file, entry, rule, message) and all of them.
    A directory whose files have not changed since the last call gives the same (immutable) SpecSet
    again: validating every file takes about a second, and the engine and emulator load often.
    """
    directory = (specs_dir if specs_dir is not None else default_specs_dir()).resolve()
    return _load_cached(directory, _fingerprint(directory))


def _fingerprint(directory: Path) -> tuple[tuple[str, int, int], ...]:
    # Every file the loader reads, with its modification time and size (and the suite's schemas).
    paths = [*directory.glob("*.yaml"), *directory.glob(f"{ROBOTS_DIR}/*.yaml"), *schema_dir().glob("*.json")]
    stamps = []
    for path in sorted(paths):
        try:
            stat = path.stat()
        except OSError:
            continue
        stamps.append((str(path), stat.st_mtime_ns, stat.st_size))
    return tuple(stamps)


@functools.lru_cache(maxsize=8)
def _load_cached(directory: Path, fingerprint: tuple[tuple[str, int, int], ...]) -> SpecSet:
    del fingerprint  # part of the cache key only
    inspection = inspect_specs(directory)
    if inspection.problems or inspection.specs is None:
        raise SpecError.from_problems(inspection.problems)
    return inspection.specs


def _build_parts(documents: dict[str, Any], robot_files: list[str]) -> tuple[SpecParts, list[Problem]]:
    problems: list[Problem] = []
    robots: dict[str, RobotProfile] = {}
    for display in robot_files:
        robot = build_robot(documents[display], display)
        expected = display.removeprefix(f"{ROBOTS_DIR}/").removesuffix(".yaml")
        if robot.model != expected:
            # Arguments' profile keys are resolved through the file name robots/<model>.yaml.
            problems.append(
                Problem(
                    display, "model", "robot-model", f"model is {robot.model!r} but the file is {display}"
                )
            )
        robots[expected] = robot
        problems.extend(joint_problems(robot))
    parts = SpecParts(
        codes=tuple(build_code(item) for item in documents["codes.yaml"]["codes"]),
        commands=tuple(build_command(item) for item in documents["commands.yaml"]["commands"]),
        sequences=tuple(build_sequence(item) for item in documents["safety.yaml"]["sequences"]),
        protocol=build_protocol(documents["protocol.yaml"]),
        errata=tuple(build_erratum(item) for item in documents["errata.yaml"]["errata"]),
        robots=MappingProxyType(robots),
        raw=MappingProxyType(dict(documents)),
        states=build_states(documents["states.yaml"]),
    )
    return parts, problems


def _assemble(parts: SpecParts, specs_dir: Path) -> SpecSet:
    # Where an id or name is duplicated (already reported) the first entry wins.
    codes: dict[int, CodeSpec] = {}
    for code in parts.codes:
        codes.setdefault(code.code, code)
    commands: dict[str, CommandSpec] = {}
    for command in parts.commands:
        commands.setdefault(command.name, command)
    sequences: dict[str, SequenceSpec] = {}
    for sequence in parts.sequences:
        sequences.setdefault(sequence.id, sequence)
    errata: dict[str, Erratum] = {}
    for erratum in parts.errata:
        errata.setdefault(erratum.id, erratum)

    requirements: dict[str, Requirement] = {}

    def add(requirement: Requirement) -> None:
        requirements.setdefault(requirement.id, requirement)

    for code in parts.codes:
        add(Requirement(code.id, code.section, code.title, "must", "codes.yaml"))
    for command in parts.commands:
        add(Requirement(command.id, command.section, command.name, "must", "commands.yaml"))
    for sequence in parts.sequences:
        add(Requirement(sequence.id, sequence.section, sequence.title, "must", "safety.yaml"))
    for rule in parts.protocol.rules:
        add(Requirement(rule.id, rule.section, rule.title, rule.kind, "protocol.yaml"))
    for erratum in parts.errata:
        add(Requirement(erratum.id, erratum.section, erratum.topic, erratum.kind, "errata.yaml"))

    version = str(parts.raw["codes.yaml"].get("spec_version", ""))
    return SpecSet(
        version=version,
        codes=MappingProxyType(codes),
        commands=MappingProxyType(commands),
        sequences=MappingProxyType(sequences),
        protocol=parts.protocol,
        robot=parts.robots[PRIMARY_MODEL],
        errata=MappingProxyType(errata),
        requirements=MappingProxyType(requirements),
        robots=parts.robots,
        specs_dir=specs_dir,
        states=parts.states,
    )
