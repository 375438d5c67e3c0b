"""pytest plugin: the conformance suite as pytest items, one per case (item name = case id).

Run it as ``pytest --pyargs conformance.suite [--target HOST ...]``. The plugin is registered through
the ``pytest11`` entry point but stays out of the way: it only collects when pytest is pointed at the
suite package (``--conformance-suite`` names another package with a ``collect_cases(specs)``), so a
project's own ``pytest`` run is untouched. It composes with ``-k``, ``-m``, ``-x`` and ``--junitxml``.

xdist: without ``--target`` every worker starts its own bundled emulator, which works. A robot accepts
one control connection at a time, so with ``--target`` the plugin refuses more than one worker.
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest

from conformance.app import CaseSession, ConfigError, RunConfig, UsageError, load_run_baseline, load_specs
from conformance.app._config import names_option
from conformance.engine import CASE_MARKERS, Baseline, Case, CaseResult, Outcome, Profile

if TYPE_CHECKING:
    from conformance.spec import SpecSet

SUITE_PACKAGE = "conformance.suite"
#: How the fields of a RunConfig are spelt as options of this plugin (for the message of a bad value).
OPTION_NAMES = {
    "target": "--target",
    "control_port": "--control-port",
    "monitor_port": "--monitor-port",
    "stimulus_port": "--stimulus-port",
    "report_dir": "--conformance-report-dir",
    "profile": "--conformance-profile",
    "seed": "--conformance-seed",
    "allow_motion": "--allow-motion",
    "velocity_percent": "--conformance-velocity",
    "max_duration_s": "--conformance-max-duration",
    "baseline": "--conformance-baseline",
    "specs_dir": "--conformance-specs",
    "robot": "--conformance-robot",
    "checks": "--conformance-checks",
    "exclude_checks": "--conformance-exclude-checks",
    "examples_db": "--conformance-examples-db",
}
_STATE = pytest.StashKey["_PluginState"]()
_SUITE_DIRECTORY = pytest.StashKey[Path | None]()


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("meca-conformance", "Mecademic TCP/Text API conformance suite")
    group.addoption(
        "--target", default=None, metavar="HOST", help="robot or emulator (default: bundled emulator)"
    )
    group.addoption("--control-port", type=int, default=10000, metavar="N")
    group.addoption("--monitor-port", type=int, default=10001, metavar="N")
    group.addoption("--stimulus-port", type=int, default=None, metavar="N")
    group.addoption("--allow-motion", action="store_true", help="allow motion commands on a real target")
    group.addoption("--conformance-profile", choices=["quick", "standard", "thorough"], default="standard")
    group.addoption("--conformance-seed", type=int, default=0, metavar="N")
    group.addoption("--conformance-examples-db", default=None, metavar="DIR", help="Hypothesis database")
    group.addoption("--conformance-velocity", type=float, default=None, metavar="PERCENT")
    group.addoption(
        "--conformance-max-duration",
        type=float,
        default=None,
        metavar="S",
        help="the conformance items end after S seconds whatever the endpoint does (default 180 s standard)",
    )
    group.addoption("--conformance-baseline", default=None, metavar="FILE", help="known deviations (xfail)")
    group.addoption(
        "--conformance-report-dir",
        default=None,
        metavar="DIR",
        help="also write report.json, junit.xml, pcap",
    )
    group.addoption("--conformance-specs", default=None, metavar="DIR", help="spec directory")
    group.addoption(
        "--conformance-robot",
        default=None,
        metavar="MODEL|FILE",
        help="robot profile: a model of specs/robots/ or a profile file (default mcs500)",
    )
    # Check selection, as `meca-conformance run --checks / --exclude-checks`.
    group.addoption("--conformance-checks", default=None, metavar="NAME,…", help="apply only these checks")
    group.addoption("--conformance-exclude-checks", default=None, metavar="NAME,…", help="leave checks out")
    group.addoption(
        "--conformance-suite",
        default=SUITE_PACKAGE,
        metavar="PACKAGE",
        help="the package collected as the suite (its collect_cases(specs) gives the cases)",
    )


def run_config(config: pytest.Config) -> RunConfig:
    """The run that the plugin's options ask for (raises ConfigError on a bad value)."""

    def path(option: str) -> Path | None:
        value = config.getoption(option)
        return Path(value) if value else None

    return RunConfig(
        target=config.getoption("target"),
        control_port=config.getoption("control_port"),
        monitor_port=config.getoption("monitor_port"),
        stimulus_port=config.getoption("stimulus_port"),
        report_dir=path("conformance_report_dir"),
        profile=Profile(config.getoption("conformance_profile")),
        seed=config.getoption("conformance_seed"),
        allow_motion=config.getoption("allow_motion"),
        velocity_percent=config.getoption("conformance_velocity"),
        max_duration_s=config.getoption("conformance_max_duration"),
        baseline=path("conformance_baseline"),
        specs_dir=path("conformance_specs"),
        robot=config.getoption("conformance_robot"),
        checks=names_option(config.getoption("conformance_checks")),
        exclude_checks=names_option(config.getoption("conformance_exclude_checks")) or (),
        examples_db=path("conformance_examples_db"),
    )


