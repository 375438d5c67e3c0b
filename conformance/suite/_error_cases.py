"""Error-mode cases (§3.3.1): entering it, what it refuses, the queue it clears, ResetError and
ResumeMotion, none while deactivated. Faults come from the stimulus port (``fault 3005``); a joint-limit
fault comes from user joint limits narrower than a small move (CC › SetJointLimits, restored after)."""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from typing import TYPE_CHECKING

from conformance.checks import (
    ExpectedMessage,
    error_mode_entered,
    message_not_sent,
    messages_of,
    refused_in_error_mode,
    reply_as_documented,
    sequence_step_conformance,
    status_after_command,
    values_of,
)
from conformance.suite._arguments import number_text
from conformance.suite._cases import make_case
from conformance.suite._driver import EVENT_WAIT_S, REPLY_WAIT_S, Driver
from conformance.suite._errors import MOTION_ERROR, enter_error_mode, leave_error_mode, stimulate
from conformance.suite._motion_plan import MOTION_WAIT_S, MotionPlanner, next_checkpoint
from conformance.transport import DeadlineExceeded

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import SpecSet


def _error_case(
    specs: SpecSet,
    case_id: str,
    title: str,
    body: Callable[[Driver], None],
    needs: list[str],
    requirements: list[str] | None = None,
    activated: bool = True,
) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=activated)
        try:
            body(driver)
        finally:
            driver.known_state(activated=True)

    return make_case(
        specs,
        case_id,
        title,
        run,
        requirements=requirements or [],
        markers=["error-mode"],
        needs=needs,
        budget_s=40.0,
    )


def fault_enters(driver: Driver) -> None:
    code = driver.specs.codes[MOTION_ERROR]
    mark = driver.control.mark()
    stimulate(driver, f"fault {MOTION_ERROR}")
    try:
        driver.wait_for({MOTION_ERROR}, since=mark, timeout=REPLY_WAIT_S)
        seen = True
    except DeadlineExceeded:
        seen = False
    driver.judge(error_mode_entered, code, driver.status_message(), seen)
    requirement = "PROTO-ERROR-MODE-ENTER"
    status = driver.status_message()
    driver.judge(status_after_command, status, {"es": 1, "pm": 1}, requirement, f"[{MOTION_ERROR}]")


def joint_limit_enters(driver: Driver) -> None:
    """A MoveJoints beyond user joint limits gets [1007] and error mode (PROTO-ERROR-MODE-ENTER)."""
    specs = driver.specs
    planner = MotionPlanner(driver)
    current = planner.joints()
    step = planner._step(0, current[0], 10.0)
    if step == 0.0:
        driver.ctx.skip("joint 1 has no room for a 10 degree move inside the envelope")
    driver.known_state(activated=False)
    config = driver.exchange("GetJointLimitsCfg()").message
    previous_cfg = values_of(config)[0] if config is not None and config.code == 2094 and config.body else "0"
    limits = driver.exchange("GetJointLimits(1)").message
    previous = values_of(limits) if limits is not None and limits.code == 2090 else None
    low, high = sorted((current[0] - abs(step) / 2, current[0] + abs(step) / 2))
    try:
        driver.exchange(f"SetJointLimits(1,{number_text(low)},{number_text(high)})")
        driver.exchange("SetJointLimitsCfg(1)")
        driver.activate()
        target = list(current)
        target[0] = current[0] + step
        mark = driver.control.mark()
        exchange = driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in target) + ")")
        reply = exchange.message
        if exchange.code != 1007:
            # Checked when the move executes (Table 1; MC › MoveJoints): the error may come later.
            with contextlib.suppress(DeadlineExceeded):
                reply = driver.wait_for({1007}, since=mark, timeout=REPLY_WAIT_S).message
        beyond = "MoveJoints beyond the user joint limits"
        command = specs.commands["MoveJoints"]
        driver.judge(reply_as_documented, command.id, beyond, reply, {1007}, exchange.transcript)
        refused = reply is not None and reply.code == 1007
        driver.judge(error_mode_entered, specs.codes[1007], driver.status_message(), refused)
    finally:
        driver.known_state(activated=False)
        driver.exchange(f"SetJointLimitsCfg({previous_cfg})")
        if previous_cfg == "0" or previous is None or len(previous) < 3:
            driver.exchange(
                "SetJointLimits(1,0,0)"
            )  # CC › SetJointLimits: (n,0,0) restores the factory limits
        else:
            driver.exchange(f"SetJointLimits(1,{previous[1]},{previous[2]})")


def motion_refused(driver: Driver) -> None:
    command = driver.specs.commands["MoveJoints"]
    joints = MotionPlanner(driver).joints()
    enter_error_mode(driver)
    try:
        exchange = driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in joints) + ")")
        driver.judge(refused_in_error_mode, command, exchange.message, exchange.transcript)
    finally:
        leave_error_mode(driver)


def data_requests(driver: Driver) -> None:
    enter_error_mode(driver)
    try:
        for name in ("GetJointVel", "GetRtTargetJointPos", "GetTimeScaling"):
            command = driver.specs.commands.get(name)
            if command is None:
                continue
            exchange = driver.exchange(f"{name}()")
            driver.judge(refused_in_error_mode, command, exchange.message, exchange.transcript)
    finally:
        leave_error_mode(driver)


