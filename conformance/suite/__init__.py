"""The conformance suite: cases built from specs/ (case ids are requirement ids).

``collect_cases(specs)`` gives, in run order: connection and framing rules, every command of
commands.yaml (accepted, refused on an unmet precondition, wrong arity, boundary-outside arguments),
monitoring, motion, error mode, every sequence of safety.yaml, the
fixed transcripts of fixtures/transcripts/ (docs/transcripts.md), the generated cases (``GEN-…``,
docs/generated.md), and last a case that re-judges every message received during the run.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from conformance.suite._behaviour_cases import behaviour_cases
from conformance.suite._command_cases import command_cases
from conformance.suite._connection_cases import connection_cases
from conformance.suite._driver import Driver, Exchange
from conformance.suite._error_cases import error_cases
from conformance.suite._fault_cases import fault_cases
from conformance.suite._generated_cases import generated_cases
from conformance.suite._message_cases import all_messages_case, judge_transcript
from conformance.suite._monitoring_cases import monitoring_cases
from conformance.suite._motion_cases import motion_cases
from conformance.suite._open_cases import open_cases
from conformance.suite._sequence_cases import sequence_cases
from conformance.suite._stimulus_cases import stimulus_cases
from conformance.transcripts._cases import transcript_cases

if TYPE_CHECKING:
    from conformance.engine import Case
    from conformance.spec import SpecSet


def collect_cases(specs: SpecSet) -> list[Case]:
    """Every case of the suite for ``specs``, in the order they run."""
    cases: list[Case] = [
        *connection_cases(specs),
        *command_cases(specs),
        *monitoring_cases(specs),
        *motion_cases(specs),
        *error_cases(specs),
        *behaviour_cases(specs),
        *fault_cases(specs),
        *stimulus_cases(specs),
        *sequence_cases(specs),
        *open_cases(specs),
        *transcript_cases(specs),
        *generated_cases(specs),
        all_messages_case(specs),
    ]
    seen: set[str] = set()
    for case in cases:
        if case.id in seen:
            raise ValueError(f"two cases have the id {case.id!r}")
        seen.add(case.id)
    return cases


__all__ = ["Driver", "Exchange", "collect_cases", "judge_transcript"]