def pytest_configure(config: pytest.Config) -> None:
    for name, text in CASE_MARKERS.items():
        config.addinivalue_line("markers", f"{name.replace('-', '_')}: {text}")
    workers = config.getoption("numprocesses", default=None)
    if config.getoption("target") is not None and workers not in (None, 0, 1):
        raise pytest.UsageError(
            "a robot accepts one control connection: run the conformance suite against --target with one "
            "xdist worker (-n 0 or -n 1)"
        )
    try:
        run = run_config(config)
    except ConfigError as error:
        raise pytest.UsageError(f"{OPTION_NAMES.get(error.field, error.field)}: {error.problem}") from None
    state = _state(config)
    state.run_config = run
    try:
        state.baseline = load_run_baseline(run.baseline)
    except UsageError as error:
        raise pytest.UsageError(f"--conformance-baseline: {error}") from None


def _suite_directory(config: pytest.Config) -> Path | None:
    """The directory of the suite package (found once per session), or None when there is none."""
    if _SUITE_DIRECTORY not in config.stash:
        config.stash[_SUITE_DIRECTORY] = _find_package_directory(str(config.getoption("conformance_suite")))
    return config.stash[_SUITE_DIRECTORY]


def _find_package_directory(name: str) -> Path | None:
    try:
        spec = importlib.util.find_spec(name)
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(next(iter(spec.submodule_search_locations))).resolve()


def pytest_collect_directory(path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    directory = _suite_directory(parent.config)
    if directory is not None and path.resolve() == directory:
        suite: pytest.Collector = ConformanceSuite.from_parent(parent, path=path)
        return suite
    return None


class ConformanceSuite(pytest.Directory):
    """The suite package: its items are the cases of ``collect_cases(specs)``, not its files."""

    def collect(self) -> Iterator[pytest.Item]:
        state = _state(self.config)
        for case in state.cases:
            yield ConformanceItem.from_parent(self, name=case.id, case=case)


class CaseFailed(Exception):
    """A deviation or an error of a case, shown as the case's report (not a Python traceback)."""


class ConformanceItem(pytest.Item):
    def __init__(self, *, case: Case, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.case = case
        for marker in sorted(case.markers):
            self.add_marker(marker.replace("-", "_"))
        for requirement in case.requirements:
            self.extra_keyword_matches.add(requirement)

    def runtest(self) -> None:
        result = _state(self.config).run(self.case)
        self.user_properties.append(("outcome", result.outcome.value))
        for requirement in result.requirements:
            self.user_properties.append(("requirement", requirement))
        if result.outcome is Outcome.SKIPPED:
            pytest.skip(result.reason)
        if result.outcome is Outcome.BLOCKED:
            # Neither a pass nor a failure of its own: the deviation that blocks it fails its own item.
            pytest.skip(result.reason)
        if result.outcome is Outcome.EXPECTED_DEVIATION:
            pytest.xfail("expected deviation (baseline): " + "; ".join(_deviation_lines(result)))
        if result.outcome is Outcome.DEVIATION:
            raise CaseFailed("\n".join(["deviation:", *_deviation_lines(result)]))
        if result.outcome is Outcome.ERROR:
            raise CaseFailed("\n".join(part for part in (f"error: {result.reason}", result.detail) if part))
        if result.outcome is Outcome.INFORMATIONAL:
            notes = [
                f"{n.requirement} ({n.section}): {n.message}; observed: {n.observed}" for n in result.notes
            ]
            self.add_report_section("call", "informational", "\n".join(notes))

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> str:
        if isinstance(excinfo.value, CaseFailed | pytest.UsageError):
            return str(excinfo.value)
        return str(super().repr_failure(excinfo))

    def reportinfo(self) -> tuple[Path, int | None, str]:
        return self.path, None, f"{self.case.id}: {self.case.title}"


def _deviation_lines(result: CaseResult) -> list[str]:
    return [
        f"{d.requirement} ({d.section}): {d.message}; expected {d.expected}; observed {d.observed}"
        for d in result.deviations
    ]


class _PluginState:
    """The run behind the items: specs and cases at collection, the session at the first item."""

    def __init__(self, config: pytest.Config) -> None:
        self.config = config
        #: Built (and refused with a usage error) in pytest_configure, before any item runs.
        self.run_config = RunConfig()
        self.baseline = Baseline()
        self._cases: list[Case] | None = None
        self._specs: SpecSet | None = None
        self._session: CaseSession | None = None

    @property
    def specs(self) -> SpecSet:
        if self._specs is None:
            try:
                self._specs = load_specs(self.run_config)
            except UsageError as error:
                raise pytest.UsageError(f"meca-conformance: {error}") from None
        return self._specs

    @property
    def cases(self) -> list[Case]:
        if self._cases is None:
            module = importlib.import_module(str(self.config.getoption("conformance_suite")))
            self._cases = list(module.collect_cases(self.specs))
        return self._cases

    def run(self, case: Case) -> CaseResult:
        if self._session is None:
            report_dir = self.run_config.report_dir
            worker = getattr(self.config, "workerinput", {}).get("workerid")
            if report_dir is not None and worker:
                report_dir = report_dir / worker
            self._session = CaseSession(self.run_config, self.specs, self.baseline, report_dir=report_dir)
        try:
            return self._session.run_case(case)
        except UsageError as error:
            raise pytest.UsageError(f"meca-conformance: {error}") from None

    def finish(self) -> None:
        if self._session is not None:
            self._session.finish()


def _state(config: pytest.Config) -> _PluginState:
    state = config.stash.get(_STATE, None)
    if state is None:
        state = _PluginState(config)
        config.stash[_STATE] = state
    return state


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    state = session.config.stash.get(_STATE, None)
    if state is not None:
        state.finish()