def queue_cleared(driver: Driver) -> None:
    requirement = "PROTO-ERROR-MODE-CLEARS-QUEUE"
    planner = MotionPlanner(driver)
    start = planner.joints()
    driver.await_reply("PauseMotion()", {2042}, REPLY_WAIT_S)
    number = next_checkpoint(driver)
    mark = driver.control.mark()
    driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in planner.joint_target()) + ")")
    driver.exchange(f"SetCheckpoint({number})")
    enter_error_mode(driver)
    _expect_discarded(driver, number, mark, requirement, "entering error mode with the checkpoint pending")
    leave_error_mode(driver)
    planner.checkpoint(timeout=MOTION_WAIT_S)
    driver.judge(
        message_not_sent,
        [ExpectedMessage(3030, (str(number),))],
        messages_of(driver.control.since(mark)),
        requirement,
        "after error mode cleared the queue that held it",
    )
    if planner.joints() != start:
        planner.moved = True
        planner.return_home()


def refused_checkpoint_discarded(driver: Driver) -> None:
    """ERRATA-R-11: a SetCheckpoint refused with [1011] in error mode is a checkpoint that will never be
    reached, so [3040][n] follows the [1011] (DR › GetCheckpointDiscarded; §3.3.1 refuses it)."""
    code = driver.specs.codes[3040]
    number = next_checkpoint(driver)
    enter_error_mode(driver)
    try:
        mark = driver.control.mark()
        exchange = driver.exchange(f"SetCheckpoint({number})")
        if exchange.code != 1011:
            return  # not refused (judged by PROTO-ERROR-MODE-REFUSE-1011): nothing discarded to judge
        _expect_discarded(
            driver, number, mark, code.id, f"SetCheckpoint({number}) refused with [1011] (ERRATA-R-11)"
        )
    finally:
        leave_error_mode(driver)


def _expect_discarded(driver: Driver, number: int, mark: int, requirement: str, step: str) -> None:
    """MC › SetCheckpoint, §3.2.3: a checkpoint that will never be reached is discarded with [3040][n]
    (judged on what came by the event deadline)."""
    with contextlib.suppress(DeadlineExceeded):
        driver.control.wait_for(
            lambda r: r.code == 3040 and (r.body or "").strip() == str(number),
            timeout=driver.wait_s(EVENT_WAIT_S),
            since=mark,
        )
    window = messages_of(driver.control.since(mark))
    expected = [ExpectedMessage(3040, (str(number),))]
    driver.judge(sequence_step_conformance, expected, window, True, requirement, step)


def reset_and_resume(driver: Driver) -> None:
    reset = "PROTO-ERROR-MODE-RESET"
    resume = "PROTO-ERROR-MODE-RESUME-NEEDED"
    enter_error_mode(driver)
    reply = driver.await_reply("ResetError()", {2005, 2006}, REPLY_WAIT_S)
    driver.judge(reply_as_documented, reset, "ResetError() in error", reply.message, {2005})
    driver.judge(
        status_after_command,
        driver.status_message(),
        {"es": 0, "pm": 1},
        resume,
        "ResetError",
    )
    again = driver.await_reply("ResetError()", {2005, 2006}, REPLY_WAIT_S)
    driver.judge(reply_as_documented, reset, "ResetError() again, out of error", again.message, {2006})
    driver.resume()
    driver.judge(status_after_command, driver.status_message(), {"pm": 0}, resume, "ResumeMotion")


def none_while_deactivated(driver: Driver) -> None:
    requirement = "PROTO-ERROR-MODE-NOT-WHEN-DEACTIVATED"
    stimulate(driver, f"fault {MOTION_ERROR}")
    driver.judge(
        status_after_command,
        driver.status_message(),
        {"es": 0},
        requirement,
        "a fault while deactivated",
    )


def error_cases(specs: SpecSet) -> list[Case]:
    fault = ["stimulus:fault"]
    return [
        _error_case(
            specs,
            "PROTO-ERROR-MODE-ENTER/fault",
            "A motion error [3005] puts the robot in error mode (es = 1, pm = 1)",
            fault_enters,
            fault,
            ["CODE-3005"],
        ),
        _error_case(
            specs,
            "PROTO-ERROR-MODE-ENTER/joint-limit",
            "MoveJoints beyond the user joint limits gets [1007] and error mode",
            joint_limit_enters,
            ["motion", "deactivation"],
            ["CODE-1007", "CMD-SetJointLimits", "CMD-SetJointLimitsCfg"],
        ),
        _error_case(
            specs,
            "PROTO-ERROR-MODE-REFUSE-1011",
            "In error mode a motion command is refused with [1011]",
            motion_refused,
            [*fault, "motion"],
            ["CODE-1011"],
        ),
        _error_case(
            specs,
            "PROTO-ERROR-MODE-DATA-REQUESTS",
            "In error mode data requests are answered or refused (recorded)",
            data_requests,
            fault,
        ),
        _error_case(
            specs,
            "PROTO-ERROR-MODE-CLEARS-QUEUE",
            "Entering error mode discards the queue and its checkpoints ([3040])",
            queue_cleared,
            [*fault, "motion"],
            ["CODE-3040"],
        ),
        _error_case(
            specs,
            "CODE-3040/refused-checkpoint",
            "A SetCheckpoint refused with [1011] in error mode is discarded with [3040][n]",
            refused_checkpoint_discarded,
            [*fault, "motion"],
            ["CODE-3040", "CMD-SetCheckpoint", "ERRATA-R-11"],
        ),
        _error_case(
            specs,
            "PROTO-ERROR-MODE-RESET",
            "ResetError gives [2005] in error, [2006] otherwise; motion waits for ResumeMotion",
            reset_and_resume,
            fault,
            ["PROTO-ERROR-MODE-RESUME-NEEDED", "CMD-ResetError", "CODE-2005", "CODE-2006"],
        ),
        _error_case(
            specs,
            "PROTO-ERROR-MODE-NOT-WHEN-DEACTIVATED",
            "A fault while deactivated does not put the robot in error mode",
            none_while_deactivated,
            [*fault, "deactivation"],
            activated=False,
        ),
    ]
