"""The real suite against the bundled emulator, through the real command line (``-m end_to_end``)."""

from __future__ import annotations

import json
import re
import time
from pathlib import Path

import jsonschema
import pytest
from cli_process import meca_conformance

from conformance.reporting import report_schema

pytestmark = pytest.mark.end_to_end
REPO = Path(__file__).resolve().parents[2]


def test_a_quick_run_against_the_bundled_emulator_exits_0_with_no_deviation(tmp_path: Path) -> None:
    started = time.monotonic()
    completed = meca_conformance("run", "--profile", "quick", "--report-dir", "tmp", cwd=tmp_path)
    elapsed = time.monotonic() - started
    report = json.loads((tmp_path / "tmp" / "report.json").read_text())
    problems = [
        f"{entry['id']}: {entry['outcome']}: {entry['reason'] or entry['deviations']}"
        for entry in report["cases"]
        if entry["outcome"] in ("deviation", "error")
    ]
    assert completed.returncode == 0, "\n".join(problems) or completed.stderr[-2000:]
    jsonschema.validate(report, report_schema())
    assert report["summary"]["deviations"] == 0 and report["summary"]["errors"] == 0
    assert report["summary"]["cases"] > 0 and report["target"]["emulated"] is True
    assert report["suite"]["complete"] is True
    assert (tmp_path / "tmp" / "junit.xml").exists() and (tmp_path / "tmp" / "capture.pcap").exists()
    assert elapsed < 90, f"the quick run took {elapsed:.0f} s"
    requirements = report["coverage"]["requirements"]
    assert requirements["percent_of_applicable"] >= 99.0, requirements["not_exercised_ids"]
    assert set(requirements["not_exercised_ids"]) == _readme_unreachable_requirements()


def _readme_unreachable_requirements() -> set[str]:
    """The requirement ids of README's table "Requirements no run exercises"."""
    text = (REPO / "README.md").read_text(encoding="utf-8")
    section = text.split("### Requirements no run exercises", 1)[1].split("\n#", 1)[0]
    rows = [line.split("|")[1] for line in section.splitlines() if line.startswith("| ")]
    return {name.strip() for row in rows[1:] if "---" not in row for name in row.split(",")}


def test_list_and_dry_run_of_the_real_suite_connect_to_nothing(tmp_path: Path) -> None:
    listed = meca_conformance("run", "--list", cwd=tmp_path)
    assert listed.returncode == 0, listed.stderr
    ids = [line.split()[0] for line in listed.stdout.splitlines() if line.strip()]
    assert ids and len(ids) == len(set(ids))
    # A target nobody listens on: a dry run must not even try it.
    dry = meca_conformance("run", "--dry-run", "--target", "192.0.2.1", "--report-dir", "r", cwd=tmp_path)
    assert dry.returncode == 0, dry.stderr
    assert "nothing is connected" in dry.stdout
    assert "cannot connect" not in dry.stdout  # no case even tried the network
    assert not (tmp_path / "r").exists()


def test_against_a_target_without_allow_motion_no_motion_command_goes_over_the_wire(tmp_path: Path) -> None:
    from scapy.all import TCP, rdpcap

    from conformance.emulator import EmulatorConfig, EmulatorThread
    from conformance.engine import motion_command_names
    from conformance.spec import load_specs

    motion = {name.lower() for name in motion_command_names(load_specs().commands.values())}
    with EmulatorThread(EmulatorConfig(stimulus_port=None)) as emulator:
        completed = meca_conformance(
            "run", "--profile", "quick", "--report-dir", "r", "--target", "127.0.0.1",
            "--control-port", str(emulator.control_port), "--monitor-port", str(emulator.monitor_port),
            cwd=tmp_path,
        )  # fmt: skip
        control_port = emulator.control_port
    assert completed.returncode in (0, 1), completed.stderr[-2000:]
    report = json.loads((tmp_path / "r" / "report.json").read_text())
    assert report["target"]["emulated"] is False
    sent = bytearray()
    for packet in rdpcap(str(tmp_path / "r" / "capture.pcap")):
        if packet[TCP].dport == control_port:
            sent += bytes(packet[TCP].payload)
    names = {
        frame.split(b"(", 1)[0].strip().lstrip(b"-").decode("ascii", "replace").lower()
        for frame in re.split(rb"[\x00\r\n]", bytes(sent))
    }
    assert not names & motion, f"motion commands sent to a real target: {sorted(names & motion)}"
    skipped = [entry for entry in report["cases"] if entry["outcome"] == "skipped"]
    assert any("without --allow-motion" in (entry["reason"] or "") for entry in skipped)
