"""run_suite end to end on fake cases against a tiny in-test TCP endpoint: exit codes, errors, the guard."""

from __future__ import annotations

import json
import socket
import time
from pathlib import Path

import pytest
from engine_fakes import (
    CaseSet,
    FakeEndpoint,
    case,
    crashes,
    fake_specs,
    free_port,
    moves_after_asking,
    moves_without_asking,
    run_args,
    status_deviates,
    status_note,
    status_passes,
    waits_forever,
)

from conformance.app import run_suite


def _target(endpoint: FakeEndpoint, report_dir: Path, **overrides: object) -> object:
    return run_args(
        report_dir, target="127.0.0.1", control_port=endpoint.port, monitor_port=endpoint.port, **overrides
    )


def _report(report_dir: Path) -> dict[str, object]:
    loaded: dict[str, object] = json.loads((report_dir / "report.json").read_text())
    return loaded


def _outcomes(report_dir: Path) -> dict[str, str]:
    cases = _report(report_dir)["cases"]
    assert isinstance(cases, list)
    return {entry["id"]: entry["outcome"] for entry in cases}


def test_run_exits_0_when_no_case_deviates(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("CMD-GetStatusRobot", status_passes), case("PROTO-X", status_note)])
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
    assert code == 0
    assert _outcomes(tmp_path) == {"CMD-GetStatusRobot": "passed", "PROTO-X": "informational"}
    captured = capsys.readouterr()
    assert "[1/2] CMD-GetStatusRobot passed" in captured.err
    assert "informational" in captured.out


def test_run_exits_1_on_an_unexpected_deviation_and_lists_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("CMD-GetStatusRobot", status_deviates), case("CODE-2007", status_passes)])
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
    assert code == 1
    assert _outcomes(tmp_path) == {"CMD-GetStatusRobot": "deviation", "CODE-2007": "passed"}
    out = capsys.readouterr().out
    assert "CMD-GetStatusRobot" in out and "observed: [2007][1,1,0,0,0,1,1]" in out


def test_a_baseline_list_turns_the_known_deviation_into_an_expected_deviation(tmp_path: Path) -> None:
    baseline = tmp_path / "baseline.json"
    baseline.write_text(json.dumps([{"case": "CMD-GetStatusRobot", "requirement": "CMD-GetStatusRobot"}]))
    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("CMD-GetStatusRobot", status_deviates)])
        code = run_suite(
            _target(endpoint, tmp_path / "r", baseline=baseline), specs=fake_specs(), collect=cases
        )
    assert code == 0
    assert _outcomes(tmp_path / "r") == {"CMD-GetStatusRobot": "expected-deviation"}


def test_a_previous_report_serves_as_baseline(tmp_path: Path) -> None:
    cases = CaseSet([case("CMD-GetStatusRobot", status_deviates)])
    with FakeEndpoint() as endpoint:
        assert run_suite(_target(endpoint, tmp_path / "first"), specs=fake_specs(), collect=cases) == 1
        again = _target(endpoint, tmp_path / "second", baseline=tmp_path / "first" / "report.json")
        assert run_suite(again, specs=fake_specs(), collect=cases) == 0
    assert _outcomes(tmp_path / "second") == {"CMD-GetStatusRobot": "expected-deviation"}


def test_a_missing_baseline_file_is_a_usage_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args = run_args(tmp_path, target="127.0.0.1", baseline=tmp_path / "nope.json")
    assert run_suite(args, specs=fake_specs(), collect=CaseSet([case("A-1", status_passes)])) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "baseline file not found" in err


