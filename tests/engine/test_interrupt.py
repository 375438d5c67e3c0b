"""Ctrl-C in the middle of a run: the report is still written, with what ran and why the rest did not."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

from engine_fakes import FakeEndpoint

REPO = Path(__file__).resolve().parents[2]
ENGINE_TESTS = Path(__file__).resolve().parent

SCRIPT = """
import sys
from pathlib import Path
from engine_fakes import CaseSet, case, fake_specs, run_args, status_passes
from conformance.app import run_suite


def asks_then_waits(ctx):
    ctx.control.send("SetEom(1)")
    ctx.control.wait_for([9999], timeout=600)


port, report_dir = int(sys.argv[1]), Path(sys.argv[2])
cases = CaseSet(
    [case("A-1", status_passes), case("A-2", asks_then_waits, budget_s=120), case("A-3", status_passes)]
)
args = run_args(report_dir, target="127.0.0.1", control_port=port, monitor_port=port)
sys.exit(run_suite(args, specs=fake_specs(), collect=cases))
"""


def _cases_done(report: Path) -> int:
    try:
        return len(json.loads(report.read_text())["cases"])
    except (OSError, ValueError, KeyError):
        return 0


def test_ctrl_c_mid_run_still_writes_a_complete_report(tmp_path: Path) -> None:
    report = tmp_path / "report" / "report.json"
    environment = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ENGINE_TESTS), str(REPO)]))
    with FakeEndpoint() as endpoint:
        process = subprocess.Popen(
            [sys.executable, "-c", textwrap.dedent(SCRIPT), str(endpoint.port), str(tmp_path / "report")],
            env=environment,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        deadline = time.monotonic() + 30
        # Interrupt once the second case is waiting: it sent SetEom(1), and A-1 is in the report.
        while time.monotonic() < deadline and process.poll() is None:
            if b"SetEom(1)" in bytes(endpoint.received) and _cases_done(report) >= 1:
                break
            time.sleep(0.02)  # polling for the moment to interrupt, not deciding a verdict
        process.send_signal(signal.SIGINT)
        _stdout, stderr = process.communicate(timeout=30)
    assert process.returncode == 2, stderr
    assert "Traceback" not in stderr
    document = json.loads(report.read_text())
    outcomes = {entry["id"]: (entry["outcome"], entry["reason"]) for entry in document["cases"]}
    assert outcomes["A-1"] == ("passed", None)
    assert outcomes["A-2"][0] == "error" and "interrupted" in outcomes["A-2"][1]
    assert outcomes["A-3"] == ("skipped", "not run: the run was interrupted")
    assert document["suite"]["interrupted"] is True
    assert (tmp_path / "report" / "capture.pcap").exists()
