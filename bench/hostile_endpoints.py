"""Benchmark: how a whole conformance run copes with each hostile endpoint (not a test).

For the clean emulator (directly, and through a transparent WireProxy) and for each kind of
tests/hostile/endpoints.py, runs

    python3 -m conformance run --target 127.0.0.1 --control-port P --monitor-port Q --allow-motion \
        --report-dir DIR [--profile PROFILE]

as a subprocess with a hard timeout (killed, with its process group, when it runs over) and prints one
line per kind: wall time, exit code, case outcome counts from report.json's ``summary``, and whether
report.json was written at all. The goals: every run ends well within the timeout, exits 0/1/2 (never
a crash), and always leaves a report.json.

    python3 bench/hostile_endpoints.py [--profile quick|standard|thorough] [--only KIND] [--timeout 900]
                                       [--max-duration S] [--select EXPR]

The last line gives the clean run's wall time and the slowest hostile kind's against the run's bound.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager
from pathlib import Path
from typing import NamedTuple

REPO = Path(__file__).resolve().parent.parent
# The test helpers live in tests/ as top-level packages (wire, hostile), the way pytest imports them.
sys.path[:0] = [str(REPO), str(REPO / "tests")]

from hostile.endpoints import HOSTILE_DESCRIPTIONS, HOSTILE_ENDPOINTS, HostileEndpoint  # noqa: E402
from wire.proxy import WireProxy  # noqa: E402

from conformance.emulator import EmulatorConfig, EmulatorThread  # noqa: E402


class Ports(NamedTuple):
    control: int
    monitor: int


@contextlib.contextmanager
def _clean_emulator() -> Iterator[Ports]:
    with EmulatorThread(EmulatorConfig(control_port=0, monitor_port=0, stimulus_port=0)) as robot:
        yield Ports(robot.control_port, robot.monitor_port)


@contextlib.contextmanager
def _transparent_proxy() -> Iterator[Ports]:
    with (
        EmulatorThread(EmulatorConfig(control_port=0, monitor_port=0, stimulus_port=0)) as robot,
        WireProxy("127.0.0.1", robot.control_port, robot.monitor_port) as proxy,
    ):
        yield Ports(proxy.control_port, proxy.monitor_port)


def _hostile(
    factory: Callable[[], AbstractContextManager[HostileEndpoint]],
) -> Callable[[], AbstractContextManager[Ports]]:
    @contextlib.contextmanager
    def serve() -> Iterator[Ports]:
        with factory() as endpoint:
            yield Ports(endpoint.control_port, endpoint.monitor_port)

    return serve


KINDS: dict[str, tuple[Callable[[], AbstractContextManager[Ports]], str]] = {
    "emulator": (_clean_emulator, "the bundled emulator, directly"),
    "emulator_via_proxy": (_transparent_proxy, "the bundled emulator through a transparent WireProxy"),
}
KINDS.update(
    {kind: (_hostile(factory), HOSTILE_DESCRIPTIONS[kind]) for kind, factory in HOSTILE_ENDPOINTS.items()}
)


class Outcome(NamedTuple):
    kind: str
    wall_s: float
    exit_code: int | None  # None: killed at the timeout
    summary: dict[str, int] | None
    report: bool
    error: str | None
    bound_s: float | None = None  # the run's bound as report.json states it (suite.bound_s)


def run_kind(
    kind: str,
    profile: str | None,
    timeout: float,
    max_duration: float | None = None,
    select: str | None = None,
) -> Outcome:
    serve, _ = KINDS[kind]
    with tempfile.TemporaryDirectory(prefix=f"hostile-{kind}-") as report_dir, serve() as ports:
        command = [sys.executable, "-m", "conformance", "run", "--target", "127.0.0.1"]
        command += ["--control-port", str(ports.control), "--monitor-port", str(ports.monitor)]
        command += ["--allow-motion", "--report-dir", report_dir]
        if profile:
            command += ["--profile", profile]
        if max_duration is not None:
            command += ["--max-duration", f"{max_duration:g}"]
        if select:
            command += ["--select", select]
        started = time.monotonic()
        # Its own session, so that a timeout kills the run and anything it started, not this script.
        process = subprocess.Popen(
            command,
            cwd=REPO,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
            env={**os.environ, "PYTHONPATH": str(REPO)},
        )
        try:
            _, stderr = process.communicate(timeout=timeout)
            exit_code: int | None = process.returncode
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            _, stderr = process.communicate()
            exit_code = None
        wall = time.monotonic() - started
        report_path = Path(report_dir) / "report.json"
        summary = None
        bound: float | None = None
        # The run's own words when it failed as a whole; stderr otherwise carries progress lines.
        lines = [line for line in (stderr or "").splitlines() if line.strip() and not line.startswith("[")]
        error = lines[-1] if lines and exit_code not in (0, 1) else None
        if report_path.exists():
            try:
                data = json.loads(report_path.read_text())
                summary = data.get("summary")
                bound = (data.get("suite") or {}).get("bound_s")
                error = data.get("error") or error
            except (OSError, ValueError) as exc:
                error = f"unreadable report.json: {exc}"
        return Outcome(kind, wall, exit_code, summary, report_path.exists(), error, bound)


_COUNTS = (
    "cases",
    "passed",
    "deviations",
    "expected_deviations",
    "informational",
    "blocked",
    "skipped",
    "errors",
)


def _line(outcome: Outcome) -> str:
    code = "killed" if outcome.exit_code is None else str(outcome.exit_code)
    counts = outcome.summary or {}
    cells = " ".join(f"{counts.get(name, '-'):>6}" for name in _COUNTS)
    tail = f"  {outcome.error[:80]}" if outcome.error else ""
    report = "yes" if outcome.report else "NO"
    return f"{outcome.kind:<26} {outcome.wall_s:8.1f} {code:>6} {cells} {report:>6}{tail}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0] if __doc__ else None)
    parser.add_argument("--profile", choices=("quick", "standard", "thorough"), default=None)
    parser.add_argument("--only", action="append", choices=sorted(KINDS), help="only this kind (repeatable)")
    parser.add_argument("--timeout", type=float, default=900.0, help="hard limit per run, seconds")
    parser.add_argument("--max-duration", type=float, default=None, help="the run's bound (--max-duration)")
    parser.add_argument("--select", default=None, help="only these cases (--select)")
    parser.add_argument("--list", action="store_true", help="list the kinds and what they do")
    args = parser.parse_args(argv)
    if args.list:
        for kind, (_, description) in KINDS.items():
            print(f"{kind:<26} {description}")
        return 0
    kinds = args.only or list(KINDS)
    header = " ".join(f"{name[:6]:>6}" for name in _COUNTS)
    print(f"{'kind':<26} {'wall s':>8} {'exit':>6} {header} {'report':>6}", flush=True)
    outcomes = []
    for kind in kinds:
        outcome = run_kind(kind, args.profile, args.timeout, args.max_duration, args.select)
        outcomes.append(outcome)
        print(_line(outcome), flush=True)
    print(_timing_line(outcomes), flush=True)
    return 0


def _timing_line(outcomes: list[Outcome]) -> str:
    """The clean run's wall time, and the slowest hostile kind's against the run's bound."""
    clean = next((o for o in outcomes if o.kind == "emulator"), None)
    hostile = [o for o in outcomes if o.kind in HOSTILE_ENDPOINTS]
    parts = [f"clean run {clean.wall_s:.1f} s" if clean else "clean run not measured"]
    if hostile:
        slowest = max(hostile, key=lambda o: o.wall_s)
        bound = slowest.bound_s if slowest.bound_s is not None else max((o.bound_s or 0.0) for o in outcomes)
        ratio = f" ({100.0 * slowest.wall_s / bound:.0f} % of it)" if bound else ""
        parts.append(
            f"slowest hostile kind {slowest.kind} {slowest.wall_s:.1f} s vs the bound {bound:g} s{ratio}"
        )
    return "; ".join(parts)


if __name__ == "__main__":
    sys.exit(main())