def test_unreachable_target_exits_2_with_one_stderr_line_and_still_writes_the_report(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    port = free_port()
    args = run_args(tmp_path, target="127.0.0.1", control_port=port, monitor_port=port)
    started = time.monotonic()
    code = run_suite(
        args, specs=fake_specs(), collect=CaseSet([case(f"A-{n}", status_passes) for n in range(5)])
    )
    assert time.monotonic() - started < 10
    assert code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("meca-conformance: error: cannot reach 127.0.0.1:")
    assert "Traceback" not in err
    report = _report(tmp_path)
    assert report["error"] is not None and "cannot reach" in str(report["error"])
    assert set(_outcomes(tmp_path).values()) == {"error"}


def test_the_report_is_written_when_the_endpoint_dies_mid_run(tmp_path: Path) -> None:
    with FakeEndpoint(close_after_banner=True) as endpoint:
        cases = CaseSet([case(f"CMD-{n}", status_passes) for n in range(4)])
        started = time.monotonic()
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
    assert time.monotonic() - started < 20
    assert code == 2
    outcomes = _outcomes(tmp_path)
    assert len(outcomes) == 4 and set(outcomes.values()) == {"error"}
    report = _report(tmp_path)
    assert report["target"]["banner"] == "[3000][Connected to MCS500 v11.1.4.]"  # type: ignore[index]
    assert (tmp_path / "junit.xml").exists() and (tmp_path / "capture.pcap").exists()


def test_remaining_cases_are_errors_quickly_once_the_endpoint_is_gone(tmp_path: Path) -> None:
    endpoint = FakeEndpoint()

    def kill_endpoint(ctx: object) -> None:
        endpoint.stop()
        raise ConnectionResetError("the endpoint went away")

    cases = CaseSet(
        [case("A-0", status_passes), case("A-1", kill_endpoint)]
        + [case(f"B-{n}", status_passes, budget_s=60) for n in range(30)]
    )
    started = time.monotonic()
    code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
    assert time.monotonic() - started < 15
    assert code == 2
    outcomes = _outcomes(tmp_path)
    assert outcomes["A-0"] == "passed"
    assert all(outcomes[f"B-{n}"] == "error" for n in range(30))
    reasons = [entry["reason"] for entry in _report(tmp_path)["cases"]]  # type: ignore[attr-defined]
    assert any("gone" in str(reason) for reason in reasons)


def test_a_link_error_in_a_case_is_an_error_never_a_deviation(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        args = _target(endpoint, tmp_path)

        def drops_link(ctx: object) -> None:
            from conformance.engine import CaseContext

            assert isinstance(ctx, CaseContext)
            channel = ctx.control
            channel.close()
            channel.request("GetStatusRobot()", [2007], timeout=1)

        cases = CaseSet([case("A-1", drops_link), case("A-2", status_passes)])
        code = run_suite(args, specs=fake_specs(), collect=cases)
    assert code == 2
    assert _outcomes(tmp_path) == {"A-1": "error", "A-2": "passed"}
    entry = _report(tmp_path)["cases"][0]  # type: ignore[index]
    assert entry["deviations"] == [] and "link error" in entry["reason"]


def test_an_exception_in_a_case_is_an_error_and_the_run_goes_on(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("A-1", crashes), case("A-2", status_passes)])
        assert run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases) == 2
    assert _outcomes(tmp_path) == {"A-1": "error", "A-2": "passed"}
    entry = _report(tmp_path)["cases"][0]  # type: ignore[index]
    assert "ZeroDivisionError: suite bug" in entry["reason"]


def test_a_case_past_its_deadline_is_an_error_and_the_next_case_runs(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("A-1", waits_forever, budget_s=1.0), case("A-2", status_passes)])
        started = time.monotonic()
        assert run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases) == 2
        assert time.monotonic() - started < 10
    assert _outcomes(tmp_path) == {"A-1": "error", "A-2": "passed"}
    assert "deadline" in _report(tmp_path)["cases"][0]["reason"]  # type: ignore[index]


def test_without_allow_motion_no_motion_command_reaches_a_real_target(tmp_path: Path) -> None:
    from scapy.all import TCP, rdpcap

    with FakeEndpoint() as endpoint:
        cases = CaseSet(
            [
                case("CMD-MoveJoints", moves_after_asking, needs=["motion"], markers=["motion"]),
                case("CMD-Sneaky", moves_without_asking),
                case("CMD-GetStatusRobot", status_passes),
            ]
        )
        code = run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases)
        received = bytes(endpoint.received)
    assert code == 2  # the sneaky case is a suite error
    outcomes = _outcomes(tmp_path)
    assert outcomes == {"CMD-MoveJoints": "skipped", "CMD-Sneaky": "error", "CMD-GetStatusRobot": "passed"}
    entries = {entry["id"]: entry for entry in _report(tmp_path)["cases"]}  # type: ignore[attr-defined]
    assert entries["CMD-MoveJoints"]["reason"] == "motion not allowed on a real target without --allow-motion"
    assert "motion" in entries["CMD-Sneaky"]["reason"]
    assert b"MoveJoints" not in received and b"GetStatusRobot()" in received
    sent = b"".join(
        bytes(p[TCP].payload) for p in rdpcap(str(tmp_path / "capture.pcap")) if p[TCP].dport == endpoint.port
    )
    assert b"GetStatusRobot()" in sent and b"MoveJoints" not in sent


def test_allow_motion_lets_a_motion_case_send_its_commands(tmp_path: Path) -> None:
    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("CMD-MoveJoints", moves_after_asking, needs=["motion"], markers=["motion"])])
        assert (
            run_suite(_target(endpoint, tmp_path, allow_motion=True), specs=fake_specs(), collect=cases) == 0
        )
        assert b"MoveJoints(0,0,0,0)\x00" in bytes(endpoint.received)


def test_a_stimulus_case_is_skipped_without_a_stimulus_port(tmp_path: Path) -> None:
    def uses_stimulus(ctx: object) -> None:
        raise AssertionError("must not run")

    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("SEQ-ESTOP", uses_stimulus, needs=["stimulus:estop"], markers=["safety"])])
        assert run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases) == 0
    entry = _report(tmp_path)["cases"][0]  # type: ignore[index]
    assert entry["outcome"] == "skipped" and entry["reason"] == "no stimulus port given (--stimulus-port)"


