"""The report directory: report.json against its schema, junit.xml, capture.pcap, summary table."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ElementTree
from collections import defaultdict
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from engine_fakes import (
    CaseSet,
    FakeEndpoint,
    case,
    crashes,
    fake_specs,
    moves_after_asking,
    run_args,
    status_deviates,
    status_note,
    status_passes,
)

from conformance.app import run_suite
from conformance.reporting import report_schema

INTERFACE_KEYS = {
    "suite": {"version", "spec_version", "profile", "seed", "started_at", "duration_s"},
    "target": {"host", "control_port", "monitor_port", "banner", "firmware", "emulated"},
    "summary": {"cases", "passed", "deviations", "expected_deviations", "skipped", "errors"},
    "coverage": {"requirements", "commands", "codes", "sequences"},
}
CASE_KEYS = {"id", "title", "requirements", "section", "outcome", "duration_s", "deviations", "reason"}
DEVIATION_KEYS = {"requirement", "section", "expected", "observed", "message"}


@pytest.fixture(scope="module")
def report_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One run with every outcome: passed, deviation, informational, skipped, error."""
    directory = tmp_path_factory.mktemp("report")
    cases = CaseSet(
        [
            case("CMD-GetStatusRobot", status_passes, requirements=["CMD-GetStatusRobot", "CODE-2007"]),
            case("CMD-GetStatusRobot-2", status_deviates, requirements=["CMD-GetStatusRobot"]),
            case("PROTO-X", status_note, markers=["connection"]),
            case("CMD-MoveJoints", moves_after_asking, needs=["motion"], markers=["motion"]),
            case("CMD-Crash", crashes),
        ]
    )
    with FakeEndpoint() as endpoint:
        args = run_args(directory, target="127.0.0.1", control_port=endpoint.port, monitor_port=endpoint.port)
        assert run_suite(args, specs=fake_specs(), collect=cases) == 1
    return directory


def _load(report_dir: Path) -> dict[str, Any]:
    loaded: dict[str, Any] = json.loads((report_dir / "report.json").read_text())
    return loaded


def test_report_json_validates_against_its_schema(report_dir: Path) -> None:
    jsonschema.Draft202012Validator.check_schema(report_schema())
    jsonschema.validate(_load(report_dir), report_schema())


def test_report_json_has_every_key_of_interfaces_md(report_dir: Path) -> None:
    report = _load(report_dir)
    assert report["schema"] == "meca-conformance/report/1"
    for section, keys in INTERFACE_KEYS.items():
        assert keys <= report[section].keys(), section
    assert {"total", "exercised"} <= report["coverage"]["requirements"].keys()
    assert {"total", "exercised"} <= report["coverage"]["commands"].keys()
    assert {"total", "observed"} <= report["coverage"]["codes"].keys()
    assert {"total", "exercised"} <= report["coverage"]["sequences"].keys()
    for entry in report["cases"]:
        assert CASE_KEYS <= entry.keys()
        for deviation in entry["deviations"]:
            assert DEVIATION_KEYS <= deviation.keys()


def test_summary_counts_every_outcome(report_dir: Path) -> None:
    summary = _load(report_dir)["summary"]
    assert summary["cases"] == 5
    assert (summary["passed"], summary["deviations"], summary["informational"]) == (1, 1, 1)
    assert (summary["skipped"], summary["errors"], summary["expected_deviations"]) == (1, 1, 0)


def test_coverage_counts_ran_requirements_sent_commands_and_received_codes(report_dir: Path) -> None:
    coverage = _load(report_dir)["coverage"]
    # CMD-MoveJoints was skipped, so it is not exercised; CODE-2007 came from ctx.exercise() too.
    assert coverage["requirements"]["exercised_ids"] == ["CMD-GetStatusRobot", "CODE-2007", "PROTO-X"]
    assert coverage["requirements"]["total"] == 6
    assert coverage["commands"]["exercised_names"] == ["GetStatusRobot"]
    assert coverage["codes"]["observed_codes"] == [2007, 3000]
    assert coverage["sequences"] == {"total": 1, "exercised": 0, "exercised_ids": []}


