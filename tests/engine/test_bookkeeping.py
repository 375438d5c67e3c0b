"""The run's bookkeeping, end to end: what counts as exercised, where the firmware comes from, what a
SIGTERM leaves behind, how repeated findings are merged and how a deadline is worded."""

from __future__ import annotations

import io
import json
import os
import re
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

import pytest
from hostile.endpoints import BannerThenClose, MonitorRefuses, NeverAnswers
from wire.proxy import DropField, RewriteBody, Rule, WireProxy

from conformance.app import run_suite
from conformance.cli import build_parser, run_config
from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.transcript import Recorder
from conformance.transport import ControlChannel, DeadlineExceeded

REPO = Path(__file__).resolve().parents[2]


class Ports:
    def __init__(self, control: int, monitor: int, stimulus: int | None) -> None:
        self.control_port, self.monitor_port, self.stimulus_port = control, monitor, stimulus


@contextmanager
def proxied_emulator(rules: list[Rule]) -> Iterator[Ports]:
    config = EmulatorConfig(control_port=0, monitor_port=0, stimulus_port=0)
    with (
        EmulatorThread(config) as robot,
        WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=rules) as proxy,
    ):
        yield Ports(proxy.control_port, proxy.monitor_port, robot.stimulus_port)


def run_against(endpoint: Any, select: str, report_dir: Path) -> tuple[int, dict[str, Any], str]:
    """Run ``select`` in-process against ``endpoint``; give the exit code, report.json and stderr."""
    argv = ["run", "--target", "127.0.0.1", "--control-port", str(endpoint.control_port)]
    argv += ["--monitor-port", str(endpoint.monitor_port), "--allow-motion", "--profile", "quick"]
    if getattr(endpoint, "stimulus_port", None) is not None:
        argv += ["--stimulus-port", str(endpoint.stimulus_port)]
    argv += ["--max-duration", "30", "--report-dir", str(report_dir), "--select", select]
    err = io.StringIO()
    code = run_suite(run_config(build_parser().parse_args(argv)), out=io.StringIO(), err=err)
    return code, json.loads((report_dir / "report.json").read_text(encoding="utf-8")), err.getvalue()


def outcomes(report: dict[str, Any]) -> dict[str, str]:
    return {case["id"]: case["outcome"] for case in report["cases"]}


# ---------------------------------------------------------------------------------------- (a) exercised


def test_a_requirement_counts_as_exercised_only_when_a_case_reached_a_verdict_on_it(tmp_path: Path) -> None:
    # The monitoring port refuses: PROTO-BANNER/monitoring finds the deviation, MON-INTERVAL is blocked
    # by it; SEQ-ESTOP is skipped (no stimulus port); CMD-GetJointVel passes.
    with MonitorRefuses() as endpoint:
        code, report, _ = run_against(
            endpoint, "PROTO-BANNER/monitoring,MON-INTERVAL,CMD-GetJointVel,SEQ-ESTOP", tmp_path / "a"
        )
    seen = outcomes(report)
    assert code == 1, seen
    assert seen["MON-INTERVAL"] == "blocked" and seen["SEQ-ESTOP"] == "skipped", seen
    assert seen["CMD-GetJointVel"] == "passed", seen
    requirements = report["coverage"]["requirements"]
    assert {"MON-INTERVAL", "SEQ-ESTOP"} <= set(requirements["not_exercised_ids"])
    assert not {"MON-INTERVAL", "SEQ-ESTOP"} & set(requirements["exercised_ids"])
    # A deviation is a verdict: the requirement it was found on was exercised.
    assert {"CMD-GetJointVel", "PROTO-MONITOR-PORT"} <= set(requirements["exercised_ids"])
    assert "SEQ-ESTOP" not in report["coverage"]["sequences"]["exercised_ids"]


def test_a_case_in_error_exercises_nothing(tmp_path: Path) -> None:
    with BannerThenClose() as endpoint:
        code, report, _ = run_against(endpoint, "CMD-GetJointVel,CMD-GetJointVel/arity", tmp_path / "a")
    assert code == 2
    assert set(outcomes(report).values()) == {"error"}, outcomes(report)
    requirements = report["coverage"]["requirements"]
    assert requirements["exercised_ids"] == []
    assert "CMD-GetJointVel" in requirements["not_exercised_ids"]


# ---------------------------------------------------------------------------------------- (b) firmware


def _banner(text: str) -> Rule:
    return RewriteBody(3000, func=lambda code, body: text, label=f"banner {text!r}")


@pytest.mark.parametrize(
    ("banner", "firmware"),
    [
        ("Connected to MCS500 R1 at 192.168.0.100", None),
        ("Connected to MCS500 R1 v11.1.4 (192.168.0.100)", "11.1.4"),
        ("Connected to MCS500 R1 v11.1.4", "11.1.4"),
    ],
)
def test_the_firmware_is_read_from_the_banner_version_never_from_an_address(
    banner: str, firmware: str | None, tmp_path: Path
) -> None:
    with proxied_emulator([_banner(banner)]) as endpoint:
        _, report, _ = run_against(endpoint, "PROTO-UNKNOWN-COMMAND", tmp_path / "b")
    assert report["target"]["banner"] == f"[3000][{banner}]"
    assert report["target"]["firmware"] == firmware


