"""The application layer: the composition root of every sub-command and of the pytest plugin.

It sits above the suite, the reporting, the emulator, capture analysis and transcripts and wires them
to the engine, which knows none of them. The front ends (``conformance.cli``, ``conformance.pytest_plugin``)
only map their options onto a :class:`RunConfig` and call in here.
"""

from conformance.app._commands import analyze, emulate, list_checks, spec_coverage, spec_lint
from conformance.app._config import ConfigError, RunConfig
from conformance.app._emulator import UsageError, bundled_emulator
from conformance.app._replay import lint_replay, replay
from conformance.app._run import (
    DEFAULT_REPORT_DIR,
    CaseCollector,
    load_run_baseline,
    load_specs,
    run_suite,
    write_refusal_report,
)
from conformance.app._session import CaseSession

__all__ = [
    "DEFAULT_REPORT_DIR",
    "CaseCollector",
    "CaseSession",
    "ConfigError",
    "RunConfig",
    "UsageError",
    "analyze",
    "bundled_emulator",
    "emulate",
    "lint_replay",
    "list_checks",
    "load_run_baseline",
    "load_specs",
    "replay",
    "run_suite",
    "spec_coverage",
    "spec_lint",
    "write_refusal_report",
]
