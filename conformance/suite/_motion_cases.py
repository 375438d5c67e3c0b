"""Motion cases: reached joint set and pose, checkpoints [3030]/[3040], EOB/EOM, pause/resume/clear,
queued vs instantaneous execution (MC, RC pages; §3.1.4; §3.2.2). Every case here needs ``motion``.

Small moves only (a few degrees or millimetres from where the robot is, inside the joint envelope) at the
run's velocity; each case returns to where it started. Completion and absence are proven with
checkpoints and barriers, never with sleeps.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from typing import TYPE_CHECKING

from conformance.checks import (
    ExpectedMessage,
    Note,
    checkpoint_reported,
    eob_eom_conformance,
    floats_of,
    message_not_sent,
    messages_of,
    motion_not_answered,
    position_reached,
    queued_setting_in_order,
    sequence_step_conformance,
    setting_value_conforms,
    status_after_command,
    values_of,
)
from conformance.suite._arguments import number_text
from conformance.suite._cases import make_case
from conformance.suite._driver import ASYNCHRONOUS_CODES, EVENT_WAIT_S, REPLY_WAIT_S, Driver
from conformance.suite._motion_plan import MOTION_WAIT_S, MotionPlanner, next_checkpoint, run_with_planner
from conformance.transport import DeadlineExceeded

if TYPE_CHECKING:
    from conformance.engine import Case
    from conformance.spec import SpecSet

#: Target positions are planner values: exact to the printed decimals (6) within this tolerance.
TARGET_TOLERANCE = 0.001
#: Measured positions (encoders) settle within this tolerance once the robot stands still.
MEASURED_TOLERANCE = 0.1


def _motion_case(
    specs: SpecSet,
    case_id: str,
    title: str,
    body: Callable[[Driver, MotionPlanner], None],
    requirements: list[str] | None = None,
) -> Case:
    return make_case(
        specs,
        case_id,
        title,
        run_with_planner(body),
        requirements=requirements or [],
        markers=["motion"],
        needs=["motion"],
        budget_s=60.0,
    )


def joints_reached(driver: Driver, planner: MotionPlanner) -> None:
    command = driver.specs.commands["MoveJoints"]
    target = planner.joint_target()
    planner.move_joints(target)
    for request, code, tolerance in (
        ("GetRtTargetJointPos()", 2200, TARGET_TOLERANCE),
        ("GetRtJointPos()", 2210, MEASURED_TOLERANCE),
    ):
        reply = driver.exchange(request).message
        driver.judge(
            position_reached,
            reply if reply is not None and reply.code == code else None,
            target,
            tolerance,
            command.id,
        )


def pose_reached(driver: Driver, planner: MotionPlanner) -> None:
    command = driver.specs.commands["MovePose"]
    planner.working_posture()
    args = planner.moving_args(command)
    target = [float(value) for value in args]
    driver.exchange(f"MovePose({','.join(args)})")
    planner.checkpoint()
    reply = driver.exchange("GetRtTargetCartPos()").message
    driver.judge(
        position_reached,
        reply if reply is not None and reply.code == 2201 else None,
        target,
        0.01,
        command.id,
    )


def checkpoints_in_order(driver: Driver, planner: MotionPlanner) -> None:
    monitor = driver.ctx.open_monitor()
    monitor_mark = monitor.mark()
    mark = driver.control.mark()
    numbers: list[int] = []
    home = planner.joints()
    for target in (planner.joint_target(), home, planner.joint_target()):
        driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in target) + ")")
        number = next_checkpoint(driver)
        numbers.append(number)
        driver.exchange(f"SetCheckpoint({number})")
    planner.moved = True
    last = str(numbers[-1])
    try:
        driver.wait_for(
            lambda r: r.code == 3030 and (r.body or "").strip() == last, since=mark, timeout=MOTION_WAIT_S
        )
    except DeadlineExceeded:
        pass  # judged below: the checkpoint was never reported
    window = driver.barrier(mark)
    driver.judge(checkpoint_reported, numbers, messages_of(window), False)
    # MC › SetCheckpoint says [3030] goes to both ports; Table 3 does not list it (ERRATA-I-23).
    requirement = "MON-CHECKPOINT-3030"
    on_monitor = [m for m in monitor.since(monitor_mark) if m.code == 3030]
    driver.report(
        Note(
            requirement=requirement,
            observed=f"{len(on_monitor)} [3030] on the monitoring port",
            message="recorded (I-23)",
        )
    )


def cleared_checkpoints(driver: Driver, planner: MotionPlanner) -> None:
    driver.await_reply("PauseMotion()", {2042}, REPLY_WAIT_S)
    mark = driver.control.mark()
    target = planner.joint_target()
    numbers = [next_checkpoint(driver), next_checkpoint(driver)]
    driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in target) + ")")
    for number in numbers:
        driver.exchange(f"SetCheckpoint({number})")
    planner.moved = True
    driver.clear_motion()
    wanted = {str(n) for n in numbers}
    try:
        driver.control.wait_until(
            lambda ms: wanted <= {(m.body or "").strip() for m in ms if m.code in (3030, 3040)},
            timeout=driver.wait_s(EVENT_WAIT_S),
            since=mark,
        )
    except DeadlineExceeded:
        pass  # judged below
    window = driver.barrier(mark)
    driver.judge(checkpoint_reported, numbers, messages_of(window), True)
    status = driver.status_message()
    command = driver.specs.commands["ClearMotion"]
    driver.judge(status_after_command, status, {"pm": 1}, command.id, "ClearMotion")
    driver.resume()


def pause_keeps_queue(driver: Driver, planner: MotionPlanner) -> None:
    pause = driver.specs.commands["PauseMotion"]
    resume = driver.specs.commands["ResumeMotion"]
    driver.await_reply("PauseMotion()", {2042}, REPLY_WAIT_S)
    driver.judge(status_after_command, driver.status_message(), {"pm": 1}, pause.id, "PauseMotion")
    mark = driver.control.mark()
    number = next_checkpoint(driver)
    driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in planner.joint_target()) + ")")
    driver.exchange(f"SetCheckpoint({number})")
    planner.moved = True
    held = driver.barrier(mark)
    checkpoint = [ExpectedMessage(3030, (str(number),))]
    driver.judge(
        message_not_sent, checkpoint, messages_of(held), pause.id, "while paused, before ResumeMotion"
    )
    resume_mark = driver.control.mark()
    driver.resume()
    with contextlib.suppress(DeadlineExceeded):
        driver.wait_for(
            lambda r: r.code == 3030 and (r.body or "").strip() == str(number),
            since=resume_mark,
            timeout=MOTION_WAIT_S,
        )
    resumed = messages_of(driver.control.since(resume_mark))
    driver.judge(
        sequence_step_conformance, checkpoint, resumed, True, resume.id, "the queue kept while paused"
    )
    driver.judge(status_after_command, driver.status_message(), {"pm": 0}, resume.id, "ResumeMotion")


def eob_eom(driver: Driver, planner: MotionPlanner) -> None:
    home = planner.joints()
    try:
        for eob, eom, target in ((1, 1, planner.joint_target()), (0, 0, home)):
            driver.exchange(f"SetEob({eob})")
            driver.exchange(f"SetEom({eom})")
            mark = driver.control.mark()
            driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in target) + ")")
            planner.moved = True
            planner.checkpoint()
            if eob:
                try:
                    driver.wait_for({3012}, since=mark, timeout=REPLY_WAIT_S)
                except DeadlineExceeded:
                    pass  # judged below
            window = driver.barrier(mark)
            driver.judge(eob_eom_conformance, messages_of(window), bool(eob), bool(eom))
    finally:
        driver.exchange("SetEob(1)")  # boot defaults (RC › SetEob p. 205, SetEom p. 206)
        driver.exchange("SetEom(0)")


def queued_setting_waits(driver: Driver, planner: MotionPlanner) -> None:
    """A queued SetTrf waits behind paused motion: the TCP pose it shifts is unchanged until then.

    GetRtTrf and GetTrf report the most recently received TRF (DR chapter introduction), so the proof is
    the TCP pose (GetRtTargetCartPos, computed with the TRF in effect): a TRF 5 mm along z moves it 5 mm.
    """
    requirement = "PROTO-QUEUED"
    trf = _frame(driver, "GetTrf()", 2014)
    if trf is None:
        driver.ctx.skip("GetTrf gave no TRF to restore")
    start = planner.pose()
    changed = [trf[0], trf[1], trf[2] + 5.0, trf[3]]
    number = next_checkpoint(driver)
    driver.await_reply("PauseMotion()", {2042}, REPLY_WAIT_S)
    try:
        driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in planner.joints()) + ")")
        driver.exchange("SetTrf(" + ",".join(number_text(v) for v in changed) + ")")
        mark = driver.control.mark()
        driver.exchange(f"SetCheckpoint({number})")
        while_paused = planner.pose()
        driver.resume()
        driver.wait_for(
            lambda r: r.code == 3030 and (r.body or "").strip() == str(number),
            since=mark,
            timeout=MOTION_WAIT_S,
        )
        after = planner.pose()
        driver.judge(queued_setting_in_order, requirement, start, while_paused, after, 5.0)
    finally:
        driver.known_state(activated=True)
        driver.exchange("SetTrf(" + ",".join(number_text(v) for v in trf) + ")")
        planner.checkpoint()


def instantaneous_setting_immediate(driver: Driver, planner: MotionPlanner) -> None:
    requirement = "PROTO-INSTANTANEOUS"
    reply = driver.exchange("GetTimeScaling()").message
    previous = values_of(reply)[0] if reply is not None and reply.code == 2015 and reply.body else "100"
    wanted = "50" if float(previous) != 50 else "60"
    number = next_checkpoint(driver)
    driver.await_reply("PauseMotion()", {2042}, REPLY_WAIT_S)
    try:
        driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in planner.joints()) + ")")
        driver.exchange(f"SetCheckpoint({number})")
        driver.exchange(f"SetTimeScaling({wanted})")
        read = driver.exchange("GetTimeScaling()").message
        value = values_of(read) if read is not None and read.code == 2015 else None
        at_once = "at once, although motion is queued and paused"
        driver.judge(setting_value_conforms, requirement, "GetTimeScaling", [wanted], value, at_once)
    finally:
        driver.exchange(f"SetTimeScaling({previous})")
        driver.known_state(activated=True)


def no_success_reply(driver: Driver, planner: MotionPlanner) -> None:
    requirement = "PROTO-MOTION-NO-SUCCESS-REPLY"
    exchange = driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in planner.joints()) + ")")
    received = exchange.robot_messages()
    driver.judge(motion_not_answered, requirement, received, ASYNCHRONOUS_CODES, exchange.transcript)
    planner.checkpoint()


def _frame(driver: Driver, request: str, code: int) -> list[float] | None:
    reply = driver.exchange(request).message
    values = floats_of(reply) if reply is not None and reply.code == code else None
    return values[:4] if values is not None and len(values) >= 4 else None


def motion_cases(specs: SpecSet) -> list[Case]:
    return [
        _motion_case(
            specs, "CMD-MoveJoints/reached", "MoveJoints reaches its target joint set", joints_reached
        ),
        _motion_case(specs, "CMD-MovePose/reached", "MovePose reaches its target pose", pose_reached),
        _motion_case(
            specs,
            "CODE-3030",
            "Checkpoints queued after moves are reported [3030][n], in order",
            checkpoints_in_order,
            ["CMD-SetCheckpoint", "MON-CHECKPOINT-3030"],
        ),
        _motion_case(
            specs,
            "CODE-3040",
            "ClearMotion discards pending checkpoints with [3040][n]",
            cleared_checkpoints,
            ["CMD-ClearMotion"],
        ),
        _motion_case(
            specs,
            "CMD-PauseMotion/queue-kept",
            "Motion queued while paused waits for ResumeMotion, then runs",
            pause_keeps_queue,
            ["CMD-ResumeMotion"],
        ),
        _motion_case(
            specs,
            "CODE-3012",
            "End of block [3012] and end of movement [3004] follow SetEob / SetEom",
            eob_eom,
            ["CODE-3004", "CMD-SetEob", "CMD-SetEom"],
        ),
        _motion_case(
            specs,
            "PROTO-QUEUED",
            "A queued SetTrf takes effect only when the queue reaches it",
            queued_setting_waits,
            ["CMD-SetTrf"],
        ),
        _motion_case(
            specs,
            "PROTO-INSTANTANEOUS",
            "An instantaneous command takes effect at once while motion is queued",
            instantaneous_setting_immediate,
            ["CMD-SetTimeScaling"],
        ),
        _motion_case(
            specs,
            "PROTO-MOTION-NO-SUCCESS-REPLY",
            "An accepted motion command gets no success reply",
            no_success_reply,
        ),
    ]
