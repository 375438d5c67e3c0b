"""Mutants only the generated cases catch (issue 12, item 6), shown both ways: the generated case flags
the broken requirement (with the minimal example, replayable from its transcript), and the whole fixed
suite, run against every one of these bugs at once, does not."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from conformance.engine import Outcome, Runner, RunOptions, TransportChannelFactory
from conformance.engine._options import DEFAULT_EMULATOR_VELOCITY_PERCENT, Profile
from conformance.reporting import ReportWriter
from conformance.suite import collect_cases
from conformance.transcripts._cases import transcript_cases
from mutants.generated_mutants import (
    GENERATED_MUTANTS,
    AllGeneratedOnlyBugs,
    CheckpointMaxRefused,
    GeneratedMutant,
    LfAfterNulDropped,
)
from mutants.harness import emulator, run_cases, specs


def _run(cases: list[Any], report_dir: Path | None = None, **config: Any) -> list[Any]:
    with emulator(**config) as target:
        options = RunOptions(
            allow_motion=True,
            profile=Profile.QUICK,
            velocity_percent=DEFAULT_EMULATOR_VELOCITY_PERCENT,
            connect_timeout_s=3.0,
        )
        runner = Runner(
            specs=specs(), target=target, options=options, factory=TransportChannelFactory(target)
        )
        record = runner.run(cases)
    if report_dir is not None:
        ReportWriter(report_dir).write(record, final=False)
    return list(record.results)


@pytest.mark.parametrize("mutant", GENERATED_MUTANTS, ids=[m.name for m in GENERATED_MUTANTS])
def test_the_generated_case_reports_the_bug_on_its_requirement_with_the_example(
    mutant: GeneratedMutant,
) -> None:
    verdicts = run_cases([mutant.case], **mutant.config)
    (result,) = verdicts.results
    assert result.outcome is Outcome.DEVIATION, verdicts.describe()
    assert mutant.requirement in verdicts.deviation_requirements(), verdicts.describe()
    deviation = next(d for d in result.deviations if d.requirement == mutant.requirement)
    assert "generated example" in deviation.message and "seed 0" in deviation.message, deviation.message
    assert verdicts.errors() == [], verdicts.describe()


def test_the_fixed_suite_reports_none_of_these_bugs_even_all_at_once() -> None:
    # MON-INTERVAL judges the emulator's monitoring clock, which in this in-process harness shares the
    # interpreter with the whole fixed suite (and, under xdist, the machine with a browser test): its
    # period verdict measures our load, not these four bugs, none of which touches the stream.
    fixed = [
        case.id
        for case in collect_cases(specs())
        if not case.id.startswith("GEN-") and not case.id.startswith("MON-INTERVAL")
    ]
    verdicts = run_cases(fixed, robot_class=AllGeneratedOnlyBugs, emulator_class=LfAfterNulDropped)
    assert len(verdicts.results) == len(fixed)
    assert not verdicts.deviation_requirements() & {m.requirement for m in GENERATED_MUTANTS}, (
        verdicts.describe()
    )
    assert verdicts.deviations() == [], verdicts.describe()


@pytest.mark.parametrize("mutant", GENERATED_MUTANTS, ids=[m.name for m in GENERATED_MUTANTS])
def test_the_minimal_failing_example_replays_from_its_transcript_without_the_seed(
    mutant: GeneratedMutant, tmp_path: Path
) -> None:
    cases = [case for case in collect_cases(specs()) if case.id == mutant.case]
    (failed,) = _run(cases, tmp_path, **mutant.config)
    assert failed.outcome is Outcome.DEVIATION
    written = tmp_path / "transcripts" / f"{mutant.case.replace('/', '_')}.yaml"
    replay = transcript_cases(specs(), [written])
    (again,) = _run(replay, **mutant.config)
    assert again.outcome is Outcome.DEVIATION, written.read_text(encoding="utf-8")
    (clean,) = _run(replay)
    assert clean.outcome is Outcome.PASSED, [d.message for d in clean.deviations]


def test_the_transcript_of_a_generated_case_is_its_minimal_example_alone(tmp_path: Path) -> None:
    cases = [case for case in collect_cases(specs()) if case.id == "GEN-CHECKPOINT"]
    (failed,) = _run(cases, tmp_path, robot_class=CheckpointMaxRefused)
    assert failed.examples is not None and failed.examples > 1
    text = (tmp_path / "transcripts" / "GEN-CHECKPOINT.yaml").read_text(encoding="utf-8")
    # One SetCheckpoint, the boundary 8000, from a fresh state: not the case's other examples.
    assert text.count('raw: "SetCheckpoint(') == 1 and 'raw: "SetCheckpoint(8000)' in text, text
