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
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from typing import TYPE_CHECKING, Any, Protocol

from conformance.checks._findings import merge_findings
from conformance.checks._liveness import silence_while_alive
from conformance.checks._registry import check_enabled
from conformance.engine._baseline import Baseline, BaselineEntry
from conformance.engine._case import (
    VERDICT_OUTCOMES,
    Case,
    CaseBlocked,
    CaseDeadlineExceeded,
    CaseResult,
    DryRunStop,
    Outcome,
    SkipCase,
    SuiteError,
)
from conformance.engine._channels import ChannelFactory, TrackingFactory, describe_error
from conformance.engine._context import CaseContext, ControlSession
from conformance.engine._guard import MotionGuard, motion_command_names
from conformance.engine._memory import RunMemory
from conformance.engine._options import RunOptions, Target
from conformance.engine._waits import WAIT_SECONDS, Wait
from conformance.transcript import Recorder
from conformance.transport import DeadlineExceeded, LinkError

if TYPE_CHECKING:
    from conformance.spec import SpecSet

EXIT_OK = 0
EXIT_DEVIATIONS = 1
EXIT_ERROR = 2

#: After the deadline the case's channels are closed; this long more is given for its thread to end.
DEADLINE_GRACE_S = 2.0
#: Past its deadline a case still has this long (standard profile, scaled) to reach its verdict: its
#: waits end at the deadline, and a silence must then be put to the liveness probe (two waits) before
#: it is called a deviation — the probe's time is not taken from the wait it judges.
VERDICT_GRACE_S = 2 * WAIT_SECONDS[Wait.LIVENESS] + 0.5

