"""What a conformance case is, what can come out of it, and the exceptions a case uses to end early."""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING

from conformance.checks._findings import Deviation, Note
from conformance.engine._memory import Blocker

if TYPE_CHECKING:
    from conformance.engine._context import CaseContext

#: The markers a case may carry and what each says (docs/contracts.md); the pytest plugin registers them
#: with ``-`` spelt ``_``, ``--select`` matches either spelling.
CASE_MARKERS: Mapping[str, str] = MappingProxyType(
    {
        "connection": "connection rules of the control and monitoring ports (§3.1.1, §3.1.2)",
        "command": "a command's replies, errors and arguments",
        "code": "a reply or message code's payload",
        "monitoring": "monitoring-port behaviour (§3.2.3)",
        "motion": "moves the robot (skipped on a real target without --allow-motion)",
        "safety": "safety-stop sequences (§3.3)",
        "error-mode": "error mode entry and reset (§3.3.1)",
    }
)


class Outcome(enum.StrEnum):
    """The verdict taxonomy of interfaces.md: the value is what report.json says."""

    PASSED = "passed"
    DEVIATION = "deviation"
    EXPECTED_DEVIATION = "expected-deviation"
    INFORMATIONAL = "informational"
    BLOCKED = "blocked"
    SKIPPED = "skipped"
    ERROR = "error"


#: Outcomes that are a verdict on the endpoint: only these count a requirement as exercised.
VERDICT_OUTCOMES = frozenset(
    {Outcome.PASSED, Outcome.DEVIATION, Outcome.EXPECTED_DEVIATION, Outcome.INFORMATIONAL}
)


@dataclass(frozen=True)
class Case:
    """One conformance case: a function of a :class:`CaseContext` that reports findings.

    ``id`` is the main requirement id (with a suffix when one requirement has several cases);
    ``needs`` are the run conditions the case cannot do without (``motion``, ``stimulus``,
    ``stimulus:<name>``, ``deactivation``): the engine skips the case, with the reason, when the run
    cannot meet them. ``planned_commands`` optionally lists, for ``--dry-run``, the commands the case
    sends (see ``docs/contracts.md``, Engine); ``budget_s`` is the case's time budget under the
    ``standard`` profile (the profile scales it; the engine ends the case as ``error`` past it).
    """

    id: str
    title: str
    requirements: tuple[str, ...]
    section: str
    markers: frozenset[str]
    needs: frozenset[str]
    func: Callable[[CaseContext], None]
    planned_commands: tuple[str, ...] = ()
    budget_s: float = 20.0


@dataclass(frozen=True)
class CaseResult:
    """What one case came to: its outcome, the findings behind it and, for skips and errors, why."""

    case_id: str
    title: str
    requirements: tuple[str, ...]
    section: str
    outcome: Outcome
    duration_s: float
    deviations: tuple[Deviation, ...] = ()
    expected: tuple[bool, ...] = ()  # per deviation: matched by the baseline
    notes: tuple[Note, ...] = ()
    reason: str = ""
    detail: str = ""  # for errors: the end of the traceback (suite bugs are found from it)
    markers: frozenset[str] = field(default_factory=frozenset)
    exercised: frozenset[str] = field(default_factory=frozenset)
    transcript_span: tuple[int, int] = (0, 0)  # Recorder.entries[start:end] recorded during the case

    @property
    def ran(self) -> bool:
        """True when the case ran (a skipped case exercised nothing)."""
        return self.outcome is not Outcome.SKIPPED

    @property
    def reached_verdict(self) -> bool:
        """True when the case judged the endpoint (not errored, blocked or skipped)."""
        return self.outcome in VERDICT_OUTCOMES

    @property
    def unexpected_deviations(self) -> tuple[Deviation, ...]:
        return tuple(d for d, known in zip(self.deviations, self.expected, strict=True) if not known)


class SkipCase(Exception):
    """Raised by a case (or by :meth:`CaseContext.require`) when the run cannot perform it."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


class CaseBlocked(Exception):
    """The endpoint's own deviation in a shared set-up keeps the case from its precondition."""

    def __init__(self, blocker: Blocker) -> None:
        super().__init__(blocker.describe())
        self.blocker = blocker


class SuiteError(Exception):
    """The suite itself refused or failed to do something; the case's outcome is ``error``."""


class MotionNotAllowed(SuiteError):
    """A motion (or queued) command was about to leave the suite while motion is not allowed."""


class CaseDeadlineExceeded(SuiteError):
    """The case ran past its time budget; its channels were closed under it."""


class DryRunStop(Exception):
    """Dry run: the case waits for a reply here, so what it would send afterwards is not known."""

    def __init__(self, waiting_for: str) -> None:
        super().__init__(waiting_for)
        self.waiting_for = waiting_for
