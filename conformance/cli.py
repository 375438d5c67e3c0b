"""The ``meca-conformance`` command line (interfaces.md, "CLI"): it parses and dispatches, nothing more.

``run`` and ``replay`` options become one :class:`~conformance.app.RunConfig` (:func:`run_config`,
:func:`replay_config`), which checks the values; every sub-command is carried out by
:mod:`conformance.app`, imported lazily so that ``--version`` and a usage error pay for nothing else.
Usage errors exit 2 with one line on stderr.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from conformance.app import RunConfig

EXIT_OK = 0
EXIT_DEVIATIONS = 1
EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    """argparse that reports a usage error in one line and exits 2 (interfaces.md, exit codes)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        sys.stderr.write(f"meca-conformance: error: {message}\n")
        raise SystemExit(EXIT_USAGE)


def _port(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a port number: {text!r}") from None
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f"port out of range 0-65535: {value}")
    return value


def _percent(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a percentage: {text!r}") from None
    if not 0 < value <= 100:
        raise argparse.ArgumentTypeError(f"percentage out of range (0, 100]: {value:g}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="meca-conformance", description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)

    run = sub.add_parser(
        "run", help="run the conformance suite against an endpoint (default: bundled emulator)"
    )
    run.add_argument("--target", metavar="HOST", help="robot or emulator address (default: bundled emulator)")
    run.add_argument("--control-port", type=_port, default=10000, metavar="N")
    run.add_argument("--monitor-port", type=_port, default=10001, metavar="N")
    run.add_argument("--stimulus-port", type=_port, default=None, metavar="N")
    run.add_argument("--report-dir", type=Path, default=Path("conformance-report"), metavar="DIR")
    run.add_argument("--profile", choices=["quick", "standard", "thorough"], default="standard")
    run.add_argument("--seed", type=int, default=0, metavar="N")
    run.add_argument(
        "--examples-db",
        type=Path,
        default=None,
        metavar="DIR",
        help="Hypothesis example database of the generated cases (their last failures are tried first)",
    )
    run.add_argument(
        "--shrink",
        action="store_true",
        help="shrink failing generated examples on a target other than the bundled emulator",
    )
    run.add_argument("--allow-motion", action="store_true", help="allow motion commands on a real target")
    run.add_argument("--baseline", type=Path, default=None, metavar="FILE")
    run.add_argument("--select", default=None, metavar="EXPR", help="only cases whose id matches EXPR")
    run.add_argument("--list", action="store_true", help="list the cases and exit")
    run.add_argument("--dry-run", action="store_true", help="print every command the run would send")
    run.add_argument(
        "--max-duration",
        type=float,
        default=None,
        metavar="S",
        help="end the run after S seconds whatever the endpoint does (default: 180 s standard, "
        "90 s quick, 540 s thorough)",
    )
    run.add_argument(
        "--velocity",
        type=_percent,
        default=None,
        metavar="PERCENT",
        help="joint velocity of suite motion, %% (default 10 on a real target, 100 on the bundled emulator)",
    )
    run.add_argument("--specs", type=Path, default=None, metavar="DIR", help=argparse.SUPPRESS)
    run.add_argument("--robot", default=None, metavar="MODEL|FILE", help=ROBOT_HELP)
    # Check selection (see `meca-conformance checks`): names or globs, comma-separated.
    run.add_argument("--checks", default=None, metavar="NAME,…", help="apply only these checks")
    run.add_argument("--exclude-checks", default=None, metavar="NAME,…", help="leave these checks out")

    emulate = sub.add_parser("emulate", help="serve the reference emulator (an MCS500 unless --robot)")
    emulate.add_argument("--host", default="127.0.0.1")
    emulate.add_argument("--control-port", type=_port, default=10000, metavar="N")
    emulate.add_argument("--monitor-port", type=_port, default=10001, metavar="N")
    emulate.add_argument("--stimulus-port", type=_port, default=10090, metavar="N")
    emulate.add_argument("--firmware", default=None, metavar="X.Y.Z")
    emulate.add_argument("--state-dir", type=Path, default=None, metavar="DIR")
    emulate.add_argument("--specs", type=Path, default=None, metavar="DIR", help=argparse.SUPPRESS)
    emulate.add_argument(
        "--robot", default=None, metavar="MODEL|FILE", help="act as this robot profile (default mcs500)"
    )

    replay = sub.add_parser(
        "replay", help="run transcripts (docs/transcripts.md) against an endpoint (default: bundled emulator)"
    )
    replay.add_argument("transcripts", nargs="+", type=Path, metavar="TRANSCRIPT.yaml")
    replay.add_argument(
        "--target", metavar="HOST", help="robot or emulator address (default: bundled emulator)"
    )
    replay.add_argument("--control-port", type=_port, default=10000, metavar="N")
    replay.add_argument("--monitor-port", type=_port, default=10001, metavar="N")
    replay.add_argument("--stimulus-port", type=_port, default=None, metavar="N")
    replay.add_argument("--report-dir", type=Path, default=Path("conformance-report"), metavar="DIR")
    replay.add_argument("--profile", choices=["quick", "standard", "thorough"], default="standard")
    replay.add_argument("--allow-motion", action="store_true", help="allow motion commands on a real target")
    replay.add_argument("--baseline", type=Path, default=None, metavar="FILE")
    replay.add_argument("--max-duration", type=float, default=None, metavar="S")
    replay.add_argument("--list", action="store_true", help="list the transcripts and exit")
    replay.add_argument("--dry-run", action="store_true", help="print every command the replay would send")
    replay.add_argument(
        "--lint", action="store_true", help="only validate the transcripts (exit 1 on problems)"
    )
    replay.add_argument("--specs", type=Path, default=None, metavar="DIR", help=argparse.SUPPRESS)
    replay.add_argument("--robot", default=None, metavar="MODEL|FILE", help=ROBOT_HELP)

    analyze = sub.add_parser("analyze", help="judge a pcap or pcapng capture offline (robot and client side)")
    analyze.add_argument("capture", type=Path, metavar="CAPTURE", help="a .pcap or .pcapng file")
    analyze.add_argument("--report-dir", type=Path, default=Path("conformance-report"), metavar="DIR")
    analyze.add_argument(
        "--control-port",
        type=_port,
        default=None,
        metavar="N",
        help="default 10000, else found in the capture",
    )
    analyze.add_argument(
        "--monitor-port",
        type=_port,
        default=None,
        metavar="N",
        help="default 10001, else found in the capture",
    )
    analyze.add_argument(
        "--judge",
        choices=["auto", "robot", "client", "both"],
        default="auto",
        help="which side to judge (auto: both, only the robot in meca-conformance's own capture.pcap)",
    )
    analyze.add_argument("--specs", type=Path, default=None, metavar="DIR", help=argparse.SUPPRESS)
    analyze.add_argument("--robot", default=None, metavar="MODEL|FILE", help=ROBOT_HELP)

    listing = sub.add_parser("checks", help="list every registered check, what it judges and enforces")
    listing.add_argument("--json", action="store_true", help="print the listing as JSON")
    listing.add_argument("--specs", type=Path, default=None, metavar="DIR", help=argparse.SUPPRESS)

    # report --html, diff, baseline update: implemented in conformance.reporting._commands (issue 13).
    report = sub.add_parser("report", help="rebuild report.html from a report.json")
    report.add_argument("report", type=Path, metavar="REPORT_JSON", help="a report.json or its directory")
    report.add_argument("--html", type=Path, default=None, metavar="OUT", help="default: beside REPORT_JSON")
    diff = sub.add_parser("diff", help="compare two report.json: regressions exit 1")
    diff.add_argument("old", type=Path, metavar="OLD_REPORT")
    diff.add_argument("new", type=Path, metavar="NEW_REPORT")
    diff.add_argument("--json", action="store_true", help="print the comparison as JSON")
    baseline = sub.add_parser("baseline", help="write a baseline of known deviations from a report")
    baseline_sub = baseline.add_subparsers(dest="baseline_command", parser_class=_Parser)
    update = baseline_sub.add_parser("update", help="a baseline from REPORT, keeping the reasons of --from")
    update.add_argument("report", type=Path, metavar="REPORT")
    update.add_argument("--from", dest="from_baseline", type=Path, default=None, metavar="OLD_BASELINE")
    update.add_argument(
        "--output", type=Path, default=None, metavar="FILE", help="default: OLD_BASELINE, else stdout"
    )
    update.add_argument("--reason", default=None, metavar="TEXT", help="the reason of entries new in REPORT")
    for command in (run, replay):
        command.add_argument(
            "--allow-stale", action="store_true", help="a stale baseline entry does not fail"
        )
        loudness = command.add_mutually_exclusive_group()
        loudness.add_argument(
            "-q", "--quiet", action="store_true", help="only what did not pass; short summary"
        )
        loudness.add_argument("-v", "--verbose", action="store_true", help="every case and every finding")

    spec = sub.add_parser("spec", help="lint the YAML specs or print their coverage")
    spec_sub = spec.add_subparsers(dest="spec_command", parser_class=_Parser)
    for name, text in (("lint", "validate specs/ (schemas and cross-checks)"), ("coverage", "counts")):
        p = spec_sub.add_parser(name, help=text)
        p.add_argument("--specs", type=Path, default=None, metavar="DIR", help="spec directory")
    return parser


#: ``--robot`` of run, replay and analyze (RunConfig.robot).
ROBOT_HELP = (
    "robot profile: a model of specs/robots/ or a profile file "
    "(default: the model the banner names, else mcs500)"
)

#: How the fields of a RunConfig are spelt on this command line (for the message of a bad value).
OPTION_NAMES = {
    "target": "--target",
    "control_port": "--control-port",
    "monitor_port": "--monitor-port",
    "stimulus_port": "--stimulus-port",
    "report_dir": "--report-dir",
    "profile": "--profile",
    "seed": "--seed",
    "allow_motion": "--allow-motion",
    "velocity_percent": "--velocity",
    "max_duration_s": "--max-duration",
    "baseline": "--baseline",
    "select": "--select",
    "list_only": "--list",
    "dry_run": "--dry-run",
    "specs_dir": "--specs",
    "robot": "--robot",
    "checks": "--checks",
    "exclude_checks": "--exclude-checks",
    "examples_db": "--examples-db",
    "shrink": "--shrink",
    "allow_stale": "--allow-stale",
    "verbosity": "-q/-v",
}


def run_config(args: argparse.Namespace) -> RunConfig:
    """The run that ``meca-conformance run …`` asks for (raises ConfigError on a bad value)."""
    from conformance.app._config import names_option

    config = _config(
        args,
        seed=args.seed,
        velocity=args.velocity,
        select=args.select,
        checks=names_option(args.checks),
        exclude_checks=names_option(args.exclude_checks) or (),
    )
    return replace(config, examples_db=args.examples_db, shrink=args.shrink)


def replay_config(args: argparse.Namespace) -> RunConfig:
    """The run that ``meca-conformance replay …`` asks for (its cases are the transcripts)."""
    return _config(args)


def _config(
    args: argparse.Namespace,
    *,
    seed: int = 0,
    velocity: float | None = None,
    select: str | None = None,
    checks: tuple[str, ...] | None = None,
    exclude_checks: tuple[str, ...] = (),
) -> RunConfig:
    """The options ``run`` and ``replay`` share, and those of ``run`` only (``replay`` has no seed,
    velocity or selection: its transcripts say what to send)."""
    from conformance.app import RunConfig
    from conformance.engine import Profile

    return RunConfig(
        target=args.target,
        control_port=args.control_port,
        monitor_port=args.monitor_port,
        stimulus_port=args.stimulus_port,
        report_dir=args.report_dir,
        profile=Profile(args.profile),
        seed=seed,
        allow_motion=args.allow_motion,
        velocity_percent=velocity,
        max_duration_s=args.max_duration,
        baseline=args.baseline,
        select=select,
        list_only=args.list,
        dry_run=args.dry_run,
        specs_dir=args.specs,
        robot=args.robot,
        allow_stale=args.allow_stale,
        verbosity=-1 if args.quiet else 1 if args.verbose else 0,
        checks=checks,
        exclude_checks=exclude_checks,
    )


def _refused(args: argparse.Namespace, message: str) -> int:
    """A ``run`` or ``replay`` whose options do not check: one line, the report saying why, exit 2."""
    from conformance.app import ConfigError, RunConfig, write_refusal_report

    sys.stderr.write(f"meca-conformance: error: {message}\n")
    if args.list or args.dry_run:
        return EXIT_USAGE
    try:  # the report names the target when its address is usable
        known = RunConfig(
            target=args.target,
            control_port=args.control_port,
            monitor_port=args.monitor_port,
            report_dir=args.report_dir,
        )
    except ConfigError:
        known = RunConfig(report_dir=args.report_dir)
    write_refusal_report(known, message, sys.stderr)
    return EXIT_USAGE


def _dispatch(parser: argparse.ArgumentParser, args: argparse.Namespace) -> int:
    from conformance import app

    if args.command == "spec":
        if args.spec_command is None:
            parser.error("spec needs a sub-command: lint or coverage")
        if args.spec_command == "lint":
            return app.spec_lint(args.specs)
        return app.spec_coverage(args.specs)
    if args.command == "checks":
        return app.list_checks(args.specs, as_json=args.json)
    if args.command == "emulate":
        return app.emulate(args)
    if args.command == "analyze":
        return app.analyze(args)
    if args.command == "replay" and args.lint:
        return app.lint_replay(args.transcripts, args.specs)
    if args.command in ("report", "diff", "baseline"):  # issue 13: conformance.reporting._commands
        from conformance.reporting._commands import report_command_main

        return report_command_main(args)
    if args.command in ("run", "replay"):
        try:
            config = run_config(args) if args.command == "run" else replay_config(args)
        except app.ConfigError as error:
            return _refused(args, f"{OPTION_NAMES.get(error.field, error.field)}: {error.problem}")
        if args.command == "run":
            return app.run_suite(config)
        return app.replay(config, args.transcripts)
    parser.print_usage(sys.stderr)
    return EXIT_USAGE


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.version:
        from conformance import __version__

        print(f"meca-conformance {__version__}")
        return EXIT_OK
    try:
        return _dispatch(parser, args)
    except KeyboardInterrupt:
        sys.stderr.write("meca-conformance: interrupted\n")
        return EXIT_USAGE
    except BrokenPipeError:
        # The reader of stdout went away (``--list | head``). Python's recipe: point stdout at devnull so
        # the interpreter's final flush does not fail again. A listing the reader cut short lost nothing;
        # any other command could not say what it did, which is an error of the run, not of the endpoint.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        if getattr(args, "list", False) or getattr(args, "dry_run", False):
            return EXIT_OK
        sys.stderr.write("meca-conformance: error: standard output was closed\n")
        return EXIT_USAGE
    except Exception as error:  # the last line of defence: one line, exit 2
        if os.environ.get("MECA_CONFORMANCE_DEBUG"):
            raise
        sys.stderr.write(f"meca-conformance: internal error: {type(error).__name__}: {error}\n")
        return EXIT_USAGE