#: The firmware version in a banner: "v" then major.minor.patch[.build] ("Connected to MCS500 R1
#: v11.1.4"). The "v" is required: a bare dotted number in a third-party banner is as likely an address.
_VERSION = re.compile(r"(?<![\w.])v(\d+\.\d+\.\d+(?:\.\d+)?)(?![\w.]*\d)")
#: A model name in a banner ("Connected to Meca500 R3 v9.1.0").
_MODEL = re.compile(r"Connected to\s+([A-Za-z]+[0-9]+)", re.IGNORECASE)
#: Liveness probes in a row that get no answer before the endpoint is taken as gone.
GONE_AFTER_FAILED_PROBES = 2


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
    interrupted_by: str | None = None  # "SIGINT" (Ctrl-C) or "SIGTERM"
    select: str | None = None
    baseline: str | None = None
    #: The baseline's entries (stale ones fail the run unless ``allow_stale``: see _baseline).
    known_deviations: Baseline = field(default_factory=Baseline)
    allow_stale: bool = False

    @property
    def duration_s(self) -> float:
        end = self.finished_monotonic if self.finished_monotonic is not None else time.monotonic()
        return end - self.started_monotonic

    @property
    def complete(self) -> bool:
        """Every selected case ran to its result (an interrupted run fills the rest as not run)."""
        return (
            self.finished_monotonic is not None
            and len(self.results) == len(self.cases)
            and not self.interrupted
        )

    def counts(self) -> dict[Outcome, int]:
        counts = dict.fromkeys(Outcome, 0)
        for result in self.results:
            counts[result.outcome] += 1
        return counts

    def exercised_requirements(self) -> set[str]:
        """Requirements on which a case reached a verdict (never those of errored, blocked, skipped)."""
        exercised: set[str] = set()
        for result in self.results:
            if result.reached_verdict:
                exercised |= result.exercised
        return exercised

    def stale_baseline(self) -> list[BaselineEntry]:
        """Baseline entries this run judged that no longer deviate."""
        return self.known_deviations.stale(self.results, self.target.firmware)

    def exit_code(self) -> int:
        """0 = no unexpected deviation, 1 = unexpected deviations (or a stale baseline entry, unless
        allowed), 2 = the run or a case failed."""
        counts = self.counts()
        if counts[Outcome.DEVIATION]:
            return EXIT_DEVIATIONS
        if self.error is not None or counts[Outcome.ERROR] or self.interrupted:
            return EXIT_ERROR
        if not self.allow_stale and self.stale_baseline():
            return EXIT_DEVIATIONS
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
        self.memory = RunMemory()
        self.session = ControlSession(
            self.factory,
            self.recorder,
            self.guard,
            options.connect_timeout_s,
            on_banner=self._learn_banner,
            memory=self.memory,
        )
        self.unreachable: str | None = None
        self._bound_at: float | None = None  # time.monotonic() by which the run ends (set at start)
        self._banner_learnt = False  # the first connection's banner is judged once for the run

    # ------------------------------------------------------------------ endpoint
    def _learn_banner(self, channel: Any) -> None:
        """Banner, firmware and what must be said once: no banner, another model, uncovered firmware."""
        if self._banner_learnt:
            return
        self._banner_learnt = True
        try:
            banner = channel.banner
        except Exception:
            return
        if banner is None:
            if getattr(channel, "banner_missing", False):
                self.target.warnings.append(
                    "the endpoint sent no [3000] banner on the control connection (PROTO-BANNER); "
                    "the run goes on with what it answers"
                )
            return
        text = getattr(banner, "body", None)
        code = getattr(banner, "code", None)
        if text is None:
            raw = getattr(banner, "raw", b"")
            self.target.banner = repr(raw)[:120]
            self.target.warnings.append(
                f"the first message of the control connection is not a message: {raw!r:.80}"
            )
            return
        self.target.banner = f"[{code:04d}][{text}]" if isinstance(code, int) else str(text)
        if code != 3000:
            self.target.warnings.append(
                f"the first message is not the [3000] banner: {self.target.banner:.100}"
            )
            return
        self._judge_banner_identity(str(text))

    def _judge_banner_identity(self, text: str) -> None:
        version = _VERSION.search(text)
        if version is not None and self.target.firmware is None:
            self.target.firmware = version.group(1)
        profile = getattr(self.specs, "robot", None)
        expected_model = str(getattr(profile, "product_type", None) or getattr(profile, "model", "") or "")
        model = _MODEL.search(text)
        if model is not None and expected_model and model.group(1).lower() != expected_model.lower():
            self.target.warnings.append(
                f"the banner names the model {model.group(1)}; the specs are written for {expected_model}: "
                "expect deviations where the models differ"
            )
        firmware = getattr(profile, "firmware", None)
        manual = str(firmware.get("manual_firmware", "")) if isinstance(firmware, Mapping) else ""
        if version is not None and manual and version.group(1).split(".")[0] != manual.split(".")[0]:
            self.target.warnings.append(
                f"the banner names firmware {version.group(1)}; the specs follow firmware "
                f"{manual.split('.')[0]}.x (manual {manual})"
            )

    def connect(self) -> str | None:
        """Open the shared session now; return why the endpoint cannot be reached, or None.

        "Cannot be reached" means no TCP connection could be made (or it was closed before anything
        came): an endpoint that accepts and stays silent is reached, and judged by the cases.
        """
        self.start_clock()
        try:
            self.session.get()
        except Exception as error:
            self.unreachable = describe_error(error)
            return self.unreachable
        return None

    def start_clock(self) -> None:
        """Start the run's bound (``RunOptions.run_bound_s``) if it is not running yet."""
        if self._bound_at is None:
            self._bound_at = time.monotonic() + self.options.run_bound_s

    @property
    def bound_reached(self) -> bool:
        return self._bound_at is not None and time.monotonic() >= self._bound_at

    def close(self) -> None:
        self.session.drop()

    # ------------------------------------------------------------------ cases
    def new_context(self, case: Case, started: float) -> CaseContext:
        deadline = started + self.options.scaled(case.budget_s)
        if self._bound_at is not None:
            deadline = min(deadline, self._bound_at)
        return CaseContext(
            case_id=case.id,
            specs=self.specs,
            target=self.target,
            options=self.options,
            recorder=self.recorder,
            factory=self.factory,
            session=self.session,
            guard=self.guard,
            deadline=deadline,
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
        grace = self.options.scaled(VERDICT_GRACE_S)
        try:
            if not finished.wait(max(0.0, context.deadline + grace - time.monotonic())):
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
        self.start_clock()
        started = time.monotonic()
        mark = self.recorder.mark()
        context = self.new_context(case, started)
        if self.unreachable is None and self.factory.endpoint_gone:
            self.unreachable = f"the endpoint is gone ({self.factory.last_failure})"
        if self.unreachable is None and self.memory.failed_probes >= GONE_AFTER_FAILED_PROBES:
            self.unreachable = (
                f"the endpoint stopped answering: {GONE_AFTER_FAILED_PROBES} liveness probes in a row "
                "(GetStatusRobot, a new control connection) got nothing"
            )
        if self.bound_reached and not self.options.dry_run:
            return self._result(
                case,
                Outcome.ERROR,
                started,
                mark,
                context,
                f"not run: the run reached its bound of {self.options.run_bound_s:g} s "
                "(--max-duration; the endpoint is too slow or too silent to finish in it)",
                ran=False,
            )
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
            if self.bound_reached:
                reason = f"deadline exceeded: the run reached its bound of {self.options.run_bound_s:g} s"
            return self._result(case, Outcome.ERROR, started, mark, context, reason, detail=execution.detail)
        if isinstance(escaped, CaseBlocked):
            return self._blocked(case, started, mark, context, escaped)
        if isinstance(escaped, DeadlineExceeded) and not isinstance(escaped, CaseDeadlineExceeded):
            return self._silence(case, started, mark, context, escaped, execution.detail)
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

    def _blocked(
        self, case: Case, started: float, mark: int, context: CaseContext, blocked: CaseBlocked
    ) -> CaseResult:
        """The endpoint's deviation in a shared set-up stopped the case.

        The case in which the deviation was found reports it (outcome ``deviation``, saying it could
        not go on); every later case that needs the same set-up is ``blocked``, naming that case.
        """
        if context.deviations:
            result = self._verdict(case, started, mark, context)
            return _with_reason(result, f"could not go on: {blocked.blocker.describe()}")
        return self._result(case, Outcome.BLOCKED, started, mark, context, blocked.blocker.describe())

    def _silence(
        self,
        case: Case,
        started: float,
        mark: int,
        context: CaseContext,
        silence: DeadlineExceeded,
        detail: str,
    ) -> CaseResult:
        """A required message did not come: the endpoint's deviation if it is alive, else a link error."""
        if self.options.dry_run:
            return self._result(case, Outcome.ERROR, started, mark, context, _error_reason(silence), detail)
        if context.remaining() <= 0.02:  # the wait was cut short by the case's deadline: not a verdict
            budget = self.options.scaled(case.budget_s)
            reason = (
                f"deadline exceeded: the case's time budget of {budget:g} s ran out while waiting ({silence})"
            )
            self.session.drop()
            return self._result(case, Outcome.ERROR, started, mark, context, reason, detail)
        alive = self.session.probe_alive(self.options.scaled(WAIT_SECONDS[Wait.LIVENESS]))
        self.session.drop()  # whatever the case waited for may still come: start the next case afresh
        if alive is None:
            reason = f"{_error_reason(silence)}; the endpoint did not answer the liveness probe either"
            return self._result(case, Outcome.ERROR, started, mark, context, reason, detail)
        requirement = silence.requirement or (case.requirements[0] if case.requirements else case.id)
        if not check_enabled(silence_while_alive.name, self.options.checks):
            # Never a pass for what was not judged: the silence stays the suite's open question.
            reason = f"{_error_reason(silence)}; not judged: the check {silence_while_alive.name} is left out"
            return self._result(case, Outcome.ERROR, started, mark, context, reason, detail)
        context.report(*silence_while_alive(requirement, silence.awaited, silence.timeout, alive))
        return self._verdict(case, started, mark, context)

    def _verdict(self, case: Case, started: float, mark: int, context: CaseContext) -> CaseResult:
        deviations = tuple(context.deviations)
        expected = tuple(
            self.baseline.expects(case.id, d.requirement, self.target.firmware) for d in deviations
        )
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
        found = merge_findings(tuple(context.deviations) if deviations is None else deviations)
        if expected is not None and len(expected) != len(found):
            expected = tuple(
                self.baseline.expects(case.id, d.requirement, self.target.firmware) for d in found
            )
        return CaseResult(
            case_id=case.id,
            title=case.title,
            requirements=case.requirements,
            section=case.section,
            outcome=outcome,
            duration_s=time.monotonic() - started,
            deviations=found,
            expected=expected if expected is not None else tuple(False for _ in found),
            notes=merge_findings(tuple(context.notes)),
            reason=reason,
            detail=detail,
            markers=case.markers,
            exercised=(
                frozenset(case.requirements) | frozenset(context.exercised)
                if ran and outcome in VERDICT_OUTCOMES
                else frozenset()
            ),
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
            known_deviations=self.baseline,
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
                except KeyboardInterrupt as stop:
                    result = CaseResult(
                        case.id, case.title, case.requirements, case.section, Outcome.ERROR, 0.0,
                        reason=f"the run was interrupted ({interruption(stop)})", markers=case.markers,
                    )  # fmt: skip
                    run.results.append(result)
                    raise
                run.results.append(result)
                for listener in self.listeners:
                    listener.case_finished(run, result, index)
        except KeyboardInterrupt as stop:
            run.interrupted = True
            run.interrupted_by = signal_name(stop)
            run.error = run.error or f"the run was interrupted ({interruption(stop)})"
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


class Terminated(KeyboardInterrupt):
    """SIGTERM, turned into an interruption so that the run ends as on Ctrl-C: report, junit, pcap."""

    signal_name = "SIGTERM"


def signal_name(stop: BaseException) -> str:
    return str(getattr(stop, "signal_name", "SIGINT"))


def interruption(stop: BaseException) -> str:
    """How the run was stopped, for a reason line: "Ctrl-C" or "SIGTERM"."""
    name = signal_name(stop)
    return "Ctrl-C" if name == "SIGINT" else name


def _with_reason(result: CaseResult, reason: str) -> CaseResult:
    return replace(result, reason=reason)


def _error_reason(error: BaseException) -> str:
    """``error`` outcome reason: link and suite failures in their own words, anything else as a suite bug."""
    if isinstance(error, SuiteError):
        return f"suite error: {describe_error(error)}"
    if isinstance(error, LinkError | OSError):
        return f"link error: {describe_error(error)}"
    return f"internal error in the case: {describe_error(error)}"
