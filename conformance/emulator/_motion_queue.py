"""The motion queue: the FIFO of queued commands, the segment being played, pause, clear and checkpoints.

§3.1.4: queued commands run one after the other, in the order received, once the robot is activated
and not in error, paused or stopped by a safety signal. What one dequeued command *does* is the robot's
``run_<Name>`` (:meth:`Robot.execute_queued`); this part only decides when it runs and what the
end-of-block / end-of-movement flags and messages are (RC › SetEob, SetEom). Time is the event loop's
monotonic clock, so motion runs in simulated real time.
"""

from __future__ import annotations

import asyncio
from collections import deque
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from conformance.emulator._arguments import Value
from conformance.emulator._kinematics import JointVector, Pose
from conformance.emulator._motion import ZERO_JOINTS, HoldSegment, Segment

if TYPE_CHECKING:
    from conformance.emulator._robot import RobotCore

#: Commands that take effect at once while a velocity-mode move runs (BT › Position and velocity modes).
VELOCITY_COMMANDS = frozenset({"MoveJointsVel", "MoveLinVelTrf", "MoveLinVelWrf"})
CHECKPOINT_COMMAND = "SetCheckpoint"


class MotionFault(Exception):
    """An error met while executing a queued command: the robot enters error mode (§3.2.1, §3.3.1)."""

    def __init__(self, code: int, text: str) -> None:
        super().__init__(code, text)
        self.code = code
        self.text = text


@dataclass
class QueuedCommand:
    """One entry of the motion queue (FIFO, §3.1.4)."""

    name: str
    values: tuple[Value, ...]
    text: str
    #: Joint or pose target already resolved (a resumed or relative move).
    target_joints: JointVector | None = None
    target_pose: Pose | None = None
    #: Remaining time of a Delay interrupted by PauseMotion.
    remaining: float | None = None


@dataclass
class ActiveSegment:
    """The segment being played and how to resume it after PauseMotion."""

    segment: Segment
    source: QueuedCommand
    resume: QueuedCommand | None = None


