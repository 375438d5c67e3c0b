"""The runner: runs cases one at a time against one endpoint, each under a deadline, and keeps going.

Each case runs in a worker thread while the runner waits on it with the case's deadline (an event with a
deadline, never a fixed sleep). Past the deadline the runner closes the case's channels, which unblocks
whatever the case waits on, and records ``error``. Whatever escapes a case other than a skip is the
suite's or the link's failure, recorded as ``error`` and never blamed on the endpoint; the shared control
session is then dropped so the next case starts on a fresh connection. When connects fail several times
in a row the endpoint is taken as gone and the remaining cases are recorded as ``error`` at once, so a
dead robot costs seconds, not the whole budget of every case.
"""

from __future__ import annotations

import re
import threading
import time
import traceback
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import TYPE_CHECKING, Any, Protocol

from conformance.engine._baseline import Baseline
from conformance.engine._case import Case, CaseResult, DryRunStop, Outcome, SkipCase, SuiteError
from conformance.engine._channels import ChannelFactory, TrackingFactory, describe_error
from conformance.engine._context import CaseContext, ControlSession
from conformance.engine._guard import MotionGuard, motion_command_names
from conformance.engine._options import RunOptions, Target
from conformance.transcript import Recorder
from conformance.transport import LinkError

if TYPE_CHECKING:
    from conformance.spec import SpecSet

EXIT_OK = 0
EXIT_DEVIATIONS = 1
EXIT_ERROR = 2

#: After the deadline the case's channels are closed; this long more is given for its thread to end.
DEADLINE_GRACE_S = 2.0

_VERSION = re.compile(r"(\d+(?:\.\d+){2,})")


@dataclass
class RunRecord:
    """Everything a report needs about a run; filled in while the run goes on."""

    specs: Any
    target: Target
    options: RunOptions
    recorder: Recorder
    cases: list[Case] = field(default_factory=list)
    results: list[CaseResult] = field(default_factory=list)
    started_at: datetime = field(default_factory=lambda: datetime.now(UTC))
    started_monotonic: float = field(default_factory=time.monotonic)
    finished_monotonic: float | None = None
    error: str | None = None  # the run as a whole failed (unreachable endpoint, interrupted …)
    interrupted: bool = False
    select: str | None = None
    baseline: str | None = None

    @property
    def duration_s(self) -> float:
        end = self.finished_monotonic if self.finished_monotonic is not None else time.monotonic()
        return end - self.started_monotonic

    @property
    def complete(self) -> bool:
        return self.finished_monotonic is not None and len(self.results) == len(self.cases)

    def counts(self) -> dict[Outcome, int]:
        counts = dict.fromkeys(Outcome, 0)
        for result in self.results:
            counts[result.outcome] += 1
        return counts

    def exercised_requirements(self) -> set[str]:
        exercised: set[str] = set()
        for result in self.results:
            exercised |= result.exercised
        return exercised

    def exit_code(self) -> int:
        """0 = no unexpected deviation, 1 = unexpected deviations, 2 = the run or a case failed."""
        counts = self.counts()
        if counts[Outcome.DEVIATION]:
            return EXIT_DEVIATIONS
        if self.error is not None or counts[Outcome.ERROR] or self.interrupted:
            return EXIT_ERROR
        return EXIT_OK


class RunListener(Protocol):
    """Told about the run as it goes (console progress, incremental report writing)."""

    def run_started(self, run: RunRecord) -> None: ...

    def case_started(self, run: RunRecord, case: Case, index: int) -> None: ...

    def case_finished(self, run: RunRecord, result: CaseResult, index: int) -> None: ...

    def run_finished(self, run: RunRecord) -> None: ...


@dataclass
class _Execution:
    """How a case function ended: ``error`` is what escaped it (None: it returned)."""

    error: BaseException | None = None
    timed_out: bool = False
    detail: str = ""


