"""Motion queue: real-time execution, checkpoints, EOB/EOM, pause/resume/clear, motion errors (MC, RC)."""

from __future__ import annotations

import time

import pytest

from conformance.emulator import EmulatorThread

from .conftest import Wire, activate, status, wait_moving


def joints_of(control: Wire) -> list[float]:
    reply = control.request("GetRtTargetJointPos", 2200)
    return [float(v) for v in reply.body.split(",")[1:]]


def pose_of(control: Wire) -> list[float]:
    reply = control.request("GetRtTargetCartPos", 2201)
    return [float(v) for v in reply.body.split(",")[1:]]


def test_move_joints_reaches_its_target_in_simulated_real_time(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(100)")
    started = time.monotonic()
    control.send("MoveJoints(20,-20,-50,45)")
    wait_moving(control)  # moving: eob = eom = 0
    control.wait_for(3012, timeout=5)
    elapsed = time.monotonic() - started
    assert joints_of(control) == pytest.approx([20, -20, -50, 45])
    assert elapsed > 0.05  # it took time: the move is not instantaneous
    assert status(control)[5:] == (1, 1)


def test_slower_joint_velocity_makes_a_longer_move(control: Wire) -> None:
    activate(control)
    durations = []
    for velocity, target in ((100, 20), (4, 0)):
        control.send(f"SetJointVel({velocity})")
        started = time.monotonic()
        control.send(f"MoveJoints({target},0,0,0)")
        control.wait_for(3012)
        durations.append(time.monotonic() - started)
    assert durations[1] > durations[0] * 2


def test_move_lin_follows_a_straight_line(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(100)")
    control.send("MoveJoints(0,90,0,0)")
    control.wait_for(3012)
    start = pose_of(control)
    control.send("SetCartLinVel(200)")
    control.send("MoveLin(150,100,130,30)")
    samples = []
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        samples.append(pose_of(control))
        if status(control)[5] == 1:
            break
    end = pose_of(control)
    assert end == pytest.approx([150, 100, 130, 30], abs=1e-3)
    for x, y, _z, _g in samples:
        # Every sampled point lies on the segment start → end (2D cross product ≈ 0).
        cross = (end[0] - start[0]) * (y - start[1]) - (end[1] - start[1]) * (x - start[0])
        assert abs(cross) < 1e-2 * max(1.0, abs(end[0] - start[0]) + abs(end[1] - start[1])) * 100


def test_checkpoint_is_reported_on_control_and_monitoring(control: Wire, monitor: Wire) -> None:
    activate(control)
    control.send("SetJointVel(100)")
    control.send("MoveJointsRel(5,0,0,0)")
    control.send("SetCheckpoint(42)")
    assert control.wait_for(3030).body == "42"
    assert monitor.wait_for(3030).body == "42"
    assert control.request("GetCheckpoint").body == "42"


def test_end_of_block_comes_after_the_last_checkpoint(control: Wire) -> None:
    activate(control)
    # One write: both are queued before the move can end (sent apart, a slow machine may let the
    # queue run empty, and so send EOB, before the checkpoint arrives — which would be right).
    control.send_bytes(b"MoveJointsRel(2,0,0,0)\x00SetCheckpoint(1)\x00")
    codes = [m.code for m in control.collect_until(3012)]
    assert codes.index(3030) < codes.index(3012)


def test_end_of_movement_is_sent_only_when_enabled(control: Wire) -> None:
    activate(control)
    control.send("MoveJointsRel(2,0,0,0)")
    assert 3004 not in [m.code for m in control.collect_until(3012)]
    control.request("SetEom(1)")
    control.send("MoveJointsRel(2,0,0,0)")
    assert 3004 in [m.code for m in control.collect_until(3012)]


def test_disabled_end_of_block_is_not_sent(control: Wire) -> None:
    activate(control)
    assert control.request("SetEob(0)").code == 2055
    control.send("MoveJointsRel(2,0,0,0)")
    control.send("SetCheckpoint(3)")
    messages = control.collect_until(3030)
    messages += control.barrier()
    assert 3012 not in [m.code for m in messages]


def test_pause_motion_stops_the_robot_and_resume_finishes_the_move(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(10)")
    control.send("MoveJoints(60,0,0,0)")
    wait_moving(control)
    control.send("PauseMotion")
    replies = control.collect_until(3004)
    assert 2042 in [m.code for m in replies]
    paused_at = joints_of(control)
    assert 0 < paused_at[0] < 60
    assert status(control)[4] == 1
    assert joints_of(control) == paused_at  # standing still while paused
    control.send("SetJointVel(100)")
    assert control.request("ResumeMotion").code == 2043
    control.wait_for(3012)
    assert joints_of(control)[0] == pytest.approx(60)


def test_clear_motion_discards_pending_checkpoints_with_3040(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(5)")
    control.send("MoveJoints(60,0,0,0)")
    control.send("SetCheckpoint(11)")
    control.send("SetCheckpoint(12)")
    control.send("ClearMotion")
    messages = control.collect_until(2044)
    messages += control.barrier()
    discarded = [m.body for m in messages if m.code == 3040]
    assert discarded == ["11", "12"]
    assert status(control)[4:6] == (1, 1)  # pm = 1, eob = 1
    assert control.request("GetCheckpointDiscarded").body == "12"
    control.send("MoveJointsRel(1,0,0,0)")
    assert status(control)[5] == 0  # queued but not executed until ResumeMotion
    control.send("ResumeMotion")
    control.wait_for(3012)


def test_joint_limit_from_the_queue_enters_error_mode(control: Wire, monitor: Wire) -> None:
    activate(control)
    control.send("MoveJoints(0,0,-200,0)")
    error = control.wait_for(1007)
    assert "joint 3" in error.body
    assert monitor.wait_for(lambda m: m.code == 2007 and m.body.split(",")[3] == "1").code == 2007
    assert status(control)[3:5] == (1, 1)
    assert control.request("ResetError").code == 2005
    assert status(control)[3:5] == (0, 1)
    assert control.request("ResetError").code == 2006
    assert control.request("ResumeMotion").code == 2043


def test_error_mode_clears_the_queue_and_discards_checkpoints(control: Wire) -> None:
    activate(control)
    control.send("PauseMotion")
    control.wait_for(2042)
    control.send("MoveJoints(0,0,5,0)")
    control.send("SetCheckpoint(4)")
    control.send("ResumeMotion")
    messages = control.collect_until(1007)
    messages += control.barrier()
    assert "4" in [m.body for m in messages if m.code == 3040]
    assert control.request("GetCmdPendingCount").code in (1011, 2080)


def test_unreachable_pose_enters_error_mode_with_1016(control: Wire) -> None:
    activate(control)
    control.send("MovePose(400,0,0,0)")
    control.wait_for(1016)
    assert status(control)[3] == 1


def test_move_lin_out_of_the_workspace_is_refused_with_1016(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(100)")
    control.send("MoveJoints(0,90,0,0)")
    control.wait_for(3012)
    control.send("MoveLin(300,0,0,0)")
    control.wait_for(1016)


def test_velocity_move_stops_after_the_velocity_timeout(control: Wire) -> None:
    activate(control)
    control.send("SetVelTimeout(0.2)")
    control.send("MoveJointsVel(10,0,0,0)")
    control.wait_for(3012, timeout=3)
    assert joints_of(control)[0] == pytest.approx(2.0, abs=0.05)


def test_delay_keeps_the_queue_busy(control: Wire) -> None:
    activate(control)
    started = time.monotonic()
    control.send("Delay(0.3)")
    control.send("SetCheckpoint(2)")
    control.wait_for(3030)
    assert time.monotonic() - started >= 0.25


def test_deactivation_discards_pending_checkpoints(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(5)")
    control.send("MoveJoints(60,0,0,0)")
    control.send("SetCheckpoint(8)")
    control.send("DeactivateRobot")
    messages = control.collect_until(2004)
    assert "8" in [m.body for m in messages if m.code == 3040]
    assert status(control)[0] == 0


def test_connection_drop_while_moving_raises_3086(emulator: EmulatorThread, monitor: Wire) -> None:
    first = Wire(emulator.control_port)
    first.wait_for(3000)
    activate(first)
    first.send("SetJointVel(5)")
    first.send("MoveJoints(60,0,0,0)")
    wait_moving(first)
    first.close()
    assert monitor.wait_for(lambda m: m.code == 3086 and m.body == "1").body == "1"
    second = Wire(emulator.control_port)
    second.wait_for(3000)
    assert second.wait_for(3086).body == "2"
    second.send("ResumeMotion")
    assert second.wait_for(3086).body == "0"
    second.wait_for(2043)
    second.close()
