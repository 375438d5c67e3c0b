"""``meca-conformance run``: the composition root that wires specs, cases, target, runner and reports.

This module is the one place in the engine that reaches up into :mod:`conformance.reporting` (lazily,
inside :func:`run_main`): the runner itself only emits events to listeners.
"""

from __future__ import annotations

import argparse
import contextlib
import signal
import socket
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn, TextIO

from conformance.engine._baseline import Baseline, BaselineError, load_baseline
from conformance.engine._case import Case, Outcome, SuiteError
from conformance.engine._channels import DryChannelFactory, DryLog, TransportChannelFactory, describe_error
from conformance.engine._options import Profile, RunOptions, Target, velocity_percent
from conformance.engine._runner import (
    EXIT_ERROR,
    EXIT_OK,
    Runner,
    RunRecord,
    Terminated,
    interruption,
    signal_name,
)
from conformance.engine._select import SelectionError, select_cases
from conformance.engine._wording import printable

if TYPE_CHECKING:
    from conformance.spec import SpecSet

PROG = "meca-conformance"

CaseCollector = Callable[[Any], Sequence[Case]]


class UsageError(Exception):
    """A problem with what the user asked for: one line on stderr, exit 2."""


def _load_specs(args: argparse.Namespace) -> SpecSet:
    from conformance.spec import SpecError, load_specs

    try:
        return load_specs(getattr(args, "specs", None))
    except SpecError as error:
        raise UsageError(f"the specs do not load: {error}") from None


def _collect(specs: Any) -> Sequence[Case]:
    from conformance.suite import collect_cases

    cases: Sequence[Case] = collect_cases(specs)
    return cases


def _options(args: argparse.Namespace, emulated: bool) -> RunOptions:
    try:
        velocity = velocity_percent(getattr(args, "velocity", None), emulated)
    except ValueError as error:
        raise UsageError(f"--velocity: {error}") from None
    return RunOptions(
        allow_motion=bool(getattr(args, "allow_motion", False)),
        profile=Profile(getattr(args, "profile", "standard") or "standard"),
        seed=int(getattr(args, "seed", 0) or 0),
        velocity_percent=velocity,
        dry_run=bool(getattr(args, "dry_run", False)),
        max_duration_s=_max_duration(getattr(args, "max_duration", None)),
    )


def _max_duration(value: object) -> float | None:
    if value is None:
        return None
    try:
        seconds = float(str(value))
    except ValueError:
        raise UsageError(f"--max-duration: not a number of seconds: {value!r}") from None
    if not seconds > 0:
        raise UsageError(f"--max-duration: must be more than 0 s, not {seconds:g}")
    return seconds


def _baseline(args: argparse.Namespace) -> Baseline:
    path = getattr(args, "baseline", None)
    if path is None:
        return Baseline()
    try:
        return load_baseline(Path(path))
    except BaselineError as error:
        raise UsageError(str(error)) from None


