"""Behaviour the manual leaves open is recorded as informational, never as a deviation (interfaces.md)."""

from __future__ import annotations

from conformance.engine import Outcome
from mutants.harness import run_cases


def test_open_rules_are_informational_and_record_what_the_emulator_did() -> None:
    verdicts = run_cases(["PROTO-MONITOR-COMMANDS", "PROTO-ARGUMENT-NUMBERS"])
    results = verdicts.by_id()
    assert set(results) == {"PROTO-MONITOR-COMMANDS", "PROTO-ARGUMENT-NUMBERS"}
    monitor = results["PROTO-MONITOR-COMMANDS"]
    assert monitor.outcome is Outcome.INFORMATIONAL, verdicts.describe()
    # The reference emulator ignores bytes on the monitoring port (errata X-7) and keeps the stream.
    assert "got no [2083]" in monitor.notes[0].observed
    assert "stayed open" in monitor.notes[0].observed
    numbers = results["PROTO-ARGUMENT-NUMBERS"]
    assert numbers.outcome is Outcome.INFORMATIONAL, verdicts.describe()
    assert "1e2 -> [2015]" in numbers.notes[0].observed
    assert verdicts.deviations() == []
