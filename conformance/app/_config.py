"""One run configuration, whoever asks for the run: the command line (``run``, ``replay``) or the plugin.

Each front end maps its own options onto :class:`RunConfig` in one place (``cli.run_config``,
``pytest_plugin.run_config``); the values are checked here, once, so that a bad value gets the same
one-line message (with the front end's own option name) and exit 2 from both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from conformance.checks import select_checks
from conformance.engine import (
    Profile,
    RunOptions,
    SelectionError,
    Target,
    compile_selection,
    velocity_percent,
)

#: TCP ports (the stimulus port too): 0 is allowed and means "let the system choose" (tests).
_PORT_RANGE = range(0, 65536)


class ConfigError(ValueError):
    """A value of the run configuration that cannot be used; ``field`` is the :class:`RunConfig` field.

    Front ends render it as ``<their option name>: <problem>`` (one line on stderr, exit 2).
    """

    def __init__(self, field: str, problem: str) -> None:
        super().__init__(f"{field}: {problem}")
        self.field = field
        self.problem = problem


def names_option(text: str | None) -> tuple[str, ...] | None:
    """``NAME,NAME,…`` as ``--checks`` / ``--exclude-checks`` take it; ``None`` when the option is not
    given. The names are checked by :class:`RunConfig` (one place for every front end)."""
    if text is None:
        return None
    return tuple(item.strip() for item in text.split(",") if item.strip())


@dataclass(frozen=True)
class RunConfig:
    """What a conformance run is asked to do (interfaces.md, "CLI"); checked when it is built."""

    #: The endpoint's address; ``None`` runs against the bundled emulator on free loopback ports.
    target: str | None = None
    #: Control and monitoring ports of ``target`` (ignored for the bundled emulator).
    control_port: int = 10000
    monitor_port: int = 10001
    #: The endpoint's stimulus port (emulators only); ``None``: sequences that need one are skipped.
    stimulus_port: int | None = None
    #: Where report.json, report.html, junit.xml and capture.pcap go; ``None`` writes no report (the
    #: plugin without ``--conformance-report-dir``; the command line always has one).
    report_dir: Path | None = None
    #: How hard the run looks (time budgets, Hypothesis examples).
    profile: Profile = Profile.STANDARD
    #: Seed of every generated value, so that a run can be repeated.
    seed: int = 0
    #: Motion on a real target (the bundled emulator always moves).
    allow_motion: bool = False
    #: Joint velocity of suite motion in percent, in (0, 100]; ``None``: the target's default.
    velocity_percent: float | None = None
    #: The run ends after this many seconds whatever the endpoint does; ``None``: the profile's bound.
    max_duration_s: float | None = None
    #: Known deviations (a baseline file or a previous report.json): they become expected deviations.
    baseline: Path | None = None
    #: ``--select`` expression (engine/_select.py); ``None`` runs every case.
    select: str | None = None
    #: Only list the selected cases (``--list``).
    list_only: bool = False
    #: Print what each case would send, connecting to nothing (``--dry-run``).
    dry_run: bool = False
    #: Another spec directory than the bundled ``specs/``.
    specs_dir: Path | None = None
    #: The robot profile the run is about (``--robot``): a model of ``specs/robots/`` or the path of a
    #: profile file (``fixtures/robots/ts400.yaml``). ``None``: the model the target's banner names
    #: when ``specs/robots/`` has its profile, else the primary model (MCS500). The bundled emulator
    #: acts as this profile.
    robot: str | None = None
    #: Names or globs of the checks to apply (``--checks``); ``None`` applies every registered check.
    checks: tuple[str, ...] | None = None
    #: Names or globs of checks not to apply (``--exclude-checks``), taken away from ``checks``.
    exclude_checks: tuple[str, ...] = ()
    #: Hypothesis' example database of the generated cases (``--examples-db``); ``None``: none is kept.
    examples_db: Path | None = None
    #: Shrink failing generated examples on a target other than the bundled emulator (``--shrink``).
    shrink: bool = False
    #: A baseline entry that no longer deviates does not fail the run (``--allow-stale``).
    allow_stale: bool = False
    #: The console: -1 ``-q``, 0 normal, 1 ``-v`` (reporting/_console.py).
    verbosity: int = 0

    def __post_init__(self) -> None:
        if self.target is not None and not self.target.strip():
            raise ConfigError("target", "an empty host name")
        ports = (
            ("control_port", self.control_port),
            ("monitor_port", self.monitor_port),
            ("stimulus_port", self.stimulus_port),
        )
        for field, port in ports:
            if port is not None and port not in _PORT_RANGE:
                raise ConfigError(field, f"port out of range 0-65535: {port}")
        try:
            velocity_percent(self.velocity_percent, emulated=True)
        except ValueError as error:
            raise ConfigError("velocity_percent", str(error)) from None
        if self.robot is not None and not self.robot.strip():
            raise ConfigError("robot", "an empty robot model")
        bound = self.max_duration_s
        if bound is not None and not (math.isfinite(bound) and bound > 0):
            raise ConfigError("max_duration_s", f"must be a number of seconds more than 0, not {bound:g}")
        if self.examples_db is not None and self.examples_db.exists() and not self.examples_db.is_dir():
            raise ConfigError("examples_db", f"not a directory: {self.examples_db}")
        if self.select is not None:
            try:
                compile_selection(self.select)
            except SelectionError as error:
                raise ConfigError("select", str(error)) from None
        try:
            self.selected_checks()
        except KeyError as error:
            field = "checks" if self.checks is not None and _unknown(self.checks) else "exclude_checks"
            raise ConfigError(field, str(error.args[0]) if error.args else str(error)) from None

    def selected_checks(self) -> frozenset[str] | None:
        """The names of the checks this run applies; ``None`` when it applies every registered check.

        Raises ``KeyError`` for a name or glob that matches no registered check (checks/_registry.py).
        """
        if self.checks is None and not self.exclude_checks:
            return None
        includes = list(self.checks) if self.checks is not None else ["all"]
        return select_checks([*includes, *(f"-{name}" for name in self.exclude_checks)])

    def given_target(self) -> Target:
        """The endpoint ``target`` names; only for a run that has one (``None`` is the bundled emulator,
        whose ports are known when it starts: ``app.bundled_emulator``)."""
        if self.target is None:
            raise ValueError("the run has no --target: its target is the bundled emulator")
        return Target(
            host=self.target,
            control_port=self.control_port,
            monitor_port=self.monitor_port,
            stimulus_port=self.stimulus_port,
            emulated=False,
        )

    def run_options(self, *, emulated: bool) -> RunOptions:
        """The engine's options for a run against a target that is (or is not) the bundled emulator."""
        return RunOptions(
            allow_motion=self.allow_motion,
            profile=self.profile,
            seed=self.seed,
            velocity_percent=velocity_percent(self.velocity_percent, emulated),
            dry_run=self.dry_run,
            max_duration_s=self.max_duration_s,
            checks=self.selected_checks(),
            examples_db=str(self.examples_db) if self.examples_db is not None else None,
            shrink=True if self.shrink else None,  # None: shrink only against the bundled emulator
        )


def _unknown(patterns: tuple[str, ...]) -> bool:
    """True when one of ``patterns`` matches no registered check."""
    for pattern in patterns:
        try:
            select_checks([pattern])
        except KeyError:
            return True
    return False
