"""One case per Table 1 fault the robot raises by itself (§3.2.1, §3.3.1), driven through the stimulus port.

``fault CODE`` raises the fault; the case waits (with a deadline, never a fixed sleep) for ``[CODE]`` on the
control port and judges its grammar, payload (descriptive text: only the code matters, §3.2) and port. Then
what follows depends on the code's ``error_mode`` in specs/codes.yaml:

- ``enters``: [2007] shows es = 1 and pm = 1; a queued command is refused with [1011] (when motion is
  allowed: queued commands count as motion); ResetError gives [2005] and es = 0; ResumeMotion [2043], pm = 0.
- ``not-resettable``: es = 1; ResetError answers [1025] and es stays 1 (PROTO-ERROR-MODE-NOT-RESETTABLE is
  ``open``: what the endpoint does instead is a note); the robot is recovered by the ``reboot`` stimulus,
  the Reset button and a new connection.
- ``not-stated``: whether the robot enters error mode is a note.

Every case leaves the robot activated, out of error and not paused (``Driver.known_state``); a fault that
ResetError does not clear is recovered by a reboot whatever the spec says about it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from conformance.checks import (
    Note,
    error_mode_entered,
    message_grammar,
    payload_conforms,
    refused_in_error_mode,
    reply_as_documented,
    sent_on_documented_port,
    status_after_command,
)
from conformance.engine import WAIT_SECONDS, SuiteError, Wait
from conformance.suite._arguments import number_text
from conformance.suite._cases import make_case
from conformance.suite._driver import ACTIVATION_WAIT_S, REPLY_WAIT_S, Driver, documented_reply_codes
from conformance.suite._errors import stimulate
from conformance.suite._motion_plan import MotionPlanner
from conformance.transport import DeadlineExceeded, LinkError, ReceivedMessage

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import CodeSpec, SpecSet

#: Table 1 codes the robot raises on its own (hardware and internal faults). 3005 and 3029 have their own
#: cases (PROTO-ERROR-MODE-ENTER/fault, the torque-limit sequence).
SELF_RAISED_FAULTS = (
    3006,
    3009,
    3014,
    3026,
    3027,
    3037,
    3041,
    3042,
    3043,
    3044,
    3045,
    3046,
    3047,
    3049,
    3050,
)
#: How long the fault message may take to arrive after the stimulus.
FAULT_WAIT_S = WAIT_SECONDS[Wait.FAULT]
#: Table 1: "[1025][Impossible to reset the error. Please, power-cycle the robot.]"
NOT_RESETTABLE = 1025
ENTER = "PROTO-ERROR-MODE-ENTER"
RESET = "PROTO-ERROR-MODE-RESET"
RESUME = "PROTO-ERROR-MODE-RESUME-NEEDED"
NOT_RESETTABLE_RULE = "PROTO-ERROR-MODE-NOT-RESETTABLE"


def _judge_fault_messages(driver: Driver, window: list[ReceivedMessage]) -> None:
    """Grammar of every frame the fault brought, and payload and port of every readable message."""
    transcript: tuple[()] = ()
    replies = documented_reply_codes(driver.specs)
    for received in window:
        driver.judge(message_grammar, received, transcript)
        if received.message is None:
            continue
        driver.judge(sent_on_documented_port, received, driver.specs.codes, False, transcript, replies)
        spec = driver.specs.codes.get(received.message.code)
        if spec is not None:
            driver.judge(payload_conforms, received.message, spec, transcript)


def _raise_fault(driver: Driver, code: CodeSpec) -> bool:
    """Stimulate ``fault CODE``; True when [CODE] arrived. A malformed frame ends the wait too."""
    mark = driver.control.mark()
    stimulate(driver, f"fault {code.code}")
    try:
        driver.wait_for(lambda r: r.code == code.code or r.message is None, since=mark, timeout=FAULT_WAIT_S)
    except DeadlineExceeded:
        pass
    window = driver.control.since(mark)
    _judge_fault_messages(driver, window)
    return any(received.code == code.code for received in window)


def _queued_refused(driver: Driver, joints: list[float] | None) -> None:
    """A queued command (a MoveJoints to where the robot is) is refused with [1011] in error mode."""
    if joints is None:
        return
    command = driver.specs.commands["MoveJoints"]
    exchange = driver.exchange("MoveJoints(" + ",".join(number_text(v) for v in joints) + ")")
    driver.judge(refused_in_error_mode, command, exchange.message, exchange.transcript)
    driver.exercise("PROTO-ERROR-MODE-REFUSE-1011", "CODE-1011")


def _reset_and_resume(driver: Driver, code: CodeSpec) -> None:
    """ResetError → [2005], es = 0; ResumeMotion → [2043], pm = 0 (§3.3.1)."""
    reply = driver.await_reply("ResetError()", {2005, 2006, NOT_RESETTABLE}, REPLY_WAIT_S)
    driver.judge(reply_as_documented, RESET, f"ResetError() after [{code.code}]", reply.message, {2005})
    driver.judge(
        status_after_command,
        driver.status_message(),
        {"es": 0},
        RESET,
        "ResetError",
    )
    resumed = driver.await_reply("ResumeMotion()", {2043}, REPLY_WAIT_S)
    driver.judge(
        reply_as_documented, RESUME, f"ResumeMotion() after resetting [{code.code}]", resumed.message, {2043}
    )
    driver.judge(
        status_after_command,
        driver.status_message(),
        {"es": 0, "pm": 0},
        RESUME,
        "ResumeMotion",
    )
    driver.exercise("CODE-2005", "CODE-2043")


def _reset_refused(driver: Driver, code: CodeSpec) -> None:
    """ResetError answers [1025] and es stays 1 (open rule: anything else is a note)."""
    reply = driver.await_reply("ResetError()", {2005, 2006, NOT_RESETTABLE}, REPLY_WAIT_S)
    observed = str(reply.message) if reply.message is not None else "no reply"
    if reply.code == NOT_RESETTABLE:
        driver.exercise("CODE-1025")
    else:
        driver.report(
            Note(
                requirement=NOT_RESETTABLE_RULE,
                observed=observed,
                message=f"ResetError after the non-resettable fault [{code.code}] was answered {observed}, "
                f"not [{NOT_RESETTABLE}] (the exact reply is not stated)",
            )
        )
    values = driver.status()
    if values.get("es") != 1:
        driver.report(
            Note(
                requirement=NOT_RESETTABLE_RULE,
                observed=f"[2007] {values}",
                message=f"after ResetError the non-resettable fault [{code.code}] is cleared "
                f"(es = {values.get('es')})",
            )
        )


def reboot(driver: Driver) -> None:
    """Power-cycle through the stimulus port: ``reboot``, wait for the connection to close, ``reset``.

    The next use of the control session reconnects (the engine's session drops a lost connection).
    """
    try:
        control = driver.control
    except LinkError:
        control = None
    stimulate(driver, "reboot")
    if control is not None and not control.closed_by_peer(timeout=driver.wait_s(ACTIVATION_WAIT_S)):
        raise SuiteError("the robot did not close the control connection on the reboot stimulus")
    stimulate(driver, "reset")


def recover(driver: Driver) -> None:
    """Back to an activated robot out of error: ResetError, else a reboot (a fault that will not clear)."""
    try:
        values = driver.status()
        if values.get("es") == 1:
            driver.await_reply("ResetError()", {2005, 2006, NOT_RESETTABLE}, REPLY_WAIT_S)
            values = driver.status()
        if values.get("es") != 1:
            driver.known_state(activated=True)
            return
    except (SuiteError, LinkError, DeadlineExceeded):
        pass
    reboot(driver)
    driver.known_state(activated=True)


def fault_case(specs: SpecSet, code: CodeSpec) -> Case:
    mode = code.error_mode

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        joints = MotionPlanner(driver).joints() if mode == "enters" and ctx.motion_allowed else None
        try:
            seen = _raise_fault(driver, code)
            status = driver.status_message()
            driver.judge(error_mode_entered, code, status, seen)
            if mode == "enters":
                driver.judge(
                    status_after_command,
                    status,
                    {"es": 1, "pm": 1},
                    ENTER,
                    f"[{code.code}]",
                )
                if driver.status().get("es") == 1:
                    _queued_refused(driver, joints)
                    _reset_and_resume(driver, code)
            elif mode == "not-resettable":
                if driver.status().get("es") == 1:
                    _reset_refused(driver, code)
        finally:
            recover(driver)

    if mode == "enters":
        requirements = [ENTER]
        title = f"[{code.code}] {code.title}: error mode, [1011], ResetError, ResumeMotion"
    elif mode == "not-resettable":
        requirements = [NOT_RESETTABLE_RULE, "CODE-1025", "ERRATA-I-40"]
        title = f"[{code.code}] {code.title}: error mode that ResetError cannot clear ([1025]), reboot"
    else:
        requirements = []
        title = f"[{code.code}] {code.title}: sent on the control port (error mode {mode}: recorded)"
    return make_case(
        specs,
        code.id,
        title,
        run,
        requirements=requirements,
        section=code.section,
        markers=["error-mode"],
        needs=["stimulus", "stimulus:fault"],
        planned=(f"stimulus fault {code.code}",),
        budget_s=60.0,
    )


def fault_cases(specs: SpecSet) -> list[Case]:
    return [fault_case(specs, specs.codes[code]) for code in SELF_RAISED_FAULTS if code in specs.codes]
