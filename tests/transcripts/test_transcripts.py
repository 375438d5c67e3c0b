"""The fixed transcripts lint clean, pass against the bundled emulator, and fail against an emulator that
breaks their rule; a failed case's transcript replays to the same verdict (in-process, no subprocess)."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import pytest
import yaml
from mutants.behaviour_mutants import SettingsKeptOnDeactivation
from mutants.harness import emulator, specs
from mutants.mutants import (
    EstopWithout2004,
    NoErrorModeOnJointLimit,
    OutOfRangeGets1001,
    SecondControlAccepted,
    StatusMissingField,
    WrongJointVelReplyCode,
)
from mutants.safety_mutants import (
    EnablingDeviceSilent,
    RebootWithout3083,
    UpgradeAcceptsConnections,
)

from conformance.checks import Deviation
from conformance.emulator import Connections, MotionQueue, Robot
from conformance.engine import Outcome, Runner, RunOptions, TransportChannelFactory, motion_command_names
from conformance.engine._options import Profile
from conformance.reporting import ReportWriter
from conformance.suite import collect_cases
from conformance.transcript import TranscriptEntry
from conformance.transcripts import Message, TranscriptError, build_transcript, lint_transcripts, match_items
from conformance.transcripts._cases import default_transcripts_dir, transcript_cases
from conformance.transcripts._record import failing_case_transcript

FIXTURES = default_transcripts_dir()


def dropping(code: int) -> type[Robot]:
    """A robot that never sends ``code`` (as a reply or as an event)."""

    class Dropping(Robot):
        def reply(self, c: int, body: str | None = None, command_text: str = "") -> None:
            if c != code:
                super().reply(c, body, command_text)

        def emit(self, c: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
            if c != code:
                super().emit(c, body, control=control, monitoring=monitoring)

    Dropping.__name__ = f"Dropping{code}"
    return Dropping


class NoEstopStateOnConnect(Robot):
    """[3070] is never framed: the E-Stop state is missing from the state sent on connection (§3.1.2)."""

    def format_message(self, code: int, body: str) -> bytes:
        return b"" if code == 3070 else super().format_message(code, body)


class _QueueIgnoringPause(MotionQueue):
    def can_run(self) -> bool:
        return self.robot.activated and not self.robot.safety.error


class QueueRunsWhilePaused(Robot):
    """Queued commands run on receipt although the motion is paused (§3.1.4: they wait in the FIFO
    motion queue; §3.3.1: they run once ResumeMotion is received)."""

    motion_class = _QueueIgnoringPause


class MotionClearedOnControlOnly(Robot):
    """[2044] goes to the control port only (§3.2.3, Table 3: an event of the monitoring port too)."""

    def emit(self, c: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
        super().emit(c, body, control=control, monitoring=monitoring and c != 2044)


class _WatchdogNeverClosing(Connections):
    def watchdog_expired(self) -> None:
        self._watchdog = None
        self.watchdog_timeout = 0.0
        self.robot.safety.connection_dropped_stop()


class WatchdogNeverCloses(Robot):
    """The connection watchdog expires with [3086][1] but the control connection stays open (§3.3.6:
    'the robot will drop the TCP connection'); never closed, so no wait decides the verdict."""

    connections_class = _WatchdogNeverClosing


#: transcript id -> (emulator config that breaks its rule, the requirement the deviation must name)
BROKEN: dict[str, tuple[dict[str, Any], str]] = {
    "TX-3.1.1-control-connection": (
        {"emulator_class": SecondControlAccepted},
        "PROTO-CONTROL-SECOND-REFUSED",
    ),
    "TX-3.1.2-monitoring-connection": ({"robot_class": NoEstopStateOnConnect}, "MON-STATE-ON-CONNECT"),
    "TX-3.1.3-command-syntax": ({"robot_class": dropping(2152)}, "PROTO-COMMAND-CASE"),
    "TX-3.2.1-unknown-command": ({"robot_class": OutOfRangeGets1001}, "PROTO-ARGUMENT-ERROR"),
    "TX-3.2.2-command-responses": ({"robot_class": StatusMissingField}, "CODE-2007"),
    "TX-3.3.1-error-mode": ({"robot_class": dropping(2005)}, "PROTO-ERROR-MODE-RESET"),
    "TX-3.3.2-pstop2": ({"robot_class": dropping(3032)}, "SEQ-PSTOP2-CLEAR"),
    "TX-3.3.3-estop": ({"robot_class": EstopWithout2004}, "SEQ-ESTOP"),
    "TX-3.3.5-operation-mode": ({"robot_class": dropping(3080)}, "SEQ-OPERATION-MODE"),
    "TX-3.3.7-voltage-fluctuation": ({"robot_class": dropping(3082)}, "SEQ-VOLTAGE-FLUCTUATION"),
    "TX-3.3.10-standstill-fault": ({"robot_class": dropping(3085)}, "SEQ-STANDSTILL-FAULT"),
    "TX-3.3.11-minor-error": ({"robot_class": dropping(3087)}, "SEQ-MINOR-ERROR"),
    "TX-3.1.4-command-categories": ({"robot_class": QueueRunsWhilePaused}, "PROTO-QUEUED"),
    "TX-3.1.5-default-values": ({"robot_class": SettingsKeptOnDeactivation}, "PROTO-DEFAULTS-DEACTIVATION"),
    "TX-3.2.3-monitoring-port-messages": ({"robot_class": MotionClearedOnControlOnly}, "MON-EVENTS"),
    "TX-3.3.4-enabling-device": ({"robot_class": EnablingDeviceSilent}, "SEQ-ENABLING-DEVICE"),
    "TX-3.3.6-communication-drop": ({"robot_class": WatchdogNeverCloses}, "SEQ-CONNECTION-WATCHDOG"),
    "TX-3.3.8-robot-reboot": ({"robot_class": RebootWithout3083}, "SEQ-REBOOT"),
    "TX-3.3.9-redundancy-fault": ({"robot_class": dropping(3084)}, "SEQ-REDUNDANCY-FAULT"),
    # One per Table 1 error class (§3.2.1)
    "TX-table1-command-text": ({"robot_class": dropping(1002)}, "PROTO-SYNTAX-ERROR"),
    "TX-table1-arguments": ({"robot_class": OutOfRangeGets1001}, "PROTO-ARGUMENT-ERROR"),
    "TX-table1-state-preconditions": ({"robot_class": dropping(1026)}, "CODE-1026"),
    "TX-table1-motion-errors": ({"robot_class": NoErrorModeOnJointLimit}, "PROTO-ERROR-MODE-ENTER"),
    "TX-table1-connection": ({"emulator_class": UpgradeAcceptsConnections}, "PROTO-CONTROL-UPGRADE-REFUSED"),
    "TX-table1-requests-that-fail": ({"robot_class": dropping(1030)}, "CODE-1030"),
    "TX-table1-robot-faults": ({"robot_class": dropping(1025)}, "CODE-1025"),
}


def _run(cases: list[Any], report_dir: Path | None = None, **config: Any) -> list[Any]:
    with emulator(**config) as target:
        options = RunOptions(allow_motion=True, profile=Profile.QUICK, connect_timeout_s=3.0)
        runner = Runner(
            specs=specs(), target=target, options=options, factory=TransportChannelFactory(target)
        )
        record = runner.run(cases)
    if report_dir is not None:
        ReportWriter(report_dir).write(record, final=False)
    return list(record.results)


def test_every_fixed_transcript_lints_clean_against_the_specs() -> None:
    out = io.StringIO()
    assert lint_transcripts([FIXTURES], specs(), out) == 0, out.getvalue()


def test_a_transcript_that_names_an_unknown_code_or_connection_is_refused_with_every_problem() -> None:
    document = {
        "transcript": 1,
        "id": "TX-bad",
        "title": "bad",
        "requirements": ["NO-SUCH-REQUIREMENT"],
        "section": "3.1.1",
        "steps": [{"send": "GetStatusRobot"}, {"expect": {"conn": "control", "messages": [{"code": 9999}]}}],
    }
    with pytest.raises(TranscriptError) as raised:
        build_transcript(document, specs=specs())
    text = str(raised.value)
    assert "NO-SUCH-REQUIREMENT" in text and "9999" in text and "before any connect" in text


def test_the_matcher_takes_any_order_groups_optional_messages_and_numeric_tolerance_offline() -> None:
    transcript = build_transcript(
        yaml.safe_load(
            """
            transcript: 1
            id: TX-offline
            title: offline
            requirements: [SEQ-ESTOP]
            section: "3.3.3"
            steps:
              - connect: control
              - expect:
                  messages:
                    - any_order: [{code: 3070, payload: ["1"]}, {code: 2044}, {code: 2004, optional: true}]
                    - {code: 2152, payload: [{number: 25, tolerance: 0.01}]}
            """
        ),
        specs=specs(),
    )
    items = transcript.steps[1].items  # type: ignore[union-attr]
    good = [Message(2044, "Motion cleared."), Message(3070, "1"), Message(2152, "25.004")]
    assert match_items(items, good).complete
    assert not match_items(items, [Message(3070, "1"), Message(2044, ""), Message(2152, "25.5")]).complete
    assert match_items(items, [*good, Message(2007, "")], exact=True).extra == (3,)


def test_every_fixed_transcript_is_shown_to_fail_against_a_broken_emulator() -> None:
    assert {case.id for case in transcript_cases(specs())} == set(BROKEN)


def test_every_fixed_transcript_passes_against_the_bundled_emulator() -> None:
    results = _run(transcript_cases(specs()))
    assert len(results) == len(BROKEN)
    assert {r.case_id: r.outcome for r in results} == {r.case_id: Outcome.PASSED for r in results}, [
        (r.case_id, r.reason, [d.message for d in r.deviations]) for r in results
    ]


@pytest.mark.parametrize("transcript_id", sorted(BROKEN))
def test_each_fixed_transcript_fails_against_an_emulator_that_breaks_its_rule(transcript_id: str) -> None:
    config, requirement = BROKEN[transcript_id]
    cases = [case for case in transcript_cases(specs()) if case.id == transcript_id]
    (result,) = _run(cases, **config)
    assert result.outcome is Outcome.DEVIATION, (result.reason, result.detail)
    assert requirement in {d.requirement for d in result.deviations}


def test_a_failed_cases_transcript_replays_to_the_same_deviation_and_passes_on_the_clean_emulator(
    tmp_path: Path,
) -> None:
    cases = [case for case in collect_cases(specs()) if case.id == "CMD-GetJointVel"]
    (failed,) = _run(cases, tmp_path, robot_class=WrongJointVelReplyCode)
    assert failed.outcome is Outcome.DEVIATION
    written = tmp_path / "transcripts" / "CMD-GetJointVel.yaml"
    assert written.is_file()
    replay = transcript_cases(specs(), [written])
    (again,) = _run(replay, robot_class=WrongJointVelReplyCode)
    assert again.outcome is Outcome.DEVIATION
    assert {d.requirement for d in again.deviations} == {"CMD-GetJointVel"}
    (clean,) = _run(replay)
    assert clean.outcome is Outcome.PASSED, [d.message for d in clean.deviations]


def test_a_failed_cases_transcript_expects_monitoring_events_once_and_needs_motion_when_it_moved() -> None:
    def entry(t: float, channel: str, direction: str, data: bytes = b"", conn: int = 1) -> TranscriptEntry:
        return TranscriptEntry(t, channel, direction, data, 10000 if channel == "control" else 10001, conn)

    entries = [
        entry(0.0, "control", "open"),
        entry(0.1, "monitor", "open", conn=2),
        entry(0.2, "monitor", "rx", b"[3000][Connected to MCS500 R1 v11.1.4]\0[2007][1,1,0,0,0,1,1]\0", 2),
        entry(0.3, "control", "tx", b"MoveJoints(0,90,-50,0)\0"),
        entry(0.4, "monitor", "rx", b"[2026][0,90,-50,0]\0[2007][1,1,0,0,0,0,0]\0[2007][1,1,0,0,0,1,1]\0", 2),
        entry(0.5, "monitor", "rx", b"[3030][1]\0[2230][123]\0", 2),
    ]
    document = failing_case_transcript(
        "CASE",
        "title",
        ["PROTO-QUEUED"],
        "3.1.4",
        entries,
        [],
        motion_commands=motion_command_names(specs().commands.values()),
        periodic_codes=[code for code, spec in specs().codes.items() if spec.prd],
    )
    again = failing_case_transcript(
        "CASE",
        "title",
        ["PROTO-QUEUED"],
        "3.1.4",
        entries,
        [
            Deviation(
                requirement="PROTO-QUEUED", expected="[3012]", observed="nothing", message="no end of block"
            )
        ],
        periodic_codes=[code for code, spec in specs().codes.items() if spec.prd],
    )
    assert any(m.get("code") == 3012 for s in again["steps"] for m in s.get("expect", {}).get("messages", []))
    assert document["needs"] == ["motion"]
    monitor = [s["expect"] for s in document["steps"] if s.get("expect", {}).get("conn") == "monitor"]
    assert [[item["code"] for item in e["messages"][0]["any_order"]] for e in monitor] == [[2007, 3030]]
    build_transcript(document, specs=specs())  # a valid transcript
