"""The suite flags every deliberately broken emulator on the intended requirement, and passes the clean one.

Each mutant runs only the cases that target it, in-process through the engine's runner (no subprocess);
the clean emulator runs the union of those cases once.
"""

from __future__ import annotations

import fnmatch

import pytest

from mutants.harness import run_cases
from mutants.mutants import MUTANTS, Mutant


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_the_suite_reports_a_deviation_on_the_broken_requirement(mutant: Mutant) -> None:
    if mutant.reset is not None:
        mutant.reset()
    verdicts = run_cases(mutant.cases, mutant.time_scale, **mutant.config)
    found = verdicts.deviation_requirements()
    assert mutant.requirements <= found, (
        f"{mutant.name} ({mutant.description}) was not flagged on {sorted(mutant.requirements - found)}\n"
        + verdicts.describe()
    )
    # The endpoint's fault is a verdict, never an error of the suite or the link.
    assert verdicts.errors() == [], verdicts.describe()


def test_the_clean_emulator_gives_no_deviation_for_the_mutant_cases() -> None:
    patterns = sorted({pattern for mutant in MUTANTS for pattern in mutant.cases})
    verdicts = run_cases(patterns)
    assert verdicts.deviations() == [], verdicts.describe()
    assert verdicts.errors() == [], verdicts.describe()
    ran = {result.case_id for result in verdicts.results}
    for pattern in patterns:
        assert any(fnmatch.fnmatchcase(case_id, pattern) for case_id in ran), pattern


def test_there_are_at_least_fifteen_mutants_each_with_its_own_class() -> None:
    classes = {next(iter(m.config.values())) for m in MUTANTS}
    assert len(MUTANTS) >= 15
    assert len(classes) == len(MUTANTS)