@dataclass
class MotionQueue:
    """The queue, the segment being played, the joint set at rest and the flags eob, eom and pm."""

    robot: RobotCore
    queue: deque[QueuedCommand] = field(default_factory=deque)
    active: ActiveSegment | None = None
    joints: JointVector = ZERO_JOINTS
    timer: asyncio.TimerHandle | None = None
    moving: bool = False
    end_of_block: bool = True
    #: pm of [2007]: PauseMotion, error mode, ClearMotion and the stops set it; ResumeMotion clears it.
    paused: bool = False
    last_checkpoint: int = 0
    last_discarded_checkpoint: int = 0

    def boot(self, joints: JointVector) -> None:
        self.cancel_timer()
        self.queue.clear()
        self.active = None
        self.moving = False
        self.end_of_block = True
        self.paused = False
        self.joints = joints
        self.last_checkpoint = 0
        self.last_discarded_checkpoint = 0

    # ----------------------------------------------------------------------------------------------
    # Where the robot is
    # ----------------------------------------------------------------------------------------------
    def current_joints(self, now: float) -> JointVector:
        """Target joint set at ``now`` (the trajectory generator's output, RT › GetRtTargetJointPos)."""
        active = self.active
        return self.joints if active is None else active.segment.joints_at(now)

    def current_joint_velocity(self, now: float) -> JointVector:
        active = self.active
        return ZERO_JOINTS if active is None else active.segment.joint_velocity_at(now)

    # ----------------------------------------------------------------------------------------------
    # Running the queue
    # ----------------------------------------------------------------------------------------------
    def can_run(self) -> bool:
        robot = self.robot
        return (
            robot.activated
            and not robot.safety.error
            and not self.paused
            and not robot.safety.motion_blocked()
        )

    def enqueue(self, item: QueuedCommand) -> None:
        """Append to the FIFO motion queue (§3.1.4) and advance it."""
        active = self.active
        if (
            active is not None
            and active.segment.velocity_mode
            and (item.name in VELOCITY_COMMANDS or item.name == CHECKPOINT_COMMAND)
        ):
            # BT › Position and velocity modes: in velocity mode, velocity commands and SetCheckpoint
            # take effect at once; everything else waits for the velocity timeout.
            if item.name == CHECKPOINT_COMMAND:
                self.checkpoint_reached(int(float(item.values[0])))
                return
            self.halt()
            self.queue.appendleft(item)
        else:
            self.queue.append(item)
        self.pump()

    def pump(self) -> None:
        """Advance the queue as far as possible now; schedule the next wake-up at the segment's end."""
        robot = self.robot
        now = robot.now()
        while True:
            active = self.active
            if active is not None:
                if not active.segment.is_finished(now):
                    break
                self.joints = active.segment.joints_at(active.segment.end_time)
                self.active = None
                continue
            if not self.can_run() or not self.queue:
                break
            item = self.queue.popleft()
            try:
                segment = robot.execute_queued(item, now)
            except MotionFault as fault:
                robot.safety.enter_error_mode(fault.code, fault.text)
                break
            if segment is not None:
                self.active = segment
        self.update_motion_flags()
        self.schedule_wakeup()
        robot.publish_status()

    def schedule_wakeup(self) -> None:
        self.cancel_timer()
        active = self.active
        if active is not None:
            self.timer = self.robot.loop.call_at(active.segment.end_time, self.pump)

    def cancel_timer(self) -> None:
        if self.timer is not None:
            self.timer.cancel()
            self.timer = None

    def update_motion_flags(self, *, suppress_end_of_movement: bool = False) -> None:
        """Recompute eom/eob and send [3004] / [3012] on their rising edges (RC › SetEom, SetEob)."""
        robot = self.robot
        active = self.active
        moving = active is not None and not active.segment.stationary
        end_of_block = active is None and not self.queue
        if (
            self.moving
            and not moving
            and not suppress_end_of_movement
            and robot.settings.number("SetEom") == 1
        ):
            robot.reply(3004)
        if end_of_block and not self.end_of_block and robot.settings.number("SetEob") == 1:
            robot.reply(3012)
        self.moving = moving
        self.end_of_block = end_of_block

    # ----------------------------------------------------------------------------------------------
    # Stopping
    # ----------------------------------------------------------------------------------------------
    def halt(self, now: float | None = None) -> ActiveSegment | None:
        """Stop where the robot is (the manual's deceleration is not modelled) and keep the position."""
        active = self.active
        if active is None:
            return None
        self.joints = active.segment.joints_at(self.robot.now() if now is None else now)
        self.active = None
        self.cancel_timer()
        return active

    def pause(self) -> None:
        """Stop where the robot is and keep the rest of the move for ResumeMotion (RC › PauseMotion)."""
        self.paused = True
        active = self.halt()
        if active is not None and active.resume is not None:
            resume = active.resume
            if resume.name == "Delay" and isinstance(active.segment, HoldSegment):
                elapsed = self.robot.now() - active.segment.start_time
                resume.remaining = max(0.0, active.segment.duration - elapsed)
            self.queue.appendleft(resume)

    def discard(self) -> None:
        """Delete every pending command; each pending checkpoint is discarded with [3040][n] (MC p. 151)."""
        pending = list(self.queue)
        self.queue.clear()
        for item in pending:
            if item.name == CHECKPOINT_COMMAND:
                self.checkpoint_discarded(int(float(item.values[0])))

    def stop_and_clear(self) -> bool:
        """Full stop and empty queue (ClearMotion, error mode, stops); True if the robot was moving."""
        was_moving = self.moving
        self.halt()
        self.discard()
        return was_moving

    # ----------------------------------------------------------------------------------------------
    # Checkpoints (MC › SetCheckpoint)
    # ----------------------------------------------------------------------------------------------
    def checkpoint_reached(self, number: int) -> None:
        """[3030][n] on both ports (MC › SetCheckpoint) and [2227][t,n] on monitoring (Table 3 chg)."""
        robot = self.robot
        self.last_checkpoint = number
        robot.emit(3030, str(number), control=True, monitoring=True)
        robot.emit(2227, f"{robot.timestamp_us()},{number}", control=False, monitoring=True)

    def checkpoint_discarded(self, number: int) -> None:
        """[3040][n]: checkpoint discarded before it was reached (Table 2; MC p. 151)."""
        self.last_discarded_checkpoint = number
        self.robot.reply(3040, str(number))