class Runner:
    """Runs cases against one endpoint through ``factory`` (live transport, dry channels or a fake)."""

    def __init__(
        self,
        *,
        specs: SpecSet | Any,
        target: Target,
        options: RunOptions,
        factory: ChannelFactory,
        recorder: Recorder | None = None,
        baseline: Baseline | None = None,
        listeners: Iterable[RunListener] = (),
        gone_after: int = 3,
    ) -> None:
        self.specs = specs
        self.target = target
        self.options = options
        self.recorder = recorder if recorder is not None else Recorder()
        self.baseline = baseline if baseline is not None else Baseline()
        self.listeners = list(listeners)
        self.factory = TrackingFactory(factory, gone_after=gone_after)
        commands = getattr(specs, "commands", {}) or {}
        self.guard = MotionGuard(
            motion_command_names(commands.values()), allowed=target.emulated or options.allow_motion
        )
        self.session = ControlSession(
            self.factory, self.recorder, self.guard, options.connect_timeout_s, on_banner=self._learn_banner
        )
        self.unreachable: str | None = None

    # ------------------------------------------------------------------ endpoint
    def _learn_banner(self, channel: Any) -> None:
        try:
            banner = channel.banner
        except Exception:
            return
        text = getattr(banner, "body", None)
        code = getattr(banner, "code", None)
        if text is None:
            return
        self.target.banner = f"[{code:04d}][{text}]" if isinstance(code, int) else str(text)
        match = _VERSION.search(str(text))
        if match is not None and self.target.firmware is None:
            self.target.firmware = match.group(1)

    def connect(self) -> str | None:
        """Open the shared session now; return why the endpoint cannot be reached, or None."""
        try:
            self.session.get()
        except Exception as error:
            self.unreachable = describe_error(error)
            return self.unreachable
        return None

    def close(self) -> None:
        self.session.drop()

    # ------------------------------------------------------------------ cases
    def new_context(self, case: Case, started: float) -> CaseContext:
        return CaseContext(
            case_id=case.id,
            specs=self.specs,
            target=self.target,
            options=self.options,
            recorder=self.recorder,
            factory=self.factory,
            session=self.session,
            guard=self.guard,
            deadline=started + self.options.scaled(case.budget_s),
        )

    def execute(self, case: Case, context: CaseContext) -> _Execution:
        """Run the case function in a worker thread, under its deadline; return how it ended."""
        execution = _Execution()
        finished = threading.Event()

        def body() -> None:
            try:
                context.require(*sorted(case.needs))
                case.func(context)
            except BaseException as error:  # reported, never re-raised in the worker
                execution.error = error
                if not isinstance(error, SkipCase | DryRunStop):
                    execution.detail = "".join(traceback.format_exception(error)[-6:])
            finally:
                finished.set()

        worker = threading.Thread(target=body, name=f"case {case.id}", daemon=True)
        worker.start()
        try:
            if not finished.wait(max(0.0, context.deadline - time.monotonic())):
                execution.timed_out = True
                budget = self.options.scaled(case.budget_s)
                context.expire(f"the case ran past its time budget of {budget:g} s")
                self.session.drop()
                finished.wait(DEADLINE_GRACE_S)
        except BaseException:  # Ctrl-C while waiting: stop the case, then let the caller handle it
            context.expire("the run was interrupted")
            self.session.drop()
            finished.wait(DEADLINE_GRACE_S)
            raise
        finally:
            context.close_owned()
        return execution

    def run_case(self, case: Case) -> CaseResult:
        """Run one case and classify how it ended."""
        started = time.monotonic()
        mark = self.recorder.mark()
        context = self.new_context(case, started)
        if self.unreachable is None and self.factory.endpoint_gone:
            self.unreachable = f"the endpoint is gone ({self.factory.last_failure})"
        if self.unreachable is not None:
            try:
                context.require(*sorted(case.needs))
            except SkipCase as skip:
                return self._result(
                    case, Outcome.SKIPPED, started, mark, context, reason=skip.reason, ran=False
                )
            except Exception as error:
                return self._result(
                    case, Outcome.ERROR, started, mark, context, describe_error(error), ran=False
                )
            return self._result(case, Outcome.ERROR, started, mark, context, self.unreachable, ran=False)

        execution = self.execute(case, context)
        escaped = execution.error
        if execution.timed_out:  # execute() has closed the case's channels and dropped the session
            budget = self.options.scaled(case.budget_s)
            reason = f"deadline exceeded: the case ran past its time budget of {budget:g} s"
            return self._result(case, Outcome.ERROR, started, mark, context, reason, detail=execution.detail)
        if isinstance(escaped, SkipCase):
            return self._result(
                case, Outcome.SKIPPED, started, mark, context, reason=escaped.reason, ran=False
            )
        if isinstance(escaped, DryRunStop):
            return self._result(
                case, Outcome.PASSED, started, mark, context, f"waits for {escaped.waiting_for}"
            )
        if escaped is not None:
            self.session.drop()  # a case that failed may have left the session in any state
            return self._result(
                case, Outcome.ERROR, started, mark, context, _error_reason(escaped), execution.detail
            )
        return self._verdict(case, started, mark, context)

    def _verdict(self, case: Case, started: float, mark: int, context: CaseContext) -> CaseResult:
        deviations = tuple(context.deviations)
        expected = tuple(self.baseline.expects(case.id, d.requirement) for d in deviations)
        if deviations and not all(expected):
            outcome = Outcome.DEVIATION
        elif deviations:
            outcome = Outcome.EXPECTED_DEVIATION
        elif context.notes:
            outcome = Outcome.INFORMATIONAL
        else:
            outcome = Outcome.PASSED
        return self._result(case, outcome, started, mark, context, deviations=deviations, expected=expected)

    def _result(
        self,
        case: Case,
        outcome: Outcome,
        started: float,
        mark: int,
        context: CaseContext,
        reason: str = "",
        detail: str = "",
        *,
        ran: bool = True,
        deviations: tuple[Any, ...] | None = None,
        expected: tuple[bool, ...] | None = None,
    ) -> CaseResult:
        found = tuple(context.deviations) if deviations is None else deviations
        return CaseResult(
            case_id=case.id,
            title=case.title,
            requirements=case.requirements,
            section=case.section,
            outcome=outcome,
            duration_s=time.monotonic() - started,
            deviations=found,
            expected=expected if expected is not None else tuple(False for _ in found),
            notes=tuple(context.notes),
            reason=reason,
            detail=detail,
            markers=case.markers,
            exercised=frozenset(case.requirements) | frozenset(context.exercised) if ran else frozenset(),
            transcript_span=(mark, self.recorder.mark()),
        )

    # ------------------------------------------------------------------ runs
    def new_record(self, cases: Sequence[Case]) -> RunRecord:
        return RunRecord(
            specs=self.specs,
            target=self.target,
            options=self.options,
            recorder=self.recorder,
            cases=list(cases),
        )

    def run(self, cases: Sequence[Case], record: RunRecord | None = None) -> RunRecord:
        """Run ``cases`` in order; the record is complete even on Ctrl-C (the rest are marked not run)."""
        run = record if record is not None else self.new_record(cases)
        run.cases = list(cases)
        for listener in self.listeners:
            listener.run_started(run)
        try:
            for index, case in enumerate(cases, start=1):
                for listener in self.listeners:
                    listener.case_started(run, case, index)
                try:
                    result = self.run_case(case)
                except KeyboardInterrupt:
                    result = CaseResult(
                        case.id, case.title, case.requirements, case.section, Outcome.ERROR, 0.0,
                        reason="the run was interrupted (Ctrl-C)", markers=case.markers,
                    )  # fmt: skip
                    run.results.append(result)
                    raise
                run.results.append(result)
                for listener in self.listeners:
                    listener.case_finished(run, result, index)
        except KeyboardInterrupt:
            run.interrupted = True
            run.error = run.error or "the run was interrupted (Ctrl-C)"
        finally:
            self.close()
            run.finished_monotonic = time.monotonic()
            if run.interrupted:
                for case in cases[len(run.results) :]:
                    run.results.append(
                        CaseResult(
                            case.id,
                            case.title,
                            case.requirements,
                            case.section,
                            Outcome.SKIPPED,
                            0.0,
                            reason="not run: the run was interrupted",
                            markers=case.markers,
                        )
                    )
            for listener in self.listeners:
                listener.run_finished(run)
        return run


def _error_reason(error: BaseException) -> str:
    """``error`` outcome reason: link and suite failures in their own words, anything else as a suite bug."""
    if isinstance(error, SuiteError):
        return f"suite error: {describe_error(error)}"
    if isinstance(error, LinkError | OSError):
        return f"link error: {describe_error(error)}"
    return f"internal error in the case: {describe_error(error)}"