def test_target_records_banner_and_firmware_of_the_first_connection(report_dir: Path) -> None:
    target = _load(report_dir)["target"]
    assert target["banner"] == "[3000][Connected to MCS500 v11.1.4.]"
    assert target["firmware"] == "11.1.4" and target["emulated"] is False


def test_junit_xml_parses_with_one_testcase_per_case_and_maps_outcomes(report_dir: Path) -> None:
    root = ElementTree.parse(report_dir / "junit.xml").getroot()
    suite = root.find("testsuite")
    assert suite is not None
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors"), suite.get("skipped")) == (
        "5",
        "1",
        "1",
        "1",
    )
    by_name = {testcase.get("name"): testcase for testcase in suite.iter("testcase")}
    assert list(by_name) == [
        "CMD-GetStatusRobot",
        "CMD-GetStatusRobot-2",
        "PROTO-X",
        "CMD-MoveJoints",
        "CMD-Crash",
    ]
    assert by_name["CMD-GetStatusRobot"].find("*") is None
    failure = by_name["CMD-GetStatusRobot-2"].find("failure")
    assert failure is not None and "CMD-GetStatusRobot" in (failure.get("message") or "")
    assert by_name["CMD-MoveJoints"].find("skipped") is not None
    assert by_name["CMD-Crash"].find("error") is not None
    out = by_name["PROTO-X"].find("system-out")
    assert out is not None and "informational" in (out.text or "")


def _streams(packets: Any, tcp: Any) -> dict[tuple[int, int], bytes]:
    data: dict[tuple[int, int], bytearray] = defaultdict(bytearray)
    for packet in packets:
        segment = packet[tcp]
        if bytes(segment.payload):
            data[(segment.sport, segment.dport)] += bytes(segment.payload)
    return {key: bytes(value) for key, value in data.items()}


def test_pcap_opens_with_scapy_and_holds_every_byte_of_both_directions(report_dir: Path) -> None:
    from scapy.all import IP, TCP, rdpcap

    packets = rdpcap(str(report_dir / "capture.pcap"))
    assert len(packets) > 0
    assert all(packet[IP].src == "127.0.0.1" and packet[IP].dst == "127.0.0.1" for packet in packets)
    streams = _streams(packets, TCP)
    to_robot = b"".join(
        value for (_, dport), value in streams.items() if dport != 0 and value.endswith(b")\x00")
    )
    from_robot = b"".join(streams.values())
    assert b"GetStatusRobot()\x00" in to_robot
    assert (
        b"[3000][Connected to MCS500 v11.1.4.]\x00" in from_robot
        and b"[2007][1,1,0,0,0,1,1]\x00" in from_robot
    )


def test_pcap_sequence_numbers_follow_the_bytes_so_streams_reassemble(report_dir: Path) -> None:
    from scapy.all import TCP, rdpcap

    next_seq: dict[tuple[int, int], int] = {}
    for packet in rdpcap(str(report_dir / "capture.pcap")):
        segment = packet[TCP]
        key = (segment.sport, segment.dport)
        flags = str(segment.flags)
        if "S" in flags:
            next_seq[key] = (segment.seq + 1) % 2**32
            continue
        if "R" in flags:
            continue
        assert segment.seq == next_seq[key], (key, flags)
        reverse = (segment.dport, segment.sport)
        if "A" in flags and reverse in next_seq:
            assert segment.ack == next_seq[reverse]
        next_seq[key] = (segment.seq + len(bytes(segment.payload)) + (1 if "F" in flags else 0)) % 2**32


def test_summary_table_lists_outcomes_and_each_deviation(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with FakeEndpoint() as endpoint:
        args = run_args(tmp_path, target="127.0.0.1", control_port=endpoint.port, monitor_port=endpoint.port)
        run_suite(args, specs=fake_specs(), collect=CaseSet([case("CMD-GetStatusRobot", status_deviates)]))
    out = capsys.readouterr().out
    assert "deviation" in out and "RT › GetStatusRobot" in out
    assert "expected: [2007][as,hs,sm,es,pm,eob,eom] with hs 0" in out
    assert "observed: [2007][1,1,0,0,0,1,1]" in out