def test_dry_run_prints_the_commands_and_connects_to_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def no_connections(*args: object, **kwargs: object) -> None:
        raise AssertionError("a dry run must not connect")

    monkeypatch.setattr(socket, "create_connection", no_connections)
    monkeypatch.setattr(socket.socket, "connect", no_connections)
    cases = CaseSet(
        [
            case("CMD-GetStatusRobot", status_passes),
            case("CMD-MoveJoints", moves_after_asking, needs=["motion"]),
            case("CMD-Sneaky", moves_without_asking),
        ]
    )
    args = run_args(tmp_path / "r", target="192.0.2.1", dry_run=True)
    assert run_suite(args, specs=fake_specs(), collect=cases) == 0
    out = capsys.readouterr().out
    assert "GetStatusRobot()" in out and "waits for the reply to GetStatusRobot()" in out
    assert "skipped: motion not allowed" in out
    sneaky = out.split("CMD-Sneaky", 1)[1].splitlines()[1:]
    assert not any(line.split()[:2] == ["control", "MoveJoints(0,0,0,0)"] for line in sneaky)
    assert "stops: suite error: MotionNotAllowed" in out
    assert not (tmp_path / "r").exists()


def test_dry_run_without_target_shows_motion_commands_and_starts_no_emulator(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cases = CaseSet([case("CMD-MoveJoints", moves_after_asking, needs=["motion"])])
    assert run_suite(run_args(tmp_path, dry_run=True), specs=fake_specs(), collect=cases) == 0
    out = capsys.readouterr().out
    assert "MoveJoints(0,0,0,0)" in out and "SyncCmdQueue" in out


def test_list_prints_case_ids_and_titles(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    cases = CaseSet(
        [case("CMD-GetStatusRobot", status_passes, title="Status"), case("CODE-2007", status_passes)]
    )
    assert run_suite(run_args(tmp_path, list_only=True), specs=fake_specs(), collect=cases) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["CMD-GetStatusRobot", "Status"]
    assert lines[1].startswith("CODE-2007")


def test_select_filters_by_glob_and_keyword_expression(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    cases = CaseSet(
        [case("CMD-GetStatusRobot", status_passes), case("CODE-2007", status_passes, markers=["code"])]
    )
    assert (
        run_suite(run_args(tmp_path, list_only=True, select="CMD-*"), specs=fake_specs(), collect=cases) == 0
    )
    assert capsys.readouterr().out.split()[0] == "CMD-GetStatusRobot"
    assert (
        run_suite(
            run_args(tmp_path, list_only=True, select="code and not CMD"), specs=fake_specs(), collect=cases
        )
        == 0
    )
    assert capsys.readouterr().out.split()[0] == "CODE-2007"


def test_a_selection_that_matches_nothing_is_a_usage_error(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    cases = CaseSet([case("CMD-GetStatusRobot", status_passes)])
    assert run_suite(run_args(tmp_path, select="nothing-like-this"), specs=fake_specs(), collect=cases) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no case matches" in err


def test_a_bad_flag_exits_2_with_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    from conformance.cli import main

    with pytest.raises(SystemExit) as exit_info:
        main(["run", "--no-such-flag"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_the_shared_session_retries_while_the_endpoint_still_holds_the_previous_connection(
    tmp_path: Path,
) -> None:
    with FakeEndpoint(refuse_first=2) as endpoint:
        cases = CaseSet([case("CMD-GetStatusRobot", status_passes)])
        assert run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases) == 0
        assert endpoint.accepted == 3
    assert _report(tmp_path)["target"]["banner"] == "[3000][Connected to MCS500 v11.1.4.]"  # type: ignore[index]


def test_a_case_can_open_a_control_connection_without_waiting_for_the_banner(tmp_path: Path) -> None:
    seen: list[int | None] = []

    def first_message(ctx: object) -> None:
        from conformance.engine import CaseContext

        assert isinstance(ctx, CaseContext)
        ctx.release_control()
        channel = ctx.open_control(read_banner=False)
        assert channel.banner is None
        seen.append(channel.wait_for(lambda _message: True, timeout=ctx.timeout(5)).code)

    with FakeEndpoint() as endpoint:
        cases = CaseSet([case("PROTO-BANNER", first_message)])
        assert run_suite(_target(endpoint, tmp_path), specs=fake_specs(), collect=cases) == 0
    assert seen == [3000]


def test_specs_that_do_not_load_exit_2_and_still_leave_a_report_saying_why(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import shutil
    from xml.etree import ElementTree

    import jsonschema

    from conformance.reporting import report_schema
    from conformance.spec import default_specs_dir

    broken = tmp_path / "specs"
    shutil.copytree(default_specs_dir(), broken)
    with (broken / "codes.yaml").open("a", encoding="utf-8") as codes:
        codes.write("codes: [ {code: x\n")
    report_dir = tmp_path / "report"
    assert run_suite(run_args(report_dir, specs_dir=broken)) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "the specs do not load" in err and "Traceback" not in err
    report = json.loads((report_dir / "report.json").read_text())
    jsonschema.validate(report, report_schema())
    assert "yaml-syntax" in report["error"]
    assert report["suite"]["exit_code"] == 2
    suite = ElementTree.parse(report_dir / "junit.xml").getroot().find("testsuite")
    assert suite is not None and suite.get("errors") == "1" and suite.get("tests") == "1"
    assert (report_dir / "capture.pcap").exists()
