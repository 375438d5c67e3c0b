"""``meca-conformance spec lint`` and ``spec coverage``: what a person reads about a spec directory."""

from __future__ import annotations

import os
import sys
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import TextIO

from conformance.spec._crosschecks import leading_section
from conformance.spec._loader import Inspection, inspect_specs
from conformance.spec._model import SpecSet
from conformance.spec._problems import Problem
from conformance.spec._vocabulary import CATEGORIES, SAFETY_SECTIONS, TABLES

EXIT_OK = 0
EXIT_PROBLEMS = 1

_TABLE_TITLES = {"error": "Table 1", "response": "Table 2", "monitoring": "Table 3"}


def _problem_line(specs_dir: Path, problem: Problem) -> str:
    # Lines start with the path as the user can open it (the --specs directory joined with the file).
    where = os.path.join(specs_dir, problem.file) if problem.file else str(specs_dir)
    return f"{where}: {problem.entry}: {problem.rule}: {problem.message}"


def _print_problems(inspection: Inspection, out: TextIO) -> None:
    for problem in inspection.problems:
        print(_problem_line(inspection.specs_dir, problem), file=out)


#: A lint rule stated outside this package, run on specs that loaded (the checks' "no constraint
#: without a check" rule: the spec loader cannot import the checks, the command line passes it in).
ExtraRule = Callable[[SpecSet], Iterable[Problem]]


def lint_main(specs_dir: Path, out: TextIO | None = None, extra_rules: Sequence[ExtraRule] = ()) -> int:
    """Validate ``specs_dir``: ``ok: N files, M requirements`` and 0, or one line per problem and 1."""
    stream = out if out is not None else sys.stdout
    inspection = inspect_specs(specs_dir)
    if inspection.problems or inspection.specs is None:
        _print_problems(inspection, stream)
        return EXIT_PROBLEMS
    extra = [problem for rule in extra_rules for problem in rule(inspection.specs)]
    if extra:
        for problem in extra:
            print(_problem_line(inspection.specs_dir, problem), file=stream)
        return EXIT_PROBLEMS
    requirements = len(inspection.specs.requirements)
    print(f"ok: {len(inspection.files)} files, {requirements} requirements", file=stream)
    return EXIT_OK


def coverage_lines(specs: SpecSet) -> list[str]:
    """The counts of ``spec coverage``, one line each."""
    lines = [f"spec version: {specs.version}"]
    codes = list(specs.codes.values())
    lines.append(f"codes: {len(codes)}")
    for table in TABLES:
        members = [code for code in codes if table in code.tables]
        line = f"  {table} codes ({_TABLE_TITLES[table]}): {len(members)}"
        if table == "monitoring":
            flags = ", ".join(
                f"{flag} {sum(1 for code in members if getattr(code, flag))}"
                for flag in ("chg", "opt", "prd")
            )
            line += f" ({flags})"
        lines.append(line)
    lines.append(f"  codes in no table (command pages only): {sum(1 for code in codes if not code.tables)}")

    commands = list(specs.commands.values())
    lines.append(f"commands: {len(commands)}")
    per_category = Counter(command.category for command in commands)
    for category in CATEGORIES:
        lines.append(f"  {category}: {per_category.get(category, 0)}")
    meca500_only = sum(1 for command in commands if specs.robot.model not in command.robots)
    lines.append(f"  meca500-only: {meca500_only}")

    chapter = specs.protocol.chapter_commands or ()
    names = {command.name.casefold() for command in commands}
    covered = sum(1 for item in chapter if item.command.casefold() in names)
    lines.append(f"chapter commands covered: {covered}/{len(chapter)}")

    sections = {leading_section(sequence.section) for sequence in specs.sequences.values()}
    covered_sections = sum(1 for section in SAFETY_SECTIONS if section in sections)
    lines.append(f"sections §3.3.x covered: {covered_sections}/{len(SAFETY_SECTIONS)}")
    lines.append(f"safety sequences: {len(specs.sequences)}")
    lines.append(f"protocol rules: {len(specs.protocol.rules)}")
    lines.append(f"errata: {len(specs.errata)}")

    kinds = Counter(requirement.kind for requirement in specs.requirements.values())
    lines.append(
        f"requirements: {len(specs.requirements)} (must {kinds.get('must', 0)}, open {kinds.get('open', 0)})"
    )
    return lines


def coverage_main(specs_dir: Path, out: TextIO | None = None) -> int:
    """Print the counts of ``specs_dir``; exit 1 (after the counts, if any) when the specs have problems."""
    stream = out if out is not None else sys.stdout
    inspection = inspect_specs(specs_dir)
    if inspection.specs is not None:
        for line in coverage_lines(inspection.specs):
            print(line, file=stream)
    if inspection.problems or inspection.specs is None:
        _print_problems(inspection, stream)
        return EXIT_PROBLEMS
    return EXIT_OK
