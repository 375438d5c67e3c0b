"""``meca-conformance run`` and ``replay``: specs, cases, target, runner and reports wired together.

The engine below only runs cases and emits events to listeners; this module chooses the target (the
bundled emulator or ``RunConfig.target``), the reports and the console, and turns what the user asked
for wrongly into one line on stderr and exit 2.
"""

from __future__ import annotations

import contextlib
import signal
import socket
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn, TextIO

from conformance.app._config import RunConfig
from conformance.app._emulator import UsageError, bundled_emulator
from conformance.engine import (
    EXIT_ERROR,
    EXIT_OK,
    Baseline,
    BaselineError,
    Case,
    DryChannelFactory,
    DryLog,
    Outcome,
    Runner,
    RunOptions,
    RunRecord,
    SelectionError,
    SuiteError,
    Target,
    Terminated,
    TransportChannelFactory,
    interruption,
    load_baseline,
    printable,
    select_cases,
    signal_name,
)
from conformance.reporting import ConsoleProgress, ReportWriter, print_summary
from conformance.transcript import Recorder

if TYPE_CHECKING:
    from conformance.spec import SpecSet

PROG = "meca-conformance"
#: Where the command line writes the report when no ``--report-dir`` is given (interfaces.md).
DEFAULT_REPORT_DIR = Path("conformance-report")

#: How the engine's warning about a banner naming another model than the specs' begins (engine/_runner.py).
MODEL_WARNING = "the banner names the model "

#: Gives the cases of a run from the loaded specs (the suite's ``collect_cases``, or replayed transcripts).
CaseCollector = Callable[["SpecSet"], Sequence[Case]]


def load_specs(config: RunConfig) -> SpecSet:
    """The specs of ``config.specs_dir`` (default: the bundled ones); a :class:`UsageError` when they
    do not load. The loader is looked up when called (a test may replace it), and the spec package with
    its schemas is imported only by a run that loads specs (not by the plugin's start-up)."""
    from conformance import spec

    try:
        loaded = spec.load_specs(config.specs_dir)
    except spec.SpecError as error:
        raise UsageError(f"the specs do not load: {error}") from None
    try:
        return spec.select_robot(loaded, config.robot)
    except spec.SpecError as error:
        raise UsageError(f"--robot {config.robot}: {error}") from None


def robot_of_banner(config: RunConfig, specs: SpecSet, banner: str | None) -> SpecSet | None:
    """The specs about the robot a target's banner names, when no ``--robot`` was given and
    ``specs/robots/`` has a profile for that model other than the one the cases were made for."""
    from conformance import spec

    if config.robot is not None or banner is None or not isinstance(specs, spec.SpecSet):
        return None  # a test's stand-in specs (not a SpecSet) name no profiles
    named = spec.robot_named_by_banner(specs, banner)
    return specs.for_robot(named) if named is not None and named.model != specs.robot.model else None


def _collect_suite(specs: SpecSet) -> Sequence[Case]:
    from conformance.suite import collect_cases

    cases: Sequence[Case] = collect_cases(specs)
    return cases


def load_run_baseline(path: Path | None) -> Baseline:
    """The known deviations of ``path`` (empty without one); a :class:`UsageError` when it does not read."""
    if path is None:
        return Baseline()
    try:
        return load_baseline(path)
    except BaselineError as error:
        raise UsageError(str(error)) from None