def run_main(
    args: argparse.Namespace,
    *,
    specs: Any = None,
    collect: CaseCollector | None = None,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """Run the suite as ``args`` says; return the exit code (0 conformant, 1 deviations, 2 error).

    ``specs`` and ``collect`` replace the spec loader and :func:`conformance.suite.collect_cases`
    (tests run the engine on a few fake cases this way).
    """
    stdout = out if out is not None else sys.stdout
    stderr = err if err is not None else sys.stderr
    try:
        loaded = specs if specs is not None else _load_specs(args)
        cases = list((collect or _collect)(loaded))
        try:
            selected = select_cases(cases, getattr(args, "select", None))
        except SelectionError as error:
            raise UsageError(f"--select: {error}") from None
        if not selected:
            raise UsageError(f"no case matches --select {args.select!r} (see --list)")
        if getattr(args, "list", False):
            _print_list(selected, stdout)
            return EXIT_OK
        baseline = _baseline(args)
        if getattr(args, "dry_run", False):
            return _dry_run(args, loaded, selected, stdout)
        return _live_run(args, loaded, selected, baseline, stdout, stderr)
    except UsageError as error:
        stderr.write(f"{PROG}: error: {error}\n")
        if not (getattr(args, "list", False) or getattr(args, "dry_run", False)):
            _write_error_report(args, str(error), stderr)
        return EXIT_ERROR


def _write_error_report(args: argparse.Namespace, message: str, err: TextIO) -> None:
    """A run refused before it started (specs that do not load, a baseline that does not read, a
    selection of nothing) still leaves report.json, junit.xml and capture.pcap saying why, so a CI job
    that collects them finds the error instead of nothing."""
    from conformance.reporting import ReportWriter
    from conformance.transcript import Recorder

    report_dir = Path(getattr(args, "report_dir", None) or "conformance-report")
    if getattr(args, "target", None) is None:
        target = Target("127.0.0.1", 0, 0, stimulus_port=None, emulated=True)
    else:
        target = _target_from_args(args)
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


def _target_from_args(args: argparse.Namespace) -> Target:
    return Target(
        host=args.target,
        control_port=args.control_port,
        monitor_port=args.monitor_port,
        stimulus_port=getattr(args, "stimulus_port", None),
        emulated=False,
    )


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


def _dry_run(args: argparse.Namespace, specs: Any, cases: Sequence[Case], out: TextIO) -> int:
    """Print what each case would send, connecting to nothing (docs/contracts.md, "Dry run")."""
    with _no_network():
        return _dry_run_cases(args, specs, cases, out)


def _dry_run_cases(args: argparse.Namespace, specs: Any, cases: Sequence[Case], out: TextIO) -> int:
    if getattr(args, "target", None) is None:
        # The bundled emulator is not started: its ports would be chosen at start, so show placeholders.
        target = Target("127.0.0.1", 0, 0, stimulus_port=0, emulated=True)
    else:
        target = _target_from_args(args)
    options = _options(args, target.emulated)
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


@contextlib.contextmanager
def bundled_emulator(**config: Any) -> Iterator[Target]:
    """The reference emulator on free loopback ports, as the run's target (``run`` without --target, the
    pytest plugin, the mutants). ``config`` overrides :class:`EmulatorConfig` fields (e.g. a mutant's
    ``robot_class``). A start failure is a :class:`UsageError` (one line, exit 2), not a traceback."""
    try:
        from conformance.emulator import EmulatorConfig, EmulatorThread
    except ImportError as error:
        raise UsageError(f"the bundled emulator is not available: {error}") from None
    settings: dict[str, Any] = {"host": "127.0.0.1", "control_port": 0, "monitor_port": 0, "stimulus_port": 0}
    emulator = EmulatorThread(EmulatorConfig(**(settings | config)))
    try:
        emulator.start()
    except Exception as error:
        raise UsageError(f"cannot start the bundled emulator: {describe_error(error)}") from None
    try:
        yield Target(
            host=emulator.host,
            control_port=emulator.control_port,
            monitor_port=emulator.monitor_port,
            stimulus_port=emulator.stimulus_port,
            emulated=True,
        )
    finally:
        emulator.stop()


def _live_run(
    args: argparse.Namespace,
    specs: Any,
    cases: Sequence[Case],
    baseline: Baseline,
    out: TextIO,
    err: TextIO,
) -> int:
    from conformance.reporting import ConsoleProgress, ReportWriter, print_summary
    from conformance.reporting._console import verbosity

    report_dir = Path(getattr(args, "report_dir", None) or "conformance-report")
    try:
        report_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(
            f"cannot create the report directory {report_dir}: {error.strerror or error}"
        ) from None

    target_context: contextlib.AbstractContextManager[Target]
    if getattr(args, "target", None) is None:
        target_context = bundled_emulator()
    else:
        target_context = contextlib.nullcontext(_target_from_args(args))
    with target_context as target:
        options = _options(args, target.emulated)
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
        record.select = getattr(args, "select", None)
        record.baseline = str(args.baseline) if getattr(args, "baseline", None) is not None else None
        record.allow_stale = bool(getattr(args, "allow_stale", False))  # issue 13: stale baseline entries
        try:
            with _sigterm_interrupts():
                unreachable = runner.connect()
                if unreachable is not None:
                    record.error = f"cannot reach {target.host}:{target.control_port}: {unreachable}"
                    err.write(f"{PROG}: error: {record.error}\n")
                else:
                    for warning in target.warnings:  # said once, before the first case
                        err.write(f"{PROG}: warning: {printable(warning)}\n")
                    runner.listeners.append(ConsoleProgress.from_args(err, args))  # -q/-v (issue 13)
                runner.run(cases, record)
        except KeyboardInterrupt as stop:
            record.interrupted = True
            record.interrupted_by = signal_name(stop)
            record.error = record.error or f"the run was interrupted ({interruption(stop)})"
        finally:
            writer.write(record, final=True)
        print_summary(record, out, report_dir, level=verbosity(args))
        return record.exit_code()
