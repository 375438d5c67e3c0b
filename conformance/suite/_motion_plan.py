"""Small, safe motions: targets near the current position, inside the joint envelope, and back.

Safety first (a real robot may be on the other end): every target is the current joint set or pose
moved by a few degrees / millimetres, clamped inside the robot profile's joint limits with a margin;
velocity-mode commands use 1 °/s or 1 mm/s for the velocity timeout only. Completion is an event: a
``SetCheckpoint(n)`` queued after the motion and its ``[3030][n]`` (MC › SetCheckpoint), never a sleep.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from conformance.checks import floats_of, values_of
from conformance.engine import WAIT_SECONDS, SuiteError, Wait
from conformance.suite._arguments import number_text
from conformance.suite._driver import Driver
from conformance.transport import DeadlineExceeded

if TYPE_CHECKING:
    from conformance.engine import CaseContext
    from conformance.spec import CommandSpec, SpecSet
    from conformance.suite._driver import Exchange

#: How far a test move goes (degrees for joints 1, 2, 4; millimetres for joint 3 and Cartesian moves).
STEP = 2.0
#: Kept away from each joint limit.
MARGIN = 5.0
#: Checkpoint ids the suite uses, counted per run (MC › SetCheckpoint: 1–8,000).
FIRST_CHECKPOINT, LAST_CHECKPOINT = 7001, 8000
MOTION_WAIT_S = WAIT_SECONDS[Wait.MOTION]
#: The set-up goal of every case that waits for the end of a move (RunMemory).
CHECKPOINT_GOAL = "checkpoints-reached"
#: Elbow angle of the working posture (BT › Workspace and singularities: θ2 = 0 is the singular
#: stretched arm) and spline-shaft height (room to move up and down).
WORKING_ELBOW = 20.0
WORKING_D3 = -20.0


def plans_in_cartesian_space(specs: SpecSet, command: CommandSpec) -> bool:
    """True for a move planned in Cartesian space (the profile's ``cartesian.moves``): it needs a posture
    away from the stretched-arm singularity."""
    form = specs.robot.cartesian
    return form is not None and command.name in form.moves


def next_checkpoint(driver: Driver) -> int:
    """A checkpoint id not used before in this run (the run's memory counts them)."""
    value = driver.ctx.memory.next_number("checkpoint", FIRST_CHECKPOINT)
    if value > LAST_CHECKPOINT:
        raise SuiteError("the suite ran out of checkpoint ids")
    return value


class MotionPlanner:
    """Plans the suite's motions from where the robot is (GetRtTargetJointPos / GetRtTargetCartPos)."""

    def __init__(self, driver: Driver) -> None:
        self.driver = driver
        self.home = self.joints()
        self.moved = False

    # ------------------------------------------------------------------ where the robot is
    def joints(self) -> list[float]:
        reply = self.driver.exchange("GetRtTargetJointPos()").message
        values = floats_of(reply) if reply is not None and reply.code == 2200 else None
        if values is None or len(values) < 5:
            raise SuiteError(f"GetRtTargetJointPos gave no joint set ({reply})")
        return values[1:5]

    def pose(self) -> list[float]:
        reply = self.driver.exchange("GetRtTargetCartPos()").message
        values = floats_of(reply) if reply is not None and reply.code == 2201 else None
        if values is None or len(values) < 5:
            raise SuiteError(f"GetRtTargetCartPos gave no pose ({reply})")
        return values[1:5]

    def _limits(self, index: int) -> tuple[float, float]:
        order = self.driver.specs.robot.joint_order  # the profile's joint vector (robots/<model>.yaml)
        limits = self.driver.specs.robot.joints.get(order[index]) if index < len(order) else None
        low = limits.min if limits is not None and limits.min is not None else -90.0
        high = limits.max if limits is not None and limits.max is not None else 90.0
        return low + MARGIN, high - MARGIN

    def _step(self, index: int, value: float, amount: float = STEP) -> float:
        low, high = self._limits(index)
        return amount if value + amount <= high else -amount if value - amount >= low else 0.0

    def joint_target(self) -> list[float]:
        current = self.joints()
        return [value + self._step(index, value) for index, value in enumerate(current)]

    def moves(self, command: CommandSpec) -> bool:
        """True for the commands whose accepted form moves the robot."""
        return command.name.startswith("Move")

    def conservative_velocity(self) -> str | None:
        """Set the run's joint velocity (``--velocity``); returns the previous value to restore."""
        reply = self.driver.exchange("GetJointVel()").message
        previous = values_of(reply)[0] if reply is not None and reply.code == 2152 and reply.body else None
        percent = number_text(self.driver.ctx.options.velocity_percent)
        self.driver.exchange(f"SetJointVel({percent})")
        return previous

    def working_posture(self) -> None:
        """Bend the elbow and lower the shaft a little when the arm is stretched (a singular posture)."""
        current = self.joints()
        target = list(current)
        if abs(current[1]) < WORKING_ELBOW / 2:
            target[1] = WORKING_ELBOW if self._step(1, current[1], WORKING_ELBOW) > 0 else -WORKING_ELBOW
        if current[2] > WORKING_D3:
            target[2] = WORKING_D3
        if target != current:
            self.move_joints(target)

    def _z_step(self) -> float:
        return self._step(2, self.joints()[2])

    # ------------------------------------------------------------------ arguments
    def still_args(self, command: CommandSpec) -> list[str]:
        """Arguments that do not move the robot at all (zero-length or zero-velocity motion)."""
        name = command.name
        if name in ("MoveJoints",):
            return [number_text(v) for v in self.joints()]
        if name in ("MovePose", "MoveLin", "MoveJump"):
            return [number_text(v) for v in self.pose()]
        if name == "Delay":
            return ["0.01"]
        if name == "SetCheckpoint":
            return [str(next_checkpoint(self.driver))]
        if name.startswith("Move"):
            return ["0"] * len(command.args)
        from conformance.suite._arguments import valid_args

        return valid_args(self.driver.specs, command)

    def moving_args(self, command: CommandSpec) -> list[str]:
        """Arguments of a small move (a few degrees or millimetres, 1 unit/s in velocity mode)."""
        name = command.name
        if name == "MoveJoints":
            self.moved = True
            return [number_text(v) for v in self.joint_target()]
        if name == "MoveJointsRel":
            self.moved = True
            return [number_text(self._step(index, value)) for index, value in enumerate(self.joints())]
        if name == "MoveJointsVel":
            self.moved = True
            return [number_text(1.0 if self._step(0, self.joints()[0]) > 0 else -1.0), "0", "0", "0"]
        if name in ("MovePose", "MoveLin", "MoveJump"):
            self.moved = True
            x, y, z, gamma = self.pose()
            # Along z only: joint 3 alone moves, away from the singular stretched arm of the zero posture.
            return [number_text(x), number_text(y), number_text(z + self._z_step()), number_text(gamma)]
        if name in ("MoveLinRelTrf", "MoveLinRelWrf"):
            self.moved = True
            return ["0", "0", number_text(self._z_step()), "0"]
        if name in ("MoveLinVelTrf", "MoveLinVelWrf"):
            self.moved = True
            return ["0", "0", "1" if self._z_step() > 0 else "-1", "0"]
        return self.still_args(command)

    # ------------------------------------------------------------------ waiting
    def checkpoint(self, timeout: float = MOTION_WAIT_S) -> int:
        """Queue a checkpoint and wait until the robot reports it reached ([3030][n])."""
        ctx = self.driver.ctx
        ctx.check_blocked(CHECKPOINT_GOAL)
        number = next_checkpoint(self.driver)
        mark = self.driver.send(f"SetCheckpoint({number})")
        # Leave enough of the case's budget to ask the robot's state when the checkpoint does not come.
        reserve = ctx.options.scaled(2 * WAIT_SECONDS[Wait.REPLY])
        waited = min(ctx.options.scaled(timeout), max(0.5, ctx.remaining() - reserve))
        try:
            self.driver.control.wait_for(
                lambda r: r.code == 3030 and (r.body or "").strip() == str(number),
                since=mark,
                timeout=waited,
            )
        except DeadlineExceeded as silence:
            self._checkpoint_missing(number, mark, silence)
        return number

    def _checkpoint_missing(self, number: int, mark: int, silence: DeadlineExceeded) -> None:
        """MC › SetCheckpoint: [3030][n] once the motion queued before it has run. Without it the suite
        cannot know when a move ended, so every motion case needs it (a shared set-up). Judged by state,
        not by how long the wait was: a robot still busy (eob 0) or paused has not reached the checkpoint
        yet — no verdict; one that reports end of block (eob 1) has run it, and replies come in order,
        so its [3030][n] must be there before that status reply."""
        ctx = self.driver.ctx
        ctx.judge_silence(silence)
        values = self.driver.status()  # answered: the endpoint is alive
        if any(
            m.code == 3030 and (m.body or "").strip() == str(number) for m in self.driver.control.since(mark)
        ):
            return  # it came after all, before the status reply (a slow endpoint)
        if values.get("eob") == 0 or values.get("pm") == 1 or values.get("es") == 1:
            raise SuiteError(
                f"SetCheckpoint({number}) not reached within {silence.timeout:g} s while the robot is "
                f"still busy or stopped ({values}): the case's budget is too short for this motion"
            )
        self.driver.setup_failed(
            CHECKPOINT_GOAL,
            "CMD-SetCheckpoint",
            f"[3030][{number}] once the motion queued before SetCheckpoint({number}) has run",
            f"nothing within {silence.timeout:g} s, nor before the status reply that says end of block "
            "(eob=1)",
        )

    def await_completion(self, exchange: Exchange) -> None:
        """Wait until the motion accepted in ``exchange`` (and everything queued before) has run."""
        self.checkpoint()

    def move_joints(self, target: list[float]) -> None:
        self.driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in target) + ")")
        self.moved = True
        self.checkpoint()

    def return_home(self) -> None:
        """Back to where the planner found the robot (only if it moved and is still able to move)."""
        if not self.moved:
            return
        status = self.driver.status()
        if status.get("as") != 1 or status.get("es") == 1:
            return
        if status.get("pm") == 1:
            self.driver.resume()
        self.driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in self.home) + ")")
        self.checkpoint()
        self.moved = False


def run_with_planner(body: Callable[[Driver, MotionPlanner], None]) -> Callable[[CaseContext], None]:
    """A case function that runs ``body`` activated at a conservative velocity, then (whatever happened)
    brings the robot back to a known state, to where it started and to the velocity it had."""

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        planner = MotionPlanner(driver)
        previous = planner.conservative_velocity()
        try:
            body(driver, planner)
        finally:
            driver.known_state(activated=True)
            planner.return_home()
            if previous is not None:
                driver.exchange(f"SetJointVel({previous})")

    return run