def run_suite(
    config: RunConfig,
    *,
    specs: SpecSet | None = None,
    collect: CaseCollector | None = None,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """Run the cases as ``config`` says; return the exit code (0 conformant, 1 deviations, 2 error).

    ``specs`` and ``collect`` replace the spec loader and :func:`conformance.suite.collect_cases`
    (``replay`` collects transcripts this way; tests run the engine on a few fake cases).
    """
    stdout = out if out is not None else sys.stdout
    stderr = err if err is not None else sys.stderr
    try:
        loaded = specs if specs is not None else load_specs(config)
        cases = list((collect or _collect_suite)(loaded))
        try:
            selected = select_cases(cases, config.select)
        except SelectionError as error:  # RunConfig compiled it already: only a collector's odd case ids
            raise UsageError(f"--select: {error}") from None
        if not selected:
            raise UsageError(f"no case matches --select {config.select!r} (see --list)")
        if config.list_only:
            _print_list(selected, stdout)
            return EXIT_OK
        baseline = load_run_baseline(config.baseline)
        if config.dry_run:
            return _dry_run(config, loaded, selected, stdout)
        return _live_run(config, loaded, selected, baseline, stdout, stderr, collect or _collect_suite)
    except UsageError as error:
        stderr.write(f"{PROG}: error: {error}\n")
        if not (config.list_only or config.dry_run):
            write_refusal_report(config, str(error), stderr)
        return EXIT_ERROR


def write_refusal_report(config: RunConfig, message: str, err: TextIO) -> None:
    """A run refused before it started (specs that do not load, a baseline that does not read, a
    selection of nothing, a bad option value) still leaves report.json, junit.xml and capture.pcap
    saying why, so a CI job that collects them finds the error instead of nothing."""
    report_dir = config.report_dir
    if report_dir is None:
        return
    if config.target is None:
        target = Target("127.0.0.1", 0, 0, stimulus_port=None, emulated=True)
    else:
        target = config.given_target()
    record = RunRecord(specs=None, target=target, options=RunOptions(), recorder=Recorder())
    record.error = message
    record.finished_monotonic = record.started_monotonic
    try:
        ReportWriter(report_dir).write(record, final=True)
    except OSError as error:  # the report directory itself is the problem: the one line above says so
        err.write(f"{PROG}: report not written to {report_dir}: {error.strerror or error}\n")


def _print_list(cases: Sequence[Case], out: TextIO) -> None:
    width = max(len(case.id) for case in cases)
    for case in cases:
        out.write(f"{case.id:<{width}}  {case.title}\n")


# -------------------------------------------------------------------------------------------------- dry run


@contextlib.contextmanager
def _no_network() -> Iterator[None]:
    """While a dry run goes on, a case that connects around its context gets a suite error instead.

    Cases are to open connections only through the context (which hands out recording channels in a
    dry run); this makes "a dry run connects to nothing" hold even for a case that does not.
    """

    def refuse(*args: object, **kwargs: object) -> NoReturn:
        raise SuiteError("dry run: the case tried to open a connection around its CaseContext")

    create_connection, connect, connect_ex = (
        socket.create_connection,
        socket.socket.connect,
        socket.socket.connect_ex,
    )
    socket.create_connection = refuse
    socket.socket.connect = refuse  # type: ignore[method-assign]
    socket.socket.connect_ex = refuse  # type: ignore[method-assign]
    try:
        yield
    finally:
        socket.create_connection = create_connection
        socket.socket.connect = connect  # type: ignore[method-assign]
        socket.socket.connect_ex = connect_ex  # type: ignore[method-assign]


def _dry_run(config: RunConfig, specs: SpecSet, cases: Sequence[Case], out: TextIO) -> int:
    """Print what each case would send, connecting to nothing (docs/contracts.md, "Dry run")."""
    with _no_network():
        return _dry_run_cases(config, specs, cases, out)


def _dry_run_cases(config: RunConfig, specs: SpecSet, cases: Sequence[Case], out: TextIO) -> int:
    if config.target is None:
        # The bundled emulator is not started: its ports would be chosen at start, so show placeholders.
        target = Target("127.0.0.1", 0, 0, stimulus_port=0, emulated=True)
    else:
        target = config.given_target()
    options = config.run_options(emulated=target.emulated)
    log = DryLog()
    runner = Runner(specs=specs, target=target, options=options, factory=DryChannelFactory(log))
    where = "the bundled emulator" if target.emulated else f"{target.host}:{target.control_port}"
    out.write(f"dry run against {where}: commands each case would send (nothing is connected)\n")
    for case in cases:
        log.clear()
        result = runner.run_case(case)
        out.write(f"\n{case.id}  {case.title}\n")
        if case.planned_commands:
            for command in case.planned_commands:
                out.write(f"    plan  {command}\n")
        for channel, text in log.sent:
            out.write(f"    {channel:<8}{text}\n")
        if result.outcome is Outcome.SKIPPED:
            out.write(f"    (skipped: {result.reason})\n")
        elif result.outcome is Outcome.ERROR:
            out.write(f"    (stops: {result.reason})\n")
        elif result.reason:
            out.write(f"    (then {result.reason}; later commands depend on the replies)\n")
    runner.close()
    return EXIT_OK


# -------------------------------------------------------------------------------------------------- live run


@contextlib.contextmanager
def _sigterm_interrupts() -> Iterator[None]:
    """While the run goes on, SIGTERM stops it as Ctrl-C does: the report says ``interrupted`` and the
    capture is written (a CI job that times out sends SIGTERM)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def terminate(signum: int, frame: object) -> None:
        raise Terminated()

    previous = signal.signal(signal.SIGTERM, terminate)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _live_run(
    config: RunConfig,
    specs: SpecSet,
    cases: Sequence[Case],
    baseline: Baseline,
    out: TextIO,
    err: TextIO,
    collect: CaseCollector,
) -> int:
    report_dir = config.report_dir if config.report_dir is not None else DEFAULT_REPORT_DIR
    try:
        report_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(
            f"cannot create the report directory {report_dir}: {error.strerror or error}"
        ) from None

    target_context: contextlib.AbstractContextManager[Target]
    if config.target is None:
        target_context = bundled_emulator(robot=config.robot)
    else:
        target_context = contextlib.nullcontext(config.given_target())
    with target_context as target:
        options = config.run_options(emulated=target.emulated)
        writer = ReportWriter(report_dir)
        runner = Runner(
            specs=specs,
            target=target,
            options=options,
            factory=TransportChannelFactory(target),
            baseline=baseline,
            listeners=[writer],
        )
        record = runner.new_record(cases)
        record.select = config.select
        record.baseline = str(config.baseline) if config.baseline is not None else None
        record.allow_stale = config.allow_stale  # stale baseline entries fail the run unless allowed
        try:
            with _sigterm_interrupts():
                unreachable = runner.connect()
                if unreachable is not None:
                    record.error = f"cannot reach {target.host}:{target.control_port}: {unreachable}"
                    err.write(f"{PROG}: error: {record.error}\n")
                else:
                    about_banner = robot_of_banner(config, specs, target.banner)
                    if about_banner is not None:  # the cases are made again for the model it names
                        specs = runner.specs = record.specs = about_banner
                        cases = select_cases(list(collect(specs)), config.select)
                        record.cases = list(cases)
                        # The model the banner names is now the one the cases are made for.
                        target.warnings[:] = [w for w in target.warnings if not w.startswith(MODEL_WARNING)]
                    for warning in target.warnings:  # said once, before the first case
                        err.write(f"{PROG}: warning: {printable(warning)}\n")
                    runner.listeners.append(ConsoleProgress(err, config.verbosity))
                runner.run(cases, record)
        except KeyboardInterrupt as stop:
            record.interrupted = True
            record.interrupted_by = signal_name(stop)
            record.error = record.error or f"the run was interrupted ({interruption(stop)})"
        finally:
            writer.write(record, final=True)
        print_summary(record, out, report_dir, level=config.verbosity)
        return record.exit_code()
