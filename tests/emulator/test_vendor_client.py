"""The vendor's own client (mecademicpy 3.0.3) drives the emulator through a whole session."""

from __future__ import annotations

import time

import pytest

from conformance.emulator import EmulatorThread

mdr = pytest.importorskip("mecademicpy.robot", reason="mecademicpy is installed by the 'test' extra")


def test_mecademicpy_runs_a_whole_session_against_the_emulator(emulator: EmulatorThread) -> None:
    # mecademicpy takes "address:port" (Connect splits on ':'), so the emulator's free port works.
    robot = mdr.Robot()
    robot.Connect(address=f"127.0.0.1:{emulator.control_port}", timeout=5, disconnect_on_exception=False)
    try:
        assert robot.IsConnected()
        robot.ActivateRobot()
        robot.WaitActivated(timeout=5)
        robot.SetJointVel(100)
        robot.MoveJoints(20, -20, -50, 45)
        robot.MoveLin(150, 100, 130, 30)
        robot.WaitIdle(timeout=10)
        joints = robot.GetRtTargetJointPos(synchronous_update=True, timeout=5)
        pose = robot.GetRtTargetCartPos(synchronous_update=True, timeout=5)
        assert [round(v, 3) for v in pose[:3]] == [150.0, 100.0, 130.0]
        assert joints[2] == pytest.approx(-70.0)  # z = 200 mm flange height + d3

        robot.SetCheckpoint(7).wait(timeout=5)

        robot.MoveJoints(200, 0, 0, 0)  # joint 1 beyond +140°: 1007 when executed → error mode
        robot.WaitForError(timeout=5)
        assert robot.GetStatusRobot(synchronous_update=True, timeout=5).error_status
        robot.ResetError()
        robot.WaitErrorReset(timeout=5)
        robot.ResumeMotion()
        robot.WaitMotionResumed(timeout=5)

        robot.MoveJoints(-30, 40, -10, 0)
        robot.PauseMotion()
        robot.WaitMotionPaused(timeout=5)
        robot.ResumeMotion()
        robot.WaitMotionResumed(timeout=5)
        robot.WaitIdle(timeout=10)

        robot.SetJointVel(5)
        robot.MoveJoints(30, 30, 0, 0)
        checkpoint = robot.SetCheckpoint(9)
        robot.ClearMotion()
        robot.WaitMotionCleared(timeout=5)
        with pytest.raises(mdr.InterruptException):
            checkpoint.wait(timeout=5)  # discarded with [3040][9]
        robot.ResumeMotion()
        robot.WaitMotionResumed(timeout=5)

        robot.DeactivateRobot()
        robot.WaitDeactivated(timeout=5)
    finally:
        robot.Disconnect()
    assert not robot.IsConnected()


def test_mecademicpy_wait_idle_after_an_error_raises_within_a_second(emulator: EmulatorThread) -> None:
    # ERRATA-R-11: the SetCheckpoint that WaitIdle sends is refused with [1011] and discarded with
    # [3040][n]; mecademicpy 3.0.3 relies on that [3040] (it does not drop its checkpoint on [1011]).
    robot = mdr.Robot()
    robot.Connect(address=f"127.0.0.1:{emulator.control_port}", timeout=5, disconnect_on_exception=False)
    try:
        robot.ActivateRobot()
        robot.WaitActivated(timeout=5)
        robot.MoveJoints(200, 0, 0, 0)  # joint 1 beyond +140°: [1007] → error mode
        started = time.monotonic()
        with pytest.raises(mdr.InterruptException):
            robot.WaitIdle(timeout=10)  # its SetCheckpoint(8001…) gets [1011], then [3040][n]
        assert time.monotonic() - started < 1.0
        robot.ResetError()
        robot.WaitErrorReset(timeout=5)
        robot.ResumeMotion()
        robot.WaitMotionResumed(timeout=5)
        robot.DeactivateRobot()
        robot.WaitDeactivated(timeout=5)
    finally:
        robot.Disconnect()
