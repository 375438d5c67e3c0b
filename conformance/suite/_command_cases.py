"""Cases for every command of specs/commands.yaml: accepted in its state, refused when a precondition is
unmet, wrong arity, boundary-outside arguments (Table 1: 1003 / 1005 / 1011 / 1026; facts §2)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from conformance.checks import (
    Note,
    command_answered,
    invalid_argument_rejected,
    precondition_refusal,
    refused_in_error_mode,
    reply_code_documented,
    reply_for_argument,
    runs_on_model,
    setting_reads_back,
    status_after_command,
    values_of,
)
from conformance.suite._arguments import (
    InvalidValue,
    invalid_values,
    invocation,
    valid_args,
    wrong_arity,
)
from conformance.suite._cases import make_case
from conformance.suite._driver import ACTIVATION_WAIT_S, REPLY_WAIT_S, Driver, Exchange
from conformance.suite._errors import enter_error_mode, leave_error_mode
from conformance.suite._motion_plan import MotionPlanner, plans_in_cartesian_space

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import CommandSpec, SpecSet

#: Commands that would overwrite or run an offline program: sent to emulators only (the bundled one, or
#: a target with a stimulus port).
PROGRAM_COMMANDS = frozenset({"StartSaving", "StopSaving", "StartProgram"})
#: The barrier the suite itself relies on; its own case is the barrier working at all.
BARRIER_COMMAND = "SyncCmdQueue"
#: Arguments the suite uses instead of the example (the example would be unsafe or disruptive).
SAFE_ARGS: dict[str, Callable[[], tuple[str, ...]]] = {
    # Armed for long enough that the case always cancels it first (RC › ConnectionWatchdog).
    "ConnectionWatchdog": lambda: ("30",),
    "TcpDump": lambda: ("1",),
    "LogTrace": lambda: ("meca-conformance",),
    # The robot's clock is set to now, never to the example's date (RC › SetRtc: Unix epoch seconds).
    "SetRtc": lambda: (str(int(time.time())),),
}


def _queued(command: CommandSpec) -> bool:
    return command.execution == "queued" or command.category == "motion"


def _markers(command: CommandSpec, *extra: str) -> list[str]:
    markers = ["command", *extra]
    if _queued(command) and command.category == "motion":
        markers.append("motion")
    return markers


def _needs(command: CommandSpec, *extra: str) -> list[str]:
    needs = list(extra)
    if _queued(command):
        needs.append("motion")
    if "deactivated" in command.requires:
        needs.append("deactivation")
    return needs


def _activation_before(specs: SpecSet, command: CommandSpec) -> bool | None:
    """The activation state in which an accepted command really does something, for the commands that
    change activation or simulation mode (specs/states.yaml: slow variables); None for the others."""
    return specs.state_model.activation_before(command.name)


def _state_for(specs: SpecSet, command: CommandSpec) -> bool | None:
    before = _activation_before(specs, command)
    if before is not None:
        return before
    if "activated" in command.requires:
        return True
    if "deactivated" in command.requires:
        return False
    return None


def _skip_reason(specs: SpecSet, command: CommandSpec, ctx: CaseContext) -> str | None:
    if command.disruptive:
        return f"{command.name} closes or disables the TCP/IP link: the suite never sends it"
    if command.name == "RebootRobot":
        return "RebootRobot restarts the robot: the suite never sends it"
    if command.name in PROGRAM_COMMANDS and not ctx.target.is_emulator:
        return f"{command.name} would overwrite or run an offline program on the robot"
    return None


def _arguments(specs: SpecSet, command: CommandSpec) -> list[str]:
    if command.name in SAFE_ARGS:
        return list(SAFE_ARGS[command.name]())
    return valid_args(specs, command)


def _driver_for(ctx: CaseContext, command: CommandSpec, state: bool | None, setup: bool = True) -> Driver:
    """The case's driver with the robot in ``state`` (and the command's set-up done when ``setup``); a
    command the suite never sends skips the case."""
    reason = _skip_reason(ctx.specs, command, ctx)
    if reason is not None:
        ctx.skip(reason)
    driver = Driver(ctx)
    driver.known_state(activated=state)
    # specs/states.yaml: what makes the command's guards hold (e.g. the variable GetVariable reads).
    for text in _setup(ctx.specs, command) if setup else ():
        driver.exchange(text)
    return driver


def _harmless_args(driver: Driver, command: CommandSpec) -> list[str]:
    """Arguments that do nothing harmful should the robot accept them: a motion stays where it is."""
    if command.category == "motion":
        return MotionPlanner(driver).still_args(command)
    return _arguments(driver.specs, command)


def _is_refusal(specs: SpecSet, code: int) -> bool:
    """True when ``code`` is a Table 1 error (an undocumented code counts as one: it is no success)."""
    spec = specs.codes.get(code)
    return spec is None or "error" in spec.tables


def _setup(specs: SpecSet, command: CommandSpec) -> tuple[str, ...]:
    """Commands run before the command so that it has something to act on (its guards' set-up)."""
    return specs.state_model.setup(command.name, _arguments(specs, command))


def _cleanup(driver: Driver, command: CommandSpec) -> None:
    """Remove what the set-up made for ``command`` (sent whether or not the command was accepted)."""
    specs = driver.specs
    for text in specs.state_model.cleanup(command.name, _arguments(specs, command)):
        driver.exchange(text)


def _undo(driver: Driver, command: CommandSpec) -> None:
    """Undo what an accepted ``command`` did (states.yaml ``undo``), then remove what the set-up made."""
    specs = driver.specs
    for text in specs.state_model.undo(command.name, _arguments(specs, command)):
        driver.exchange(text)
    _cleanup(driver, command)


def _status_after(specs: SpecSet, command: CommandSpec) -> dict[str, int | None]:
    """[2007] fields an accepted command leaves at a stated constant (specs/states.yaml effects)."""
    return dict(specs.state_model.status_after(command.name))


def _expected_status(driver: Driver, command: CommandSpec, args: Sequence[str]) -> dict[str, int | None]:
    specs = driver.specs
    expected = _status_after(specs, command)
    # Fields set from an argument (ActivateSim: sm from its mode, else the setting SetSimModeCfg).
    for field_name, source in specs.state_model.status_from_args(command.name).items():
        index = next((i for i, arg in enumerate(command.args) if arg.name == source.arg), None)
        value = args[index] if index is not None and index < len(args) else None
        if value is None and source.else_setting is not None:
            value = _current_setting(driver, source.else_setting)
        if value is not None and value.lstrip("-").isdigit():
            expected[field_name] = int(value)
    return expected


def _current_setting(driver: Driver, setter: str) -> str | None:
    """The first value of a setting as its readback answers it, or None when it cannot be read."""
    spec = driver.specs.commands.get(setter)
    getter = driver.specs.commands.get(spec.readback) if spec is not None and spec.readback else None
    if getter is None:
        return None
    reply = driver.exchange(f"{getter.name}()").message
    if reply is None or reply.code not in getter.replies or not reply.body:
        return None
    return values_of(reply)[0]


#: How far a value read back may be from the one set (SetRtc: the clock runs on in between, RT › GetRtc).
READBACK_TOLERANCE = {"SetRtc": 5.0}
#: Settings not written back after the case (the suite sets the robot clock to now, never to the past).
NOT_RESTORED = frozenset({"SetRtc"})


def _read_back(driver: Driver, command: CommandSpec, args: Sequence[str]) -> list[str] | None:
    """The value read back; user joint limits read back only while enabled (DR › GetJointLimits p. 237)."""
    if command.name != "SetJointLimits":
        return driver.read_setting(command, args)
    config = driver.exchange("GetJointLimitsCfg()").message
    previous = values_of(config)[0] if config is not None and config.code == 2094 and config.body else "0"
    driver.exchange("SetJointLimitsCfg(1)")
    try:
        return driver.read_setting(command, args)
    finally:
        driver.exchange(f"SetJointLimitsCfg({previous})")


def _judge_reply(driver: Driver, command: CommandSpec, exchange: Exchange, args: Sequence[str]) -> bool:
    """Judge the reply of an accepted command; True when it was a success (not a refusal)."""
    specs = driver.specs
    message = exchange.message
    if message is None:
        driver.judge(command_answered, command, None, exchange.transcript)
        return True
    driver.exercise(f"CODE-{message.code}")
    driver.judge(
        reply_code_documented, command, message, specs.codes, exchange.transcript, model=specs.robot.serves
    )
    driver.judge(reply_for_argument, command, args, message, specs.codes, exchange.transcript)
    return not _is_refusal(specs, message.code)


def accepted_case(specs: SpecSet, command: CommandSpec) -> Case:
    state = _state_for(specs, command)

    def run(ctx: CaseContext) -> None:
        driver = _driver_for(ctx, command, state)
        planner = MotionPlanner(driver) if command.category == "motion" else None
        velocity = planner.conservative_velocity() if planner is not None and planner.moves(command) else None
        if planner is not None and plans_in_cartesian_space(specs, command):
            planner.working_posture()
        args = planner.moving_args(command) if planner is not None else _arguments(specs, command)
        before = None if command.name in NOT_RESTORED else driver.read_setting(command, args)
        text = invocation(command.name, args)
        try:
            slow = _activation_before(specs, command) is not None
            exchange = driver.exchange(text, timeout=ACTIVATION_WAIT_S if slow else REPLY_WAIT_S)
            success = _judge_reply(driver, command, exchange, args)
            if planner is not None and success:
                planner.await_completion(exchange)
            if command.readback == "GetStatusRobot" or _status_after(specs, command):
                expected = _expected_status(driver, command, args)
                if success and expected:
                    driver.judge(
                        status_after_command,
                        driver.status_message(),
                        expected,
                        command.id,
                        text,
                    )
            elif success and command.readback and command.readback != "GetStatusRobot":
                read = _read_back(driver, command, args)
                tolerance = READBACK_TOLERANCE.get(command.name, 1e-6)
                driver.judge(setting_reads_back, command, args, read, tolerance)
        finally:
            _undo(driver, command)
            driver.restore_setting(command, before)
            if planner is not None:
                planner.return_home()
            if velocity is not None:
                driver.exchange(f"SetJointVel({velocity})")

    planned = (invocation(command.name, valid_args(specs, command)),)
    return make_case(
        specs,
        command.id,
        f"{command.name} is accepted in the state its page requires",
        run,
        section=command.section,
        markers=_markers(command),
        needs=_needs(command),
        planned=planned,
    )


def other_robot_case(specs: SpecSet, command: CommandSpec) -> Case:
    """A Meca500-only command sent to an MCS500: the spec's ``other_robot_replies``, else a note."""

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        text = invocation(command.name, _arguments(specs, command))
        exchange = driver.exchange(text)
        if exchange.message is None:
            driver.report(
                Note(
                    requirement=command.id,
                    observed="no reply",
                    message=f"an MCS500 did not answer {command.name}",
                )
            )
            return
        driver.judge(
            reply_code_documented,
            command,
            exchange.message,
            specs.codes,
            exchange.transcript,
            model=specs.robot.serves,
        )

    return make_case(
        specs,
        command.id,
        f"{command.name} (Meca500 only) gets what an MCS500 answers",
        run,
        section=command.section,
        markers=["command"],
        needs=["motion"] if _queued(command) else [],
    )


def not_activated_case(specs: SpecSet, command: CommandSpec) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = _driver_for(ctx, command, False, setup=False)
        args = _harmless_args(driver, command)
        before = driver.read_setting(command, args)
        exchange = driver.exchange(invocation(command.name, args))
        try:
            driver.judge(precondition_refusal, command, "activated", exchange.message, exchange.transcript)
        finally:
            if exchange.message is None or exchange.message.code != 1005:
                driver.restore_setting(command, before)
                if _queued(command):
                    driver.known_state(activated=True)  # ClearMotion whatever was wrongly queued

    return make_case(
        specs,
        f"{command.id}/not-activated",
        f"{command.name} is refused with [1005] while the robot is not activated",
        run,
        requirements=["CODE-1005"],
        section=command.section,
        markers=_markers(command),
        needs=_needs(command, "deactivation"),
    )


def needs_deactivation_case(specs: SpecSet, command: CommandSpec) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = _driver_for(ctx, command, True, setup=False)
        args = _arguments(specs, command)
        before = driver.read_setting(command, args)
        if before is not None and not command.variadic and len(before) >= len(args) and "*" not in before:
            args = list(before[: len(args)])  # the current value: harmless should the robot accept it
        exchange = driver.exchange(invocation(command.name, args))
        try:
            driver.judge(precondition_refusal, command, "deactivated", exchange.message, exchange.transcript)
        finally:
            message = exchange.message
            if message is None or message.code not in (1026, 1027):
                _undo(driver, command)
                driver.restore_setting(command, before)

    return make_case(
        specs,
        f"{command.id}/needs-deactivation",
        f"{command.name} is refused with [1026] while the robot is activated",
        run,
        requirements=["CODE-1026"],
        section=command.section,
        markers=_markers(command),
        needs=_needs(command),
    )


def in_error_case(specs: SpecSet, command: CommandSpec) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = _driver_for(ctx, command, True, setup=False)
        args = _harmless_args(driver, command)
        enter_error_mode(driver)
        try:
            exchange = driver.exchange(invocation(command.name, args))
            driver.judge(refused_in_error_mode, command, exchange.message, exchange.transcript)
        finally:
            leave_error_mode(driver)

    return make_case(
        specs,
        f"{command.id}/in-error",
        f"{command.name} is refused with [1011] while the robot is in error mode",
        run,
        requirements=["PROTO-ERROR-MODE-REFUSE-1011", "CODE-1011"],
        section=command.section,
        markers=[*_markers(command), "error-mode"],
        needs=_needs(command, "stimulus:fault"),
    )


def arity_case(specs: SpecSet, command: CommandSpec) -> Case | None:
    base = _arguments(specs, command)
    wrong = wrong_arity(specs, command, base)
    if wrong is None:
        return None
    state = _state_for(specs, command)

    def run(ctx: CaseContext) -> None:
        driver = _driver_for(ctx, command, state)
        args = list(wrong)
        if command.category == "motion":
            safe = MotionPlanner(driver).still_args(command)
            args = (safe + ["0"] * len(args))[: len(args)]
        before = driver.read_setting(command, base)
        text = invocation(command.name, args)
        exchange = driver.exchange(text)
        try:
            driver.judge(
                invalid_argument_rejected, command, text, exchange.message, False, exchange.transcript
            )
        finally:
            if exchange.message is None or exchange.message.code != 1003:
                _undo(driver, command)  # its clean-up included
                driver.restore_setting(command, before)
                if _queued(command):
                    driver.known_state(activated=True)
            else:
                _cleanup(driver, command)

    return make_case(
        specs,
        f"{command.id}/arity",
        f"{command.name} with {len(wrong)} argument(s) is refused with [1003]",
        run,
        requirements=["PROTO-ARGUMENT-ERROR", "CODE-1003"],
        section=command.section,
        markers=_markers(command),
        needs=_needs(command),
    )


def range_case(specs: SpecSet, command: CommandSpec, invalid: InvalidValue, suffix: str) -> Case:
    state = _state_for(specs, command)

    def run(ctx: CaseContext) -> None:
        base = _arguments(specs, command)
        driver = _driver_for(ctx, command, state)
        args = list(base)
        while len(args) <= invalid.index:
            args.append("0")
        args[invalid.index] = invalid.value
        before = driver.read_setting(command, base)
        text = invocation(command.name, args)
        exchange = driver.exchange(text)
        try:
            driver.judge(
                invalid_argument_rejected,
                command,
                text,
                exchange.message,
                invalid.joint,
                exchange.transcript,
                command.args[invalid.index].range_error,
            )
        finally:
            message = exchange.message
            if message is None or not _is_refusal(specs, message.code):
                _undo(driver, command)  # its clean-up included
                driver.restore_setting(command, before)
            else:
                _cleanup(driver, command)

    arg = command.args[invalid.index]
    return make_case(
        specs,
        f"{command.id}/range-{arg.name}-{suffix}",
        f"{command.name} with {arg.name} {invalid.why} ({invalid.value}) is refused with [1003]",
        run,
        requirements=["PROTO-ARGUMENT-ERROR", "CODE-1003"],
        section=command.section,
        markers=_markers(command),
        needs=_needs(command),
    )


def command_cases(specs: SpecSet) -> list[Case]:
    """Every command's cases, in spec order."""
    cases: list[Case] = []
    for command in specs.commands.values():
        if command.name == BARRIER_COMMAND:
            cases.append(accepted_case(specs, command))
            continue
        if not runs_on_model(command, specs.robot.serves):
            cases.append(other_robot_case(specs, command))
            continue
        cases.append(accepted_case(specs, command))
        requires = set(command.requires)
        if "activated" in requires:
            cases.append(not_activated_case(specs, command))
        if "deactivated" in requires:
            cases.append(needs_deactivation_case(specs, command))
        if "not-in-error" in requires:
            cases.append(in_error_case(specs, command))
        arity = arity_case(specs, command)
        if arity is not None:
            cases.append(arity)
        seen: dict[str, int] = {}
        for invalid in invalid_values(specs, command):
            slug = invalid.slug
            seen[slug] = seen.get(slug, 0) + 1
            suffix = slug if seen[slug] == 1 else f"{slug}-{seen[slug]}"
            cases.append(range_case(specs, command, invalid, suffix))
    return cases
