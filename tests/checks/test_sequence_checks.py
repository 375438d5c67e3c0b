"""The §3.3.6 step checks: the robot closes the connection, the robot stops at once."""

from __future__ import annotations

from conformance.checks import Deviation, Note, sequence_connection_closed, sequence_motion_stopped


def test_a_connection_the_robot_closed_passes() -> None:
    assert sequence_connection_closed(True, 1.5, "SEQ-CONNECTION-WATCHDOG", "step 2") == []


def test_a_connection_still_open_after_the_wait_is_a_deviation() -> None:
    findings = sequence_connection_closed(False, 1.5, "SEQ-CONNECTION-WATCHDOG", "step 2")
    assert len(findings) == 1 and isinstance(findings[0], Deviation)
    assert findings[0].requirement == "SEQ-CONNECTION-WATCHDOG"


def test_unchanged_joint_positions_are_a_standstill() -> None:
    samples = [[1.0, 90.0, -50.0, 0.0], [1.0, 90.0, -50.0, 0.0]]
    assert sequence_motion_stopped(samples, "SEQ-COMMUNICATION-DROP", "step 1") == []


def test_joint_positions_that_still_change_are_a_deviation() -> None:
    samples = [[1.0, 90.0, -50.0, 0.0], [1.5, 90.0, -50.0, 0.0]]
    findings = sequence_motion_stopped(samples, "SEQ-COMMUNICATION-DROP", "step 1")
    assert len(findings) == 1 and isinstance(findings[0], Deviation)
    assert "0.500" in findings[0].observed


def test_fewer_than_two_samples_cannot_be_judged_and_give_a_note() -> None:
    findings = sequence_motion_stopped([[1.0, 2.0, 3.0, 4.0]], "SEQ-COMMUNICATION-DROP", "step 1")
    assert len(findings) == 1 and isinstance(findings[0], Note)
