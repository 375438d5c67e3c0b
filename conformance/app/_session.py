"""A run whose cases come one at a time: the pytest plugin's items (one per case)."""

from __future__ import annotations

import contextlib
import time
from pathlib import Path
from typing import TYPE_CHECKING

from conformance.app._config import RunConfig
from conformance.app._emulator import bundled_emulator
from conformance.engine import Baseline, Case, CaseResult, Runner, RunRecord, Target, TransportChannelFactory
from conformance.reporting import ReportWriter

if TYPE_CHECKING:
    from conformance.spec import SpecSet


class CaseSession:
    """The target and the runner behind the items: started at the first case, reported at the end.

    ``report_dir`` replaces ``config.report_dir`` (an xdist worker writes to a directory of its own).
    A start failure of the bundled emulator is a ``UsageError`` (app/_emulator.py).
    """

    def __init__(
        self, config: RunConfig, specs: SpecSet, baseline: Baseline, *, report_dir: Path | None = None
    ) -> None:
        self.config = config
        self.specs = specs
        self.baseline = baseline
        self.report_dir = report_dir if report_dir is not None else config.report_dir
        self.record: RunRecord | None = None
        self._runner: Runner | None = None
        self._stack = contextlib.ExitStack()

    def _target(self) -> Target:
        if self.config.target is None:
            return self._stack.enter_context(bundled_emulator(robot=self.config.robot))
        return self.config.given_target()

    def _start(self) -> Runner:
        target = self._target()
        runner = Runner(
            specs=self.specs,
            target=target,
            options=self.config.run_options(emulated=target.emulated),
            factory=TransportChannelFactory(target),
            baseline=self.baseline,
        )
        self.record = runner.new_record([])
        unreachable = runner.connect()
        if unreachable is not None:
            self.record.error = f"cannot reach {target.host}:{target.control_port}: {unreachable}"
        return runner

    def run_case(self, case: Case) -> CaseResult:
        """Run ``case`` (starting the run at the first one) and keep its result for the report."""
        if self._runner is None:
            self._runner = self._start()
        assert self.record is not None
        result = self._runner.run_case(case)
        self.record.cases.append(case)
        self.record.results.append(result)
        return result

    def finish(self) -> None:
        """Close the run, write the report (when there is a report directory), stop the emulator."""
        try:
            if self._runner is not None and self.record is not None:
                self._runner.close()
                self.record.finished_monotonic = time.monotonic()
                if self.report_dir is not None:
                    ReportWriter(self.report_dir).write(self.record, final=True)
        finally:
            self._stack.close()