def test_a_banner_of_another_model_and_firmware_is_warned_about_once(tmp_path: Path) -> None:
    # PROTO-BANNER/control opens connections of its own: the banner is seen several times, said once.
    with proxied_emulator([_banner("Connected to Meca500 R3 v9.1.0")]) as endpoint:
        _, report, stderr = run_against(
            endpoint, "PROTO-BANNER/control,PROTO-UNKNOWN-COMMAND,CMD-GetJointVel", tmp_path / "b"
        )
    warnings = report["target"]["warnings"]
    assert report["target"]["firmware"] == "9.1.0"
    assert sum("Meca500" in w for w in warnings) == 1, warnings
    assert sum("9.1.0" in w for w in warnings) == 1, warnings
    assert stderr.count("Meca500") == stderr.count("warning: the banner names the model Meca500")
    assert stderr.count("warning:") == len(warnings), stderr


# ---------------------------------------------------------------------------------------- (c) SIGTERM


def _poll_report(path: Path, deadline: float) -> dict[str, Any] | None:
    """The report once it holds a finished case, or None at the deadline (polling a file is the point)."""
    while time.monotonic() < deadline:
        with suppress(OSError, ValueError):
            report: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
            if report.get("cases"):
                return report
        time.sleep(0.05)
    return None


def test_sigterm_interrupts_the_run_and_leaves_report_junit_and_capture(tmp_path: Path) -> None:
    report_dir = tmp_path / "c"
    process = subprocess.Popen(
        [sys.executable, "-m", "conformance", "run", "--report-dir", str(report_dir)],
        cwd=REPO,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,
        env={**os.environ, "PYTHONPATH": str(REPO)},
    )
    try:
        started = _poll_report(report_dir / "report.json", time.monotonic() + 30)
        assert started is not None, "report.json never showed a finished case"
        assert process.poll() is None, "the run ended before it could be interrupted"
        process.send_signal(signal.SIGTERM)
        _, err = process.communicate(timeout=30)
    finally:
        if process.poll() is None:
            with suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
    assert process.returncode == 2, err.decode()[-2000:]
    assert b"Traceback" not in err
    report = json.loads((report_dir / "report.json").read_text(encoding="utf-8"))
    assert report["suite"]["interrupted"] is True
    assert report["suite"]["interrupted_by"] == "SIGTERM"
    assert "SIGTERM" in (report["error"] or "")
    not_run = [case for case in report["cases"] if case["reason"] == "not run: the run was interrupted"]
    assert not_run and all(case["outcome"] == "skipped" for case in not_run), report["summary"]
    capture = report_dir / "capture.pcap"
    assert capture.exists() and capture.stat().st_size > 24  # more than the pcap global header
    assert (report_dir / "junit.xml").exists()


# ---------------------------------------------------------------------------------------- (d) merging


def test_a_deviation_repeated_on_every_message_of_a_kind_is_reported_once_with_its_count(
    tmp_path: Path,
) -> None:
    with proxied_emulator([DropField(2026, 3, port="monitor")]) as endpoint:
        code, report, _ = run_against(endpoint, "MON-DEFAULT-PERIODIC", tmp_path / "d")
    assert code == 1
    # The selection also takes the fixed transcripts that name the requirement (TX-3.2.3-…).
    (case,) = [c for c in report["cases"] if c["id"] == "MON-DEFAULT-PERIODIC"]
    on_2026 = [d for d in case["deviations"] if d["requirement"] == "CODE-2026"]
    assert len(on_2026) == 1, case["deviations"]
    (finding,) = on_2026
    assert finding["count"] > 1, finding
    assert finding["last_observed"] and finding["last_observed"].startswith("[2026]["), finding
    assert finding["last_observed"].count(",") == 2  # three fields: the fourth was dropped


# ---------------------------------------------------------------------------------------- (e) wording


def test_a_deadline_says_which_code_it_waited_for(tmp_path: Path) -> None:
    with NeverAnswers() as endpoint:
        channel = ControlChannel.connect("127.0.0.1", endpoint.control_port, Recorder(), timeout=5.0)
        try:
            with pytest.raises(DeadlineExceeded) as raised:
                channel.wait_for({2000}, timeout=0.05)
        finally:
            channel.close()
    assert "no message with code [2000]" in str(raised.value)
    assert raised.value.awaited is not None and "message with code [2000]" in raised.value.awaited


def test_no_wording_in_the_package_says_no_a_matching_message() -> None:
    offenders = [
        f"{path.relative_to(REPO)}:{number}"
        for path in sorted((REPO / "conformance").rglob("*.py"))
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
        if re.search(r"\bno an? (matching )?message\b", line)
    ]
    assert not offenders, offenders
