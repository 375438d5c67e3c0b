"""How the suite is built from specs/: ids, requirements, markers and needs; safe, boundary-outside
arguments; replies told from background messages; a transcript re-judged offline."""

from __future__ import annotations

import pytest

from conformance.engine import CASE_MARKERS, RunMemory, RunOptions
from conformance.protocol import RobotMessage
from conformance.suite import collect_cases
from conformance.suite._arguments import invalid_values, valid_args, wrong_arity
from conformance.suite._driver import ASYNCHRONOUS_CODES, Driver, pick_reply
from conformance.transport import ReceivedMessage
from mutants.harness import specs

KNOWN_NEEDS = {"motion", "deactivation", "stimulus"}


def test_every_case_id_is_unique_and_starts_with_a_requirement_of_the_spec() -> None:
    cases = collect_cases(specs())
    ids = [case.id for case in cases]
    assert len(ids) == len(set(ids))
    for case in cases:
        # Transcript cases are named by the transcript's id (docs/transcripts.md), TX-<section>-…
        assert case.id.startswith("TX-") or case.id.split("/", 1)[0] in specs().requirements, case.id
        assert set(case.requirements) <= set(specs().requirements), case.id


def test_markers_and_needs_are_the_ones_the_engine_knows() -> None:
    for case in collect_cases(specs()):
        assert case.markers <= CASE_MARKERS.keys(), case.id
        assert all(need in KNOWN_NEEDS or need.startswith("stimulus:") for need in case.needs), case.id


def test_every_command_and_every_sequence_has_its_case() -> None:
    ids = {case.id for case in collect_cases(specs())}
    assert {command.id for command in specs().commands.values()} <= ids
    assert set(specs().sequences) <= ids


def test_cases_that_send_queued_commands_need_motion() -> None:
    for case in collect_cases(specs()):
        name = case.id.split("/", 1)[0].removeprefix("CMD-")
        command = specs().commands.get(name)
        if command is not None and command.execution == "queued":
            assert "motion" in case.needs, case.id


def test_no_invalid_value_puts_a_motion_target_outside_the_joint_envelope() -> None:
    for command in specs().commands.values():
        for invalid in invalid_values(specs(), command):
            arg = command.args[invalid.index]
            if command.category == "motion" or command.execution == "queued":
                assert not (arg.profile or "").startswith("joints."), (command.name, arg.name)


def test_invalid_values_lie_just_outside_the_range_and_avoid_accepted_specials() -> None:
    joint_vel = specs().commands["SetJointVel"]
    values = sorted(float(v.value) for v in invalid_values(specs(), joint_vel))
    assert values[0] < 0.001 and values[-1] > 100
    assert values[-1] <= 101
    watchdog = specs().commands["ConnectionWatchdog"]
    assert all(float(v.value) != 0 for v in invalid_values(specs(), watchdog))
    checkpoint = specs().commands["SetCheckpoint"]
    assert all(not 8001 <= float(v.value) <= 8191 for v in invalid_values(specs(), checkpoint))


def test_a_wrong_arity_is_outside_every_accepted_count() -> None:
    move_lin = specs().commands["MoveLin"]
    wrong = wrong_arity(specs(), move_lin, valid_args(specs(), move_lin))
    assert wrong is not None and len(wrong) == 7  # 4 and 6 are both accepted (errata P-1)
    assert wrong_arity(specs(), specs().commands["SetRealTimeMonitoring"], []) is None


def _received(code: int, body: str = "") -> ReceivedMessage:
    return ReceivedMessage(RobotMessage(code, body), b"", (), 0.0, "control", 0)


def test_the_reply_is_the_command_code_not_a_background_message() -> None:
    window = [_received(2007, "1,1,0,0,0,0,0"), _received(3030, "5"), _received(2152, "25")]
    reply = pick_reply(window, {2152, 1005}, {2007} | ASYNCHRONOUS_CODES)
    assert reply is not None and reply.code == 2152
    assert pick_reply(window[:2], {2152}, {2007} | ASYNCHRONOUS_CODES) is None


def test_a_recorded_transcript_is_re_judged_offline() -> None:
    from types import SimpleNamespace

    from conformance.checks import Deviation, Finding
    from conformance.suite import Driver, judge_transcript
    from conformance.transcript import TranscriptEntry

    reported: list[Finding] = []
    ctx = SimpleNamespace(specs=specs(), options=RunOptions(), report=lambda *f: reported.extend(f))
    entries = [
        TranscriptEntry(1.0, "monitor", "rx", b"[3000][Connected to MCS500 R1 v11.1.4]\x00", 10001, 7),
        TranscriptEntry(1.1, "monitor", "rx", b"[2007][1, 1,0,0,0,1,1]\x00[2230][15000]\x00", 10001, 7),
        TranscriptEntry(1.2, "control", "rx", b"[3000][Connected to MCS500 R1 v11.1.4]\n", 10000, 8),
    ]
    codes = judge_transcript(Driver(ctx), entries)  # type: ignore[arg-type]
    assert {3000, 2007, 2230} <= codes
    deviations = {f.requirement for f in reported if isinstance(f, Deviation)}
    assert {"PROTO-MONITOR-NO-BLANKS", "PROTO-MESSAGE-NUL"} <= deviations


def test_checkpoint_ids_are_counted_per_run_so_every_run_starts_from_the_same_id() -> None:
    from types import SimpleNamespace

    from conformance.suite._motion_plan import FIRST_CHECKPOINT, next_checkpoint

    def driver_of_a_new_run() -> Driver:
        return SimpleNamespace(ctx=SimpleNamespace(memory=RunMemory()))  # type: ignore[return-value]

    first_run, second_run = driver_of_a_new_run(), driver_of_a_new_run()
    assert [next_checkpoint(first_run) for _ in range(3)] == [
        FIRST_CHECKPOINT,
        FIRST_CHECKPOINT + 1,
        FIRST_CHECKPOINT + 2,
    ]
    assert next_checkpoint(second_run) == FIRST_CHECKPOINT


def test_a_run_that_uses_up_its_checkpoint_ids_is_a_suite_error_not_a_deviation() -> None:
    from types import SimpleNamespace

    from conformance.engine import SuiteError
    from conformance.suite._motion_plan import FIRST_CHECKPOINT, LAST_CHECKPOINT, next_checkpoint

    driver: Driver = SimpleNamespace(ctx=SimpleNamespace(memory=RunMemory()))  # type: ignore[assignment]
    for _ in range(LAST_CHECKPOINT - FIRST_CHECKPOINT + 1):
        next_checkpoint(driver)
    with pytest.raises(SuiteError, match="ran out of checkpoint ids"):
        next_checkpoint(driver)
